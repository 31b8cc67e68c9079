#pragma once
// ngf-bin's job as a library call: dumps -> per-frame layer data.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "core/units.hpp"

#include "binning/layers.hpp"

namespace ngf::tools {

struct BinOptions {
  std::vector<std::string> inputs;
  std::string output = "-";
  std::string meta;                 // flow metadata file from lammps-inputs (optional)
  std::vector<int> wall_types;      // bottom/top told apart from the data (binning::resolve_wall_types)
  std::vector<int> bottom_wall_types, top_wall_types;  // explicitly
  std::vector<double> flat_walls;   // {z_lo, z_hi}: flat walls at fixed heights, m (no wall grains)
  std::vector<int> flow_types;      // empty: all non-wall types
  double layer_width_d = 0.5;       // in mean diameters
  binning::Weighting weighting = binning::Weighting::cross_section;
  binning::Origin origin = binning::Origin::bottom_wall;
  double rho_s = 0;                 // 0: from --meta, else 2500 (2-D: the grains' mass per disk area)
  double d = 0;                     // 0: from --meta, else the mean grain diameter of the first frame
  double dt = 0;                    // 0: from --meta (dt_s), else dumps need ITEM: TIME
  int n_layers = 0;                 // 0: up to the box top in the first frame
  std::string stress_prefix;
  bool no_stress = false;
  std::vector<std::string> binary_columns;
  int threads = 1;
  int normal_axis = 2;              // the dump's axis the layers are normal to (0 x, 1 y, 2 z)
  // cylindrical shells about an axis along normal_axis through this point of the other two (the layers'
  // x, y), m (binning/cylinder_cells.hpp); layer_width_d is then the shells' width, n_layers their count
  std::optional<std::array<double, 2>> cylinder_axis;
  // frame selection (any of them; a frame must pass each given): by index in the input, by timestep, by time
  struct IndexRange {
    std::int64_t first = 0;
    std::optional<std::int64_t> last;  // exclusive
    std::int64_t stride = 1;
  };
  struct TimestepRange {
    std::optional<std::int64_t> first, last;  // inclusive
  };
  struct TimeRange {
    std::optional<double> t0, t1;  // s, inclusive
  };
  std::optional<IndexRange> frames;
  std::optional<TimestepRange> timesteps;
  std::optional<TimeRange> time_window;
  std::string selection_text;  // the selection as asked, for the output's header
  std::optional<core::Units> units;  // empty: the dump's ITEM: UNITS, else the metadata's, else SI
  std::optional<int> dimension;      // 2 or 3; none: the metadata's, else from the data (binning::find_plane)
  // a value given (option or metadata) that the dump's own columns contradict is refused, unless trusted:
  // the user says the dump's masses, diameters or times are not what they seem
  bool trust_rho_s = false, trust_d = false, trust_dt = false;
};

struct BinSummary {
  std::int64_t frames = 0;          // binned
  std::int64_t skipped = 0;         // repeated frames at file starts
  std::int64_t not_selected = 0;    // left out by the selection
  std::int64_t without_grains = 0;  // before the first grains (a pour's first frames)
  int n_layers = 0;
};

// The frame selection a frame must pass: by index in the input (0-based, last exclusive), by timestep
// (inclusive) and by time (s, inclusive; a frame without ITEM: TIME at timestep * dt); empty: every frame.
// Throws UsageError for a time window without the frames' times.
std::function<bool(const dump::FrameHeader&, std::int64_t)> bin_frame_selection(const BinOptions& opt, double dt);

BinSummary run_bin(const BinOptions& opt, const core::Provenance& prov,
                   std::function<void(const core::Progress&)> progress = {});

}  // namespace ngf::tools

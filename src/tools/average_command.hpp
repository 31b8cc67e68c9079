#pragma once
// ngf-average's job as a library call: per-frame layer data (one or more parts) -> one steady profile
// (TSV) with error bars, flags and the equilibrium checks.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "averaging/equilibrium.hpp"
#include "averaging/profile.hpp"
#include "averaging/selection.hpp"
#include "averaging/steadiness.hpp"
#include "core/progress.hpp"
#include "core/provenance.hpp"
#include "io/header.hpp"
#include "io/layer_reader.hpp"
#include "io/table.hpp"

namespace ngf::tools {

// Which of the selected frames are averaged: all, or the steady part found from the data (MSER-5).
enum class Steady { all, automatic };

// What to average and check: values only (the files are AverageOptions').
struct AverageSettings {
  std::optional<averaging::FrameSpec> frames;       // at most one of frames and time_window
  std::optional<averaging::TimeWindow> time_window;
  Steady steady = Steady::all;
  averaging::ProfileSettings profile;          // d, rho_s: 0 = from the input's metadata
  std::optional<std::array<double, 3>> gravity;  // m/s^2 in the dump's frame, overrides the metadata
  double wall_pressure = -1;        // Pa, overrides the metadata (< 0: from it)
  bool check_equilibrium = false;   // make a failed check an error
  double tolerance = 0.02;
  bool allow_gaps = false;          // average parts of a chain with one missing between them (recorded)
  // a value given (d, rho_s, gravity, wall pressure) that the layer data carry otherwise is refused,
  // unless trusted: the user means to analyse with another value than the run's (recorded)
  bool trust_d = false, trust_rho_s = false, trust_gravity = false, trust_wall_pressure = false;
};

struct AverageOptions : AverageSettings {
  std::vector<std::string> inputs;  // ngf-bin outputs (HDF5 or TSV, "-" for stdin): parts of one run
  std::string output = "-";
};

struct AverageResult {
  averaging::Profile profile;
  averaging::EquilibriumCheck check;
  bool stress_checked = false;
  averaging::SteadinessCheck steadiness;  // the window's halves against each other
  std::string report;  // the equilibrium and steadiness reports (text for stderr)
  std::string flow;
  // what the profile's header records besides the profile
  io::Header attributes;  // the layer data's
  std::string source, selection;  // the input; the frame selection in words
  averaging::ProfileSettings settings;  // as used (d and rho_s filled in from the metadata)
  std::int64_t first_timestep = 0, last_timestep = 0;  // of the averaged frames
};

// The averaging itself: the frame selection, the profile, its equilibrium and steadiness checks.
AverageResult average_series(const io::LayerSeries& series, const AverageSettings& settings);

// The profile file's table (owner of its format: io/profile_format): metadata, flags, columns.
io::Table profile_table(const AverageResult& result);

// Reads, averages, checks, writes. Throws on bad input; a failed check is reported in the result
// (the tool decides the exit status).
// progress: after each input read (bytes of the input files, frames so far).
AverageResult run_average(const AverageOptions& opt, const core::Provenance& prov,
                          const core::ProgressFn& progress = {});

}  // namespace ngf::tools

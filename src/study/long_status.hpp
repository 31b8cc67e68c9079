#pragma once
// Where the long runs stand against issue 14's targets (scripts/long-status.sh, make long-status): per
// flow its profile's window, unflagged layers and their span, lowest I, highest Phi_s, equilibrium and the
// steadiness of Phi_s between the window's halves; per family what the long chains cost and gained over
// the small-scale profiles; each target with its number and whether it is met.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/parameters.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"

namespace ngf::study {

struct FlowStatus {
  std::string flow, family, scale, kappa;  // scale: long or small
  double window_d_over_V0 = 0;
  std::size_t unflagged = 0;
  double span_d = 0;                               // lowest to highest unflagged layer, plus one layer
  std::optional<double> lowest_I, highest_phi;     // of the unflagged layers
  bool equilibrium_passes = false;
  double equilibrium_zz_rms_rel = 0, equilibrium_xz_rms_rel = 0;
  std::optional<io::SteadinessEntry> phi_drift, creeping_phi_drift;
};
FlowStatus flow_status(const io::ProfileFile& p, std::string scale);

// what the long scale buys in a family: its long chains against the same flows at the small scale
struct FamilyGain {
  std::string family;
  std::size_t flows = 0;
  double cpu_h = 0;
  double window_small_lo = 0, window_small_hi = 0, window_long_lo = 0, window_long_hi = 0;
  std::size_t layers_small = 0, layers_long = 0;
  std::optional<double> lowest_I_small, lowest_I_long, highest_phi_small, highest_phi_long;
};
struct LongFlow {
  FlowStatus long_run, small_run;
  double cpu_h = 0;
};
std::vector<FamilyGain> family_gains(const std::vector<LongFlow>& flows);  // by family name

// the targets (issue 14)
struct Targets {
  std::vector<std::string> without_unflagged;  // flows without an unflagged layer
  struct Chute { std::string flow; std::size_t layers; std::optional<double> lowest_I; bool met; };
  std::vector<Chute> chutes;  // >= 26 unflagged layers, lowest I <= 1.5e-3
  struct Gravity { std::string flow; double span_d; bool met; };
  std::vector<Gravity> gravity;  // unflagged span >= 6 d
  std::optional<double> gravity_lowest_I;  // <= 2e-3
  std::size_t dense_points = 0, dense_slow_points = 0;  // F(Phi) points at Phi_s >= 0.625, of them g d/dv <= 0.3 (>= 5)
};
inline constexpr std::size_t chute_min_layers = 26;
inline constexpr double chute_max_lowest_I = 1.5e-3, gravity_min_span_d = 6, gravity_max_lowest_I = 2e-3;
inline constexpr double dense_points_phi = 0.625, dense_points_slow_gn = 0.3;
inline constexpr std::size_t dense_points_min = 5;
// collapse: ngf-fit's --collapse-data table
Targets targets(const std::vector<FlowStatus>& rows, const io::Table& collapse);

}  // namespace ngf::study

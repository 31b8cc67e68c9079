#pragma once
// Is the sampled window steady? The paper compares steady fields; a layer that is still compacting
// (a creeping zone ages under the flowing layers' agitation) or still speeding up contradicts that.
// The check averages the window's first and second halves separately (whole blocks of the full
// profile's length, the same number in each) and reports, per quantity, how far the second half lies
// from the first in units of their combined standard error: over the layers the full profile leaves
// unflagged (what the fits and comparisons use) and over those flagged only for their strain (the
// creeping zone). It is a report, not a gate: a long window resolves drifts a short one cannot.
#include <cstddef>
#include <string>
#include <vector>

#include "averaging/profile.hpp"

namespace ngf::averaging {

struct QuantityDrift {
  Quantity quantity{};
  bool relative = false;      // the shift is ln(second/first) (rates, fluctuations); else second - first
  std::size_t layers = 0;     // compared layers (value > 0 in both halves where relative)
  std::size_t resolved = 0;   // layers whose |shift| exceeds drift_resolved_sigma combined standard errors
  double expected_by_chance = 0;  // resolved layers noise alone gives (Student t, independent layers)
  double mean_shift = 0;      // mean signed shift over the compared layers
  double max_sigma = 0;       // the largest |shift| / sigma, and where
  double shift_at_max = 0;
  double z_over_d_at_max = 0;
};

struct SteadinessCheck {
  std::size_t frames_per_half = 0, blocks_per_half = 0;
  // Phi (smoothed), shear rate, dv, g d/dv, in this order, over each set of layers
  std::vector<QuantityDrift> unflagged, creeping;
  std::string problem;  // why it was not done (too few blocks), empty otherwise
};

inline constexpr double drift_resolved_sigma = 3.0;
inline constexpr std::size_t drift_min_blocks = 8;  // 4 per half: fewer make the halves' errors meaningless

// full: the profile of frames [full.first_frame, + frames_used) of s, computed with ps.
SteadinessCheck check_steadiness(const io::LayerSeries& s, const Profile& full, const ProfileSettings& ps);

// A few lines for stderr: per quantity, the layers drifting beyond 3 sigma and the largest drift.
std::string format_report(const SteadinessCheck& c);

}  // namespace ngf::averaging

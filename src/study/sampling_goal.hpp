#pragma once
// A chain's sampling goal, checked after every part (lammps-inputs/part-goal.sh): simulate only as long as
// the scene calls for. Met when the parts so far span at least the window (in d/V0) and the layers have
// the strain: at most max_short of the layers outside the walls (and with grains) short of the minimum
// strain, or, with min_span_d > 0, the unflagged layers spanning that many grain diameters (lowest to
// highest, plus one layer: a gravity flow's creeping zone never reaches the strain, the span it is meant
// to resolve does). Where the slowest layers never get there (a chute's creeping core), the scale's step
// cap ends the sampling instead.
#include <cstddef>
#include <string>

#include "io/profile_format.hpp"

namespace ngf::study {

struct SamplingGoal {
  double window_d_over_V0 = 0;
  std::size_t max_short = 0;
  double min_span_d = 0;  // > 0: the span rule instead of max_short
};
struct GoalState {
  double window_d_over_V0 = 0;
  std::size_t inner = 0, short_of_strain = 0, unflagged = 0;
  double unflagged_span_d = 0;
  bool met = false;
};
// p: the profile of the parts so far, made with the goal's minimum strain.
GoalState sampling_goal(const io::ProfileFile& p, const SamplingGoal& g);
std::string goal_reckoning(const GoalState& s, const SamplingGoal& g);  // one line

}  // namespace ngf::study

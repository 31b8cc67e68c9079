#include "study/travel_plan.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/material.hpp"

namespace ngf::study {

namespace {
// the whole number of parts a travel holds, rounded up (a ratio within 1e-9 of a whole number is that number:
// 25 d in parts of 5 d are 5 parts, not 6)
int whole_parts(double travel, double part) {
  const double n = travel / part;
  return static_cast<int>(std::ceil(n - 1e-9));
}
}  // namespace

TravelPlan travel_plan(double approach_d, double part_d, double goal_d, int part_frames, double speed_V0, double kappa) {
  if (!(part_d > 0) || !(speed_V0 > 0) || !(kappa > 0)) throw core::UsageError("a travel plan needs a positive part travel, speed and stiffness");
  if (!(approach_d >= 0)) throw core::UsageError("the approach's travel must not be negative");
  if (!(goal_d >= part_d - 1e-9 * part_d)) throw core::UsageError("the sampled travel (" + core::shortest(goal_d) + " d) is below one part's");
  if (part_frames < 1) throw core::UsageError("a sampled part needs at least one frame");
  TravelPlan p;
  p.approach_steps = core::steps_for_travel(approach_d, speed_V0, kappa);
  p.n_segments = approach_d > 0 ? whole_parts(approach_d, part_d) : 0;
  p.segment_steps = p.n_segments > 0 ? (p.approach_steps + p.n_segments - 1) / p.n_segments : 0;
  const long raw = core::steps_for_travel(part_d, speed_V0, kappa);
  p.part_steps = raw / part_frames * part_frames;
  if (p.part_steps < part_frames)
    throw core::UsageError("a part of " + core::shortest(part_d) + " d is " + std::to_string(raw) + " steps: too short for " +
                           std::to_string(part_frames) + " frames");
  p.frames_per_part = part_frames;
  p.n_parts = whole_parts(goal_d, part_d);
  p.frames_total = p.n_parts * part_frames;
  return p;
}

}  // namespace ngf::study

#pragma once
// A chain planned by a wall's travel (lammps-inputs/run-annulus.sh): every speed gets the same strain at the
// moving wall. The approach to steady flow in as many equal legs as it holds part travels (rounded up), each
// leg's steps rounded up; the sampled window in parts of a part travel each (the goal's travel rounded up to
// whole parts), each part a whole number of frames. Steps from core::steps_for_travel.
namespace ngf::study {

struct TravelPlan {
  long approach_steps = 0, segment_steps = 0, part_steps = 0;
  int n_segments = 0, n_parts = 0, frames_per_part = 0, frames_total = 0;
};
// Throws UsageError for a part travel or speed that is not positive, a negative approach, a goal below one
// part's travel, fewer than one frame per part, or a part too short for its frames.
TravelPlan travel_plan(double approach_d, double part_d, double goal_d, int part_frames, double speed_V0, double kappa);

}  // namespace ngf::study

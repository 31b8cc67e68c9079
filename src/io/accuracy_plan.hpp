#pragma once
// The accuracy study's plan (ngf-study accuracy's input): what studies/accuracy/analyse.sh made with LAMMPS
// and the tools and where it put it, a line a row, tab-separated, '#' lines comments, the first line
// "# accuracy_plan = ngf-accuracy-plan 1". The shell names files; every number is the tool's. Rows:
//   scale   SCALE_FILE                                 the scale the runs vary (its frames: what a base run is charged)
//   run     ID FLOW SERIES RUN_DIR                     a LAMMPS run: RUN_DIR/time.txt, log.lammps, meta.FLOW.txt
//                                                      (SERIES base: it wrote more frames than the scale's, and is
//                                                      charged the scale's)
//   frames  RUN_ID SELECTION BIN_TIME AVERAGE_TIME ACCURACY NAIVE_ACCURACY
//                                                      a frame selection of a base run (study::frame_selection):
//                                                      the binning's and the averaging's time files, its ngf-accuracy
//                                                      table against all frames, and that of its naive errors
//   series  TABLE RUN_ID VALUE COST_BASE_RUN_ID ACCURACY   a row of a knob's table (VALUE as the table says it)
//   exclusion FLOW MARGIN_D ACCURACY                   the wall-exclusion margin
//   layers  FLOW WIDTH_D WEIGHTING TIME ACCURACY       the layer width and weighting (TIME: binning + averaging)
//   pde     METHOD REFINE ACCURACY OUTPUT...           a PDE grid: its ngf-accuracy table, its outputs (one per repeat)
//   highp   RUN_ID|- FLOW PROFILE COMPARE CORE_PROFILE a high-pressure stiffness row: the profile, its ngf-compare
//                                                      summary, the run whose creeping core is matched (- : the
//                                                      kappa 1e4 reference, no run of its own)
#include <string>
#include <vector>

namespace ngf::io {

inline constexpr const char* accuracy_plan_key = "accuracy_plan";
inline constexpr const char* accuracy_plan_version = "ngf-accuracy-plan 1";

struct AccuracyPlanRun {
  std::string id, flow, series, dir;
};
struct AccuracyPlanFrames {
  std::string run, selection, bin_time, average_time, accuracy, naive_accuracy;
};
struct AccuracyPlanSeries {
  std::string table, run, value, cost_base_run, accuracy;
};
struct AccuracyPlanExclusion {
  std::string flow, margin_d, accuracy;
};
struct AccuracyPlanLayers {
  std::string flow, width_d, weighting, time, accuracy;
};
struct AccuracyPlanPde {
  std::string method, refine, accuracy;
  std::vector<std::string> outputs;
};
struct AccuracyPlanHighP {
  std::string run, flow, profile, compare, core_profile;  // run empty: the reference
};
struct AccuracyPlan {
  std::string source, scale;
  std::vector<AccuracyPlanRun> runs;
  std::vector<AccuracyPlanFrames> frames;
  std::vector<AccuracyPlanSeries> series;
  std::vector<AccuracyPlanExclusion> exclusions;
  std::vector<AccuracyPlanLayers> layers;
  std::vector<AccuracyPlanPde> pde;
  std::vector<AccuracyPlanHighP> highp;
  const AccuracyPlanRun& run(const std::string& id) const;  // InputError naming the plan when absent
};
// Throws InputError naming the file and line of a row that is not one of the above, or of a row naming a
// run that no run row names.
AccuracyPlan read_accuracy_plan(const std::string& path);

}  // namespace ngf::io

#pragma once
// A study's plan (ngf-study's input): what the study's shell made with the tools and where it put it, a
// line a row, tab-separated, '#' lines comments, the first line "# study_plan = ngf-study-plan 1". The
// shell names files and counts parts; every number is the tool's. Rows, in the order the tables get them:
//   flow    TABLE NAME STATE FLOW PROFILE ANALYSIS_DIR JACKKNIFE_DIR   a flow's own numbers (TABLE flow|planar)
//   note    TABLE NAME STATE                                             a run with nothing to table yet
//   compare ID FACTOR PARTS FLOW                                         a run against its base over PARTS parts
//   side    ID VARIANT ROLE ANALYSIS_DIR HEADLINE JACKKNIFE_DIR          one side (ROLE base|run) of ID under
//                                                                        VARIANT (baseline: the baseline analysis)
//   core    LABEL BASE_PROFILE BASE_JACKKNIFE RUN_PROFILE RUN_JACKKNIFE  core.md's bins of a pair
// and for the long runs' status (ngf-study long-status):
//   status_flow SCALE PROFILE SMALL_PROFILE LEDGER   a flow (SCALE long|small; a long one's small-scale
//                                                    profile and its ledger, "-" for a small one)
//   status_fit  PARAMETERS COLLAPSE REPORT          the 20 flows' fit (REPORT: named in the text)
//   status_half LABEL PARAMETERS                     the fit on a half of the long windows
// An ANALYSIS_DIR holds the 20-flow fit and comparison made with the side's profile: parameters.tsv,
// summary.tsv and profiles/FLOW.profile.tsv. A JACKKNIFE_DIR ("-": none) holds K.profile.tsv, the flow's
// parts averaged with part K left out, and, once made, headlines/K.headline.tsv with a marker .headlines.
#include <cstddef>
#include <string>
#include <vector>

namespace ngf::io {

inline constexpr const char* study_plan_key = "study_plan";
inline constexpr const char* study_plan_version = "ngf-study-plan 1";

struct PlanFlowRow {
  std::string table, name, state, flow, profile, analysis_dir, jackknife_dir;  // jackknife_dir empty: none
};
struct PlanNote {
  std::string table, name, state;
};
struct PlanSide {
  std::string variant, role, analysis_dir, headline, jackknife_dir;
};
struct PlanComparison {
  std::string id, factor, flow;
  std::size_t parts = 0;
  std::vector<PlanSide> sides;  // the baseline's base and run, then each variant's
};
struct PlanCore {
  std::string label, base_profile, base_jackknife, run_profile, run_jackknife;
};
struct PlanStatusFlow {
  std::string scale, profile, small_profile, ledger;  // the last two empty for a small one
};
struct PlanStatusHalf {
  std::string label, parameters;
};
struct PlanEntry {
  enum Kind { flow, note, comparison, core } kind;
  std::size_t index;  // into the vector of its kind
};
struct StudyPlan {
  std::string source;
  std::vector<PlanFlowRow> flows;
  std::vector<PlanNote> notes;
  std::vector<PlanComparison> comparisons;
  std::vector<PlanCore> cores;
  std::vector<PlanEntry> order;  // the rows in the plan's order (flow, note, comparison, core)
  std::vector<PlanStatusFlow> status_flows;
  std::string status_parameters, status_collapse, status_report;
  std::vector<PlanStatusHalf> status_halves;
};
// Throws InputError naming the file and line of a row that is not one of the above.
StudyPlan read_study_plan(const std::string& path);

// The files of a jackknife directory (sorted by K): its profiles, and its headlines where marked made.
std::vector<std::string> jackknife_profiles(const std::string& dir);
std::vector<std::string> jackknife_headlines(const std::string& dir);

}  // namespace ngf::io

#pragma once
// ngf-study's job as a library call. cell: a study plan (io/study_plan.hpp: the analyses the cell study's
// shell made with ngf-average, ngf-fit and ngf-compare) -> the cell study's tables: flow.md and planar.md
// (each flow's own numbers), core.md (the dense end at equal Phi_s), verdicts.md (each quantity's shift,
// its errors and verdict) and summary.md (a run per row). The numbers are study::'s (study/cell_study.hpp),
// the Markdown is study_render's.
#include <optional>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/study_plan.hpp"
#include "study/cell_study.hpp"
#include "study/sampling_goal.hpp"

namespace ngf::tools {

// the tables' contents, computed from the plan's files, in the plan's order
struct CellStudyTables {
  struct FlowRow {
    io::PlanFlowRow row;
    std::optional<study::DenseEnd> dense;              // chutes and gravity flows
    std::optional<io::SummaryFlow> summary;
    std::optional<study::BulkPoint> bulk;              // planar flows (none: not in the fit)
    double window_d_over_V0 = 0;
  };
  struct Note {
    io::PlanNote note;
  };
  std::vector<FlowRow> flows;
  std::vector<Note> notes;
  std::vector<study::Comparison> comparisons;
  std::vector<study::CoreComparison> cores;
  std::vector<io::PlanEntry> order;
};
CellStudyTables cell_study_tables(const io::StudyPlan& plan);

// Markdown (study_render.cpp)
struct CellStudyMarkdown {
  std::string flow, planar, core, verdicts, summary;
};
CellStudyMarkdown render_cell_study(const CellStudyTables& t, const core::Provenance& prov);

struct StudyOptions {
  std::string plan;     // path or "-"
  std::string out_dir;  // the tables' directory
};
void run_study_cell(const StudyOptions& opt, const core::Provenance& prov);

}  // namespace ngf::tools

namespace ngf::tools {

// bracket: the stopping-height bisection's next step from its file of tests (io/stopping_brackets.hpp):
// "test <TAB> N_GRAINS <TAB> TAU" (the layer to run next and for how long), or, once closed, the file's
// "#h_stop" line; "done" when the file has it already. The bisection runs over the deck's whole rows of grains (grains_per_row of them; a
// count in one row makes the same layer). Throws InputError naming the file when the ends contradict
// the search (the thin end flowed, the thick end stopped).
struct BracketOptions {
  std::string tests;  // the bracket file (may not exist yet: no tests)
  double lo_grains = 0, hi_grains = 0, grains_per_row = 0, tolerance_d = 1, first_tau = 300;
};
std::string run_study_bracket(const BracketOptions& opt);

}  // namespace ngf::tools

namespace ngf::tools {

// halves: a per-part series ("PART VALUE" lines, as in.incline's flow-velocity.txt prints one mean per
// part; a part redone after a stop appears again and its last line counts) -> "FIRST <TAB> SECOND <TAB>
// DRIFT", the means of its first and last halves and their relative drift (stats::halves). Throws
// InputError naming the file and line of a malformed line, or with fewer than 2 parts.
std::string run_study_halves(const std::string& path);

}  // namespace ngf::tools

namespace ngf::tools {

// goal: a chain's sampling goal (study/sampling_goal.hpp) on the profile of its parts so far: the
// reckoning line, and whether the goal is met.
struct GoalOptions {
  std::string profile;
  study::SamplingGoal goal;
};
struct GoalResult {
  std::string reckoning;
  bool met = false;
};
GoalResult run_study_goal(const GoalOptions& opt);

}  // namespace ngf::tools

namespace ngf::tools {

// long-status: the long runs against issue 14's targets (study/long_status.hpp) from a plan of status_*
// rows (io/study_plan.hpp); Markdown.
std::string run_study_long_status(const std::string& plan);

}  // namespace ngf::tools

namespace ngf::tools {

// ledger: the CPU ledgers' sums, a TSV row per input (what, source, runs, cpu_s, wall_s, cpu_h, wall_h, state)
// and the total
struct LedgerOptions {
  std::vector<std::string> chains, brackets, steady;  // ledger.tsv files; stopping-test files; steady-runs tables
};
std::string run_study_ledger(const LedgerOptions& opt);

// cost: the CPU hours the first fraction of every chain's sampled window cost (study/cost.hpp), from each
// chain's directory (ledger.tsv, log.lammps) and the profile of its whole window (its sampled steps)
struct CostOptions {
  double fraction = 1;
  std::vector<std::string> chains, profiles;
};
std::string run_study_cost(const CostOptions& opt);

}  // namespace ngf::tools

namespace ngf::tools {

// steps: a stiffness's step counts (core/material.hpp): the steps per tau, or "-var NAME N" for each of
// the names a scale file sets, its count at kappa 1e4 scaled to kappa
struct StepsOptions {
  double kappa = 0;
  bool per_tau = false;
  double travel_d = 0, speed_V0 = 0;  // a wall's travel (grain diameters) at its speed (V0): the steps it takes
  // a chain's plan by the wall's travel (study/travel_plan.hpp): approach, part and goal travels in d, frames per part
  std::vector<double> plan;
  int part_frames = 0;
  std::string scale;               // a lammps-inputs/scale-*.lmp file
  std::vector<std::string> names;  // the variables to scale
};
std::string run_study_steps(const StepsOptions& opt);

}  // namespace ngf::tools

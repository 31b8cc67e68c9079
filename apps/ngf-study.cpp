// ngf-study: a study's plan (the analyses its shell made with the other tools) -> its tables, every number
// computed by the library (stats/, study/). cell: the cell study's flow.md, planar.md, core.md,
// verdicts.md and summary.md.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app_common.hpp"
#include "tools/accuracy_study.hpp"
#include "tools/study_command.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  app.description(
      "A study's tables from its plan: the files its shell made with ngf-average, ngf-fit and ngf-compare, listed in "
      "a plan (a row per flow, per comparison and its sides, per core comparison; the format in docs/tools.md). "
      "Every mean, error, shift and verdict is the library's.");
  app.require_subcommand(1);
  ngf::tools::StudyOptions o;
  CLI::App* cell = app.add_subcommand(
      "cell",
      "the cell study (studies/cell): each run's own numbers (flow.md, planar.md), the dense end at equal Phi_s (core.md), "
      "each quantity's shift with its statistical error, the analysis variants' spread and the verdict (verdicts.md, "
      "summary.md); a shift of 2 total errors or more is resolved");
  cell->add_option("plan", o.plan, "the study plan (- for stdin)")->required();
  cell->add_option("--out-dir", o.out_dir, "the directory of the tables (made if missing)")->required();
  ngf::tools::AccuracyStudyOptions acc;
  CLI::App* accuracy = app.add_subcommand(
      "accuracy",
      "the accuracy-vs-cost study (studies/accuracy): each knob's table (tables/*.tsv), the plot's data (plot/*.dat) and "
      "the report (README.md) from the plan its shell wrote: what each setting cost (LAMMPS from its time file and log, "
      "the tools from theirs), its error in g, N_eff = N (se_naive/se)^2, the law shifts, the cost's power of kappa");
  accuracy->add_option("plan", acc.plan, "the accuracy plan (io/accuracy_plan.hpp; - for stdin)")->required();
  accuracy->add_option("--out-dir", acc.out_dir, "the study's output directory (tables/, plot/, README.md; made if missing)")->required();
  std::string selections_meta;
  CLI::App* selections = app.add_subcommand(
      "accuracy-selections", "the accuracy study's frame selections of a run: 'NAME FRAMES_SPEC MIN_STRAIN' a line, for "
                             "ngf-average --frames and --min-strain (the paper's strain 25 scaled to the window)");
  selections->add_option("metadata", selections_meta, "the run's metadata file (its frames)")->required();
  ngf::tools::BracketOptions b;
  CLI::App* bracket = app.add_subcommand(
      "bracket",
      "the stopping-height bisection's next step (studies/incline/hstop.sh) from its file of tests: 'test N_GRAINS TAU' "
      "(the layer to run next, for how long: an undecided one again twice as long), or the file's closing '#h_stop' line");
  bracket->add_option("tests", b.tests, "the bracket file (io/stopping_brackets.hpp; missing: no test yet)")->required();
  ngf::apps::add_number(*bracket, "--lo", b.lo_grains, "grains of the thin end, which must stop", ngf::apps::Sign::positive)->required();
  ngf::apps::add_number(*bracket, "--hi", b.hi_grains, "grains of the thick end, which must flow", ngf::apps::Sign::positive)->required();
  ngf::apps::add_number(*bracket, "--grains-per-row", b.grains_per_row, "grains in one of the deck's lattice rows", ngf::apps::Sign::positive)->required();
  ngf::apps::add_number(*bracket, "--tolerance", b.tolerance_d, "close when the bracket in H is this narrow, d", ngf::apps::Sign::positive);
  ngf::apps::add_number(*bracket, "--tau", b.first_tau, "a first test's duration at the angle, tau", ngf::apps::Sign::positive);
  std::string series;
  CLI::App* halves = app.add_subcommand(
      "halves", "a per-part series' steadiness (studies/incline/steady.sh): the means of its first and last halves and "
                "their relative drift, 'FIRST SECOND DRIFT'");
  halves->add_option("series", series, "PART VALUE lines, one or more per part (the last counts); - for stdin")->required();
  ngf::tools::GoalOptions g;
  CLI::App* goal = app.add_subcommand(
      "goal", "a chain's sampling goal on the profile of its parts so far (lammps-inputs/part-goal.sh): the reckoning on "
              "stdout; exit 0 when the goal is met, 3 when not yet");
  goal->add_option("profile", g.profile, "the parts' profile (ngf-average with the goal's minimum strain; - for stdin)")->required();
  ngf::apps::add_number(*goal, "--window", g.goal.window_d_over_V0, "the window to span, d/V0", ngf::apps::Sign::nonnegative)->required();
  ngf::apps::add_number(*goal, "--max-short", g.goal.max_short, "at most this many inner layers short of the strain");
  ngf::apps::add_number(*goal, "--min-span", g.goal.min_span_d,
                        "> 0: instead, the unflagged layers span at least this many d", ngf::apps::Sign::nonnegative);
  std::string status_plan;
  CLI::App* long_status = app.add_subcommand(
      "long-status", "where the long runs stand against issue 14's targets (scripts/long-status.sh writes the plan): per flow "
                     "its window, layers, span, lowest I, densest Phi_s, equilibrium and drift; per family what the long scale "
                     "bought; each target met or not (Markdown on stdout)");
  long_status->add_option("plan", status_plan, "the plan (status_flow, status_fit, status_half rows; - for stdin)")->required();
  ngf::tools::LedgerOptions led;
  CLI::App* ledger = app.add_subcommand("ledger", "the CPU ledgers' sums: a TSV row per input (what, source, runs, cpu_s, wall_s, cpu_h, wall_h, state), then the total");
  ledger->add_option("--chain", led.chains, "a chain's ledger.tsv (repeat)");
  ledger->add_option("--brackets", led.brackets, "a stopping bisection's file of tests (repeat)");
  ledger->add_option("--steady", led.steady, "the incline's steady-runs table (rows without a chain of their own)");
  ngf::tools::CostOptions cost;
  CLI::App* cost_cmd = app.add_subcommand(
      "cost", "the CPU hours the first FRACTION of every chain's sampled window cost: its ledger's CPU times (the steps before "
              "sampling + FRACTION of the sampled ones) / all its steps");
  ngf::apps::add_number(*cost_cmd, "--fraction", cost.fraction, "the fraction of each window", ngf::apps::Sign::positive)->required();
  cost_cmd->add_option("--chain", cost.chains, "a chain's directory (ledger.tsv, log.lammps); repeat, each with its --profile")->required();
  cost_cmd->add_option("--profile", cost.profiles, "the chain's whole-window profile (its sampled steps)")->required();
  ngf::tools::StepsOptions steps;
  CLI::App* steps_cmd = app.add_subcommand(
      "steps", "a stiffness's step counts: the steps per tau (--per-tau), or '-var NAME N' for the scale file's NAMEs, "
               "their counts at kappa 1e4 scaled to the same physical time at kappa");
  ngf::apps::add_number(*steps_cmd, "--kappa", steps.kappa, "the stiffness kn/(P0 d)", ngf::apps::Sign::positive)->required();
  steps_cmd->add_flag("--per-tau", steps.per_tau, "print the steps per tau = sqrt(d/g0)");
  ngf::apps::add_number(*steps_cmd, "--travel", steps.travel_d, "with --speed: print the steps a wall takes to travel this many d",
                        ngf::apps::Sign::positive);
  ngf::apps::add_number(*steps_cmd, "--speed", steps.speed_V0, "the wall's speed, in V0 = sqrt(6 P0/(pi rho_s))", ngf::apps::Sign::positive);
  ngf::apps::add_number_list(*steps_cmd, "--plan", steps.plan,
                             "APPROACH,PART,GOAL: with --speed and --frames, a chain planned by the wall's travel in d (approach_steps, "
                             "n_segments, segment_steps, part_steps, n_parts, frames_per_part, frames_total, a line each)");
  steps_cmd->add_option("--frames", steps.part_frames, "with --plan: dump frames per sampled part")->check(CLI::PositiveNumber);
  steps_cmd->add_option("--scale", steps.scale, "a scale file (lammps-inputs/scale-*.lmp)");
  steps_cmd->add_option("names", steps.names, "the variables of the scale file to scale");
  int status = 0;
  const int rc = ngf::apps::run_tool(app, "ngf-study", argc, argv, [&](const ngf::core::Provenance& prov) {
    if (cell->parsed()) ngf::tools::run_study_cell(o, prov);
    if (accuracy->parsed()) ngf::tools::run_study_accuracy(acc, prov);
    if (selections->parsed()) std::fputs(ngf::tools::run_study_accuracy_selections(selections_meta).c_str(), stdout);
    if (bracket->parsed()) std::fputs(ngf::tools::run_study_bracket(b).c_str(), stdout);
    if (halves->parsed()) std::fputs(ngf::tools::run_study_halves(series).c_str(), stdout);
    if (steps_cmd->parsed()) std::fputs(ngf::tools::run_study_steps(steps).c_str(), stdout);
    if (ledger->parsed()) std::fputs(ngf::tools::run_study_ledger(led).c_str(), stdout);
    if (cost_cmd->parsed()) std::fputs(ngf::tools::run_study_cost(cost).c_str(), stdout);
    if (long_status->parsed()) std::fputs(ngf::tools::run_study_long_status(status_plan).c_str(), stdout);
    if (goal->parsed()) {
      const auto r = ngf::tools::run_study_goal(g);
      std::fputs(r.reckoning.c_str(), stdout);
      if (!r.met) status = 3;
    }
  });
  return rc ? rc : status;
}

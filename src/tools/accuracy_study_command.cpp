#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"
#include "core/process.hpp"
#include "io/atomic_file.hpp"
#include "io/chain_ledger.hpp"
#include "io/comparison_summary.hpp"
#include "io/file_identity.hpp"
#include "io/header.hpp"
#include "io/metadata_keys.hpp"
#include "io/pde_format.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "tools/accuracy_study.hpp"

namespace ngf::tools {

namespace {
namespace fs = std::filesystem;
std::string in_dir(const std::string& dir, const std::string& file) { return (fs::path(dir) / file).string(); }

// what the accuracy tables read of the profile quantities (the column names ngf-accuracy gives its rows)
std::string q(io::Quantity k) { return io::quantity_info[k].name; }

struct RunFiles {
  const io::AccuracyPlanRun* plan;
  io::Header meta;
  study::RunCost cost;
  std::size_t frames = 0;
  double time_cpu_s = 0;  // the time file's user + sys
};

std::size_t count_key(const io::Header& h, const char* key, const std::string& where) {
  const double x = h.number(key);
  if (!(x >= 0) || x != std::floor(x)) throw core::InputError(where + ": " + key + " = " + core::shortest(x) + " is not a count");
  return static_cast<std::size_t>(x);
}

RunFiles read_run(const io::AccuracyPlanRun& r) {
  RunFiles f{&r, io::read_metadata(in_dir(r.dir, "meta." + r.flow + ".txt")), {}, 0, 0};
  f.time_cpu_s = io::total_cpu_s(io::read_process_times(in_dir(r.dir, "time.txt")));
  const io::LoopTiming loop = io::read_loop_timing(in_dir(r.dir, "log.lammps"));
  f.cost = {f.time_cpu_s, loop.last_share(), loop.last_output_share()};
  f.frames = count_key(f.meta, io::key::frames, in_dir(r.dir, "meta." + r.flow + ".txt"));
  return f;
}

// the scale's own frames: what a base run (it wrote more) is charged
std::size_t scale_frames(const std::string& scale) {
  for (const auto& [name, value] : io::read_index_variables(scale))
    if (name == io::key::frames) return static_cast<std::size_t>(value);
  throw core::InputError(scale + ": no 'variable frames index N' (the scale's frames)");
}

double median_solve_seconds(const std::vector<std::string>& outputs) {
  std::vector<double> s;
  for (const auto& o : outputs) s.push_back(io::read_table(o).meta.number(io::pde_key_solve_seconds));
  std::sort(s.begin(), s.end());
  return s[(s.size() - 1) / 2];
}
}  // namespace

AccuracyStudyTables accuracy_study_tables(const io::AccuracyPlan& plan) {
  AccuracyStudyTables t;
  std::map<std::string, RunFiles> runs;
  for (const auto& r : plan.runs) {
    RunFiles f = read_run(r);
    t.runs_cpu_s += f.time_cpu_s;
    if (t.lammps_version.empty() && f.meta.find(io::key::lammps_version)) t.lammps_version = *f.meta.find(io::key::lammps_version);
    runs.emplace(r.id, std::move(f));
  }
  t.runs = runs.size();
  const std::optional<std::size_t> charged = plan.scale.empty() ? std::nullopt : std::optional<std::size_t>(scale_frames(plan.scale));
  // a run's LAMMPS cost: as run, or a base run charged the scale's frames
  auto lammps_cost = [&](const RunFiles& f, bool& was_charged) {
    was_charged = f.plan->series == "base";  // (a series name, not key)
    if (!was_charged) return f.cost.cpu_s;
    if (!charged) throw core::InputError(plan.source + ": base run '" + f.plan->id + "' without the scale row to charge it");
    return study::charged_lammps_cost(f.cost, *charged, f.frames);
  };

  for (const auto& fr : plan.frames) {
    const RunFiles& run = runs.at(fr.run);
    AccuracyStudyTables::Frames row;
    row.flow = run.plan->flow;
    row.selection = study::frame_selection(fr.selection, run.frames);
    row.interval_steps = static_cast<std::int64_t>(run.meta.number(io::key::dump_interval_steps)) * static_cast<std::int64_t>(row.selection.stride);
    row.lammps_cpu_s = study::selection_lammps_cost(run.cost, row.selection, run.frames);
    const auto bin = io::read_process_times(fr.bin_time);  // its first line: ngf-bin over all frames
    row.tools_cpu_s = study::selection_tools_cost(bin.front().cpu_s(), row.selection, run.frames,
                                                  io::total_cpu_s(io::read_process_times(fr.average_time)));
    const io::AccuracyTable acc = io::read_accuracy_table(fr.accuracy);
    const io::AccuracyTable naive = io::read_accuracy_table(fr.naive_accuracy);
    row.phi = acc.at(q(io::q_packing_fraction));
    row.dv = acc.at(q(io::q_velocity_fluctuation));
    row.mu = acc.at(q(io::q_friction_coefficient));
    row.g = acc.at(q(io::q_fluidity));
    row.n_eff_g = study::effective_frames(row.selection.frames, naive.at(q(io::q_fluidity)).relative_se_median, row.g.relative_se_median);
    t.frames.push_back(std::move(row));
  }

  for (const auto& s : plan.series) {
    if (std::find(t.series_tables.begin(), t.series_tables.end(), s.table) == t.series_tables.end()) t.series_tables.push_back(s.table);
    const RunFiles& run = runs.at(s.run);
    AccuracyStudyTables::Series row;
    row.table = s.table, row.run = s.run, row.flow = run.plan->flow, row.value = s.value;
    row.value_number = core::number_field(s.value).value_or(std::nan(""));
    row.grains = core::shortest(run.meta.number(io::key::n_grains_flow));
    row.lammps_cpu_s = lammps_cost(run, row.charged);
    bool base_charged = false;
    row.cost_ratio = row.lammps_cpu_s / lammps_cost(runs.at(s.cost_base_run), base_charged);
    const io::AccuracyTable acc = io::read_accuracy_table(s.accuracy);
    row.mu_law = acc.at(io::accuracy_mu_law);
    row.F_law = acc.at(io::accuracy_F_law);
    row.phi = acc.at(q(io::q_packing_fraction));
    t.series.push_back(std::move(row));
  }

  for (const auto& e : plan.exclusions) {
    const io::AccuracyTable acc = io::read_accuracy_table(e.accuracy);
    t.exclusions.push_back({e.flow, e.margin_d, acc.at(io::accuracy_mu_law), acc.at(io::accuracy_F_law)});
  }

  for (const auto& l : plan.layers) {
    const io::AccuracyTable acc = io::read_accuracy_table(l.accuracy);
    t.layers.push_back({l.flow, l.width_d, l.weighting, io::total_cpu_s(io::read_process_times(l.time)), acc.at(q(io::q_packing_fraction)),
                        acc.at(q(io::q_shear_rate)), acc.at(q(io::q_fluidity))});
  }

  for (const auto& p : plan.pde) {
    const io::Table out = io::read_table(p.outputs.front());
    const std::string* it = out.meta.find(io::pde_key_iterations);
    const io::AccuracyTable acc = io::read_accuracy_table(p.accuracy);
    t.pde.push_back({p.method, p.refine, it ? *it : "NA", out.rows(), median_solve_seconds(p.outputs), acc.at(io::pde_columns[io::pde_fluidity].name)});
  }

  for (const auto& h : plan.highp) {
    const io::ProfileFile prof = io::read_profile(h.profile);
    const io::ProfileFile core_ref = io::read_profile(h.core_profile);
    AccuracyStudyTables::HighP row;
    row.flow = h.flow;
    const std::string* kappa = prof.table.meta.find(io::key::kappa);
    row.kappa = kappa ? *kappa : "NA";
    if (!h.run.empty()) row.lammps_cpu_s = runs.at(h.run).cost.cpu_s;
    row.figures = study::high_pressure_figures(prof, prof.table.meta.number(io::key::kn_N_per_m), study::creeping_core(core_ref));
    const io::ComparisonSummary cmp = io::read_comparison_summary(h.compare);
    if (cmp.flows.empty()) throw core::InputError(h.compare + ": no flow in the comparison");
    row.pde_layers = cmp.flows.front().layers, row.pde_rms = cmp.flows.front().rms_ln_op_pde, row.micro_rms = cmp.flows.front().rms_ln_op_micro;
    t.highp.push_back(std::move(row));
  }
  return t;
}

void run_study_accuracy(const AccuracyStudyOptions& opt, const core::Provenance& prov) {
  const io::AccuracyPlan plan = io::read_accuracy_plan(opt.plan);
  const AccuracyStudyTables tables = accuracy_study_tables(plan);
  const AccuracyStudyOutput out = render_accuracy_study(tables, prov, core::machine_description(), core::utc_date());
  std::vector<std::string> outputs{in_dir(opt.out_dir, "README.md")};
  for (const auto& [name, text] : out.tables) outputs.push_back(in_dir(opt.out_dir, "tables/" + name));
  for (const auto& p : out.plot) outputs.push_back(in_dir(opt.out_dir, "plot/" + p.file));
  io::refuse_outputs_onto_inputs({{opt.plan}, outputs, {}});
  fs::create_directories(in_dir(opt.out_dir, "tables"));
  fs::create_directories(in_dir(opt.out_dir, "plot"));
  io::OutputSet set;  // the tables, the plot's data and the report together or none
  std::size_t k = 0;
  io::write_text_output(outputs[k++], out.report);
  for (const auto& [name, text] : out.tables) io::write_text_output(outputs[k++], text);
  for (const auto& p : out.plot) io::write_text_output(outputs[k++], p.text);
  set.commit();
}

std::string run_study_accuracy_selections(const std::string& metadata) {
  const io::Header meta = io::read_metadata(metadata);
  const std::size_t total = count_key(meta, io::key::frames, metadata);
  std::string o;
  for (const auto& name : study::study_frame_selections()) {
    const study::FrameSelection s = study::frame_selection(name, total);
    o += s.name + "\t" + s.frames_spec + "\t" + core::shortest(study::selection_min_strain(s)) + "\n";
  }
  return o;
}

}  // namespace ngf::tools

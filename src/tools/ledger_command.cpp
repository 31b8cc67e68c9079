// ngf-study ledger: the CPU ledgers' sums (chains, stopping brackets, the incline's steady runs); ngf-study
// cost: what the first fraction of every chain's window cost (the systematics' cost curve).
#include <algorithm>

#include "core/error.hpp"
#include "core/material.hpp"
#include "core/format.hpp"
#include "core/number.hpp"
#include "io/byte_source.hpp"
#include "io/chain_ledger.hpp"
#include "io/metadata_keys.hpp"
#include "io/profile_format.hpp"
#include "io/stopping_brackets.hpp"
#include "io/table.hpp"
#include "study/cost.hpp"
#include "tools/study_command.hpp"
#include "study/travel_plan.hpp"

namespace ngf::tools {

namespace {
// seconds and hours, the ledgers' two units: "CPU_S\tWALL_S\tCPU_H\tWALL_H"
std::string times(double cpu_s, double wall_s) {
  return core::format("%.2f", cpu_s) + "\t" + core::format("%.2f", wall_s) + "\t" + core::shortest(cpu_s / 3600) + "\t" +
         core::shortest(wall_s / 3600);
}
}  // namespace

std::string run_study_ledger(const LedgerOptions& opt) {
  std::string out = "#what\tsource\truns\tcpu_s\twall_s\tcpu_h\twall_h\tstate\n";
  double cpu = 0, wall = 0;
  std::size_t runs = 0;
  for (const auto& l : opt.chains) {
    const io::LedgerTotals t = io::read_ledger(l);
    out += "chain\t" + l + "\t" + std::to_string(t.legs) + "\t" + times(t.cpu_s, t.wall_s) + "\t-\n";
    cpu += t.cpu_s, wall += t.wall_s, runs += t.legs;
  }
  for (const auto& b : opt.brackets) {
    const io::StoppingTests t = io::read_stopping_tests(b);
    double c = 0;
    for (const auto& x : t.tests) c += x.cpu_s;
    out += "brackets\t" + b + "\t" + std::to_string(t.tests.size()) + "\t" + times(c, 0) + "\t" + (t.closed ? "closed" : "open") + "\n";
    cpu += c, runs += t.tests.size();
  }
  for (const auto& s : opt.steady) {
    // studies/incline/steady.sh's table: theta, grains, H_d, tau, v1, v2, drift, cpu_s, profile, checks[, chain];
    // a row with its chain is counted from the chain's own ledger
    auto src = io::open_source(s);
    for (const auto& row : io::read_text_rows(*src, "a steady-runs table")) {
      const auto& f = row.fields;
      const std::size_t n = row.line;
      if (f.size() < 10) throw core::InputError(src->name() + ":" + std::to_string(n) + ": expected at least 10 fields");
      if (f.size() > 10 && !f[10].empty()) continue;
      const auto c = core::number_field(f[7]);
      if (!c) throw core::InputError(src->name() + ":" + std::to_string(n) + ": cpu_s '" + f[7] + "' is not a number");
      out += "steady\t" + f[0] + " " + f[1] + " " + f[2] + "\t1\t" + times(*c, 0) + "\t" + f[9] + "\n";
      cpu += *c, ++runs;
    }
  }
  out += "total\t-\t" + std::to_string(runs) + "\t" + times(cpu, wall) + "\t-\n";
  return out;
}

std::string run_study_cost(const CostOptions& opt) {
  if (opt.chains.size() != opt.profiles.size()) throw core::UsageError("give one profile per chain");
  double total = 0;
  for (std::size_t k = 0; k < opt.chains.size(); ++k) {
    const io::ProfileFile p = io::read_profile(opt.profiles[k]);
    const std::string* last = p.table.meta.find(io::key::averaged_last_timestep);
    if (!last) throw core::InputError(p.source() + ": no averaged_last_timestep (not an ngf-average profile of a chain)");
    study::ChainCost c{io::read_ledger(opt.chains[k] + "/ledger.tsv").cpu_s / 3600, io::read_loop_steps(opt.chains[k] + "/log.lammps"),
                       p.table.meta.number(io::key::averaged_last_timestep)};
    total += study::cost_of_window_fraction(c, opt.fraction);
  }
  return core::format("%.4f", total) + "\n";
}

std::string run_study_steps(const StepsOptions& opt) {
  if (opt.per_tau) return std::to_string(core::steps_per_tau(opt.kappa)) + "\n";
  if (!opt.plan.empty()) {
    if (opt.plan.size() != 3 || !(opt.speed_V0 > 0) || opt.travel_d > 0)
      throw core::UsageError("a travel plan takes APPROACH,PART,GOAL in d, a speed and the frames per part (and no single travel)");
    const study::TravelPlan p = study::travel_plan(opt.plan[0], opt.plan[1], opt.plan[2], opt.part_frames, opt.speed_V0, opt.kappa);
    return "approach_steps " + std::to_string(p.approach_steps) + "\nn_segments " + std::to_string(p.n_segments) + "\nsegment_steps " +
           std::to_string(p.segment_steps) + "\npart_steps " + std::to_string(p.part_steps) + "\nn_parts " + std::to_string(p.n_parts) +
           "\nframes_per_part " + std::to_string(p.frames_per_part) + "\nframes_total " + std::to_string(p.frames_total) + "\n";
  }
  if (opt.travel_d > 0 || opt.speed_V0 > 0) {
    if (!(opt.travel_d > 0 && opt.speed_V0 > 0)) throw core::UsageError("give a wall's travel and its speed together");
    return std::to_string(core::steps_for_travel(opt.travel_d, opt.speed_V0, opt.kappa)) + "\n";
  }
  if (opt.scale.empty()) throw core::UsageError("give the steps per tau, or a scale file and the variables to scale");
  std::string out;
  for (const auto& [name, value] : io::read_index_variables(opt.scale))
    if (std::find(opt.names.begin(), opt.names.end(), name) != opt.names.end())
      out += "-var " + name + " " + std::to_string(core::steps_at_stiffness(value, opt.kappa)) + "\n";
  return out;
}

}  // namespace ngf::tools

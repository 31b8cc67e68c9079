// ngf-annulus's renderers: the per-flow summary, the shells, the Markdown report and the figures. No physics.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "io/atomic_file.hpp"
#include "io/figure_data.hpp"
#include "tools/annulus_command.hpp"

namespace ngf::tools {

namespace fs = std::filesystem;

namespace {
std::string f3(double x) { return std::isfinite(x) ? core::format("%.3f", x) : std::string("-"); }
std::string g3(double x) { return std::isfinite(x) ? core::format("%.3g", x) : std::string("-"); }
std::string lambda_text(const TailDecay& t) {
  return std::isfinite(t.lambda_d) ? f3(t.lambda_d) + " +- " + f3(t.lambda_se_d) + " (" + std::to_string(t.shells) + " shells)"
                                   : "none: " + t.note;
}
void describe(io::Table& t, const AnnulusComparison& c) {
  t.meta.set("parameters", c.parameters_source);
  t.meta.set("A", core::shortest(c.A) + " (" + c.A_source + ")");
  t.meta.set("mu_i", "mu_s = " + core::shortest(c.mu.mu_s) + (c.mu.linear() ? ", b = " + core::shortest(c.mu.b()) : ", mu_2 = " + core::shortest(c.mu.mu_2())));
  for (std::size_t i = 0; i < c.flows.size(); ++i) t.meta.set("flow_" + std::to_string(i), c.flows[i].name + " (" + c.flows[i].source + ")");
}
}  // namespace

io::Table annulus_summary_table(const AnnulusComparison& c) {
  io::Table t;
  describe(t, c);
  t.meta.set("verdict_all", std::string(tests_nonlocal(c.all) ? "the PDE beats" : "the PDE does not beat") +
                                " both baselines (local mu(I), a straight line in ln g) by the factor " + core::shortest(kBeats) + " in RMS ln g");
  t.comments.push_back("# per flow (flow_N above): the PDE interval, the local rheology's yield radius (mu = mu_s, NaN: none in it), "
                       "RMS ln(g_op/g_x) over the compared shells (x: pde, local floored at 1e-2 of the median g_op, line, micro = "
                       "F(Phi) dv/d), RMS ln(omega_x/omega_dem) where omega is resolved, the tail's decay length of omega beyond the "
                       "yield radius (DEM, weighted by its errors; NGF at the same shells) and whether the PDE beats both baselines; "
                       "r_yield_d, lambda_* and inner_speed_V0 are 0 where there is none (yield_in_interval, tail_fitted 0; no speed in "
                       "the metadata); torque_*_lammps: r x F on each cylinder per unit length from the run's torque files (torque_parts "
                       "of them; 0 when none were given), beside torque_per_length, the stress's 2 pi r^2 sigma_rt");
  t.columns = {{"flow_index", "1"},        {"inner_speed_V0", "1"},    {"I_inner", "1"},           {"mu_inner", "1"},
               {"mu_outer", "1"},          {"r0_d", "1"},              {"r1_d", "1"},              {"r_yield_d", "1"},
               {"torque_per_length", "N"}, {"shells_compared", "1"},   {"rms_ln_op_pde", "1"},     {"rms_ln_op_local", "1"},
               {"rms_ln_op_line", "1"},    {"rms_ln_op_micro", "1"},   {"rms_ln_omega_pde", "1"},  {"rms_ln_omega_local", "1"},
               {"tail_shells", "1"},       {"tail_fitted", "1"},       {"lambda_dem_d", "1"},      {"lambda_dem_se_d", "1"},
               {"lambda_ngf_d", "1"},      {"yield_in_interval", "1"}, {"tests_nonlocal", "1"},
               {"torque_inner_lammps", "N"}, {"torque_inner_lammps_se", "N"}, {"torque_outer_lammps", "N"},
               {"torque_outer_lammps_se", "N"}, {"torque_parts", "1"}, {"creeps_from_inner_end", "1"}};
  t.data.assign(t.columns.size(), {});
  for (std::size_t i = 0; i < c.flows.size(); ++i) {
    const AnnulusFlow& f = c.flows[i];
    // a value that does not exist (no yield radius in the interval, no tail to fit, no speed in the metadata) is 0,
    // with its column's flag 0 (the table holds numbers only)
    auto or0 = [](double x) { return std::isfinite(x) ? x : 0.0; };
    const bool fitted = std::isfinite(f.tail_dem.lambda_d) && std::isfinite(f.tail_ngf.lambda_d);
    const double v[] = {static_cast<double>(i), or0(f.inner_speed_V0), f.I_inner, f.mu_inner, f.mu_outer, f.r0_d, f.r1_d, or0(f.r_yield_d),
                        or0(f.torque_per_length), static_cast<double>(f.pairs.op_pde.n), f.pairs.op_pde.rms(), f.pairs.op_local.rms(),
                        f.pairs.op_line.rms(), f.pairs.op_micro.rms(), f.omega_pde.rms(), f.omega_local.rms(),
                        static_cast<double>(f.tail_dem.shells), fitted ? 1.0 : 0.0, fitted ? f.tail_dem.lambda_d : 0.0,
                        fitted ? f.tail_dem.lambda_se_d : 0.0, fitted ? f.tail_ngf.lambda_d : 0.0, std::isfinite(f.r_yield_d) ? 1.0 : 0.0,
                        f.tests_nonlocal() ? 1.0 : 0.0,
                        f.walls ? f.walls->inner : 0.0, f.walls ? f.walls->inner_se : 0.0, f.walls ? f.walls->outer : 0.0,
                        f.walls ? f.walls->outer_se : 0.0, f.walls ? static_cast<double>(f.walls->parts) : 0.0,
                        f.creeps_from_inner_end ? 1.0 : 0.0};
    for (std::size_t k = 0; k < t.columns.size(); ++k) t.data[k].push_back(v[k]);
    t.row_line.push_back(0);
  }
  return t;
}

io::Table annulus_shells_table(const AnnulusComparison& c) {
  io::Table t;
  describe(t, c);
  t.comments.push_back("# every shell of each flow's PDE interval: the DEM's omega (and its standard error), mu, P, I, the three "
                       "fluidities and the local one, omega from NGF and from the local rheology; compared: in the g statistics; "
                       "in_tail: in the decay-length fit");
  t.columns = {{"flow_index", "1"}, {"r_over_d", "1"},  {"omega_dem", "1/s"}, {"omega_dem_se", "1/s"}, {"omega_ngf", "1/s"},
               {"omega_local", "1/s"}, {"mu_dem", "1"}, {"P_dem", "Pa"},      {"I_dem", "1"},           {"g_op", "1/s"},
               {"g_micro", "1/s"},  {"g_pde", "1/s"},   {"g_local", "1/s"},   {"flags", "1"},           {"compared", "1"},
               {"in_tail", "1"}};
  t.data.assign(t.columns.size(), {});
  for (std::size_t i = 0; i < c.flows.size(); ++i)
    for (const AnnulusShell& s : c.flows[i].shells) {
      const double v[] = {static_cast<double>(i), s.r_d, s.omega, s.omega_se, s.omega_pde, s.omega_local, s.mu, s.P, s.I, s.g_op,
                          s.g_micro, s.g_pde, s.g_local, static_cast<double>(s.flags), s.compared ? 1.0 : 0.0, s.in_tail ? 1.0 : 0.0};
      for (std::size_t k = 0; k < t.columns.size(); ++k) t.data[k].push_back(v[k]);
      t.row_line.push_back(0);
    }
  return t;
}

std::string annulus_report(const AnnulusComparison& c) {
  std::string r = "# Annular shear: DEM against NGF and the local rheology\n\n";
  r += "mu(I) from " + c.parameters_source + " (mu_s = " + f3(c.mu.mu_s) + "), A = " + f3(c.A) + " (" + c.A_source +
       "), F(Phi) from the same file; nothing refitted to the annulus. The PDE is solved in r over each flow's unflagged shells "
       "with the DEM's g at both ends (Dirichlet), mu and P the DEM's; omega from d omega/dr = -g mu / r, NGF's from the DEM's "
       "omega at the interval's outer end inwards, the local rheology's from 0 (it does not flow beyond the yield radius, where "
       "the DEM's mu = tau/P falls through mu_s). The verdict's rule is the planar families': the PDE tests the nonlocal model "
       "where its RMS ln(g_op/g_pde) is below both the local solution's and a straight line's in ln g by the factor " +
       core::shortest(kBeats) + ".\n\n";
  r += "| flow | V_i/V0 | I at the inner wall | mu inner - outer | yield radius (d) | interval (d) | RMS ln g: PDE | local | line | "
       "local/PDE, line/PDE | F(Phi) dv/d | RMS ln omega: NGF | local | tail decay length (d): DEM | NGF | PDE beats both |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  // the verdict's margins: each baseline's RMS over the PDE's (the rule asks both above the factor)
  auto margins = [](const Pairs& p) {
    const double m = std::max(p.op_pde.rms(), 1e-300);
    return core::format("%.2f", p.op_local.rms() / m) + ", " + core::format("%.2f", p.op_line.rms() / m);
  };
  for (const AnnulusFlow& f : c.flows)
    r += "| " + f.name + " | " + g3(f.inner_speed_V0) + " | " + g3(f.I_inner) + " | " + f3(f.mu_inner) + " - " + f3(f.mu_outer) + " | " +
         (f.creeps_from_inner_end ? "< " + core::format("%.2f", f.r0_d) + " (mu <= mu_s from the interval's inner end)" : f3(f.r_yield_d)) + " | " + core::format("%.2f", f.r0_d) + "-" + core::format("%.2f", f.r1_d) + " | " + f3(f.pairs.op_pde.rms()) +
         " | " + f3(f.pairs.op_local.rms()) + " (" + std::to_string(f.pairs.local_zero) + " zero) | " + f3(f.pairs.op_line.rms()) + " | " +
         margins(f.pairs) + " | " + f3(f.pairs.op_micro.rms()) + " | " + f3(f.omega_pde.rms()) + " | " + f3(f.omega_local.rms()) + " | " + lambda_text(f.tail_dem) +
         " | " + lambda_text(f.tail_ngf) + " | " + (f.tests_nonlocal() ? "yes" : "no") + " |\n";
  bool any_walls = false;
  for (const AnnulusFlow& f : c.flows) any_walls = any_walls || f.walls.has_value();
  if (any_walls) {
    r += "\nThe torque per unit length (N): from the stress, 2 pi r^2 sigma_rt fitted over the shells (ngf-average's balance "
         "check), and LAMMPS's r x F on each cylinder's grains (the mean over the sampled parts, its error from their scatter); "
         "in steady flow the three agree, the outer's with the opposite sign.\n\n| flow | stress | inner cylinder | outer cylinder | parts |\n|---|---|---|---|---|\n";
    for (const AnnulusFlow& f : c.flows) {
      if (!f.walls) continue;
      r += "| " + f.name + " | " + g3(f.torque_per_length) + " | " + g3(f.walls->inner) + " +- " + g3(f.walls->inner_se) + " | " +
           g3(f.walls->outer) + " +- " + g3(f.walls->outer_se) + " | " + std::to_string(f.walls->parts) + " |\n";
    }
  }
  r += "\nAll flows: RMS ln(g_op/g_pde) " + f3(c.all.op_pde.rms()) + ", local " + f3(c.all.op_local.rms()) + ", line " +
       f3(c.all.op_line.rms()) + " (local/PDE, line/PDE: " + margins(c.all) + "), F(Phi) dv/d " + f3(c.all.op_micro.rms()) + " over " +
       std::to_string(c.all.op_pde.n) + " shells. The RMS values carry no error of their own: a margin near the factor is not "
       "decisive. **Verdict**: the PDE " + (tests_nonlocal(c.all) ? "beats" : "does not beat") +
       " both baselines by the factor " + core::shortest(kBeats) + ".\n\n"
       "The tail's decay length is a straight line in ln|omega| against r/d over the shells beyond the yield radius (every shell, "
       "where mu <= mu_s from the interval's inner end: the yield radius lies in the wall exclusion) where omega is resolved (|omega| > 3 standard errors) and outside the wall exclusion, the DEM's weighted by its errors (the error "
       "quoted is the fit's, statistical only); NGF's is the same fit to its omega at the same shells. The profiles' standard "
       "errors are from block averaging over the window (ngf-average).\n";
  return r;
}

std::vector<std::string> write_annulus_figures(const AnnulusComparison& c, const std::string& dir) {
  const fs::path d(dir);
  std::vector<io::FigureData> files;
  for (std::size_t i = 0; i < c.flows.size(); ++i) {
    io::FigureData p("annulus_" + std::to_string(i) + ".dat",
                     {"r_over_d", "omega_dem", "omega_dem_se", "omega_ngf", "omega_local", "g_op", "g_micro", "g_pde", "g_local"},
                     c.flows[i].name + ": |omega| in 1/s, g in 1/s, at the shells of the PDE interval");
    for (const AnnulusShell& s : c.flows[i].shells)
      p.add({s.r_d, std::abs(s.omega), s.omega_se, std::abs(s.omega_pde), std::abs(s.omega_local), s.g_op, s.g_micro, s.g_pde, s.g_local});
    io::write_text_output((d / p.file()).string(), p.text());
    files.push_back(std::move(p));
  }
  std::string gp = std::string("# written by ngf-annulus; run: gnuplot annulus.gp (in this directory)\n") + io::figure_data_gnuplot_setup() +
                   "set terminal pngcairo size " + std::to_string(420 * files.size() + 100) + ",800 font ',10' noenhanced\n"
                   "set output 'annulus_omega.png'\nset grid\nset logscale y\nset format y '%.0e'\n"
                   "set multiplot layout 2," + std::to_string(files.size()) +
                   " title 'annular shear: DEM (points), NGF (line), local mu(I) (dashed); A = " + f3(c.A) + ", nothing refitted'\n";
  for (int row = 0; row < 2; ++row)
    for (std::size_t i = 0; i < files.size(); ++i) {
      const io::FigureData& p = files[i];
      const AnnulusFlow& f = c.flows[i];
      const std::string x = p.col("r_over_d");
      gp += "set title '" + f.name + " (I at the inner wall " + g3(f.I_inner) + ")'\nset xlabel 'r / d'\n";
      if (std::isfinite(f.r_yield_d))
        gp += "set arrow 1 from " + core::format("%.3f", f.r_yield_d) + ", graph 0 to " + core::format("%.3f", f.r_yield_d) +
              ", graph 1 nohead dt 3 lc rgb 'red'\n";
      else
        gp += "unset arrow 1\n";
      if (row == 0)
        gp += "set ylabel '|omega| [1/s]'\nplot '" + p.file() + "' u " + x + ":" + p.col("omega_dem") + ":" + p.col("omega_dem_se") +
              " w yerrorbars pt 7 lc rgb 'black' t 'DEM', '' u " + x + ":" + p.col("omega_ngf") + " w l lw 2 lc rgb 'blue' t 'NGF', '' u " +
              x + ":" + p.col("omega_local") + " w l lw 2 dt 2 lc rgb 'gray40' t 'local mu(I)'\n";
      else
        gp += "set ylabel 'g [1/s]'\nplot '" + p.file() + "' u " + x + ":" + p.col("g_op") + " w p pt 7 lc rgb 'black' t 'shear rate/mu', '' u " +
              x + ":" + p.col("g_micro") + " w p pt 6 lc rgb 'dark-green' t 'F(Phi) dv/d', '' u " + x + ":" + p.col("g_pde") +
              " w l lw 2 lc rgb 'blue' t 'NGF PDE', '' u " + x + ":" + p.col("g_local") + " w l lw 2 dt 2 lc rgb 'gray40' t 'local'\n";
    }
  gp += "unset multiplot\n";
  io::write_text_output((d / "annulus.gp").string(), gp);
  const int rc = core::run_program({"gnuplot", "annulus.gp"}, d.string(), (d / "gnuplot.log").string());
  if (rc == 127) throw core::IoError(dir + ": gnuplot could not be started (is it installed?)");
  if (rc != 0 || !fs::exists(d / "annulus_omega.png") || fs::file_size(d / "annulus_omega.png") == 0)
    throw core::IoError(dir + ": gnuplot failed with status " + std::to_string(rc) + " (" + (d / "gnuplot.log").string() + ")");
  return {(d / "annulus_omega.png").string()};
}

}  // namespace ngf::tools

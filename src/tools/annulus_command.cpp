#include "tools/annulus_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "dump/series.hpp"
#include "io/atomic_file.hpp"
#include "io/file_identity.hpp"
#include "io/headline_format.hpp"
#include "io/metadata_keys.hpp"
#include "pde/annulus.hpp"
#include "pde/profile_problem.hpp"
#include "rheology/nlfit.hpp"

namespace ngf::tools {

TailDecay fit_tail_decay(const std::vector<double>& r_d, const std::vector<double>& omega, const std::vector<double>& omega_se) {
  TailDecay t;
  rheology::Dataset data;
  for (std::size_t i = 0; i < r_d.size(); ++i) {
    if (!(std::abs(omega[i]) > 0)) continue;
    data.x.push_back(r_d[i]);
    data.y.push_back(std::log(std::abs(omega[i])));
    // ln|omega|'s standard error from omega's
    if (!omega_se.empty()) data.sigma_y.push_back(omega_se[i] / std::abs(omega[i]));
  }
  t.shells = data.size();
  if (t.shells < 3) {
    t.note = std::to_string(t.shells) + " shell(s) in the tail: fewer than 3";
    return t;
  }
  const rheology::LineFit f = rheology::fit_line(data);
  if (!(f.slope < 0)) {
    t.note = "omega does not fall across the tail (slope " + core::format("%.3g", f.slope) + " per d)";
    return t;
  }
  t.lambda_d = -1 / f.slope;
  t.lambda_se_d = f.slope_se / (f.slope * f.slope);
  return t;
}

WallTorques wall_torques(const std::vector<io::AveTimeFile>& parts, double length_z_m) {
  if (parts.empty()) throw core::UsageError("no torque files");
  if (!(length_z_m > 0)) throw core::InputError(parts.front().source + ": the run's length along the axis is not known (length_z_m)");
  std::vector<double> in, out;
  for (const auto& p : parts) {
    const auto &a = p.column(io::ave_torque_inner), &b = p.column(io::ave_torque_outer);
    double sa = 0, sb = 0;
    for (std::size_t k = 0; k < a.size(); ++k) sa += a[k], sb += b[k];
    in.push_back(sa / static_cast<double>(a.size()) / length_z_m);
    out.push_back(sb / static_cast<double>(b.size()) / length_z_m);
  }
  auto mean_se = [](const std::vector<double>& v, double& m, double& se) {
    const double n = static_cast<double>(v.size());
    m = 0;
    for (double x : v) m += x / n;
    double s2 = 0;
    for (double x : v) s2 += (x - m) * (x - m);
    se = v.size() > 1 ? std::sqrt(s2 / (n - 1) / n) : 0;
  };
  WallTorques w;
  w.parts = parts.size();
  mean_se(in, w.inner, w.inner_se);
  mean_se(out, w.outer, w.outer_se);
  return w;
}

namespace {

// the radius (in d) where mu falls through mu_s, by linear interpolation between the shells that bracket it,
// the first from the inside; NaN when mu stays on one side
double yield_radius_d(const std::vector<double>& r_d, const std::vector<double>& mu, double mu_s) {
  for (std::size_t i = 1; i < r_d.size(); ++i)
    if (mu[i - 1] > mu_s && mu[i] <= mu_s) return r_d[i - 1] + (r_d[i] - r_d[i - 1]) * (mu[i - 1] - mu_s) / (mu[i - 1] - mu[i]);
  return std::numeric_limits<double>::quiet_NaN();
}

AnnulusFlow compare_annulus(const io::ProfileFile& prof, const rheology::MuI& mu_fit, const rheology::Hyperbola& F, double A) {
  if (prof.geometry() != io::LayerGeometry::cylindrical)
    throw core::InputError(prof.source() + ": not a profile of cylindrical shells: the annulus comparison is in r");
  AnnulusFlow f;
  f.name = prof.flow();
  f.source = prof.source();
  const io::Table& t = prof.table;
  if (t.meta.find(io::key::inner_surface_speed_V0)) f.inner_speed_V0 = t.meta.number(io::key::inner_surface_speed_V0);
  if (t.meta.find(io::key::torque_per_length_N)) f.torque_per_length = t.meta.number(io::key::torque_per_length_N);
  const double d = prof.d();
  using namespace io;
  const auto &r = prof.z(), &flags = prof.flags(), &omega = prof.value(q_velocity_y), &omega_se = prof.error(q_velocity_y),
             &mu = prof.value(q_friction_coefficient), &P = prof.value(q_pressure), &I = prof.value(q_inertial_number),
             &g = prof.value(q_fluidity), &phis = prof.value(q_packing_fraction_smoothed), &dv = prof.value(q_velocity_fluctuation);

  // the PDE over the unflagged span, g_op at its ends (Dirichlet: the walls' fluidity is what the DEM
  // measures next to them; the interval ends at the wall exclusion, not at the walls themselves)
  const pde::ProfileSolution ps =
      pde::solve_profile(prof, pde::material_from(mu_fit, A, prof.rho_s()), pde::Interval{}, pde::SolveOptions{});
  f.pde_log = ps.solution.log;
  const std::vector<double>& nr = ps.problem.z;
  const std::vector<double>& ng = ps.solution.g;
  std::vector<double> nloc = ps.solution.g_local;
  f.r0_d = nr.front() / d;
  f.r1_d = nr.back() / d;
  // omega from the outer end inwards: NGF's from the DEM's omega there (the PDE's own, pde/profile_problem), the
  // local one from 0 (it is 0 beyond the yield radius), in the sense of the DEM's rotation
  const double s = core::interpolate(r, omega, nr.front()) < 0 ? -1 : 1;
  const double omega_end = std::abs(core::interpolate(r, omega, nr.back()));
  const std::vector<double>& w_pde = ps.velocity_pde;
  std::vector<double> w_loc = pde::angular_velocity(nr, nloc, ps.problem.mu, 0);
  for (auto& x : w_loc) x *= s;

  std::vector<double> r_d_all;
  for (double x : r) r_d_all.push_back(x / d);
  // the yield radius from the DEM's mu over the interval's shells (the one mu: tau/P from the deviator)
  std::vector<double> ri, mi;
  for (std::size_t k = 0; k < r.size(); ++k)
    if (r[k] >= nr.front() - 1e-12 && r[k] <= nr.back() + 1e-12) ri.push_back(r_d_all[k]), mi.push_back(mu[k]);
  f.r_yield_d = yield_radius_d(ri, mi, mu_fit.mu_s);
  if (!mi.empty()) f.mu_inner = mi.front(), f.mu_outer = mi.back();
  // the yield radius inside the wall exclusion (or the inner wall itself): every shell of the interval lies beyond it
  f.creeps_from_inner_end = !mi.empty() && mi.front() <= mu_fit.mu_s;
  const bool has_tail = std::isfinite(f.r_yield_d) || f.creeps_from_inner_end;
  const double tail_from_d = std::isfinite(f.r_yield_d) ? f.r_yield_d : -std::numeric_limits<double>::infinity();

  // the straight line in ln g between the PDE's ends, and the local solution's floor (tools/comparison.hpp)
  const double lg0 = std::log(ng.front()), lg1 = std::log(ng.back());
  auto g_line = [&](double x) { return std::exp(lg0 + (lg1 - lg0) * (x - nr.front()) / (nr.back() - nr.front())); };
  std::vector<double> gops;
  for (std::size_t k = 0; k < r.size(); ++k)
    if (flags[k] == 0 && g[k] > 0) gops.push_back(g[k]);
  std::nth_element(gops.begin(), gops.begin() + gops.size() / 2, gops.end());
  const double local_floor = gops.empty() ? 0 : kLocalFloor * gops[gops.size() / 2];
  std::vector<double> tail_r, tail_w, tail_se, tail_w_ngf;
  bool first = true;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (r[k] < nr.front() - 1e-12 || r[k] > nr.back() + 1e-12) continue;
    AnnulusShell sh;
    sh.r_d = r_d_all[k];
    sh.omega = omega[k];
    sh.omega_se = omega_se[k];
    sh.mu = mu[k];
    sh.P = P[k];
    sh.I = I[k];
    sh.g_op = g[k];
    sh.g_micro = F(phis[k]) * dv[k] / prof.fluidity_diameter(k);
    sh.g_pde = core::interpolate(nr, ng, r[k]);
    sh.g_local = core::interpolate(nr, nloc, r[k]);
    sh.omega_pde = core::interpolate(nr, w_pde, r[k]);
    sh.omega_local = core::interpolate(nr, w_loc, r[k]);
    sh.flags = static_cast<int>(flags[k]);
    const bool interior = r[k] > nr.front() + 1e-12 && r[k] < nr.back() - 1e-12;
    sh.compared = sh.flags == 0 && interior;
    const bool resolved = std::abs(sh.omega) > 3 * sh.omega_se;
    sh.in_tail = has_tail && sh.r_d > tail_from_d && resolved && (sh.flags & io::flag_wall) == 0;
    if (sh.compared) {
      if (first) f.I_inner = sh.I, first = false;
      f.pairs.op_pde.add(sh.g_op, sh.g_pde);
      f.pairs.op_micro.add(sh.g_op, sh.g_micro);
      f.pairs.pde_micro.add(sh.g_pde, sh.g_micro);
      if (!(sh.g_local > 0)) ++f.pairs.local_zero;
      if (sh.g_op > 0) f.pairs.op_local.add_log(std::log(sh.g_op / std::max(sh.g_local, local_floor)));
      f.pairs.op_line.add(sh.g_op, g_line(r[k]));
    }
    if (resolved && interior && (sh.flags & io::flag_wall) == 0) {
      f.omega_pde.add(std::abs(sh.omega_pde), std::abs(sh.omega));
      // the local omega is 0 beyond the yield radius: floored, as its g, at a hundredth of the DEM's median |omega|
      f.omega_local.add_log(std::log(std::max(std::abs(sh.omega_local), 1e-2 * std::abs(omega_end) + 1e-300) / std::abs(sh.omega)));
    }
    if (sh.in_tail) {
      tail_r.push_back(sh.r_d);
      tail_w.push_back(sh.omega);
      tail_se.push_back(sh.omega_se);
      tail_w_ngf.push_back(sh.omega_pde);
    }
    f.shells.push_back(sh);
  }
  if (has_tail) {
    f.tail_dem = fit_tail_decay(tail_r, tail_w, tail_se);
    f.tail_ngf = fit_tail_decay(tail_r, tail_w_ngf, {});
  } else {
    f.tail_dem.note = f.tail_ngf.note = "no yield radius in the interval (mu stays above mu_s)";
  }
  return f;
}

}  // namespace

AnnulusComparison compare_annuli(const std::vector<io::ProfileFile>& profiles, const rheology::MuI& mu, const rheology::Hyperbola& F, double A,
                                 const std::vector<std::vector<io::AveTimeFile>>& wall_torque_parts) {
  if (profiles.empty()) throw core::UsageError("no profiles given");
  if (!wall_torque_parts.empty() && wall_torque_parts.size() != profiles.size())
    throw core::UsageError("give the torque files of every profile's run, or of none (" + std::to_string(wall_torque_parts.size()) +
                           " for " + std::to_string(profiles.size()) + " profiles)");
  io::require_one_dimension(profiles);
  AnnulusComparison c;
  c.A = A;
  c.mu = mu;
  c.F = F;
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    c.flows.push_back(compare_annulus(profiles[i], c.mu, c.F, A));
    if (!wall_torque_parts.empty()) {
      const io::Table& t = profiles[i].table;
      if (!t.meta.find(io::key::length_z_m))
        throw core::InputError(profiles[i].source() + ": no length_z_m (the run's length along the axis, for the torque per length)");
      c.flows.back().walls = wall_torques(wall_torque_parts[i], t.meta.number(io::key::length_z_m));
    }
    c.all.merge(c.flows.back().pairs);
  }
  return c;
}

void run_annulus(const AnnulusOptions& opt, const core::Provenance& prov) {
  namespace fs = std::filesystem;
  if (opt.profiles.empty()) throw core::UsageError("no profiles given");
  if ((opt.A >= 0) == !opt.headline.empty()) throw core::UsageError("give A or a headline (where A comes from), not both");
  // each profile's torque files, their patterns expanded once
  std::vector<std::vector<std::string>> torque_files;
  for (const auto& pattern : opt.wall_torques) torque_files.push_back(dump::expand_inputs({pattern}));
  {
    io::RunFiles files{opt.profiles, {opt.output, opt.shells, opt.report}, {}};
    files.inputs.push_back(opt.parameters);
    for (const auto& run : torque_files) files.inputs.insert(files.inputs.end(), run.begin(), run.end());
    if (!opt.headline.empty()) files.inputs.push_back(opt.headline);
    if (!opt.figures.empty()) files.output_dirs.push_back({opt.figures, {".dat", ".gp", ".png", ".log"}});
    io::refuse_outputs_onto_inputs(files);
  }
  const io::ParameterFile pf = io::read_parameters(opt.parameters);
  double A = opt.A;
  std::string A_source = "given";
  if (!opt.headline.empty()) {
    const io::Parameter a = io::headline_A_of(io::read_headline(opt.headline), opt.A_family);
    A = a.value;
    A_source = a.name + " = " + core::format("%.4f", a.value) + " +- " + core::format("%.4f", a.standard_error) + " of " + opt.headline;
  }
  std::vector<io::ProfileFile> profiles;
  for (const auto& p : opt.profiles) profiles.push_back(io::read_profile(p));
  std::vector<std::vector<io::AveTimeFile>> torques;
  for (const auto& run : torque_files) {
    torques.emplace_back();
    for (const auto& f : run) torques.back().push_back(io::read_ave_time(f));
  }
  AnnulusComparison c = compare_annuli(profiles, rheology::mu_i_from(pf), rheology::hyperbola_from(pf), A, torques);
  c.parameters_source = pf.source;
  c.A_source = A_source;
  io::OutputSet outputs;  // the tables, report and figures together or none
  std::string report = annulus_report(c);
  if (!opt.figures.empty()) {
    const std::string staging = outputs.stage_directory(opt.figures);
    report += "\n## Figures\n\n";
    for (const auto& p : write_annulus_figures(c, staging)) report += "- `" + (fs::path(opt.figures) / fs::path(p).filename()).string() + "`\n";
  }
  io::write_table(opt.output, annulus_summary_table(c), prov);
  if (!opt.shells.empty()) io::write_table(opt.shells, annulus_shells_table(c), prov);
  if (!opt.report.empty()) io::write_text_output(opt.report, report);
  outputs.commit();
}

}  // namespace ngf::tools

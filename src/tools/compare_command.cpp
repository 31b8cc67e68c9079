#include "tools/compare_command.hpp"
#include "io/metadata_keys.hpp"
#include "io/file_identity.hpp"
#include "io/comparison_summary.hpp"
#include "io/headline_format.hpp"
#include "tools/comparison.hpp"
#include "pde/a_scan.hpp"
#include "rheology/cross_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>
#include <optional>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "core/process.hpp"
#include "io/atomic_file.hpp"
#include "io/figure_data.hpp"
#include "averaging/equilibrium.hpp"
#include "io/header.hpp"
#include "io/parameters.hpp"
#include "io/pde_format.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "pde/profile_problem.hpp"
#include "rheology/laws.hpp"
#include "rheology/points.hpp"

namespace ngf::tools {

namespace fs = std::filesystem;


Comparison compare_flows(std::vector<io::ProfileFile> profiles, const io::ParameterFile& pf,
                         const std::vector<io::PdeFile>& pde_files, const CompareSettings& opt,
                         const core::ProgressFn& progress) {
  if (!profiles.empty()) io::require_one_dimension(profiles);
  Comparison c;
  c.settings = opt;
  c.parameters_source = pf.source;
  const rheology::Hyperbola F = rheology::hyperbola_from(pf);
  c.F = F;
  // the PDE of a profile with the fitted mu(I) at amplitude A: the default interval (the unflagged
  // span, Dirichlet g_op at its ends) and solver
  const rheology::MuI mu_fit = rheology::mu_i_from(pf);
  c.mu_fit = mu_fit;
  auto solve_at = [&](const io::ProfileFile& prof, double A) {
    return pde::solve_profile(prof, pde::material_from(mu_fit, A, prof.rho_s()), pde::Interval{}, pde::SolveOptions{});
  };

  // PDE solutions given as files, by flow: each of a flow among the profiles, one per flow, made with the
  // parameters given here (a solution of another flow, or of another mu(I) or A, is refused: used or
  // ignored, it would be a silent wrong answer)
  std::map<std::string, const io::PdeFile*> given;
  std::map<std::string, std::string> profile_of;
  for (const auto& prof : profiles) profile_of.emplace(prof.flow(), prof.table.source);
  const double mu_2_fit = mu_fit.mu_2(), b_fit = mu_fit.b();
  for (const auto& t : pde_files) {
    if (!profile_of.count(t.flow()))
      throw core::InputError(t.source() + ": a PDE solution of flow '" + t.flow() + "', which none of the profiles is");
    if (!given.emplace(t.flow(), &t).second)
      throw core::InputError(t.source() + ": a second PDE solution of flow '" + t.flow() + "' (the first: " +
                             given.at(t.flow())->source() + ")");
    auto differs = [](double a, double b) { return a != b && !(std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b))); };
    for (const auto& [name, there, here] : {std::tuple{io::param::mu_s, t.mu_s(), mu_fit.mu_s}, std::tuple{io::param::mu_2, t.mu_2(), mu_2_fit},
                                            std::tuple{io::param::b, t.b(), b_fit}, std::tuple{"A", t.A(), opt.A}})
      if (differs(there, here))
        throw core::InputError(t.source() + ": solved with " + name + " = " + core::shortest(there) + ", not the " +
                               core::shortest(here) + " given here (" + (std::string(name) == "A" ? "the comparison's A" : pf.source) +
                               "): solve it again with these parameters, or leave it out");
  }

  auto& flows = c.flows;
  std::vector<std::optional<io::ProfileFile>> kept;  // per flow with an A profile: to solve again at the fitted A
  auto& points = c.points;
  std::string& points_problem = c.points_problem;
  core::Progress pr;
  pr.items_total = static_cast<std::int64_t>(profiles.size());
  pr.unit = "flows";
  for (io::ProfileFile& prof : profiles) {
    if (progress) progress(pr);
    ++pr.items_done;
    const io::Table& t = prof.table;
    try {
      points.push_back(rheology::flow_points(prof, static_cast<int>(points.size())));
    } catch (const core::InputError& e) {  // this flow gives no points to the cross-validation
      points.push_back(rheology::Flow{});
      points_problem += std::string(points_problem.empty() ? "" : "; ") + e.what();
    }
    FlowResult fr;
    fr.source = t.source;
    fr.name = prof.flow();
    fr.family = prof.family();
    const double d = prof.d(), rho_s = prof.rho_s();
    using namespace io;
    const auto &z = prof.z(), &flags = prof.flags(), &g = prof.value(q_fluidity), &phis = prof.value(q_packing_fraction_smoothed),
               &dv = prof.value(q_velocity_fluctuation),
               &gn = prof.value(q_normalized_fluidity);
    // the PDE: from a file, or solved here with the fitted mu(I); a flow without 3 unflagged layers
    // (too little strain, say) has nothing to compare
    std::vector<double> nz, ng, nloc;
    const auto unflagged = std::count(flags.begin(), flags.end(), 0.0);
    if (unflagged < 3) {
      fr.pde_source = "none: " + std::to_string(unflagged) + " unflagged layers";
      flows.push_back(std::move(fr));
      kept.emplace_back();
      continue;
    }
    if (auto it = given.find(fr.name); it != given.end()) {
      nz = it->second->column(io::pde_z);
      ng = it->second->column(io::pde_fluidity);
      fr.v_pde = it->second->column(io::pde_velocity);
      fr.v_dem = it->second->column(io::pde_velocity_dem);
      nloc = it->second->column(io::pde_fluidity_local);
      fr.pde_source = it->second->source();
    } else {
      const pde::ProfileSolution ps = solve_at(prof, opt.A);
      nz = ps.problem.z;
      ng = ps.solution.g;
      fr.v_pde = ps.velocity_pde;
      fr.v_dem = ps.velocity_dem;
      nloc = ps.solution.g_local;
      fr.pde_source = "solved here (A = " + core::shortest(opt.A) + ", " + ps.solution.log + ")";
    }
    // what bounds the PDE interval at each end: the wall exclusion, or the edge of the span the strain
    // rule (or the grain count) accepts
    {
      auto bound = [&](double zz, int step) {
        std::size_t r = 0;
        while (r + 1 < t.rows() && z[r] < zz - 1e-12) ++r;
        const long nb = static_cast<long>(r) + step;
        if (nb < 0 || nb >= static_cast<long>(t.rows())) return std::string("the last layer");
        const unsigned fl = static_cast<unsigned>(flags[static_cast<std::size_t>(nb)]);
        return std::string(fl & io::flag_wall ? "wall" : fl & io::flag_strain ? "strain edge" : fl & io::flag_grains ? "grain-count edge" : "unflagged");
      };
      fr.interval_text = core::format("%.2f", nz.front() / d) + "-" + core::format("%.2f", nz.back() / d) + " d (bottom: " +
                    bound(nz.front(), -1) + ", top: " + bound(nz.back(), +1) + ")";
    }
    // the straight line in ln g between the PDE's boundary values (its Dirichlet ends)
    const double z0 = nz.front(), z1 = nz.back(), lg0 = std::log(ng.front()), lg1 = std::log(ng.back());
    auto g_line = [&](double zz) { return std::exp(lg0 + (lg1 - lg0) * (zz - z0) / (z1 - z0)); };
    std::vector<double> gops;
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (flags[r] == 0 && g[r] > 0) gops.push_back(g[r]);
    std::nth_element(gops.begin(), gops.begin() + gops.size() / 2, gops.end());
    const double local_floor = gops.empty() ? 0 : kLocalFloor * gops[gops.size() / 2];
    // interior: a layer at the interval's ends carries the boundary value itself (no error by construction)
    auto interior = [&](double zz) { return zz > z0 + 1e-12 && zz < z1 - 1e-12; };
    // the A profile (always solved here, from the profile and the fitted mu(I))
    if (opt.a_profile) {
      try {
        fr.a_profile = pde::scan_A(prof, mu_fit, pde::AGrid{opt.a_min, opt.a_max, opt.a_step}, local_floor);
        fr.a_profile.finish();
      } catch (const core::Error& e) {  // this flow has no A profile (named in the report)
        fr.a_profile = AProfile{};
        fr.a_profile_failure = e.what();
      }
    }
    for (double x : nz) fr.node_z_d.push_back(x / d);
    fr.node_g = ng;
    double vscale = 0, vs2 = 0;
    for (std::size_t i = 0; i < fr.v_dem.size(); ++i) {
      vscale = std::max(vscale, std::abs(fr.v_dem[i]));
      vs2 += (fr.v_pde[i] - fr.v_dem[i]) * (fr.v_pde[i] - fr.v_dem[i]);
    }
    fr.velocity_rel_rms = vscale > 0 && !fr.v_dem.empty() ? std::sqrt(vs2 / fr.v_dem.size()) / vscale : 0.0;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (z[r] < nz.front() - 1e-12 || z[r] > nz.back() + 1e-12) continue;
      const double dl = prof.fluidity_diameter(r);  // the d of g d/dv
      Layer L{z[r] / d, g[r], core::interpolate(nz, ng, z[r]), F(phis[r]) * dv[r] / dl, phis[r], gn[r], dv[r] / dl};
      fr.interval.push_back(L);
      fr.interval_flags.push_back(static_cast<int>(flags[r]));
      if (flags[r] != 0 || !interior(z[r])) continue;
      fr.layers.push_back(L);
      fr.pairs.op_pde.add(L.g_op, L.g_pde);
      fr.pairs.op_micro.add(L.g_op, L.g_micro);
      fr.pairs.pde_micro.add(L.g_pde, L.g_micro);
      const double gl = nloc.empty() ? 0 : core::interpolate(nz, nloc, z[r]);
      if (!(gl > 0)) ++fr.pairs.local_zero;
      if (L.g_op > 0) fr.pairs.op_local.add_log(std::log(L.g_op / std::max(gl, local_floor)));
      fr.pairs.op_line.add(L.g_op, g_line(z[r]));
    }
    // figure data: stresses with the equilibrium predictions
    const std::string* gs = t.meta.find(io::key::gravity_m_per_s2);
    const auto G = gs ? io::parse_vector3(*gs, t.source + ": gravity_m_per_s2") : std::array<double, 3>{0, 0, 0};
    const double w = prof.layer_width();
    const auto &phi = prof.value(q_packing_fraction), &szz = prof.value(q_stress_zz), &sxz = prof.value(q_stress_xz);
    const double Czz = t.meta.find("equilibrium_zz_constant_Pa") ? t.meta.number("equilibrium_zz_constant_Pa") : 0;
    const double Cxz = t.meta.find("equilibrium_xz_constant_Pa") ? t.meta.number("equilibrium_xz_constant_Pa") : 0;
    fr.szz_pred = averaging::predicted_stress(phi, w, rho_s, G[2], Czz);
    fr.sxz_pred = averaging::predicted_stress(phi, w, rho_s, G[0], Cxz);
    for (std::size_t r = 0; r < t.rows(); ++r) {
      fr.all_z_d.push_back(z[r] / d);
      fr.flags.push_back(static_cast<int>(flags[r]));
      fr.szz.push_back(szz[r]);
      fr.sxz.push_back(sxz[r]);
    }
    kept.emplace_back(opt.a_profile && fr.a_profile_failure.empty() ? std::optional<io::ProfileFile>(prof) : std::nullopt);
    flows.push_back(std::move(fr));
  }

  // ---------------------------------------------------------------- families, A, cross-validation
  auto& fam = c.fam;
  auto& all = c.all;
  auto& fam_A = c.fam_A;
  auto& all_A = c.all_A;
  for (const auto& f : flows) {
    fam[f.family].merge(f.pairs);
    all.merge(f.pairs);
    if (!f.a_profile.A.empty() && f.a_profile.layers > 0) {
      fam_A[f.family].add(f.a_profile);
      all_A.add(f.a_profile);
    }
  }
  for (auto& a : fam_A) a.finish();
  all_A.finish();
  // the comparison again at the overall best-fit A
  auto& fam_fitted = c.fam_fitted;
  auto& all_fitted = c.all_fitted;
  if (std::isfinite(all_A.best))
    for (std::size_t i = 0; i < flows.size(); ++i) {
      if (!kept[i]) continue;
      const io::ProfileFile& prof = *kept[i];
      const pde::ProfileSolution ps = solve_at(prof, all_A.best);
      const auto &z = prof.z(), &flags = prof.flags(), &g = prof.value(io::q_fluidity);
      const double z0 = ps.problem.z.front(), z1 = ps.problem.z.back();
      for (std::size_t r = 0; r < prof.rows(); ++r)
        if (flags[r] == 0 && z[r] > z0 + 1e-12 && z[r] < z1 - 1e-12)
          flows[i].op_pde_fitted_A.add(g[r], core::interpolate(ps.problem.z, ps.solution.g, z[r]));
      fam_fitted[flows[i].family].merge(flows[i].op_pde_fitted_A);
      all_fitted.merge(flows[i].op_pde_fitted_A);
    }
  // cross-validated F: fitted as ngf-fit does (both branches, intrinsic scatter, the data choose) without
  // one family, or without one flow, and g_micro predicted for the layers left out
  auto &fam_cv_family = c.fam_cv_family, &fam_cv_flow = c.fam_cv_flow;
  auto &all_cv_family = c.all_cv_family, &all_cv_flow = c.all_cv_flow;
  std::string& cv_notes = c.cv_notes;
  {
    auto fit_without = [&](auto&& leave_out) { return rheology::fit_F_without(points, leave_out, cv_notes); };
    for (int k = 0; k < 4; ++k) {
      bool any = false;
      for (const auto& f : flows) any = any || (f.family == k && !f.layers.empty());
      if (!any) continue;
      const auto Fk = fit_without([&](std::size_t i) { return flows[i].family == k; });
      if (!Fk) continue;
      for (const auto& f : flows)
        if (f.family == k)
          for (const auto& L : f.layers) fam_cv_family[k].add(L.g_op, (*Fk)(L.phi) * L.dv_over_d);
      all_cv_family.merge(fam_cv_family[k]);
    }
    for (std::size_t j = 0; j < flows.size(); ++j) {
      if (flows[j].layers.empty()) continue;
      const auto Fj = fit_without([&](std::size_t i) { return i == j; });
      if (!Fj) continue;
      LogStats st;
      for (const auto& L : flows[j].layers) st.add(L.g_op, (*Fj)(L.phi) * L.dv_over_d);
      fam_cv_flow[flows[j].family].merge(st);
      all_cv_flow.merge(st);
    }
  }

  if (opt.max_log_error > 0)
    for (const auto& [name, s] : {std::pair{"op vs pde", &all.op_pde}, std::pair{"op vs micro", &all.op_micro},
                                  std::pair{"pde vs micro", &all.pde_micro}})
      if (s->n && s->rms() > opt.max_log_error) {
        c.pass = false;
        c.failure += std::string(c.failure.empty() ? "" : "; ") + name + ": RMS |ln| " + core::format("%.3f", s->rms()) +
                     " > " + core::format("%.3f", opt.max_log_error);
      }
  return c;
}

CompareSummary run_compare(const CompareOptions& opt, const core::Provenance& prov,
                           const core::ProgressFn& progress) {
  if (opt.profiles.empty()) throw core::UsageError("no profiles given");
  if (opt.parameters.empty()) throw core::UsageError("no parameter file (ngf-fit's output) given");
  {
    io::RunFiles files{opt.profiles, {opt.output, opt.report, opt.headline}, {}};
    files.inputs.push_back(opt.parameters);
    files.inputs.insert(files.inputs.end(), opt.pde.begin(), opt.pde.end());
    if (!opt.figures.empty()) files.output_dirs.push_back({opt.figures, figure_endings()});
    io::refuse_outputs_onto_inputs(files);
  }
  const io::ParameterFile pf = io::read_parameters(opt.parameters);
  std::vector<io::ProfileFile> profiles;
  for (const auto& path : opt.profiles) {
    profiles.push_back(io::read_profile(path));
    io::require_planar(profiles.back(), "the comparison with the PDE in z");
    if (opt.grain_size) profiles.back().use_grain_size(*opt.grain_size);
  }
  std::vector<io::PdeFile> pde;
  for (const auto& p : opt.pde) pde.push_back(io::read_pde(p));
  CompareSettings settings;
  settings.A = opt.A;
  settings.a_profile = opt.a_profile;
  settings.a_min = opt.a_min;
  if (opt.a_profile && !(opt.a_max > opt.a_min))
    throw core::UsageError("the A scan needs its largest A above its smallest (" + core::shortest(opt.a_min) + " to " +
                           core::shortest(opt.a_max) + ")");
  settings.a_max = opt.a_max;
  settings.a_step = opt.a_step;
  settings.max_log_error = opt.max_log_error;

  const Comparison c = compare_flows(std::move(profiles), pf, pde, settings, progress);

  CompareSummary sum;
  sum.pass = c.pass;
  sum.failure = c.failure;
  sum.report = comparison_report(c);
  io::OutputSet outputs;  // the summary, report, headline and figures together or none
  if (!opt.figures.empty()) {
    const fs::path staging = outputs.stage_directory(opt.figures);
    for (const auto& p : write_figures(c, staging.string()))  // named by where they will be
      sum.figures.push_back((fs::path(opt.figures) / fs::path(p).filename()).string());
    sum.report += "\n## Figures\n\n";
    for (const auto& p : sum.figures) sum.report += "- `" + p + "`\n";
  }
  io::write_table(opt.output, summary_table(c), prov);
  if (!opt.report.empty()) io::write_text_output(opt.report, sum.report);
  if (!opt.headline.empty()) io::write_headline(opt.headline, headline_table(c, pf), opt.label, prov);
  outputs.commit();
  return sum;
}

}  // namespace ngf::tools

// ngf-fit's renderers: the parameter file, the Markdown report and the collapse table of the fitted laws.
#include "tools/fit_command.hpp"
#include "io/file_identity.hpp"
#include "tools/fitted_laws.hpp"

#include "rheology/collapses.hpp"
#include "rheology/points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <map>
#include <memory>

#include "core/error.hpp"
#include "core/number.hpp"
#include "core/format.hpp"
#include "io/atomic_file.hpp"
#include "io/header.hpp"
#include "io/parameters.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "rheology/laws.hpp"

namespace ngf::tools {

using namespace ngf::rheology;  // the tool of this part of the library

namespace {
using core::joined;

// the 95 % bound on w of a branch fitted at the corner limit
std::string w_upper_text(const rheology::HyperbolaBranches::Branch& b, const char* fmt) {
  return "w < " + (std::isfinite(b.w_upper) ? core::format(fmt, b.w_upper) : std::string("the data's span in phi")) + " at 95 %";
}

// F per family, each family against the others' F at equal Phi (binned), and the ln I dependence
std::string family_report(const rheology::FamilyComparison& c, const std::optional<rheology::LnIDependence>& all,
                          const std::vector<std::pair<io::FlowFamily, std::optional<rheology::LnIDependence>>>& per) {
  auto gm = [](const rheology::GroupedMean& g) {
    return core::format("%+.3f", g.mean) + (g.points >= 2 ? " ± " + core::format("%.3f", g.se) : std::string()) + " (" +
           std::to_string(g.points) + " points, " + std::to_string(g.flows) + " flows)";
  };
  std::string rep = "## F per family, and each family against the others' F at equal Φ\n\n"
                    "| family | points | Φ range | F0 | Φ* | w | c | branch | zero |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& f : c.fits) {
    rep += std::string("| ") + io::family_name(f.family) + " | " + std::to_string(f.points) + " | " + core::format("%.4f", f.phi_min) +
           "–" + core::format("%.4f", f.phi_max) + " | ";
    if (!f.ok) {
      rep += "not fitted: " + f.error + " | | | | | |\n";
      continue;
    }
    const double z = f.law.zero();
    rep += core::format("%.3f", f.law.F0) + " | " + core::format("%.4f", f.law.phi_star) + " | " + core::format("%.4f", f.law.w) +
           " | " + core::format("%.4f", f.law.c) + " | " + (f.law.branch < 0 ? "−sqrt" : "+sqrt") + " | " +
           (!std::isfinite(z) ? std::string("none") : z > f.phi_max ? "> " + core::format("%.4f", f.phi_max) + " (beyond its data)"
                                                                    : core::format("%.4f", z)) + " |\n";
  }
  rep += "\nln(g·d/δv / F_other(Φ)) of each family's points against another family's F, where that family has data "
         "(error: the standard error across flows, the independent units):\n\n"
         "| family | against F of | all | by Φ bin |\n|---|---|---|---|\n";
  for (const auto& r : c.residuals) {
    std::string bins;
    for (const auto& b : r.bins)
      bins += (bins.empty() ? "" : "; ") + core::format("%.2f", b.phi_lo) + "–" + core::format("%.2f", b.phi_hi) + ": " +
              core::format("%+.3f", b.residual.mean) +
              (b.residual.points >= 2 ? " ± " + core::format("%.3f", b.residual.se) : std::string()) + " (" +
              std::to_string(b.residual.points) + ")";
    rep += std::string("| ") + io::family_name(r.family) + " | " + io::family_name(r.against) + " | " + gm(r.overall) +
           " | " + bins + " |\n";
  }
  auto slope = [](const std::optional<rheology::LnIDependence>& d) {
    if (!d) return std::string("too few points");
    return core::format("%+.3f", d->slope) + " ± " + core::format("%.3f", d->se) + " (residuals), ± " +
           core::format("%.3f", d->se_jackknife) + " (delete-one-flow jackknife); " + std::to_string(d->points) + " points in " +
           std::to_string(d->bins) + " Φ bins of 0.005, " + std::to_string(d->flows) + " flows";
  };
  rep += "\nThe partial dependence of ln(g·d/δv) on ln I at fixed Φ (within-bin least squares; 0 if g·d/δv is a function "
         "of Φ alone):\n\n| points | d ln(g·d/δv) / d ln I |\n|---|---|\n| all | " + slope(all) + " |\n";
  for (const auto& [fam, d] : per) rep += std::string("| ") + io::family_name(fam) + " | " + slope(d) + " |\n";
  return rep + "\n";
}

std::string rms_row(const std::string& name, const LogRms& r) {
  std::string s = "| " + name;
  for (int k : {4, 0, 1, 2}) s += " | " + (r.n[k] ? core::format("%.3f", r.rms[k]) + " (" + std::to_string(r.n[k]) + ")" : "—");
  return s + " |\n";
}

}  // namespace

// "; minus: 3 flowing points beyond its zero (...)" for each fitted branch that puts any there
std::string beyond_zero_text(const FFit& F) {
  std::string t;
  for (std::size_t k = 0; k < F.beyond_zero.size(); ++k)
    if (F.beyond_zero[k] && std::isfinite(F.ln_rms[k]))
      t += std::string("; ") + (F.branches.branches[k].sign < 0 ? "minus" : "plus") + ": " + std::to_string(F.beyond_zero[k]) +
           " flowing points beyond its zero (left out of its RMS; the fewer such points wins first)";
  return t;
}

io::ParameterFile parameter_file(const FittedLaws& L) {
  io::ParameterFile pf;
  pf.meta.set("profiles", std::to_string(L.flows.size()));
  for (std::size_t i = 0; i < L.flows.size(); ++i)
    pf.meta.set("flow_" + std::to_string(i), L.flows[i].name + " (" + io::family_name(L.flows[i].family) + ", " +
                                                 std::to_string(L.flows[i].layers.size()) + " unflagged layers)");
  auto add = [&](const std::string& n, double v, double e) { pf.parameters.push_back({n, v, e, "1"}); };
  if (L.mu) {
    const FitResult& r = L.mu->fit.r;
    const MuI pm = paper_mu_i;
    add(io::param::mu_s, r.p[0], r.se[0]);
    if (L.mu->law.linear()) {
      add(io::param::b, L.mu->law.b(), L.mu->b_se);
      add(io::param::covariance(io::param::mu_s, io::param::b), scaled_cov(r, 0, 1), 0);
      pf.meta.set(rheology::mu_form_key, std::string(rheology::mu_form_linear) +
                                             ": mu = mu_s + b I; delta_mu, I0 and mu_2 undetermined (" + L.mu->linear_reason +
                                             "); the later tools take the form's linear limit (mu_2 infinite)");
    } else {
      add(io::param::delta_mu, r.p[1], r.se[1]);
      add(io::param::I0, r.p[2], r.se[2]);
      add(io::param::mu_2, L.mu->law.mu_2(), L.mu->mu_2_se);
      add(io::param::b, L.mu->law.b(), L.mu->b_se);
      const char* names[] = {io::param::mu_s, io::param::delta_mu, io::param::I0};
      for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) add(io::param::covariance(names[a], names[b]), scaled_cov(r, a, b), 0);
      pf.meta.set(rheology::mu_form_key, "mu_s + delta_mu / (I0/I + 1)");
    }
    pf.meta.set("mu_points", std::to_string(r.points) + " (" + to_string(L.settings.mu_points) + ", families " +
                                 joined(L.settings.mu_families) + ")");
    if (const auto& s = L.mu->small_I) {
      add("mu_small_I_slope", s->slope, s->slope_se);
      add("mu_small_I_intercept", s->intercept, s->intercept_se);
      pf.meta.set("mu_small_I_points", std::to_string(s->points) + " (I <= " + core::shortest(L.settings.mu_small_I_max) + ")");
    }
    pf.meta.set("mu_chi2_per_dof", core::shortest(r.chi2_per_dof()));
    pf.meta.set("mu_scatter_rel", core::shortest(L.mu->fit.eps));
    pf.meta.set("mu_paper", "mu_s = " + core::format("%.4g", pm.mu_s) + ", mu_2 = " + core::format("%.3g", pm.mu_2()) +
                                ", b = " + core::format("%.4g", pm.b()) + ", I0 = " + core::format("%.3g", pm.I0));
  }
  if (L.F) {
    const auto& best = L.F->branches.branches[L.F->best];
    const FitResult& r = best.fit.r;
    const Hyperbola& h = L.F->law;
    const Hyperbola ph = paper_hyperbola;
    add(io::param::F0, h.F0, r.se[0]);
    add(io::param::F_phi_star, h.phi_star, r.se[1]);
    add(io::param::F_w, h.w, r.se[2]);
    add(io::param::F_c, h.c, r.se[3]);
    add(io::param::F_branch, best.sign, 0);
    if (std::isfinite(L.F->zero)) add(io::param::F_zero_phi, L.F->zero, L.F->zero_se);
    const auto& z = L.F->zero_check;
    if (!L.F->one_sided.empty()) {
      pf.meta.set("F_undetermined", "F0 and F_phi_star: " + L.F->one_sided + "; the rows give the fitted curve, "
                                    "which the later tools use over the data's range");
      add("F_slope_over_data", L.F->slope, L.F->slope_se);
    }
    add("F_zero_beyond_data", z.beyond_data ? 1 : 0, 0);
    add("F_densest_phi", z.densest_phi, 0);
    add("F_at_densest_phi", z.densest_gn, z.densest_gn_se);
    pf.meta.set("F_zero", z.beyond_data
                              ? "beyond the data: the densest points (phi >= " + core::format("%.4f", z.densest_phi - 0.005) +
                                    ") have g d/dv = " + core::format("%.3f", z.densest_gn) + " +- " +
                                    core::format("%.3f", z.densest_gn_se) + "; the zero is a bound, phi_0 > " +
                                    core::format("%.4f", z.densest_phi) + " (F_zero_phi is the fit's extrapolation)"
                              : "inside the data (F_zero_phi below the densest phi " + core::format("%.4f", z.densest_phi) + ")");
    for (std::size_t k = 0; k < L.F->branches.branches.size(); ++k)  // (a branch that failed to fit has none)
      if (std::isfinite(L.F->ln_rms[k]))
        add(std::string("F_ln_rms_") + (L.F->branches.branches[k].sign < 0 ? "minus" : "plus"), L.F->ln_rms[k], 0);
    if (L.F->branch_by_ln_rms) {  // (0: no branch has one)
      add("F_branch_by_ln_rms", L.F->branch_by_ln_rms, 0);
      pf.meta.set("F_branch_criteria", std::string("intrinsic scatter: ") + (L.F->branch_by_scatter() < 0 ? "minus" : "plus") +
                                           " (used); RMS of ln residuals: " + (L.F->branch_by_ln_rms < 0 ? "minus" : "plus") +
                                           (L.F->branch_by_scatter() == L.F->branch_by_ln_rms ? " (agree)" : " (disagree)") +
                                           (L.F->branches.branches.size() > 1 && !L.F->branches.branches[1 - L.F->best].ok
                                                ? "; the other branch failed to fit" : "") +
                                           beyond_zero_text(*L.F));
    }
    if (z.dense.points) add("F_mean_gn_dense", z.dense.mean, z.dense.se);
    pf.meta.set("F_mean_gn_dense", "the mean g d/dv of the " + std::to_string(z.dense.points) + " points (" +
                                       std::to_string(z.dense.flows) + " flows) with phi >= " +
                                       core::shortest(L.settings.F_dense_phi) + ", standard error across flows");
    for (const auto& r : L.F->families.residuals) {
      const std::string n = std::string("F_offset_") + io::family_name(r.family) + "_vs_" + io::family_name(r.against);
      add(n, r.overall.mean, r.overall.se);
      if (r.window.points) add(n + "_window", r.window.mean, r.window.se);
    }
    pf.meta.set("F_offset", "F_offset_A_vs_B: the mean ln(g d/dv / F_B(phi)) of family A's points where B has data "
                            "(F_B: F fitted to B alone), standard error across flows; _window: phi in " +
                                core::shortest(L.settings.F_offset_window_lo) + "-" + core::shortest(L.settings.F_offset_window_hi));
    if (const auto& d = L.F->ln_I) add("F_lnI_slope", d->slope, std::max(d->se, d->se_jackknife));
    for (const auto& [fam, d] : L.F->ln_I_family)
      if (d) add(std::string("F_lnI_slope_") + io::family_name(fam), d->slope, std::max(d->se, d->se_jackknife));
    const char* names[] = {io::param::F0, io::param::F_phi_star, io::param::F_w, io::param::F_c};
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) add(io::param::covariance(names[a], names[b]), scaled_cov(r, a, b), 0);
    pf.meta.set("F_form", "F0 + [-(phi - phi_star) + F_branch sqrt((phi - phi_star)^2 + F_w^2)] / F_c");
    pf.meta.set("F_branch_chosen", best.sign < 0 ? "minus (-sqrt)" : "plus (+sqrt)");
    if (best.w_at_bound)
      pf.meta.set("F_w_bound", "w at its bound 0 (the data want a sharp corner at phi_star; F_w's error and covariances 0); " +
                                   w_upper_text(best, "%.4g") + " (profile chi^2)");
    pf.meta.set("F_points", std::to_string(r.points));
    pf.meta.set("F_chi2_per_dof", core::shortest(r.chi2_per_dof()));
    pf.meta.set("F_scatter_rel", core::shortest(best.fit.eps));
    pf.meta.set("F_paper", "F0 = " + core::format("%.1f", ph.F0) + ", phi_star = " + core::format("%.2f", ph.phi_star) +
                               ", w^2 = " + core::format("%.3g", ph.w * ph.w) + ", c = " + core::format("%.3g", ph.c) +
                               ", branch minus");
    add("power_law_A", L.F->collapses.power_law_A, 0);
  }
  return pf;
}

namespace {
// the report's mu(I) section
std::string mu_report(const FittedLaws& L) {
  const FitSettings& opt = L.settings;
  auto list = [](const std::vector<std::string>& v) { return joined(v, ", "); };
  std::string rep;
  const FitResult& r = L.mu->fit.r;
  const MuI pm = paper_mu_i;
  if (!L.beyond_mu_range.empty())
    rep += "μ(I) points beyond the paper's range, I > " + core::shortest(opt.mu_max_I) + " (not used): " +
           list(L.beyond_mu_range) + ".\n\n";
  rep += "## μ(I) = μs + Δμ/(I0/I + 1)\n\n" + std::to_string(r.points) + " points (" + to_string(opt.mu_points) +
         ", families " + joined(opt.mu_families) + "), " + std::to_string(r.iterations) +
         " iterations, χ²/dof = " + core::format("%.3g", r.chi2_per_dof()) + " with an intrinsic scatter of " +
         core::format("%.3g", 100 * L.mu->fit.eps) + " % of μ added to the standard errors.\n\n| parameter | fit | paper |\n|---|---|---|\n";
  rep += "| μs | " + core::format("%.4f", r.p[0]) + " ± " + core::format("%.4f", r.se[0]) + " | " + core::format("%.4g", pm.mu_s) + " |\n";
  if (L.mu->law.linear()) {
    rep += "| μ2 | undetermined | " + core::format("%.3g", pm.mu_2()) + " |\n| I0 | undetermined | " + core::format("%.3g", pm.I0) + " |\n";
  } else {
    rep += "| μ2 | " + core::format("%.4f", L.mu->law.mu_2()) + " ± " + core::format("%.4f", L.mu->mu_2_se) + " | " + core::format("%.3g", pm.mu_2()) + " |\n";
    rep += "| I0 | " + core::format("%.4f", r.p[2]) + " ± " + core::format("%.4f", r.se[2]) + " | " + core::format("%.3g", pm.I0) + " |\n";
  }
  rep += "| b = Δμ/I0 | " + core::format("%.4f", L.mu->law.b()) + " ± " + core::format("%.4f", L.mu->b_se) + " | " + core::format("%.4g", pm.b()) + " |\n\n";
  if (L.mu->law.linear())
    rep += "**The form is degenerate on these data** (" + L.mu->linear_reason + "): they determine μs and the slope b only, "
           "and its linear limit μ = μs + b I was fitted. Δμ, I0 and μ2 are undetermined; the PDE takes the limit "
           "(μ2 → ∞ at fixed b). Longer or faster flows reach the curvature; the strict fit refuses such data.\n\n";
  // b without the form, and each point against the fit and the paper: where a b off the paper's comes from
  const std::string small_max = core::shortest(opt.mu_small_I_max);
  if (const auto& s = L.mu->small_I)
    rep += "b measured without the form: the weighted line through the " + std::to_string(s->points) +
           " points with I ≤ " + small_max + " has slope " + core::format("%.3f", s->slope) + " ± " +
           core::format("%.3f", s->slope_se) + " and intercept " + core::format("%.4f", s->intercept) + " ± " +
           core::format("%.4f", s->intercept_se) +
           " (μ = μs + b I + O(I²): the slope at I → 0 is b, the intercept μs).\n\n";
  else
    rep += "b measured without the form: none (" + L.mu->small_I_problem + "; points with I ≤ " + small_max + ").\n\n";
  const Dataset& d = L.mu->data;
  if (d.size() <= 40) {
    rep += "| point | I | μ | μ − fit | μ − paper |\n|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < d.size(); ++i) {
      const double se = d.sigma_y[i], rf = d.y[i] - L.mu->law(d.x[i]), rp = d.y[i] - pm(d.x[i]);
      rep += "| " + L.mu->data_flow[i] + " | " + core::format("%.3g", d.x[i]) + " | " + core::format("%.4f", d.y[i]) +
             " ± " + core::format("%.4f", se) + " | " + core::format("%+.4f", rf) + " (" + core::format("%+.1f", rf / se) +
             " σ) | " + core::format("%+.4f", rp) + " (" + core::format("%+.1f", rp / se) + " σ) |\n";
    }
    rep += "\n";
  }
  return rep;
}

// the F(Phi) section: the branches, the parameters, the zero and the dense end, the families
std::string F_report(const FittedLaws& L) {
  std::string rep;
  const auto& best = L.F->branches.branches[L.F->best];
  const FitResult& r = best.fit.r;
  const Hyperbola& h = L.F->law;
  const Hyperbola ph = paper_hyperbola;
  rep += "## F(Φ) = F0 + [−(Φ−Φ*) ± sqrt((Φ−Φ*)² + w²)]/c\n\n" + std::to_string(r.points) +
         " points (planar flows: one bulk point each; other flows: every unflagged layer). ";
  for (const auto& b : L.F->branches.branches) {
    rep += std::string(b.sign < 0 ? "−sqrt" : "+sqrt") + " branch: ";
    if (b.ok)
      rep += "χ²/dof " + core::format("%.3g", b.fit.r.chi2_per_dof()) + " with intrinsic scatter " +
             core::format("%.3g", 100 * b.fit.eps) + " %" + (b.w_at_bound ? ", w at its bound 0 (a sharp corner)" : "") + ". ";
    else
      rep += "failed (" + b.error + "). ";
  }
  auto branch_name = [](int sign) { return std::string(sign < 0 ? "−sqrt" : "+sqrt"); };
  rep += "The data choose the **" + branch_name(best.sign) + "** branch by the smaller intrinsic scatter (the fit used below)";
  std::string rms_text;
  for (std::size_t k = 0; k < L.F->branches.branches.size(); ++k)
    if (std::isfinite(L.F->ln_rms[k]))
      rms_text += (rms_text.empty() ? "" : ", ") + branch_name(L.F->branches.branches[k].sign) + " " +
                  core::format("%.3f", L.F->ln_rms[k]) +
                  (k < L.F->beyond_zero.size() && L.F->beyond_zero[k]
                       ? " with " + std::to_string(L.F->beyond_zero[k]) + " flowing points beyond its zero left out"
                       : "");
  if (!L.F->branch_by_ln_rms)
    rep += "; no branch has an RMS of ln residuals";
  else
    rep += "; by the RMS of ln residuals (" + rms_text + (beyond_zero_text(*L.F).empty() ? "" : "; fewer points beyond a zero win first") + ") the **" + branch_name(L.F->branch_by_ln_rms) + "** branch" +
           (L.F->branch_by_ln_rms == L.F->branch_by_scatter() ? ": the criteria agree" : ": **the criteria disagree**");
  rep += ".\n\n| parameter | fit | paper (−sqrt) |\n|---|---|---|\n";
  rep += "| F0 | " + core::format("%.3f", h.F0) + " ± " + core::format("%.3f", r.se[0]) + " | " + core::format("%.1f", ph.F0) + " |\n";
  rep += "| Φ* | " + core::format("%.4f", h.phi_star) + " ± " + core::format("%.4f", r.se[1]) + " | " + core::format("%.2f", ph.phi_star) + " |\n";
  rep += "| w | " +
         (best.w_at_bound ? "0, at its bound: a sharp corner (" + w_upper_text(best, "%.4f") + ", profile χ²)"
                          : core::format("%.4f", h.w) + " ± " + core::format("%.4f", r.se[2])) +
         " | " + core::format("%.4f", ph.w) + " |\n";
  rep += "| c | " + core::format("%.4f", h.c) + " ± " + core::format("%.4f", r.se[3]) + " | " + core::format("%.3g", ph.c) + " |\n";
  const auto& z = L.F->zero_check;
  if (!L.F->one_sided.empty())
    rep += "**F0 and Φ\\* are undetermined**: " + L.F->one_sided + ". The curve is what the later tools use, over the data's range.\n\n";
  rep += "| Φ where F = 0 | " +
         (z.beyond_data
              ? "beyond the data: > " + core::format("%.4f", z.densest_phi) + " (the fit extrapolates to " +
                    (std::isfinite(L.F->zero) ? core::format("%.4f", L.F->zero) + " ± " + core::format("%.4f", L.F->zero_se)
                                              : std::string("no zero")) + ")"
              : core::format("%.4f", L.F->zero) + " ± " + core::format("%.4f", L.F->zero_se)) +
         " | " + core::format("%.4f", ph.zero()) + " |\n\n";
  rep += "F at the dense end: the " + std::to_string(z.densest_points) + " points within 0.005 of the densest Φ (" +
         core::format("%.4f", z.densest_phi) + ", " + std::to_string(z.densest_flows) + " flows) have g·d/δv = " +
         core::format("%.3f", z.densest_gn) + " ± " + core::format("%.3f", z.densest_gn_se) +
         " (standard error across flows). " +
         (z.beyond_data ? "F has not fallen to 0 inside the data: its zero lies beyond Φ = " + core::format("%.4f", z.densest_phi) +
                              " and is a bound, not a measurement.\n\n"
                        : "The fitted zero lies inside the data.\n\n");
  rep += family_report(L.F->families, L.F->ln_I, L.F->ln_I_family);
  return rep;
}

// the homogeneous planar flows' points against F
std::string planar_points_report(const FittedLaws& L) {
  std::string rep;
  // the homogeneous planar flows, one bulk point each, in order of I: F(Phi) in simple shear, where
  // Phi follows I; a point off the curve by many of its own errors is the data disagreeing with F(Phi)
  std::vector<std::size_t> planar;  // indices into L.points (and the collapses' F_fit, F_paper)
  for (std::size_t i = 0; i < L.points.size(); ++i)
    if (L.points[i].family == io::family_planar) planar.push_back(i);
  std::sort(planar.begin(), planar.end(), [&](std::size_t a, std::size_t b) { return L.points[a].I < L.points[b].I; });
  if (!planar.empty()) {
    rep += "The homogeneous planar flows' points (σ: the point's own standard error of g·d/δv):\n\n"
           "| flow | I | Φs | g·d/δv | F fit | ln(g·d/δv / F fit) | F paper | ln(g·d/δv / F paper) |\n"
           "|---|---|---|---|---|---|---|---|\n";
    for (std::size_t i : planar) {
      const Point* p = &L.points[i];
      const double fit = L.F->collapses.F_fit[i], paper = L.F->collapses.F_paper[i];
      const double rel = p->gn > 0 ? p->gn_se / p->gn : 0;
      auto ln_vs = [&](double F) {
        if (!(F > 0) || !(p->gn > 0)) return std::string("–");
        const double l = std::log(p->gn / F);
        return core::format("%+.3f", l) + (rel > 0 ? " (" + core::format("%+.1f", l / rel) + " σ)" : "");
      };
      rep += "| " + L.flows[static_cast<std::size_t>(p->flow)].name + " | " + core::format("%.3g", p->I) + " | " +
             core::format("%.4f", p->phi) + " | " + core::format("%.3f", p->gn) + " ± " + core::format("%.3f", p->gn_se) +
             " | " + core::format("%.3f", fit) + " | " + ln_vs(fit) + " | " + core::format("%.3f", paper) + " | " +
             ln_vs(paper) + " |\n";
    }
    rep += "\n";
  }
  return rep;
}

// the collapses compared
std::string collapses_report(const FittedLaws& L) {
  std::string rep;
  rep += "## Collapses compared (RMS of ln residuals; points in brackets)\n\n";
  rep += "| model or collapse | all | planar | gravity | chute |\n|---|---|---|---|---|\n";
  for (const auto& [name, rms] : L.F->collapses.rows) rep += rms_row(name, rms);
  rep += "\nThe smoother rows measure how well one single-valued curve collapses the data (a cubic in the "
         "abscissa for ln of the ordinate), so they compare the candidate variables on equal terms.\n";
  return rep;
}
}  // namespace

std::string fit_report(const FittedLaws& L) {
  const FitSettings& opt = L.settings;
  auto list = [](const std::vector<std::string>& v) { return joined(v, ", "); };
  std::string rep = "# ngf-fit report\n\n" + std::to_string(L.flows.size()) + " profiles.";
  if (!L.without_layers.empty()) rep += " Without unflagged layers (not used): " + list(L.without_layers) + ".";
  if (!L.failed_equilibrium.empty())
    rep += opt.include_failed_equilibrium
               ? " Failed their equilibrium check (used, as asked; see their profiles): " + list(L.failed_equilibrium) + "."
               : " Failed their equilibrium check (not used: their stresses are not trusted): " + list(L.failed_equilibrium) + ".";
  rep += "\n\n";
  if (L.mu) rep += mu_report(L);
  if (L.F) rep += F_report(L) + planar_points_report(L) + collapses_report(L);
  return rep;
}

}  // namespace ngf::tools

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


template <std::size_t N>
std::vector<double> start_or(const std::optional<std::array<double, N>>& given, const std::vector<double>& dflt) {
  return given ? std::vector<double>(given->begin(), given->end()) : dflt;
}

std::string joined(const std::vector<std::string>& words, const char* sep = ",") {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : sep) + w;
  return s;
}

double scaled_cov(const FitResult& r, std::size_t a, std::size_t b) {
  return r.covariance[a][b] * std::max(1.0, r.chi2_per_dof());
}

// sqrt(grad^T C grad) for a derived quantity, with a numerical gradient
template <class F>
double propagate(const FitResult& r, F&& f) {
  const std::size_t n = r.p.size();
  std::vector<double> g(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(std::abs(r.p[j]), 1e-8);
    auto p1 = r.p, p2 = r.p;
    p1[j] += h;
    p2[j] -= h;
    g[j] = (f(p1) - f(p2)) / (2 * h);
  }
  double v = 0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) v += g[a] * g[b] * scaled_cov(r, a, b);
  return std::sqrt(std::max(0.0, v));
}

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

const char* to_string(MuPoints m) { return m == MuPoints::flow ? "flow" : "layers"; }  // not keys

// ------------------------------------------------------------------ compute
int branch_by_ln_rms(const std::vector<int>& signs, const std::vector<double>& ln_rms,
                     const std::vector<std::size_t>& beyond_zero) {
  int best = 0;
  std::size_t best_beyond = 0;
  double best_rms = 0;
  for (std::size_t k = 0; k < signs.size(); ++k) {
    if (!std::isfinite(ln_rms[k])) continue;
    if (!best || beyond_zero[k] < best_beyond || (beyond_zero[k] == best_beyond && ln_rms[k] < best_rms))
      best = signs[k], best_beyond = beyond_zero[k], best_rms = ln_rms[k];
  }
  return best;
}

FittedLaws fit_laws(std::vector<io::ProfileFile> profiles, const FitSettings& opt) {
  if (profiles.empty()) throw core::UsageError("no profiles given");
  io::require_one_dimension(profiles);
  FittedLaws L;
  L.settings = opt;
  for (std::size_t i = 0; i < profiles.size(); ++i) L.flows.push_back(flow_points(profiles[i], static_cast<int>(i)));
  for (const auto& f : L.flows) {
    if (f.layers.empty()) L.without_layers.push_back(f.name);
    if (f.equilibrium == "no" && !f.layers.empty()) L.failed_equilibrium.push_back(f.name);
  }
  // the flows the fits use
  std::vector<Flow> used;
  for (const auto& f : L.flows)
    if (!f.layers.empty() && (opt.include_failed_equilibrium || f.equilibrium != "no")) used.push_back(f);

  // ------------------------------------------------------------ mu(I)
  if (opt.fit_mu) {
    Dataset mu;
    std::vector<std::string> flow_of_point;
    for (const auto& f : used) {
      if (std::find(opt.mu_families.begin(), opt.mu_families.end(), io::family_name(f.family)) == opt.mu_families.end())
        continue;
      auto add = [&](const Point& p) {
        if (opt.mu_max_I > 0 && p.I > opt.mu_max_I) {
          L.beyond_mu_range.push_back(f.name + " (I = " + core::format("%.3g", p.I) + ")");
          return;
        }
        mu.x.push_back(p.I);
        mu.y.push_back(p.mu);
        mu.sigma_x.push_back(p.I_se);
        mu.sigma_y.push_back(p.mu_se);
        flow_of_point.push_back(f.name);
      };
      if (opt.mu_points == MuPoints::flow)
        add(f.bulk);
      else
        for (const auto& p : f.layers) add(p);
    }
    for (double I : mu.x)
      if (!(I > 0)) throw FitError("mu(I): a point with I <= 0 (a layer without shear): check the profile flags");
    const MuI pm = paper_mu_i;
    const auto start = start_or(opt.mu_start, {pm.mu_s, pm.delta_mu, pm.I0});
    if (mu.size() < 4)
      throw FitError("mu(I): " + std::to_string(mu.size()) + " points (families " + joined(opt.mu_families) +
                     "): at least 4 needed for 3 parameters; give more flows, or use every layer's point");
    MuFit m;
    // the form's three parameters, unless the data determine only mu_s and the slope b = delta_mu/I0:
    // a singular Jacobian, a delta_mu or I0 that is not positive, or both known to less than their own
    // size (they grow together along the form's linear part). Then the linear limit mu = mu_s + b I is
    // fitted and delta_mu, I0 and mu_2 are reported as undetermined (strict: an error, as before).
    std::string degenerate;
    try {
      m.fit = fit_with_scatter(mu_i_model(), mu, start);
      const FitResult& r = m.fit.r;
      if (!(r.p[1] > 0) || !(r.p[2] > 0))
        degenerate = "the fit ended at delta_mu = " + core::shortest(r.p[1]) + ", I0 = " + core::shortest(r.p[2]) + " (must be > 0)";
      else if (r.se[1] > r.p[1] && r.se[2] > r.p[2])
        degenerate = "delta_mu = " + core::format("%.3g", r.p[1]) + " ± " + core::format("%.3g", r.se[1]) + " and I0 = " +
                     core::format("%.3g", r.p[2]) + " ± " + core::format("%.3g", r.se[2]) + " are undetermined";
    } catch (const rheology::UndeterminedError& e) {  // (no convergence from a poor start stays an error)
      degenerate = e.what();
    }
    if (!degenerate.empty() && opt.strict)
      throw FitError("mu(I): " + degenerate + ": the data do not determine the form (the points lie on its linear part)");
    if (degenerate.empty()) {
      const FitResult& r = m.fit.r;
      m.law = MuI{r.p[0], r.p[1], r.p[2]};
      m.mu_2_se = std::sqrt(scaled_cov(r, 0, 0) + scaled_cov(r, 1, 1) + 2 * scaled_cov(r, 0, 1));
      m.b_se = propagate(r, [](const std::vector<double>& p) { return p[1] / p[2]; });
    } else {
      m.fit = fit_with_scatter(rheology::mu_i_linear_model(), mu, {start[0], start[1] / start[2]});
      const FitResult& r = m.fit.r;
      m.law = MuI::linear_law(r.p[0], r.p[1]);
      m.b_se = r.se[1];
      m.mu_2_se = std::nan("");
      m.linear_reason = degenerate;
    }
    Dataset small;
    for (std::size_t i = 0; i < mu.size(); ++i)
      if (mu.x[i] <= opt.mu_small_I_max) {
        small.x.push_back(mu.x[i]);
        small.y.push_back(mu.y[i]);
        small.sigma_y.push_back(mu.sigma_y[i]);
      }
    try {
      m.small_I = fit_line(small);
    } catch (const FitError& e) {
      m.small_I_problem = e.what();
    }
    m.data = std::move(mu);
    m.data_flow = std::move(flow_of_point);
    L.mu = m;
  }

  // ------------------------------------------------------------ F(Phi) and the alternatives
  L.points = collapse_points(used);
  const auto& pts = L.points;
  if (opt.fit_f) {
    const Dataset data = collapse_dataset(pts);
    const Hyperbola ph = paper_hyperbola;
    if (!opt.f_start && profiles.front().table.meta.unit_system().dimension == 2)
      throw core::InputError(profiles.front().source() + ": 2-D profiles (area fractions): the paper's F(Phi), a law of "
                             "volume fractions, is no start for their hyperbola fit", core::Remedy::give_f_start);
    const auto start = start_or(opt.f_start, {ph.F0, ph.phi_star, ph.w, ph.c});
    FFit f;
    f.branches = fit_hyperbola_branches(data, start, opt.branch != Branch::plus, opt.branch != Branch::minus);
    const HyperbolaBranches::Branch* best = f.branches.best();
    f.best = static_cast<std::size_t>(best - f.branches.branches.data());
    const FitResult& r = best->fit.r;
    f.law = Hyperbola{r.p[0], r.p[1], std::abs(r.p[2]), r.p[3], best->sign};
    f.zero = f.law.zero();
    f.zero_se = std::isfinite(f.zero) ? propagate(r, [&](const std::vector<double>& p) {
      return Hyperbola{p[0], p[1], std::abs(p[2]), p[3], best->sign}.zero();
    })
                                      : 0.0;
    f.zero_check = rheology::assess_zero(pts, f.zero, 0.005, opt.F_dense_phi);
    {  // the corner with data on both sides, or a line over the data (F0 and Phi* undetermined)
      std::size_t below = 0, above = 0;
      for (const auto& q : pts) below += q.phi < f.law.phi_star, above += q.phi > f.law.phi_star;
      const std::size_t need = std::max<std::size_t>(3, pts.size() / 20);
      if (below < need || above < need) {
        const bool high = below < need;  // the data lie above the corner
        // dF/dPhi away from the corner: (-1 + branch) / c above it, (-1 - branch) / c below
        const double k = high ? -1.0 + f.law.branch : -1.0 - f.law.branch;
        f.slope = k / f.law.c;
        f.slope_se = std::abs(k) * r.se[3] / (f.law.c * f.law.c);
        f.one_sided = std::to_string(high ? below : above) + " of " + std::to_string(pts.size()) + " points lie " +
                      (high ? "below" : "above") + " the corner Phi* = " + core::format("%.4f", f.law.phi_star) +
                      ": the data determine F's slope on their side (" + core::format("%.3g", f.slope) + " +- " +
                      core::format("%.2g", f.slope_se) + ") and its zero, not F0 and Phi*";
        if (opt.strict) throw FitError("F(Phi): " + f.one_sided);
      }
    }
    // the branch by the other criterion: the unweighted RMS of ln residuals
    std::vector<int> signs;
    for (const auto& b : f.branches.branches) {
      double rms = std::nan("");
      std::size_t beyond = 0;
      if (b.ok) {
        const auto& p = b.fit.r.p;
        const Hyperbola h{p[0], p[1], std::abs(p[2]), p[3], b.sign};
        std::vector<double> gn, model;
        for (const auto& q : pts) gn.push_back(q.gn), model.push_back(h(q.phi));
        const auto r = log_rms(pts, gn, model);
        rms = r.rms[4], beyond = r.model_not_positive;
      }
      signs.push_back(b.sign);
      f.ln_rms.push_back(rms);
      f.beyond_zero.push_back(beyond);
    }
    f.branch_by_ln_rms = branch_by_ln_rms(signs, f.ln_rms, f.beyond_zero);
    f.families = rheology::compare_families(pts, start, 0.01, opt.F_offset_window_lo, opt.F_offset_window_hi);
    f.ln_I = rheology::ln_I_dependence(pts);
    for (const auto& fam : f.families.fits) {
      std::vector<Point> own;
      for (const auto& q : pts)
        if (q.family == fam.family) own.push_back(q);
      f.ln_I_family.emplace_back(fam.family, rheology::ln_I_dependence(own));
    }
    // the comparison of the supplement, as RMS of log residuals
    f.collapses = rheology::alternative_collapses(pts, f.law);
    L.F = std::move(f);
  }
  return L;
}

// ------------------------------------------------------------------ render
// "; minus: 3 flowing points beyond its zero (...)" for each fitted branch that puts any there
static std::string beyond_zero_text(const FFit& F) {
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
  if (L.mu) {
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
  }
  if (L.F) {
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
    rep += "## Collapses compared (RMS of ln residuals; points in brackets)\n\n";
    rep += "| model or collapse | all | planar | gravity | chute |\n|---|---|---|---|---|\n";
    for (const auto& [name, rms] : L.F->collapses.rows) rep += rms_row(name, rms);
    rep += "\nThe smoother rows measure how well one single-valued curve collapses the data (a cubic in the "
           "abscissa for ln of the ordinate), so they compare the candidate variables on equal terms.\n";
  }
  return rep;
}

io::Table collapse_table(const FittedLaws& L) {
  io::Table t;
  t.meta.set("collapse_of", std::to_string(L.flows.size()) + " profiles");
  for (std::size_t i = 0; i < L.flows.size(); ++i)
    t.meta.set("flow_" + std::to_string(i), L.flows[i].name + " " + io::family_name(L.flows[i].family));
  t.comments.push_back("# family: 0 planar (one bulk point per flow), 1 gravity, 2 chute, 3 other");
  t.columns = {{"flow", "1"},  // columns, not keys
               {"family", "1"},
               io::quantity_column(io::q_packing_fraction_smoothed),
               io::quantity_error_column(io::q_packing_fraction_smoothed),
               io::quantity_column(io::q_normalized_fluidity),
               io::quantity_error_column(io::q_normalized_fluidity),
               {"F_fit", "1"},
               {"F_paper", "1"},
               io::quantity_column(io::q_friction_coefficient),
               io::quantity_column(io::q_inertial_number),
               {"normalized_velocity_fluctuation", "1"},
               {"fluidity_pressure_scaled", "1"},
               {"pressure_over_rho_dv2", "1"},
               {"kinetic_viscosity_ratio", "1"}};
  t.data.assign(t.columns.size(), {});
  if (!L.F) return t;
  const Collapses& c = L.F->collapses;
  for (std::size_t i = 0; i < L.points.size(); ++i) {
    const auto& p = L.points[i];
    const double row[] = {static_cast<double>(p.flow), static_cast<double>(p.family), p.phi, p.phi_se, p.gn,
                          p.gn_se, c.F_fit[i], c.F_paper[i], p.mu, p.I, c.dv_normalized[i], c.g_pressure_scaled[i],
                          c.eos[i], c.kinetic[i]};
    for (std::size_t k = 0; k < t.columns.size(); ++k) t.data[k].push_back(row[k]);
  }
  return t;
}

// ------------------------------------------------------------------ the tool
FitSummary run_fit(const FitOptions& opt, const core::Provenance& prov) {
  if (opt.profiles.empty()) throw core::UsageError("no profiles given");
  io::refuse_outputs_onto_inputs({opt.profiles, {opt.output, opt.report, opt.collapse_data}, {}});
  std::vector<io::ProfileFile> profiles;
  for (const auto& path : opt.profiles) {
    profiles.push_back(io::read_profile(path));
    if (opt.grain_size) profiles.back().use_grain_size(*opt.grain_size);
  }
  const FittedLaws L = fit_laws(std::move(profiles), opt);
  FitSummary sum;
  sum.report = fit_report(L);
  io::OutputSet outputs;  // parameters, report and collapse data together or none (a Makefile target stays undone)
  if (!opt.collapse_data.empty() && L.F) io::write_table(opt.collapse_data, collapse_table(L), prov);
  io::write_parameters(opt.output, parameter_file(L), prov);
  if (!opt.report.empty()) io::write_text_output(opt.report, sum.report);
  outputs.commit();
  return sum;
}

}  // namespace ngf::tools

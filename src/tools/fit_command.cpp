#include "tools/fit_command.hpp"

#include "rheology/points.hpp"

#include <gsl/gsl_multifit.h>

#include <algorithm>
#include <charconv>
#include <cmath>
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

std::string joined(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : ",") + w;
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

// RMS of log residuals of y about the values m (points with y > 0 and m > 0), per family and overall.
struct LogRms {
  std::array<double, 5> rms{};     // families 0..3, then all
  std::array<std::size_t, 5> n{};  // points used
  std::size_t skipped = 0;         // y <= 0 or model <= 0
};
LogRms log_rms(const std::vector<Point>& pts, const std::vector<double>& y, const std::vector<double>& model) {
  LogRms o;
  std::array<double, 5> s{};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!(y[i] > 0) || !(model[i] > 0)) {
      ++o.skipped;
      continue;
    }
    const double r = std::log(y[i] / model[i]);
    for (int k : {static_cast<int>(pts[i].family), 4}) {  // its family and "all"
      s[k] += r * r;
      ++o.n[k];
    }
  }
  for (int k = 0; k < 5; ++k) o.rms[k] = o.n[k] ? std::sqrt(s[k] / o.n[k]) : std::nan("");
  return o;
}

// A smooth single-valued curve through (x, log y): a cubic polynomial fitted by least squares; the
// collapse quality of the supplement's alternatives is the RMS of the log residuals about it.
std::vector<double> cubic_smoother(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<std::size_t> use;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (y[i] > 0 && std::isfinite(x[i])) use.push_back(i);
  std::vector<double> out(x.size(), std::nan(""));
  if (use.size() < 6) return out;
  double xm = 0, xs = 0;
  for (auto i : use) xm += x[i];
  xm /= use.size();
  for (auto i : use) xs += (x[i] - xm) * (x[i] - xm);
  xs = std::sqrt(xs / use.size());
  if (!(xs > 0)) return out;
  const std::size_t n = use.size(), p = 4;
  gsl_matrix* X = gsl_matrix_alloc(n, p);
  gsl_vector* Y = gsl_vector_alloc(n);
  gsl_vector* c = gsl_vector_alloc(p);
  gsl_matrix* cov = gsl_matrix_alloc(p, p);
  gsl_multifit_linear_workspace* w = gsl_multifit_linear_alloc(n, p);
  for (std::size_t r = 0; r < n; ++r) {
    const double t = (x[use[r]] - xm) / xs;
    for (std::size_t k = 0; k < p; ++k) gsl_matrix_set(X, r, k, std::pow(t, static_cast<double>(k)));
    gsl_vector_set(Y, r, std::log(y[use[r]]));
  }
  double chi2;
  if (gsl_multifit_linear(X, Y, c, cov, &chi2, w) == 0)
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double t = (x[i] - xm) / xs;
      double v = 0;
      for (std::size_t k = 0; k < p; ++k) v += gsl_vector_get(c, k) * std::pow(t, static_cast<double>(k));
      out[i] = std::exp(v);
    }
  gsl_multifit_linear_free(w);
  gsl_matrix_free(X);
  gsl_matrix_free(cov);
  gsl_vector_free(Y);
  gsl_vector_free(c);
  return out;
}

std::string rms_row(const std::string& name, const LogRms& r) {
  std::string s = "| " + name;
  for (int k : {4, 0, 1, 2}) s += " | " + (r.n[k] ? core::format("%.3f", r.rms[k]) + " (" + std::to_string(r.n[k]) + ")" : "—");
  return s + " |\n";
}

}  // namespace

const char* to_string(MuPoints m) { return m == MuPoints::flow ? "flow" : "layers"; }

FitSummary run_fit(const FitOptions& opt, const core::Provenance& prov) {
  if (opt.profiles.empty()) throw core::UsageError("no profiles given");
  std::vector<Flow> flows;
  for (std::size_t i = 0; i < opt.profiles.size(); ++i) {
    io::ProfileFile prof = io::read_profile(opt.profiles[i]);
    if (opt.grain_size) prof.use_grain_size(*opt.grain_size);
    flows.push_back(flow_points(prof, static_cast<int>(i)));
  }
  FitSummary sum;
  io::ParameterFile pf;
  std::string rep = "# ngf-fit report\n\n" + std::to_string(flows.size()) + " profiles.";
  {
    std::string none, failed;
    for (const auto& f : flows) {
      if (f.layers.empty()) none += (none.empty() ? "" : ", ") + f.name;
      if (f.equilibrium == "no" && !f.layers.empty()) failed += (failed.empty() ? "" : ", ") + f.name;
    }
    if (!none.empty()) rep += " Without unflagged layers (not used): " + none + ".";
    if (!failed.empty())
      rep += opt.include_failed_equilibrium ? " Failed their equilibrium check (used, as asked; see their profiles): " + failed + "."
                                            : " Failed their equilibrium check (not used: their stresses are not trusted): " + failed + ".";
  }
  // the flows the fits use
  std::vector<Flow> used;
  for (const auto& f : flows)
    if (!f.layers.empty() && (opt.include_failed_equilibrium || f.equilibrium != "no")) used.push_back(f);
  rep += "\n\n";
  pf.meta.set("profiles", std::to_string(flows.size()));
  for (std::size_t i = 0; i < flows.size(); ++i)
    pf.meta.set("flow_" + std::to_string(i), flows[i].name + " (" + io::family_name(flows[i].family) + ", " +
                                                          std::to_string(flows[i].layers.size()) + " unflagged layers)");

  // ------------------------------------------------------------ mu(I)
  const std::vector<std::string>& fams = opt.mu_families;
  const std::string families = joined(fams), mu_points = to_string(opt.mu_points);
  if (opt.fit_mu) {
    Dataset mu;
    std::string beyond;  // points left out for I above the paper's range
    for (const auto& f : used) {
      if (std::find(fams.begin(), fams.end(), io::family_name(f.family)) == fams.end()) continue;
      auto add = [&](const Point& p) {
        if (opt.mu_max_I > 0 && p.I > opt.mu_max_I) {
          beyond += (beyond.empty() ? "" : ", ") + f.name + " (I = " + core::format("%.3g", p.I) + ")";
          return;
        }
        mu.x.push_back(p.I);
        mu.y.push_back(p.mu);
        mu.sigma_x.push_back(p.I_se);
        mu.sigma_y.push_back(p.mu_se);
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
      throw FitError("mu(I): " + std::to_string(mu.size()) + " points (families " + families +
                     "): at least 4 needed for 3 parameters; give more flows, or use every layer's point");
    if (!beyond.empty())
      rep += "μ(I) points beyond the paper's range, I > " + core::shortest(opt.mu_max_I) + " (not used): " + beyond + ".\n\n";
    const ScatterFit sf = fit_with_scatter(mu_i_model(), mu, start);
    const FitResult& r = sf.r;
    if (!(r.p[1] > 0) || !(r.p[2] > 0))
      throw FitError("mu(I): the fit ended at delta_mu = " + core::shortest(r.p[1]) + ", I0 = " + core::shortest(r.p[2]) +
                     " (must be > 0): the data do not span enough I, or a poor start");
    const double mu2_se = std::sqrt(scaled_cov(r, 0, 0) + scaled_cov(r, 1, 1) + 2 * scaled_cov(r, 0, 1));
    const double b_se = propagate(r, [](const std::vector<double>& p) { return p[1] / p[2]; });
    auto add = [&](const std::string& n, double v, double e) { pf.parameters.push_back({n, v, e, "1"}); };
    add("mu_s", r.p[0], r.se[0]);
    add("delta_mu", r.p[1], r.se[1]);
    add("I0", r.p[2], r.se[2]);
    add("mu_2", r.p[0] + r.p[1], mu2_se);
    add("b", r.p[1] / r.p[2], b_se);
    const char* names[] = {"mu_s", "delta_mu", "I0"};
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        add(std::string("cov_") + names[a] + "_" + names[b], scaled_cov(r, a, b), 0);
    pf.meta.set("mu_points", std::to_string(r.points) + " (" + mu_points + ", families " + families + ")");
    pf.meta.set("mu_chi2_per_dof", core::shortest(r.chi2_per_dof()));
    pf.meta.set("mu_scatter_rel", core::shortest(sf.eps));
    pf.meta.set("mu_paper", "mu_s = " + core::format("%.4g", pm.mu_s) + ", mu_2 = " + core::format("%.3g", pm.mu_2()) +
                                         ", b = " + core::format("%.4g", pm.b()) + ", I0 = " + core::format("%.3g", pm.I0));
    rep += "## μ(I) = μs + Δμ/(I0/I + 1)\n\n" + std::to_string(r.points) + " points (" + mu_points +
           ", families " + families + "), " + std::to_string(r.iterations) +
           " iterations, χ²/dof = " + core::format("%.3g", r.chi2_per_dof()) + " with an intrinsic scatter of " +
           core::format("%.3g", 100 * sf.eps) + " % of μ added to the standard errors.\n\n| parameter | fit | paper |\n|---|---|---|\n";
    rep += "| μs | " + core::format("%.4f", r.p[0]) + " ± " + core::format("%.4f", r.se[0]) + " | " + core::format("%.4g", pm.mu_s) + " |\n";
    rep += "| μ2 | " + core::format("%.4f", r.p[0] + r.p[1]) + " ± " + core::format("%.4f", mu2_se) + " | " + core::format("%.3g", pm.mu_2()) + " |\n";
    rep += "| I0 | " + core::format("%.4f", r.p[2]) + " ± " + core::format("%.4f", r.se[2]) + " | " + core::format("%.3g", pm.I0) + " |\n";
    rep += "| b = Δμ/I0 | " + core::format("%.4f", r.p[1] / r.p[2]) + " ± " + core::format("%.4f", b_se) + " | " + core::format("%.4g", pm.b()) + " |\n\n";
  }

  // ------------------------------------------------------------ F(Phi) and the alternatives
  const std::vector<Point> pts = collapse_points(used);
  if (opt.fit_f) {
    const Dataset F = collapse_dataset(pts);
    const Hyperbola ph = paper_hyperbola;
    const auto start = start_or(opt.f_start, {ph.F0, ph.phi_star, ph.w, ph.c});
    const HyperbolaBranches hb = fit_hyperbola_branches(F, start, opt.branch != Branch::plus, opt.branch != Branch::minus);
    const HyperbolaBranches::Branch* best = hb.best();
    const FitResult& r = best->fit.r;
    const Hyperbola h{r.p[0], r.p[1], std::abs(r.p[2]), r.p[3], best->sign};
    const double zero = h.zero();
    const double zero_se = std::isfinite(zero) ? propagate(r, [&](const std::vector<double>& p) {
      return Hyperbola{p[0], p[1], std::abs(p[2]), p[3], best->sign}.zero();
    })
                                               : 0.0;
    auto add = [&](const std::string& n, double v, double e) { pf.parameters.push_back({n, v, e, "1"}); };
    add("F0", h.F0, r.se[0]);
    add("F_phi_star", h.phi_star, r.se[1]);
    add("F_w", h.w, r.se[2]);
    add("F_c", h.c, r.se[3]);
    add("F_branch", best->sign, 0);
    if (std::isfinite(zero)) add("F_zero_phi", zero, zero_se);
    const char* names[] = {"F0", "F_phi_star", "F_w", "F_c"};
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) add(std::string("cov_") + names[a] + "_" + names[b], scaled_cov(r, a, b), 0);
    pf.meta.set("F_form", "F0 + [-(phi - phi_star) + F_branch sqrt((phi - phi_star)^2 + F_w^2)] / F_c");
    pf.meta.set("F_branch_chosen", best->sign < 0 ? "minus (-sqrt)" : "plus (+sqrt)");
    pf.meta.set("F_points", std::to_string(r.points));
    pf.meta.set("F_chi2_per_dof", core::shortest(r.chi2_per_dof()));
    pf.meta.set("F_scatter_rel", core::shortest(best->fit.eps));
    pf.meta.set("F_paper", "F0 = " + core::format("%.1f", ph.F0) + ", phi_star = " + core::format("%.2f", ph.phi_star) +
                                        ", w^2 = " + core::format("%.3g", ph.w * ph.w) + ", c = " + core::format("%.3g", ph.c) +
                                        ", branch minus");
    rep += "## F(Φ) = F0 + [−(Φ−Φ*) ± sqrt((Φ−Φ*)² + w²)]/c\n\n" + std::to_string(r.points) +
           " points (planar flows: one bulk point each; other flows: every unflagged layer). ";
    for (const auto& b : hb.branches) {
      rep += std::string(b.sign < 0 ? "−sqrt" : "+sqrt") + " branch: ";
      if (b.ok)
        rep += "χ²/dof " + core::format("%.3g", b.fit.r.chi2_per_dof()) + " with intrinsic scatter " +
               core::format("%.3g", 100 * b.fit.eps) + " %. ";
      else
        rep += "failed (" + b.error + "). ";
    }
    rep += "The data choose the **" + std::string(best->sign < 0 ? "−sqrt" : "+sqrt") +
           "** branch (smaller intrinsic scatter).\n\n| parameter | fit | paper (−sqrt) |\n|---|---|---|\n";
    rep += "| F0 | " + core::format("%.3f", h.F0) + " ± " + core::format("%.3f", r.se[0]) + " | " + core::format("%.1f", ph.F0) + " |\n";
    rep += "| Φ* | " + core::format("%.4f", h.phi_star) + " ± " + core::format("%.4f", r.se[1]) + " | " + core::format("%.2f", ph.phi_star) + " |\n";
    rep += "| w | " + core::format("%.4f", h.w) + " ± " + core::format("%.4f", r.se[2]) + " | " + core::format("%.4f", ph.w) + " |\n";
    rep += "| c | " + core::format("%.4f", h.c) + " ± " + core::format("%.4f", r.se[3]) + " | " + core::format("%.3g", ph.c) + " |\n";
    rep += "| Φ where F = 0 | " + (std::isfinite(zero) ? core::format("%.4f", zero) + " ± " + core::format("%.4f", zero_se) : "none") +
           " | " + core::format("%.4f", ph.zero()) + " |\n\n";

    // the comparison of the supplement, as RMS of log residuals
    std::vector<double> y(pts.size()), m_fit(pts.size()), m_paper(pts.size()), m_pow(pts.size());
    double logA = 0;
    std::size_t nA = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      y[i] = pts[i].gn;
      m_fit[i] = h(pts[i].phi);
      m_paper[i] = ph(pts[i].phi);
      const double base = 1 - pts[i].phi / power_law_phi_c;
      if (base > 0 && y[i] > 0) {
        logA += std::log(y[i]) - power_law_exponent * std::log(base);
        ++nA;
      }
    }
    const double A = nA ? std::exp(logA / nA) : std::nan("");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double base = 1 - pts[i].phi / power_law_phi_c;
      m_pow[i] = base > 0 ? A * std::pow(base, power_law_exponent) : 0.0;
    }
    std::vector<double> x_phi(pts.size()), x_dvn(pts.size()), y_gP(pts.size()), y_eos(pts.size()), y_kin(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto& p = pts[i];
      x_phi[i] = p.phi;
      x_dvn[i] = std::log(normalized_velocity_fluctuation(p.dv, p.P, p.rho_s));
      y_gP[i] = pressure_scaled_fluidity(p.g, p.d, p.rho_s, p.P);
      y_eos[i] = equation_of_state_ratio(p.P, p.rho_s, p.dv);
      y_kin[i] = kinetic_viscosity_ratio(p.d, p.rho_s, p.dv, p.gdot, p.tau);
    }
    rep += "## Collapses compared (RMS of ln residuals; points in brackets)\n\n";
    rep += "| model or collapse | all | planar | gravity | chute |\n|---|---|---|---|---|\n";
    rep += rms_row("g d/δv = F(Φ), fitted hyperbola", log_rms(pts, y, m_fit));
    rep += rms_row("g d/δv = F(Φ), paper's hyperbola (−sqrt)", log_rms(pts, y, m_paper));
    rep += rms_row("g d/δv = A (1 − Φ/0.63)^0.75 (A = " + core::format("%.3g", A) + ")", log_rms(pts, y, m_pow));
    rep += rms_row("g d/δv vs Φ, cubic smoother", log_rms(pts, y, cubic_smoother(x_phi, y)));
    rep += rms_row("g d/δv vs δv/sqrt(P/ρs): g(δv, P)", log_rms(pts, y, cubic_smoother(x_dvn, y)));
    rep += rms_row("g d sqrt(ρs/P) vs Φ: g(Φ, P)", log_rms(pts, y_gP, cubic_smoother(x_phi, y_gP)));
    rep += rms_row("P/(ρs δv²) vs Φ: equation of state", log_rms(pts, y_eos, cubic_smoother(x_phi, y_eos)));
    rep += rms_row("d ρs δv/η vs Φ: locally Newtonian", log_rms(pts, y_kin, cubic_smoother(x_phi, y_kin)));
    rep += "\nThe smoother rows measure how well one single-valued curve collapses the data (a cubic in the "
           "abscissa for ln of the ordinate), so they compare the candidate variables on equal terms.\n";
    pf.parameters.push_back({"power_law_A", A, 0, "1"});

    if (!opt.collapse_data.empty()) {
      io::Table t;
      t.meta.set("collapse_of", std::to_string(flows.size()) + " profiles");
      for (std::size_t i = 0; i < flows.size(); ++i)
        t.meta.set("flow_" + std::to_string(i), flows[i].name + " " + io::family_name(flows[i].family));
      t.comments.push_back("# family: 0 planar (one bulk point per flow), 1 gravity, 2 chute, 3 other");
      t.columns = {{"flow", "1"},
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
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const auto& p = pts[i];
        const double row[] = {static_cast<double>(p.flow), static_cast<double>(p.family), p.phi, p.phi_se, p.gn,
                              p.gn_se, m_fit[i], m_paper[i], p.mu, p.I, std::exp(x_dvn[i]), y_gP[i], y_eos[i],
                              y_kin[i]};
        for (std::size_t c = 0; c < t.columns.size(); ++c) t.data[c].push_back(row[c]);
      }
      io::write_table(opt.collapse_data, t, prov);
    }
  }
  io::write_parameters(opt.output, pf, prov);
  if (!opt.report.empty()) io::write_text_output(opt.report, rep);
  sum.report = rep;
  return sum;
}

}  // namespace ngf::tools

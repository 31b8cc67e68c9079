#include "rheology/collapses.hpp"

#include <gsl/gsl_multifit.h>

#include <cmath>
#include <memory>

#include "core/format.hpp"

namespace ngf::rheology {

LogRms log_rms(const std::vector<Point>& pts, const std::vector<double>& y, const std::vector<double>& model) {
  LogRms o;
  std::array<double, 5> s{};
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!(y[i] > 0) || !(model[i] > 0)) {
      ++o.skipped;
      o.model_not_positive += y[i] > 0;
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
  // owned: freed on every path
  const std::unique_ptr<gsl_matrix, void (*)(gsl_matrix*)> Xo(gsl_matrix_alloc(n, p), gsl_matrix_free),
      covo(gsl_matrix_alloc(p, p), gsl_matrix_free);
  const std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> Yo(gsl_vector_alloc(n), gsl_vector_free),
      co(gsl_vector_alloc(p), gsl_vector_free);
  const std::unique_ptr<gsl_multifit_linear_workspace, void (*)(gsl_multifit_linear_workspace*)> wo(
      gsl_multifit_linear_alloc(n, p), gsl_multifit_linear_free);
  gsl_matrix *X = Xo.get(), *cov = covo.get();
  gsl_vector *Y = Yo.get(), *c = co.get();
  gsl_multifit_linear_workspace* w = wo.get();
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
  return out;
}

Collapses alternative_collapses(const std::vector<Point>& pts, const Hyperbola& F_fit) {
  Collapses c;
  const Hyperbola ph = paper_hyperbola;
  const std::size_t n = pts.size();
  c.gn.resize(n), c.F_fit.resize(n), c.F_paper.resize(n), c.power_law.resize(n);
  double logA = 0;
  std::size_t nA = 0;
  for (std::size_t i = 0; i < n; ++i) {
    c.gn[i] = pts[i].gn;
    c.F_fit[i] = F_fit(pts[i].phi);
    c.F_paper[i] = ph(pts[i].phi);
    const double base = 1 - pts[i].phi / power_law_phi_c;
    if (base > 0 && c.gn[i] > 0) {
      logA += std::log(c.gn[i]) - power_law_exponent * std::log(base);
      ++nA;
    }
  }
  c.power_law_A = nA ? std::exp(logA / nA) : std::nan("");
  for (std::size_t i = 0; i < n; ++i) {
    const double base = 1 - pts[i].phi / power_law_phi_c;
    c.power_law[i] = base > 0 ? c.power_law_A * std::pow(base, power_law_exponent) : 0.0;
  }
  std::vector<double> x_phi(n), x_dvn(n);
  c.dv_normalized.resize(n), c.g_pressure_scaled.resize(n), c.eos.resize(n), c.kinetic.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = pts[i];
    x_phi[i] = p.phi;
    c.dv_normalized[i] = normalized_velocity_fluctuation(p.dv, p.P, p.rho_s);
    x_dvn[i] = std::log(c.dv_normalized[i]);
    c.g_pressure_scaled[i] = pressure_scaled_fluidity(p.g, p.d, p.rho_s, p.P);
    c.eos[i] = equation_of_state_ratio(p.P, p.rho_s, p.dv);
    c.kinetic[i] = kinetic_viscosity_ratio(p.d, p.rho_s, p.dv, p.gdot, p.tau);
  }
  c.rows = {
      {"g d/δv = F(Φ), fitted hyperbola", log_rms(pts, c.gn, c.F_fit)},
      {"g d/δv = F(Φ), paper's hyperbola (−sqrt)", log_rms(pts, c.gn, c.F_paper)},
      {"g d/δv = A (1 − Φ/0.63)^0.75 (A = " + core::format("%.3g", c.power_law_A) + ")", log_rms(pts, c.gn, c.power_law)},
      {"g d/δv vs Φ, cubic smoother", log_rms(pts, c.gn, cubic_smoother(x_phi, c.gn))},
      {"g d/δv vs δv/sqrt(P/ρs): g(δv, P)", log_rms(pts, c.gn, cubic_smoother(x_dvn, c.gn))},
      {"g d sqrt(ρs/P) vs Φ: g(Φ, P)", log_rms(pts, c.g_pressure_scaled, cubic_smoother(x_phi, c.g_pressure_scaled))},
      {"P/(ρs δv²) vs Φ: equation of state", log_rms(pts, c.eos, cubic_smoother(x_phi, c.eos))},
      {"d ρs δv/η vs Φ: locally Newtonian", log_rms(pts, c.kinetic, cubic_smoother(x_phi, c.kinetic))},
  };
  return c;
}

}  // namespace ngf::rheology

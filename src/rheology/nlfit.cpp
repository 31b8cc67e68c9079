#include "rheology/nlfit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace ngf::rheology {

namespace {

struct Problem {
  const Model* model;
  const Dataset* data;
  std::vector<double> sigma;  // effective sigma per point
  std::vector<double> p, grad;
};

int residuals(const gsl_vector* x, void* ctx, gsl_vector* f) {
  auto* pr = static_cast<Problem*>(ctx);
  const std::size_t np = pr->p.size();
  for (std::size_t j = 0; j < np; ++j) pr->p[j] = gsl_vector_get(x, j);
  for (std::size_t i = 0; i < pr->data->size(); ++i) {
    const double m = pr->model->f(pr->data->x[i], pr->p, pr->grad.data());
    const double r = (pr->data->y[i] - m) / pr->sigma[i];
    if (!std::isfinite(r)) return GSL_EDOM;
    gsl_vector_set(f, i, r);
  }
  return GSL_SUCCESS;
}

int jacobian(const gsl_vector* x, void* ctx, gsl_matrix* J) {
  auto* pr = static_cast<Problem*>(ctx);
  const std::size_t np = pr->p.size();
  for (std::size_t j = 0; j < np; ++j) pr->p[j] = gsl_vector_get(x, j);
  for (std::size_t i = 0; i < pr->data->size(); ++i) {
    pr->model->f(pr->data->x[i], pr->p, pr->grad.data());
    for (std::size_t j = 0; j < np; ++j) {
      const double v = -pr->grad[j] / pr->sigma[i];
      if (!std::isfinite(v)) return GSL_EDOM;
      gsl_matrix_set(J, i, j, v);
    }
  }
  return GSL_SUCCESS;
}

struct Workspace {
  gsl_multifit_nlinear_workspace* w;
  ~Workspace() { gsl_multifit_nlinear_free(w); }
};
struct Matrix {
  gsl_matrix* m;
  ~Matrix() { gsl_matrix_free(m); }
};

// chi^2, the covariance and the standard errors at p, from the residuals f and their Jacobian J
FitResult summarize(const Model& model, const gsl_matrix* J, const gsl_vector* f, const std::vector<double>& p) {
  const std::size_t n = f->size, np = p.size();
  FitResult r;
  gsl_blas_ddot(f, f, &r.chi2);
  r.points = n;
  r.dof = n - np;
  r.p = p;
  Matrix cov{gsl_matrix_alloc(np, np)};
  // rank check: a singular J^T J means some parameter is not determined by the data
  {
    Matrix jtj{gsl_matrix_alloc(np, np)};
    gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, J, J, 0.0, jtj.m);
    double maxd = 0;
    for (std::size_t j = 0; j < np; ++j) maxd = std::max(maxd, gsl_matrix_get(jtj.m, j, j));
    for (std::size_t j = 0; j < np; ++j)
      if (!(gsl_matrix_get(jtj.m, j, j) > 1e-14 * maxd))
        throw UndeterminedError(model.name + ": the data do not constrain " + model.parameters[j] +
                       " (singular Jacobian; too few distinct points, or all on one branch)");
  }
  gsl_multifit_nlinear_covar(J, 1e-12, cov.m);
  const double scale = r.dof > 0 ? std::max(1.0, r.chi2 / r.dof) : 1.0;
  r.covariance.assign(np, std::vector<double>(np));
  r.se.resize(np);
  for (std::size_t a = 0; a < np; ++a) {
    for (std::size_t b = 0; b < np; ++b) r.covariance[a][b] = gsl_matrix_get(cov.m, a, b);
    r.se[a] = std::sqrt(r.covariance[a][a] * scale);
    if (!std::isfinite(r.p[a]) || !std::isfinite(r.se[a]) || !(r.covariance[a][a] > 0))
      throw UndeterminedError(model.name + ": parameter " + model.parameters[a] +
                              " has no finite value or error (singular Jacobian: the data do not determine it)");
    if (r.se[a] > 1e3 * std::max(std::abs(r.p[a]), 1e-12))
      throw UndeterminedError(model.name + ": parameter " + model.parameters[a] + " = " + std::to_string(r.p[a]) +
                              " is not determined by the data (standard error " + std::to_string(r.se[a]) +
                     "): the points do not span the model's features (all on one branch?)");
  }
  return r;
}

FitResult one_pass(const Model& model, const Dataset& data, const std::vector<double>& start,
                   const std::vector<double>& sigma) {
  const std::size_t n = data.size(), np = start.size();
  Problem pr{&model, &data, sigma, start, std::vector<double>(np)};
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residuals;
  fdf.df = jacobian;
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = np;
  fdf.params = &pr;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  params.scale = gsl_multifit_nlinear_scale_more;
  Workspace ws{gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, np)};
  if (!ws.w) throw FitError(model.name + ": cannot allocate the GSL workspace");
  gsl_vector_const_view x0 = gsl_vector_const_view_array(start.data(), np);
  if (gsl_multifit_nlinear_init(&x0.vector, &fdf, ws.w) != GSL_SUCCESS)
    throw FitError(model.name + ": the model is not finite at the start values (give a better start)");
  int info = 0;
  const int status = gsl_multifit_nlinear_driver(500, 1e-10, 1e-10, 1e-12, nullptr, nullptr, &info, ws.w);
  if (status == GSL_EMAXITER)
    throw FitError(model.name + ": no convergence in 500 iterations (a poor start, or data the model does not "
                                "describe)");
  if (status != GSL_SUCCESS)
    throw FitError(model.name + ": the trust-region solver failed (" + gsl_strerror(status) +
                   "); the start or the data put the model out of its domain");
  const gsl_vector* x = gsl_multifit_nlinear_position(ws.w);
  const gsl_vector* f = gsl_multifit_nlinear_residual(ws.w);
  std::vector<double> p(np);
  for (std::size_t j = 0; j < np; ++j) p[j] = gsl_vector_get(x, j);
  FitResult r = summarize(model, gsl_multifit_nlinear_jac(ws.w), f, p);
  r.iterations = gsl_multifit_nlinear_niter(ws.w);
  return r;
}

void require_points(const Model& model, std::size_t n, std::size_t np) {
  if (n < np + 1)
    throw FitError(model.name + ": " + std::to_string(n) + " points for " + std::to_string(np) +
                   " parameters: at least " + std::to_string(np + 1) + " needed");
}

}  // namespace

std::vector<double> effective_sigma(const Model& model, const Dataset& data, const std::vector<double>& p) {
  std::vector<double> sigma = data.sigma_y;
  if (!data.sigma_x.empty() && model.dfdx)
    for (std::size_t i = 0; i < data.size(); ++i) sigma[i] = std::hypot(sigma[i], model.dfdx(data.x[i], p) * data.sigma_x[i]);
  return sigma;
}

FitResult fit(const Model& model, const Dataset& data, const std::vector<double>& start) {
  gsl_set_error_handler_off();  // GSL errors become FitError, never abort()
  const std::size_t n = data.size(), np = start.size();
  if (data.y.size() != n || data.sigma_y.size() != n || (!data.sigma_x.empty() && data.sigma_x.size() != n))
    throw FitError(model.name + ": inconsistent data arrays");
  require_points(model, n, np);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(data.x[i]) || !std::isfinite(data.y[i]))
      throw FitError(model.name + ": point " + std::to_string(i) + " is not finite");
    if (!(data.sigma_y[i] > 0) || !std::isfinite(data.sigma_y[i]))
      throw FitError(model.name + ": point " + std::to_string(i) + " has no positive standard error");
  }
  FitResult r = one_pass(model, data, start, data.sigma_y);
  if (!data.sigma_x.empty() && model.dfdx) r = one_pass(model, data, r.p, effective_sigma(model, data, r.p));
  return r;
}

Dataset with_scatter(const Dataset& data, double eps) {
  Dataset d = data;
  for (std::size_t i = 0; i < d.size(); ++i) d.sigma_y[i] = std::sqrt(d.sigma_y[i] * d.sigma_y[i] + eps * eps * d.y[i] * d.y[i]);
  return d;
}

FitResult evaluate(const Model& model, const Dataset& data, const std::vector<double>& p) {
  gsl_set_error_handler_off();
  const std::size_t n = data.size(), np = p.size();
  require_points(model, n, np);
  Matrix J{gsl_matrix_alloc(n, np)};
  std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> f(gsl_vector_alloc(n), gsl_vector_free);
  std::vector<double> grad(np);
  const std::vector<double> sigma = effective_sigma(model, data, p);
  for (std::size_t i = 0; i < n; ++i) {
    const double m = model.f(data.x[i], p, grad.data());
    gsl_vector_set(f.get(), i, (data.y[i] - m) / sigma[i]);
    for (std::size_t j = 0; j < np; ++j) gsl_matrix_set(J.m, i, j, -grad[j] / sigma[i]);
  }
  return summarize(model, J.m, f.get(), p);
}

ScatterFit fit_with_scatter(const Model& m, const Dataset& data, const std::vector<double>& start) {
  return fit_with_scatter([&m](const Dataset& d, const std::vector<double>& p0) { return fit(m, d, p0); }, data, start);
}

ScatterFit fit_with_scatter(const Fitter& fitter, const Dataset& data, const std::vector<double>& start) {
  auto with = [&](double eps, const std::vector<double>& p0) { return fitter(with_scatter(data, eps), p0); };
  ScatterFit out;
  out.r = with(0, start);
  if (out.r.chi2_per_dof() <= 1) return out;
  double lo = 0, hi = 1e-3;
  FitResult rh = with(hi, out.r.p);
  while (rh.chi2_per_dof() > 1 && hi < 100) {
    lo = hi;
    hi *= 4;
    rh = with(hi, rh.p);
  }
  for (int it = 0; it < 40 && hi - lo > 1e-4 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    FitResult rm = with(mid, rh.p);
    if (rm.chi2_per_dof() > 1)
      lo = mid;
    else {
      hi = mid;
      rh = rm;
    }
  }
  out.r = rh;
  out.eps = hi;
  return out;
}

LineFit fit_line(const Dataset& d) {
  const std::size_t n = d.size();
  if (n < 3) throw FitError("line fit: " + std::to_string(n) + " points, at least 3 needed");
  double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = d.sigma_y.empty() ? 1.0 : 1.0 / (d.sigma_y[i] * d.sigma_y[i]);
    if (!std::isfinite(w) || !(w > 0)) throw FitError("line fit: point " + std::to_string(i) + " has no finite positive error");
    S += w;
    Sx += w * d.x[i];
    Sy += w * d.y[i];
    Sxx += w * d.x[i] * d.x[i];
    Sxy += w * d.x[i] * d.y[i];
  }
  const double D = S * Sxx - Sx * Sx;
  if (!(D > 1e-12 * S * Sxx)) throw FitError("line fit: the points share one x");
  LineFit L;
  L.points = n;
  L.slope = (S * Sxy - Sx * Sy) / D;
  L.intercept = (Sxx * Sy - Sx * Sxy) / D;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = d.sigma_y.empty() ? 1.0 : 1.0 / (d.sigma_y[i] * d.sigma_y[i]);
    const double r = d.y[i] - L.intercept - L.slope * d.x[i];
    L.chi2 += w * r * r;
  }
  // without errors the residuals are the only scale; with them, scaled up only when they exceed the errors
  const double chi2_dof = L.chi2 / static_cast<double>(n - 2);
  const double scale = d.sigma_y.empty() ? chi2_dof : std::max(1.0, chi2_dof);
  L.slope_se = std::sqrt(S / D * scale);
  L.intercept_se = std::sqrt(Sxx / D * scale);
  return L;
}

}  // namespace ngf::rheology

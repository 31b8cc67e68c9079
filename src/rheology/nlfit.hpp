#pragma once
// Weighted nonlinear least squares with an analytic Jacobian: GSL's gsl_multifit_nlinear trust
// region (Levenberg-Marquardt with geodesic acceleration off, scaled by More's method).
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace ngf::rheology {

// A fit that cannot give a trustworthy answer: too few points, a singular Jacobian, no convergence,
// a non-finite parameter. The message says which, and what to try.
class FitError : public core::Error {
 public:
  using core::Error::Error;
};
// The data do not determine a parameter (a singular Jacobian, an error far beyond the value): the
// model has more parameters than the data constrain, which a caller may answer with a simpler model.
class UndeterminedError : public FitError {
 public:
  using FitError::FitError;
};

struct Dataset {
  std::vector<double> x, y, sigma_x, sigma_y;  // sigma_x may be empty (no x errors)
  std::size_t size() const { return x.size(); }
};

// model(x, p, dmodel/dp) -> value; dmodel/dp has p.size() entries. dmodel_dx for x errors (optional).
struct Model {
  std::string name;
  std::vector<std::string> parameters;
  std::function<double(double x, const std::vector<double>& p, double* grad)> f;
  std::function<double(double x, const std::vector<double>& p)> dfdx;  // may be empty
};

struct FitResult {
  std::vector<double> p, se;                   // se: sqrt(diag(cov)) scaled by max(1, sqrt(chi2/dof))
  std::vector<std::vector<double>> covariance;  // unscaled (from the standard errors of the data)
  double chi2 = 0;
  std::size_t points = 0, dof = 0, iterations = 0;
  double chi2_per_dof() const { return dof ? chi2 / dof : 0.0; }
};

// Fits model to data from start. With x errors, the weights use the effective variance
// sigma_y^2 + (df/dx sigma_x)^2 at the fitted parameters (two passes). Throws FitError.
FitResult fit(const Model& model, const Dataset& data, const std::vector<double>& start);

// Each point's sigma_y with its x error in quadrature through the model's slope at p (the effective
// variance sigma_y^2 + (df/dx sigma_x)^2); sigma_y when there are no x errors or no slope.
std::vector<double> effective_sigma(const Model& model, const Dataset& data, const std::vector<double>& p);

// The statistics of model at p without fitting (chi^2, covariance, errors, the same checks as fit's;
// x errors in the effective variance at p): for a fit found by other means than fit's solver.
FitResult evaluate(const Model& model, const Dataset& data, const std::vector<double>& p);

// The fit with an intrinsic relative scatter eps added to every point's error, eps chosen so that
// chi^2/dof = 1 (0 if the standard errors alone already explain the residuals). The fitter (data,
// start) -> result is fit with m, or another solver's.
struct ScatterFit {
  FitResult r;
  double eps = 0;
};
using Fitter = std::function<FitResult(const Dataset& data, const std::vector<double>& start)>;
ScatterFit fit_with_scatter(const Model& m, const Dataset& data, const std::vector<double>& start);
ScatterFit fit_with_scatter(const Fitter& fitter, const Dataset& data, const std::vector<double>& start);
// data with eps * |y| added in quadrature to every sigma_y
Dataset with_scatter(const Dataset& data, double eps);

// The weighted straight line y = a + s x (weights 1/sigma_y^2; sigma_y empty: equal weights), with
// standard errors from the weighted covariance scaled by max(1, sqrt(chi2/dof)), as fit's. Throws
// FitError for fewer than 3 points or a single x.
struct LineFit {
  double intercept = 0, slope = 0, intercept_se = 0, slope_se = 0, chi2 = 0;
  std::size_t points = 0;
};
LineFit fit_line(const Dataset& data);

}  // namespace ngf::rheology

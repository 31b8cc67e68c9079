#pragma once
// The constitutive laws fitted by ngf-fit: mu(I) (Jop et al.) and the hyperbola F(Phi) of Zhang &
// Kamrin, plus the supplement's alternatives.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "rheology/nlfit.hpp"

namespace ngf::io {
struct ParameterFile;
}

namespace ngf::rheology {

// mu(I) = mu_s + delta_mu / (I0 / I + 1); parameters {mu_s, delta_mu, I0}.
Model mu_i_model();
// Its linear limit, mu = mu_s + b I (delta_mu, I0 -> infinity at b = delta_mu/I0 fixed): what the data
// determine when they do not reach the form's curvature; parameters {mu_s, b}.
Model mu_i_linear_model();
struct MuI {
  double mu_s, delta_mu, I0;
  double b_linear = 0;  // the linear limit's b (delta_mu and I0 infinite: linear())
  bool linear() const { return !std::isfinite(I0); }
  double mu_2() const { return linear() ? INFINITY : mu_s + delta_mu; }
  double b() const { return linear() ? b_linear : delta_mu / I0; }
  double operator()(double I) const { return linear() ? mu_s + b_linear * I : mu_s + delta_mu * I / (I0 + I); }
  static MuI linear_law(double mu_s, double b) { return {mu_s, INFINITY, INFINITY, b}; }
};
// The paper's values: b = 1.041, mu_s = 0.3704, mu_2 = 0.95 (so I0 = delta_mu / b ~ 0.557).
constexpr MuI paper_mu_i{0.3704, 0.95 - 0.3704, (0.95 - 0.3704) / 1.041};

// F(Phi) = F0 + [-(Phi - Phi*) + branch sqrt((Phi - Phi*)^2 + w^2)] / c; parameters {F0, Phi*, w, c}.
// branch -1: nearly constant at low Phi, linear decrease above Phi*, zero near random close packing
// (the curve the paper's text describes); +1: the printed formula (never vanishes, flat at high Phi).
Model hyperbola_model(int branch);
// the bracket of the hyperbola, -u + branch sqrt(u^2 + w^2), u = Phi - Phi*: F = F0 + bracket / c
inline double hyperbola_bracket(double u, double w, int branch) { return -u + branch * std::sqrt(u * u + w * w); }
struct Hyperbola {
  double F0, phi_star, w, c;
  int branch;
  double operator()(double phi) const;
  // Phi where F = 0; NaN when this branch has no zero.
  double zero() const;
};
// The paper's numbers, on the branch its text describes.
constexpr Hyperbola paper_hyperbola{2.0, 0.58, 0.012409673645990857 /* sqrt(1.54e-4) */, 0.048, -1};

// The supplement's alternative collapses (each against Phi), one formula each; 0 where undefined:
// g d sqrt(rho_s/P) (g as a function of Phi and P), P/(rho_s dv^2) (an equation of state),
// d rho_s dv / eta with eta = tau / shear rate (locally Newtonian), and dv / sqrt(P/rho_s).
inline double pressure_scaled_fluidity(double g, double d, double rho_s, double P) {
  return P > 0 ? g * d * std::sqrt(rho_s / P) : 0;
}
inline double equation_of_state_ratio(double P, double rho_s, double dv) {
  return dv > 0 ? P / (rho_s * dv * dv) : 0;
}
inline double kinetic_viscosity_ratio(double d, double rho_s, double dv, double shear_rate, double tau) {
  return tau > 0 && shear_rate > 0 ? d * rho_s * dv * shear_rate / tau : 0;
}
inline double normalized_velocity_fluctuation(double dv, double P, double rho_s) {
  return P > 0 ? dv / std::sqrt(P / rho_s) : 0;
}

// The locally Newtonian power law of the supplement, g d/dv = A (1 - Phi/Phi_c)^0.75, Phi_c = 0.63.
constexpr double power_law_phi_c = 0.63, power_law_exponent = 0.75;  // (the power law's Phi_c: another quantity)

// The fitted laws from an ngf-fit parameter file; throw InputError naming the file and the missing
// parameter (a file without that fit). A parameter file with the linear mu(I) (mu_form linear: mu_s
// and b only) gives MuI::linear_law.
MuI mu_i_from(const io::ParameterFile& pf);
// The covariance of mu(I)'s parameters as fitted, in the order mu_s, delta_mu, I0 (the linear law: mu_s,
// b): variances from the standard errors, covariances from the cov_ rows (ngf-fit writes both).
std::vector<std::vector<double>> mu_i_covariance_from(const io::ParameterFile& pf);
// the parameter file's metadata key naming mu(I)'s form, and its value's start for the linear limit
inline constexpr const char* mu_form_key = "mu_form";
inline constexpr const char* mu_form_linear = "linear";
Hyperbola hyperbola_from(const io::ParameterFile& pf);

// F(Phi) fitted on each branch asked for (with intrinsic scatter); the data choose the branch: the one
// with the smaller intrinsic scatter eps, on a tie the smaller chi^2. A branch whose fit fails keeps
// its error text.
// The corner limit: as w -> 0 the hyperbola becomes two straight lines meeting at Phi*, and dF/dw -> 0
// at every point, so a fit whose data want a sharp corner ends with a singular Jacobian. Then the branch
// is fitted with w = 0 held (F0, Phi*, c, by an exact 1-d search in Phi*; w's row of the covariance 0)
// and w's profile chi^2, with the
// others refitted at each w, bounds it: w_upper is where chi^2 has risen by 2.71 above its minimum
// (one-sided 95 %). A profile whose minimum is at w > 0 may mean the failure was not the corner: the
// full fit is tried again from there; if that fails too, the corner stands only when w = 0 is within
// 95 % of the minimum (chi^2 is even in w, so flat at 0 and a minimum near it barely lower), and the
// full fit's error otherwise.
struct HyperbolaBranches {
  struct Branch {
    int sign;
    bool ok = false;
    ScatterFit fit;
    std::string error;
    bool w_at_bound = false;  // fitted at w = 0 held (the corner limit)
    double w_upper = 0;       // with w_at_bound: the 95 % upper bound on w (infinity: beyond the profile)
  };
  std::vector<Branch> branches;
  const Branch* best() const;  // throws FitError naming each branch's failure if none was fitted
};
HyperbolaBranches fit_hyperbola_branches(const Dataset& F, const std::vector<double>& start, bool minus, bool plus);

}  // namespace ngf::rheology

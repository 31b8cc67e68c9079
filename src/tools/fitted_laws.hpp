#pragma once
// ngf-fit's result object: fit_laws fills FittedLaws from profiles (values, not paths); the renderers
// (parameter file, Markdown report, collapse table) know no fitting.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/parameters.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "rheology/collapses.hpp"
#include "rheology/f_diagnostics.hpp"
#include "rheology/laws.hpp"
#include "rheology/nlfit.hpp"
#include "rheology/points.hpp"

namespace ngf::tools {

// The μ(I) points: one bulk point per flow, or every unflagged layer.
enum class MuPoints { flow, layers };
// The hyperbola's branch: the data choose (both fitted), or one of them.
enum class Branch { automatic, minus, plus };
const char* to_string(MuPoints m);

// What the fits are asked.
struct FitSettings {
  MuPoints mu_points = MuPoints::flow;
  std::vector<std::string> mu_families{"planar"};
  std::optional<std::array<double, 3>> mu_start;  // mu_s, delta_mu, I0 (default: the paper's)
  std::optional<std::array<double, 4>> f_start;   // F0, phi_star, w, c (default: the paper's)
  Branch branch = Branch::automatic;
  bool include_failed_equilibrium = false;  // also fit flows whose equilibrium check failed
  double mu_max_I = 0.6;  // mu(I) points above this I are left out (the paper's range); <= 0: none
  // b measured without the form: the weighted line through the mu(I) points with I <= this; its slope
  // is what b is at I -> 0 (mu = mu_s + b I + O(I^2))
  double mu_small_I_max = 0.015;
  // F's dense end without the form: the mean g d/dv of the points with Phi >= this
  double F_dense_phi = rheology::dense_end_phi;
  // the families' offsets at equal Phi also over this window (the gravity-chute offset: 0.57-0.59)
  double F_offset_window_lo = 0.57, F_offset_window_hi = 0.59;
  bool fit_mu = true, fit_f = true;
  // a mu(I) whose form the data do not determine (delta_mu and I0 growing together: the points on the
  // form's linear part) is an error, not fitted as its linear limit; F points on one side of the corner
  // are an error, not reported with F0 and Phi* undetermined
  bool strict = false;
};

struct MuFit {
  rheology::ScatterFit fit;  // p = mu_s, delta_mu, I0; or, for the linear limit, mu_s, b
  std::string linear_reason;  // non-empty: the form was degenerate and the linear limit was fitted (why)
  rheology::MuI law;
  double mu_2_se = 0, b_se = 0;
  rheology::Dataset data;          // the points fitted (x = I, y = mu)
  std::vector<std::string> data_flow;  // each point's flow
  std::optional<rheology::LineFit> small_I;  // the line through the points with I <= mu_small_I_max (>= 3 of them)
  std::string small_I_problem;     // why there is none
};

using rheology::Collapses;
using rheology::LogRms;

struct FFit {
  rheology::HyperbolaBranches branches;
  std::size_t best = 0;  // index into branches.branches
  rheology::Hyperbola law;
  double zero = 0, zero_se = 0;  // Phi where F = 0 (NaN: none)
  rheology::ZeroAssessment zero_check;  // inside the data, or beyond the densest point (a bound)
  // non-empty: the points lie on one side of the corner (fewer than max(3, 5 %) on the other), which
  // determines F's slope there and its zero but not F0 and Phi* (the fit puts the corner at a data edge
  // or lets it wander): why, and the slope over the data with its error
  std::string one_sided;
  double slope = 0, slope_se = 0;
  // the branch by the other criterion than the one used (intrinsic scatter: branches.branches[best]):
  // the smaller RMS of ln residuals (unweighted); ln_rms per branch (as branches.branches; NaN: not fitted)
  // over the points where the branch is positive, beyond_zero the flowing points where it is not (their ln
  // residual is unbounded, so a branch with fewer of them wins before the RMS is compared)
  std::vector<double> ln_rms;
  std::vector<std::size_t> beyond_zero;
  int branch_by_ln_rms = 0;
  int branch_by_scatter() const { return branches.branches[best].sign; }
  rheology::FamilyComparison families;  // F per family, each family against the others' F
  // d ln(g d/dv)/d ln I at fixed Phi: all points, then per family (nullopt: too few points)
  std::optional<rheology::LnIDependence> ln_I;
  std::vector<std::pair<io::FlowFamily, std::optional<rheology::LnIDependence>>> ln_I_family;
  Collapses collapses;
};

struct FittedLaws {
  FitSettings settings;
  std::vector<rheology::Flow> flows;
  std::vector<std::string> without_layers, failed_equilibrium, beyond_mu_range;  // named in the report
  std::vector<rheology::Point> points;  // of the F fit
  std::optional<MuFit> mu;
  std::optional<FFit> F;
};

// The branch (its sign; 0: none) by the RMS of ln residuals: the fewest points beyond its zero, then the
// smaller RMS; signs, ln_rms (NaN: not fitted) and beyond_zero run in parallel.
int branch_by_ln_rms(const std::vector<int>& signs, const std::vector<double>& ln_rms,
                     const std::vector<std::size_t>& beyond_zero);

FittedLaws fit_laws(std::vector<io::ProfileFile> profiles, const FitSettings& settings);

// a fit's covariance scaled by its chi^2 per degree of freedom where that exceeds 1 (fit_command.cpp)
double scaled_cov(const rheology::FitResult& r, std::size_t a, std::size_t b);
io::ParameterFile parameter_file(const FittedLaws& laws);
std::string fit_report(const FittedLaws& laws);  // Markdown
io::Table collapse_table(const FittedLaws& laws);

}  // namespace ngf::tools

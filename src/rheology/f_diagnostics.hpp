#pragma once
// What the F(Phi) data show beyond the fitted curve (issue 30): whether F's zero lies inside the data or
// beyond the densest point (then a bound, not a measurement); the branch each criterion prefers; F per
// family and each family's residuals against the others' F at equal Phi; and the partial dependence of
// ln(g d/dv) on ln I at fixed Phi. Value-taking functions over the collapse points.
#include <optional>
#include <string>
#include <vector>

#include "io/flow_family.hpp"
#include "rheology/laws.hpp"
#include "rheology/points.hpp"

namespace ngf::rheology {

// Where F's zero lies against the data. The densest points (Phi within band of the densest) give F
// there: their mean g d/dv with a standard error across flows (layers of one flow are correlated).
// A zero beyond the densest Phi is extrapolated: the data bound it (zero > densest_phi, with F still
// densest_gn there), they do not measure it.
struct ZeroAssessment {
  double densest_phi = 0;
  double densest_gn = 0, densest_gn_se = 0;  // mean g d/dv of the points within band of densest_phi
  std::size_t densest_points = 0, densest_flows = 0;
  bool beyond_data = false;  // the fitted zero lies above densest_phi (or the branch has none)
  // the mean g d/dv of the points with Phi >= dense_phi (the dense end as a number that does not need
  // the fitted form), standard error across flows; points 0 where there are none
  double dense_phi = 0;
  struct Mean {
    double mean = 0, se = 0;
    std::size_t points = 0, flows = 0;
  } dense;
};
// F's dense end as the fits, the reports and the studies count it: the layers at Phi >= this
inline constexpr double dense_end_phi = 0.63;
ZeroAssessment assess_zero(const std::vector<Point>& points, double zero, double band = 0.005, double dense_phi = dense_end_phi);

// Mean and standard error over groups: each flow's mean first, then the mean of those with the
// standard error across flows (one flow: the layers' standard error, flagged).
struct GroupedMean {
  double mean = 0, se = 0;
  std::size_t points = 0, flows = 0;
};
GroupedMean grouped_mean(const std::vector<double>& values, const std::vector<int>& flow);

// F fitted on one family's points alone (both branches, the better by intrinsic scatter).
struct FamilyF {
  io::FlowFamily family;
  std::size_t points = 0;
  double phi_min = 0, phi_max = 0;
  bool ok = false;
  Hyperbola law{};
  std::string error;  // why there is no fit
};
// Residuals ln(g d/dv / F_other(Phi)) of one family's points against another family's F, in Phi bins,
// over the Phi range where the other family has data (equal Phi).
struct FamilyResidualBin {
  double phi_lo = 0, phi_hi = 0;
  GroupedMean residual;
};
struct FamilyResiduals {
  io::FlowFamily family, against;
  GroupedMean overall;  // every point in the overlap
  GroupedMean window;   // the points with Phi in the window asked for (points 0: none)
  std::vector<FamilyResidualBin> bins;
};
struct FamilyComparison {
  std::vector<FamilyF> fits;
  std::vector<FamilyResiduals> residuals;  // each ordered pair of fitted families with an overlap
};
FamilyComparison compare_families(const std::vector<Point>& points, const std::vector<double>& start,
                                  double bin_width = 0.01, double window_lo = 0.57, double window_hi = 0.59);

// d ln(g d/dv) / d ln I at fixed Phi: the within-bin least-squares slope (each Phi bin its own
// intercept), with the standard error from the residuals and a delete-one-flow jackknife error (the
// layers of one flow are not independent); nullopt with fewer than 3 points in bins of 2 or more.
struct LnIDependence {
  double slope = 0, se = 0, se_jackknife = 0;
  std::size_t points = 0, bins = 0, flows = 0;
};
std::optional<LnIDependence> ln_I_dependence(const std::vector<Point>& points, double bin_width = 0.005);

}  // namespace ngf::rheology

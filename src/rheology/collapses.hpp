#pragma once
// The supplement's comparison of collapses (Table S1): how well g d/dv collapses on F(Phi) against the
// alternatives it names (g(dv, P), g(Phi, P), an equation of state, a locally Newtonian viscosity), each
// as the RMS of log residuals about a smooth curve, per family and overall.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "rheology/laws.hpp"
#include "rheology/points.hpp"

namespace ngf::rheology {

// RMS of log residuals about a model or collapse, per family (0..3) and overall (4).
struct LogRms {
  std::array<double, 5> rms{};
  std::array<std::size_t, 5> n{};  // points used
  std::size_t skipped = 0;         // y <= 0 or model <= 0
  std::size_t model_not_positive = 0;  // of those, y > 0 where the model is <= 0 (a point beyond its zero)
};

// The RMS of ln(y/model) over the points with y > 0 and model > 0, per point's family and overall.
LogRms log_rms(const std::vector<Point>& points, const std::vector<double>& y, const std::vector<double>& model);

// A smooth single-valued curve through (x, ln y): a cubic in x fitted by least squares, evaluated at
// every x (NaN everywhere with fewer than 6 usable points or no spread in x).
std::vector<double> cubic_smoother(const std::vector<double>& x, const std::vector<double>& y);

// The supplement's alternative collapses, per point of the F fit, and how well each collapses.
struct Collapses {
  std::vector<double> gn, F_fit, F_paper, power_law;              // g d/dv and the models
  std::vector<double> dv_normalized, g_pressure_scaled, eos, kinetic;  // the alternatives' variables
  double power_law_A = 0;
  std::vector<std::pair<std::string, LogRms>> rows;  // model or collapse -> RMS of ln residuals
};

Collapses alternative_collapses(const std::vector<Point>& points, const Hyperbola& F_fit);

}  // namespace ngf::rheology

#pragma once
// Piecewise-linear interpolation of tabulated y(x), x increasing; held constant beyond the ends.
#include <algorithm>
#include <vector>

namespace ngf::core {

inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double t) {
  if (t <= x.front()) return y.front();
  if (t >= x.back()) return y.back();
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin()) - 1;
  return y[k] + (t - x[k]) / (x[k + 1] - x[k]) * (y[k + 1] - y[k]);
}

}  // namespace ngf::core

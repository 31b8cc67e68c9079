#include "stats/jackknife.hpp"

#include <cmath>

namespace ngf::stats {

double Jackknife::standard_error() const {
  if (n_ < 2) return 0;
  const double m = static_cast<double>(n_);
  return std::sqrt((m - 1) / m * m2_);
}

double jackknife_se(std::span<const double> leave_one_out) {
  Jackknife j;
  for (double t : leave_one_out) j.add(t);
  return j.standard_error();
}

}  // namespace ngf::stats

#include "study/incline_friction.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "io/metadata_keys.hpp"

namespace ngf::study {

FrictionRatio friction_over_slope(const io::ProfileFile& p) {
  FrictionRatio f;
  if (!p.table.meta.has(io::key::theta_deg)) throw core::InputError(p.source() + ": no theta_deg (not an incline's profile?)");
  f.theta_deg = p.table.meta.number(io::key::theta_deg);
  const double slope = std::tan(f.theta_deg * std::numbers::pi / 180);
  const auto& mu = p.value(io::q_friction_coefficient);
  const auto& flags = p.flags();
  double s = 0, s2 = 0;
  for (std::size_t r = 0; r < p.rows(); ++r) {
    if (flags[r] != 0) continue;
    const double x = mu[r] / slope;
    s += x, s2 += x * x;
    ++f.layers;
  }
  if (!f.layers) throw core::InputError(p.source() + ": no unflagged layer to measure tau/P on");
  const double n = static_cast<double>(f.layers);
  f.mean = s / n;
  f.sd = f.layers > 1 ? std::sqrt(std::max(0.0, (s2 - n * f.mean * f.mean) / (n - 1))) : 0;
  return f;
}

}  // namespace ngf::study

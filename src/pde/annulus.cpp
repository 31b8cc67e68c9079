#include "pde/annulus.hpp"

#include <numbers>

#include "core/error.hpp"

namespace ngf::pde {

double shear_stress_from_torque(double T, double r) { return T / (2 * std::numbers::pi * r * r); }
double torque_per_length(double r, double tau) { return 2 * std::numbers::pi * r * r * tau; }

std::vector<double> angular_velocity(const std::vector<double>& r, const std::vector<double>& g, const std::vector<double>& mu,
                                     double omega_outer) {
  const std::size_t n = r.size();
  if (g.size() != n || mu.size() != n) throw core::InputError("angular velocity: r, g and mu differ in length");
  std::vector<double> w(n, omega_outer);
  for (std::size_t k = n - 1; k-- > 0;) {
    if (!(r[k] > 0) || !(r[k + 1] > r[k])) throw core::InputError("angular velocity: radii must be > 0 and increase");
    const double f0 = g[k] * mu[k] / r[k], f1 = g[k + 1] * mu[k + 1] / r[k + 1];
    w[k] = w[k + 1] + 0.5 * (f0 + f1) * (r[k + 1] - r[k]);
  }
  return w;
}

}  // namespace ngf::pde

#pragma once
// Annular (cylindrical Couette) shear about an axis (issue 45): the inner cylinder turns, the outer one is
// fixed, and the flow is azimuthal, v_theta = omega(r) r. Steady, with no gravity, the azimuthal momentum
// balance makes the torque through every shell the same: T / L = 2 pi r^2 tau_r_theta, so the shear stress
// falls as 1/r^2 and mu = tau/P falls outwards through mu_s at the local rheology's yield radius. The
// shear rate is gamma_dot = -r d omega/dr (omega falls outwards), and g = gamma_dot / mu.
#include <vector>

namespace ngf::pde {

// tau_r_theta at radius r from the torque per unit length: T / (2 pi r^2 L)
double shear_stress_from_torque(double torque_per_length, double r);
// the torque per unit length through the shell at r: 2 pi r^2 tau
double torque_per_length(double r, double tau);

// omega(r) from the fluidity at the nodes r (increasing), d omega/dr = -g mu / r, integrated inwards from the
// outer wall where omega = omega_outer (0 for a fixed wall: no slip) by the trapezoid rule on the nodes
// (second order).
std::vector<double> angular_velocity(const std::vector<double>& r, const std::vector<double>& g, const std::vector<double>& mu,
                                     double omega_outer = 0);

}  // namespace ngf::pde

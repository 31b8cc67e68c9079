#pragma once
// The material's scales (lammps-inputs/material.lmp): the reference pressure P0 that sets the stiffness
// kappa = kn/(P0 d), and the velocity V0 = sqrt(6 P0/(pi rho_s)) (= sqrt(P0 d^3/m) for a grain of mass
// m = rho_s pi d^3/6) in which the paper states its sampling window, ~1.9e4 d/V0 for every flow. Their one
// place: the chains' goal, the studies' windows and the profile's reader use these.
#include <cmath>
#include <numbers>

namespace ngf::core {

inline double reference_pressure(double kn, double kappa, double d) { return kn / (kappa * d); }
inline double reference_velocity(double P0, double rho_s) { return std::sqrt(6 * P0 / (std::numbers::pi * rho_s)); }
// a duration in units of d/V0
inline double in_d_over_V0(double seconds, double kn, double kappa, double d, double rho_s) {
  return seconds * reference_velocity(reference_pressure(kn, kappa, d), rho_s) / d;
}

}  // namespace ngf::core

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

// A stiffness's step counts (material.lmp: dt = sqrt(m/(50 kn)), kn = kappa P0 d, g0 = 0.1 P0 d^2/m), their one
// place: tau = sqrt(d/g0) is sqrt(500 kappa) steps; a scale file's counts are for kappa 1e4, and the same
// physical time at kappa takes sqrt(kappa/1e4) as many (dt ~ 1/sqrt(kappa)). Rounded to the nearest step.
inline long steps_per_tau(double kappa) { return static_cast<long>(std::sqrt(500 * kappa) + 0.5); }
inline long steps_at_stiffness(double steps_at_kappa_1e4, double kappa) {
  return static_cast<long>(steps_at_kappa_1e4 * std::sqrt(kappa / 1e4) + 0.5);
}
// d/V0 is sqrt(50 kappa) steps (V0 = sqrt(P0 d^3/m), dt = sqrt(m/(50 kappa P0 d))); a wall moving at
// speed_V0 V0 travels travel_d grain diameters in travel_d/speed_V0 of them. Rounded to the nearest step.
inline double steps_per_d_over_V0(double kappa) { return std::sqrt(50 * kappa); }
inline long steps_for_travel(double travel_d, double speed_V0, double kappa) {
  return static_cast<long>(travel_d / speed_V0 * steps_per_d_over_V0(kappa) + 0.5);
}

}  // namespace ngf::core

#pragma once
// The equilibrium checks of the supplement ("Verification of the averaging method"): in steady state
// d sigma_iz/dz + rho_s Phi G_i = 0, so sigma_iz(z) = C_i - rho_s G_i int_0^z Phi dz'. C_zz is
// -P_wall for a pressure-controlled flow without vertical gravity; otherwise the constants are not
// fixed by the flow and are fitted by least squares. A component passes when no layer deviates from
// the prediction by more than the tolerance plus three of its standard errors: a deviation that the
// sampling noise explains is not evidence of a bias, and the report says when the noise is so large
// that the check is weak.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "averaging/profile.hpp"

namespace ngf::averaging {

struct Forcing {
  std::array<double, 3> gravity{0, 0, 0};  // m/s^2
  bool top_pressure = false;               // the top wall is load-controlled
  double wall_pressure = 0;                // Pa (used when top_pressure)
  // the top is a free surface (an incline): the stresses vanish there, so sigma_iz(z) = -rho_s G_i
  // int_z^top Phi dz' with nothing fitted, each deviation relative to the base's stress (the largest)
  bool free_surface = false;
};

struct EquilibriumComponent {
  std::string name;         // "zz", "xz"
  std::string expectation;  // what equilibrium demands, in words
  std::size_t layers = 0;   // checked layers
  double constant = 0;      // Pa, C_i (imposed or fitted)
  bool fitted = true;
  double scale = 0;         // Pa, max |predicted sigma| over the checked layers
  std::string relative_to;  // zz: the local predicted |sigma_zz|; xz: scale
  double max_rel = 0, rms_rel = 0;  // relative deviation |sigma - predicted| / (local or largest) prediction
  double noise_rel = 0;     // median standard error of sigma / scale (what noise alone gives)
  double max_excess = 0;    // max over layers of (|deviation| - 3 standard errors), relative; >= 0
};

struct EquilibriumCheck {
  std::vector<EquilibriumComponent> components;
  double tolerance = 0.02;
  unsigned excluded_flags = flag_wall | flag_strain | flag_grains;
  bool pass = false;
  std::string problem;  // why the check could not run (no layers), empty otherwise
  // free surface with gravity along x and z: mu = |sigma_xz/sigma_zz| must be |G_x/G_z| = tan(theta) in
  // every layer (a check of the measured stress as much as of the balance); NaN otherwise
  double mu_expected = std::nan(""), mu_mean = std::nan(""), mu_rms_dev = std::nan("");
};

// int_0^z Phi dz' at each layer centre, from the first layer's lower edge (midpoint rule): the shape of
// the predicted stress (predicted_stress).
std::vector<double> integrated_packing(const std::vector<double>& phi, double layer_width);
// The stress momentum balance predicts from the packing: constant - rho_s G int_0^z Phi dz' per layer,
// for the component whose body force is G (sigma_zz: G_z; sigma_xz: G_x). One formula for the check
// and the figures.
std::vector<double> predicted_stress(const std::vector<double>& phi, double layer_width, double rho_s, double G,
                                     double constant);

EquilibriumCheck check_equilibrium(const Profile& p, const Forcing& f, double tolerance,
                                   unsigned excluded_flags = flag_wall | flag_strain | flag_grains);

// The balance of steady annular flow without body forces (cylindrical shells): the azimuthal momentum
// d(r^2 sigma_rt)/dr = 0, so r^2 sigma_rt = C on every shell (the torque per unit length on each cylinder,
// T/L = 2 pi C, the same at the inner and the outer wall), and the radial d sigma_rr/dr + (sigma_rr -
// sigma_tt)/r = 0, so sigma_rr(r) = C_rr - int_r0^r (sigma_rr - sigma_tt)/r' dr' (the hoop difference as
// measured). Components "rt" (C by least squares, relative to the largest predicted |sigma_rt|) and "rr"
// (relative to the local predicted |sigma_rr|), judged as check_equilibrium's.
EquilibriumCheck check_annulus_balance(const Profile& p, double tolerance, unsigned excluded_flags = flag_wall | flag_strain | flag_grains);
// the torque per unit length on each cylinder from the check's rt component, 2 pi C (N m/m)
double annulus_torque_per_length(const EquilibriumCheck& c);

// A few lines for stderr: per component, layers, max and RMS deviation, noise level, verdict; the
// constants in stress_unit (Pa; N/m in 2-D; the lj unit in an lj run).
std::string format_report(const EquilibriumCheck& c, const std::string& flow, const std::string& stress_unit = "Pa");

}  // namespace ngf::averaging

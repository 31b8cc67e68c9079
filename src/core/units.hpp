#pragma once
// The unit system of a run's numbers, and how a quantity's unit is written in it. SI throughout, unless
// a run says LAMMPS's lj units (ngf-bin --units lj, or the dump's ITEM: UNITS): then lengths are in
// sigma, times in tau, masses in the mass unit, energies in epsilon, and every label says so: a column
// z[sigma], a pressure [epsilon/sigma^3], a key d_sigma. The numbers themselves are never converted
// (an lj run has no SI scale); the project's formulas are dimensionally consistent, so its
// dimensionless results (mu, I, g d/dv, Phi, A) are the same in either system.
#include <optional>
#include <string>
#include <string_view>

namespace ngf::core {

enum class Units { si, lj };

inline const char* units_name(Units u) { return u == Units::lj ? "lj" : "si"; }
inline std::optional<Units> parse_units(std::string_view s) {
  if (s == "si") return Units::si;
  if (s == "lj") return Units::lj;
  return std::nullopt;
}

// An SI unit as the files write it ("m", "m/s", "m^2/s^2", "Pa", "kg/m^3", "1/s", "1") in the unit
// system u: each SI symbol replaced by its lj counterpart.
std::string unit_label(std::string_view si, Units u);
// A header key whose name ends in its SI unit ("d_m", "P_wall_Pa", "gravity_m_per_s2", "dt_s") as
// written in u ("d_sigma", "P_wall_epsilon_per_sigma3", ...); other keys unchanged ("mu_s" is a
// friction coefficient, not seconds).
std::string key_in_units(const std::string& key, Units u);
// The inverse: a key as an lj file writes it, in the SI-suffixed name the code uses; others unchanged.
std::string canonical_key(const std::string& key);

}  // namespace ngf::core

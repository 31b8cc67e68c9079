#pragma once
// LAMMPS's fix ave/time output (mode scalar): "# Time-averaged data for fix ID", "# TimeStep NAME NAME ...", then a
// row per output step. in.annulus writes one per sampled part (the outer load, the outer wall's innermost radius,
// the torque r x F on each cylinder). The reading side's one owner: columns by their LAMMPS names.
#include <string>
#include <vector>

namespace ngf::io {

struct AveTimeFile {
  std::string source;
  std::vector<std::string> names;          // after TimeStep, as LAMMPS wrote them (c_torque_inner, v_P_outer)
  std::vector<std::vector<double>> data;   // column-major, the TimeStep column first
  std::size_t rows() const { return data.empty() ? 0 : data[0].size(); }
  // Throws InputError naming the file when it has no such column.
  const std::vector<double>& column(const std::string& name) const;
};
// Throws InputError naming the file and line for a file without the "# TimeStep" header, a row with another
// number of fields, or a field that is not a number; a file without rows is refused too.
AveTimeFile read_ave_time(const std::string& path);

// in.annulus's names (its fix torques)
inline constexpr const char* ave_torque_inner = "c_torque_inner";
inline constexpr const char* ave_torque_outer = "c_torque_outer";

}  // namespace ngf::io

#pragma once
// Typed errors. The library throws these and never prints; each tool's main prints
// "ngf-<tool>: <what()>" and exits non-zero.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace ngf::core {

// What the user can do about an error, in the library's terms. The library names no option: each
// tool's main turns a remedy into its own flags (apps/app_common.hpp) and appends it to the message.
enum class Remedy {
  none,
  give_grain_diameter,   // d unknown
  give_solid_density,    // rho_s unknown
  give_time_step,        // no ITEM: TIME and no dt
  give_wall_types,       // no wall grains where the walls were expected
  give_cylinder_walls,   // a wall type neither inside nor outside the flowing grains about a cylinder's axis
  give_stress_columns,   // no per-atom stress, or not the named one
  give_binary_columns,   // an old binary dump without column names
  fewer_block_frames,    // blocks too long for the frames
  other_solver,          // Newton did not converge
  newton_solver,         // the transient route cannot represent g (it underflows): Newton works on ln g
  rebin_with_velocity_square,  // the layer data lack a field the chosen mean velocity needs
  allow_gaps,            // parts of a chain with one missing between them
  give_f_start,          // 2-D profiles: the paper's 3-D F(Phi) is no start for area fractions
  give_dimension,        // the data do not tell a 2-D run from a 3-D one
  drop_or_trust_density,   // a solid density given that the grains' masses contradict
  drop_or_trust_diameter,  // a grain diameter given that the grains' diameters contradict
  drop_or_trust_time_step, // a time step given that the dump's ITEM: TIME contradicts
  check_metadata,          // the metadata file contradicts the dump (another run's?)
  give_units,              // SI assumed, but the data look like lj units
  drop_or_trust_given_d,   // ngf-average: a d given that the layer data carry otherwise
  drop_or_trust_given_rho_s,
  drop_or_trust_given_gravity,
  drop_or_trust_given_wall_pressure,
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what, Remedy remedy = Remedy::none) : std::runtime_error(what), remedy_(remedy) {}
  Remedy remedy() const { return remedy_; }

 private:
  Remedy remedy_;
};
// Malformed or inconsistent input data; the message starts with "file:line:" or "file: frame N:".
class InputError : public Error {
 public:
  using Error::Error;
};
// Options that contradict each other or the data.
class UsageError : public Error {
 public:
  using Error::Error;
};
// The operating system refused (open, write, rename).
class IoError : public Error {
 public:
  using Error::Error;
};

// "file:line" for messages.
inline std::string at(const std::string& file, std::int64_t line) {
  return file + ":" + std::to_string(line);
}

}  // namespace ngf::core

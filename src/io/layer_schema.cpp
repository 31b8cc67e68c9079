#include "io/layer_schema.hpp"

namespace ngf::io {

const std::array<FieldInfo, field_count> field_info = {{
    {"packing_fraction", "1"},
    {"mean_diameter", "m"},
    {"grain_count", "1"},
    {"velocity_x", "m/s"},
    {"velocity_y", "m/s"},
    {"velocity_z", "m/s"},
    {"velocity_square_mean", "m^2/s^2"},
    {"granular_temperature", "m^2/s^2"},
    {"stress_contact_xx", "Pa"},
    {"stress_contact_yy", "Pa"},
    {"stress_contact_zz", "Pa"},
    {"stress_contact_xy", "Pa"},
    {"stress_contact_xz", "Pa"},
    {"stress_contact_yz", "Pa"},
    {"stress_kinetic_xx", "Pa"},
    {"stress_kinetic_yy", "Pa"},
    {"stress_kinetic_zz", "Pa"},
    {"stress_kinetic_xy", "Pa"},
    {"stress_kinetic_xz", "Pa"},
    {"stress_kinetic_yz", "Pa"},
}};

}  // namespace ngf::io

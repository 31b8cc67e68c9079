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

namespace {
const std::array<FieldInfo, field_count> cylindrical_field_info = {{
    {"packing_fraction", "1"},
    {"mean_diameter", "m"},
    {"grain_count", "1"},
    {"velocity_r", "m/s"},
    {"angular_velocity", "1/s"},
    {"velocity_z", "m/s"},
    {"velocity_square_mean", "m^2/s^2"},
    {"granular_temperature", "m^2/s^2"},
    {"stress_contact_rr", "Pa"},
    {"stress_contact_tt", "Pa"},
    {"stress_contact_zz", "Pa"},
    {"stress_contact_rt", "Pa"},
    {"stress_contact_rz", "Pa"},
    {"stress_contact_tz", "Pa"},
    {"stress_kinetic_rr", "Pa"},
    {"stress_kinetic_tt", "Pa"},
    {"stress_kinetic_zz", "Pa"},
    {"stress_kinetic_rt", "Pa"},
    {"stress_kinetic_rz", "Pa"},
    {"stress_kinetic_tz", "Pa"},
}};
}  // namespace

const std::array<FieldInfo, field_count>& field_info_for(LayerGeometry g) {
  return g == LayerGeometry::cylindrical ? cylindrical_field_info : field_info;
}

}  // namespace ngf::io

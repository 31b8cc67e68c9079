#pragma once
// The layer data's schema (ngf-bin writes it, ngf-average reads it): the per-layer fields with their
// names and units, and one frame of them with the walls' heights. The format's one owner: the HDF5 and
// TSV writers and readers (layer_writer, layer_reader) and the binning that fills a frame use these.
#include <array>
#include <cstdint>
#include <vector>

namespace ngf::io {

enum Field : int {
  packing_fraction,
  mean_diameter,
  grain_count,  // grains with non-zero weight in the layer
  velocity_x,
  velocity_y,
  velocity_z,
  velocity_square_mean,  // weighted mean of |v|^2 (for temperatures about other mean velocities)
  granular_temperature,  // weighted mean of |v - v_mean(z_j)|^2 (the paper's T, not divided by 3)
  stress_contact_xx,
  stress_contact_yy,
  stress_contact_zz,
  stress_contact_xy,
  stress_contact_xz,
  stress_contact_yz,
  stress_kinetic_xx,
  stress_kinetic_yy,
  stress_kinetic_zz,
  stress_kinetic_xy,
  stress_kinetic_xz,
  stress_kinetic_yz,
  field_count
};

struct FieldInfo {
  const char* name;
  const char* unit;
};
extern const std::array<FieldInfo, field_count> field_info;  // planar layers'

// What a "layer" is: a planar slab (the default), or a cylindrical shell about an axis parallel to the
// layers' z (binning/cylinder_cells.hpp), whose fields' slots hold polar components under their own names:
// velocity_r, angular_velocity, velocity_z; stress_*_rr, tt, zz, rt, rz, tz. The metadata say which
// (key::geometry); a file's fields are read and written under its geometry's names.
enum class LayerGeometry { planar, cylindrical };
inline constexpr const char* geometry_cylindrical = "cylindrical shells";  // the value of key::geometry
const std::array<FieldInfo, field_count>& field_info_for(LayerGeometry g);

struct LayerFrame {
  std::int64_t timestep = 0;
  double time = 0;
  double wall_bottom_z = 0, wall_top_z = 0;  // m: mean(z + R) / mean(z - R) of the wall's grains (box bounds if none)
  // m: the faces the flowing grains touch: mean(z + R) of the bottom wall's grains within one wall-grain
  // diameter of its highest z + R, mean(z - R) of the top wall's within one of its lowest (box bounds if none)
  double wall_bottom_face_z = 0, wall_top_face_z = 0;
  // m: a free top (no top wall): the free surface found in this frame (binning::free_surface_height); the
  // file then has the dataset frames/free_surface_z (TSV: the column free_surface_z), else it is unused
  double free_surface_z = 0;
  double origin_z = 0;                       // m, height of the grid's lower edge
  std::int64_t flow_grains = 0;
  std::array<std::vector<double>, field_count> field;  // each n_layers long
};

}  // namespace ngf::io

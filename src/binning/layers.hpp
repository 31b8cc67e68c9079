#pragma once
// Per-frame layer sums (Zhang & Kamrin supplement, "The averaging method"): horizontal slabs of width
// w fixed to the bottom wall; packing fraction, mean diameter, mean velocity, granular temperature and
// the stress tensor (contact part from LAMMPS's per-atom virial, kinetic part from the velocity
// fluctuations about the interpolated instantaneous layer mean).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dump/frame.hpp"

namespace ngf::binning {

enum class Weighting {
  cross_section,  // the paper: area of the grain's cross-section with the layer's mid-plane
  slab,           // exact volume of the grain inside the slab, divided by w
};
Weighting parse_weighting(const std::string& s);
const char* to_string(Weighting w);

enum class Origin {
  bottom_wall,  // grid starts at the bottom wall's surface, mean(z + R) of its grains, in each frame
  box_bottom,   // grid starts at the box's lower z bound
};

// Which atom types are flowing grains and which are wall grains.
struct GrainClasses {
  std::vector<int> flow_types;         // empty: every type that is not a wall type
  std::vector<int> bottom_wall_types;  // explicitly bottom
  std::vector<int> top_wall_types;     // explicitly top
  std::vector<int> wall_types;         // bottom or top, found from the data by resolve_wall_types()
};

// The wall types of c assigned to the bottom or the top wall from the first frame: a type whose grains
// all lie below the flowing grains' centre of mass is bottom, all above it top. Throws InputError
// naming the frame for a wall type without grains, one whose grains lie on both sides (it straddles
// the flowing packing: give each wall its own type), or a frame without flowing grains.
GrainClasses resolve_wall_types(const GrainClasses& c, const dump::Frame& first);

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
extern const std::array<FieldInfo, field_count> field_info;

struct BinSettings {
  double layer_width = 0;  // m
  int n_layers = 0;
  Weighting weighting = Weighting::cross_section;
  Origin origin = Origin::bottom_wall;
  double rho_s = 2500;  // kg/m^3, for masses when the dump has none
  double dt = 0;        // s per step, for the time when the dump has no ITEM: TIME
  GrainClasses classes;  // wall_types resolved (resolve_wall_types): LayerBinner takes bottom/top types only
  // flat walls (fix wall/gran planes, no wall grains): the bottom and top wall heights, m, every frame
  std::optional<std::array<double, 2>> flat_walls;
  bool stress = true;
};

struct LayerFrame {
  std::int64_t timestep = 0;
  double time = 0;
  double wall_bottom_z = 0, wall_top_z = 0;  // m: mean(z + R) / mean(z - R) of the wall's grains (box bounds if none)
  // m: the faces the flowing grains touch: mean(z + R) of the bottom wall's grains within one wall-grain
  // diameter of its highest z + R, mean(z - R) of the top wall's within one of its lowest (box bounds if none)
  double wall_bottom_face_z = 0, wall_top_face_z = 0;
  double origin_z = 0;                       // m, height of the grid's lower edge
  std::int64_t flow_grains = 0;
  std::array<std::vector<double>, field_count> field;  // each n_layers long
};

class LayerBinner {
 public:
  explicit LayerBinner(BinSettings s);
  LayerFrame bin(const dump::Frame& frame) const;
  // Wall heights of a frame (used to set up the grid before binning): the means over each wall's grains
  // and the faces the flow touches (LayerFrame).
  struct WallHeights {
    double bottom = 0, top = 0, bottom_face = 0, top_face = 0;
  };
  WallHeights wall_heights(const dump::Frame& frame) const;

 private:
  enum Role : unsigned char { ignore, flow, bottom, top };
  Role role(const dump::Frame& f, std::size_t i) const;
  BinSettings s_;
  std::array<unsigned char, 256> type_role_{};  // per atom type (types >= 256 are looked up in lists)
};

}  // namespace ngf::binning

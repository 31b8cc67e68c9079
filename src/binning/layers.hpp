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
#include "io/layer_schema.hpp"

namespace ngf::binning {

enum class Weighting {
  cross_section,  // the paper: area of the grain's cross-section with the layer's mid-plane
  slab,           // exact volume of the grain inside the slab, divided by w
};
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

// Whether grains of type t flow (not a wall type, and among flow_types when those are given).
bool is_flow(const GrainClasses& c, int t);
// Whether the frame has a grain of a flowing type (a pour's first frames have none).
bool has_flowing_grains(const GrainClasses& c, const dump::Frame& f);

// What a frame's own columns say of the numbers a user (or a default) also sets, over its flowing grains
// (wall grains may be made heavier or of one size): the solid density, their masses over their volumes
// (areas in 2-D; none without a mass column) and their mean diameter. Compared with the given values by
// the tool. (The time step ITEM: TIME gives takes two frames: a run may reset its timestep, not its time.)
struct FrameCarries {
  std::optional<double> density, mean_diameter;
  std::size_t grains = 0;
};
FrameCarries frame_carries(const GrainClasses& c, const dump::Frame& f, int dimension);

// The run's dimension from a frame in the layers' frame (dump::axis_permutation(normal_axis)):
// 2 when no grain moves along a horizontal axis (LAMMPS's dimension 2 keeps every grain in the plane)
// and the box is thinner than two of its largest grains there, or 2 is asked; else 3. asked (2 or 3,
// 0: from the data) must agree with the data; a thick box with no grain moving along one horizontal
// axis and grains moving along the other is refused unless asked (Remedy::give_dimension). Throws InputError naming the frame for a monolayer (a box no thicker
// than its largest grain whose grains move across it), for a 2-D run whose plane contains no axis other
// than the layers' normal (the layers would cut across the plane: give the in-plane gradient axis), or
// for a dimension asked that the data contradict.
struct Plane {
  int dimension = 3;
  int out_of_plane = -1;  // 2-D: the layers' frame axis (0 or 1) across the plane
};
Plane find_plane(const dump::Frame& f, int normal_axis, int asked);

// The free surface of a column of layers (packing fraction phi[k] at heights origin + (k + 1/2) w): the
// height where phi first falls below half its mean over the layers from skip above the origin up to the
// grains' median height (by the integral of phi), linear between the layer centres; the top of the grid
// if it never does, the origin if the column is empty.
double free_surface_height(const std::vector<double>& phi, double origin, double w, double skip);

// the fields and the frame of the layer data (io/layer_schema.hpp), under the binning's names
using io::Field;
using enum io::Field;
using io::FieldInfo;
using io::field_info;
using io::LayerFrame;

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
  // a free top (no top wall, no flat walls): > 0 finds the free surface in each frame (the frame's
  // free_surface_z; wall_top_z stays the box top, so every layer up to it is kept): the height where the
  // layers' packing fraction first falls below half its mean between this height (m) above the base and
  // the grains' median height, linear between the layer centres (free_surface_height)
  double free_surface_skip = 0;
  // 2-D (disks): packing fraction = area fraction from the chords at each layer's mid-line (slab:
  // the disk's area in the strip over w), stresses per unit length of the layer (LAMMPS's per-atom
  // virial, an energy in 2-D, over the strip's area), masses per disk area
  Plane plane;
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

#pragma once
// Per-frame sums over cylindrical cells about an axis (issue 45: annular shear; issue 46: the split-bottom
// cell), the cylindrical counterpart of LayerBinner: the same fields in a LayerFrame, one "layer" per cell,
// with the vectors and stresses in polar components. What a cell is: a shell r_lo <= r < r_hi of the whole
// periodic height (n_z = 0), or a ring r_lo <= r < r_hi, z_lo <= z < z_hi (the (r, z) cells); cell k =
// iz * n_r + ir. What a grain gives it: the exact volume of the sphere inside it (2-D: the disk's area in
// the ring), so Phi sums to the grains' volume. The axis is the layers' z (the dump's normal axis) through
// (x0, y0). The fields' slots (io/layer_schema.hpp) hold, in this geometry:
//   velocity_x, velocity_y, velocity_z  ->  v_r, omega = sum w v_theta / sum w r (exact for a rigid rotation), v_z
//   stress_*_xx .. yz                   ->  rr, tt, zz, rt, rz, tz (binning::polar_stress)
//   granular_temperature                ->  |v - v_mean(r_i)|^2, the fluctuation about the local mean flow:
//                                           v_r and v_z interpolated in r, and omega(r_i) r_i in theta
// and the frame's walls: wall_bottom_* the inner cylinder's radii, wall_top_* the outer's.
#include <array>
#include <optional>
#include <vector>

#include "binning/cylindrical.hpp"
#include "binning/layers.hpp"

namespace ngf::binning {

struct CellGrid {
  CylinderAxis axis;
  double r_min = 0, dr = 0;
  int n_r = 0;
  double z_min = 0, dz = 0;
  int n_z = 0;  // 0: shells over the whole height
  int cells() const { return n_r * (n_z > 0 ? n_z : 1); }
  int index(int ir, int iz) const { return iz * n_r + ir; }
  double r_lo(int ir) const { return r_min + ir * dr; }
  double r_mid(int ir) const { return r_min + (ir + 0.5) * dr; }
};

struct CylinderSettings {
  CellGrid grid;
  int dimension = 3;     // 2: disks in the plane normal to the axis
  double rho_s = 2500;   // kg/m^3, for masses when the dump has none
  double dt = 0;         // s per step, for the time when the dump has no ITEM: TIME
  GrainClasses classes;  // bottom_wall_types: the inner cylinder's, top_wall_types: the outer's
  bool stress = true;
};

// The wall types of c assigned to the inner or the outer cylinder from the first frame: a type whose grains
// all lie nearer the axis than every flowing grain's centre is inner, all farther outer. Throws InputError
// naming the frame for a type that does neither (it straddles the flowing grains), or without grains.
GrainClasses resolve_cylinder_walls(const GrainClasses& c, const CylinderAxis& axis, const dump::Frame& first);

// A cylinder's run is 2-D (disks in the plane normal to the axis, the layers' z) when no grain moves along the
// axis and the box is thinner than two of its largest grains there, or when asked (2 or 3, 0: from the data);
// throws InputError naming the frame when the data contradict what is asked.
Plane cylinder_plane(const dump::Frame& f, int asked);

// Shells average over theta, which a scene that is not axisymmetric about the axis makes meaningless (a
// drum's heap under gravity across the axis, an axis given off the cell's centre). In one frame, per shell of
// the grid (over its whole height), the flowing grains' centres in eight equal sectors of theta: a shell is
// uneven when its emptiest sector holds under a third of the sectors' mean n and under n - 5 sqrt(n), five
// Poisson deviations (a uniform shell of 89 grains held 5 in one sector and 17 in another, seen in our
// annulus: chance, not a heap; a shell needs a mean above 25 grains per sector before it can be uneven).
// Returns the shell with the emptiest sector relative to its mean among the uneven, nullopt when none is.
struct SectorImbalance {
  double r = 0;  // the shell's centre
  int fewest = 0, grains = 0;
  double mean = 0;  // grains per sector
};
std::optional<SectorImbalance> theta_imbalance(const dump::Frame& f, const CellGrid& grid, const GrainClasses& c);

class CylinderBinner {
 public:
  explicit CylinderBinner(CylinderSettings s);
  // Throws InputError naming the frame when it has no time, no stress columns that are asked for, or
  // flowing grains beyond the walls' faces.
  LayerFrame bin(const dump::Frame& frame) const;
  // the walls' radii: the means over each wall's grains of r + R (inner) and r - R (outer), and the faces the
  // flow touches (the mean over the grains within a wall-grain diameter of the outermost); 0 and the grid's
  // outer edge where a wall has no grains
  struct WallRadii {
    double inner = 0, outer = 0, inner_face = 0, outer_face = 0;
  };
  WallRadii wall_radii(const dump::Frame& frame) const;

 private:
  CylinderSettings s_;
};

}  // namespace ngf::binning

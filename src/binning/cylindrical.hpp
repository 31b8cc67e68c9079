#pragma once
// Cylindrical cells about an axis (annular shear; the split-bottom cell's (r, z) cells), the geometry a
// grain's weights and its vectors and stresses need; the axis is parallel to the layers' z through
// (x0, y0). What a cell is, and what a grain gives it: the exact volume of the sphere inside the cell (a
// shell r1 <= r < r2, optionally cut to z1 <= z < z2), so Phi sums to the grains' volume and no grain is
// counted whole in one shell when it straddles two (the planar layers' cross-section weighting, in r).
#include <array>

namespace ngf::binning {

struct CylinderAxis {
  double x0 = 0, y0 = 0;  // the axis' position in the layers' x-y plane
};

// The area of the intersection of a disk of radius a, centred s from the origin, with the disk of radius
// r about the origin (the lens of two circles; 0 or the smaller disk where one misses or holds the other).
double disk_overlap_area(double a, double s, double r);

// The volume of a sphere of radius R, centred s from the axis, that lies within radius r of the axis:
// the slices' lens areas integrated over the sphere's height (Gauss-Legendre between the heights where
// a slice's circle starts and stops touching r, each piece's ends graded: error below 1e-7 of the sphere's
// volume, Cylindrical.ShellsPartitionTheSphere). Optionally
// only the part with z1 <= z - z_centre < z2 (the (r, z) cells).
double sphere_volume_within_radius(double s, double R, double r);
double sphere_volume_within_radius(double s, double R, double r, double z1, double z2);
// the sphere's volume in the shell r1 <= r < r2 (and z1 <= z - z_centre < z2)
inline double sphere_volume_in_shell(double s, double R, double r1, double r2) {
  return sphere_volume_within_radius(s, R, r2) - sphere_volume_within_radius(s, R, r1);
}

// A point's radius and angle about the axis.
struct PolarPosition {
  double r = 0, theta = 0;  // theta from the x axis, counter-clockwise seen from +z
};
PolarPosition polar_position(const CylinderAxis& a, double x, double y);

// A vector's polar components (v_r, v_theta, v_z) at angle theta: v_r = vx cos + vy sin, v_theta = -vx sin + vy cos.
std::array<double, 3> polar_components(const std::array<double, 3>& v, double theta);

// A symmetric stress (xx, yy, zz, xy, xz, yz) in polar components (rr, tt, zz, rt, rz, tz) at angle theta:
// R sigma R^T with R the rotation by theta about z.
std::array<double, 6> polar_stress(const std::array<double, 6>& s, double theta);

}  // namespace ngf::binning

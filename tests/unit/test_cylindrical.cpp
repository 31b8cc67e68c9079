// binning/cylindrical: a grain's exact share of a cylindrical shell, polar components and the stress in
// (r, theta, z) (issue 45), against closed forms and an independent integration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "binning/cylinder_cells.hpp"
#include "binning/cylindrical.hpp"
#include "core/error.hpp"

using namespace ngf::binning;
constexpr double pi = std::numbers::pi;

TEST(Cylindrical, DiskOverlapArea) {
  EXPECT_NEAR(disk_overlap_area(1, 0, 2), pi, 1e-14);      // inside: the whole smaller disk
  EXPECT_NEAR(disk_overlap_area(2, 0.5, 1), pi, 1e-14);    // the other way round
  EXPECT_EQ(disk_overlap_area(1, 3, 1.5), 0.0);            // apart
  // two unit circles a unit apart: 2 pi/3 - sqrt(3)/2
  EXPECT_NEAR(disk_overlap_area(1, 1, 1), 2 * pi / 3 - std::sqrt(3.0) / 2, 1e-14);
  // continuous where one circle touches the other from inside and from outside
  EXPECT_NEAR(disk_overlap_area(1, 1 - 1e-9, 2), pi, 1e-6);
  EXPECT_NEAR(disk_overlap_area(1, 3 - 1e-9, 2), 0.0, 1e-6);
}

TEST(Cylindrical, ASphereOnTheAxis) {
  // V(r) = 4 pi/3 (R^3 - (R^2 - r^2)^(3/2)) for r < R, all of it beyond
  const double R = 0.5;
  for (double r : {0.01, 0.1, 0.25, 0.4, 0.49, 0.5, 0.7}) {
    const double exact = 4 * pi / 3 * (R * R * R - (r < R ? std::pow(R * R - r * r, 1.5) : 0.0));
    EXPECT_NEAR(sphere_volume_within_radius(0, R, r), exact, 1e-10 * exact) << r;
  }
  // the upper half of it: half of each
  EXPECT_NEAR(sphere_volume_within_radius(0, R, 0.3, 0, 1), 0.5 * sphere_volume_within_radius(0, R, 0.3), 1e-12);
}

// Off the axis: against V(r) = int_0^r rho drho int_0^2pi dtheta 2 sqrt(R^2 - d^2), d^2 = rho^2 + s^2 - 2 rho s
// cos theta (the sphere's chord along z over each point of the disk), summed on a fine midpoint grid.
TEST(Cylindrical, ASphereOffTheAxis) {
  const double R = 0.5;
  for (const auto& [s, r] : std::vector<std::pair<double, double>>{{2.0, 2.0}, {2.0, 1.7}, {0.3, 0.5}, {1.0, 0.9}, {0.7, 0.25}}) {
    const int nr = 1200, nt = 1200;
    double v = 0;
    for (int i = 0; i < nr; ++i) {
      const double rho = (i + 0.5) * r / nr;
      for (int j = 0; j < nt; ++j) {
        const double t = (j + 0.5) * 2 * pi / nt;
        const double d2 = rho * rho + s * s - 2 * rho * s * std::cos(t);
        if (d2 < R * R) v += 2 * std::sqrt(R * R - d2) * rho;
      }
    }
    v *= (r / nr) * (2 * pi / nt);
    const double got = sphere_volume_within_radius(s, R, r);
    EXPECT_NEAR(got, v, 2e-4 * (4 * pi / 3 * R * R * R)) << "s " << s << ", r " << r;
  }
  // wholly inside and wholly outside; a shell boundary far out through the centre cuts it in half
  EXPECT_NEAR(sphere_volume_within_radius(2, R, 2.6), 4 * pi / 3 * R * R * R, 1e-12);
  EXPECT_EQ(sphere_volume_within_radius(2, R, 1.4), 0.0);
  EXPECT_NEAR(sphere_volume_within_radius(1e4, R, 1e4) / (4 * pi / 3 * R * R * R), 0.5, 1e-4);
}

TEST(Cylindrical, ShellsPartitionTheSphere) {
  const double R = 0.5, s = 1.3;
  // (a sum over shells telescopes to V(outer) - V(inner), the ends ASphereOffTheAxis tests: not tested here)
  // the (r, z) cells: z slabs of a shell add up to the shell, each slab integrated on its own
  const double shell = sphere_volume_in_shell(s, R, 1.2, 1.5);
  double slabs = 0;
  for (int k = 0; k < 5; ++k) slabs += sphere_volume_within_radius(s, R, 1.5, -R + 0.2 * k, -R + 0.2 * (k + 1)) -
                                       sphere_volume_within_radius(s, R, 1.2, -R + 0.2 * k, -R + 0.2 * (k + 1));
  // (each slab's quadrature its own: they agree to the quadrature's error, below 1e-7 of the sphere's volume)
  EXPECT_NEAR(slabs, shell, 1e-7 * 4 * pi / 3 * R * R * R);
}

TEST(Cylindrical, PolarComponentsOfARigidRotation) {
  const CylinderAxis axis{0.01, -0.02};
  const double omega = 3.0;
  for (double x : {0.03, -0.01, 0.012}) {
    for (double y : {0.0, 0.05, -0.04}) {
      const auto p = polar_position(axis, x, y);
      // v = omega z x (r - axis)
      const std::array<double, 3> v{-omega * (y - axis.y0), omega * (x - axis.x0), 0.2};
      const auto q = polar_components(v, p.theta);
      EXPECT_NEAR(q[0], 0.0, 1e-12);
      EXPECT_NEAR(q[1], omega * p.r, 1e-12);
      EXPECT_NEAR(q[2], 0.2, 1e-15);
    }
  }
}

TEST(Cylindrical, StressInPolarComponents) {
  // at theta = 0 the polar components are the Cartesian ones; at 90 degrees r is y and theta is -x
  const std::array<double, 6> s{1, 2, 3, 0.4, 0.5, 0.6};
  const auto a = polar_stress(s, 0);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(a[k], s[k], 1e-15);
  const auto b = polar_stress(s, pi / 2);
  EXPECT_NEAR(b[0], 2, 1e-14);     // rr = yy
  EXPECT_NEAR(b[1], 1, 1e-14);     // tt = xx
  EXPECT_NEAR(b[3], -0.4, 1e-14);  // r theta = y (-x) = -xy
  EXPECT_NEAR(b[4], 0.6, 1e-14);   // rz = yz
  EXPECT_NEAR(b[5], -0.5, 1e-14);  // theta z = -xz
  // a pure azimuthal shear tau (rt) written in Cartesian components at theta comes back, trace kept
  for (double th : {0.3, 1.9, -2.5}) {
    const double c = std::cos(th), sn = std::sin(th), tau = 7.0;
    const std::array<double, 6> cart{-2 * tau * sn * c, 2 * tau * sn * c, 0, tau * (c * c - sn * sn), 0, 0};
    const auto p = polar_stress(cart, th);
    EXPECT_NEAR(p[3], tau, 1e-12) << th;
    EXPECT_NEAR(p[0], 0, 1e-12);
    EXPECT_NEAR(p[1], 0, 1e-12);
    EXPECT_NEAR(p[0] + p[1] + p[2], cart[0] + cart[1] + cart[2], 1e-12);
  }
}

// ---------------------------------------------------------------- binning/cylinder_cells: the fields in cells
namespace {
// a frame of grains of diameter d on a square lattice of spacing a in x-y (and along z over the box height
// lz), those with centres between r1 and r2 of the axis (x0, y0) flowing (type 1), with velocities v(x, y)
// and per-atom stresses s(x, y) (stress times volume, LAMMPS's)
template <class V, class S>
ngf::dump::Frame lattice_frame(double x0, double y0, double r1, double r2, double a, double d, double lz, int dimension, V&& vel, S&& str) {
  ngf::dump::Frame f;
  f.header.has_time = true;
  f.header.time = 1;
  f.header.source = "lattice";
  f.header.box.lo = {x0 - r2 - 2, y0 - r2 - 2, 0};
  f.header.box.hi = {x0 + r2 + 2, y0 + r2 + 2, dimension == 2 ? a : lz};
  const int nz = dimension == 2 ? 1 : static_cast<int>(std::round(lz / a));
  std::int64_t id = 0;
  for (double x = x0 - r2; x <= x0 + r2; x += a)
    for (double y = y0 - r2; y <= y0 + r2; y += a) {
      const double r = std::hypot(x - x0, y - y0);
      if (r < r1 || r > r2) continue;
      for (int k = 0; k < nz; ++k) {
        f.id.push_back(++id);
        f.type.push_back(1);
        f.diameter.push_back(d);
        f.x.push_back(x);
        f.y.push_back(y);
        f.z.push_back(dimension == 2 ? 0.5 * a : (k + 0.5) * a);
        const std::array<double, 3> v = vel(x - x0, y - y0);
        f.vx.push_back(v[0]), f.vy.push_back(v[1]), f.vz.push_back(v[2]);
        const std::array<double, 6> s = str(x - x0, y - y0);
        for (int c = 0; c < 6; ++c) f.stress[c].push_back(s[c]);
      }
    }
  return f;
}
CylinderSettings shells(double x0, double y0, double r_min, double dr, int n, int dimension = 3) {
  CylinderSettings s;
  s.grid.axis = {x0, y0};
  s.grid.r_min = r_min, s.grid.dr = dr, s.grid.n_r = n;
  s.dimension = dimension;
  return s;
}
auto no_stress = [](double, double) { return std::array<double, 6>{}; };
}  // namespace

// every grain's volume lands in the cells (exact shares), and a lattice's bulk packing fraction is its own
TEST(CylinderCells, PackingFractionOfALattice) {
  for (int dim : {3, 2}) {
    const double d = 0.9, lz = 4;
    const auto f = lattice_frame(0.3, -0.2, 3, 12, 1.0, d, lz, dim, [](double, double) { return std::array<double, 3>{}; }, no_stress);
    const auto out = CylinderBinner(shells(0.3, -0.2, 2, 1.0, 12, dim)).bin(f);
    double total = 0;
    for (int k = 0; k < 12; ++k) {
      const double a = 2 + k, b = a + 1, measure = pi * (b * b - a * a) * (dim == 2 ? 1.0 : lz);
      total += out.field[packing_fraction][k] * measure;
    }
    const double one = dim == 2 ? pi * d * d / 4 : pi * d * d * d / 6;
    EXPECT_NEAR(total, one * static_cast<double>(f.size()), 1e-6 * one * static_cast<double>(f.size())) << dim;
    // a wide shell in the bulk holds the lattice's own fraction, within the lattice's discreteness in r
    const double lattice = dim == 2 ? pi * d * d / 4 : pi * d * d * d / 6;
    for (int k = 3; k < 8; ++k) EXPECT_NEAR(out.field[packing_fraction][k], lattice, 0.05 * lattice) << dim << " shell " << k;
    EXPECT_NEAR(out.field[mean_diameter][5], d, 1e-12);
  }
}

// a rigid rotation: omega the same in every cell, no radial or axial flow, and no fluctuation about the local
// mean flow (the planar mean velocity would leave omega^2 r^2 of "temperature")
TEST(CylinderCells, ARigidRotationHasNoTemperature) {
  const double omega = 3;
  auto rotation = [&](double x, double y) { return std::array<double, 3>{-omega * y, omega * x, 0}; };
  for (int dim : {3, 2}) {
    const auto f = lattice_frame(0.3, -0.2, 3, 12, 1.0, 0.9, 3, dim, rotation, no_stress);
    const auto out = CylinderBinner(shells(0.3, -0.2, 2, 0.5, 24, dim)).bin(f);
    for (int k = 2; k < 20; ++k) {
      EXPECT_NEAR(out.field[velocity_y][k], omega, 1e-12) << k;  // omega
      EXPECT_NEAR(out.field[velocity_x][k], 0, 1e-12) << k;      // v_r
      EXPECT_NEAR(out.field[granular_temperature][k], 0, 1e-20) << k;
      for (int a = 0; a < 6; ++a) EXPECT_NEAR(out.field[stress_kinetic_xx + a][k], 0, 1e-18) << k;
    }
  }
}

// omega linear in r: each cell's omega at its centre to the shell width's second order, and the fluctuation
// about the interpolated mean flow small against the flow's own v^2
TEST(CylinderCells, ALinearOmegaProfile) {
  const double a = 2, b = 0.5;
  auto shear = [&](double x, double y) {
    const double w = a + b * std::hypot(x, y);
    return std::array<double, 3>{-w * y, w * x, 0};
  };
  const auto f = lattice_frame(0, 0, 3, 12, 0.5, 0.45, 2, 3, shear, no_stress);
  const auto out = CylinderBinner(shells(0, 0, 2, 0.5, 24, 3)).bin(f);
  for (int k = 4; k < 18; ++k) {
    const double r = 2 + (k + 0.5) * 0.5;
    EXPECT_NEAR(out.field[velocity_y][k], a + b * r, 0.01 * b) << k;
    EXPECT_LT(out.field[granular_temperature][k], 1e-3 * out.field[velocity_square_mean][k]) << k;
  }
}

// a stress given in polar components comes back in them: each cell's contact stress is Phi times it
TEST(CylinderCells, StressInPolarComponents) {
  const std::array<double, 6> polar{-3, -2, -1, 0.5, 0.25, -0.125};  // rr, tt, zz, rt, rz, tz
  const double d = 0.9, vol = pi * d * d * d / 6;
  auto given = [&](double x, double y) {
    auto s = polar_stress(polar, -std::atan2(y, x));  // back to x, y, z at the grain's angle
    for (double& c : s) c *= vol;
    return s;
  };
  const auto f = lattice_frame(0, 0, 3, 12, 1.0, d, 3, 3, [](double, double) { return std::array<double, 3>{}; }, given);
  const auto out = CylinderBinner(shells(0, 0, 2, 1.0, 12, 3)).bin(f);
  for (int k = 2; k < 9; ++k)
    for (int c = 0; c < 6; ++c)
      EXPECT_NEAR(out.field[stress_contact_xx + c][k], out.field[packing_fraction][k] * polar[c], 1e-9) << k << " " << c;
}

// (r, z) cells: the shells' numbers split in height, the volumes still all there
TEST(CylinderCells, RingsInHeight) {
  const auto f = lattice_frame(0, 0, 3, 12, 1.0, 0.9, 4, 3, [](double, double) { return std::array<double, 3>{0, 0, 1}; }, no_stress);
  CylinderSettings s = shells(0, 0, 2, 1.0, 12, 3);
  s.grid.z_min = 0, s.grid.dz = 1, s.grid.n_z = 4;
  const auto rings = CylinderBinner(s).bin(f);
  const auto whole = CylinderBinner(shells(0, 0, 2, 1.0, 12, 3)).bin(f);
  ASSERT_EQ(rings.field[packing_fraction].size(), 48u);
  for (int ir = 0; ir < 12; ++ir) {
    double mean = 0;
    for (int iz = 0; iz < 4; ++iz) mean += rings.field[packing_fraction][s.grid.index(ir, iz)] / 4;
    EXPECT_NEAR(mean, whole.field[packing_fraction][ir], 1e-9) << ir;
    EXPECT_NEAR(rings.field[velocity_z][s.grid.index(ir, 2)], ir >= 1 && ir <= 9 ? 1.0 : rings.field[velocity_z][s.grid.index(ir, 2)], 1e-12);
  }
}

// the walls: a type nearer the axis than every flowing grain is the inner cylinder, one farther the outer;
// one among the flowing grains is refused
TEST(CylinderCells, WallsByRadius) {
  auto f = lattice_frame(0, 0, 5, 10, 1.0, 0.9, 2, 3, [](double, double) { return std::array<double, 3>{}; }, no_stress);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double r = std::hypot(f.x[i], f.y[i]);
    if (r < 6) f.type[i] = 2;
    if (r > 9) f.type[i] = 3;
  }
  GrainClasses c;
  c.wall_types = {2, 3};
  const auto w = resolve_cylinder_walls(c, {0, 0}, f);
  EXPECT_EQ(w.bottom_wall_types, std::vector<int>{2});
  EXPECT_EQ(w.top_wall_types, std::vector<int>{3});
  CylinderSettings s = shells(0, 0, 4, 0.5, 14, 3);
  s.classes = w;
  const auto radii = CylinderBinner(s).wall_radii(f);
  EXPECT_GT(radii.inner_face, 5.0);
  EXPECT_LT(radii.inner_face, 6.5);
  EXPECT_GT(radii.outer_face, 8.5);
  EXPECT_LT(radii.outer_face, 10.0);
  for (std::size_t i = 0; i < f.size(); ++i)
    if (std::hypot(f.x[i], f.y[i]) > 7.4 && std::hypot(f.x[i], f.y[i]) < 7.6) f.type[i] = 4;
  c.wall_types = {2, 3, 4};
  EXPECT_THROW(resolve_cylinder_walls(c, {0, 0}, f), ngf::core::InputError);
}

// The axisymmetry guard: a uniform lattice annulus is even about its axis; the same with every grain below
// y = 0 removed (a drum's heap, upside down) leaves four sectors empty; about an axis off the centre by a third of
// the annulus' radius the shells near it are uneven too
TEST(CylinderCells, ThetaImbalanceOfAHeap) {
  auto f = lattice_frame(0, 0, 5, 20, 0.5, 0.45, 3, 3, [](double, double) { return std::array<double, 3>{}; }, no_stress);
  GrainClasses c;
  const CellGrid g = shells(0, 0, 5, 1, 15, 3).grid;
  EXPECT_FALSE(theta_imbalance(f, g, c).has_value());
  CellGrid off = g;
  off.axis = {6, 0};
  off.r_min = 0;
  const auto o = theta_imbalance(f, off, c);
  ASSERT_TRUE(o.has_value());
  EXPECT_LT(o->fewest, o->mean - 5 * std::sqrt(o->mean));
  ngf::dump::Frame half = f;
  half.id.clear(), half.type.clear(), half.diameter.clear(), half.x.clear(), half.y.clear(), half.z.clear(), half.vx.clear(), half.vy.clear(),
      half.vz.clear(), half.mass.clear();
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.y[i] > 0) {
      half.id.push_back(f.id[i]), half.type.push_back(f.type[i]), half.diameter.push_back(f.diameter[i]), half.x.push_back(f.x[i]);
      half.y.push_back(f.y[i]), half.z.push_back(f.z[i]), half.vx.push_back(0), half.vy.push_back(0), half.vz.push_back(0);
      if (!f.mass.empty()) half.mass.push_back(f.mass[i]);
    }
  const auto h = theta_imbalance(half, g, c);
  ASSERT_TRUE(h.has_value());
  EXPECT_EQ(h->fewest, 0);
  EXPECT_GT(h->grains, 200);
}

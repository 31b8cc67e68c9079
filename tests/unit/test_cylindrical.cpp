// binning/cylindrical: a grain's exact share of a cylindrical shell, polar components and the stress in
// (r, theta, z) (issue 45), against closed forms and an independent integration.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "binning/cylindrical.hpp"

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

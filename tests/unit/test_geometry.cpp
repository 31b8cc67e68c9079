#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "binning/geometry.hpp"
#include "binning/layers.hpp"
#include "dump/frame.hpp"

using namespace ngf::binning;
constexpr double pi = std::numbers::pi;

TEST(Geometry, CrossSectionArea) {
  EXPECT_DOUBLE_EQ(cross_section_area(1.0, 0.0), pi);
  EXPECT_DOUBLE_EQ(cross_section_area(2.0, 1.0), 3.0 * pi);
  EXPECT_EQ(cross_section_area(1.0, 1.0), 0.0);
  EXPECT_EQ(cross_section_area(1.0, -1.5), 0.0);
}

TEST(Geometry, SlabVolumeNoCut) {
  const double R = 0.7;
  // slab containing the whole sphere, and slabs missing it
  EXPECT_NEAR(sphere_slab_volume(R, 0.0, -1.0, 1.0), 4.0 / 3.0 * pi * R * R * R, 1e-15);
  EXPECT_EQ(sphere_slab_volume(R, 0.0, 0.8, 2.0), 0.0);
  EXPECT_EQ(sphere_slab_volume(R, 0.0, -3.0, -0.7), 0.0);
}

TEST(Geometry, SlabVolumeOnePlaneIsCap) {
  // cap of height h: pi h^2 (3R - h)/3
  const double R = 1.3, h = 0.4;
  EXPECT_NEAR(sphere_slab_volume(R, 0.0, R - h, 10.0), pi * h * h * (3 * R - h) / 3.0, 1e-14);
  EXPECT_NEAR(sphere_slab_volume(R, 0.0, -10.0, 0.0), 2.0 / 3.0 * pi * R * R * R, 1e-14);
}

TEST(Geometry, SlabVolumeTwoPlanes) {
  const double R = 1.0;
  // zone between -a and a: pi (2 a R^2 - 2 a^3/3)
  const double a = 0.3;
  EXPECT_NEAR(sphere_slab_volume(R, 0.0, -a, a), pi * (2 * a * R * R - 2 * a * a * a / 3.0), 1e-15);
  // the slabs of a grid add up to the sphere
  double sum = 0;
  for (int k = -10; k < 10; ++k) sum += sphere_slab_volume(R, 0.123, 0.17 * k, 0.17 * (k + 1));
  EXPECT_NEAR(sum, 4.0 / 3.0 * pi, 1e-13);
}

namespace {
// Periodic lattice in a box of n x n x nz cells of side a: returns the frame (no walls).
ngf::dump::Frame lattice(const std::vector<std::array<double, 3>>& basis, double a, int n, int nz, double d) {
  ngf::dump::Frame f;
  f.header.box.lo = {0, 0, 0};
  f.header.box.hi = {n * a, n * a, nz * a};
  f.header.has_time = true;
  std::int64_t id = 1;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = -1; k <= nz; ++k)  // one extra cell below and above: the column is periodic in z too
        for (const auto& b : basis) {
          f.id.push_back(id++);
          f.type.push_back(1);
          f.diameter.push_back(d);
          f.z.push_back((k + b[2]) * a);
          f.vx.push_back(0);
          f.vy.push_back(0);
          f.vz.push_back(0);
        }
  return f;
}

double layer_phi(const ngf::dump::Frame& f, double width, int layers, Weighting w) {
  BinSettings s;
  s.layer_width = width;
  s.n_layers = layers;
  s.weighting = w;
  s.origin = Origin::box_bottom;
  s.stress = false;
  LayerBinner b(s);
  auto out = b.bin(f);
  return out.field[packing_fraction][layers / 2];
}
}  // namespace

TEST(Geometry, SimpleCubicPackingFraction) {
  const double a = 1e-3;
  auto f = lattice({{0.5, 0.5, 0.5}}, a, 4, 6, a);
  EXPECT_NEAR(layer_phi(f, a, 6, Weighting::slab), pi / 6.0, 1e-12);
  // four slabs of width a/4 together hold one sphere per cell: their mean is pi/6 again
  double mean = 0;
  for (int k = 0; k < 4; ++k) {
    BinSettings s;
    s.layer_width = a / 4;
    s.n_layers = 24;
    s.weighting = Weighting::slab;
    s.origin = Origin::box_bottom;
    s.stress = false;
    mean += LayerBinner(s).bin(f).field[packing_fraction][8 + k] / 4;
  }
  EXPECT_NEAR(mean, pi / 6.0, 1e-12);
  // cross-section through the centres: pi R^2 / a^2 = pi/4
  EXPECT_NEAR(layer_phi(f, a, 6, Weighting::cross_section), pi / 4.0, 1e-12);
}

TEST(Geometry, FccPackingFraction) {
  const double a = 1e-3;
  auto f = lattice({{0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75}, {0.25, 0.75, 0.75}}, a, 3, 6,
                   a / std::sqrt(2.0));
  EXPECT_NEAR(layer_phi(f, a, 6, Weighting::slab), pi / (3.0 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(layer_phi(f, a / 2, 12, Weighting::slab), pi / (3.0 * std::sqrt(2.0)), 1e-12);
}

// Kinematics of the layer binning against known synthetic fields.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "binning/geometry.hpp"
#include "binning/layers.hpp"

using namespace ngf::binning;

namespace {
constexpr double d = 1e-3;
constexpr double rho = 2500;

struct Synthetic {
  ngf::dump::Frame frame;
  double sigma;  // std. dev. of each fluctuation component
};

// Grains at random positions in a 20d x 20d x 20d box; v = (shear*z + U, 0, 0) + N(0, sigma^2) per
// component. Type 2 grains form a flat bottom wall at z = 0.
Synthetic sheared(double shear, double U, double sigma, unsigned seed, int n = 40000) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uz(0.5 * d, 19.5 * d);  // whole grains above the wall
  std::normal_distribution<double> g(0.0, sigma);
  Synthetic s{{}, sigma};
  auto& f = s.frame;
  f.header.box.lo = {0, 0, -d};
  f.header.box.hi = {20 * d, 20 * d, 20 * d};
  f.header.has_time = true;
  for (int i = 0; i < 400; ++i) {  // wall grains with their tops at z = 0
    f.id.push_back(i + 1);
    f.type.push_back(2);
    f.diameter.push_back(d);
    f.z.push_back(-0.5 * d);
    f.vx.push_back(0);
    f.vy.push_back(0);
    f.vz.push_back(0);
  }
  for (int i = 0; i < n; ++i) {
    const double z = uz(rng);
    f.id.push_back(1000 + i);
    f.type.push_back(1);
    f.diameter.push_back(d);
    f.z.push_back(z);
    f.vx.push_back(shear * z + U + g(rng));
    f.vy.push_back(g(rng));
    f.vz.push_back(g(rng));
  }
  f.mass.assign(f.id.size(), rho * sphere_volume(d));
  return s;
}

BinSettings settings(Weighting w) {
  BinSettings s;
  s.layer_width = 0.5 * d;
  s.n_layers = 40;
  s.weighting = w;
  s.classes.bottom_wall_types = {2};
  s.stress = false;
  s.rho_s = rho;
  return s;
}
}  // namespace

TEST(Binning, LinearShearMeanVelocityTemperatureAndKineticStress) {
  const double shear = 50.0, sigma = 0.01;
  for (auto w : {Weighting::cross_section, Weighting::slab}) {
    auto syn = sheared(shear, 0.0, sigma, 7);
    LayerBinner b(settings(w));
    auto out = b.bin(syn.frame);
    EXPECT_NEAR(out.wall_bottom_z, 0.0, 1e-15);
    double worst_v = 0, sum_T = 0, sum_kxx = 0, sum_kxz = 0;
    int used = 0;
    for (int k = 4; k < 36; ++k) {  // away from the ends of the column
      const double zc = (k + 0.5) * 0.5 * d;
      worst_v = std::max(worst_v, std::fabs(out.field[velocity_x][k] - shear * zc));
      sum_T += out.field[granular_temperature][k];
      const double phi = out.field[packing_fraction][k];
      sum_kxx += out.field[stress_kinetic_xx][k] / (rho * phi);
      sum_kxz += out.field[stress_kinetic_xz][k] / (rho * phi);
      ++used;
    }
    // ~1000 grains per layer: the mean is known to ~sigma/sqrt(1000)
    EXPECT_LT(worst_v, 5 * sigma / std::sqrt(900.0)) << to_string(w);
    // T = 3 sigma^2 (the paper's T is the full mean square); the interpolated mean removes the shear
    EXPECT_NEAR(sum_T / used, 3 * sigma * sigma, 0.03 * 3 * sigma * sigma) << to_string(w);
    // kinetic stress -rho phi <dv dv>: xx = -sigma^2, xz = 0
    EXPECT_NEAR(sum_kxx / used, -sigma * sigma, 0.03 * sigma * sigma) << to_string(w);
    EXPECT_NEAR(sum_kxz / used, 0.0, 0.03 * sigma * sigma) << to_string(w);
  }
}

TEST(Binning, RigidBodyOscillationHasNoTemperature) {
  // Every grain moves with the box's rigid velocity U(t); no fluctuations: delta v must be 0 exactly,
  // whatever U is (the supplement's argument for the instantaneous mean).
  for (double U : {0.0, 0.3, -1.7}) {
    auto syn = sheared(0.0, U, 0.0, 11, 5000);
    LayerBinner b(settings(Weighting::cross_section));
    auto out = b.bin(syn.frame);
    for (int k = 0; k < 40; ++k) {
      EXPECT_LT(out.field[granular_temperature][k], 1e-24) << "layer " << k;
      if (out.field[grain_count][k] > 0) EXPECT_NEAR(out.field[velocity_x][k], U, 1e-12);
    }
  }
}

TEST(Binning, ContactStressDistributesThePerAtomVirial) {
  // Uniform per-atom stress S (stress*volume) on grains filling a column: the layer stress is
  // S/V_grain * phi, and summing over layers recovers sum(S)/(A*w).
  auto syn = sheared(0.0, 0.0, 0.0, 3, 20000);
  auto& f = syn.frame;
  for (auto& c : f.stress) c.assign(f.size(), 0.0);
  const double Szz = -2e-9;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (f.type[i] == 1) f.stress[2][i] = Szz;
  auto s = settings(Weighting::slab);
  s.stress = true;
  s.n_layers = 44;
  auto out = LayerBinner(s).bin(f);
  double total = 0;
  for (int k = 0; k < s.n_layers; ++k) {
    const double expect = Szz / sphere_volume(d) * out.field[packing_fraction][k];
    EXPECT_NEAR(out.field[stress_contact_zz][k], expect, 1e-9 * std::fabs(expect) + 1e-18);
    total += out.field[stress_contact_zz][k] * 400e-6 * s.layer_width;
  }
  EXPECT_NEAR(total, Szz * 20000, 1e-9 * std::fabs(Szz * 20000));
}

// A two-layer rough wall: its mean surface mean(z + R) lies half a grain below the face the flow
// touches (the mean z + R of its top layer); a wall grain one diameter below the top layer does not
// count towards the face, one within a diameter does.
TEST(Binning, WallFaceIsTheTopLayerOfTheWallGrains) {
  ngf::dump::Frame f;
  f.header.box.lo = {0, 0, -2 * d};
  f.header.box.hi = {10 * d, 10 * d, 10 * d};
  f.header.has_time = true;
  auto add = [&](int type, double z) {
    f.id.push_back(static_cast<std::int64_t>(f.id.size()) + 1);
    f.type.push_back(type);
    f.diameter.push_back(d);
    f.z.push_back(z);
    f.vx.push_back(0);
    f.vy.push_back(0);
    f.vz.push_back(0);
  };
  for (int i = 0; i < 10; ++i) add(2, -1.5 * d);                  // lower layer: z + R = -d
  for (int i = 0; i < 10; ++i) add(2, -0.5 * d + 0.1 * d * (i % 2));  // top layer: z + R = 0 or 0.1 d
  for (int i = 0; i < 10; ++i) add(3, 8.5 * d);                    // top wall, one layer: z - R = 8 d
  add(1, 4 * d);
  f.mass.assign(f.id.size(), rho * sphere_volume(d));
  BinSettings s = settings(Weighting::cross_section);
  s.classes.wall_types.clear();
  s.classes.flow_types = {1};
  s.classes.bottom_wall_types = {2};
  s.classes.top_wall_types = {3};
  const auto w = LayerBinner(s).wall_heights(f);
  EXPECT_NEAR(w.bottom, -0.475 * d, 1e-15);      // mean of -d (10) and 0, 0.1 d (5 each)
  EXPECT_NEAR(w.bottom_face, 0.05 * d, 1e-15);   // within d of the highest (0.1 d): the top layer only
  EXPECT_NEAR(w.top, 8 * d, 1e-15);
  EXPECT_NEAR(w.top_face, 8 * d, 1e-15);
  const LayerFrame out = LayerBinner(s).bin(f);
  EXPECT_EQ(out.wall_bottom_face_z, w.bottom_face);
  EXPECT_EQ(out.wall_top_face_z, w.top_face);
}

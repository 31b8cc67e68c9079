// Block averaging, steady-state detection, profiles and the equilibrium checks against data with
// known answers.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <functional>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "averaging/blocking.hpp"
#include "averaging/equilibrium.hpp"
#include "averaging/profile.hpp"
#include "averaging/selection.hpp"
#include "averaging/steadiness.hpp"
#include "core/error.hpp"
#include "io/metadata_keys.hpp"
#include "io/layer_reader.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"

using namespace ngf::averaging;
using ngf::io::LayerSeries;
namespace B = ngf::io;  // the layer data's fields
namespace io = ngf::io;

namespace {

std::vector<double> ar1(std::size_t n, double phi, double sigma_e, double mean, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, sigma_e);
  std::vector<double> x(n);
  double v = e(rng) / std::sqrt(1 - phi * phi);  // start in the stationary distribution
  for (auto& xi : x) {
    xi = mean + v;
    v = phi * v + e(rng);
  }
  return x;
}

// Exact standard error of the mean of n values of a stationary AR(1) process.
double ar1_standard_error(std::size_t n, double phi, double sigma_e) {
  const double var = sigma_e * sigma_e / (1 - phi * phi);
  double s = 1;
  double pk = 1;
  for (std::size_t k = 1; k < n; ++k) {
    pk *= phi;
    s += 2 * (1 - static_cast<double>(k) / n) * pk;
  }
  return std::sqrt(var / n * s);
}

}  // namespace

TEST(Blocking, Ar1ErrorMatchesExactWithin20Percent) {
  for (double phi : {0.0, 0.5, 0.9, 0.97}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const std::size_t n = 1 << 16;
      auto x = ar1(n, phi, 1.0, 3.0, seed);
      const std::size_t b = optimal_block_length(x);
      const auto me = block_mean_error(x, b);
      const double exact = ar1_standard_error(me.blocks * b, phi, 1.0);
      EXPECT_NEAR(me.standard_error / exact, 1.0, 0.2) << "phi " << phi << " seed " << seed << " block " << b;
      EXPECT_NEAR(me.mean, 3.0, 5 * exact);
    }
  }
}

TEST(Blocking, BlockLengthGrowsWithCorrelationTime) {
  const std::size_t n = 1 << 15;
  const auto b0 = optimal_block_length(ar1(n, 0.0, 1, 0, 7));
  const auto b9 = optimal_block_length(ar1(n, 0.9, 1, 0, 7));
  const auto b99 = optimal_block_length(ar1(n, 0.99, 1, 0, 7));
  EXPECT_LE(b0, 2u);
  EXPECT_GT(b9, b0);
  EXPECT_GT(b99, b9);
}

TEST(Blocking, ShortSeriesAndBadBlocks) {
  bool settled = true;
  EXPECT_EQ(optimal_block_length(std::vector<double>{1, 2, 3}, &settled), 1u);
  EXPECT_FALSE(settled);
  EXPECT_THROW(block_mean_error(std::vector<double>{1, 2, 3}, 2), ngf::core::UsageError);
  EXPECT_THROW(block_mean_error(std::vector<double>{1, 2, 3}, 0), ngf::core::UsageError);
  // the partial block is dropped at the start
  const auto me = block_mean_error(std::vector<double>{100, 1, 2, 3, 4}, 2);
  EXPECT_EQ(me.blocks, 2u);
  EXPECT_DOUBLE_EQ(me.mean, 2.5);
}

TEST(Selection, MserFindsTheEndOfATransient) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> e(0, 0.05);
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) x.push_back((i < 200 ? 3.0 * std::exp(-i / 40.0) : 0.0) + e(rng));
  const std::size_t t = mser_truncation(x);
  EXPECT_GT(t, 120u);
  EXPECT_LT(t, 320u);
  std::vector<double> flat;
  for (int i = 0; i < 1000; ++i) flat.push_back(e(rng));
  EXPECT_LT(mser_truncation(flat), 300u);  // stationary: little or nothing dropped
}

TEST(Selection, FrameRangesAndTimeWindows) {
  auto range = [](const std::string& spec, std::size_t n) { return frame_range(parse_frame_spec(spec).value(), n); };
  auto r = range("10:", 100);
  EXPECT_EQ(r.first, 10u);
  EXPECT_EQ(r.last, 100u);
  EXPECT_EQ(r.reason, "frames 10:");
  r = range(":-10", 100);
  EXPECT_EQ(r.last, 90u);
  r = range("5:500", 100);
  EXPECT_EQ(r.last, 100u);
  for (const char* bad : {"5", "a:b", "::0", "::x", "1.5:", ":2:-1"}) EXPECT_FALSE(parse_frame_spec(bad)) << bad;
  r = range("10:20:3", 100);
  EXPECT_EQ(r.first, 10u);
  EXPECT_EQ(r.last, 20u);
  EXPECT_EQ(r.stride, 3u);
  EXPECT_EQ(range("::", 100).stride, 1u);
  const std::vector<double> t{0, 0.1, 0.2, 0.3, 0.4};
  r = select_time_window(parse_time_window("0.15:0.35").value(), t);
  EXPECT_EQ(r.first, 2u);
  EXPECT_EQ(r.last, 4u);
  r = select_time_window(parse_time_window("9:").value(), t);
  EXPECT_EQ(r.first, r.last);
  for (const char* bad : {"x:", "0.1", ":nan"}) EXPECT_FALSE(parse_time_window(bad)) << bad;
}

namespace {

constexpr double kD = 1e-3, kRho = 2500, kW = 0.5e-3;

// A synthetic steady column between walls at z = 0 and z = H: given Phi(z), gravity G (x, z) and a
// top pressure P_top, the stress that equilibrium demands, the velocity vx = shear * z, and AR(1)
// noise on every field.
struct Column {
  int layers = 60;
  std::size_t frames = 512;
  double Gx = 0, Gz = 0, P_top = 100, tau_top = 30, shear = 10, noise = 0.01, phi_ar = 0.8;
  std::function<double(double)> velocity;  // vx(z) instead of shear * z
  std::function<double(double)> diameter;  // the layer's mean diameter (default d everywhere)
  double phi_ramp = 0, velocity_ramp = 0;  // a drift over the series: Phi + ramp (u - 1/2), v (1 + ramp (u - 1/2)), u = i/(frames-1)
  double phi(double z) const { return 0.58 + 0.03 * std::sin(z / (7 * kD)); }
};

LayerSeries make_series(const Column& c, unsigned seed) {
  LayerSeries s;
  s.source = "synthetic";
  s.layer_width = kW;
  s.n_layers = c.layers;
  s.attributes = {{"d_m", "0.001"}, {"rho_s_kg_per_m3", "2500"}, {"flow", "synthetic"}};
  const double H = c.layers * kW;
  const std::size_t n = c.layers;
  for (auto& f : s.field) f.assign(c.frames * n, 0.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  std::vector<double> state(n * 4, 0.0);
  // the integral of Phi from the top down, per layer centre (midpoint rule, as the checker)
  std::vector<double> below(n), above(n);
  double acc = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double p = c.phi((k + 0.5) * kW);
    below[k] = acc + 0.5 * p * kW;
    acc += p * kW;
  }
  for (std::size_t k = 0; k < n; ++k) above[k] = acc - below[k];
  const double a = c.phi_ar, sa = std::sqrt(1 - a * a);
  for (std::size_t i = 0; i < c.frames; ++i) {
    s.timestep.push_back(1000 * static_cast<std::int64_t>(i));
    s.time.push_back(1e-3 * i);
    s.wall_bottom_z.push_back(0.0);
    s.wall_top_z.push_back(H);
    s.origin_z.push_back(0.0);
    s.flow_grains.push_back(1000);
    for (std::size_t k = 0; k < n; ++k) {
      for (int q = 0; q < 4; ++q) state[4 * k + q] = a * state[4 * k + q] + sa * e(rng);
      const double z = (k + 0.5) * kW;
      const std::size_t j = i * n + k;
      const double noise = c.noise;
      const double u = static_cast<double>(i) / static_cast<double>(c.frames - 1) - 0.5;
      s.field[B::packing_fraction][j] = c.phi(z) * (1 + 0.1 * noise * state[4 * k]) + c.phi_ramp * u;
      s.field[B::mean_diameter][j] = c.diameter ? c.diameter(z) : kD;
      s.field[B::grain_count][j] = 50;
      const double vx = (c.velocity ? c.velocity(z) : c.shear * z) * (1 + noise * state[4 * k + 1]) * (1 + c.velocity_ramp * u);
      s.field[B::velocity_x][j] = vx;
      s.field[B::granular_temperature][j] = 1e-4;
      s.field[B::velocity_square_mean][j] = vx * vx + 1e-4;
      // sigma_iz(z) = sigma_iz(H) + rho_s G_i int_z^H Phi: compression negative
      const double szz = -c.P_top + kRho * c.Gz * above[k];
      const double sxz = c.tau_top + kRho * c.Gx * above[k];
      s.field[B::stress_contact_zz][j] = szz * (1 + noise * state[4 * k + 2]);
      s.field[B::stress_contact_xz][j] = sxz * (1 + noise * state[4 * k + 3]);
      s.field[B::stress_contact_xx][j] = szz;
      s.field[B::stress_contact_yy][j] = szz;
    }
  }
  return s;
}

ProfileSettings settings() {
  ProfileSettings p;
  p.d = kD;
  p.rho_s = kRho;
  p.min_strain = 0;
  return p;
}

}  // namespace

TEST(Profile, RecoversMeansAndHonestErrors) {
  Column c;
  c.noise = 0.02;
  const auto s = make_series(c, 11);
  const Profile p = compute_profile(s, 0, s.frames(), settings());
  ASSERT_EQ(p.layer.size(), 60u);
  EXPECT_GT(p.block_length, 1u) << p.block_length_reason;  // AR(1) with 0.8: blocks longer than a frame
  int inside = 0;
  for (std::size_t j = 0; j < p.layer.size(); ++j) {
    const double z = p.height[j];
    EXPECT_NEAR(p.height[j], (j + 0.5) * kW, 1e-15);
    const double phi = c.phi(z);
    const double se = p.error[q_packing_fraction][j];
    EXPECT_GT(se, 0);
    if (std::abs(p.value[q_packing_fraction][j] - phi) < 2 * se) ++inside;
    // stress and derived fields
    EXPECT_NEAR(p.value[q_pressure][j], c.P_top, 0.05 * c.P_top);
    EXPECT_NEAR(p.value[q_friction_coefficient][j], c.tau_top / c.P_top, 0.05);
    EXPECT_NEAR(p.value[q_velocity_fluctuation][j], 0.01, 1e-12);
    if (j >= 2 && j + 2 < p.layer.size()) {
      EXPECT_GT(p.error[q_shear_rate][j], 0);
      EXPECT_NEAR(p.value[q_shear_rate][j], c.shear, 4.5 * p.error[q_shear_rate][j]);
    }
  }
  // the error bar of Phi against the exact AR(1) standard error of the noise put on it
  double ratio = 0;
  const double a = c.phi_ar;
  for (std::size_t j = 0; j < p.layer.size(); ++j)
    ratio += p.error[q_packing_fraction][j] /
             (0.1 * c.noise * c.phi(p.height[j]) * ar1_standard_error(p.frames_used, a, std::sqrt(1 - a * a)));
  ratio /= p.layer.size();
  EXPECT_NEAR(ratio, 1.0, 0.2) << p.block_length_reason;
  // ~95 % of the 60 layers within 2 standard errors: the errors are not too small (the ratio test
  // above bounds them from both sides)
  EXPECT_GE(inside, 50);
  // flags: 4 d = 8 layers at each wall
  int wall = 0;
  for (unsigned f : p.flags) wall += (f & flag_wall) ? 1 : 0;
  EXPECT_EQ(wall, 16);
}

TEST(Profile, DerivedFieldsOfAHomogeneousShear) {
  Column c;
  c.noise = 0;
  const auto s = make_series(c, 1);
  auto ps = settings();
  const Profile p = compute_profile(s, 0, s.frames(), ps);
  const std::size_t j = 30;
  // sigma = diag(-P) plus sxz: tau = |sxz|, mu = sxz/P
  EXPECT_NEAR(p.value[q_shear_stress][j], c.tau_top, 1e-9);
  EXPECT_NEAR(p.value[q_friction_coefficient][j], c.tau_top / c.P_top, 1e-12);
  EXPECT_NEAR(p.value[q_shear_rate][j], c.shear, 1e-9);
  const double I = c.shear * kD / std::sqrt(c.P_top / kRho);
  EXPECT_NEAR(p.value[q_inertial_number][j], I, 1e-12);
  EXPECT_NEAR(p.value[q_fluidity][j], c.shear / (c.tau_top / c.P_top), 1e-9);
  EXPECT_NEAR(p.value[q_normalized_fluidity][j], c.shear / (c.tau_top / c.P_top) * kD / 0.01, 1e-6);
  EXPECT_NEAR(p.value[q_strain][j], c.shear * 0.512, 1e-9);
  EXPECT_NEAR(p.error[q_pressure][j], 0, 1e-12);
  // Phi smoothed over +-2 d = +-4 layers: the mean of 9 layer values
  double m = 0;
  for (int k = -4; k <= 4; ++k) m += c.phi((j + k + 0.5) * kW);
  EXPECT_NEAR(p.value[q_packing_fraction_smoothed][j], m / 9, 1e-12);
  // the other mean velocities: with vsq = v^2 + T exactly, all three agree here
  for (auto mv : {MeanVelocity::time_average, MeanVelocity::layer}) {
    ps.mean_velocity = mv;
    const Profile q = compute_profile(s, 0, s.frames(), ps);
    EXPECT_NEAR(q.value[q_velocity_fluctuation][j], 0.01, 1e-6) << to_string(mv);
  }
}

TEST(Profile, BadInput) {
  Column c;
  auto s = make_series(c, 1);
  EXPECT_THROW(compute_profile(s, 5, 5, settings()), ngf::core::InputError);   // empty selection
  EXPECT_THROW(compute_profile(s, 5, 6, settings()), ngf::core::InputError);   // one frame
  auto bad = s;
  for (std::size_t i = 0; i < bad.frames(); ++i)
    for (int a : {B::stress_contact_xx, B::stress_contact_yy, B::stress_contact_zz})
      bad.field[a][i * bad.n_layers + 20] = +50;  // tension: P < 0 in layer 20
  try {
    compute_profile(bad, 0, bad.frames(), settings());
    FAIL() << "P <= 0 accepted";
  } catch (const ngf::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("layer 20"), std::string::npos) << e.what();
  }
  auto ps = settings();
  ps.d = 0;
  EXPECT_THROW(compute_profile(s, 0, s.frames(), ps), ngf::core::UsageError);
}

TEST(Equilibrium, PlanarShearPassesAndAFivePercentErrorFails) {
  Column c;  // no gravity
  c.noise = 0.002;
  const auto s = make_series(c, 2);
  const Profile p = compute_profile(s, 0, s.frames(), settings());
  Forcing f;
  f.top_pressure = true;
  f.wall_pressure = c.P_top;
  auto chk = check_equilibrium(p, f, 0.02);
  ASSERT_TRUE(chk.pass) << format_report(chk, "");
  EXPECT_FALSE(chk.components[0].fitted);
  f.wall_pressure = 1.05 * c.P_top;  // the wall's pressure 5 % off
  EXPECT_FALSE(check_equilibrium(p, f, 0.02).pass);
}

TEST(Equilibrium, HydrostaticColumnPassesAndAFivePercentErrorFails) {
  Column c;
  c.Gz = -30;
  c.Gx = 15;
  c.P_top = 50;
  c.tau_top = 5;
  c.noise = 0.002;
  const auto s = make_series(c, 3);
  const Profile p = compute_profile(s, 0, s.frames(), settings());
  Forcing f;
  f.gravity = {c.Gx, 0, c.Gz};
  f.top_pressure = true;
  f.wall_pressure = c.P_top;
  auto chk = check_equilibrium(p, f, 0.02);
  ASSERT_TRUE(chk.pass) << format_report(chk, "");
  EXPECT_LT(chk.components[0].max_rel, 0.01);
  EXPECT_LT(chk.components[1].max_rel, 0.01);
  // the same column with the stress 5 % too large in the upper half
  auto bad = s;
  for (std::size_t i = 0; i < bad.frames(); ++i)
    for (int k = bad.n_layers / 2; k < bad.n_layers; ++k)
      for (int a : {B::stress_contact_zz, B::stress_contact_xz}) bad.field[a][i * bad.n_layers + k] *= 1.05;
  const Profile pb = compute_profile(bad, 0, bad.frames(), settings());
  auto cb = check_equilibrium(pb, f, 0.02);
  EXPECT_FALSE(cb.pass) << format_report(cb, "");
  // a wrong gravity (the sign of G_z) fails too
  f.gravity = {c.Gx, 0, -c.Gz};
  EXPECT_FALSE(check_equilibrium(p, f, 0.02).pass);
}

TEST(Equilibrium, NothingToCheckIsAFailureWithAReason) {
  Column c;
  const auto s = make_series(c, 4);
  auto ps = settings();
  ps.min_strain = 1e9;  // every layer flagged
  const Profile p = compute_profile(s, 0, s.frames(), ps);
  auto chk = check_equilibrium(p, Forcing{}, 0.02);
  EXPECT_FALSE(chk.pass);
  EXPECT_NE(chk.problem.find("unflagged"), std::string::npos);
}

namespace {
std::filesystem::path tmpdir() {
  auto p = std::filesystem::path(NGF_TEST_TMP) / "averaging";
  std::filesystem::create_directories(p);
  return p;
}
}  // namespace

TEST(Table, WriteReadRoundTrip) {
  ngf::io::Table t;
  t.meta = {{"flow", "x"}, {"d_m", "0.0008"}};
  t.columns = {{"z", "m"}, {"phi", "1"}};
  t.data = {{0.1, 0.2, 1.0 / 3}, {0.5, 0.6, 1e-300}};
  ngf::core::Provenance prov{"ngf-test", "ngf-test a b"};
  const auto path = (tmpdir() / "t.tsv").string();
  ngf::io::write_table(path, t, prov);
  const auto r = ngf::io::read_table(path);
  EXPECT_EQ(r.meta.text("flow"), "x");
  EXPECT_DOUBLE_EQ(r.meta.number("d_m"), 0.0008);
  ASSERT_EQ(r.columns.size(), 2u);
  EXPECT_EQ(r.columns[0].unit, "m");
  EXPECT_EQ(r.column("phi")[2], 1e-300);
  EXPECT_EQ(r.column("z")[2], 1.0 / 3);  // shortest round-trip formatting is exact
  t.data[1][1] = std::nan("");
  EXPECT_THROW(ngf::io::write_table(path + ".nan", t, prov), ngf::core::Error);
  EXPECT_FALSE(std::filesystem::exists(path + ".nan"));
}

TEST(Table, WritingToDevNullLeavesTheDevice) {
  // regression: the temporary-file-and-rename once replaced /dev/null with a regular file
  ngf::io::Table t;
  t.columns = {{"z", "m"}};
  t.data = {{1.0}};
  ngf::io::write_table("/dev/null", t, ngf::core::Provenance{"ngf-test", "ngf-test"});
  struct stat st;
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_FALSE(std::filesystem::exists("/dev/null.tmp." + std::to_string(::getpid())));
}

TEST(Table, BadTablesNameFileAndLine) {
  struct Row {
    const char* text;
    const char* expect;
  };
  const Row rows[] = {
      {"", "no '#name[unit]"},
      {"1\t2\n", ":1: data before the column header"},
      {"#a[m]\tb[1]\n1\t2\n3\n", ":3: 1 columns, the header has 2"},
      {"#a[m]\tb[1]\n1\t2\t4\n", ":2: more than the header's 2 columns"},
      {"#a[m]\tb[1]\n1\tx\n", ":2: column 2 (b): 'x' is not a number"},
      {"#a[m]\tb[1]\n1\tnan\n", ":2: column 2 (b): 'nan' is not a number"},  // never a silent NaN
      {"#a[m]\tb[1]\n1\t-inf\n", ":2: column 2 (b): '-inf' is not a number"},
      {"#a[m]\tb[1]\n1\t\n", ":2: column 2 (b): '' is not a number"},
  };
  int i = 0;
  for (const auto& r : rows) {
    const auto path = (tmpdir() / ("bad" + std::to_string(i++) + ".tsv")).string();
    std::ofstream(path) << r.text;
    try {
      ngf::io::read_table(path);
      ADD_FAILURE() << "accepted: " << r.text;
    } catch (const ngf::core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(r.expect), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
}

TEST(LayerSeries, MergeChecksPartsAndDropsRepeatedFrames) {
  Column c;
  c.frames = 8;
  auto a = make_series(c, 1), b = make_series(c, 2);
  for (auto& t : b.timestep) t += 7000;  // b starts at a's last timestep
  b.source = "b";
  auto m = ngf::io::merge_layer_series({b, a});
  EXPECT_EQ(m.frames(), 15u);
  EXPECT_TRUE(std::is_sorted(m.timestep.begin(), m.timestep.end()));
  auto overlap = b;
  for (auto& t : overlap.timestep) t -= 3000;
  EXPECT_THROW(ngf::io::merge_layer_series({a, overlap}), ngf::core::InputError);
  auto other_flow = b;
  other_flow.attributes.set("flow", "another");
  EXPECT_THROW(ngf::io::merge_layer_series({a, other_flow}), ngf::core::InputError);
  auto other_grid = b;
  other_grid.layer_width *= 2;
  EXPECT_THROW(ngf::io::merge_layer_series({a, other_grid}), ngf::core::InputError);
  // a part missing between two (issue 34): refused, naming both parts and the frames missing; with
  // allow_gaps merged and recorded
  auto c3 = b;
  for (auto& t : c3.timestep) t += 7000;  // starts at b's end (14000): after a (ends 7000), 6 frames are missing
  c3.source = "c";
  try {
    ngf::io::merge_layer_series({a, c3});
    ADD_FAILURE() << "a gap was accepted";
  } catch (const ngf::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c starts at timestep 14000, 6 frames after"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("a part is missing between them"), std::string::npos) << e.what();
    EXPECT_EQ(e.remedy(), ngf::core::Remedy::allow_gaps);
  }
  EXPECT_NO_THROW(ngf::io::merge_layer_series({a, b, c3}));  // with b in between: continuous
  const auto g = ngf::io::merge_layer_series({a, c3}, true);
  EXPECT_NE(g.attributes.find("gaps")->find("frames after"), std::string::npos);
}

TEST(Selection, ThinningKeepsEveryStrideThFrameWhole) {
  ngf::io::LayerSeries s;
  s.n_layers = 2;
  s.layer_width = 1;
  for (int f = 0; f < 10; ++f) {
    s.timestep.push_back(100 * f);
    s.flow_grains.push_back(5);
    s.time.push_back(0.1 * f);
    s.wall_bottom_z.push_back(0);
    s.wall_top_z.push_back(f);
    s.origin_z.push_back(0);
    for (int k = 0; k < 2; ++k) s.field[0].push_back(10 * f + k);
  }
  const auto t = thin_frames(s, 1, 10, 4);  // frames 1, 5, 9
  ASSERT_EQ(t.frames(), 3u);
  EXPECT_EQ(t.timestep[1], 500);
  EXPECT_DOUBLE_EQ(t.wall_top_z[2], 9);
  EXPECT_DOUBLE_EQ(t.at(ngf::io::Field(0), 2, 1), 91);
  EXPECT_TRUE(t.field[1].empty());  // absent fields stay absent
}

// The shear-rate stencil's bias where ln g curves (the edges of creeping zones): on a velocity whose
// rate falls exponentially, gdot = g0 exp(-z/l), central differences over +-D give exactly
// gdot sinh(D/l)/(D/l). With l = 1.5 d: +7.6 % for the +-1 d default, +1.9 % for +-0.5 d (the narrower
// stencil, --gradient-half-width 0.5); l = 1 d: +17.5 % and +4.2 %.
TEST(Profile, ShearRateStencilBiasOnAnExponentialProfile) {
  for (double l : {1.5 * kD, 1.0 * kD}) {
    Column c;
    c.noise = 0;
    const double g0 = 50;
    c.velocity = [&](double z) { return -g0 * l * std::exp(-z / l); };
    const auto s = make_series(c, 5);
    for (double half : {1.0, 0.5}) {
      auto ps = settings();
      ps.gradient_half_width_d = half;
      const Profile p = compute_profile(s, 0, s.frames(), ps);
      const double x = half * kD / l, expected = std::sinh(x) / x;
      int checked = 0;
      for (std::size_t k = 4; k + 4 < p.layer.size(); ++k) {
        const double exact = g0 * std::exp(-p.height[k] / l);
        EXPECT_NEAR(p.value[q_shear_rate][k] / exact, expected, 1e-9) << "l/d " << l / kD << " half " << half << " layer " << k;
        ++checked;
      }
      EXPECT_GT(checked, 40);
    }
  }
}

// The grain size in I and g d/dv: paper (d_m in I, the layer's mean diameter in g d/dv: the default),
// flow (d_m in both) or layer (the layer's in both); a profile made one way and re-expressed another
// way (use_grain_size, as ngf-fit, ngf-compare and ngf-pde-solve do with --grain-size) equals the
// profile made that way, for each of the six conversions.
TEST(Profile, GrainSizePaperFlowOrLayerAndTheConversions) {
  EXPECT_EQ(ProfileSettings{}.grain_size, io::GrainSize::paper);
  // the one rule both the averaging and the reader use: a layer without grains (mean diameter 0) takes d_m
  EXPECT_EQ(io::grain_diameter(true, 1.1e-3, 1e-3), 1.1e-3);
  EXPECT_EQ(io::grain_diameter(true, 0.0, 1e-3), 1e-3);
  EXPECT_EQ(io::grain_diameter(false, 1.1e-3, 1e-3), 1e-3);
  Column c;
  c.noise = 0.01;
  c.diameter = [](double z) { return kD * (1.02 + 0.03 * std::sin(z / (5 * kD))); };
  const auto s = make_series(c, 9);
  auto write = [&](io::GrainSize g) {
    auto ps = settings();
    ps.grain_size = g;
    const Profile p = compute_profile(s, 0, s.frames(), ps);
    io::Table t;
    t.meta = {{"profile_format", io::profile_format_tag}, {"d_m", "0.001"}, {"rho_s_kg_per_m3", "2500"},
              {"layer_width_m", "0.0005"}, {io::grain_size_key, io::to_string(g)}};
    io::ProfileColumns cols;
    for (std::size_t j = 0; j < p.layer.size(); ++j) {
      cols.layer.push_back(p.layer[j]);
      cols.z.push_back(p.height[j]);
      cols.z_over_d.push_back(p.height[j] / kD);
      cols.flags.push_back(p.flags[j]);
    }
    cols.value = p.value;
    cols.error = p.error;
    io::set_profile_columns(t, std::move(cols));
    const auto path = (std::filesystem::path(NGF_TEST_TMP) / (std::string("grain-") + std::string(io::to_string(g)).substr(0, 4) + ".tsv")).string();
    std::filesystem::create_directories(NGF_TEST_TMP);
    io::write_table(path, t, ngf::core::Provenance{"test", "test"});
    return io::read_profile(path);
  };
  const std::vector<io::GrainSize> modes = {io::GrainSize::paper, io::GrainSize::flow, io::GrainSize::layer};
  std::vector<io::ProfileFile> made;
  for (auto g : modes) {
    made.push_back(write(g));
    EXPECT_EQ(made.back().grain_size(), g);
  }
  const io::ProfileFile &paper = made[0], &flow = made[1], &layer = made[2];
  // layer d is 1-5 % above d here: I and g d/dv larger by that much, each where its d is the layer's
  const auto& dl = layer.value(io::q_mean_diameter);
  for (std::size_t r = 0; r < flow.rows(); ++r) {
    const double If = flow.value(io::q_inertial_number)[r], gf = flow.value(io::q_normalized_fluidity)[r];
    if (If > 0) {
      EXPECT_NEAR(layer.value(io::q_inertial_number)[r] / If, dl[r] / kD, 1e-12) << r;
      EXPECT_NEAR(paper.value(io::q_inertial_number)[r] / If, 1.0, 1e-12) << r;
    }
    if (gf > 0) {
      EXPECT_NEAR(layer.value(io::q_normalized_fluidity)[r] / gf, dl[r] / kD, 1e-12) << r;
      EXPECT_NEAR(paper.value(io::q_normalized_fluidity)[r] / gf, dl[r] / kD, 1e-12) << r;
    }
    EXPECT_DOUBLE_EQ(paper.inertial_diameter(r), kD);
    EXPECT_DOUBLE_EQ(paper.fluidity_diameter(r), dl[r]);
    EXPECT_DOUBLE_EQ(flow.fluidity_diameter(r), kD);
    EXPECT_DOUBLE_EQ(layer.inertial_diameter(r), dl[r]);
  }
  for (std::size_t from = 0; from < modes.size(); ++from)
    for (std::size_t to = 0; to < modes.size(); ++to) {
      io::ProfileFile p = made[from];
      p.use_grain_size(modes[to]);
      EXPECT_EQ(p.grain_size(), modes[to]);
      const io::ProfileFile& want = made[to];
      for (io::Quantity q : {io::q_inertial_number, io::q_normalized_fluidity})
        for (std::size_t r = 0; r < want.rows(); ++r) {
          EXPECT_NEAR(p.value(q)[r], want.value(q)[r], 1e-12 * (1 + std::abs(want.value(q)[r]))) << from << "->" << to << " " << r;
          EXPECT_NEAR(p.error(q)[r], want.error(q)[r], 1e-12 * (1 + std::abs(want.error(q)[r]))) << from << "->" << to << " " << r;
        }
      for (std::size_t r = 0; r < want.rows(); ++r) {
        EXPECT_DOUBLE_EQ(p.inertial_diameter(r), want.inertial_diameter(r));
        EXPECT_DOUBLE_EQ(p.fluidity_diameter(r), want.fluidity_diameter(r));
      }
    }
}

// The wall surface: heights and the gap from the walls' mean z +- R (as before) or from the faces the
// flowing grains touch; here the faces lie 0.5 d above the bottom mean and 1 d below the top mean.
TEST(Profile, WallSurfaceFromTheFaces) {
  Column c;
  c.noise = 0;
  auto s = make_series(c, 3);
  const double H = c.layers * kW;
  s.wall_bottom_face_z.assign(s.frames(), 0.5 * kD);
  s.wall_top_face_z.assign(s.frames(), H - 1.0 * kD);
  auto ps = settings();
  const Profile mean = compute_profile(s, 0, s.frames(), ps);
  ps.wall_surface = WallSurface::face;
  const Profile face = compute_profile(s, 0, s.frames(), ps);
  EXPECT_NEAR(mean.gap_m, H, 1e-15);
  EXPECT_NEAR(face.gap_m, H - 1.5 * kD, 1e-15);
  // the same layers, 0.5 d lower above the face; the ones below it dropped
  ASSERT_EQ(face.layer.front(), mean.layer.front() + 1);
  EXPECT_NEAR(face.height.front(), mean.height[1] - 0.5 * kD, 1e-15);
  // the 4 d exclusion counted from the faces: it ends 0.5 d higher at the bottom
  auto first_unflagged = [](const Profile& p) {
    for (std::size_t j = 0; j < p.layer.size(); ++j)
      if (!(p.flags[j] & flag_wall)) return p.layer[j];
    return -1;
  };
  EXPECT_EQ(first_unflagged(face), first_unflagged(mean) + 1);
  s.wall_bottom_face_z.clear();  // layer data from before the faces
  s.wall_top_face_z.clear();
  EXPECT_THROW(compute_profile(s, 0, s.frames(), ps), ngf::core::InputError);
}

// A free top: the surface is each frame's free_surface_z (its mean and SD above the base), and layer
// data of the first layout (the surface in wall_top_face_z, said by the top_boundary attribute) still
// read the same.
TEST(Profile, FreeSurfaceFromItsOwnFieldAndFromTheFirstLayout) {
  Column c;
  c.noise = 0;
  auto s = make_series(c, 5);
  const double H = c.layers * kW;
  s.free_surface_z.clear();
  for (std::size_t f = 0; f < s.frames(); ++f) s.free_surface_z.push_back(s.wall_bottom_z[f] + 0.7 * H + (f % 2 ? 1 : -1) * 0.1 * kD);
  const auto ps = settings();
  const Profile p = compute_profile(s, 0, s.frames(), ps);
  ASSERT_TRUE(p.free_surface);
  EXPECT_NEAR(p.surface_m, 0.7 * H + (s.frames() % 2 ? -0.1 * kD / s.frames() : 0.0), 1e-12);
  EXPECT_NEAR(p.surface_sd_m, 0.1 * kD, 0.1 * kD / s.frames() + 1e-12);
  auto old = s;
  old.wall_top_face_z = old.free_surface_z;
  old.free_surface_z.clear();
  old.attributes.set(ngf::io::key::top_boundary, "free surface (no top wall): per frame wall_top_face_z");
  const Profile q = compute_profile(old, 0, old.frames(), ps);
  ASSERT_TRUE(q.free_surface);
  EXPECT_DOUBLE_EQ(q.surface_m, p.surface_m);
  EXPECT_DOUBLE_EQ(q.surface_sd_m, p.surface_sd_m);
  s.free_surface_z.clear();
  EXPECT_FALSE(compute_profile(s, 0, s.frames(), ps).free_surface) << "a wall's top";
}

// The steadiness check: a stationary series shifts by > 3 sigma a little more often than the t
// distribution says (the block errors of an AR(1) series run low: 35 resolved where 16.8 are expected;
// an RMS shift/sigma of 1.15-1.2 was measured once with the halves' profiles); a drift of Phi and of the velocity is measured as the exact
// shift of the halves' means; layers flagged only for their strain are the creeping set; too few
// blocks is a reason, not a result.
TEST(Steadiness, StationaryDriftingCreepingAndTooShort) {
  Column c;
  c.noise = 0.02;
  std::size_t resolved = 0, compared = 0;
  double expected = 0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const auto s = make_series(c, seed);
    const Profile p = compute_profile(s, 0, s.frames(), settings());
    const SteadinessCheck st = check_steadiness(s, p, settings());
    ASSERT_TRUE(st.problem.empty()) << st.problem;
    EXPECT_EQ(st.blocks_per_half * 2, p.blocks);
    ASSERT_EQ(st.unflagged.size(), 4u);
    for (const auto& d : st.unflagged)
      if (d.quantity == io::q_packing_fraction_smoothed || d.quantity == io::q_shear_rate) {
        resolved += d.resolved;
        compared += d.layers;
        expected += d.expected_by_chance;
      }
    EXPECT_EQ(st.creeping.front().layers, 0u);
  }
  EXPECT_EQ(compared, 20u * 2 * 44);  // 60 layers less 8 on each side within the wall exclusion
  EXPECT_NEAR(expected, 16.8, 0.1);   // t with 2 x (8 - 1) degrees of freedom: 0.95 %
  EXPECT_LE(resolved, 2.5 * expected);
  EXPECT_GE(resolved, 0.5 * expected);

  Column drifting = c;
  drifting.phi_ramp = 0.01;      // Phi rises by 0.01 over the window
  drifting.velocity_ramp = 0.2;  // the velocity by 20 %
  const auto s = make_series(drifting, 3);
  const Profile p = compute_profile(s, 0, s.frames(), settings());
  const SteadinessCheck st = check_steadiness(s, p, settings());
  const double n = static_cast<double>(s.frames());
  const double du = n / (2 * (n - 1));  // halves of n/2 frames: the mean of i/(n-1) differs by this
  const QuantityDrift& phi = st.unflagged[0];
  const QuantityDrift& rate = st.unflagged[1];
  ASSERT_EQ(phi.quantity, io::q_packing_fraction_smoothed);
  ASSERT_EQ(rate.quantity, io::q_shear_rate);
  EXPECT_NEAR(phi.mean_shift / (0.01 * du), 1.0, 0.03);  // measured 0.983
  EXPECT_EQ(phi.resolved, phi.layers);
  EXPECT_NEAR(rate.mean_shift / std::log((1 + 0.1 * du) / (1 - 0.1 * du)), 1.0, 0.1);  // measured 0.95
  EXPECT_GT(rate.resolved, 5u);  // measured 11 of 44: the rate is noisier

  auto creeping = settings();  // every layer short of strain: unflagged none, creeping all but the walls'
  creeping.min_strain = 1e9;
  const SteadinessCheck sc = check_steadiness(s, compute_profile(s, 0, s.frames(), creeping), creeping);
  EXPECT_EQ(sc.unflagged[0].layers, 0u);
  EXPECT_EQ(sc.creeping[0].layers, 44u);
  EXPECT_EQ(sc.creeping[0].resolved, 44u);
  EXPECT_NE(format_report(sc).find("creeping zone"), std::string::npos);
  EXPECT_EQ(format_report(sc).find("unflagged layers:"), std::string::npos);

  auto few = settings();  // 5 blocks: not done, with the reason
  few.block_frames = 100;
  const SteadinessCheck sf = check_steadiness(s, compute_profile(s, 0, s.frames(), few), few);
  EXPECT_NE(sf.problem.find("fewer than 8 blocks (5)"), std::string::npos) << sf.problem;
  EXPECT_TRUE(sf.unflagged.empty());
  EXPECT_EQ(format_report(sf), "steadiness check: not done (fewer than 8 blocks (5))\n");

  // a layer in tension over the first half only: the whole averages, the half cannot; a reason, no throw
  auto torn = make_series(c, 4);
  const std::size_t L = static_cast<std::size_t>(torn.n_layers);
  for (std::size_t i = 0; i < torn.frames(); ++i)
    torn.field[B::stress_contact_zz][i * L + 30] = i < torn.frames() / 2 ? 1000.0 : -1200.0;
  const Profile pt = compute_profile(torn, 0, torn.frames(), settings());
  const SteadinessCheck stt = check_steadiness(torn, pt, settings());
  EXPECT_NE(stt.problem.find("a half could not be averaged: "), std::string::npos) << stt.problem;
  EXPECT_NE(stt.problem.find("Pa <= 0"), std::string::npos) << stt.problem;
}

// cylindrical shells (issue 45): an annulus from its inner cylinder's surface at R_i = 10 d outwards, omega(r) =
// a + b r so that the shear rate is |r d omega/dr| = b r, and the stresses of a steady annular flow: sigma_rt =
// C / r^2 (one torque on every shell), sigma_rr = sigma_tt = -P (no hoop difference: sigma_rr constant)
namespace {
LayerSeries annulus_series(double rt_power, unsigned seed) {
  LayerSeries s;
  s.source = "annulus";
  s.layer_width = kW;
  s.n_layers = 40;
  s.attributes = {{"d_m", "0.001"}, {"rho_s_kg_per_m3", "2500"}, {"flow", "annulus"}, {"geometry", ngf::io::geometry_cylindrical}};
  const double Ri = 10 * kD, a = 4, b = -150, C = 30 * Ri * Ri, P = 100;
  const std::size_t n = 40, frames = 256;
  for (auto& f : s.field) f.assign(frames * n, 0.0);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0.0, 1.0);
  for (std::size_t i = 0; i < frames; ++i) {
    s.timestep.push_back(1000 * static_cast<std::int64_t>(i));
    s.time.push_back(1e-3 * i);
    s.wall_bottom_z.push_back(Ri);
    s.wall_top_z.push_back(Ri + n * kW);
    s.origin_z.push_back(Ri);
    s.flow_grains.push_back(1000);
    for (std::size_t k = 0; k < n; ++k) {
      const double r = Ri + (k + 0.5) * kW;
      const std::size_t j = i * n + k;
      s.field[B::packing_fraction][j] = 0.6;
      s.field[B::mean_diameter][j] = kD;
      s.field[B::grain_count][j] = 50;
      s.field[B::velocity_y][j] = a + b * r;  // omega
      s.field[B::granular_temperature][j] = 1e-4;
      s.field[B::stress_contact_xx][j] = -P * (1 + 0.001 * e(rng));  // rr
      s.field[B::stress_contact_yy][j] = -P;                         // tt
      s.field[B::stress_contact_zz][j] = -P;
      s.field[B::stress_contact_xy][j] = C / std::pow(r, rt_power) * (1 + 0.001 * e(rng));  // rt
    }
  }
  return s;
}
}  // namespace

TEST(Profile, ShellsShearRateAndTheTorqueBalance) {
  const auto s = annulus_series(2, 3);
  ASSERT_EQ(s.geometry(), ngf::io::LayerGeometry::cylindrical);
  const Profile p = compute_profile(s, 0, s.frames(), settings());
  ASSERT_EQ(p.geometry, ngf::io::LayerGeometry::cylindrical);
  EXPECT_NEAR(p.radius_offset_m, 10 * kD, 1e-15);
  for (std::size_t j = 2; j + 2 < p.layer.size(); ++j) {
    const double r = p.radius(j);
    EXPECT_NEAR(p.value[q_shear_rate][j], 150 * r, 1e-9 * 150 * r) << j;  // |r d omega/dr| = |b| r, exact for a linear omega
    EXPECT_NEAR(p.value[q_velocity_y][j], 4 - 150 * r, 1e-12) << j;
  }
  const auto chk = check_annulus_balance(p, 0.02);
  ASSERT_TRUE(chk.problem.empty()) << chk.problem;
  EXPECT_TRUE(chk.pass) << format_report(chk, "");
  EXPECT_NEAR(annulus_torque_per_length(chk), 2 * std::numbers::pi * 30 * 1e-4, 1e-3 * 2 * std::numbers::pi * 30 * 1e-4);
  // a shear stress constant in r (a planar shear's) breaks the torque balance
  const Profile q = compute_profile(annulus_series(0, 3), 0, s.frames(), settings());
  const auto bad = check_annulus_balance(q, 0.02);
  EXPECT_FALSE(bad.pass) << format_report(bad, "");
}

// ngf-annulus's comparison (tools/annulus_command.hpp): the tail's decay length and a synthetic annulus whose
// yield radius, local solution and DEM decay length are known.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "io/ave_time_format.hpp"

#include "io/profile_format.hpp"
#include "rheology/laws.hpp"
#include "tools/annulus_command.hpp"

using namespace ngf;

// omega = 5 exp(-r/2.5): lambda = 2.5 d exactly, with errors or without, and its error from them; a rising omega has none, nor have two shells
TEST(AnnulusTail, DecayLengthOfAnExponential) {
  std::vector<double> r, w, se;
  for (int k = 0; k < 8; ++k) r.push_back(12 + 0.5 * k), w.push_back(5 * std::exp(-r.back() / 2.5)), se.push_back(0.02 * w.back());
  const tools::TailDecay a = tools::fit_tail_decay(r, w, se), b = tools::fit_tail_decay(r, w, {});
  EXPECT_NEAR(a.lambda_d, 2.5, 1e-9);
  EXPECT_NEAR(b.lambda_d, 2.5, 1e-9);
  EXPECT_EQ(a.shells, 8u);
  // the slope's error from the weights alone (a perfect fit: chi2 = 0): 0.02 / sqrt(sum (r - mean)^2), 10.5 d^2
  // here; lambda's = lambda^2 times it
  EXPECT_NEAR(a.lambda_se_d, 2.5 * 2.5 * 0.02 / std::sqrt(10.5), 1e-9);
  // a negative rotation decays the same
  std::vector<double> neg = w;
  for (auto& x : neg) x = -x;
  EXPECT_NEAR(tools::fit_tail_decay(r, neg, se).lambda_d, 2.5, 1e-9);
  std::vector<double> rising(w.rbegin(), w.rend());
  const tools::TailDecay c = tools::fit_tail_decay(r, rising, se);
  EXPECT_TRUE(std::isnan(c.lambda_d));
  EXPECT_NE(c.note.find("does not fall"), std::string::npos) << c.note;
  const tools::TailDecay e = tools::fit_tail_decay({1, 2}, {1, 0.5}, {0.1, 0.1});
  EXPECT_TRUE(std::isnan(e.lambda_d));
  EXPECT_NE(e.note.find("fewer than 3"), std::string::npos) << e.note;
}

// mu(r) = mu_w (R_i/r)^2 at a constant P (the torque balance), g_op the local solution plus a creeping tail, omega
// = 5 exp(-(r - R_i)/(2 d)) with 1 % errors: the yield radius R_i sqrt(mu_w/mu_s), the local omega 0 beyond it and
// positive inside, NGF's omega the DEM's at the outer end, the DEM's decay length 2 d
namespace {
constexpr double kD = 1e-3, kRi = 10 * kD;
// mu(r) = mu_w (R_i/r)^2 at a constant P, g_op the local solution plus a creeping tail, omega = 5 exp(-(r - R_i)/(2 d))
// with 1 % errors, 30 shells of d/2 from R_i
io::ProfileFile synthetic_annulus(double mu_w) {
  const double d = kD, Ri = kRi, P = 100, rho = 2500;
  const rheology::MuI mu_law = rheology::paper_mu_i;
  io::Table t;
  t.source = "synthetic";
  t.meta = {{"profile_format", io::profile_format_tag}, {"d_m", "0.001"}, {"rho_s_kg_per_m3", "2500"}, {"geometry", io::geometry_cylindrical},
            {"layer_width_m", "0.0005"}, {"flow", "annulus"}, {"inner_surface_speed_V0", "0.03"}};
  io::ProfileColumns c;
  c.geometry = io::LayerGeometry::cylindrical;
  const int n = 30;
  for (int j = 0; j < n; ++j) {
    const double r = Ri + (j + 0.5) * 0.5 * d;
    c.layer.push_back(j), c.z.push_back(r), c.z_over_d.push_back(r / d), c.flags.push_back(0);
  }
  for (int q = 0; q < io::quantity_count; ++q) c.value[q].assign(n, 0.0), c.error[q].assign(n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double r = c.z[j], mu = mu_w * Ri * Ri / (r * r);
    // the local rheology's g: I(mu)/mu sqrt(P/rho)/d, I(mu) = I0 (mu - mu_s)/(mu_2 - mu)
    const double I = mu > mu_law.mu_s ? mu_law.I0 * (mu - mu_law.mu_s) / (mu_law.mu_2() - mu) : 0;
    c.value[io::q_friction_coefficient][j] = mu;
    c.value[io::q_pressure][j] = P;
    c.value[io::q_mean_diameter][j] = d;
    c.value[io::q_inertial_number][j] = I;
    c.value[io::q_fluidity][j] = I / mu * std::sqrt(P / rho) / d + 0.1 * std::exp(-(r - Ri) / (2 * d));
    c.value[io::q_velocity_y][j] = 5 * std::exp(-(r - Ri) / (2 * d));
    c.error[io::q_velocity_y][j] = 0.01 * c.value[io::q_velocity_y][j];
    c.value[io::q_stress_xy][j] = -mu * P;
    c.value[io::q_packing_fraction_smoothed][j] = 0.6;
    c.value[io::q_velocity_fluctuation][j] = 1e-3;
  }
  io::set_profile_columns(t, std::move(c));
  t.row_line.resize(n);
  io::ProfileFile pf = io::read_profile(std::move(t));
  return pf;
}
}  // namespace

TEST(AnnulusComparison, ASyntheticAnnulus) {
  const double mu_w = 0.6;
  const rheology::MuI mu_law = rheology::paper_mu_i;
  const int n = 30;
  const io::ProfileFile pf = synthetic_annulus(mu_w);
  const tools::AnnulusComparison cmp = tools::compare_annuli({pf}, mu_law, rheology::paper_hyperbola, 0.44);
  ASSERT_EQ(cmp.flows.size(), 1u);
  const tools::AnnulusFlow& f = cmp.flows[0];
  ASSERT_EQ(f.shells.size(), static_cast<std::size_t>(n));
  EXPECT_NEAR(f.r_yield_d, 10 * std::sqrt(mu_w / mu_law.mu_s), 0.01);
  EXPECT_DOUBLE_EQ(f.inner_speed_V0, 0.03);
  EXPECT_DOUBLE_EQ(f.I_inner, f.shells[1].I);  // the first compared shell: the interval's first is its end
  EXPECT_EQ(f.pairs.op_pde.n, static_cast<std::size_t>(n - 2));
  for (const auto& s : f.shells) {
    if (s.r_d > f.r_yield_d + 0.5) {
      EXPECT_EQ(s.g_local, 0) << s.r_d;
      EXPECT_EQ(s.omega_local, 0) << s.r_d;
      EXPECT_TRUE(s.in_tail) << s.r_d;
    }
    if (s.r_d < f.r_yield_d - 0.5) EXPECT_GT(s.omega_local, 0) << s.r_d;
    EXPECT_GT(s.omega_pde, 0) << s.r_d;
  }
  EXPECT_DOUBLE_EQ(f.shells.back().omega_pde, f.shells.back().omega);
  EXPECT_NEAR(f.tail_dem.lambda_d, 2, 1e-9);
  EXPECT_TRUE(std::isfinite(f.tail_ngf.lambda_d));
  // mu below mu_s from the inner wall on (the yield radius inside the wall exclusion): no yield radius in the
  // interval, the whole interval creeps, and its decay length is still the DEM's 2 d
  const tools::AnnulusFlow g = tools::compare_annuli({synthetic_annulus(0.3)}, mu_law, rheology::paper_hyperbola, 0.44).flows[0];
  EXPECT_TRUE(std::isnan(g.r_yield_d));
  EXPECT_TRUE(g.creeps_from_inner_end);
  EXPECT_NEAR(g.tail_dem.lambda_d, 2, 1e-9);
  EXPECT_EQ(g.tail_dem.shells, static_cast<std::size_t>(n));
  EXPECT_FALSE(f.creeps_from_inner_end);
  // a planar profile is refused
  io::Table planar;
  planar.source = "planar";
  planar.meta = {{"profile_format", io::profile_format_tag}, {"d_m", "0.001"}};
  EXPECT_THROW(tools::compare_annuli({io::read_profile(std::move(planar))}, mu_law, rheology::paper_hyperbola, 0.44), core::InputError);
}

// LAMMPS's fix ave/time file read by its names; the torques per length as the mean of the parts' means over L,
// their error from the parts' scatter: parts with means (-2, -4) and (3, 5) N m over L = 0.5 m give -6 +- 2 and
// 8 +- 2 N; a file with a row of another width, without its header, or without the torques is refused
TEST(AnnulusTorques, ThePartsMeansOverTheLength) {
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    std::FILE* f = std::fopen((dir + "/" + name).c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return dir + "/" + name;
  };
  const std::string head = "# Time-averaged data for fix torques\n# TimeStep v_P_outer c_r_outer c_torque_inner c_torque_outer\n";
  const auto a = io::read_ave_time(write("t1.txt", head + "100 60 0.016 -1 2\n200 61 0.016 -3 4\n"));
  const auto b = io::read_ave_time(write("t2.txt", head + "300 62 0.016 -4 5\n400 63 0.016 -4 5\n"));
  EXPECT_EQ(a.rows(), 2u);
  EXPECT_EQ(a.column("v_P_outer"), (std::vector<double>{60, 61}));
  const tools::WallTorques w = tools::wall_torques({a, b}, 0.5);
  EXPECT_DOUBLE_EQ(w.inner, -6);
  EXPECT_DOUBLE_EQ(w.outer, 8);
  // the parts' means per length: -4 and -8, 6 and 10: standard deviation 2 sqrt 2, over sqrt 2
  EXPECT_DOUBLE_EQ(w.inner_se, 2);
  EXPECT_DOUBLE_EQ(w.outer_se, 2);
  EXPECT_EQ(w.parts, 2u);
  EXPECT_THROW(io::read_ave_time(write("t3.txt", head + "100 60 0.016 -1\n")), core::InputError);
  EXPECT_THROW(io::read_ave_time(write("t4.txt", "100 60 0.016 -1 2\n")), core::InputError);
  EXPECT_THROW(io::read_ave_time(write("t5.txt", head)), core::InputError);
  const auto c = io::read_ave_time(write("t6.txt", "# TimeStep v_x\n1 2\n"));
  EXPECT_THROW(tools::wall_torques({c}, 1), core::InputError);
  EXPECT_THROW(tools::wall_torques({a}, 0), core::InputError);
}

// The NGF PDE on the 20 bundled long profiles for every A >= 0 and grid (issue 29): every cell of
// A in {0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.44, 5, 50} x refine in {1, 4, 16, 64} converges (Newton,
// scaled residual <= 1e-10); the solution is continuous in A down to 0 (in the flowing layers at least
// 1 d from any layer with mu <= mu_s and from the ends |ln g_A - ln g_0| falls as A^2, below 1e-6 at
// A = 1e-6); the solver's a-priori bound on ln g's grid error holds against refine 64 on every coarser
// grid, and where the grid resolves the boundary layers the error is below 0.05; and the transient
// route, where it can represent g, reaches Newton's solution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/error.hpp"
#include "io/metadata_keys.hpp"
#include "io/profile_format.hpp"
#include "core/interpolate.hpp"
#include "pde/a_scan.hpp"
#include "pde/profile_problem.hpp"
#include "rheology/laws.hpp"

using namespace ngf;

namespace {
const std::vector<double> kA = {0, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.44, 5, 50};
const std::vector<int> kRefine = {1, 4, 16, 64};
// the long data's mu(I) (ngf-fit on the 20 long profiles)
const rheology::MuI kMu{0.3718355378735638, 0.9863235413056818 - 0.3718355378735638,
                        (0.9863235413056818 - 0.3718355378735638) / 0.958790015915815};

std::vector<std::string> long_profiles() {
  std::vector<std::string> v;
  for (const auto& e : std::filesystem::directory_iterator(std::string(NGF_SAMPLES) + "/profiles-long"))
    if (e.path().string().ends_with(".profile.tsv")) v.push_back(e.path().string());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

TEST(PdeProfiles, EveryAEveryGridEveryLongProfile) {
  const auto files = long_profiles();
  ASSERT_EQ(files.size(), 20u);
  int cells = 0;
  for (const auto& f : files) {
    const io::ProfileFile pf = io::read_profile(f);
    std::map<std::pair<double, int>, pde::ProfileSolution> sol;
    for (double A : kA)
      for (int R : kRefine) {
        pde::Interval iv;
        iv.refine = R;
        const pde::Material m = pde::material_from(kMu, A, pf.rho_s());
        try {
          auto s = pde::solve_profile(pf, m, iv, pde::SolveOptions{});
          EXPECT_LE(s.solution.residual_norm, 1e-10) << f << " A " << A << " refine " << R;
          sol.emplace(std::pair{A, R}, std::move(s));
          ++cells;
        } catch (const core::Error& e) {
          ADD_FAILURE() << f << " A " << A << " refine " << R << ": " << e.what();
        }
      }
    // continuity in A at the layers' grid: the flowing layers away from mu_s and the ends
    const auto& zero = sol.at({0.0, 1});
    const auto& p = zero.problem;
    const double d = zero.d;
    std::vector<std::size_t> flowing;
    for (std::size_t i = 0; i < p.z.size(); ++i) {
      bool ok = p.mu[i] > kMu.mu_s && zero.solution.g[i] > 0 && p.z[i] - p.z.front() >= d && p.z.back() - p.z[i] >= d;
      for (std::size_t j = 0; j < p.z.size() && ok; ++j) ok = !(p.mu[j] <= kMu.mu_s && std::abs(p.z[i] - p.z[j]) < d);
      if (ok) flowing.push_back(i);
    }
    // |ln g_A - ln g_0| in those layers scales as A^2 (the linearised correction a g''/(c1 g)), with a
    // flow's own coefficient (large where mu is barely above mu_s): each decade of A moves it by 100
    std::vector<double> worst;
    const std::vector<double> small = {1e-6, 1e-5, 1e-4, 1e-3};
    for (double A : small) {
      double w = 0;
      for (std::size_t i : flowing) w = std::max(w, std::abs(sol.at({A, 1}).solution.log_g[i] - std::log(zero.solution.g[i])));
      worst.push_back(w);
    }
    // what the README quotes (ctest -R PdeProfiles -V prints it): per flow the distance from the local
    // solution in the flowing layers and ln g at the creeping zone's deepest layer, A = 1e-2 .. 1e-6
    std::string line = f.substr(f.find_last_of('/') + 1) + ": max |ln g_A - ln g_0| (flowing), A = 1e-6 .. 1e-3:";
    char num[32];
    for (double w : worst) std::snprintf(num, sizeof num, " %.2g", w), line += num;
    line += "; lowest ln g (creeping), A = 1e-2 .. 1e-6:";
    for (double A : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
      double lowest = 0;
      for (std::size_t i = 0; i < p.z.size(); ++i)
        if (zero.solution.g[i] == 0) lowest = std::min(lowest, sol.at({A, 1}).solution.log_g[i]);
      std::snprintf(num, sizeof num, " %.1f", lowest), line += num;
    }
    std::printf("%s\n", line.c_str());
    if (!flowing.empty()) {
      EXPECT_LT(worst[0], 1e-6) << f << ": A = 1e-6 is the local solution in the flowing layers";
      for (std::size_t k = 1; k < worst.size(); ++k)
        if (worst[k - 1] > 1e-12 && worst[k] < 1e-2) EXPECT_NEAR(worst[k] / worst[k - 1], 100, 10) << f << ": A^2 from A = " << small[k - 1] << " to " << small[k];
    }
    // the grid: the a-priori bound on ln g's grid error holds against the finest grid, in the creeping
    // zones of the chutes and the gravity flows (mu smooth across them). Not in the slow planar flows: there
    // mu fluctuates about mu_s from layer to layer, and refining interpolates it, which changes the problem
    // itself (measured: up to 0.056 in ln g at A = 0.1, refine 1 against 64), beyond what the bound covers.
    for (double A : kA) {
      if (A == 0 || pf.family() == io::family_planar) continue;
      const auto& fine = sol.at({A, 64});
      for (int R : {1, 4, 16}) {
        const auto& s = sol.at({A, R});
        // at the layers of a creeping zone (3 or more consecutive layers with mu < mu_s), where g decays
        // and the bound applies; elsewhere refining also interpolates mu between noisy layers near mu_s,
        // a change of the problem the bound does not cover (the slow planar flows: up to 0.06 in ln g at A = 0.1)
        double err = 0;
        const std::size_t step = static_cast<std::size_t>(R), layers = (s.problem.z.size() - 1) / step + 1;
        for (std::size_t l = 0; l < layers; ++l) {
          auto creeping = [&](std::size_t m) { return m < layers && s.problem.mu[m * step] < kMu.mu_s; };
          const bool zone = creeping(l) && ((l >= 2 && creeping(l - 1) && creeping(l - 2)) || (l >= 1 && creeping(l - 1) && creeping(l + 1)) ||
                                            (creeping(l + 1) && creeping(l + 2)));
          if (zone) err = std::max(err, std::abs(s.solution.log_g[l * step] - fine.solution.log_g[l * 64]));
        }
        EXPECT_LE(err, s.solution.resolution.ln_g_error + 1e-3 * (1 + s.solution.resolution.ln_g_error))
            << f << " A " << A << " refine " << R << " (bound " << s.solution.resolution.ln_g_error << ")";
        if (s.solution.resolution.resolved()) EXPECT_LT(err, 0.05) << f << " A " << A << " refine " << R;
      }
    }
    // the transient route where g is representable: the same discrete solution
    for (double A : {0.1, 0.44, 5.0}) {
      pde::SolveOptions so;
      so.method = pde::Method::transient;
      const auto t = pde::solve_profile(pf, pde::material_from(kMu, A, pf.rho_s()), pde::Interval{}, so);
      const auto& nw = sol.at({A, 1}).solution;
      for (std::size_t i = 0; i < nw.g.size(); ++i) EXPECT_NEAR(t.solution.log_g[i], nw.log_g[i], 1e-6) << f << " A " << A;
    }
  }
  EXPECT_EQ(cells, 20 * 40);
}

// The A scan (pde/a_scan, moved from ngf-compare, issue 27): a long chute profile whose g is replaced by
// the PDE's own solution at A = 0.6 gives back A = 0.6, S = 0 there; the flow's own data give the A
// ngf-compare reports for it (0.40 +- 0.04 for chute-fv-60: an interior minimum with an error); a grid
// where the PDE fails says at which A.
TEST(AScan, AProfileMadeAtAKnownAGivesItBack) {
  io::ProfileFile prof = io::read_profile(std::string(NGF_SAMPLES) + "/profiles-long/chute-fv-60.profile.tsv");
  const pde::ProfileSolution ps =
      pde::solve_profile(prof, pde::material_from(kMu, 0.6, prof.rho_s()), pde::Interval{}, pde::SolveOptions{});
  const int col = prof.table.find_column(io::quantity_info[io::q_fluidity].name);
  ASSERT_GE(col, 0);
  const auto& z = prof.z();
  for (std::size_t r = 0; r < prof.rows(); ++r)
    if (z[r] >= ps.problem.z.front() && z[r] <= ps.problem.z.back())
      prof.table.data[static_cast<std::size_t>(col)][r] = core::interpolate(ps.problem.z, ps.solution.g, z[r]);
  pde::AScan s = pde::scan_A(prof, kMu, pde::AGrid{0.3, 0.9, 0.05}, 0);
  ASSERT_EQ(s.A.size(), 13u);
  EXPECT_GT(s.layers, 10u);
  s.finish();
  EXPECT_NEAR(s.best, 0.6, 0.01);
  EXPECT_LT(s.S[6], 1e-18) << "S at A = 0.6 itself";
  // the parabola through the three lowest points: its minimum is S(A)'s within the curvature's change
  EXPECT_LT(std::abs(s.S_min), 0.05 * s.S[5]) << "S(0.55) = " << s.S[5];
  EXPECT_EQ(s.se, 0) << "an exact fit has no error";
  // the flow's own data: an interior minimum with a finite error
  pde::AScan own = pde::scan_A(io::read_profile(std::string(NGF_SAMPLES) + "/profiles-long/chute-fv-60.profile.tsv"), kMu,
                               pde::AGrid{0.1, 1.5, 0.02}, 0);
  own.finish();
  EXPECT_GT(own.best, 0.2);
  EXPECT_LT(own.best, 0.7);
  EXPECT_TRUE(std::isfinite(own.se) && own.se > 0) << own.se;
  // a grid reaching A < 0: the solver's refusal, naming the A
  try {
    pde::scan_A(prof, kMu, pde::AGrid{-0.1, 0.1, 0.1}, 0);
    FAIL() << "a negative A was solved";
  } catch (const core::Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("A = -0.1: ", 0), 0u) << e.what();
  }
}

// a profile of cylindrical shells (issue 45): solve_profile takes the radial Laplacian and integrates the
// angular velocity, d omega/dr = sign(sigma_rt) g mu / r from the outermost node inwards. mu(r) = mu_i (R_i/r)^2 at a
// constant P, as the torque balance gives, flowing near the inner wall and creeping beyond the local yield
// radius R_i sqrt(mu_i/mu_s)
TEST(PdeProfiles, ShellsAreSolvedInR) {
  const double d = 1e-3, Ri = 10 * d, P = 100, mu_i = 0.6, rho = 2500;
  io::Table t;
  t.source = "shells";
  t.meta = {{"profile_format", io::profile_format_tag}, {"d_m", "0.001"}, {"rho_s_kg_per_m3", "2500"}, {"geometry", io::geometry_cylindrical},
            {"layer_width_m", "0.0005"}, {"flow", "annulus"}};
  io::ProfileColumns c;
  c.geometry = io::LayerGeometry::cylindrical;
  const int n = 40;
  for (int j = 0; j < n; ++j) {
    const double r = Ri + (j + 0.5) * 0.5 * d;
    c.layer.push_back(j), c.z.push_back(r), c.z_over_d.push_back(r / d), c.flags.push_back(0);
  }
  for (int q = 0; q < io::quantity_count; ++q) c.value[q].assign(n, 0.0), c.error[q].assign(n, 0.0);
  for (int j = 0; j < n; ++j) {
    const double r = c.z[j], mu = mu_i * Ri * Ri / (r * r);
    c.value[io::q_friction_coefficient][j] = mu;
    c.value[io::q_pressure][j] = P;
    c.value[io::q_mean_diameter][j] = d;
    c.value[io::q_fluidity][j] = 10 * std::exp(-(r - Ri) / (2 * d));
    c.value[io::q_velocity_y][j] = 5 * std::exp(-(r - Ri) / (2 * d));  // omega
    c.value[io::q_stress_xy][j] = mu * P;                               // sigma_rt > 0
  }
  io::set_profile_columns(t, std::move(c));
  t.row_line.resize(n);
  const io::ProfileFile pf = io::read_profile(std::move(t));
  ASSERT_EQ(pf.geometry(), io::LayerGeometry::cylindrical);
  const pde::Material m = pde::material_from(kMu, 0.44, rho);
  const pde::ProfileSolution s = pde::solve_profile(pf, m, pde::Interval{}, pde::SolveOptions{});
  ASSERT_EQ(s.problem.coordinate, pde::Coordinate::radial);
  EXPECT_LE(s.solution.residual_norm, 1e-10);
  // the same problem in z (no g'/r term) has another solution: the radial term is in
  pde::Problem planar = s.problem;
  planar.coordinate = pde::Coordinate::planar;
  const pde::Solution sp = pde::solve(planar, m, pde::SolveOptions{});
  double most = 0;
  for (std::size_t i = 0; i < sp.g.size(); ++i) most = std::max(most, std::abs(std::log(sp.g[i] / s.solution.g[i])));
  EXPECT_GT(most, 1e-3);
  // omega: the DEM's at the outermost node, then the trapezoid of g mu / r inwards (sigma_rt > 0 everywhere)
  EXPECT_DOUBLE_EQ(s.velocity_pde.back(), s.velocity_dem.back());
  for (std::size_t i = 1; i < s.problem.z.size(); ++i) {
    const double r0 = s.problem.z[i - 1], r1 = s.problem.z[i];
    const double f0 = s.solution.g[i - 1] * s.problem.mu[i - 1] / r0, f1 = s.solution.g[i] * s.problem.mu[i] / r1;
    EXPECT_NEAR(s.velocity_pde[i] - s.velocity_pde[i - 1], 0.5 * (f0 + f1) * (r1 - r0), 1e-12 * std::abs(s.velocity_pde[0])) << i;
  }
  pde::Interval zero;
  zero.bottom = pde::Boundary::vanishing;
  EXPECT_THROW(pde::solve_profile(pf, m, zero, pde::SolveOptions{}), core::UsageError);
}

// g = 0 at a free surface (issue 47): the last node at the profile's free_surface_m with g = 0, the interval's
// layers below it solved; a profile without a free surface refuses the condition
TEST(PdeProfiles, ZeroFluidityAtTheFreeSurface) {
  const io::ProfileFile pf = io::read_profile(std::string(NGF_SAMPLES) + "/incline/incline-23-1500.profile.tsv");
  const double H = pf.table.meta.number(io::key::free_surface_m);
  pde::Interval iv;
  iv.bottom = pde::Boundary::vanishing;
  iv.top = pde::Boundary::vanishing;
  const pde::Material m = pde::material_from(kMu, 0.44, pf.rho_s());
  const pde::ProfileSolution s = pde::solve_profile(pf, m, iv, pde::SolveOptions{});
  EXPECT_LE(s.solution.residual_norm, 1e-10);
  EXPECT_DOUBLE_EQ(s.problem.z.back(), H);
  EXPECT_EQ(s.solution.g.back(), 0.0);
  EXPECT_EQ(s.solution.g.front(), 0.0);
  for (std::size_t i = 1; i + 1 < s.solution.g.size(); ++i) EXPECT_GT(s.solution.g[i], 0) << i;
  // g' = 0 instead: a larger g near the top (the condition lets it stay up)
  iv.top = pde::Boundary::neumann;
  const pde::ProfileSolution n = pde::solve_profile(pf, m, iv, pde::SolveOptions{});
  EXPECT_GT(n.solution.g.back(), s.solution.g[s.solution.g.size() - 2]);
  const io::ProfileFile walls = io::read_profile(std::string(NGF_SAMPLES) + "/profiles-small/planar-V1.profile.tsv");
  iv = pde::Interval{};
  iv.top = pde::Boundary::vanishing;
  EXPECT_THROW(pde::solve_profile(walls, m, iv, pde::SolveOptions{}), core::UsageError);
}

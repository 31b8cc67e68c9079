// The steady NGF PDE solver: exact and manufactured solutions, second-order convergence, the two
// methods against each other, and the hard cases that must stay numerically stable.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "pde/fluidity_pde.hpp"

using namespace ngf::pde;

namespace {
constexpr double kD = 8e-4;

Problem uniform(std::size_t n, double L, double mu, double P) {
  Problem p;
  for (std::size_t i = 0; i < n; ++i) {
    p.z.push_back(L * i / (n - 1));
    p.mu.push_back(mu);
    p.P.push_back(P);
    p.d.push_back(kD);
  }
  return p;
}

// Solves p with both methods; every g finite and positive; then check(solution, method).
template <class Check>
void solve_both(const Problem& p, const Material& m, Check&& check) {
  for (Method meth : {Method::newton, Method::transient}) {
    SolveOptions o;
    o.method = meth;
    const auto s = solve(p, m, o);
    for (double g : s.g) {
      EXPECT_TRUE(std::isfinite(g)) << to_string(meth);
      EXPECT_GT(g, 0) << to_string(meth);
    }
    check(s, meth);
  }
}

double g_local(const Material& m, double mu, double P, double d) {
  return std::sqrt(P / (m.rho_s * d * d)) * (m.mu_2 - m.mu_s) * (mu - m.mu_s) / (m.b * mu * (m.mu_2 - mu));
}

// A manufactured problem on [0, L]: smooth mu(z), P(z) and a chosen g*(z); the source makes g* exact.
struct Manufactured {
  Material m;
  double L = 30 * kD;
  // g* above the local solution everywhere: the source is then positive and the solution unique
  // (below it the quadratic c2 g^2 + c1 g = s has two positive roots)
  double g_star(double z) const { return 200.0 * (1.5 + std::sin(std::numbers::pi * z / L)); }
  double g_star_zz(double z) const {
    const double k = std::numbers::pi / L;
    return -200.0 * k * k * std::sin(k * z);
  }
  double mu(double z) const { return 0.3 + 0.25 * z / L; }   // crosses mu_s: creeping and flowing parts
  double P(double z) const { return 60 + 100 * (1 - z / L); }
  Problem problem(std::size_t n) const {
    Problem p;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = L * i / (n - 1);
      p.z.push_back(z);
      p.mu.push_back(mu(z));
      p.P.push_back(P(z));
      p.d.push_back(kD);
      const double a = m.A * m.A * kD * kD;
      const double c1 = (m.mu_2 - m.mu_s) * (m.mu_s - mu(z)) / (m.mu_2 - mu(z));
      const double c2 = m.b * mu(z) * std::sqrt(m.rho_s * kD * kD / P(z));
      const double g = g_star(z);
      p.source.push_back(-(a * g_star_zz(z) - c1 * g - c2 * g * g));
    }
    p.bottom = {Boundary::dirichlet, g_star(0)};
    p.top = {Boundary::dirichlet, g_star(L)};
    return p;
  }
  double error(const Problem& p, const Solution& s) const {
    double e = 0;
    for (std::size_t i = 0; i < p.z.size(); ++i) e = std::max(e, std::abs(s.g[i] - g_star(p.z[i])) / g_star(p.z[i]));
    return e;
  }
};
}  // namespace

TEST(Pde, HomogeneousFlowIsTheLocalSolution) {
  Material m;
  auto p = uniform(50, 20 * kD, 0.5, 62.5);
  const double gl = g_local(m, 0.5, 62.5, kD);
  p.bottom = {Boundary::dirichlet, gl};
  p.top = {Boundary::dirichlet, gl};
  for (Method meth : {Method::newton, Method::transient}) {
    SolveOptions o;
    o.method = meth;
    const auto s = solve(p, m, o);
    for (double g : s.g) EXPECT_NEAR(g / gl, 1.0, 1e-12) << to_string(meth);
    for (double g : s.g_local) EXPECT_NEAR(g / gl, 1.0, 1e-12);
  }
}

TEST(Pde, ManufacturedSolutionConvergesAtSecondOrder) {
  Manufactured ms;
  double prev = 0;
  for (std::size_t n : {21, 41, 81, 161, 321}) {
    const auto p = ms.problem(n);
    const auto s = solve(p, ms.m, SolveOptions{});
    const double e = ms.error(p, s);
    if (prev > 0) {
      const double order = std::log2(prev / e);
      EXPECT_GT(order, 1.9) << "n " << n << " error " << e;
      EXPECT_LT(order, 2.1) << "n " << n << " error " << e;
    }
    prev = e;
  }
  EXPECT_LT(prev, 1e-4);
}

TEST(Pde, TransientReachesTheNewtonSolution) {
  Manufactured ms;
  const auto p = ms.problem(201);
  SolveOptions o;
  const auto a = solve(p, ms.m, o);
  o.method = Method::transient;
  const auto b = solve(p, ms.m, o);
  // a scaled residual of 1e-10 leaves g within ~1e-8 of the discrete solution
  for (std::size_t i = 0; i < p.z.size(); ++i) EXPECT_NEAR(b.g[i] / a.g[i], 1.0, 1e-8) << i;
  o.dt_growth = 1;  // the plain route: a fixed time step
  const auto c = solve(p, ms.m, o);
  for (std::size_t i = 0; i < p.z.size(); ++i) EXPECT_NEAR(c.g[i] / a.g[i], 1.0, 1e-8) << i;
  EXPECT_GT(c.iterations, 10 * a.iterations);
}

TEST(Pde, FlatStartAndLocalStartAgree) {
  Manufactured ms;
  const auto p = ms.problem(101);
  SolveOptions o;
  const auto a = solve(p, ms.m, o);
  o.flat_start = true;
  const auto b = solve(p, ms.m, o);
  for (std::size_t i = 0; i < p.z.size(); ++i) EXPECT_NEAR(b.g[i] / a.g[i], 1.0, 1e-9);
}

TEST(Pde, MuWithin1e9OfMu2StaysFinite) {
  Material m;
  auto p = uniform(101, 20 * kD, 0.6, 62.5);
  for (std::size_t i = 40; i < 60; ++i) p.mu[i] = 0.6 + (m.mu_2 - 1e-9 - 0.6) * std::sin((i - 40) * std::numbers::pi / 20);
  p.mu[50] = m.mu_2 - 1e-9;
  p.bottom = {Boundary::dirichlet, g_local(m, 0.6, 62.5, kD)};
  p.top = p.bottom;
  solve_both(p, m, [](const Solution& s, Method) {
    EXPECT_GT(s.g[50], 1e6 * s.g[0]);  // the fluidity follows the blow-up of the local solution
  });
}

TEST(Pde, MuAboveMu2IsAnErrorNamingTheNode) {
  Material m;
  auto p = uniform(20, 10 * kD, 0.5, 62.5);
  p.mu[7] = m.mu_2;
  p.label.assign(20, "");
  p.label[7] = "profile.tsv:12: layer 9";
  p.bottom = {Boundary::dirichlet, 1};
  p.top = p.bottom;
  try {
    solve(p, m, SolveOptions{});
    FAIL() << "mu >= mu_2 accepted";
  } catch (const ngf::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("profile.tsv:12: layer 9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no steady local solution"), std::string::npos) << e.what();
  }
  EXPECT_THROW(local_solution(p, m), ngf::core::InputError);
}

TEST(Pde, DeepCreepingZoneMatchesTheLinearisedSolution) {
  // mu << mu_s over 40 d with g(0) small enough for the g^2 term to vanish: g = g0 cosh((L - z)/xi)/cosh(L/xi)
  Material m;
  const double mu = 0.1, P = 62.5, L = 40 * kD;
  auto p = uniform(4001, L, mu, P);
  const double xi = m.A * kD * std::sqrt((m.mu_2 - mu) / ((m.mu_2 - m.mu_s) * (m.mu_s - mu)));
  const double c2 = m.b * mu * std::sqrt(m.rho_s * kD * kD / P), c1 = (m.mu_2 - m.mu_s) * (m.mu_s - mu) / (m.mu_2 - mu);
  const double g0 = 1e-9 * c1 / c2;
  p.bottom = {Boundary::dirichlet, g0};
  p.top = {Boundary::neumann, 0};
  for (Method meth : {Method::newton, Method::transient}) {
    SolveOptions o;
    o.method = meth;
    const auto s = solve(p, m, o);
    EXPECT_LT(s.g.back() / g0, 1e-10) << "decays by 10 orders or more";
    for (std::size_t i = 0; i < p.z.size(); i += 100) {
      ASSERT_GT(s.g[i], 0);
      const double exact = g0 * std::cosh((L - p.z[i]) / xi) / std::cosh(L / xi);
      EXPECT_NEAR(std::log(s.g[i] / exact), 0.0, 1e-3) << to_string(meth) << " z/d " << p.z[i] / kD;
    }
  }
}

TEST(Pde, TinyPressureAtAFreeSurface) {
  Material m;
  auto p = uniform(201, 20 * kD, 0.45, 100);
  for (std::size_t i = 0; i < p.z.size(); ++i) p.P[i] = 100 * std::pow(1 - p.z[i] / p.z.back(), 2) + 1e-12;
  p.bottom = {Boundary::dirichlet, g_local(m, 0.45, 100, kD)};
  p.top = {Boundary::neumann, 0};
  solve_both(p, m, [](const Solution& s, Method) { EXPECT_LT(s.residual_norm, 1e-10); });
}

TEST(Pde, GridsFrom10To1e5Nodes) {
  Material m;
  for (std::size_t n : {10, 100, 1000, 10000, 100000}) {
    auto p = uniform(n, 30 * kD, 0, 62.5);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = p.z[i] / p.z.back();
      p.mu[i] = 0.55 * std::abs(2 * x - 1);  // a chute: flowing at the walls, creeping in the middle
      p.P[i] = 300 + 100 * x;
    }
    p.bottom = {Boundary::dirichlet, g_local(m, p.mu.front(), p.P.front(), kD)};
    p.top = {Boundary::dirichlet, g_local(m, p.mu.back(), p.P.back(), kD)};
    const auto s = solve(p, m, SolveOptions{});
    EXPECT_LT(s.residual_norm, 1e-10) << n;
    for (double g : s.g) ASSERT_GT(g, 0) << n;
  }
}

TEST(Pde, LocalLimitAZero) {
  Material m;
  m.A = 0;
  auto p = uniform(30, 10 * kD, 0.3, 62.5);
  for (std::size_t i = 0; i < 30; ++i) p.mu[i] = 0.3 + 0.01 * i;  // below and above mu_s
  p.bottom = {Boundary::dirichlet, 1e-3};
  p.top = {Boundary::dirichlet, g_local(m, p.mu.back(), 62.5, kD)};
  const auto s = solve(p, m, SolveOptions{});
  for (std::size_t i = 1; i + 1 < 30; ++i) {
    const double gl = p.mu[i] > m.mu_s ? g_local(m, p.mu[i], 62.5, kD) : 0.0;
    EXPECT_NEAR(s.g[i], gl, 1e-12 * (1 + gl));
  }
}

TEST(Pde, BadBoundaryValues) {
  Material m;
  auto p = uniform(10, 10 * kD, 0.5, 62.5);
  p.bottom = {Boundary::dirichlet, 0};
  p.top = {Boundary::dirichlet, 1};
  EXPECT_THROW(solve(p, m, SolveOptions{}), ngf::core::InputError);
  p.bottom.g = 1;
  p.P[3] = 0;
  EXPECT_THROW(solve(p, m, SolveOptions{}), ngf::core::InputError);
}

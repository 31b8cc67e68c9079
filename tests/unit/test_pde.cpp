// The steady NGF PDE solver: exact and manufactured solutions, second-order convergence, the two
// methods against each other, and the hard cases that must stay numerically stable.
#include <gtest/gtest.h>
#include <gsl/gsl_sf_bessel.h>

#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "pde/stopping.hpp"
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

// P falls to 1e-12 Pa at the top (a free surface): the g^2 term's coefficient grows as P^-1/2 by six
// orders there, and the Neumann condition at the top meets a local solution (sqrt P) that goes to zero:
// a boundary layer one node thick on every grid. Known answers: the two methods agree; g falls to the
// surface; below 0.9 of the height the grids converge to the same answer (measured against 1601 nodes:
// max |ln| 2.05e-3, 1.58e-3, 7.9e-4 for 201, 401, 801 nodes). The top node itself converges slowly
// (|ln| 1.03, 0.69, 0.34): the boundary layer is not resolved, which is why the comparisons end their
// PDE interval at the edge of the accepted span with Dirichlet values, never at a free surface.
Problem tiny_pressure(std::size_t n, const Material& m) {
  auto p = uniform(n, 20 * kD, 0.45, 100);
  for (std::size_t i = 0; i < p.z.size(); ++i) p.P[i] = 100 * std::pow(1 - p.z[i] / p.z.back(), 2) + 1e-12;
  p.bottom = {Boundary::dirichlet, g_local(m, 0.45, 100, kD)};
  p.top = {Boundary::neumann, 0};
  return p;
}
TEST(Pde, TinyPressureAtAFreeSurface) {
  Material m;
  const auto p = tiny_pressure(201, m);
  std::vector<double> newton;
  solve_both(p, m, [&](const Solution& s, Method meth) {
    if (meth == Method::newton)
      newton = s.g;
    else
      for (std::size_t i = 0; i < s.g.size(); ++i) EXPECT_NEAR(std::log(s.g[i] / newton[i]), 0, 1e-6) << i;
  });
  for (std::size_t i = 100; i + 1 < newton.size(); ++i) EXPECT_LT(newton[i + 1], newton[i]) << "node " << i;
  EXPECT_LT(newton.back() / newton.front(), 1e-3);
  // refinement: the 201-node grid's nodes are every 2nd, 4th, 8th node of the finer ones
  std::vector<std::vector<double>> g;
  for (std::size_t n : {201, 401, 801, 1601}) g.push_back(solve(tiny_pressure(n, m), m, SolveOptions{}).g);
  auto diff = [&](std::size_t k, std::size_t last) {  // max |ln| between grid k and the finest, coarse nodes 0..last
    double e = 0;
    for (std::size_t i = 0; i <= last; ++i) e = std::max(e, std::abs(std::log(g[k][i << k] / g[3][i << 3])));
    return e;
  };
  const double e0 = diff(0, 180), e1 = diff(1, 180), e2 = diff(2, 180);
  EXPECT_LT(e0, 2.5e-3);
  EXPECT_LT(e1, 0.85 * e0);
  EXPECT_LT(e2, 0.6 * e1);
}

TEST(Pde, GridsFrom10To1e5Nodes) {
  Material m;
  std::vector<double> ln_quarter;
  for (std::size_t n : {11, 101, 1001, 10001, 100001}) {  // n - 1 divisible by 4: a node at L/4
    auto p = uniform(n, 30 * kD, 0, 62.5);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = p.z[i] / p.z.back();
      p.mu[i] = 0.55 * std::abs(2 * x - 1);  // a chute: flowing at the walls, creeping in the middle
      p.P[i] = 300 + 100 * x;
    }
    p.bottom = {Boundary::dirichlet, g_local(m, p.mu.front(), p.P.front(), kD)};
    p.top = {Boundary::dirichlet, g_local(m, p.mu.back(), p.P.back(), kD)};
    const auto s = solve(p, m, SolveOptions{});
    for (double g : s.g) ASSERT_GT(g, 0) << n;
    ln_quarter.push_back(std::log(s.g[(n - 1) / 4]));  // a quarter of the height: the flowing layer's creeping side
  }
  // second order: from 101 to 1001 to 10001 nodes, ln g(L/4) changes 100 times less each time
  // (measured 1.283e-4, then 1.29e-6); at 100001 nodes rounding takes over (eps N^2 ~ 2e-6: measured
  // 9.5e-7 off the 10001-node value, where second order would give 1.3e-8)
  const double d1 = std::abs(ln_quarter[2] - ln_quarter[1]), d2 = std::abs(ln_quarter[3] - ln_quarter[2]);
  EXPECT_GT(d1 / d2, 70);
  EXPECT_LT(d1 / d2, 130);
  EXPECT_LT(std::abs(ln_quarter[4] - ln_quarter[3]), 2e-6);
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

// The near-local limit (issue 29): a linear problem with a known boundary-layer solution. mu = 0 makes
// the g^2 term vanish (c2 = b mu ... = 0) and c1 = delta_mu mu_s/mu_2 > 0, so between two Dirichlet ends g0
// the discrete equation a (g_l - 2 g + g_r)/h^2 = c1 g has the exact solution
// g_i = g0 cosh((i - N/2) theta)/cosh(N theta/2), cosh theta = 1 + h^2/(2 xi^2), xi = sqrt(a/c1) = A d
// sqrt(mu_2/(delta_mu mu_s)), for any A: theta -> h/xi where the grid resolves xi (the continuum's
// cosh(z/xi)), theta -> 2 ln(h/xi) where it does not. Newton on ln g must find it for every A down to
// 1e-6, where g falls by thousands of e-folds (far below the smallest double), and say whether the grid
// resolves the layers.
TEST(Pde, BoundaryLayerOfTheLinearProblemForEveryA) {
  const std::size_t n = 41;
  const double L = 20 * kD, h = L / (n - 1), g0 = 100;
  for (double A : {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 0.1, 0.44, 5.0, 50.0}) {
    Material m;
    m.A = A;
    auto p = uniform(n, L, 0.0, 62.5);
    p.bottom = p.top = {Boundary::dirichlet, g0};
    const double xi = A * kD * std::sqrt(m.mu_2 / ((m.mu_2 - m.mu_s) * m.mu_s));
    const double theta = 2 * std::asinh(h / (2 * xi));  // acosh(1 + h^2/(2 xi^2))
    const auto s = solve(p, m, SolveOptions{});
    EXPECT_LE(s.iterations, 20) << "A " << A;
    const double half = (n - 1) / 2.0;
    for (std::size_t i = 0; i < n; ++i) {
      // ln of the exact discrete solution, without overflow: ln cosh(x) = |x| + ln((1 + e^-2|x|)/2)
      auto lncosh = [](double x) { x = std::abs(x); return x + std::log1p(std::exp(-2 * x)) - std::log(2.0); };
      const double exact = std::log(g0) + lncosh((i - half) * theta) - lncosh(half * theta);
      EXPECT_NEAR(s.log_g[i], exact, 1e-9 * (1 + std::abs(exact))) << "A " << A << " node " << i;
    }
    EXPECT_NEAR(s.resolution.width, xi, 1e-12 * xi);
    EXPECT_EQ(s.resolution.resolved(), xi >= h && s.resolution.ln_g_error <= 0.05) << "A " << A;
    // the bound on the grid's error in ln g holds against the continuum's cosh((z - L/2)/xi)/cosh(L/(2 xi))
    auto lncosh = [](double x) { x = std::abs(x); return x + std::log1p(std::exp(-2 * x)) - std::log(2.0); };
    for (std::size_t i = 0; i < n; ++i) {
      const double continuum = std::log(g0) + lncosh((p.z[i] - L / 2) / xi) - lncosh(L / (2 * xi));
      EXPECT_LE(std::abs(s.log_g[i] - continuum), s.resolution.ln_g_error * (1 + 1e-9) + 1e-9) << "A " << A << " node " << i;
    }
    if (A <= 1e-4) EXPECT_LT(s.log_g[n / 2], -300) << "g at the centre falls by hundreds of e-folds";
  }
}

// The transient route works on g: where g underflows it refuses, naming Newton, instead of "losing
// positivity".
TEST(Pde, TransientRefusesWhatItCannotRepresent) {
  Material m;
  m.A = 1e-5;  // 17.5 e-folds per node over 100 nodes to the centre: ln g ~ -1750
  auto p = uniform(201, 20 * kD, 0.0, 62.5);
  p.bottom = p.top = {Boundary::dirichlet, 100};
  SolveOptions o;
  o.method = Method::transient;
  try {
    solve(p, m, o);
    FAIL() << "expected a refusal";
  } catch (const ngf::core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("which time stepping on g cannot represent"), std::string::npos) << e.what();
    EXPECT_EQ(e.remedy(), ngf::core::Remedy::newton_solver);
  }
}

// The linear mu(I)'s limit (mu_2 infinite at fixed b, issue 29): c1 = mu_s - mu, and the homogeneous
// solution is the linear law's, g = sqrt(P/(rho_s d^2)) (mu - mu_s)/(b mu).
TEST(Pde, LinearMuOfILimit) {
  Material m;
  m.mu_2 = INFINITY;
  m.b = 0.5;
  const double mu = 0.45, P = 62.5;
  auto p = uniform(21, 10 * kD, mu, P);
  const double g = std::sqrt(P / (m.rho_s * kD * kD)) * (mu - m.mu_s) / (m.b * mu);
  p.bottom = p.top = {Boundary::dirichlet, g};
  const auto s = solve(p, m, SolveOptions{});
  for (double x : s.g) EXPECT_NEAR(x / g, 1.0, 1e-10);
  for (double x : local_solution(p, m)) EXPECT_NEAR(x / g, 1.0, 1e-12);
}

// The stopping criterion on an incline (issue 32): the linearised NGF problem on [0, H] with g = 0 at
// the base has the slowest mode sin(k z), k H = pi/2 with g' = 0 at the surface and pi with g = 0 there,
// growth rate c(mu) - A^2 d^2 k^2: zero at H_stop, negative below, positive above; the discretised
// problem reaches it as the square of the spacing.
TEST(Stopping, TheSlowestModeMatchesTheStoppingHeight) {
  using ngf::pde::SurfaceCondition;
  const ngf::rheology::MuI mu = ngf::rheology::paper_mu_i;
  const double A = 0.44, d = 1e-3, tan_theta = std::tan(24 * M_PI / 180);
  const double c = ngf::pde::stopping_rate(mu, tan_theta);
  EXPECT_NEAR(c, mu.delta_mu * (tan_theta - mu.mu_s) / (mu.mu_2() - tan_theta), 1e-15);
  for (auto [surface, kH] : {std::pair{SurfaceCondition::zero_flux, M_PI / 2}, std::pair{SurfaceCondition::zero_fluidity, M_PI}}) {
    const double H = ngf::pde::stopping_height(mu, A, d, tan_theta, surface);
    EXPECT_NEAR(H, kH * A * d / std::sqrt(c), 1e-15) << to_string(surface);
    double previous = INFINITY;
    for (int n : {20, 40, 80}) {
      const double at = ngf::pde::slowest_growth_rate(mu, A, d, tan_theta, H, n, surface);
      if (std::isfinite(previous)) EXPECT_NEAR(std::abs(at) / previous, 0.25, 0.01) << n;  // second order
      previous = std::abs(at);
      // the leading error of second differences: the eigenvalue A^2 d^2 k^2 off by (k h)^2/12 of itself
      EXPECT_NEAR(std::abs(at) / c, std::pow(kH / n, 2) / 12, 0.02 * std::pow(kH / n, 2) / 12) << n;
      EXPECT_LT(ngf::pde::slowest_growth_rate(mu, A, d, tan_theta, 0.9 * H, n, surface), 0) << "thinner layers stop";
      EXPECT_GT(ngf::pde::slowest_growth_rate(mu, A, d, tan_theta, 1.1 * H, n, surface), 0) << "thicker ones flow";
    }
    // the inverse, the limits, and the local model's baseline
    EXPECT_NEAR(ngf::pde::stopping_friction(mu, A, d, H, surface), tan_theta, 1e-12);
    EXPECT_NEAR(ngf::pde::stopping_friction(mu, A, d, 1e6 * d, surface), mu.mu_s, 1e-9);
    EXPECT_DOUBLE_EQ(ngf::pde::stopping_friction(mu, 0, d, 10 * d, surface), mu.mu_s);
    EXPECT_TRUE(std::isinf(ngf::pde::stopping_height(mu, A, d, mu.mu_s, surface)));
    EXPECT_EQ(ngf::pde::stopping_height(mu, A, d, mu.mu_2(), surface), 0);
    const auto lin = ngf::rheology::MuI::linear_law(0.38, 1.0);
    EXPECT_NEAR(ngf::pde::stopping_friction(lin, A, d, ngf::pde::stopping_height(lin, A, d, 0.45, surface), surface), 0.45, 1e-12);
    EXPECT_THROW(ngf::pde::stopping_friction(mu, A, d, 0, surface), ngf::core::InputError);
  }
}

// A vanishing base (g = 0 there: the rough base of an incline) and a zero-flux top: a manufactured
// g* = G sin(pi z/(2L)) + G z/L (1 - z/(2L)), with g*(0) = 0 and g*'(L) = 0, on an incline's uniform mu
// above mu_s and a pressure falling towards the top: second order in max |g - g*| / max g*, both methods;
// the base's g is 0 exactly and its ln g -inf.
TEST(Pde, VanishingBaseAndZeroFluxTopConvergeAtSecondOrder) {
  Material m;
  const double L = 20 * kD, G = 300, mu = 0.45;
  const double k = std::numbers::pi / (2 * L);
  auto g_star = [&](double z) { return G * std::sin(k * z) + G * z / L * (1 - z / (2 * L)); };
  auto g_star_zz = [&](double z) { return -G * k * k * std::sin(k * z) - G / (L * L); };
  auto problem = [&](std::size_t n) {
    Problem p;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = L * i / (n - 1), P = 40 * (1.05 - z / L);
      p.z.push_back(z);
      p.mu.push_back(mu);
      p.P.push_back(P);
      p.d.push_back(kD);
      const double a = m.A * m.A * kD * kD;
      const double c1 = (m.mu_2 - m.mu_s) * (m.mu_s - mu) / (m.mu_2 - mu);
      const double c2 = m.b * mu * std::sqrt(m.rho_s * kD * kD / P);
      const double g = g_star(z);
      p.source.push_back(-(a * g_star_zz(z) - c1 * g - c2 * g * g));
    }
    p.bottom = {Boundary::vanishing, 0};
    p.top = {Boundary::neumann, 0};
    return p;
  };
  for (Method meth : {Method::newton, Method::transient}) {
    double prev = 0;
    for (std::size_t n : {21, 41, 81, 161}) {
      const auto p = problem(n);
      SolveOptions o;
      o.method = meth;
      const auto s = solve(p, m, o);
      EXPECT_EQ(s.g.front(), 0.0);
      EXPECT_TRUE(std::isinf(s.log_g.front()) && s.log_g.front() < 0);
      double e = 0;
      for (std::size_t i = 1; i < n; ++i) {
        EXPECT_GT(s.g[i], 0) << i;
        e = std::max(e, std::abs(s.g[i] - g_star(p.z[i])) / (1.5 * G));
      }
      if (prev > 0) {
        const double order = std::log2(prev / e);
        EXPECT_GT(order, 1.9) << to_string(meth) << " n " << n << " error " << e;
        EXPECT_LT(order, 2.1) << to_string(meth) << " n " << n << " error " << e;
      }
      prev = e;
    }
    EXPECT_LT(prev, 1e-4) << to_string(meth);
  }
}

// The steady incline and the stopping height are one problem seen twice: with g = 0 at the base, g' = 0
// at the surface and mu = tan(theta) throughout, a layer thicker than pde::stopping_height has a flowing
// steady state whose fluidity vanishes as H falls to H_stop (the flowing branch bifurcates from g = 0
// there), and a thinner one has none (the solver says it found no flowing state).
TEST(Pde, SteadyInclineFlowsOnlyAboveTheStoppingHeight) {
  const ngf::rheology::MuI law = ngf::rheology::paper_mu_i;
  Material m;
  m.mu_s = law.mu_s;
  m.mu_2 = law.mu_2();
  m.b = law.b();
  m.A = 0.44;
  const double d = kD, mu = std::tan(23 * std::numbers::pi / 180), rho_g = 0.6 * 2500 * 9.81 * std::cos(23 * std::numbers::pi / 180);
  const double h_stop = stopping_height(law, m.A, d, mu, SurfaceCondition::zero_flux);
  auto incline = [&](double H, std::size_t n) {
    Problem p;
    for (std::size_t i = 0; i < n; ++i) {
      const double z = H * i / (n - 1);
      p.z.push_back(z);
      p.mu.push_back(mu);
      p.P.push_back(rho_g * (H + d - z));  // the surface layer's overburden: P > 0 at the top node
      p.d.push_back(d);
    }
    p.bottom = {Boundary::vanishing, 0};
    p.top = {Boundary::neumann, 0};
    return p;
  };
  auto g_max = [&](double H) {
    const auto s = solve(incline(H, 401), m, SolveOptions{});
    double x = 0;
    for (double g : s.g) x = std::max(x, g);
    return x;
  };
  const double near = g_max(1.02 * h_stop), far = g_max(1.5 * h_stop);
  EXPECT_GT(near, 0);
  EXPECT_LT(near / far, 0.1) << "g_max at 1.02 H_stop " << near << ", at 1.5 H_stop " << far;
  EXPECT_GT(g_max(1.04 * h_stop), 1.5 * near) << "the branch grows with H - H_stop";
  try {
    solve(incline(0.95 * h_stop, 401), m, SolveOptions{});
    ADD_FAILURE() << "a layer below H_stop has no flowing steady state";
  } catch (const ngf::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no flowing steady state"), std::string::npos) << e.what();
  }
  // just above and below H_stop, on a fine grid, the check and the solver agree
  EXPECT_GT(g_max(1.002 * h_stop), 0);
  EXPECT_THROW(solve(incline(0.998 * h_stop, 401), m, SolveOptions{}), ngf::core::InputError);
}

// The radial equation (annular shear, issue 45): 0 = a (g'' + g'/r) - c1 g - c2 g^2 (+ s), r in [Ri, Ro].
namespace {
// Constant mu below mu_s (a creeping annulus): the linear part a (g'' + g'/r) = c1 g has the solutions
// I0(r/xi) and K0(r/xi), xi = sqrt(a/c1). A source q = c2 g*^2 cancels the quadratic term, so the
// problem is the linear one and its solution is the Bessel combination through the two wall values.
struct BesselAnnulus {
  Material m;
  double Ri = 10 * kD, Ro = 40 * kD, mu = 0.3, P = 62.5;
  double a() const { return m.A * m.A * kD * kD; }
  double c1() const { return (m.mu_2 - m.mu_s) * (m.mu_s - mu) / (m.mu_2 - mu); }
  double c2() const { return m.b * mu * std::sqrt(m.rho_s * kD * kD / P); }
  double xi() const { return std::sqrt(a() / c1()); }
  double gi = 5.0, go = 1e-3;  // 1/s at the inner and the outer wall
  double C1 = 0, C2 = 0;
  BesselAnnulus() {
    // gi = C1 I0(Ri/xi) + C2 K0(Ri/xi), go = C1 I0(Ro/xi) + C2 K0(Ro/xi)
    const double i1 = gsl_sf_bessel_I0(Ri / xi()), k1 = gsl_sf_bessel_K0(Ri / xi());
    const double i2 = gsl_sf_bessel_I0(Ro / xi()), k2 = gsl_sf_bessel_K0(Ro / xi());
    const double det = i1 * k2 - i2 * k1;
    C1 = (gi * k2 - go * k1) / det;
    C2 = (i1 * go - i2 * gi) / det;
  }
  double g(double r) const { return C1 * gsl_sf_bessel_I0(r / xi()) + C2 * gsl_sf_bessel_K0(r / xi()); }
  Problem problem(std::size_t n) const {
    Problem p;
    p.coordinate = Coordinate::radial;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = Ri + (Ro - Ri) * i / (n - 1);
      p.z.push_back(r);
      p.mu.push_back(mu);
      p.P.push_back(P);
      p.d.push_back(kD);
      p.source.push_back(c2() * g(r) * g(r));
    }
    p.bottom = {Boundary::dirichlet, gi};
    p.top = {Boundary::dirichlet, go};
    return p;
  }
};
}  // namespace

TEST(PdeRadial, TheLinearCreepingAnnulusIsItsBesselSolution) {
  BesselAnnulus b;
  // the nonlocal length against the gap: a few grains, so the annulus creeps over many decades
  ASSERT_GT(b.xi(), 0.3 * kD);
  ASSERT_LT(b.xi(), 3 * kD);
  double prev = 0;
  for (std::size_t n : {61, 121, 241, 481}) {
    const auto p = b.problem(n);
    const auto s = solve(p, b.m, SolveOptions{});
    double e = 0;
    for (std::size_t i = 0; i < n; ++i) e = std::max(e, std::abs(s.log_g[i] - std::log(b.g(p.z[i]))));
    if (prev > 0) {
      EXPECT_GT(std::log2(prev / e), 1.9) << n << " nodes: max |ln g error| " << e;
      EXPECT_LT(std::log2(prev / e), 2.1) << n;
    }
    prev = e;
  }
  EXPECT_LT(prev, 1e-3);
  // the planar equation on the same nodes (no g'/r) is another solution: the radial term is there
  auto p = b.problem(241);
  p.coordinate = Coordinate::planar;
  const auto planar = solve(p, b.m, SolveOptions{});
  const std::size_t mid = 120;
  EXPECT_GT(std::abs(planar.log_g[mid] - std::log(b.g(p.z[mid]))), 0.05);
}

// A manufactured radial problem with mu crossing mu_s (flowing near the inner wall, creeping outside):
// second order in ln g, and a zero-flux outer wall (g' = 0 there) as well as a Dirichlet one.
TEST(PdeRadial, ManufacturedSolutionConvergesAtSecondOrder) {
  Material m;
  const double Ri = 10 * kD, Ro = 35 * kD, k = std::numbers::pi / (Ro - Ri);
  // g* = 200 (1.5 + cos(k (r - Ri))): g*' = 0 at Ro
  auto gs = [&](double r) { return 200.0 * (1.5 + std::cos(k * (r - Ri))); };
  auto gs_r = [&](double r) { return -200.0 * k * std::sin(k * (r - Ri)); };
  auto gs_rr = [&](double r) { return -200.0 * k * k * std::cos(k * (r - Ri)); };
  auto mu = [&](double r) { return 0.55 * Ri * Ri / (r * r); };  // tau ~ 1/r^2: mu_s crossed inside the gap
  for (Boundary::Kind outer : {Boundary::dirichlet, Boundary::neumann}) {
    double prev = 0;
    for (std::size_t n : {41, 81, 161, 321}) {
      Problem p;
      p.coordinate = Coordinate::radial;
      for (std::size_t i = 0; i < n; ++i) {
        const double r = Ri + (Ro - Ri) * i / (n - 1);
        const double P = 62.5;
        p.z.push_back(r);
        p.mu.push_back(mu(r));
        p.P.push_back(P);
        p.d.push_back(kD);
        const double a = m.A * m.A * kD * kD;
        const double c1 = (m.mu_2 - m.mu_s) * (m.mu_s - mu(r)) / (m.mu_2 - mu(r));
        const double c2 = m.b * mu(r) * std::sqrt(m.rho_s * kD * kD / P);
        p.source.push_back(-(a * (gs_rr(r) + gs_r(r) / r) - c1 * gs(r) - c2 * gs(r) * gs(r)));
      }
      p.bottom = {Boundary::dirichlet, gs(Ri)};
      p.top = {outer, gs(Ro)};
      const auto s = solve(p, m, SolveOptions{});
      double e = 0;
      for (std::size_t i = 0; i < n; ++i) e = std::max(e, std::abs(s.g[i] - gs(p.z[i])) / gs(p.z[i]));
      if (prev > 0) {
        EXPECT_GT(std::log2(prev / e), 1.8) << n << " nodes, outer " << outer << ": error " << e;
        EXPECT_LT(std::log2(prev / e), 2.2) << n << " nodes, outer " << outer;
      }
      prev = e;
    }
    EXPECT_LT(prev, 1e-4) << "outer " << outer;
  }
}

TEST(PdeRadial, TheAxisIsNotANode) {
  auto p = uniform(11, 10 * kD, 0.3, 62.5);
  p.coordinate = Coordinate::radial;
  p.bottom = {Boundary::dirichlet, 1};
  p.top = {Boundary::dirichlet, 1};
  EXPECT_THROW(solve(p, Material{}, SolveOptions{}), ngf::core::InputError);
}

#include "pde/annulus.hpp"

// The annulus' kinematics: a Newtonian-like g mu = c / r^2 (the torque balance's tau ~ 1/r^2 at a constant
// viscosity) gives omega(r) = c/2 (1/r^2 - 1/Ro^2) exactly; the trapezoid rule meets it at second order.
TEST(PdeRadial, AngularVelocityFromTheFluidity) {
  const double Ri = 0.008, Ro = 0.032, c = 3e-4;
  double prev = 0;
  for (std::size_t n : {11, 21, 41, 81}) {
    std::vector<double> r, g, mu;
    for (std::size_t i = 0; i < n; ++i) {
      r.push_back(Ri + (Ro - Ri) * i / (n - 1));
      mu.push_back(0.5);
      g.push_back(c / (r.back() * r.back()) / 0.5);
    }
    const auto w = ngf::pde::angular_velocity(r, g, mu);
    EXPECT_EQ(w.back(), 0.0);  // the fixed outer wall
    double e = 0;
    for (std::size_t i = 0; i < n; ++i) e = std::max(e, std::abs(w[i] - c / 2 * (1 / (r[i] * r[i]) - 1 / (Ro * Ro))));
    if (prev > 0) EXPECT_NEAR(std::log2(prev / e), 2.0, 0.15) << n;
    prev = e;
  }
  // the torque through a shell and back
  EXPECT_NEAR(ngf::pde::shear_stress_from_torque(ngf::pde::torque_per_length(0.01, 42.0), 0.01), 42.0, 1e-12);
  EXPECT_NEAR(ngf::pde::torque_per_length(0.02, 10.0) / ngf::pde::torque_per_length(0.01, 40.0), 1.0, 1e-12);  // tau ~ 1/r^2
  EXPECT_THROW(ngf::pde::angular_velocity({0.02, 0.01}, {1, 1}, {1, 1}), ngf::core::InputError);
}

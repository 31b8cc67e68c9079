#include "pde/stopping.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace ngf::pde {

const char* to_string(SurfaceCondition c) { return c == SurfaceCondition::zero_flux ? "zero_flux" : "zero_fluidity"; }

namespace {
// the slowest mode's wave number times H: pi/2 (a quarter wave) or pi (a half wave)
double mode_kH(SurfaceCondition c) { return c == SurfaceCondition::zero_flux ? std::numbers::pi / 2 : std::numbers::pi; }
}  // namespace

double stopping_rate(const rheology::MuI& m, double mu) {
  if (m.linear()) return mu - m.mu_s;
  if (mu >= m.mu_2()) return INFINITY;
  return m.delta_mu * (mu - m.mu_s) / (m.mu_2() - mu);
}

double stopping_height(const rheology::MuI& m, double A, double d, double mu, SurfaceCondition surface) {
  const double c = stopping_rate(m, mu);
  if (!(c > 0)) return INFINITY;
  if (std::isinf(c)) return 0;
  return mode_kH(surface) * A * d / std::sqrt(c);
}

double stopping_friction(const rheology::MuI& m, double A, double d, double H, SurfaceCondition surface) {
  if (!(H > 0)) throw core::InputError("stopping friction: the layer thickness must be positive");
  const double K = std::pow(mode_kH(surface) * A * d / H, 2);  // the c(mu) at which H is H_stop
  if (m.linear()) return m.mu_s + K;
  return (K * m.mu_2() + m.delta_mu * m.mu_s) / (K + m.delta_mu);  // c(mu) = K solved for mu
}

double slowest_growth_rate(const rheology::MuI& m, double A, double d, double mu, double H, int n,
                           SurfaceCondition surface) {
  if (n < 2) throw core::InputError("slowest growth rate: at least 2 intervals");
  const double h = H / n, a = A * A * d * d / (h * h), c = stopping_rate(m, mu);
  if (surface == SurfaceCondition::zero_fluidity) {  // unknowns g_1 .. g_(n-1), g_0 = g_n = 0: symmetric
    Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n - 1, n - 1);
    for (int i = 0; i + 1 < n; ++i) {
      L(i, i) = -2 * a + c;
      if (i > 0) L(i, i - 1) = L(i - 1, i) = a;
    }
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(L, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
  }
  // unknowns g_1 .. g_n (g_0 = 0); the last row has the mirror node g_{n+1} = g_{n-1}. The operator is
  // symmetric in the inner product with weight 1/2 on the last node: scaled so, the matrix is symmetric.
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    L(i, i) = -2 * a + c;
    if (i > 0) L(i, i - 1) = a;
    if (i + 1 < n) L(i, i + 1) = a;
  }
  L(n - 1, n - 2) = 2 * a;
  const double s = std::sqrt(2.0);  // D^(1/2) L D^(-1/2), D = diag(1, ..., 1, 1/2)
  L(n - 1, n - 2) /= s;
  L(n - 2, n - 1) *= s;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(L, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff();
}

double stopping_angle_deg(const rheology::MuI& mu_law, double A, double H_d, SurfaceCondition surface) {
  return std::atan(stopping_friction(mu_law, A, 1, H_d, surface)) * 180 / std::numbers::pi;
}

}  // namespace ngf::pde

#pragma once
// The steady nonlocal granular fluidity equation (Zhang & Kamrin Eq. 2 with dg/dt = 0) across the
// layers of a flow:
//   0 = A^2 d^2 g'' - delta_mu (mu_s - mu)/(mu_2 - mu) g - b sqrt(rho_s d^2 / P) mu g^2,
// or across cylindrical shells, with the radial Laplacian g'' + g'/r in place of g'' (Coordinate::radial),
// with mu(z), P(z), d(z) given at the nodes. Second-order finite differences on the nodes (uniform or
// not). Newton's method works on u = ln g, so g > 0 by construction and creeping zones where g falls
// by many orders of magnitude stay resolved; the discrete equations are those of g (divided by g_i),
// so Newton and the time-stepping route converge to the same discrete solution.
#include <string>
#include <vector>

#include "core/error.hpp"

namespace ngf::pde {

struct Material {
  double mu_s = 0.3704, mu_2 = 0.95, b = 1.041, A = 0.44, rho_s = 2500;
};

// An end of the interval: g given there (dirichlet), g' = 0 (neumann: no fluidity flux, a free surface
// or a symmetry plane), or g = 0 there (vanishing: a rough base that does not flow, Kamrin & Henann's
// condition on an incline; its node carries no unknown and its neighbour sees g = 0, so ln g is never
// taken of it: the solution's g is 0 and ln g is -inf at that node).
struct Boundary {
  enum Kind { dirichlet, neumann, vanishing } kind = dirichlet;
  double g = 0;  // 1/s, for dirichlet
};

// The coordinate across the flow: a planar layer's height z, or the radius r of a cylindrical shell
// (annular shear, about the axis), where the Laplacian is (1/r) d/dr (r dg/dr) = g'' + g'/r.
enum class Coordinate { planar, radial };

struct Problem {
  std::vector<double> z, mu, P, d;  // nodes, increasing z (radial: r > 0); SI units
  Coordinate coordinate = Coordinate::planar;
  Boundary bottom, top;
  std::vector<std::string> label;   // optional, per node, for messages (e.g. "layer 12 (z = 6.25 d)")
  std::vector<double> source;       // tests only: + s(z) on the right-hand side (manufactured solutions)
};

enum class Method { newton, transient };
const char* to_string(Method m);

struct SolveOptions {
  Method method = Method::newton;
  double tolerance = 1e-10;  // max scaled residual |F_i| / (|c1_i| + c2_i g_i + 2 a_i / h^2)
  int max_iterations = 200;  // Newton; the transient route allows 10^6 steps
  bool flat_start = false;   // start from a constant g instead of the local solution
  double dt_growth = 1.3;    // transient: factor per converging step; 1 = fixed time step (the plain route)
};

// Whether the grid resolves the nonlocal boundary layers: their width at node i is the nonlocal length
// xi_i = sqrt(a_i/|c1_i|) = A d sqrt((mu_2 - mu)/(delta_mu |mu_s - mu|)) (the decay length of the
// linearised equation about the local solution, on both sides of mu_s); the grid resolves them where
// xi_i >= the node spacing there. Where it does not (A -> 0), the discrete solution in a creeping zone
// decays by (h/xi)^2 per node, not e^(h/xi): ln g there depends on the grid, the flowing layers away
// from the layers' edges do not.
// The grid's error in ln g accumulates across a creeping zone: the discrete decay per node is
// theta = 2 asinh(h/(2 xi)) = h/xi - (h/xi)^3/24 + ..., the continuum's h/xi, so ln g's error there is at
// most the sum of (h/xi - theta) over the creeping nodes (an a-priori bound, checked against refined
// grids in ctest). The grid resolves the boundary layers when xi >= h at every node and that bound is
// at most 0.05 (5 % in g).
struct Resolution {
  bool applies = false;     // false for A = 0 (the local solution has no boundary layers, only jumps)
  double min_ratio = 0;     // min over nodes of xi_i / h_i
  double width = 0, spacing = 0;  // xi and h at that node, m
  std::size_t node = 0;
  double ln_g_error = 0;    // the bound above
  bool resolved() const { return !applies || (min_ratio >= 1 && ln_g_error <= 0.05); }
};

struct Solution {
  std::vector<double> g, log_g, g_local, residual;  // residual of the g equation at the nodes, 1/s
  int iterations = 0;
  double residual_norm = 0;  // final max scaled residual
  bool continuation = false;  // pseudo-transient continuation was needed
  std::string log;            // one line per phase, for the header
  Resolution resolution;
};

// The homogeneous mu(I) solution: sqrt(P/(rho_s d^2)) delta_mu (mu - mu_s)/(b mu (mu_2 - mu)) where
// mu > mu_s, else 0. Throws InputError at a node with mu >= mu_2 (no steady local solution there).
std::vector<double> local_solution(const Problem& p, const Material& m);

// Throws InputError (bad coefficients: mu >= mu_2, P <= 0, d <= 0, non-increasing z) or
// core::Error (no convergence; the message says what was tried).
Solution solve(const Problem& p, const Material& m, const SolveOptions& opt);

}  // namespace ngf::pde

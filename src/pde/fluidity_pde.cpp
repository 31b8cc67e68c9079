#include "pde/fluidity_pde.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace ngf::pde {

Method parse_method(const std::string& s) {
  if (s == "newton") return Method::newton;
  if (s == "transient") return Method::transient;
  throw core::UsageError("unknown method '" + s + "' (expected newton or transient)");
}
const char* to_string(Method m) { return m == Method::newton ? "newton" : "transient"; }

namespace {

std::string node_at(const Problem& p, std::size_t i) {
  if (i < p.label.size()) return p.label[i];
  char b[96];
  std::snprintf(b, sizeof b, "node %zu (z = %.6g m)", i, p.z[i]);
  return b;
}

// A tridiagonal matrix and its solve (Thomas algorithm; the Newton and time-step matrices are
// diagonally dominant, so no pivoting is needed).
struct Tridiagonal {
  Eigen::VectorXd lower, diag, upper;  // lower[i] = A(i, i-1), upper[i] = A(i, i+1)
  void resize(std::size_t n) {
    lower.setZero(n);
    diag.setZero(n);
    upper.setZero(n);
  }
  void add(std::size_t i, std::size_t j, double v) {
    if (j + 1 == i)
      lower[i] += v;
    else if (j == i + 1)
      upper[i] += v;
    else
      diag[i] += v;
  }
  // Solves A x = r in place of r; false if a pivot vanishes.
  bool solve(Eigen::VectorXd& r, Eigen::VectorXd& work) const {
    const Eigen::Index n = diag.size();
    work.resize(n);
    // one division per row on the sequential chain (its latency is the cost of the sweep)
    double inv = 1.0 / diag[0];
    if (!std::isfinite(inv)) return false;
    r[0] *= inv;
    for (Eigen::Index i = 1; i < n; ++i) {
      work[i] = upper[i - 1] * inv;
      inv = 1.0 / (diag[i] - lower[i] * work[i]);
      if (!std::isfinite(inv)) return false;
      r[i] = (r[i] - lower[i] * r[i - 1]) * inv;
    }
    for (Eigen::Index i = n - 2; i >= 0; --i) r[i] -= work[i + 1] * r[i + 1];
    return true;
  }
};

// Coefficients of g'' (a), g (c1) and g^2 (c2) at each node.
struct Coefficients {
  std::vector<double> a, c1, c2;
};

Coefficients coefficients(const Problem& p, const Material& m) {
  const std::size_t n = p.z.size();
  if (n < 3) throw core::InputError("the PDE needs at least 3 nodes (got " + std::to_string(n) + ")");
  if (p.mu.size() != n || p.P.size() != n || p.d.size() != n) throw core::InputError("coefficient arrays differ in length");
  if (!(m.mu_2 > m.mu_s) || !(m.b > 0) || !(m.A >= 0) || !(m.rho_s > 0))
    throw core::UsageError("material parameters need mu_2 > mu_s, b > 0, A >= 0, rho_s > 0");
  Coefficients c;
  c.a.resize(n);
  c.c1.resize(n);
  c.c2.resize(n);
  const double dmu = m.mu_2 - m.mu_s;
  for (std::size_t i = 0; i < n; ++i) {
    if (i && !(p.z[i] > p.z[i - 1])) throw core::InputError(node_at(p, i) + ": heights must increase");
    if (!std::isfinite(p.mu[i]) || p.mu[i] < 0) throw core::InputError(node_at(p, i) + ": mu is not a number >= 0");
    if (!(p.mu[i] < m.mu_2))
      throw core::InputError(node_at(p, i) + ": mu = " + std::to_string(p.mu[i]) + " >= mu_2 = " + std::to_string(m.mu_2) +
                             ": no steady local solution exists there (the flow accelerates)");
    if (!(p.P[i] > 0) || !std::isfinite(p.P[i]))
      throw core::InputError(node_at(p, i) + ": pressure " + std::to_string(p.P[i]) + " Pa must be > 0");
    if (!(p.d[i] > 0)) throw core::InputError(node_at(p, i) + ": grain diameter must be > 0");
    c.a[i] = m.A * m.A * p.d[i] * p.d[i];
    c.c1[i] = dmu * (m.mu_s - p.mu[i]) / (m.mu_2 - p.mu[i]);
    c.c2[i] = m.b * p.mu[i] * std::sqrt(m.rho_s * p.d[i] * p.d[i] / p.P[i]);
  }
  return c;
}

// Second derivative stencil at i on a possibly non-uniform grid: g'' ~ wm g[i-1] + w0 g[i] + wp g[i+1].
struct Stencil {
  double wm, w0, wp;
};
Stencil stencil(const std::vector<double>& z, std::size_t i, bool ghost_left, bool ghost_right) {
  // a Neumann end mirrors its neighbour (ghost node at the same spacing)
  const double hm = ghost_left ? z[i + 1] - z[i] : z[i] - z[i - 1];
  const double hp = ghost_right ? z[i] - z[i - 1] : z[i + 1] - z[i];
  const double s = hm + hp;
  return {2 / (hm * s), -2 / (hm * hp), 2 / (hp * s)};
}

// The discrete system in u = ln g: F_i = [a (wm g_{i-1} + w0 g_i + wp g_{i+1}) - c1 g_i - c2 g_i^2] / g_i.
class System {
 public:
  System(const Problem& p, const Coefficients& c) : p_(p), c_(c), n_(p.z.size()) {
    st_.reserve(n_);  // the stencils do not change between iterations
    for (std::size_t i = 0; i < n_; ++i) st_.push_back(fixed(i) ? Stencil{0, 0, 0} : st(i));
  }

  std::size_t size() const { return n_; }
  bool fixed(std::size_t i) const {
    return (i == 0 && p_.bottom.kind == Boundary::dirichlet) || (i + 1 == n_ && p_.top.kind == Boundary::dirichlet);
  }
  // neighbours of i, with a Neumann end's ghost = the mirrored neighbour
  std::size_t left(std::size_t i) const { return i == 0 ? 1 : i - 1; }
  std::size_t right(std::size_t i) const { return i + 1 == n_ ? n_ - 2 : i + 1; }
  Stencil st(std::size_t i) const { return stencil(p_.z, i, i == 0, i + 1 == n_); }

  // g = e^u once per evaluation (exp dominated the cost); neighbour ratios g_j/g_i from it, or from
  // e^(u_j - u_i) where g under- or overflows (creeping zones ~300 orders of magnitude down)
  void exponentials(const std::vector<double>& u) const {
    g_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) g_[i] = std::exp(u[i]);
  }
  double ratio(const std::vector<double>& u, std::size_t j, std::size_t i) const {
    const double r = g_[j] / g_[i];
    return std::isfinite(r) && r > 0 ? r : std::exp(u[j] - u[i]);
  }

  // F_i and its scale; u fixed at Dirichlet nodes gives F_i = 0 there.
  void residual(const std::vector<double>& u, std::vector<double>& F, std::vector<double>& S) const {
    F.assign(n_, 0.0);
    S.assign(n_, 1.0);
    exponentials(u);
    for (std::size_t i = 0; i < n_; ++i) {
      if (fixed(i)) continue;
      const Stencil& s = st_[i];
      const double rl = ratio(u, left(i), i), rr = ratio(u, right(i), i);
      const double gi = g_[i];
      const double src = i < p_.source.size() ? p_.source[i] / gi : 0.0;
      F[i] = c_.a[i] * (s.wm * rl + s.w0 + s.wp * rr) - c_.c1[i] - c_.c2[i] * gi + src;
      S[i] = std::abs(c_.c1[i]) + c_.c2[i] * gi + c_.a[i] * std::abs(s.w0) + std::abs(src) + 1e-300;
    }
  }

  // Jacobian dF/du as a tridiagonal (lower, diag, upper); a Neumann end's ghost folds into its
  // neighbour's coefficient.
  // reuse: e^u is still that of the last residual() call, made at this u
  void jacobian(const std::vector<double>& u, Tridiagonal& J, bool reuse = false) const {
    J.resize(n_);
    if (!reuse || g_.size() != n_) exponentials(u);
    for (std::size_t i = 0; i < n_; ++i) {
      if (fixed(i)) {
        J.diag[i] = 1.0;
        continue;
      }
      const Stencil& s = st_[i];
      const double rl = ratio(u, left(i), i), rr = ratio(u, right(i), i);
      const double gi = g_[i];
      const double dl = c_.a[i] * s.wm * rl, dr = c_.a[i] * s.wp * rr;
      const double src = i < p_.source.size() ? p_.source[i] / gi : 0.0;
      J.diag[i] = -dl - dr - c_.c2[i] * gi - src;
      J.add(i, left(i), fixed(left(i)) ? 0.0 : dl);
      J.add(i, right(i), fixed(right(i)) ? 0.0 : dr);
    }
  }

 private:
  const Problem& p_;
  const Coefficients& c_;
  std::size_t n_;
  std::vector<Stencil> st_;
  mutable std::vector<double> g_;  // e^u of the last evaluation
};

double max_scaled(const std::vector<double>& F, const std::vector<double>& S) {
  double m = 0;
  for (std::size_t i = 0; i < F.size(); ++i) m = std::max(m, std::abs(F[i]) / S[i]);
  return m;
}
double merit(const std::vector<double>& F, const std::vector<double>& S) {
  double m = 0;
  for (std::size_t i = 0; i < F.size(); ++i) m += (F[i] / S[i]) * (F[i] / S[i]);
  return 0.5 * m;
}

std::vector<double> start_values(const Problem& p, const Coefficients& c, bool flat,
                                 const std::vector<double>& gl) {
  const std::size_t n = p.z.size();
  std::vector<double> u(n);
  double ref = 0;
  for (double g : gl) ref = std::max(ref, g);
  if (p.bottom.kind == Boundary::dirichlet) ref = std::max(ref, p.bottom.g);
  if (p.top.kind == Boundary::dirichlet) ref = std::max(ref, p.top.g);
  if (!(ref > 0)) {  // no local flow anywhere and no boundary flow: a scale from the coefficients
    ref = 1;
    for (std::size_t i = 0; i < n; ++i) ref = std::max(ref, std::abs(c.c1[i]) / c.c2[i]);
  }
  if (flat) {
    double s = 0;
    int k = 0;
    for (const Boundary* b : {&p.bottom, &p.top})
      if (b->kind == Boundary::dirichlet && b->g > 0) {
        s += std::log(b->g);
        ++k;
      }
    std::fill(u.begin(), u.end(), k ? s / k : std::log(ref));
  } else {
    // the local solution, spread by diffusion: sweeping from each end, ln g may fall by at most
    // h/xi per node, xi = sqrt(a/|c1|) the nonlocal length (the exact decay rate of the linearised
    // equation where mu < mu_s). Where the local solution vanishes or is tiny next to its
    // neighbours this gives the cosh-like creeping profile the solution has, so Newton starts close.
    std::vector<double> known(n, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i)
      if (gl[i] > 0) known[i] = std::log(gl[i]);
    if (p.bottom.kind == Boundary::dirichlet) known.front() = std::log(p.bottom.g);
    if (p.top.kind == Boundary::dirichlet) known.back() = std::log(p.top.g);
    auto rate = [&](std::size_t i) { return std::sqrt(std::max(std::abs(c.c1[i]), 1e-300) / std::max(c.a[i], 1e-300)); };
    std::vector<double> lft(known), rgt(known);
    for (std::size_t i = 1; i < n; ++i)
      lft[i] = std::max(lft[i], lft[i - 1] - (p.z[i] - p.z[i - 1]) * rate(i));
    for (std::size_t i = n - 1; i-- > 0;)
      rgt[i] = std::max(rgt[i], rgt[i + 1] - (p.z[i + 1] - p.z[i]) * rate(i));
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      u[i] = std::max(lft[i], rgt[i]);  // the envelope (the local solution where it dominates)
      any = any || std::isfinite(u[i]);
    }
    if (!any) std::fill(u.begin(), u.end(), std::log(ref));
  }
  if (p.bottom.kind == Boundary::dirichlet) u.front() = std::log(p.bottom.g);
  if (p.top.kind == Boundary::dirichlet) u.back() = std::log(p.top.g);
  return u;
}

Solution newton(const Problem& p, const Coefficients& c, const SolveOptions& opt,
                const std::vector<double>& gl) {
  System sys(p, c);
  const std::size_t n = sys.size();
  std::vector<double> u = start_values(p, c, opt.flat_start, gl), F, S, Ft, St, trial(n);
  Tridiagonal J;
  Eigen::VectorXd du(n), work(n);
  Solution sol;
  sys.residual(u, F, S);
  double phi = merit(F, S);
  double dtau = 1.0;  // pseudo time step (scaled units) once continuation is on
  int it = 0, short_steps = 0, evaluations = 1;
  bool exps_current = true;  // the last residual() was evaluated at u
  for (; it < opt.max_iterations && max_scaled(F, S) > opt.tolerance; ++it) {
    sys.jacobian(u, J, exps_current);
    if (sol.continuation) {  // (S/dtau - J) du = F: damped towards small steps while dtau is small
      for (std::size_t i = 0; i < n; ++i)
        if (!sys.fixed(i)) J.diag[i] -= S[i] / dtau;
    }
    for (std::size_t i = 0; i < n; ++i) du[i] = -F[i];
    if (!J.solve(du, work)) throw core::Error("PDE: singular Newton matrix at iteration " + std::to_string(it));
    double big = 0;
    for (std::size_t i = 0; i < n; ++i) big = std::max(big, std::abs(du[i]));
    if (!std::isfinite(big)) throw core::Error("PDE: non-finite Newton step at iteration " + std::to_string(it));
    // at most a factor e^10 per step in g
    double lambda = std::min(1.0, 10.0 / std::max(big, 1e-300));
    bool accepted = false;
    for (int ls = 0; ls < (sol.continuation ? 1 : 30); ++ls, lambda *= 0.5) {
      for (std::size_t i = 0; i < n; ++i) trial[i] = u[i] + lambda * du[i];
      sys.residual(trial, Ft, St);
      ++evaluations;
      const double pt = merit(Ft, S);  // merit measured with the current scales
      // Newton: Armijo decrease; continuation: any step that does not blow the residual up
      if (std::isfinite(pt) && (sol.continuation ? pt <= 4 * phi : pt <= (1 - 1e-4 * lambda) * phi)) {
        accepted = true;
        break;
      }
    }
    if (!sol.continuation) short_steps = (accepted && lambda < 1.0 / 64) ? short_steps + 1 : 0;
    exps_current = accepted;
    if (!sol.continuation && (!accepted || short_steps >= 3)) {
      sol.continuation = true;  // Newton stalled: pseudo-transient continuation from here
      sol.log += "newton stalled at iteration " + std::to_string(it) + ", pseudo-transient continuation; ";
      dtau = 1.0;
      if (!accepted) continue;
    }
    if (sol.continuation && !accepted) {
      dtau *= 0.25;  // too bold: shorter pseudo time step
      if (dtau < 1e-12) throw core::Error("PDE: pseudo-transient continuation stalled at iteration " + std::to_string(it));
      continue;
    }
    const double old = std::sqrt(phi);
    u.swap(trial);
    F.swap(Ft);
    S.swap(St);
    phi = merit(F, S);
    // switched evolution relaxation: the pseudo time step grows as the residual falls
    if (sol.continuation) dtau = std::min(1e15, dtau * std::clamp(old / std::max(std::sqrt(phi), 1e-300), 0.5, 4.0) * 1.2);
  }
  sol.iterations = it;
  sol.residual_norm = max_scaled(F, S);
  if (!(sol.residual_norm <= opt.tolerance))
    throw core::Error("PDE: Newton did not converge in " + std::to_string(it) + " iterations (scaled residual " +
                      std::to_string(sol.residual_norm) + "); try --method transient or a finer grid");
  sol.log += "newton converged in " + std::to_string(it) + " iterations (" + std::to_string(evaluations) +
             " residual evaluations)";
  sol.log_g = u;
  return sol;
}

// t0 dg/dt = RHS stepped to steady state, semi-implicitly: diffusion, the sink part of the linear
// term and the quadratic term (as c2 g^n g^{n+1}) implicit, the source part of the linear term
// (c1 < 0, mu > mu_s) explicit. Every step solves an M-matrix system with a positive right-hand
// side, so g stays positive for any time step: there is no stability limit on dt for positivity;
// dt limits only the accuracy of the transient (explicit source: dt < 1/|c1|), which does not matter
// for the steady state. dt grows geometrically while the iteration converges.
Solution transient(const Problem& p, const Coefficients& c, const SolveOptions& opt,
                   const std::vector<double>& gl) {
  System sys(p, c);
  const std::size_t n = sys.size();
  std::vector<double> u = start_values(p, c, opt.flat_start, gl), g(n), F, S;
  for (std::size_t i = 0; i < n; ++i) g[i] = std::exp(u[i]);
  double rate = 0;  // fastest reaction rate: the first step resolves it
  for (std::size_t i = 0; i < n; ++i) rate = std::max(rate, std::abs(c.c1[i]) + c.c2[i] * g[i]);
  double dt = 0.1 / std::max(rate, 1e-300);
  const double growth = opt.dt_growth;
  Tridiagonal M;
  Eigen::VectorXd next(n), work(n);
  Solution sol;
  int step = 0;
  const int max_steps = 1000000;
  for (; step < max_steps; ++step) {
    M.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (sys.fixed(i)) {
        M.diag[i] = 1.0;
        next[i] = g[i];
        continue;
      }
      const Stencil s = sys.st(i);
      const double a = c.a[i];
      const double sink = std::max(c.c1[i], 0.0), source = -std::min(c.c1[i], 0.0);
      const double q = i < p.source.size() ? p.source[i] : 0.0;  // manufactured-solution source
      M.diag[i] = 1 / dt - a * s.w0 + sink + c.c2[i] * g[i] + (q < 0 ? -q / g[i] : 0.0);
      double r = g[i] * (1 / dt + source) + (q > 0 ? q : 0.0);
      for (const auto& [j, wj] : {std::pair{sys.left(i), s.wm}, std::pair{sys.right(i), s.wp}}) {
        if (sys.fixed(j))
          r += a * wj * g[j];
        else
          M.add(i, j, -a * wj);
      }
      next[i] = r;
    }
    if (!M.solve(next, work)) throw core::Error("PDE transient: singular step matrix");
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(next[i] > 0)) throw core::Error("PDE transient: g lost positivity at step " + std::to_string(step));
      change = std::max(change, std::abs(next[i] - g[i]) / next[i]);
      g[i] = next[i];
    }
    if (step % 10 == 0 || change < opt.tolerance) {
      for (std::size_t i = 0; i < n; ++i) u[i] = std::log(g[i]);
      sys.residual(u, F, S);
      if (max_scaled(F, S) <= opt.tolerance) break;
    }
    if (growth > 1) dt *= change < 0.1 ? growth : 0.7;
  }
  for (std::size_t i = 0; i < n; ++i) u[i] = std::log(g[i]);
  sys.residual(u, F, S);
  sol.iterations = step + 1;
  sol.residual_norm = max_scaled(F, S);
  if (!(sol.residual_norm <= opt.tolerance))
    throw core::Error("PDE transient: not steady after " + std::to_string(step) + " steps (scaled residual " +
                      std::to_string(sol.residual_norm) + ")");
  sol.log = "transient reached steady state in " + std::to_string(sol.iterations) + " steps";
  sol.log_g = u;
  return sol;
}

}  // namespace

std::vector<double> local_solution(const Problem& p, const Material& m) {
  const Coefficients c = coefficients(p, m);
  std::vector<double> g(p.z.size(), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (c.c1[i] < 0) g[i] = -c.c1[i] / c.c2[i];
  return g;
}

Solution solve(const Problem& p, const Material& m, const SolveOptions& opt) {
  const Coefficients c = coefficients(p, m);
  for (const Boundary* b : {&p.bottom, &p.top})
    if (b->kind == Boundary::dirichlet && !(b->g > 0 && std::isfinite(b->g)))
      throw core::InputError("a Dirichlet boundary value must be a fluidity > 0 (got " + std::to_string(b->g) +
                             "); use a Neumann end where the flow stops");
  std::vector<double> gl(p.z.size(), 0.0);
  for (std::size_t i = 0; i < gl.size(); ++i)
    if (c.c1[i] < 0) gl[i] = -c.c1[i] / c.c2[i];
  Solution s;
  if (m.A == 0) {
    // the local limit: the equation is algebraic, g = g_local (0 where mu <= mu_s); Dirichlet ends
    // are imposed as given
    s.g = gl;
    if (p.bottom.kind == Boundary::dirichlet) s.g.front() = p.bottom.g;
    if (p.top.kind == Boundary::dirichlet) s.g.back() = p.top.g;
    s.log_g.resize(s.g.size());
    for (std::size_t i = 0; i < s.g.size(); ++i) s.log_g[i] = s.g[i] > 0 ? std::log(s.g[i]) : -INFINITY;
    s.log = "A = 0: the local solution";
  } else {
    s = opt.method == Method::newton ? newton(p, c, opt, gl) : transient(p, c, opt, gl);
    s.g.resize(s.log_g.size());
    for (std::size_t i = 0; i < s.g.size(); ++i) s.g[i] = std::exp(s.log_g[i]);
  }
  s.g_local = gl;
  // residual of the g equation itself, 1/s
  const std::size_t n = p.z.size();
  s.residual.assign(n, 0.0);
  System sys(p, c);
  for (std::size_t i = 0; i < n; ++i) {
    if (sys.fixed(i)) continue;
    const Stencil st = sys.st(i);
    s.residual[i] = c.a[i] * (st.wm * s.g[sys.left(i)] + st.w0 * s.g[i] + st.wp * s.g[sys.right(i)]) -
                    c.c1[i] * s.g[i] - c.c2[i] * s.g[i] * s.g[i] + (i < p.source.size() ? p.source[i] : 0.0);
  }
  return s;
}

}  // namespace ngf::pde

#include "pde/fluidity_pde.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/format.hpp"

namespace ngf::pde {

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
    lower.setZero(static_cast<Eigen::Index>(n));
    diag.setZero(static_cast<Eigen::Index>(n));
    upper.setZero(static_cast<Eigen::Index>(n));
  }
  // n rows, contents left as they are (the caller sets every entry: no zeroing pass)
  void reserve_rows(std::size_t n) {
    lower.resize(static_cast<Eigen::Index>(n));
    diag.resize(static_cast<Eigen::Index>(n));
    upper.resize(static_cast<Eigen::Index>(n));
  }
  // adds v to A(i, j), j a neighbour of i or i itself
  void add(std::size_t i, std::size_t j, double v) {
    const auto k = static_cast<Eigen::Index>(i);
    (j + 1 == i ? lower[k] : j == i + 1 ? upper[k] : diag[k]) += v;
  }
  // Solves A x = r in place of r, overwriting lower and upper with the elimination's factors (no
  // work array: fewer pages to touch); false if a pivot vanishes. Twisted elimination: rows 0.. and
  // rows n-1.. are eliminated towards the middle at once, two independent chains of divisions (the
  // latency of one chain is the cost of Thomas' sweep), which meet at row m.
  bool solve(Eigen::VectorXd& r) {
    const Eigen::Index n = diag.size(), m = n / 2;
    if (n == 0) return true;
    double cf = 0, df = 0;  // forward: x_i = df_i - cf_i x_{i+1}, kept in upper[i], r[i] for i < m
    double ab = 0, db = 0;  // backward: x_j = db_j - ab_j x_{j-1}, kept in lower[j], r[j] for j > m
    bool ok = true;
    auto forward = [&](Eigen::Index i) {
      const double inv = 1.0 / (diag[i] - lower[i] * cf);
      ok = ok && std::isfinite(inv);
      cf = upper[i] * inv;
      df = (r[i] - lower[i] * df) * inv;
      upper[i] = cf;
      r[i] = df;
    };
    auto backward = [&](Eigen::Index j) {
      const double inv = 1.0 / (diag[j] - upper[j] * ab);
      ok = ok && std::isfinite(inv);
      ab = lower[j] * inv;
      db = (r[j] - upper[j] * db) * inv;
      lower[j] = ab;
      r[j] = db;
    };
    const Eigen::Index nf = m, nb = n - 1 - m;  // nb = nf or nf - 1
    for (Eigen::Index k = 0; k < nb; ++k) {
      forward(k);
      backward(n - 1 - k);
    }
    if (nf > nb) forward(nf - 1);
    // the meeting row
    double den = diag[m], rhs = r[m];
    if (m > 0) {
      den -= lower[m] * upper[m - 1];
      rhs -= lower[m] * r[m - 1];
    }
    if (m + 1 < n) {
      den -= upper[m] * lower[m + 1];
      rhs -= upper[m] * r[m + 1];
    }
    const double xm = rhs / den;
    if (!ok || !std::isfinite(xm)) return false;
    r[m] = xm;
    // back-substitution outwards, again two independent chains
    for (Eigen::Index k = 1; k <= nb; ++k) {
      r[m - k] -= upper[m - k] * r[m - k + 1];
      r[m + k] -= lower[m + k] * r[m + k - 1];
    }
    if (nf > nb) r[0] -= upper[0] * r[1];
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
  if (p.coordinate == Coordinate::radial && !(p.z.front() > 0))
    throw core::InputError(node_at(p, 0) + ": a radial problem needs r > 0 at every node (the axis itself is not a node)");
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
    // mu_2 infinite: the linear mu(I)'s limit, delta_mu/(mu_2 - mu) -> 1 at fixed b
    c.c1[i] = std::isfinite(m.mu_2) ? dmu * (m.mu_s - p.mu[i]) / (m.mu_2 - p.mu[i]) : m.mu_s - p.mu[i];
    c.c2[i] = m.b * p.mu[i] * std::sqrt(m.rho_s * p.d[i] * p.d[i] / p.P[i]);
  }
  return c;
}

// Second derivative stencil at i on a possibly non-uniform grid: g'' ~ wm g[i-1] + w0 g[i] + wp g[i+1].
struct Stencil {
  double wm, w0, wp;
};
Stencil stencil(const std::vector<double>& z, std::size_t i, bool ghost_left, bool ghost_right, Coordinate c) {
  // a Neumann end mirrors its neighbour (ghost node at the same spacing)
  const double hm = ghost_left ? z[i + 1] - z[i] : z[i] - z[i - 1];
  const double hp = ghost_right ? z[i] - z[i - 1] : z[i + 1] - z[i];
  const double s = hm + hp;
  Stencil st{2 / (hm * s), -2 / (hm * hp), 2 / (hp * s)};
  if (c == Coordinate::radial) {
    // + g'/r, the central first derivative on the same nodes (second order; at a Neumann end the mirrored
    // ghost makes it vanish, as g' = 0 there says)
    const double r = z[i];
    st.wm += -hp / (hm * s) / r;
    st.w0 += (hp - hm) / (hm * hp) / r;
    st.wp += hm / (hp * s) / r;
  }
  return st;
}

// One row of the discrete equation, the stencil folded into the coefficients:
//   F_i = [awm g_l + aw0 g_i + awp g_r - c1 g_i - c2 g_i^2 + q] / g_i,
// a = A^2 d^2, (l, r) the neighbours (a Neumann end's ghost is its mirrored neighbour).
struct Row {
  double awm = 0, aw0 = 0, awp = 0, c1 = 0, c2 = 0, q = 0;
};

// The discrete system in u = ln g.
class System {
 public:
  System(const Problem& p, const Coefficients& c) : p_(p), n_(p.z.size()), rows_(n_) {
    for (std::size_t i = 0; i < n_; ++i) {
      if (fixed(i)) continue;
      const Stencil s = stencil(p_.z, i, i == 0, i + 1 == n_, p_.coordinate);
      rows_[i] = {c.a[i] * s.wm, c.a[i] * s.w0, c.a[i] * s.wp, c.c1[i], c.c2[i], i < p.source.size() ? p.source[i] : 0.0};
    }
    // a vanishing end: its neighbour's stencil sees g = 0 there
    if (p_.bottom.kind == Boundary::vanishing) rows_[1].awm = 0;
    if (p_.top.kind == Boundary::vanishing) rows_[n_ - 2].awp = 0;
  }

  std::size_t size() const { return n_; }
  const Row& row(std::size_t i) const { return rows_[i]; }
  bool fixed(std::size_t i) const {
    return (i == 0 && p_.bottom.kind != Boundary::neumann) || (i + 1 == n_ && p_.top.kind != Boundary::neumann);
  }
  std::size_t left(std::size_t i) const { return i == 0 ? 1 : i - 1; }
  std::size_t right(std::size_t i) const { return i + 1 == n_ ? n_ - 2 : i + 1; }

  // g_j/g_i from g = e^u, or from e^(u_j - u_i) where g under- or overflows (creeping zones ~300
  // orders of magnitude down)
  static double ratio(const std::vector<double>& u, const std::vector<double>& g, double inv_gi, std::size_t j,
                      std::size_t i) {
    const double r = g[j] * inv_gi;
    return std::isfinite(r) && r > 0 ? r : std::exp(u[j] - u[i]);
  }

  struct Norms {
    double max_scaled = 0;  // max |F_i|/S_i
    double merit = 0;       // 0.5 sum (F_i/S'_i)^2, S' = merit_scale (S if none)
    double own_merit = 0;   // 0.5 sum (F_i/S_i)^2
  };
  // g = e^u (exp dominates the cost: once per node), F_i and its scale S_i = |c1| + c2 g + |aw0| +
  // |q|/g, in one pass; u fixed at Dirichlet nodes gives F_i = 0. The merit uses the scales
  // merit_scale if given (a line search compares trial points with the current point's scales).
  // With J, the same pass also fills the Jacobian dF/du there (a Neumann end's ghost folds into its
  // neighbour's coefficient): Newton's next matrix costs no pass of its own.
  Norms evaluate(const std::vector<double>& u, std::vector<double>& g, std::vector<double>& F, std::vector<double>& S,
                 const std::vector<double>* merit_scale = nullptr, Tridiagonal* J = nullptr) const {
    for (std::size_t i = 0; i < n_; ++i) g[i] = std::exp(u[i]);
    if (J) J->reserve_rows(n_);
    Norms nm;
    for (std::size_t i = 0; i < n_; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      if (J) J->lower[e] = J->upper[e] = 0;
      if (fixed(i)) {
        F[i] = 0;
        S[i] = 1;
        if (J) J->diag[e] = 1.0;
        continue;
      }
      const Row& r = rows_[i];
      const double inv = 1 / g[i];
      const std::size_t l = left(i), k = right(i);
      const double dl = r.awm * ratio(u, g, inv, l, i), dr = r.awp * ratio(u, g, inv, k, i);
      const double src = r.q != 0 ? r.q * inv : 0.0;  // (g may underflow to 0: no 0 * inf)
      F[i] = dl + r.aw0 + dr - r.c1 - r.c2 * g[i] + src;
      S[i] = std::abs(r.c1) + r.c2 * g[i] + std::abs(r.aw0) + std::abs(src) + 1e-300;
      const double x = F[i] / S[i], y = merit_scale ? F[i] / (*merit_scale)[i] : x;
      nm.max_scaled = std::max(nm.max_scaled, std::abs(x));
      nm.merit += 0.5 * y * y;
      nm.own_merit += 0.5 * x * x;
      if (J) {
        J->diag[e] = -dl - dr - r.c2 * g[i] - src;
        if (!fixed(l)) J->add(i, l, dl);
        if (!fixed(k)) J->add(i, k, dr);
      }
    }
    return nm;
  }

  // The largest eigenvalue of the equation linearised about g = 0 (no source), in units of 1/t0: the
  // growth rate of its slowest mode, over the free nodes. The matrix is tridiagonal with positive
  // off-diagonal products (second differences, a mirrored Neumann end), so it is similar to the
  // symmetric one with off-diagonals sqrt(l u); its eigenvalues are counted by Sturm sequences and the
  // largest found by bisection between Gershgorin's bounds.
  double principal_rate() const {
    std::vector<double> dg, off;  // diagonal, and the symmetric off-diagonal before each free node
    std::size_t prev = n_;
    for (std::size_t i = 0; i < n_; ++i) {
      if (fixed(i)) continue;
      const Row& r = rows_[i];
      const bool mirror_r = i + 1 == n_;  // a Neumann end: its ghost is its neighbour (left(), right())
      dg.push_back(r.aw0 - r.c1);
      if (prev != n_) {
        const Row& q = rows_[prev];
        const double up = q.awp + (prev == 0 ? q.awm : 0.0), down = r.awm + (mirror_r ? r.awp : 0.0);
        off.push_back(std::sqrt(std::max(up * down, 0.0)));
      }
      prev = i;
    }
    const std::size_t m = dg.size();
    if (m == 0) return -INFINITY;
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t k = 0; k < m; ++k) {
      const double rad = (k > 0 ? off[k - 1] : 0.0) + (k + 1 < m ? off[k] : 0.0);
      lo = std::min(lo, dg[k] - rad);
      hi = std::max(hi, dg[k] + rad);
    }
    auto below = [&](double x) {  // how many eigenvalues are < x
      std::size_t count = 0;
      double q = 1;
      for (std::size_t k = 0; k < m; ++k) {
        q = dg[k] - x - (k > 0 ? off[k - 1] * off[k - 1] / q : 0.0);
        if (q == 0) q = -1e-300;
        if (q < 0) ++count;
      }
      return count;
    };
    for (int it = 0; it < 200 && hi - lo > 1e-14 * std::max(std::abs(lo), std::abs(hi)); ++it) {
      const double mid = 0.5 * (lo + hi);
      (below(mid) == m ? hi : lo) = mid;  // all below mid: the largest is below it
    }
    return 0.5 * (lo + hi);
  }

  // The residual of the g equation itself (1/s), for the output.
  std::vector<double> g_residual(const std::vector<double>& g) const {
    std::vector<double> res(n_, 0.0);
    for (std::size_t i = 0; i < n_; ++i) {
      if (fixed(i)) continue;
      const Row& r = rows_[i];
      res[i] = r.awm * g[left(i)] + r.aw0 * g[i] + r.awp * g[right(i)] - r.c1 * g[i] - r.c2 * g[i] * g[i] + r.q;
    }
    return res;
  }

 private:
  const Problem& p_;
  std::size_t n_;
  std::vector<Row> rows_;
};

// ln of the decay factor per node of a (g_l - 2 g + g_r)/h^2 = c1 g (c1 >= 0): acosh(1 + c1 h^2/(2a)),
// in a form that keeps its precision when c1 h^2/a is tiny (resolved) or huge (A -> 0)
double discrete_decay(double c1, double a, double h) {
  const double x = c1 * h * h / std::max(a, 1e-300);  // (h/xi)^2
  if (x < 1e-8) return std::sqrt(x);
  return 2 * std::asinh(0.5 * std::sqrt(x));  // = acosh(1 + x/2)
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
    // the local solution, spread by diffusion: sweeping from each end, ln g may fall by at most the
    // decay per node of the discrete linearised equation where mu < mu_s, a (g_l - 2 g + g_r)/h^2 =
    // c1 g: g_r/g = 1/q with q + 1/q = 2 + c1 h^2/a, ln q = acosh(1 + c1 h^2/(2a)). That is h/xi
    // (xi = sqrt(a/|c1|), the nonlocal length) where the grid resolves xi, and 2 ln(h/xi) where it
    // does not (A -> 0): the continuum's h/xi there would start Newton hundreds of e-folds below the
    // discrete solution, with overflowing ratios and a singular matrix. Where the local solution
    // vanishes or is tiny next to its neighbours this gives the cosh-like creeping profile the
    // solution has, so Newton starts close.
    // The envelope of the two sweeps is the start (the local solution where it dominates); both run
    // in place over the known values (a value the forward sweep raised only ever lowers a backward
    // one below it, so the envelope is the same).
    const double none = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) u[i] = gl[i] > 0 ? std::log(gl[i]) : none;
    if (p.bottom.kind == Boundary::dirichlet) u.front() = std::log(p.bottom.g);
    if (p.top.kind == Boundary::dirichlet) u.back() = std::log(p.top.g);
    auto drop = [&](std::size_t i, double h) { return discrete_decay(std::abs(c.c1[i]), c.a[i], h); };
    for (std::size_t i = 1; i < n; ++i) u[i] = std::max(u[i], u[i - 1] - drop(i, p.z[i] - p.z[i - 1]));
    bool any = std::isfinite(u[n - 1]);
    for (std::size_t i = n - 1; i-- > 0;) {
      u[i] = std::max(u[i], u[i + 1] - drop(i, p.z[i + 1] - p.z[i]));
      any = any || std::isfinite(u[i]);
    }
    if (!any) std::fill(u.begin(), u.end(), std::log(ref));
  }
  if (p.bottom.kind == Boundary::dirichlet) u.front() = std::log(p.bottom.g);
  if (p.top.kind == Boundary::dirichlet) u.back() = std::log(p.top.g);
  // a vanishing end's u is never read (its neighbour's coefficient is 0): any finite value
  if (p.bottom.kind == Boundary::vanishing) u.front() = u[1];
  if (p.top.kind == Boundary::vanishing) u.back() = u[n - 2];
  return u;
}

Solution newton(const System& sys, const Problem& p, const Coefficients& c, const SolveOptions& opt,
                const std::vector<double>& gl) {
  const std::size_t n = sys.size();
  // the current point (u, g = e^u, F, S) and a trial point; all work arrays allocated once here
  std::vector<double> u = start_values(p, c, opt.flat_start, gl), g(n), F(n), S(n), ut(n), gt(n), Ft(n), St(n);
  Tridiagonal J;
  Eigen::VectorXd du(static_cast<Eigen::Index>(n));
  Solution sol;
  Tridiagonal Jt;  // the Jacobian at the trial point, from its evaluation
  System::Norms now = sys.evaluate(u, g, F, S, nullptr, &J);
  bool j_current = true;  // J is the Jacobian at u (a solve consumes it)
  double dtau = 1.0;  // pseudo time step (scaled units) once continuation is on
  int it = 0, short_steps = 0, evaluations = 1;
  for (; it < opt.max_iterations && now.max_scaled > opt.tolerance; ++it) {
    if (!j_current) sys.evaluate(u, g, F, S, nullptr, &J);  // after a rejected continuation step
    j_current = false;
    if (sol.continuation) {  // (S/dtau - J) du = F: damped towards small steps while dtau is small
      for (std::size_t i = 0; i < n; ++i)
        if (!sys.fixed(i)) J.diag[static_cast<Eigen::Index>(i)] -= S[i] / dtau;
    }
    for (std::size_t i = 0; i < n; ++i) du[i] = -F[i];
    if (!J.solve(du)) throw core::Error("PDE: singular Newton matrix at iteration " + std::to_string(it));
    double big = 0;
    for (std::size_t i = 0; i < n; ++i) big = std::max(big, std::abs(du[i]));
    if (!std::isfinite(big)) throw core::Error("PDE: non-finite Newton step at iteration " + std::to_string(it));
    // at most a factor e^10 per step in g
    double lambda = std::min(1.0, 10.0 / std::max(big, 1e-300));
    bool accepted = false;
    System::Norms trial;
    for (int ls = 0; ls < (sol.continuation ? 1 : 30); ++ls, lambda *= 0.5) {
      for (std::size_t i = 0; i < n; ++i) ut[i] = u[i] + lambda * du[i];
      trial = sys.evaluate(ut, gt, Ft, St, &S, &Jt);  // merit measured with the current scales
      ++evaluations;
      // Newton: Armijo decrease; continuation: any step that does not blow the residual up
      const double pt = trial.merit;
      if (std::isfinite(pt) && (sol.continuation ? pt <= 4 * now.merit : pt <= (1 - 1e-4 * lambda) * now.merit)) {
        accepted = true;
        break;
      }
    }
    if (!sol.continuation) short_steps = (accepted && lambda < 1.0 / 64) ? short_steps + 1 : 0;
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
    const double old = std::sqrt(now.merit);
    u.swap(ut);
    g.swap(gt);
    F.swap(Ft);
    S.swap(St);
    std::swap(J, Jt);
    j_current = true;
    now.max_scaled = trial.max_scaled;
    now.merit = trial.own_merit;  // the merit at the new point with its own scales
    // switched evolution relaxation: the pseudo time step grows as the residual falls
    if (sol.continuation) dtau = std::min(1e15, dtau * std::clamp(old / std::max(std::sqrt(now.merit), 1e-300), 0.5, 4.0) * 1.2);
  }
  sol.iterations = it;
  sol.residual_norm = now.max_scaled;
  if (!(sol.residual_norm <= opt.tolerance))
    throw core::Error("PDE: Newton did not converge in " + std::to_string(it) + " iterations (scaled residual " +
                          std::to_string(sol.residual_norm) + ")",
                      core::Remedy::other_solver);
  sol.log += "newton converged in " + std::to_string(it) + " iterations (" + std::to_string(evaluations) +
             " residual evaluations)";
  sol.log_g = std::move(u);
  sol.g = std::move(g);  // e^u of the final point, from its evaluation
  return sol;
}

// t0 dg/dt = RHS stepped to steady state, semi-implicitly: diffusion, the sink part of the linear
// term and the quadratic term (as c2 g^n g^{n+1}) implicit, the source part of the linear term
// (c1 < 0, mu > mu_s) explicit. Every step solves an M-matrix system with a positive right-hand
// side, so g stays positive for any time step: there is no stability limit on dt for positivity;
// dt limits only the accuracy of the transient (explicit source: dt < 1/|c1|), which does not matter
// for the steady state. dt grows geometrically while the iteration converges.
Solution transient(const System& sys, const Problem& p, const Coefficients& c, const SolveOptions& opt,
                   const std::vector<double>& gl) {
  const std::size_t n = sys.size();
  std::vector<double> u = start_values(p, c, opt.flat_start, gl), g(n), ge(n), F(n), S(n);
  for (std::size_t i = 0; i < n; ++i) {
    g[i] = std::exp(u[i]);
    // the steps work on g itself: a start below the smallest double has no positive g to step
    if (!(g[i] >= std::numeric_limits<double>::min()))
      throw core::Error("PDE transient: g falls below 1e-308 in the creeping zone (ln g = " + core::format("%.4g", u[i]) +
                            " at " + node_at(p, i) + "), which time stepping on g cannot represent",
                        core::Remedy::newton_solver);
  }
  double rate = 0;  // fastest reaction rate: the first step resolves it
  for (std::size_t i = 0; i < n; ++i) rate = std::max(rate, std::abs(c.c1[i]) + c.c2[i] * g[i]);
  double dt = 0.1 / std::max(rate, 1e-300);
  const double growth = opt.dt_growth;
  Tridiagonal M;
  Eigen::VectorXd next(static_cast<Eigen::Index>(n));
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
      const Row& w = sys.row(i);
      const double sink = std::max(w.c1, 0.0), source = -std::min(w.c1, 0.0);
      M.diag[i] = 1 / dt - w.aw0 + sink + w.c2 * g[i] + (w.q < 0 ? -w.q / g[i] : 0.0);
      double r = g[i] * (1 / dt + source) + (w.q > 0 ? w.q : 0.0);
      for (const auto& [j, awj] : {std::pair{sys.left(i), w.awm}, std::pair{sys.right(i), w.awp}}) {
        if (sys.fixed(j))
          r += awj * g[j];
        else
          M.add(i, j, -awj);
      }
      next[i] = r;
    }
    if (!M.solve(next)) throw core::Error("PDE transient: singular step matrix");
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(next[i] > 0)) throw core::Error("PDE transient: g lost positivity at step " + std::to_string(step));
      change = std::max(change, std::abs(next[i] - g[i]) / next[i]);
      g[i] = next[i];
    }
    if (step % 10 == 0 || change < opt.tolerance) {
      for (std::size_t i = 0; i < n; ++i) u[i] = std::log(g[i]);
      if (sys.evaluate(u, ge, F, S).max_scaled <= opt.tolerance) break;
    }
    if (growth > 1) dt *= change < 0.1 ? growth : 0.7;
  }
  for (std::size_t i = 0; i < n; ++i) u[i] = std::log(g[i]);
  sol.iterations = step + 1;
  sol.residual_norm = sys.evaluate(u, ge, F, S).max_scaled;
  if (!(sol.residual_norm <= opt.tolerance))
    throw core::Error("PDE transient: not steady after " + std::to_string(step) + " steps (scaled residual " +
                      std::to_string(sol.residual_norm) + ")");
  sol.log = "transient reached steady state in " + std::to_string(sol.iterations) + " steps";
  sol.log_g = std::move(u);
  sol.g = std::move(g);
  return sol;
}

}  // namespace

namespace {
// g_loc = -c1/c2 where mu > mu_s (c1 < 0), 0 where the local rheology has no flow
std::vector<double> local_from(const Coefficients& c) {
  std::vector<double> g(c.c1.size(), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i)
    if (c.c1[i] < 0) g[i] = -c.c1[i] / c.c2[i];
  return g;
}
}  // namespace

std::vector<double> local_solution(const Problem& p, const Material& m) { return local_from(coefficients(p, m)); }

namespace {
Resolution resolution(const Problem& p, const Coefficients& c, const Material& m) {
  Resolution r;
  if (!(m.A > 0)) return r;
  r.applies = true;
  r.min_ratio = std::numeric_limits<double>::infinity();
  const std::size_t n = p.z.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (c.c1[i] == 0) continue;  // mu = mu_s: no decay, an infinite length
    const double xi = std::sqrt(c.a[i] / std::abs(c.c1[i]));
    const double h = std::max(i > 0 ? p.z[i] - p.z[i - 1] : 0.0, i + 1 < n ? p.z[i + 1] - p.z[i] : 0.0);
    if (xi / h < r.min_ratio) r.min_ratio = xi / h, r.width = xi, r.spacing = h, r.node = i;
    if (c.c1[i] > 0) r.ln_g_error += h / xi - discrete_decay(c.c1[i], c.a[i], h);
  }
  return r;
}
}  // namespace

Solution solve(const Problem& p, const Material& m, const SolveOptions& opt) {
  const Coefficients c = coefficients(p, m);
  for (const Boundary* b : {&p.bottom, &p.top})
    if (b->kind == Boundary::dirichlet && !(b->g > 0 && std::isfinite(b->g)))
      throw core::InputError("a Dirichlet boundary value must be a fluidity > 0 (got " + std::to_string(b->g) +
                             "); use a Neumann end where the flow stops");
  std::vector<double> gl = local_from(c);
  Solution s;
  const System sys(p, c);
  // no end that feeds fluidity in (no Dirichlet g > 0, no source): a positive steady state exists only
  // if the state g = 0 is unstable (multiplying the equation by the slowest mode, positive, leaves its
  // growth rate times a positive integral equal to the quadratic sink's, also positive), so a decaying
  // slowest mode means the flow comes to rest; said as such, not as a Newton failure
  if (m.A > 0 && p.bottom.kind != Boundary::dirichlet && p.top.kind != Boundary::dirichlet && p.source.empty()) {
    const double rate = sys.principal_rate();
    if (!(rate > 0))
      throw core::InputError("no flowing steady state: with no end held at a fluidity, the slowest mode of the equation "
                             "linearised about g = 0 decays (growth rate " + core::format("%.3g", rate) +
                             " / t0), so g = 0 is the only steady state (on an incline: the layer is thinner than NGF's "
                             "stopping height at its friction)");
  }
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
    s = opt.method == Method::newton ? newton(sys, p, c, opt, gl) : transient(sys, p, c, opt, gl);
  }
  for (auto [b, i] : {std::pair{&p.bottom, std::size_t{0}}, std::pair{&p.top, p.z.size() - 1}})
    if (b->kind == Boundary::vanishing) {
      s.g[i] = 0;
      s.log_g[i] = -INFINITY;
    }
  s.resolution = resolution(p, c, m);
  s.residual = sys.g_residual(s.g);  // of the g equation itself, 1/s
  s.g_local = std::move(gl);
  return s;
}

}  // namespace ngf::pde

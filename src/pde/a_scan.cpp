#include "pde/a_scan.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "pde/profile_problem.hpp"

namespace ngf::pde {

void AScan::add(const AScan& o) {
  if (A.empty()) {
    *this = o;
    return;
  }
  for (std::size_t k = 0; k < S.size(); ++k) S[k] += o.S[k];
  layers += o.layers;
}

void AScan::finish() {
  if (A.size() < 3 || layers < 3) return;
  const std::size_t k = static_cast<std::size_t>(std::min_element(S.begin(), S.end()) - S.begin());
  if (k == 0 || k + 1 == S.size()) {  // at the grid's edge: no interior minimum
    best = A[k];
    S_min = S[k];
    return;
  }
  const double h = A[k + 1] - A[k], c = (S[k + 1] - 2 * S[k] + S[k - 1]) / (h * h);
  const double b = (S[k + 1] - S[k - 1]) / (2 * h);
  best = A[k] - b / c;
  S_min = S[k] - b * b / (2 * c);
  const double n_eff = std::max(2.0, layers / layers_per_independent);
  // per layer, inflated for the correlation; an exact fit (S_min at round-off) has no error
  const double sigma2 = std::max(0.0, S_min) / (n_eff - 1) * layers_per_independent;
  se = c > 0 ? std::sqrt(2 * sigma2 / c) : NAN;
}

AScan scan_A(const io::ProfileFile& prof, const rheology::MuI& mu, const AGrid& grid, double local_floor) {
  AScan scan;
  scan.layers_per_independent = std::max(1.0, 2 * prof.d() / prof.layer_width());
  const auto &z = prof.z(), &flags = prof.flags(), &g = prof.value(io::q_fluidity);
  for (double A = grid.a_min; A <= grid.a_max + 1e-9; A += grid.a_step) {
    ProfileSolution ps;
    try {
      ps = solve_profile(prof, material_from(mu, A, prof.rho_s()), Interval{}, SolveOptions{});
    } catch (const core::Error& e) {
      throw core::Error("A = " + core::shortest(A) + ": " + e.what(), e.remedy());
    }
    const double z0 = ps.problem.z.front(), z1 = ps.problem.z.back();
    double S = 0;
    std::size_t n = 0;
    for (std::size_t r = 0; r < prof.rows(); ++r) {
      if (flags[r] != 0 || !(z[r] > z0 + 1e-12 && z[r] < z1 - 1e-12) || !(g[r] > 0)) continue;
      double gp = core::interpolate(ps.problem.z, ps.solution.g, z[r]);
      if (A == 0) gp = std::max(gp, local_floor);
      if (!(gp > 0)) continue;
      const double lr = std::log(g[r] / gp);
      S += lr * lr;
      ++n;
    }
    scan.A.push_back(A);
    scan.S.push_back(S);
    scan.layers = n;
  }
  return scan;
}

}  // namespace ngf::pde

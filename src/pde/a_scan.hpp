#pragma once
// The best-fit A of the steady NGF PDE for one flow (issue 15): the misfit S(A) = sum of
// ln^2(g_op / g_pde(A)) over the unflagged layers strictly inside the PDE interval (the end layers carry
// the Dirichlet values), on a grid of A; summed over flows, its minimum is the best-fit A and its
// curvature the error, with one independent layer per layers_per_independent.
#include <cmath>
#include <cstddef>
#include <vector>

#include "io/profile_format.hpp"
#include "rheology/laws.hpp"

namespace ngf::pde {

struct AScan {
  std::vector<double> A, S;
  std::size_t layers = 0;             // layers in each S
  double layers_per_independent = 1;  // layers per independent one (the errors' correlation)
  double best = NAN, se = NAN, S_min = NAN;
  // adds another flow's S(A) on the same grid
  void add(const AScan& o);
  // the minimum (a parabola through the grid's lowest point and its neighbours) and its error; at the
  // grid's edge the edge value, no error; fewer than 3 points or layers: nothing
  void finish();
};

struct AGrid {
  double a_min = 0, a_max = 0, a_step = 0;
};

// S(A) of one profile, its PDE solved with mu at each A of the grid (the default interval and solver).
// At A = 0 the local solution, floored at local_floor, so that S(0) sums the same layers as every other
// A. Throws the solver's core::Error at the first A where it fails. layers_per_independent: 2 d over the
// layer width (neighbouring layers within a grain diameter are not independent).
AScan scan_A(const io::ProfileFile& profile, const rheology::MuI& mu, const AGrid& grid, double local_floor);

}  // namespace ngf::pde

// ngf-hstop's steady inclines: each profile solved under an incline's conditions and compared with its
// measured g(z) and v(z), with the local rheology beside it (issue 32) and the top band that selects the
// surface condition (issue 47).
#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "io/metadata_keys.hpp"
#include "tools/hstop_command.hpp"
#include "tools/pde_command.hpp"

namespace ngf::tools {

SteadyIncline compare_steady_incline(const io::PdeFile& pf) {
  if (!pf.bottom_vanishes() || !(pf.top_zero_flux() || pf.top_vanishes()))
    throw core::InputError(pf.source() + ": not solved with an incline's conditions (ngf-pde-solve's zero base, and a "
                           "Neumann or zero top)");
  SteadyIncline s;
  s.surface = pf.top_vanishes() ? pde::SurfaceCondition::zero_fluidity : pde::SurfaceCondition::zero_flux;
  s.source = pf.source();
  s.flow = pf.table.meta.find(io::key::flow) ? pf.flow() : pf.source();
  s.A = pf.A();
  const auto &z = pf.column(io::pde_z), &zd = pf.column(io::pde_z_over_d), &mu = pf.column(io::pde_friction_coefficient),
             &g = pf.column(io::pde_fluidity), &gl = pf.column(io::pde_fluidity_local), &gd = pf.column(io::pde_fluidity_dem),
             &v = pf.column(io::pde_velocity), &vd = pf.column(io::pde_velocity_dem);
  const std::size_t n = z.size();
  if (n < 3) throw core::InputError(pf.source() + ": fewer than 3 nodes");
  // the local profile: mu g_local integrated from the same base velocity, in the flow's direction
  const double sign = v.back() >= v.front() ? 1.0 : -1.0;
  s.v_local.assign(n, v.front());
  for (std::size_t i = 1; i < n; ++i)
    s.v_local[i] = s.v_local[i - 1] + sign * 0.5 * (mu[i - 1] * gl[i - 1] + mu[i] * gl[i]) * (z[i] - z[i - 1]);
  double vmax = 0;
  for (double x : vd) vmax = std::max(vmax, std::abs(x));
  double sn = 0, bn = 0, sl = 0, bl = 0, svn = 0, svl = 0;
  const double first = pf.first_layer_d() - 1e-9;
  // node 0: the base, g = 0 by the condition; the flagged layers below the interval's first left out; a zero
  // top's last node (the free surface, g = 0) likewise
  auto compared = [&](std::size_t i) { return i > 0 && zd[i] >= first && gd[i] > 0 && g[i] > 0 && gl[i] > 0; };
  double top_d = -INFINITY;
  for (std::size_t i = 0; i < n; ++i)
    if (compared(i)) top_d = std::max(top_d, zd[i]);
  double sb = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (!compared(i)) continue;
    const double a = std::log(g[i] / gd[i]), b = std::log(gl[i] / gd[i]);
    sn += a * a, bn += a, sl += b * b, bl += b;
    svn += std::pow((v[i] - vd[i]) / vmax, 2), svl += std::pow((s.v_local[i] - vd[i]) / vmax, 2);
    ++s.nodes;
    if (zd[i] >= top_d - study::surface_band_d) sb += a * a, ++s.band_nodes;
  }
  s.rms_ln_g_band = s.band_nodes ? std::sqrt(sb / static_cast<double>(s.band_nodes)) : 0.0;
  if (s.nodes == 0 || !(vmax > 0)) throw core::InputError(pf.source() + ": no node with a DEM fluidity to compare");
  const double k = static_cast<double>(s.nodes);
  s.rms_ln_g_ngf = std::sqrt(sn / k), s.bias_ln_g_ngf = bn / k, s.rms_ln_g_local = std::sqrt(sl / k), s.bias_ln_g_local = bl / k;
  s.rms_v_ngf = std::sqrt(svn / k), s.rms_v_local = std::sqrt(svl / k);
  s.z_d = zd, s.g_dem = gd, s.g_ngf = g, s.g_local = gl, s.v_dem = vd, s.v_ngf = v;
  return s;
}

io::PdeFile solve_steady_incline(const io::ProfileFile& profile, const io::ParameterFile& parameters, double A,
                                 pde::SurfaceCondition surface) {
  if (!profile.table.meta.find(io::key::free_surface_m)) {
    const std::string* top = profile.table.meta.find(io::key::top_bc);
    throw core::InputError(profile.source() + ": not a free-surface flow (no " + io::key::free_surface_m + "; top_bc " +
                           (top ? *top : std::string("not given")) + "): the steady comparison is for inclines");
  }
  PdeSettings ps;
  ps.A = A;
  ps.bottom = pde::Boundary::vanishing;
  ps.top = surface == pde::SurfaceCondition::zero_fluidity ? pde::Boundary::vanishing : pde::Boundary::neumann;
  ps.refine = 2;
  const pde::ProfileSolution sol = solve_as_asked(profile, &parameters, ps);
  io::Table t = pde_table(sol, profile.table, ps);
  t.source = profile.source();
  return io::read_pde(std::move(t));
}

}  // namespace ngf::tools

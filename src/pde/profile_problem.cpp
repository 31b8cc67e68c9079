#include "pde/profile_problem.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "io/metadata_keys.hpp"

namespace ngf::pde {

Material material_from(const rheology::MuI& mu, double A, double rho_s) {
  Material m;
  m.mu_s = mu.mu_s;
  m.mu_2 = mu.mu_2();
  m.b = mu.b();
  m.A = A;
  m.rho_s = rho_s;
  return m;
}

ProfileSolution solve_profile(const io::ProfileFile& pf, const Material& m, const Interval& iv, const SolveOptions& so) {
  if (iv.refine < 1 || iv.refine > 100000) throw core::UsageError("refinement must be between 1 and 100000 nodes per layer");
  const io::Table& t = pf.table;
  const double d_flow = pf.d();

  // the interval
  using namespace io;
  // shells: the nodes are radii, the equation's Laplacian radial, the velocity the angular velocity and its
  // shear stress sigma_rt (the profile's slots for them: io::quantity_info_for)
  const bool shells = pf.geometry() == io::LayerGeometry::cylindrical;
  const auto &z = pf.z(), &flags = pf.flags(), &mu = pf.value(q_friction_coefficient), &P = pf.value(q_pressure),
             &g = pf.value(q_fluidity), &vx = pf.value(shells ? q_velocity_y : q_velocity_x),
             &sxz = pf.value(shells ? q_stress_xy : q_stress_xz);
  const auto& layer = pf.layer();
  std::vector<double> dd(t.rows());  // the grain size of the profile's I: the PDE's d
  for (std::size_t r = 0; r < t.rows(); ++r) dd[r] = pf.inertial_diameter(r);
  std::size_t lo = t.rows(), hi = 0;
  if (iv.by_height) {
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (z[r] / d_flow >= iv.z0_d && z[r] / d_flow <= iv.z1_d) {
        lo = std::min(lo, r);
        hi = r;
      }
  } else {
    for (std::size_t r = 0; r < t.rows(); ++r)
      if ((static_cast<unsigned>(flags[r]) & iv.exclude_flags) == 0) {
        lo = std::min(lo, r);
        hi = r;
      }
  }
  if (lo >= t.rows() || hi < lo + 2)
    throw core::InputError(t.source + ": the interval holds fewer than 3 layers (all flagged? choose the interval by height)");

  // nodes: the layers, or k nodes per layer interval with mu, P, d interpolated linearly; a vanishing
  // bottom is the base's surface itself (z = 0, where heights start), a node below the first layer with
  // that layer's mu and d and the pressure extrapolated to it (the node carries no unknown: they only
// size its interval)
  // a vanishing top is a free surface's g = 0 (the condition the incline's arrest depends on, issue 47): a node
  // at the profile's mean free-surface height above the interval's last layer, with that layer's mu and d and
  // the pressure extrapolated to it (it carries no unknown either)
  const bool surface_node = iv.top == Boundary::vanishing;
  double z_surface = 0;
  if (surface_node) {
    const std::string* fs = t.meta.find(io::key::free_surface_m);
    if (!fs || shells) throw core::UsageError("g = 0 at the top is a free surface's condition: the profile has no free surface");
    z_surface = t.meta.number(io::key::free_surface_m);
    if (!(z_surface > z[hi]))
      throw core::InputError(t.source + ": the free surface (z = " + core::format("%.4g", z_surface / d_flow) +
                             " d) is not above the interval's last layer, where g = 0 is placed");
  }
  const bool base_node = iv.bottom == Boundary::vanishing;
  if (shells && base_node)
    throw core::UsageError("g = 0 at a rough base's surface is a planar condition: across shells use dirichlet or neumann ends");
  if (base_node && !(z[lo] > 0))
    throw core::InputError(t.source + ": the interval's first layer (z = " + core::format("%.4g", z[lo] / d_flow) +
                           " d) is not above the base's surface (z = 0), where g = 0 is placed");
  Problem pr;
  if (shells) pr.coordinate = Coordinate::radial;
  std::vector<double> zl(z.begin() + lo, z.begin() + hi + 1);
  auto sub = [&](const std::vector<double>& v) {
    std::vector<double> r(v.begin() + lo, v.begin() + hi + 1);
    if (base_node) r.insert(r.begin(), r.front());
    if (surface_node) r.push_back(r.back());
    return r;
  };
  const auto mul = sub(mu), dl = sub(dd);
  auto Pl = sub(P);
  if (base_node) {
    zl.insert(zl.begin(), 0.0);
    // the base's pressure: linear from the first two layers (the weight of the grains in between), never
    // below the first layer's
    Pl[0] = std::max(Pl[1], Pl[1] - (Pl[2] - Pl[1]) / (zl[2] - zl[1]) * zl[1]);
  }
  if (surface_node) {  // the surface's pressure: linear from the last two layers, toward zero, above a thousandth of the last's
    zl.push_back(z_surface);
    const std::size_t k = zl.size() - 2;
    Pl.back() = std::max(1e-3 * Pl[k], Pl[k] + (Pl[k] - Pl[k - 1]) / (zl[k] - zl[k - 1]) * (z_surface - zl[k]));
  }
  for (std::size_t r = 0; r + 1 < zl.size(); ++r)
    for (int k = 0; k < iv.refine; ++k) pr.z.push_back(zl[r] + (zl[r + 1] - zl[r]) * k / iv.refine);
  pr.z.push_back(zl.back());
  for (double zz : pr.z) {
    pr.mu.push_back(core::interpolate(zl, mul, zz));
    pr.P.push_back(core::interpolate(zl, Pl, zz));
    pr.d.push_back(std::max(core::interpolate(zl, dl, zz), 0.0));
  }
  for (std::size_t i = 0; i < pr.z.size(); ++i) {
    if (!(pr.d[i] > 0)) pr.d[i] = d_flow;
    char b[96];
    const std::size_t r = std::min(lo + i / iv.refine - (base_node && i >= static_cast<std::size_t>(iv.refine) ? 1 : 0), hi);
    if (base_node && i == 0)
      std::snprintf(b, sizeof b, "%s: the base's surface (z = 0)", t.source.c_str());
    else if (surface_node && i + 1 == pr.z.size())
      std::snprintf(b, sizeof b, "%s: the free surface (z = %.4g d)", t.source.c_str(), pr.z[i] / d_flow);
    else
      std::snprintf(b, sizeof b, "%s:%lld: layer %.0f (z = %.4g d)", t.source.c_str(),
                    static_cast<long long>(t.row_line[r]), layer[r], pr.z[i] / d_flow);
    pr.label.push_back(b);
  }
  pr.bottom = {iv.bottom, g[lo]};
  pr.top = {iv.top, g[hi]};
  const auto t0 = std::chrono::steady_clock::now();
  Solution s = solve(pr, m, so);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // the velocity the model predicts: dv/dz = sign(sigma_xz) g mu from the bottom of the interval; across
  // shells the angular velocity, d omega/dr = sign(sigma_rt) g mu / r from the outermost node
  const std::size_t n = pr.z.size();
  std::vector<double> v(n), vdem(n), gdem(n), sx(n), rate(n);
  const auto vl = sub(vx), gl = sub(g), sl = sub(sxz);
  // below the interval's first layer (a zero base's nodes across the wall exclusion) the DEM's velocity
  // and g come from every layer with grains, the flagged ones near the base among them: the base may
  // slip, and extrapolating the interval's layers across the exclusion would not see that
  std::vector<double> zg, vg, gg;
  for (std::size_t r = 0; r < t.rows(); ++r)
    if ((static_cast<unsigned>(flags[r]) & flag_grains) == 0) {
      zg.push_back(z[r]);
      vg.push_back(vx[r]);
      gg.push_back(g[r]);
    }
  const double z_first = z[lo];
  for (std::size_t i = 0; i < n; ++i) {
    const bool below = ((base_node && pr.z[i] < z_first) || (surface_node && pr.z[i] > z[hi])) && !zg.empty();
    vdem[i] = core::interpolate(below ? zg : zl, below ? vg : vl, pr.z[i]);
    gdem[i] = core::interpolate(below ? zg : zl, below ? gg : gl, pr.z[i]);
    sx[i] = core::interpolate(zl, sl, pr.z[i]);
    rate[i] = s.g[i] * pr.mu[i];
  }
  auto slope = [&](std::size_t i) { return std::copysign(rate[i], sx[i]) / (shells ? pr.z[i] : 1.0); };
  if (shells) {
    // across shells from the outermost node inwards (issue 45): the creeping tail's omega is then the model's
    // own decay from the DEM's omega at the outer end, not what is left of the inner wall's after the whole gap
    v[n - 1] = vdem[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) v[i] = v[i + 1] - 0.5 * (slope(i) + slope(i + 1)) * (pr.z[i + 1] - pr.z[i]);
  } else {
    v[0] = vdem[0];
    for (std::size_t i = 1; i < n; ++i) v[i] = v[i - 1] + 0.5 * (slope(i - 1) + slope(i)) * (pr.z[i] - pr.z[i - 1]);
  }

  ProfileSolution ps;
  ps.problem = std::move(pr);
  ps.material = m;
  ps.solution = std::move(s);
  ps.velocity_pde = std::move(v);
  ps.velocity_dem = std::move(vdem);
  ps.fluidity_dem = std::move(gdem);
  ps.shear_rate_pde = std::move(rate);
  ps.seconds = seconds;
  ps.d = d_flow;
  ps.first_layer_z = z_first;
  return ps;
}

}  // namespace ngf::pde

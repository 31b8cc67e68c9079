#include "rheology/points.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"

namespace ngf::rheology {

Flow flow_points(const io::ProfileFile& pf, int index) {
  const io::Table& t = pf.table;
  Flow f;
  f.source = t.source;
  f.name = pf.flow();
  f.family = pf.family();
  f.equilibrium = pf.equilibrium();
  const double rho_s = pf.rho_s();
  const double d_flow = pf.d();
  const double w = pf.layer_width();
  using namespace io;
  const auto &flags = pf.flags(), &phi = pf.value(q_packing_fraction_smoothed),
             &phi_se = pf.error(q_packing_fraction_smoothed), &gn = pf.value(q_normalized_fluidity),
             &gn_se = pf.error(q_normalized_fluidity), &mu = pf.value(q_friction_coefficient),
             &mu_se = pf.error(q_friction_coefficient), &I = pf.value(q_inertial_number), &I_se = pf.error(q_inertial_number),
             &dv = pf.value(q_velocity_fluctuation), &P = pf.value(q_pressure), &tau = pf.value(q_shear_stress),
             &gdot = pf.value(q_shear_rate), &g = pf.value(q_fluidity);
  std::vector<Point> nonwall;  // layers outside the wall exclusion with enough grains, strain flag or not
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const unsigned fl = static_cast<unsigned>(flags[r]);
    if (!(fl & (io::flag_wall | io::flag_grains))) {
      bool ok = dv[r] > 0 && P[r] > 0;
      for (const auto* c : {&phi, &gn, &mu, &I, &dv, &P, &g, &gn_se, &mu_se, &I_se, &phi_se}) ok = ok && std::isfinite((*c)[r]);
      if (ok)
        nonwall.push_back({phi[r], phi_se[r], gn[r], gn_se[r], mu[r], mu_se[r], I[r], I_se[r], dv[r], P[r], tau[r],
                           gdot[r], g[r], pf.fluidity_diameter(r), rho_s, f.family, index});
    }
    if (flags[r] != 0) continue;
    for (const auto* c : {&phi, &gn, &mu, &I, &dv, &P, &g, &gn_se, &mu_se, &I_se, &phi_se})
      if (!std::isfinite((*c)[r])) throw core::InputError(t.where(r) + ": a non-finite value in an unflagged layer");
    if (!(dv[r] > 0))
      throw core::InputError(t.where(r) + ": velocity fluctuation " + core::shortest(dv[r]) +
                             " in an unflagged layer: g d/dv undefined (no motion in the layer?)");
    if (!(P[r] > 0)) throw core::InputError(t.where(r) + ": pressure " + core::shortest(P[r]) + " <= 0 in an unflagged layer");
    f.layers.push_back({phi[r], phi_se[r], gn[r], gn_se[r], mu[r], mu_se[r], I[r], I_se[r], dv[r], P[r], tau[r],
                        gdot[r], g[r], pf.fluidity_diameter(r), rho_s, f.family, index});
  }
  // the bulk of a homogeneous planar flow: the mean over every non-wall layer (the strain rule would keep
  // the faster layers only: at V_f = 4 and 9 it raised I by 8 %), for a flow where at least half of them
  // pass it (the window is long enough there); other flows: the mean of the unflagged layers
  const bool homogeneous_bulk = f.family == io::family_planar && !f.layers.empty() && 2 * f.layers.size() >= nonwall.size();
  f.bulk_layers = homogeneous_bulk ? nonwall.size() : f.layers.size();
  const std::vector<Point>& src = homogeneous_bulk ? nonwall : f.layers;
  if (!f.layers.empty()) {
    // bulk mean; neighbouring layers are correlated (Phi is smoothed over +-2 d), so the error of
    // the mean counts one independent value per 2 d, and never less than the layers' scatter allows
    const double n = static_cast<double>(src.size());
    const double n_indep = std::max(1.0, n * w / (2 * d_flow));
    Point b{};
    auto mean_se = [&](double Point::*v, double Point::*se, double& mean, double& err) {
      double s = 0, s2 = 0, e2 = 0;
      for (const auto& p : src) {
        s += p.*v;
        s2 += (p.*v) * (p.*v);
        e2 += (p.*se) * (p.*se);
      }
      mean = s / n;
      const double spread = n > 1 ? std::sqrt(std::max(0.0, (s2 / n - mean * mean) * n / (n - 1))) : 0.0;
      err = std::max(std::sqrt(e2 / n / n_indep), spread / std::sqrt(n_indep));
    };
    mean_se(&Point::phi, &Point::phi_se, b.phi, b.phi_se);
    mean_se(&Point::gn, &Point::gn_se, b.gn, b.gn_se);
    mean_se(&Point::mu, &Point::mu_se, b.mu, b.mu_se);
    mean_se(&Point::I, &Point::I_se, b.I, b.I_se);
    for (const auto& p : src) {
      b.dv += p.dv / n;
      b.P += p.P / n;
      b.tau += p.tau / n;
      b.gdot += p.gdot / n;
      b.g += p.g / n;
      b.d += p.d / n;
    }
    b.rho_s = rho_s;
    b.family = f.family;
    b.flow = index;
    f.bulk = b;
  }
  return f;
}

std::vector<Point> collapse_points(const std::vector<Flow>& flows) {
  std::vector<Point> pts;
  for (const auto& f : flows) {
    if (f.layers.empty()) continue;
    if (f.family == io::family_planar)
      pts.push_back(f.bulk);
    else
      pts.insert(pts.end(), f.layers.begin(), f.layers.end());
  }
  return pts;
}

Dataset collapse_dataset(const std::vector<Point>& points) {
  Dataset F;
  for (const auto& p : points) {
    F.x.push_back(p.phi);
    F.y.push_back(p.gn);
    F.sigma_x.push_back(p.phi_se);
    F.sigma_y.push_back(std::max(p.gn_se, 1e-12));
  }
  return F;
}

}  // namespace ngf::rheology

#include "averaging/equilibrium.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ngf::averaging {

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
std::string pct(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f %%", 100 * x);
  return b;
}
}  // namespace

std::vector<double> integrated_packing(const std::vector<double>& phi, double w) {
  std::vector<double> out(phi.size());
  double acc = 0;
  for (std::size_t j = 0; j < phi.size(); ++j) {
    out[j] = acc + 0.5 * phi[j] * w;
    acc += phi[j] * w;
  }
  return out;
}

std::vector<double> predicted_stress(const std::vector<double>& phi, double w, double rho_s, double G, double constant) {
  std::vector<double> out = integrated_packing(phi, w);
  for (double& x : out) x = constant - rho_s * G * x;
  return out;
}

EquilibriumCheck check_equilibrium(const Profile& p, const Forcing& f, double tolerance, unsigned excluded_flags) {
  EquilibriumCheck out;
  out.tolerance = tolerance;
  out.excluded_flags = excluded_flags;
  const std::size_t L = p.layer.size();
  const double rho_s = p.settings.rho_s;
  std::vector<std::size_t> use;
  for (std::size_t j = 0; j < L; ++j)
    if (!(p.flags[j] & excluded_flags)) use.push_back(j);
  if (use.size() < 3) {
    out.problem = "only " + std::to_string(use.size()) +
                  " layers are unflagged (wall exclusion, strain, grain count): nothing to check; lower "
                  "the strain or wall-exclusion thresholds, or sample longer";
    out.pass = false;
    return out;
  }
  struct Spec {
    const char* name;
    Quantity q;
    double G;
  };
  const Spec specs[2] = {{"zz", q_stress_zz, f.gravity[2]}, {"xz", q_stress_xz, f.gravity[0]}};
  out.pass = true;
  for (const Spec& sp : specs) {
    EquilibriumComponent c;
    c.name = sp.name;
    c.layers = use.size();
    const bool has_g = sp.G != 0;
    // predicted shape without the constant
    const std::vector<double> shape = predicted_stress(p.value[q_packing_fraction], p.layer_width, rho_s, sp.G, 0);
    if (f.free_surface) {  // zero at the top of the column: the constant is the whole column's weight
      double total = 0;  // int_0^top Phi dz', midpoint rule as integrated_packing
      for (double phi : p.value[q_packing_fraction]) total += phi * p.layer_width;
      c.constant = rho_s * sp.G * total;
      c.fitted = false;
      c.expectation = std::string("sigma_") + sp.name + " = -rho_s G_" + (c.name == "zz" ? "z" : "x") +
                      " int_z^top Phi dz' (zero at the free surface)";
    } else if (c.name == "zz" && !has_g && f.top_pressure) {
      c.constant = -f.wall_pressure;
      c.fitted = false;
      c.expectation = "sigma_zz = -P_wall";
    } else {
      double s = 0;
      for (std::size_t j : use) s += p.value[sp.q][j] - shape[j];
      c.constant = s / use.size();  // least squares for the additive constant
      c.expectation = has_g ? std::string("d sigma_") + sp.name + "/dz = -rho_s Phi G_" + (c.name == "zz" ? "z" : "x") +
                                  " (constant fitted)"
                            : std::string("sigma_") + sp.name + " constant in z";
    }
    // normalisation: sigma_zz is compressive everywhere, so its deviation is relative to the local
    // prediction ("sigma_zz = -P_wall within 2 %"); sigma_xz may change sign across a chute, so it is
    // relative to its largest predicted magnitude
    // (a free surface: relative to the base's stress, since the local one vanishes at the surface)
    const bool local = c.name == "zz" && !f.free_surface;
    double scale = 0;
    for (std::size_t j : use) scale = std::max(scale, std::abs(c.constant + shape[j]));
    if (!(scale > 0))  // zero shear stress everywhere: fall back to the pressure
      for (std::size_t j : use) scale = std::max(scale, std::abs(p.value[q_pressure][j]));
    c.scale = scale;
    c.relative_to = local ? "the local predicted |sigma_zz|"
                          : std::string("the largest predicted |sigma_") + c.name + "|" + (f.free_surface ? " (the base's)" : "");
    double mx = 0, ss = 0, excess = 0;
    std::vector<double> se;
    for (std::size_t j : use) {
      const double pred = c.constant + shape[j];
      const double sc = local && std::abs(pred) > 0 ? std::abs(pred) : scale;
      const double r = (p.value[sp.q][j] - pred) / sc;
      mx = std::max(mx, std::abs(r));
      ss += r * r;
      se.push_back(p.error[sp.q][j] / sc);
      excess = std::max(excess, std::abs(r) - 3 * p.error[sp.q][j] / sc);
    }
    c.max_excess = std::max(0.0, excess);
    c.max_rel = mx;
    c.rms_rel = std::sqrt(ss / use.size());
    c.noise_rel = median(se);
    out.pass = out.pass && c.max_excess <= tolerance;
    out.components.push_back(c);
  }
  if (f.free_surface && f.gravity[2] != 0 && f.gravity[0] != 0) {
    out.mu_expected = std::abs(f.gravity[0] / f.gravity[2]);
    double s = 0, s2 = 0;
    for (std::size_t j : use) {
      const double mu = std::abs(p.value[q_stress_xz][j] / p.value[q_stress_zz][j]);
      s += mu;
      s2 += (mu - out.mu_expected) * (mu - out.mu_expected);
    }
    out.mu_mean = s / use.size();
    out.mu_rms_dev = std::sqrt(s2 / use.size());
  }
  return out;
}

namespace {
// the deviation figures of a component from its prediction over the checked layers (relative to the local
// |prediction| or to scale)
void judge(EquilibriumComponent& c, const std::vector<std::size_t>& use, const std::vector<double>& measured,
           const std::vector<double>& error, const std::vector<double>& predicted, bool local) {
  double scale = 0;
  for (std::size_t j : use) scale = std::max(scale, std::abs(predicted[j]));
  c.scale = scale;
  double mx = 0, ss = 0, excess = 0;
  std::vector<double> se;
  for (std::size_t j : use) {
    const double sc = local && std::abs(predicted[j]) > 0 ? std::abs(predicted[j]) : scale;
    const double r = sc > 0 ? (measured[j] - predicted[j]) / sc : 0.0;
    mx = std::max(mx, std::abs(r));
    ss += r * r;
    se.push_back(sc > 0 ? error[j] / sc : 0.0);
    excess = std::max(excess, std::abs(r) - 3 * (sc > 0 ? error[j] / sc : 0.0));
  }
  c.layers = use.size();
  c.max_excess = std::max(0.0, excess);
  c.max_rel = mx;
  c.rms_rel = std::sqrt(ss / static_cast<double>(use.size()));
  c.noise_rel = median(se);
}
}  // namespace

EquilibriumCheck check_annulus_balance(const Profile& p, double tolerance, unsigned excluded_flags) {
  EquilibriumCheck out;
  out.tolerance = tolerance;
  out.excluded_flags = excluded_flags;
  std::vector<std::size_t> use;
  for (std::size_t j = 0; j < p.layer.size(); ++j)
    if (!(p.flags[j] & excluded_flags)) use.push_back(j);
  if (use.size() < 3) {
    out.problem = "only " + std::to_string(use.size()) +
                  " shells are unflagged (wall exclusion, strain, grain count): nothing to check; lower the strain or "
                  "wall-exclusion thresholds, or sample longer";
    return out;
  }
  const std::size_t L = p.layer.size();
  const auto& rt = p.value[q_stress_xy];  // the shells' slots: xy holds rt (io::quantity_info_for)
  const auto& rr = p.value[q_stress_xx];
  const auto& tt = p.value[q_stress_yy];
  // rt: C / r^2, C minimising sum (sigma_rt - C/r^2)^2
  EquilibriumComponent torque;
  torque.name = "rt";
  torque.expectation = "r^2 sigma_rt constant (the same torque on every shell, C fitted)";
  double num = 0, den = 0;
  for (std::size_t j : use) {
    const double r2 = p.radius(j) * p.radius(j);
    num += rt[j] / r2, den += 1 / (r2 * r2);
  }
  torque.constant = num / den;
  std::vector<double> pred_rt(L);
  for (std::size_t j = 0; j < L; ++j) pred_rt[j] = torque.constant / (p.radius(j) * p.radius(j));
  torque.relative_to = "the largest predicted |sigma_rt|";
  judge(torque, use, rt, p.error[q_stress_xy], pred_rt, false);
  // rr: C_rr - int (sigma_rr - sigma_tt)/r dr from the first checked shell (midpoint rule over the shells)
  EquilibriumComponent radial;
  radial.name = "rr";
  radial.expectation = "d sigma_rr/dr = -(sigma_rr - sigma_tt)/r (C fitted)";
  std::vector<double> shape(L, 0.0);
  double acc = 0;
  for (std::size_t j = 0; j < L; ++j) {
    const double f = (rr[j] - tt[j]) / p.radius(j) * p.layer_width;
    shape[j] = -(acc + 0.5 * f);
    acc += f;
  }
  double s = 0;
  for (std::size_t j : use) s += rr[j] - shape[j];
  radial.constant = s / static_cast<double>(use.size());
  std::vector<double> pred_rr(L);
  for (std::size_t j = 0; j < L; ++j) pred_rr[j] = radial.constant + shape[j];
  radial.relative_to = "the local predicted |sigma_rr|";
  judge(radial, use, rr, p.error[q_stress_xx], pred_rr, true);
  out.components = {radial, torque};
  out.pass = radial.max_excess <= tolerance && torque.max_excess <= tolerance;
  return out;
}

double annulus_torque_per_length(const EquilibriumCheck& c) {
  for (const auto& k : c.components)
    if (k.name == "rt") return 2 * 3.14159265358979323846 * k.constant;
  return std::nan("");
}

std::string format_report(const EquilibriumCheck& c, const std::string& flow, const std::string& stress_unit) {
  std::string s = "equilibrium check" + (flow.empty() ? std::string() : " of " + flow) + ":";
  if (!c.problem.empty()) return s + " FAILED: " + c.problem + "\n";
  s += c.pass ? " passed" : " FAILED";
  s += " (tolerance " + pct(c.tolerance) + ")\n";
  for (const auto& k : c.components) {
    char b[600];
    std::snprintf(b, sizeof b,
                  "  %s: %s; %zu layers; deviation of %s: max %s, rms %s; noise (median standard error) %s; "
                  "beyond 3 standard errors %s%s%s; C = %.6g %s%s\n",
                  k.name.c_str(), k.expectation.c_str(), k.layers, k.relative_to.c_str(), pct(k.max_rel).c_str(),
                  pct(k.rms_rel).c_str(), pct(k.noise_rel).c_str(), pct(k.max_excess).c_str(),
                  k.max_excess <= c.tolerance ? "" : " > tolerance",
                  k.noise_rel > 0.5 * c.tolerance ? " (weak check: noise above half the tolerance; sample longer)" : "",
                  k.constant, stress_unit.c_str(), k.fitted ? " (fitted)" : " (imposed)");
    s += b;
  }
  if (std::isfinite(c.mu_expected)) {
    char b[200];
    std::snprintf(b, sizeof b, "  mu = |sigma_xz/sigma_zz|: mean %.4f over the checked layers, RMS deviation %.4f from tan(theta) = %.4f\n",
                  c.mu_mean, c.mu_rms_dev, c.mu_expected);
    s += b;
  }
  return s;
}

}  // namespace ngf::averaging

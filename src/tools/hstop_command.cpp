#include "tools/hstop_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/process.hpp"
#include "io/atomic_file.hpp"
#include "io/figure_data.hpp"
#include "io/file_identity.hpp"
#include "io/headline_format.hpp"
#include "io/profile_format.hpp"
#include "io/metadata_keys.hpp"
#include "io/systematics_format.hpp"
#include "tools/pde_command.hpp"

namespace ngf::tools {

namespace fs = std::filesystem;

namespace {
double rad(double deg) { return deg * std::numbers::pi / 180; }
double deg(double r) { return r * 180 / std::numbers::pi; }

// f(mu(I), A) and its standard error: the gradient in mu(I)'s parameters and in A (numerical, central)
// against their covariance, A's standard error independent of mu(I)'s
template <class F>
std::pair<double, double> with_error(const rheology::MuI& mu, const std::vector<std::vector<double>>& cov, double A,
                                     double A_se, F&& f) {
  const double v = f(mu, A);
  const bool lin = mu.linear();
  const std::size_t n = cov.size();
  std::vector<double> g(n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    auto at = [&](double step) {
      rheology::MuI m = mu;
      double& p = a == 0 ? m.mu_s : lin ? m.b_linear : a == 1 ? m.delta_mu : m.I0;
      p += step;
      return f(m, A);
    };
    const double base = a == 0 ? mu.mu_s : lin ? mu.b_linear : a == 1 ? mu.delta_mu : mu.I0;
    const double step = 1e-6 * std::max(std::abs(base), 1e-6);
    g[a] = (at(step) - at(-step)) / (2 * step);
  }
  const double dA = 1e-6 * A, gA = (f(mu, A + dA) - f(mu, A - dA)) / (2 * dA);
  double var = std::pow(gA * A_se, 2);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) var += g[a] * cov[a][b] * g[b];
  return {v, std::sqrt(std::max(0.0, var))};
}
std::pair<double, double> h_with_error(const rheology::MuI& mu, const std::vector<std::vector<double>>& cov, double A,
                                       double A_se, double tan_theta, pde::SurfaceCondition s) {
  return with_error(mu, cov, A, A_se,
                    [&](const rheology::MuI& m, double a) { return pde::stopping_height(m, a, 1, tan_theta, s); });
}
constexpr pde::SurfaceCondition surfaces[2] = {pde::SurfaceCondition::zero_flux, pde::SurfaceCondition::zero_fluidity};
// theta_stop(H) in degrees
double theta_stop_deg(const rheology::MuI& m, double A, double H_d, pde::SurfaceCondition s) {
  return deg(std::atan(pde::stopping_friction(m, A, 1, H_d, s)));
}
}  // namespace

HstopPrediction predict_stopping_heights(const rheology::MuI& mu, const std::vector<std::vector<double>>& cov,
                                         const HstopSettings& st) {
  if (st.theta_deg.empty()) throw core::UsageError("no angle given");
  if (st.A.empty()) throw core::UsageError("no amplitude A given");
  HstopPrediction out{mu, "", st, {}};
  for (double th : st.theta_deg) {
    const double t = std::tan(rad(th));
    if (!(t > mu.mu_s) || (!mu.linear() && !(t < mu.mu_2())))
      throw core::InputError("theta " + core::shortest(th) + " degrees: h_stop exists only between atan(mu_s) = " +
                             core::format("%.3f", deg(std::atan(mu.mu_s))) + " and atan(mu_2) = " +
                             (mu.linear() ? std::string("90") : core::format("%.3f", deg(std::atan(mu.mu_2())))) +
                             " degrees (below, every layer stops; above, none does)");
    for (double A : st.A) {
      if (!(A > 0)) throw core::UsageError("the amplitude A must be positive");
      HstopRow r;
      r.theta_deg = th;
      r.A = A;
      std::tie(r.h_flux_d, r.h_flux_se_d) = h_with_error(mu, cov, A, st.A_se, t, pde::SurfaceCondition::zero_flux);
      std::tie(r.h_fluidity_d, r.h_fluidity_se_d) = h_with_error(mu, cov, A, st.A_se, t, pde::SurfaceCondition::zero_fluidity);
      out.rows.push_back(r);
    }
  }
  return out;
}

io::Table hstop_table(const HstopPrediction& p) {
  io::Table t;
  t.meta.set("parameters", p.parameters_source);
  t.meta.set("mu_i", "mu_s = " + core::shortest(p.mu.mu_s) +
                         (p.mu.linear() ? ", b = " + core::shortest(p.mu.b()) : ", mu_2 = " + core::shortest(p.mu.mu_2())));
  t.meta.set("theta_stop_local_deg", core::format("%.4f", deg(std::atan(p.mu.mu_s))));  // not key: a result
  t.meta.set("A_se", core::shortest(p.settings.A_se));
  t.comments.push_back("# h_stop from NGF's linearised dynamical form, g = 0 at the base; zero_flux: g' = 0 at the free "
                       "surface (a quarter wave), zero_fluidity: g = 0 there (a half wave, twice as thick); the local "
                       "rheology stops every layer below theta_stop_local_deg and none above");
  t.comments.push_back("# *_se: from mu(I)'s fitted covariance and A_se (independent of mu(I)); statistical only");
  t.columns = {{"theta_deg", "1"}, {"tan_theta", "1"}, {"A", "1"}, {"h_stop_zero_flux_d", "1"},
               {"h_stop_zero_flux_se_d", "1"}, {"h_stop_zero_fluidity_d", "1"}, {"h_stop_zero_fluidity_se_d", "1"}};
  t.data.assign(t.columns.size(), {});
  for (const auto& r : p.rows) {
    const double v[] = {r.theta_deg, std::tan(rad(r.theta_deg)), r.A, r.h_flux_d, r.h_flux_se_d, r.h_fluidity_d, r.h_fluidity_se_d};
    for (std::size_t c = 0; c < t.columns.size(); ++c) t.data[c].push_back(v[c]);
    t.row_line.push_back(0);
  }
  return t;
}

StoppingComparison compare_stopping(const rheology::MuI& mu, const std::vector<std::vector<double>>& cov, double A,
                                    double A_se, std::vector<io::StoppingBracket> brackets, double A_spread) {
  if (!(A_spread >= 0) || A_spread >= A) throw core::UsageError("A's systematic spread must lie in [0, A)");
  if (brackets.empty()) throw core::UsageError("no measured stopping heights given");
  std::sort(brackets.begin(), brackets.end(), [](const auto& a, const auto& b) { return a.theta_deg < b.theta_deg; });
  for (std::size_t i = 1; i < brackets.size(); ++i)
    if (brackets[i].theta_deg == brackets[i - 1].theta_deg)
      throw core::InputError(brackets[i].source + ": a second bracket at " + core::shortest(brackets[i].theta_deg) +
                             " degrees (the other: " + brackets[i - 1].source + ")");
  StoppingComparison c;
  HstopSettings st;
  for (const auto& b : brackets) st.theta_deg.push_back(b.theta_deg);
  st.A = {A};
  st.A_se = A_se;
  c.prediction = predict_stopping_heights(mu, cov, st);
  const double local = deg(std::atan(mu.mu_s));
  double s_ngf[2] = {0, 0}, s_loc = 0;
  for (std::size_t i = 0; i < brackets.size(); ++i) {
    StoppingRow r;
    r.dem = brackets[i];
    const HstopRow& p = c.prediction.rows[i];
    r.ngf_h_d[0] = p.h_flux_d, r.ngf_h_se_d[0] = p.h_flux_se_d;
    r.ngf_h_d[1] = p.h_fluidity_d, r.ngf_h_se_d[1] = p.h_fluidity_se_d;
    const double H = r.dem.midpoint_d();
    for (int k = 0; k < 2; ++k) {
      const auto s = surfaces[k];
      std::tie(r.ngf_theta_deg[k], r.ngf_theta_se_deg[k]) =
          with_error(mu, cov, A, A_se, [&](const rheology::MuI& m, double a) { return theta_stop_deg(m, a, H, s); });
      r.ngf_theta_bracket_deg[k] =
          0.5 * std::abs(theta_stop_deg(mu, A, r.dem.h_stops_d, s) - theta_stop_deg(mu, A, r.dem.h_flows_d, s));
      r.in_bracket[k] = r.ngf_h_d[k] >= r.dem.h_stops_d && r.ngf_h_d[k] <= r.dem.h_flows_d;
      s_ngf[k] += std::pow(r.ngf_theta_deg[k] - r.dem.theta_deg, 2);
    }
    r.midpoint_over_ngf = H / r.ngf_h_d[0];
    r.A_at_midpoint = A * r.midpoint_over_ngf;
    r.local_theta_deg = local;
    s_loc += std::pow(local - r.dem.theta_deg, 2);
    c.rows.push_back(r);
  }
  const double n = static_cast<double>(c.rows.size());
  for (int k = 0; k < 2; ++k) c.rms_ngf_deg[k] = std::sqrt(s_ngf[k] / n);
  c.rms_local_deg = std::sqrt(s_loc / n);
  c.A_spread = A_spread;
  for (int j = 0; j < 2; ++j) {
    const double a = A + (j == 0 ? -A_spread : A_spread);
    double ss = 0;
    for (const auto& r : c.rows) ss += std::pow(theta_stop_deg(mu, a, r.dem.midpoint_d(), surfaces[0]) - r.dem.theta_deg, 2);
    c.rms_ngf_at_spread_deg[j] = std::sqrt(ss / n);
  }
  return c;
}

namespace {
// what a variant's protocol changes: its "; "-separated parts that the baseline's protocol lacks (all
// of it where the baseline states none)
std::string protocol_change(const std::string& variant, const std::string& base) {
  auto parts = [](const std::string& s) {
    std::vector<std::string> v;
    for (std::size_t a = 0; a <= s.size();) {
      const std::size_t b = std::min(s.find("; ", a), s.size());
      v.push_back(s.substr(a, b - a));
      a = b + 2;
    }
    return v;
  };
  const auto in_base = parts(base);
  std::string out;
  for (const auto& x : parts(variant))
    if (std::find(in_base.begin(), in_base.end(), x) == in_base.end()) out += (out.empty() ? "" : "; ") + x;
  return out.empty() ? variant : out;
}
}  // namespace

void compare_protocol_variants(StoppingComparison& c, std::vector<io::StoppingBracket> variants) {
  const rheology::MuI& mu = c.prediction.mu;
  const double A = c.prediction.settings.A[0];
  // by angle; at one angle in the order given (the protocols are numbered in order of appearance)
  std::stable_sort(variants.begin(), variants.end(), [](const auto& a, const auto& b) { return a.theta_deg < b.theta_deg; });
  for (const auto& v : variants) {
    if (v.protocol.empty())
      throw core::InputError(v.source + ": no protocol line (\"# stopped: ...\"): a variant must say how it was measured");
    const auto base = std::find_if(c.rows.begin(), c.rows.end(), [&](const StoppingRow& r) { return r.dem.theta_deg == v.theta_deg; });
    if (base == c.rows.end())
      throw core::InputError(v.source + ": a bracket at " + core::shortest(v.theta_deg) + " degrees, where no baseline bracket was given");
    if (v.protocol == base->dem.protocol)
      throw core::InputError(v.source + ": the protocol of the baseline bracket at " + core::shortest(v.theta_deg) + " degrees (" +
                             base->dem.source + "): not a variant");
    const std::string label = protocol_change(v.protocol, base->dem.protocol);
    auto group = std::find_if(c.protocols.begin(), c.protocols.end(), [&](const ProtocolVariant& g) { return g.protocol == label; });
    if (group == c.protocols.end()) group = c.protocols.insert(c.protocols.end(), ProtocolVariant{label, {}, 0});
    for (const auto& r : group->rows)
      if (r.dem.theta_deg == v.theta_deg)
        throw core::InputError(v.source + ": a second bracket of one protocol at " + core::shortest(v.theta_deg) + " degrees (the other: " +
                               r.dem.source + ")");
    VariantRow r;
    r.dem = v;
    r.base_h_stops_d = base->dem.h_stops_d, r.base_h_flows_d = base->dem.h_flows_d;
    r.midpoint_shift_d = v.midpoint_d() - base->dem.midpoint_d();
    r.shift_lo_d = v.h_stops_d - base->dem.h_flows_d;
    r.shift_hi_d = v.h_flows_d - base->dem.h_stops_d;
    r.midpoint_over_ngf = v.midpoint_d() / base->ngf_h_d[0];
    r.ngf_theta_deg = theta_stop_deg(mu, A, v.midpoint_d(), surfaces[0]);
    group->rows.push_back(r);
  }
  // the packings' scatter at each angle: the standard deviation of the midpoints of the baseline (shift 0)
  // and its repeats, from 2 repeats up
  for (auto& g : c.protocols) {
    if (g.repeat()) continue;
    for (auto& r : g.rows) {
      std::vector<double> shifts{0.0};
      for (const auto& rep : c.protocols)
        if (rep.repeat())
          for (const auto& x : rep.rows)
            if (x.dem.theta_deg == r.dem.theta_deg) shifts.push_back(x.midpoint_shift_d);
      if (shifts.size() < 3) continue;
      double m = 0, v = 0;
      for (double x : shifts) m += x;
      m /= static_cast<double>(shifts.size());
      for (double x : shifts) v += (x - m) * (x - m);
      r.packing_sd_d = std::sqrt(v / static_cast<double>(shifts.size() - 1));
      r.packing_draws = static_cast<int>(shifts.size());
    }
  }
  for (auto& g : c.protocols) {
    double ss = 0;
    for (const auto& b : c.rows) {
      double th = b.ngf_theta_deg[0];
      for (const auto& r : g.rows)
        if (r.dem.theta_deg == b.dem.theta_deg) th = r.ngf_theta_deg;
      ss += std::pow(th - b.dem.theta_deg, 2);
    }
    g.rms_ngf_deg = std::sqrt(ss / static_cast<double>(c.rows.size()));
  }
}

SteadyIncline compare_steady_incline(const io::PdeFile& pf) {
  if (!pf.bottom_vanishes() || !pf.top_zero_flux())
    throw core::InputError(pf.source() + ": not solved with an incline's conditions (ngf-pde-solve's zero base and "
                           "Neumann top)");
  SteadyIncline s;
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
  for (std::size_t i = 1; i < n; ++i) {  // node 0: the base, g = 0 by the condition; the flagged layers below the interval's first left out
    if (zd[i] < first || !(gd[i] > 0) || !(g[i] > 0) || !(gl[i] > 0)) continue;
    const double a = std::log(g[i] / gd[i]), b = std::log(gl[i] / gd[i]);
    sn += a * a, bn += a, sl += b * b, bl += b;
    svn += std::pow((v[i] - vd[i]) / vmax, 2), svl += std::pow((s.v_local[i] - vd[i]) / vmax, 2);
    ++s.nodes;
  }
  if (s.nodes == 0 || !(vmax > 0)) throw core::InputError(pf.source() + ": no node with a DEM fluidity to compare");
  const double k = static_cast<double>(s.nodes);
  s.rms_ln_g_ngf = std::sqrt(sn / k), s.bias_ln_g_ngf = bn / k, s.rms_ln_g_local = std::sqrt(sl / k), s.bias_ln_g_local = bl / k;
  s.rms_v_ngf = std::sqrt(svn / k), s.rms_v_local = std::sqrt(svl / k);
  s.z_d = zd, s.g_dem = gd, s.g_ngf = g, s.g_local = gl, s.v_dem = vd, s.v_ngf = v;
  return s;
}

io::PdeFile solve_steady_incline(const io::ProfileFile& profile, const io::ParameterFile& parameters, double A) {
  if (!profile.table.meta.find(io::key::free_surface_m)) {
    const std::string* top = profile.table.meta.find(io::key::top_bc);
    throw core::InputError(profile.source() + ": not a free-surface flow (no " + io::key::free_surface_m + "; top_bc " +
                           (top ? *top : std::string("not given")) + "): the steady comparison is for inclines");
  }
  PdeSettings ps;
  ps.A = A;
  ps.bottom = pde::Boundary::vanishing;
  ps.top = pde::Boundary::neumann;
  ps.refine = 2;
  const pde::ProfileSolution sol = solve_as_asked(profile, &parameters, ps);
  io::Table t = pde_table(sol, profile.table, ps);
  t.source = profile.source();
  return io::read_pde(std::move(t));
}

std::string StoppingComparison::verdict() const {
  const std::string ratio = core::format("%.2f", rms_local_deg / std::max(rms_ngf_deg[0], 1e-300));
  if (!verdict_given())
    return "none yet: " + std::to_string(rows.size()) + " angle" + (rows.size() == 1 ? "" : "s") + " measured, " +
           std::to_string(verdict_angles) + " needed (the RMS ratio local/NGF so far: " + ratio + ")";
  return std::string(ngf_beats_local() ? "NGF beats" : "NGF does not beat") + " the local rheology by the factor " +
         core::shortest(verdict_factor) + " asked, in the RMS theta residual (g' = 0 at the surface, Kamrin & Henann's "
         "condition): ratio local/NGF " + ratio;
}

bool StoppingComparison::verdict_holds_over_spread() const {
  // the verdict at A - spread and at A + spread as at A (the RMS is not monotonic in A: both ends)
  return ngf_beats_local_at(rms_ngf_at_spread_deg[0]) == ngf_beats_local() &&
         ngf_beats_local_at(rms_ngf_at_spread_deg[1]) == ngf_beats_local();
}

bool StoppingComparison::verdict_holds_over_protocols() const {
  return std::all_of(protocols.begin(), protocols.end(),
                     [&](const ProtocolVariant& g) { return ngf_beats_local_at(g.rms_ngf_deg) == ngf_beats_local(); });
}

io::Table stopping_table(const StoppingComparison& c) {
  io::Table t = hstop_table(c.prediction);
  t.meta.set("A_from", c.A_source);
  t.meta.set("rms_theta_residual_zero_flux_deg", core::format("%.4f", c.rms_ngf_deg[0]));      // not key: a result
  t.meta.set("rms_theta_residual_zero_fluidity_deg", core::format("%.4f", c.rms_ngf_deg[1]));  // not key: a result
  t.meta.set("rms_theta_residual_local_deg", core::format("%.4f", c.rms_local_deg));           // not key: a result
  t.meta.set("verdict", c.verdict());
  if (c.A_spread > 0) {  // not key: results
    t.meta.set("A_systematic_spread", core::format("%.4f", c.A_spread) + " (" + c.A_spread_source + ")");
    t.meta.set("rms_theta_residual_zero_flux_at_A_minus_spread_deg", core::format("%.4f", c.rms_ngf_at_spread_deg[0]));
    t.meta.set("rms_theta_residual_zero_flux_at_A_plus_spread_deg", core::format("%.4f", c.rms_ngf_at_spread_deg[1]));
    t.meta.set("verdict_over_A_spread", c.verdict_holds_over_spread() ? "the same" : "changes");
  }
  for (std::size_t k = 0; k < c.protocols.size(); ++k) {  // not key: results
    const ProtocolVariant& g = c.protocols[k];
    const std::string pre = "protocol_" + std::to_string(k);
    t.meta.set(pre, g.protocol);
    t.meta.set(pre + "_rms_theta_residual_zero_flux_deg", core::format("%.4f", g.rms_ngf_deg));
    for (const auto& r : g.rows)
      t.meta.set(pre + "_at_" + core::shortest(r.dem.theta_deg) + "_deg",
                 "H_stops_d " + core::format("%.3f", r.dem.h_stops_d) + " H_flows_d " + core::format("%.3f", r.dem.h_flows_d) +
                     " midpoint_shift_d " + core::format("%.3f", r.midpoint_shift_d) + " shift_range_d " +
                     core::format("%.3f", r.shift_lo_d) + " " + core::format("%.3f", r.shift_hi_d) +
                     (g.repeat() ? " repeat" : r.resolved() ? " resolved" : " not_resolved") +
                     (r.packing_sd_d >= 0 ? " packing_sd_d " + core::format("%.3f", r.packing_sd_d) + " over " +
                                                std::to_string(r.packing_draws) + " draws" : ""));
  }
  if (!c.protocols.empty()) t.meta.set("verdict_over_protocols", c.verdict_holds_over_protocols() ? "the same" : "changes");
  for (std::size_t i = 0; i < c.steady.size(); ++i) {  // not key: results
    const SteadyIncline& f = c.steady[i];
    const std::string pre = "steady_" + std::to_string(i) + "_";
    t.meta.set(pre + "name", f.flow);  // not key: a result's label
    t.meta.set(pre + "rms_ln_g_ngf", core::format("%.4f", f.rms_ln_g_ngf));
    t.meta.set(pre + "rms_ln_g_local", core::format("%.4f", f.rms_ln_g_local));
    t.meta.set(pre + "rms_velocity_ngf", core::format("%.4f", f.rms_v_ngf));
    t.meta.set(pre + "rms_velocity_local", core::format("%.4f", f.rms_v_local));
    t.meta.set(pre + "ngf_beats_local", f.ngf_beats_local() ? "yes" : "no");
  }
  t.comments.clear();
  t.comments.push_back("# measured: the bracket of studies/incline/hstop.sh (H_stops: the thickest layer that stopped, "
                       "H_flows: the thinnest that flowed); theta residuals: theta_stop(H_mid) - theta, in degrees");
  t.comments.push_back("# *_se: from mu(I)'s fitted covariance and A's standard error; *_bracket: the bracket's half width "
                       "carried through theta_stop(H)");
  t.columns = {{"theta_deg", "1"},           {"H_stops_d", "1"},
               {"H_flows_d", "1"},           {"tests", "1"},
               {"h_stop_zero_flux_d", "1"},  {"h_stop_zero_flux_se_d", "1"},
               {"h_stop_zero_fluidity_d", "1"}, {"h_stop_zero_fluidity_se_d", "1"},
               {"theta_stop_zero_flux_deg", "1"}, {"theta_stop_zero_flux_se_deg", "1"},
               {"theta_stop_zero_flux_bracket_deg", "1"}, {"theta_stop_zero_fluidity_deg", "1"},
               {"theta_stop_zero_fluidity_se_deg", "1"}, {"theta_stop_zero_fluidity_bracket_deg", "1"},
               {"theta_stop_local_deg", "1"}, {"midpoint_over_h_stop_zero_flux", "1"}, {"A_at_midpoint", "1"}};
  t.data.assign(t.columns.size(), {});
  t.row_line.clear();
  for (const auto& r : c.rows) {
    const double v[] = {r.dem.theta_deg, r.dem.h_stops_d, r.dem.h_flows_d, static_cast<double>(r.dem.tests),
                        r.ngf_h_d[0], r.ngf_h_se_d[0], r.ngf_h_d[1], r.ngf_h_se_d[1],
                        r.ngf_theta_deg[0], r.ngf_theta_se_deg[0], r.ngf_theta_bracket_deg[0],
                        r.ngf_theta_deg[1], r.ngf_theta_se_deg[1], r.ngf_theta_bracket_deg[1], r.local_theta_deg,
                        r.midpoint_over_ngf, r.A_at_midpoint};
    for (std::size_t k = 0; k < t.columns.size(); ++k) t.data[k].push_back(v[k]);
    t.row_line.push_back(0);
  }
  return t;
}

std::string stopping_report(const StoppingComparison& c) {
  std::string r = "# The stopping height on a rough incline: DEM against NGF and the local rheology\n\n";
  r += "NGF's prediction from the linearised dynamical form with g = 0 at the base, mu(I) from " +
       c.prediction.parameters_source + " and A = " + core::format("%.3f", c.prediction.settings.A[0]) + " +- " +
       core::format("%.3f", c.prediction.settings.A_se) + " (" + c.A_source + "), nothing refitted. Two surface "
       "conditions: g' = 0 (Kamrin & Henann's, the prediction) and g = 0 (twice as thick). The local rheology stops "
       "every layer below atan(mu_s) = " + core::format("%.2f", c.rows.front().local_theta_deg) + " degrees and none above.\n\n";
  r += "| theta | DEM: stops at / flows at (H/d) | tests | NGF h_stop, g' = 0 | NGF h_stop, g = 0 | theta_stop(H_mid): NGF g' = 0 | NGF g = 0 | local |\n";
  r += "|---|---|---|---|---|---|---|---|\n";
  for (const auto& x : c.rows)
    r += "| " + core::shortest(x.dem.theta_deg) + " | " + core::format("%.2f", x.dem.h_stops_d) + " / " +
         core::format("%.2f", x.dem.h_flows_d) + " | " + std::to_string(x.dem.tests) + " | " +
         core::format("%.2f", x.ngf_h_d[0]) + " +- " + core::format("%.2f", x.ngf_h_se_d[0]) + (x.in_bracket[0] ? " (in)" : "") + " | " +
         core::format("%.2f", x.ngf_h_d[1]) + " +- " + core::format("%.2f", x.ngf_h_se_d[1]) + (x.in_bracket[1] ? " (in)" : "") + " | " +
         core::format("%.2f", x.ngf_theta_deg[0]) + " +- " + core::format("%.2f", x.ngf_theta_se_deg[0]) + " (bracket " +
         core::format("%.2f", x.ngf_theta_bracket_deg[0]) + ") | " + core::format("%.2f", x.ngf_theta_deg[1]) + " +- " +
         core::format("%.2f", x.ngf_theta_se_deg[1]) + " (bracket " + core::format("%.2f", x.ngf_theta_bracket_deg[1]) + ") | " +
         core::format("%.2f", x.local_theta_deg) + " |\n";
  {
    auto [lo, hi] = std::minmax_element(c.rows.begin(), c.rows.end(),
                                        [](const auto& a, const auto& b) { return a.midpoint_over_ngf < b.midpoint_over_ngf; });
    r += "\nThe brackets' midpoints lie at " + core::format("%.2f", lo->midpoint_over_ngf) + "–" +
         core::format("%.2f", hi->midpoint_over_ngf) + " times NGF's h_stop (g' = 0); the A that would put NGF's h_stop at "
         "each midpoint (h_stop is proportional to A): ";
    for (std::size_t i = 0; i < c.rows.size(); ++i)
      r += (i ? ", " : "") + core::format("%.2f", c.rows[i].A_at_midpoint) + " at " + core::shortest(c.rows[i].dem.theta_deg) + "°";
    r += ".\n";
  }
  if (!c.other_A.empty()) {
    r += "\nThe choice of A: h_stop is proportional to A, so the other families' A would scale every NGF h_stop above by ";
    for (std::size_t i = 0; i < c.other_A.size(); ++i)
      r += (i ? ", " : "") + core::format("%.3f", c.other_A[i].second / c.prediction.settings.A[0]) + " (" + c.other_A[i].first +
           " = " + core::format("%.3f", c.other_A[i].second) + ")";
    r += ".\n";
  }
  if (c.A_spread > 0) {
    const double a = c.prediction.settings.A[0];
    r += "\nA's systematic error: the spread of A over the analysis variants is " + core::format("%.3f", c.A_spread) + " (" +
         c.A_spread_source + "), " + core::format("%.1f", 100 * c.A_spread / a) + " % of A against its statistical " +
         core::format("%.1f", 100 * c.prediction.settings.A_se / a) + " %, so every NGF h_stop above carries a systematic +- " +
         core::format("%.1f", 100 * c.A_spread / a) + " % besides the statistical error shown. At A - spread and A + spread the "
         "RMS theta residual (g' = 0) is " + core::format("%.2f", c.rms_ngf_at_spread_deg[0]) + " and " +
         core::format("%.2f", c.rms_ngf_at_spread_deg[1]) + " degrees (ratio local/NGF " +
         core::format("%.2f", c.rms_local_deg / std::max(c.rms_ngf_at_spread_deg[0], 1e-300)) + " and " +
         core::format("%.2f", c.rms_local_deg / std::max(c.rms_ngf_at_spread_deg[1], 1e-300)) + "): the verdict " +
         (c.verdict_holds_over_spread() ? "is the same across A's systematic spread" : "changes within A's systematic spread") + ".\n";
  }
  r += "\nRMS of theta_stop(H_mid) - theta over " + std::to_string(c.rows.size()) + " angles: NGF (g' = 0) " +
       core::format("%.2f", c.rms_ngf_deg[0]) + " degrees, NGF (g = 0) " + core::format("%.2f", c.rms_ngf_deg[1]) +
       ", local " + core::format("%.2f", c.rms_local_deg) + ".\n\n**Verdict** (the rule stated before the data: NGF must "
       "beat the local rheology's RMS by a factor " + core::shortest(c.verdict_factor) + ", over at least " +
       std::to_string(StoppingComparison::verdict_angles) + " angles): " + c.verdict() + ".\n\n";
  if (!c.protocols.empty()) {
    r += "## The protocol's choices: brackets under other protocols\n\n"
         "At some of the angles the bisection was redone under another protocol (what it changes from the baseline's). "
         "The range is that of the shifts of h_stop both brackets allow (the variant's ends minus the baseline's). A "
         "repeat (only the seed differs: another random packing and base) shows the scatter a single bisection does "
         "not; a shift is resolved when the brackets do not overlap and, where 2 or more repeats give the "
         "packings' scatter (the standard deviation of the baseline's and the repeats' midpoints), it exceeds "
         "2 of its standard deviations.\n\n"
         "| protocol (what it changes) | theta | stops at / flows at (H/d) | baseline: stops / flows | midpoint shift | shifts allowed | "
         "resolved? | midpoint / NGF h_stop |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& g : c.protocols)
      for (const auto& x : g.rows)
        r += "| " + g.protocol + " | " + core::shortest(x.dem.theta_deg) + " | " + core::format("%.2f", x.dem.h_stops_d) + " / " +
             core::format("%.2f", x.dem.h_flows_d) + " | " + core::format("%.2f", x.base_h_stops_d) + " / " + core::format("%.2f", x.base_h_flows_d) + " | " +
             core::format("%+.2f", x.midpoint_shift_d) + " d | " + core::format("%+.2f", x.shift_lo_d) + " to " +
             core::format("%+.2f", x.shift_hi_d) + " d | " +
             (g.repeat()              ? std::string("a repeat: the packing's scatter")
              : x.resolved()          ? std::string("yes") + (x.packing_sd_d < 0 ? " (the packings' scatter not measured here)" :
                                                           " (beyond 2 x the packings' " + core::format("%.2f", x.packing_sd_d) + " d)")
              : x.within_scatter() && x.brackets_apart()
                  ? "no: within 2 x the packings' scatter (" + core::format("%.2f", x.packing_sd_d) + " d over " +
                        std::to_string(x.packing_draws) + " draws)"
                  : std::string("no")) + " | " +
             core::format("%.2f", x.midpoint_over_ngf) + " |\n";
    r += "\n";
    for (const auto& g : c.protocols)
      r += "With the brackets of \"" + g.protocol + "\" in place of the baseline's at their " + std::to_string(g.rows.size()) +
           " angle" + (g.rows.size() == 1 ? "" : "s") + ", the RMS theta residual (g' = 0) is " + core::format("%.2f", g.rms_ngf_deg) +
           " degrees (ratio local/NGF " + core::format("%.2f", c.rms_local_deg / std::max(g.rms_ngf_deg, 1e-300)) + ").\n";
    r += std::string("\nThe verdict ") +
         (c.verdict_holds_over_protocols() ? "is the same under every protocol measured" : "changes under a protocol measured") +
         " (the other angles keep the baseline's brackets).\n\n";
  }
  if (!c.steady.empty()) {
    r += "## Steady flows: g(z) and v(z) against NGF and the local rheology\n\n"
         "Each solved as ngf-pde-solve does with a zero base and a Neumann top (two nodes per layer), with g = 0 at the base's surface and g' = 0 at the top of its interval (1 d below "
         "the free surface), the DEM's mu(z) and P(z), the fit's mu(I) and the A above; the local profile is the local "
         "mu(I) solution for the same mu and P (Bagnold's), its velocity integrated from the same base velocity. "
         "g: RMS / mean of ln(g/g_dem) over the nodes from the interval's first layer up (the flagged layers near the base left out, as in ngf-compare); velocity: RMS of (v - v_dem)/max|v_dem|.\n\n"
         "| flow | nodes (2 per layer) | NGF ln g: RMS / bias | local ln g: RMS / bias | NGF velocity | local velocity | "
         "RMS ln g, NGF/local | NGF beats local by 2 (ln g)? |\n"
         "|---|---|---|---|---|---|---|---|\n";
    for (const auto& f : c.steady)
      r += "| " + f.flow + " | " + std::to_string(f.nodes) + " | " + core::format("%.3f", f.rms_ln_g_ngf) + " / " +
           core::format("%+.3f", f.bias_ln_g_ngf) + " | " + core::format("%.3f", f.rms_ln_g_local) + " / " +
           core::format("%+.3f", f.bias_ln_g_local) + " | " + core::format("%.3f", f.rms_v_ngf) + " | " +
           core::format("%.3f", f.rms_v_local) + " | " + core::format("%.2f", f.rms_ln_g_ngf / f.rms_ln_g_local) + " | " +
           (f.ngf_beats_local() ? "yes" : "no") + " |\n";
    r += "\n";
  }
  r += "The DEM values are brackets under the study's criterion, thickness convention and cell "
       "(studies/incline/README.md), not measurements with an error of their own; '(in)' marks an NGF h_stop inside "
       "the bracket.\n";
  return r;
}

std::string write_stopping_figure(const StoppingComparison& c, const std::string& dir) {
  const fs::path d(dir);
  io::FigureData pts("hstop_dem.dat", {"theta_deg", "H_mid_d", "H_half_d", "H_stops_d", "H_flows_d"},
                     "the DEM's brackets: theta, the midpoint and half width in H/d, the ends");
  for (const auto& r : c.rows)
    pts.add({r.dem.theta_deg, r.dem.midpoint_d(), r.dem.half_width_d(), r.dem.h_stops_d, r.dem.h_flows_d});
  io::FigureData cur("hstop_ngf.dat", {"H_d", "theta_zero_flux_deg", "theta_zero_fluidity_deg", "theta_local_deg"},
                     "NGF's theta_stop(H) for both surface conditions and the local rheology's, degrees");
  const double A = c.prediction.settings.A[0];
  // the axes around the data: from 1 degree below atan(mu_s) to 4 above the steepest angle, H to 1.5 times the thickest end
  double x_max = 20, y_max = 0;
  for (const auto& r : c.rows) x_max = std::max(x_max, 1.5 * r.dem.h_flows_d), y_max = std::max(y_max, r.dem.theta_deg + 4);
  const double y_min = std::floor(deg(std::atan(c.prediction.mu.mu_s))) - 1;
  for (double H = 0.5; H <= 40.0001; H += 0.1)
    cur.add({H, theta_stop_deg(c.prediction.mu, A, H, surfaces[0]), theta_stop_deg(c.prediction.mu, A, H, surfaces[1]),
             deg(std::atan(c.prediction.mu.mu_s))});
  io::FigureData var("hstop_variants.dat", {"theta_deg", "H_mid_d", "H_half_d"},
                     "the brackets under other protocols (a stricter criterion, a larger cell): theta, midpoint, half width");
  for (const auto& g : c.protocols)
    for (const auto& r : g.rows) var.add({r.dem.theta_deg, r.dem.midpoint_d(), r.dem.half_width_d()});
  io::write_text_output((d / pts.file()).string(), pts.text());
  io::write_text_output((d / cur.file()).string(), cur.text());
  if (!c.protocols.empty()) io::write_text_output((d / var.file()).string(), var.text());
  const std::string gp =
      std::string("# written by ngf-hstop; run: gnuplot hstop.gp (in this directory)\n") + io::figure_data_gnuplot_setup() +
      "set terminal pngcairo size 800,600 font ',11' noenhanced\nset output 'hstop.png'\nset grid\n"
      "set title 'stopping on a rough incline: DEM brackets, NGF (A = " + core::format("%.3f", A) + ") and the local rheology'\n"
      "set xlabel 'H / d'\nset ylabel 'theta [degrees]'\nset xrange [0:" + core::format("%.0f", x_max) + "]\nset yrange [" +
      core::format("%.1f", y_min) + ":" + core::format("%.1f", y_max) + "]\nset key top right\n"
      "plot '" + pts.file() + "' u " + pts.col("H_mid_d") + ":" + pts.col("theta_deg") + ":" + pts.col("H_half_d") +
      " w xerrorbars pt 7 ps 1.2 lc rgb 'black' t 'DEM: stops below, flows above', \\\n" +
      (c.protocols.empty() ? std::string()
                           : "  '" + var.file() + "' u " + var.col("H_mid_d") + ":" + var.col("theta_deg") + ":" + var.col("H_half_d") +
                                 " w xerrorbars pt 6 ps 1.5 lc rgb 'red' t 'DEM under other protocols', \\\n") +
      "  '" + cur.file() + "' u " + cur.col("H_d") + ":" + cur.col("theta_zero_flux_deg") +
      " w l lw 2 lc rgb 'blue' t \"NGF, g' = 0 at the surface (Kamrin & Henann)\", \\\n"
      "  '' u " + cur.col("H_d") + ":" + cur.col("theta_zero_fluidity_deg") + " w l lw 2 dt 2 lc rgb 'blue' t 'NGF, g = 0 at the surface', \\\n"
      "  '' u " + cur.col("H_d") + ":" + cur.col("theta_local_deg") + " w l lw 2 lc rgb 'gray40' t 'local mu(I): atan(mu_s)'\n";
  std::string gp_all = gp;
  if (!c.steady.empty()) {
    std::vector<io::FigureData> files;
    for (std::size_t i = 0; i < c.steady.size(); ++i) {
      const SteadyIncline& f = c.steady[i];
      io::FigureData p("steady_" + std::to_string(i) + ".dat", {"z_over_d", "g_dem", "g_ngf", "g_local", "v_dem", "v_ngf", "v_local"},
                       f.flow + ": at the PDE's nodes, g in 1/s, v in m/s");
      for (std::size_t k = 0; k < f.z_d.size(); ++k)
        p.add({f.z_d[k], f.g_dem[k], f.g_ngf[k], f.g_local[k], f.v_dem[k], f.v_ngf[k], f.v_local[k]});
      io::write_text_output((d / p.file()).string(), p.text());
      files.push_back(std::move(p));
    }
    gp_all += "set output 'incline_profiles.png'\nset terminal pngcairo size " + std::to_string(420 * files.size() + 100) +
              ",800 font ',10' noenhanced\nset multiplot layout 2," + std::to_string(files.size()) +
              " title 'steady inclines: DEM (points), NGF (line), local mu(I) (dashed)'\nset autoscale\nset key top left\n";
    for (int row = 0; row < 2; ++row)
      for (std::size_t i = 0; i < files.size(); ++i) {
        const io::FigureData& p = files[i];
        const std::string a = row == 0 ? "g_" : "v_";
        gp_all += "set title '" + c.steady[i].flow + "'\nset xlabel 'z / d'\nset ylabel '" +
                  (row == 0 ? std::string("g [1/s]") : std::string("v_x [m/s]")) + "'\nplot '" + p.file() + "' u " +
                  p.col("z_over_d") + ":" + p.col(a + "dem") + " w p pt 7 lc rgb 'black' t 'DEM', '' u " + p.col("z_over_d") +
                  ":" + p.col(a + "ngf") + " w l lw 2 lc rgb 'blue' t 'NGF', '' u " + p.col("z_over_d") + ":" + p.col(a + "local") +
                  " w l lw 2 dt 2 lc rgb 'gray40' t 'local'\n";
      }
    gp_all += "unset multiplot\n";
  }
  io::write_text_output((d / "hstop.gp").string(), gp_all);
  const int rc = core::run_program({"gnuplot", "hstop.gp"}, d.string(), (d / "gnuplot.log").string());
  if (rc == 127) throw core::IoError(dir + ": gnuplot could not be started (is it installed?)");
  for (const char* png : {"hstop.png", "incline_profiles.png"}) {
    if (std::string(png) != "hstop.png" && c.steady.empty()) continue;
    if (rc != 0 || !fs::exists(d / png) || fs::file_size(d / png) == 0)
      throw core::IoError(dir + ": gnuplot failed with status " + std::to_string(rc) + " (" + (d / "gnuplot.log").string() + ")");
  }
  return (d / "hstop.png").string();
}

void run_hstop(const HstopOptions& opt, const core::Provenance& prov) {
  std::vector<std::string> inputs{opt.parameters};
  if (!opt.headline.empty()) inputs.push_back(opt.headline);
  if (!opt.systematics.empty()) inputs.push_back(opt.systematics);
  inputs.insert(inputs.end(), opt.measured.begin(), opt.measured.end());
  inputs.insert(inputs.end(), opt.steady.begin(), opt.steady.end());
  inputs.insert(inputs.end(), opt.variants.begin(), opt.variants.end());
  std::vector<std::string> outputs_named{opt.output};
  if (!opt.report.empty()) outputs_named.push_back(opt.report);
  std::vector<io::RunFiles::Directory> dirs;
  if (!opt.figures.empty()) dirs.push_back({opt.figures, {".dat", ".gp", ".png", ".log"}});
  io::refuse_outputs_onto_inputs({inputs, outputs_named, dirs});
  const io::ParameterFile pf = io::read_parameters(opt.parameters);
  const rheology::MuI mu = rheology::mu_i_from(pf);
  const auto cov = rheology::mu_i_covariance_from(pf);
  // A: given, else the headline's A_<family>
  HstopSettings st = opt;
  std::string A_source = "given";
  std::vector<std::pair<std::string, double>> other_A;
  if (!opt.headline.empty()) {
    if (!st.A.empty()) throw core::UsageError("A given twice: by value and by a headline");
    const io::HeadlineFile h = io::read_headline(opt.headline);
    const std::string name = io::headline_A(opt.A_family);
    const io::Parameter* a = nullptr;
    for (const auto& p : h.table.parameters)
      if (p.name == name) a = &p;
    if (!a) throw core::InputError(opt.headline + ": no " + name + " (the families with an A: planar, gravity, chute, all)");
    st.A = {a->value};
    st.A_se = a->standard_error;
    A_source = name + " of " + opt.headline;
    for (const char* fam : {"planar", "gravity", "chute", "all"}) {
      const std::string other = io::headline_A(fam);
      if (other == name) continue;
      for (const auto& p : h.table.parameters)
        if (p.name == other) other_A.emplace_back(other, p.value);
    }
  }
  if (opt.measured.empty()) {
    if (opt.report.size() || opt.figures.size()) throw core::UsageError("a report or figures need measured brackets");
    HstopPrediction p = predict_stopping_heights(mu, cov, st);
    p.parameters_source = pf.source;
    io::write_table(opt.output, hstop_table(p), prov);
    return;
  }
  if (st.A.size() != 1) throw core::UsageError("the comparison takes one A (" + std::to_string(st.A.size()) + " given)");
  if (!opt.theta_deg.empty()) throw core::UsageError("the comparison's angles are the measured ones: give no angles");
  std::vector<io::StoppingBracket> brackets;
  for (const auto& m : opt.measured) brackets.push_back(io::read_stopping_bracket(m));
  // A's systematic error: the spread over the analysis variants of the headline's A_<family>
  double A_spread = 0;
  std::string spread_source;
  if (!opt.systematics.empty()) {
    if (opt.headline.empty()) throw core::UsageError("A's systematic spread is that of a headline's A: give the headline too");
    const io::SystematicsTable sy = io::read_systematics(opt.systematics);
    const std::string name = io::headline_A(opt.A_family);
    const io::SystematicsEntry* e = sy.find(name);
    if (!e) throw core::InputError(sy.source + ": no " + name + " in every variant");
    A_spread = e->spread_rms;
    spread_source = "spread_rms of " + name + " over " + std::to_string(sy.variants.size()) + " variants, " + sy.source;
  }
  StoppingComparison c = compare_stopping(mu, cov, st.A[0], st.A_se, std::move(brackets), A_spread);
  c.A_spread_source = spread_source;
  c.prediction.parameters_source = pf.source;
  c.A_source = A_source;
  c.other_A = other_A;
  std::vector<io::StoppingBracket> variants;
  for (const auto& v : opt.variants) variants.push_back(io::read_stopping_bracket(v));
  compare_protocol_variants(c, std::move(variants));
  for (const auto& f : opt.steady) c.steady.push_back(compare_steady_incline(solve_steady_incline(io::read_profile(f), pf, st.A[0])));
  io::OutputSet outputs;  // the table, report and figure together or none
  std::string report = stopping_report(c);
  if (!opt.figures.empty()) {
    const std::string staging = outputs.stage_directory(opt.figures);
    write_stopping_figure(c, staging);
    report += "\nFigure: `" + (fs::path(opt.figures) / "hstop.png").string() + "` (theta against H/d).\n";
  }
  io::write_table(opt.output, stopping_table(c), prov);
  if (!opt.report.empty()) io::write_text_output(opt.report, report);
  outputs.commit();
}

}  // namespace ngf::tools

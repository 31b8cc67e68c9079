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
#include "study/incline_friction.hpp"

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
constexpr const auto& surfaces = pde::surface_conditions;
double theta_stop_deg(const rheology::MuI& m, double A, double H_d, pde::SurfaceCondition s) { return pde::stopping_angle_deg(m, A, H_d, s); }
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

std::string StoppingComparison::verdict() const {
  const std::string ratio = core::format("%.2f", rms_local_deg / std::max(rms_ngf_deg[0], 1e-300));
  if (!verdict_given())
    return "none yet: " + std::to_string(rows.size()) + " angle" + (rows.size() == 1 ? "" : "s") + " measured, " +
           std::to_string(verdict_angles) + " needed (the RMS ratio local/NGF so far: " + ratio + ")";
  return std::string(ngf_beats_local() ? "NGF beats" : "NGF does not beat") + " the local rheology by the factor " +
         core::shortest(verdict_factor) + " asked, in the RMS theta residual (g' = 0 at the surface, Kamrin & Henann's "
         "condition): ratio local/NGF " + ratio;
}

void compare_under_tau_over_p(StoppingComparison& c, const rheology::MuI& mu, double A, const std::vector<double>& ratios) {
  if (ratios.empty()) return;
  StoppingComparison::TauOverP t;
  t.ratios = ratios;
  double s = 0, s2 = 0;
  for (double x : ratios) s += x, s2 += x * x;
  const double n = static_cast<double>(ratios.size());
  t.ratio = s / n;
  t.ratio_spread = ratios.size() > 1 ? std::sqrt(std::max(0.0, (s2 - n * t.ratio * t.ratio) / (n - 1))) : 0;
  // the angles under a ratio: NGF's at each H_mid, and the local rheology's
  auto rms = [&](double ratio, double& ngf, double& local, std::vector<double>* thetas) {
    double sn = 0, sl = 0;
    const double loc = deg(std::atan(mu.mu_s / ratio));
    for (const auto& r : c.rows) {
      const double th = deg(std::atan(pde::stopping_friction(mu, A, 1, r.dem.midpoint_d(), surfaces[0]) / ratio));
      if (thetas) thetas->push_back(th);
      sn += std::pow(th - r.dem.theta_deg, 2);
      sl += std::pow(loc - r.dem.theta_deg, 2);
    }
    ngf = std::sqrt(sn / static_cast<double>(c.rows.size()));
    local = std::sqrt(sl / static_cast<double>(c.rows.size()));
    return loc;
  };
  t.local_theta_deg = rms(t.ratio, t.rms_ngf_deg, t.rms_local_deg, &t.ngf_theta_deg);
  for (int j = 0; j < 2; ++j) rms(t.ratio + (j ? t.ratio_spread : -t.ratio_spread), t.rms_ngf_at_spread_deg[j], t.rms_local_at_spread_deg[j], nullptr);
  c.tau_over_p = t;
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
    const io::Parameter a = io::headline_A_of(h, opt.A_family);
    st.A = {a.value};
    st.A_se = a.standard_error;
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
  std::vector<double> ratios;  // (tau/P)/tan theta of each steady incline (issue 47)
  for (const auto& f : opt.steady) {
    const io::ProfileFile p = io::read_profile(f);
    io::require_planar(p, "an incline's steady layer");
    ratios.push_back(study::friction_over_slope(p).mean);
    c.steady.push_back(compare_steady_incline(solve_steady_incline(p, pf, st.A[0])));
    c.steady_zero.push_back(compare_steady_incline(solve_steady_incline(p, pf, st.A[0], pde::SurfaceCondition::zero_fluidity)));
  }
  if (!c.steady.empty()) {  // the surface condition the steady inclines select, by their top band
    std::vector<std::array<double, 2>> band;
    for (std::size_t i = 0; i < c.steady.size(); ++i) band.push_back({c.steady[i].rms_ln_g_band, c.steady_zero[i].rms_ln_g_band});
    c.surface_choice = study::choose_surface(band);
  }
  compare_under_tau_over_p(c, mu, st.A[0], ratios);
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

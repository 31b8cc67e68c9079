// ngf-study long-status: where the long runs stand against issue 14's targets, from the plan that
// scripts/long-status.sh writes (the profiles it made, the fits on them); Markdown on stdout. The numbers
// are study/long_status.hpp's, the text is made here.
#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"
#include "io/chain_ledger.hpp"
#include "rheology/laws.hpp"
#include "study/long_status.hpp"
#include "tools/study_command.hpp"

namespace ngf::tools {

namespace {
using core::format;
std::string opt(const std::optional<double>& v, const char* spec) { return v ? format(spec, *v) : std::string("-"); }
// a small bound as the targets state it: 1.5e-3, 2e-3
std::string sci(double x) {
  std::string e = format("%.1e", x);
  const auto p = e.find("e-0");
  if (p != std::string::npos) e.erase(p + 2, 1);
  const auto z = e.find(".0e");
  if (z != std::string::npos) e.erase(z, 2);
  return e;
}
std::string met(bool m) { return m ? "met" : "not yet"; }

std::string status_row(const study::FlowStatus& s) {
  std::string st = "-";
  if (s.phi_drift) {
    st = std::to_string(s.phi_drift->resolved) + " of " + std::to_string(s.phi_drift->layers);
    if (s.creeping_phi_drift && s.creeping_phi_drift->layers > 0)
      st += "; creeping " + format("%+.4f", s.creeping_phi_drift->mean_shift) + " (" + std::to_string(s.creeping_phi_drift->resolved) +
            " of " + std::to_string(s.creeping_phi_drift->layers) + ")";
  }
  return "| " + s.flow + " | " + s.scale + " | " + s.kappa + " | " + format("%.3g", s.window_d_over_V0) + " | " +
         std::to_string(s.unflagged) + " | " + format("%.3g", s.span_d) + " | " + opt(s.lowest_I, "%.2g") + " | " +
         opt(s.highest_phi, "%.3f") + " | " + (s.equilibrium_passes ? "passes" : "fails") + " (zz " +
         format("%.1f", 100 * s.equilibrium_zz_rms_rel) + " %, xz " + format("%.1f", 100 * s.equilibrium_xz_rms_rel) + " %) | " + st +
         " |\n";
}
std::string range(double a, double b) {
  return format("%.3g", a) == format("%.3g", b) ? format("%.3g", a) : format("%.3g", a) + "–" + format("%.3g", b);
}
std::string half_zero(const io::ParameterFile& h) {
  const io::Parameter* z = h.find(io::param::F_zero_phi);
  std::string s = z ? format("%.4f", z->value) + " ± " + format("%.4f", z->standard_error) : std::string("none");
  if (h.meta.has("F_w_bound")) s += " (w at its bound 0: a corner)";
  return s;
}
const io::Parameter& need(const io::ParameterFile& p, const std::string& name) {
  const io::Parameter* x = p.find(name);
  if (!x) throw core::InputError(p.source + ": no parameter '" + name + "'");
  return *x;
}
}  // namespace

std::string run_study_long_status(const std::string& plan_path) {
  const io::StudyPlan plan = io::read_study_plan(plan_path);
  if (plan.status_parameters.empty()) throw core::InputError(plan.source + ": no status_fit row");
  std::vector<study::FlowStatus> rows;
  std::vector<study::LongFlow> longs;
  for (const auto& f : plan.status_flows) {
    rows.push_back(study::flow_status(io::read_profile(f.profile), f.scale));
    if (f.scale == "long")
      longs.push_back({rows.back(), study::flow_status(io::read_profile(f.small_profile), "small"), io::read_ledger(f.ledger).cpu_s / 3600});
  }
  std::string md = "| flow | scale | κ | window (d/V0) | unflagged layers | unflagged span (d) | lowest I | highest Φs | equilibrium (RMS) | "
                   "Φs drift: unflagged layers > 3σ; creeping zone's mean shift |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) md += status_row(r);
  md += "\nWhat the long scale buys (the long chains against the same flows at the small scale; CPU from their ledgers):\n\n"
        "| family | long flows | CPU h | window (d/V0), small → long | unflagged layers, small → long | lowest unflagged I | highest "
        "unflagged Φs |\n|---|---|---|---|---|---|---|\n";
  double cpu = 0;
  for (const auto& g : study::family_gains(longs)) {
    md += "| " + g.family + " | " + std::to_string(g.flows) + " | " + format("%.2f", g.cpu_h) + " | " +
          range(g.window_small_lo, g.window_small_hi) + " → " + range(g.window_long_lo, g.window_long_hi) + " | " +
          std::to_string(g.layers_small) + " → " + std::to_string(g.layers_long) + " | " + opt(g.lowest_I_small, "%.2g") + " → " +
          opt(g.lowest_I_long, "%.2g") + " | " + opt(g.highest_phi_small, "%.3f") + " → " + opt(g.highest_phi_long, "%.3f") + " |\n";
    cpu += g.cpu_h;
  }
  md += "| all | " + std::to_string(longs.size()) + " | " + format("%.2f", cpu) + " | | | | |\n";

  const io::ParameterFile params = io::read_parameters(plan.status_parameters);
  const study::Targets t = study::targets(rows, io::read_table(plan.status_collapse));
  md += "\nTargets (issue 14), from the profiles above and `ngf-fit` on them (" + std::to_string(longs.size()) + " of " +
        std::to_string(rows.size()) + " flows long):\n";
  std::string names;
  for (const auto& n : t.without_unflagged) names += (names.empty() ? "" : ", ") + n;
  md += "- every flow has unflagged layers: " + std::to_string(t.without_unflagged.size()) + " without (" +
        (names.empty() ? "none" : names) + "): " + met(t.without_unflagged.empty()) + "\n";
  for (const auto& c : t.chutes)
    md += "- " + c.flow + ": " + std::to_string(c.layers) + " unflagged layers (>= " + std::to_string(study::chute_min_layers) +
          "), lowest I " + opt(c.lowest_I, "%.2g") + " (<= " + sci(study::chute_max_lowest_I) + "): " + met(c.met) + "\n";
  for (const auto& g : t.gravity)
    md += "- " + g.flow + ": unflagged span " + format("%.3g", g.span_d) + " d (>= " + format("%g", study::gravity_min_span_d) +
          "): " + met(g.met) + "\n";
  md += "- the gravity family's lowest unflagged I: " + opt(t.gravity_lowest_I, "%.2g") + " (<= " +
        sci(study::gravity_max_lowest_I) + "): " + met(t.gravity_lowest_I && *t.gravity_lowest_I <= study::gravity_max_lowest_I) + "\n";
  md += "- F(Φ) points with Φs ≥ " + format("%g", study::dense_points_phi) + ": " + std::to_string(t.dense_points) +
        ", of them with g·d/δv ≤ " + format("%g", study::dense_points_slow_gn) + ": " + std::to_string(t.dense_slow_points) +
        " (>= " + std::to_string(study::dense_points_min) + "): " + met(t.dense_slow_points >= study::dense_points_min) + "\n";
  const io::Parameter& zero = need(params, io::param::F_zero_phi);
  const std::string paper_zero = format("%.4f", rheology::paper_hyperbola.zero());
  const io::Parameter* beyond = params.find("F_zero_beyond_data");
  if (beyond && beyond->value == 1) {  // a zero beyond the densest point is extrapolated: a bound, not a measurement
    const io::Parameter& densest = need(params, "F_densest_phi");
    const io::Parameter& at = need(params, "F_at_densest_phi");
    md += "- F = 0 at Φ = " + format("%.4f", zero.value) + " ± " + format("%.4f", zero.standard_error) +
          ", the fit's extrapolation beyond the data: the densest unflagged Φs is " + format("%.4f", densest.value) +
          ", where g·d/δv is still " + format("%.3f", at.value) + " ± " + format("%.3f", at.standard_error) + ", so the zero is a bound (> " +
          format("%.4f", densest.value) + "), not a measurement (the paper's curve: " + paper_zero + ")\n";
  } else {
    md += "- F = 0 at Φ = " + format("%.4f", zero.value) + " ± " + format("%.4f", zero.standard_error) + ", inside the data (the paper's curve: " +
          paper_zero + ")\n";
  }
  if (!plan.status_halves.empty()) {
    md += "- F = 0 from each half of the long windows:";
    for (std::size_t k = 0; k < plan.status_halves.size(); ++k)
      md += std::string(k ? "," : "") + " " + half_zero(io::read_parameters(plan.status_halves[k].parameters)) + " (" +
            plan.status_halves[k].label + ")";
    md += "\n";
  }
  const io::Parameter &mus = need(params, io::param::mu_s), &mu2 = need(params, io::param::mu_2), &b = need(params, io::param::b);
  const auto& paper = rheology::paper_mu_i;
  const double db = std::fabs(b.value - paper.b());
  md += "- μ(I): μs = " + format("%.4f", mus.value) + " ± " + format("%.4f", mus.standard_error) + " (" + format("%.4g", paper.mu_s) +
        "), μ2 = " + format("%.3f", mu2.value) + " ± " + format("%.3f", mu2.standard_error) + " (" + format("%.4g", paper.mu_2()) +
        "), b = " + format("%.3f", b.value) + " ± " + format("%.3f", b.standard_error) + " (" + format("%.4g", paper.b()) + "): |b − " +
        format("%.4g", paper.b()) + "| = " + format("%.3f", db) + " " + (db <= 0.1 ? "(within 0.1)" : "(more than 0.1: see the b measurement)") +
        "\n";
  // b without the form (ngf-fit: the weighted line through the mu(I) points with small I)
  if (const io::Parameter* slope = params.find("mu_small_I_slope")) {
    const std::string* pts = params.meta.find("mu_small_I_points");
    md += "- b measured without the form, the slope of μ(I) through the " + (pts ? *pts : std::string("?")) + " points: " +
          format("%.2f", slope->value) + " ± " + format("%.2f", slope->standard_error) + " (" + format("%.4g", paper.b()) + ")\n";
  } else {
    md += "- b measured without the form: fewer than 3 μ(I) points with I <= 0.015\n";
  }
  md += "\n(`" + plan.status_report + "` has the fits, each μ(I) point against the fit and the paper, and which points each fit left out and why.)\n";
  return md;
}

}  // namespace ngf::tools

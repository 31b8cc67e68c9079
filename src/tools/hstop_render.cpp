// ngf-hstop's renderers: the prediction's and the comparison's tables, the Markdown report and the figure.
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
double deg(double r) { return r * 180 / std::numbers::pi; }
constexpr const auto& surfaces = pde::surface_conditions;
double theta_stop_deg(const rheology::MuI& m, double A, double H_d, pde::SurfaceCondition s) { return pde::stopping_angle_deg(m, A, H_d, s); }
}  // namespace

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
    const double v[] = {r.theta_deg, std::tan(r.theta_deg * std::numbers::pi / 180), r.A, r.h_flux_d, r.h_flux_se_d, r.h_fluidity_d, r.h_fluidity_se_d};
    for (std::size_t c = 0; c < t.columns.size(); ++c) t.data[c].push_back(v[c]);
    t.row_line.push_back(0);
  }
  return t;
}

io::Table stopping_table(const StoppingComparison& c) {
  io::Table t = hstop_table(c.prediction);
  t.meta.set("A_from", c.A_source);
  t.meta.set("rms_theta_residual_zero_flux_deg", core::format("%.4f", c.rms_ngf_deg[0]));      // not key: a result
  t.meta.set("rms_theta_residual_zero_fluidity_deg", core::format("%.4f", c.rms_ngf_deg[1]));  // not key: a result
  t.meta.set("rms_theta_residual_local_deg", core::format("%.4f", c.rms_local_deg));           // not key: a result
  t.meta.set("verdict", c.verdict());
  if (c.tau_over_p) {  // not key: results (issue 47: the prediction under the calibration's mu, tau/P)
    const auto& q = *c.tau_over_p;
    t.meta.set("tau_over_P_per_tan_theta", core::format("%.4f", q.ratio) + " +- " + core::format("%.4f", q.ratio_spread) + " (the steady inclines' spread)");
    t.meta.set("rms_theta_residual_tau_over_P_deg", core::format("%.4f", q.rms_ngf_deg));
    t.meta.set("rms_theta_residual_local_tau_over_P_deg", core::format("%.4f", q.rms_local_deg));
    t.meta.set("verdict_tau_over_P", std::string(q.beats(c.verdict_factor) ? "NGF beats" : "NGF does not beat") + " the local rheology by the factor " +
                                         core::shortest(c.verdict_factor) + ": ratio local/NGF " + core::format("%.2f", q.rms_local_deg / std::max(q.rms_ngf_deg, 1e-300)) +
                                         (q.holds_over_spread(c.verdict_factor) ? " (the same across the ratio's spread)" : " (changes within the ratio's spread)"));
  }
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
  if (c.surface_choice) {  // not key: results
    t.meta.set("surface_condition_selected", c.surface_choice->selected ? "g = 0 at the free surface" : "g' = 0");
    t.meta.set("surface_condition_decisive", c.surface_choice->decisive ? "yes" : "no");
    t.meta.set("surface_band_rms_ln_g", core::format("%.4f", c.surface_choice->mean_band_rms[0]) + " (g' = 0) " +
                                            core::format("%.4f", c.surface_choice->mean_band_rms[1]) + " (g = 0)");
  }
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

// the prediction under the calibration's mu, tau/P (issue 47)
std::string tau_over_p_report(const StoppingComparison& c) {
  std::string r;
  const auto& t = *c.tau_over_p;
  r += "## Under the calibration's mu (tau/P, issue 47)\n\nThe prediction above takes mu = tan(theta). The mu of the "
       "calibration, and of the steady comparison below, is tau/P from the deviator: on the steady inclines' unflagged layers "
       "(tau/P)/tan(theta) = ";
  for (std::size_t i = 0; i < t.ratios.size(); ++i) r += (i ? ", " : "") + core::format("%.3f", t.ratios[i]);
  r += " (mean " + core::format("%.3f", t.ratio) + ", spread " + core::format("%.3f", t.ratio_spread) +
       "). With mu = " + core::format("%.3f", t.ratio) + " tan(theta) a layer of H stops below theta = atan(mu_stop(H)/" +
       core::format("%.3f", t.ratio) + ") and the local rheology's angle is " + core::format("%.2f", t.local_theta_deg) +
       " degrees.\n\n| theta | DEM H_mid (d) | theta_stop(H_mid): NGF g' = 0, tau/P | local, tau/P |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < c.rows.size(); ++i)
    r += "| " + core::shortest(c.rows[i].dem.theta_deg) + " | " + core::format("%.2f", c.rows[i].dem.midpoint_d()) + " | " +
         core::format("%.2f", t.ngf_theta_deg[i]) + " | " + core::format("%.2f", t.local_theta_deg) + " |\n";
  r += "\nRMS theta residual: NGF " + core::format("%.2f", t.rms_ngf_deg) + ", local " + core::format("%.2f", t.rms_local_deg) +
       " degrees (ratio local/NGF " + core::format("%.2f", t.rms_local_deg / std::max(t.rms_ngf_deg, 1e-300)) + "; at the ratio's "
       "ends " + core::format("%.2f", t.rms_local_at_spread_deg[0] / std::max(t.rms_ngf_at_spread_deg[0], 1e-300)) + " and " +
       core::format("%.2f", t.rms_local_at_spread_deg[1] / std::max(t.rms_ngf_at_spread_deg[1], 1e-300)) + "). **Verdict under tau/P** "
       "(the same rule): NGF " + (t.beats(c.verdict_factor) ? "beats" : "does not beat") + " the local rheology by the factor " +
       core::shortest(c.verdict_factor) + (t.holds_over_spread(c.verdict_factor) ? ", across the ratio's spread" : "; the verdict changes within the ratio's spread") +
       ".\n\n";
  return r;
}

namespace {
// which free-surface condition the steady inclines select, and the verdict under each
std::string surface_section(const StoppingComparison& c) {
  if (!c.surface_choice || c.steady_zero.size() != c.steady.size()) return "";
  const study::SurfaceChoice& s = *c.surface_choice;
  const char* name[2] = {"g' = 0", "g = 0"};
  std::string r =
      "## The surface condition the steady inclines select\n\n"
      "The same inclines solved again with g = 0 at the free surface (its mean height, a node added there) instead of "
      "g' = 0 at the top of the interval, everything else the same (the calibration's mu(I) and A, nothing refitted). "
      "The rule, fixed before these numbers: the condition with the smaller mean, over the inclines, of the RMS "
      "ln(g_pde/g_dem) over the compared nodes within " + core::shortest(study::surface_band_d) +
      " d of the highest is selected, decisively when it beats the other by the factor " + core::shortest(stats::beat_factor) +
      " (else a lean). The stopping brackets take no part in it. (g' = 0 is the condition fixed before the data; that it is "
      "Kamrin & Henann's is our reading, their paper's text was not available to us.)\n\n"
      "| flow | nodes in the band | band RMS ln g, g' = 0 | band RMS ln g, g = 0 | whole RMS ln g, g' = 0 | whole RMS ln g, g = 0 |\n"
      "|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < c.steady.size(); ++i) {
    const SteadyIncline &a = c.steady[i], &b = c.steady_zero[i];
    r += "| " + a.flow + " | " + std::to_string(a.band_nodes) + " | " + core::format("%.3f", a.rms_ln_g_band) + " | " +
         core::format("%.3f", b.rms_ln_g_band) + " | " + core::format("%.3f", a.rms_ln_g_ngf) + " | " + core::format("%.3f", b.rms_ln_g_ngf) + " |\n";
  }
  r += "\nMean band RMS: " + core::format("%.3f", s.mean_band_rms[0]) + " under g' = 0, " + core::format("%.3f", s.mean_band_rms[1]) +
       " under g = 0: the steady data select **" + name[s.selected] + "** (" + (s.decisive ? "decisively" : "a lean, not by the factor") +
       "). The h_stop verdict under each: RMS theta residual " + core::format("%.2f", c.rms_ngf_deg[0]) + " degrees under g' = 0 (ratio "
       "local/NGF " + core::format("%.2f", c.rms_local_deg / std::max(c.rms_ngf_deg[0], 1e-300)) + "), " +
       core::format("%.2f", c.rms_ngf_deg[1]) + " under g = 0 (ratio " + core::format("%.2f", c.rms_local_deg / std::max(c.rms_ngf_deg[1], 1e-300)) +
       "); under the selected condition NGF " + (c.ngf_beats_local_at(c.rms_ngf_deg[s.selected]) ? "beats" : "does not beat") +
       " the local rheology by the factor asked (these in tan theta" +
       (c.tau_over_p && s.selected == 0
            ? std::string("; under the calibration's tau/P the ratio is ") +
                  core::format("%.2f", c.tau_over_p->rms_local_deg / std::max(c.tau_over_p->rms_ngf_deg, 1e-300)) + ", and NGF " +
                  (c.tau_over_p->beats(c.verdict_factor) ? "beats" : "does not beat") + " it there either"
            : std::string()) +
       ").\n\n";
  return r;
}
}  // namespace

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
  if (c.tau_over_p) r += tau_over_p_report(c);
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
    r += "\n" + surface_section(c);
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
      "plot '" + pts.file() + "' u " + pts.col("H_mid_d") + ":" + pts.col("theta_deg") + ":" + pts.col("H_half_d") +  // (columns, not key)
      " w xerrorbars pt 7 ps 1.2 lc rgb 'black' t 'DEM: stops below, flows above', \\\n" +
      (c.protocols.empty() ? std::string()
                           : "  '" + var.file() + "' u " + var.col("H_mid_d") + ":" + var.col("theta_deg") + ":" + var.col("H_half_d") +  // (columns, not key)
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

}  // namespace ngf::tools

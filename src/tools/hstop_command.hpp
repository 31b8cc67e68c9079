#pragma once
// ngf-hstop's job as a library call: the stopping height h_stop(theta) that NGF predicts for a layer on
// a rough incline (pde/stopping.hpp) from a fitted mu(I) (ngf-fit's parameter file) and an amplitude A,
// with nothing refitted; its standard error from mu(I)'s covariance and A's standard error (taken as
// independent of mu(I)); for each surface condition of the linearised problem.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "stats/beats.hpp"
#include "study/surface_condition.hpp"

#include "core/provenance.hpp"
#include "io/parameters.hpp"
#include "io/pde_format.hpp"
#include "io/profile_format.hpp"
#include "io/stopping_brackets.hpp"
#include "io/table.hpp"
#include "pde/stopping.hpp"
#include "rheology/laws.hpp"

namespace ngf::tools {

struct HstopSettings {
  std::vector<double> theta_deg;  // each strictly between atan(mu_s) and atan(mu_2)
  std::vector<double> A;          // amplitudes to predict with (a row per angle and A)
  double A_se = 0;                // A's standard error (statistical), for the propagated error
};

struct HstopOptions : HstopSettings {
  std::string parameters;
  std::string output = "-";
  // the comparison with measured brackets (studies/incline/hstop.sh): A from a headline of ngf-compare
  // (A_<family> and its standard error) unless given; angles from the brackets unless given
  std::vector<std::string> measured;
  std::string headline, A_family = "all";
  std::string systematics;  // ngf-systematics' table: A_<family>'s spread over the analysis variants
  std::string report, figures;
  std::vector<std::string> steady;  // ngf-average profiles of steady inclines (with --measured)
  // brackets at measured angles under another protocol (a stricter criterion, a larger cell)
  std::vector<std::string> variants;
};

struct HstopRow {
  double theta_deg = 0, A = 0;
  // per surface condition (zero_flux, zero_fluidity): h_stop / d and its standard error
  double h_flux_d = 0, h_flux_se_d = 0, h_fluidity_d = 0, h_fluidity_se_d = 0;
};

struct HstopPrediction {
  rheology::MuI mu;
  std::string parameters_source;
  HstopSettings settings;
  std::vector<HstopRow> rows;
};

// Throws InputError for an angle at or below atan(mu_s) (every layer stops: no h_stop) or at or above
// atan(mu_2) (none does).
HstopPrediction predict_stopping_heights(const rheology::MuI& mu, const std::vector<std::vector<double>>& mu_covariance,
                                         const HstopSettings& settings);

io::Table hstop_table(const HstopPrediction& p);

// The measured stopping heights against NGF's prediction and the local rheology's, in the form of
// Silbert's and Pouliquen's plots (theta against H/d): at each measured angle the bracket's midpoint
// H_mid; NGF's theta_stop(H_mid) for each surface condition (its standard error from mu(I)'s
// covariance and A's, and the bracket's half width carried through theta_stop(H)); the local
// rheology's theta_stop = atan(mu_s) at every H. Residuals in degrees, theta_stop(H_mid) - theta; the
// verdict compares their RMS over the angles: NGF (g' = 0 at the surface, Kamrin & Henann's condition)
// beats the local rheology when its RMS is below 1/verdict_factor of the local one.
struct StoppingRow {
  io::StoppingBracket dem;
  double ngf_h_d[2] = {0, 0}, ngf_h_se_d[2] = {0, 0};       // per surface condition (zero_flux, zero_fluidity)
  double ngf_theta_deg[2] = {0, 0}, ngf_theta_se_deg[2] = {0, 0}, ngf_theta_bracket_deg[2] = {0, 0};
  double local_theta_deg = 0;
  bool in_bracket[2] = {false, false};  // NGF's h_stop at theta lies between the bracket's ends
  // the bracket's midpoint over NGF's h_stop (g' = 0), and the A that would put that h_stop at the
  // midpoint (h_stop is proportional to A): how far the prediction is off, in the prediction's terms
  double midpoint_over_ngf = 0, A_at_midpoint = 0;
};
// A steady incline's profile against NGF and the local rheology: an ngf-pde-solve output made with g = 0
// at the base and g' = 0 at the top (--bottom zero --top neumann). g: RMS and mean of ln(g/g_dem) over
// the nodes from the interval's first layer up; velocity: RMS of (v - v_dem)/max|v_dem|, the local one (Bagnold's profile for
// the DEM's mu and P) integrated from the same base velocity. NGF beats the local rheology on this flow
// when its RMS ln g is below half the local one.
struct SteadyIncline {
  std::string flow, source;
  pde::SurfaceCondition surface = pde::SurfaceCondition::zero_flux;  // the top's: g' = 0 (Neumann) or g = 0 at the free surface
  double A = 0;
  // the top band (study::surface_band_d below the highest compared node): RMS ln(g/g_dem) there, and its nodes
  double rms_ln_g_band = 0;
  std::size_t band_nodes = 0;
  std::size_t nodes = 0;
  double rms_ln_g_ngf = 0, bias_ln_g_ngf = 0, rms_ln_g_local = 0, bias_ln_g_local = 0;
  double rms_v_ngf = 0, rms_v_local = 0;
  std::vector<double> z_d, g_dem, g_ngf, g_local, v_dem, v_ngf, v_local;  // at the nodes, SI
  bool ngf_beats_local() const { return stats::beats(rms_ln_g_ngf, rms_ln_g_local); }
};
// Throws InputError naming the file when it was not solved with an incline's conditions (a zero base; a
// Neumann top or g = 0 at the free surface).
SteadyIncline compare_steady_incline(const io::PdeFile& pde);
// An incline's profile (ngf-average, free surface) solved with those conditions, this A and mu(I) from
// the parameters (as ngf-pde-solve --bottom zero --top neumann --refine 2), as its PDE file; throws
// InputError when the profile has no free surface.
io::PdeFile solve_steady_incline(const io::ProfileFile& profile, const io::ParameterFile& parameters, double A,
                                 pde::SurfaceCondition surface = pde::SurfaceCondition::zero_flux);

// A bracket at one of the baseline's angles under another protocol (the "# stopped: " line says which):
// its midpoint's shift from the baseline's, the range of shifts of h_stop both brackets allow
// [stops - base flows, flows - base stops], and NGF's theta residual at its midpoint. A repeat (only the
// seed differs: another packing and base) measures the scatter a single bisection does not show: with 2 or
// more repeats at an angle, packing_sd_d is the standard deviation of the midpoints of the baseline and
// the repeats there (< 0: fewer repeats). Another protocol's shift is resolved when the brackets do not
// overlap and, where that scatter is known, the shift exceeds 2 of its standard deviations.
struct VariantRow {
  io::StoppingBracket dem;
  double base_h_stops_d = 0, base_h_flows_d = 0, midpoint_shift_d = 0, shift_lo_d = 0, shift_hi_d = 0;
  double midpoint_over_ngf = 0, ngf_theta_deg = 0;
  double packing_sd_d = -1;
  int packing_draws = 0;  // the baseline and the repeats behind packing_sd_d
  bool brackets_apart() const { return shift_lo_d > 0 || shift_hi_d < 0; }
  bool within_scatter() const { return packing_sd_d >= 0 && std::abs(midpoint_shift_d) <= 2 * packing_sd_d; }
  bool resolved() const { return brackets_apart() && !within_scatter(); }
};
// One protocol's brackets, and the RMS theta residual (g' = 0) over all the angles with them in place of
// the baseline's at their angles (the local rheology's residuals do not depend on H: its RMS is the same).
struct ProtocolVariant {
  std::string protocol;
  std::vector<VariantRow> rows;
  double rms_ngf_deg = 0;
  bool repeat() const { return protocol.rfind("seed ", 0) == 0 && protocol.find("; ") == std::string::npos; }
};

struct StoppingComparison {
  HstopPrediction prediction;  // at the measured angles (A: one value)
  std::string A_source;
  // the other A a reader could take (a headline's other families'): name and value; h_stop is
  // proportional to A, so each scales every h_stop by its ratio to the A used
  std::vector<std::pair<std::string, double>> other_A;
  std::vector<StoppingRow> rows;
  std::vector<SteadyIncline> steady;       // g' = 0 at the top (the condition fixed before the data)
  std::vector<SteadyIncline> steady_zero;  // the same inclines with g = 0 at the free surface
  std::optional<study::SurfaceChoice> surface_choice;  // what the steady inclines select (study/surface_condition.hpp)
  double rms_ngf_deg[2] = {0, 0}, rms_local_deg = 0;
  // A's systematic error (the spread of A over the analysis variants, ngf-systematics), where given:
  // the RMS theta residual of the prediction (g' = 0) redone at A - spread and A + spread
  double A_spread = 0;
  std::string A_spread_source;
  double rms_ngf_at_spread_deg[2] = {0, 0};
  bool ngf_beats_local_at(double rms_ngf_deg) const { return stats::beats(rms_ngf_deg, rms_local_deg, verdict_factor); }
  bool verdict_holds_over_spread() const;
  std::vector<ProtocolVariant> protocols;  // where brackets under other protocols were given
  bool verdict_holds_over_protocols() const;
  double verdict_factor = stats::beat_factor;
  static constexpr std::size_t verdict_angles = 4;  // the fewest angles a verdict is given on (issue 32)
  bool verdict_given() const { return rows.size() >= verdict_angles; }
  bool ngf_beats_local() const { return ngf_beats_local_at(rms_ngf_deg[0]); }
  std::string verdict() const;
  // The prediction under the calibration's mu (issue 47): tau/P = ratio tan(theta) on the incline (the steady
  // inclines' unflagged layers: their mean ratio, and the spread between the inclines as its systematic
  // error), so a layer of H stops where ratio tan(theta) = mu_stop(H), theta = atan(mu_stop(H)/ratio), and the
  // local rheology stops every layer below atan(mu_s/ratio). g' = 0 at the surface.
  struct TauOverP {
    std::vector<double> ratios;  // per steady incline
    double ratio = 1, ratio_spread = 0;
    std::vector<double> ngf_theta_deg;  // at each row's H_mid
    double local_theta_deg = 0, rms_ngf_deg = 0, rms_local_deg = 0;
    double rms_ngf_at_spread_deg[2] = {0, 0}, rms_local_at_spread_deg[2] = {0, 0};  // at ratio -+ spread
    // the comparison's rule (StoppingComparison::verdict_factor) applied here, and at ratio -+ spread
    bool beats(double factor) const { return stats::beats(rms_ngf_deg, rms_local_deg, factor); }
    bool holds_over_spread(double factor) const {
      return stats::beats(rms_ngf_at_spread_deg[0], rms_local_at_spread_deg[0], factor) == beats(factor) &&
             stats::beats(rms_ngf_at_spread_deg[1], rms_local_at_spread_deg[1], factor) == beats(factor);
    }
  };
  std::optional<TauOverP> tau_over_p;
};
// The comparison again under tau/P = ratio tan(theta) (the ratios of the steady inclines).
void compare_under_tau_over_p(StoppingComparison& c, const rheology::MuI& mu, double A, const std::vector<double>& ratios);
StoppingComparison compare_stopping(const rheology::MuI& mu, const std::vector<std::vector<double>>& mu_covariance,
                                    double A, double A_se, std::vector<io::StoppingBracket> brackets, double A_spread = 0);
// Adds the variants, grouped by protocol, to a comparison; throws InputError for a variant with no
// protocol line, the baseline's own protocol, an angle with no baseline bracket, or a second bracket of
// one protocol at one angle.
void compare_protocol_variants(StoppingComparison& c, std::vector<io::StoppingBracket> variants);
io::Table stopping_table(const StoppingComparison& c);
std::string stopping_report(const StoppingComparison& c);
// theta against H/d: the brackets, NGF's curves for both conditions, the local line; data files, the
// gnuplot script and hstop.png in dir; returns the figure's path
std::string write_stopping_figure(const StoppingComparison& c, const std::string& dir);

void run_hstop(const HstopOptions& opt, const core::Provenance& prov);

}  // namespace ngf::tools

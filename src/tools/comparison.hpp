#pragma once
// ngf-compare's result object and its parts: compare_flows fills a Comparison from values (profiles,
// parameters, PDE solutions); the renderers (summary table, Markdown report, figures) know no physics.
#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stats/beats.hpp"

#include "core/progress.hpp"
#include "io/flow_family.hpp"
#include "io/parameters.hpp"
#include "io/pde_format.hpp"
#include "io/profile_format.hpp"
#include "pde/a_scan.hpp"
#include "io/table.hpp"
#include "rheology/laws.hpp"
#include "rheology/points.hpp"

namespace ngf::tools {

// ln(a/b) statistics over the points where both are positive: RMS and max of |ln|, and the mean signed
// ln (the bias: < 0 when a is below b on average).
struct LogStats {
  double sum = 0, sum2 = 0, max = 0;
  std::size_t n = 0, skipped = 0;
  void add(double a, double b) {
    if (!(a > 0) || !(b > 0)) {
      ++skipped;
      return;
    }
    add_log(std::log(a / b));
  }
  void add_log(double r) {
    sum += r;
    sum2 += r * r;
    max = std::max(max, std::abs(r));
    ++n;
  }
  void merge(const LogStats& o) {
    sum += o.sum;
    sum2 += o.sum2;
    max = std::max(max, o.max);
    n += o.n;
    skipped += o.skipped;
  }
  double rms() const { return n ? std::sqrt(sum2 / n) : 0.0; }
  double bias() const { return n ? sum / n : 0.0; }
};

// The baselines the PDE must beat (issue 15): the local mu(I) solution (A -> 0: zero where mu <= mu_s,
// counted apart and floored at kLocalFloor of the flow's median g_op for the log error), and the
// straight line in ln g between the PDE's two boundary values.
constexpr double kLocalFloor = 1e-2;
// the PDE tests the nonlocal model in a family where its RMS |ln| is below both baselines' by this factor
constexpr double kBeats = stats::beat_factor;  // (stats/beats.hpp: the rule fixed before the data)

struct Pairs {
  LogStats op_pde, op_micro, pde_micro, op_local, op_line;
  std::size_t local_zero = 0;  // layers where the local solution is zero (mu <= mu_s)
  void merge(const Pairs& o) {
    op_pde.merge(o.op_pde);
    op_micro.merge(o.op_micro);
    pde_micro.merge(o.pde_micro);
    op_local.merge(o.op_local);
    op_line.merge(o.op_line);
    local_zero += o.local_zero;
  }
};

// The nonlocal amplitude the data prefer: S(A) = sum of ln^2(g_op/g_pde(A)) over the interior layers,
// on a grid of A; the minimum by a parabola through the lowest three, its standard error from the
// curvature, sigma^2 = S_min/(n - 1) and n counted as one independent layer per 2 d (Phi is smoothed
// over +-2 d).
// a flow's S(A), and a family's or all flows' sum of them (pde/a_scan.hpp)
using AProfile = pde::AScan;

struct Layer {
  double z_d, g_op, g_pde, g_micro, phi, gn, dv_over_d;
};

struct FlowResult {
  std::string name, source;
  io::FlowFamily family = io::family_other;
  std::vector<Layer> layers;  // unflagged layers inside the PDE interval
  std::vector<double> node_z_d, node_g, v_dem, v_pde;
  std::vector<Layer> interval;  // every layer inside the PDE interval (flagged ones too), for the figures
  std::vector<int> interval_flags;
  Pairs pairs;
  AProfile a_profile;
  std::string a_profile_failure;
  LogStats op_pde_fitted_A;  // g_op against the PDE at the overall best-fit A
  double velocity_rel_rms = 0;
  std::string pde_source;
  std::string interval_text;  // the PDE interval in z/d and what bounds each end
  // for the figures
  std::vector<double> all_z_d, szz, sxz, szz_pred, sxz_pred;
  std::vector<int> flags;
};

// A family (or all flows) tests the nonlocal model only where the PDE beats both baselines by kBeats in
// RMS |ln|: a PDE that matches a straight line to a few per cent tests nothing.
bool tests_nonlocal(const Pairs& p);

// What the comparison is asked: the amplitude of the flows solved here, the A grid, the pass rule.
struct CompareSettings {
  double A = 0.44;
  bool a_profile = true;
  double a_min = 0.1, a_max = 1.5, a_step = 0.02;
  double max_log_error = -1;  // > 0: the comparison fails when an overall RMS |ln g_a/g_b| exceeds it
};

struct Comparison {
  CompareSettings settings;
  std::string parameters_source;
  rheology::Hyperbola F;        // fitted
  rheology::MuI mu_fit;         // fitted (mu_i_from refuses a parameter file without it)
  std::vector<FlowResult> flows;
  // per flow, as flows: the fit's points (rheology::flow_points; empty where the profile gives none),
  // for the cross-validated F and the figures' collapse and mu(I) points, so both are ngf-fit's
  std::vector<rheology::Flow> points;
  std::array<Pairs, 4> fam;     // by io::FlowFamily
  Pairs all;
  std::array<AProfile, 4> fam_A;
  AProfile all_A;
  std::array<LogStats, 4> fam_fitted;  // g_op against the PDE at the overall best-fit A
  LogStats all_fitted;
  std::array<LogStats, 4> fam_cv_family, fam_cv_flow;  // cross-validated F
  LogStats all_cv_family, all_cv_flow;
  std::string cv_notes;         // fits that failed
  std::string points_problem;   // flows left out of the cross-validation
  bool pass = true;             // the max_log_error rule
  std::string failure;
};

// The comparison itself. pde: solutions given as files, matched by flow; the other flows are solved
// here. progress: as each flow starts.
Comparison compare_flows(std::vector<io::ProfileFile> profiles, const io::ParameterFile& pf,
                         const std::vector<io::PdeFile>& pde, const CompareSettings& settings,
                         const core::ProgressFn& progress = {});

// Renderers.
io::Table summary_table(const Comparison& c);
// The quoted numbers: the fit's (from its parameter file) and the comparison's A and RMS per family.
io::ParameterFile headline_table(const Comparison& c, const io::ParameterFile& fit);
std::string comparison_report(const Comparison& c);
// Data files, the gnuplot script and its PNGs in dir; returns the PNGs' paths (compare_figures.cpp).
std::vector<std::string> write_figures(const Comparison& c, const std::string& dir);
// the endings of the files write_figures writes into its directory (the names follow the flows)
std::vector<std::string> figure_endings();

}  // namespace ngf::tools

#include "tools/fit_command.hpp"
#include "io/file_identity.hpp"
#include "tools/fitted_laws.hpp"

#include "rheology/collapses.hpp"
#include "rheology/points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <map>
#include <memory>

#include "core/error.hpp"
#include "core/number.hpp"
#include "core/format.hpp"
#include "io/atomic_file.hpp"
#include "io/header.hpp"
#include "io/parameters.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "rheology/laws.hpp"

namespace ngf::tools {

using namespace ngf::rheology;  // the tool of this part of the library

namespace {


template <std::size_t N>
std::vector<double> start_or(const std::optional<std::array<double, N>>& given, const std::vector<double>& dflt) {
  return given ? std::vector<double>(given->begin(), given->end()) : dflt;
}

using core::joined;

// sqrt(grad^T C grad) for a derived quantity, with a numerical gradient
template <class F>
double propagate(const FitResult& r, F&& f) {
  const std::size_t n = r.p.size();
  std::vector<double> g(n);
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(std::abs(r.p[j]), 1e-8);
    auto p1 = r.p, p2 = r.p;
    p1[j] += h;
    p2[j] -= h;
    g[j] = (f(p1) - f(p2)) / (2 * h);
  }
  double v = 0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) v += g[a] * g[b] * scaled_cov(r, a, b);
  return std::sqrt(std::max(0.0, v));
}




}  // namespace

double scaled_cov(const FitResult& r, std::size_t a, std::size_t b) {
  return r.covariance[a][b] * std::max(1.0, r.chi2_per_dof());
}

const char* to_string(MuPoints m) { return m == MuPoints::flow ? "flow" : "layers"; }  // not keys

// ------------------------------------------------------------------ compute
int branch_by_ln_rms(const std::vector<int>& signs, const std::vector<double>& ln_rms,
                     const std::vector<std::size_t>& beyond_zero) {
  int best = 0;
  std::size_t best_beyond = 0;
  double best_rms = 0;
  for (std::size_t k = 0; k < signs.size(); ++k) {
    if (!std::isfinite(ln_rms[k])) continue;
    if (!best || beyond_zero[k] < best_beyond || (beyond_zero[k] == best_beyond && ln_rms[k] < best_rms))
      best = signs[k], best_beyond = beyond_zero[k], best_rms = ln_rms[k];
  }
  return best;
}

// mu(I)'s points: each used flow's (bulk or layers) of the families asked for, within the I range (those
// beyond it are listed in L.beyond_mu_range); flow_of_point names each point's flow
Dataset mu_dataset(const std::vector<Flow>& used, const FitSettings& opt, FittedLaws& L, std::vector<std::string>& flow_of_point) {
  Dataset mu;
  for (const auto& f : used) {
    if (std::find(opt.mu_families.begin(), opt.mu_families.end(), io::family_name(f.family)) == opt.mu_families.end())
      continue;
    auto add = [&](const Point& p) {
      if (opt.mu_max_I > 0 && p.I > opt.mu_max_I) {
        L.beyond_mu_range.push_back(f.name + " (I = " + core::format("%.3g", p.I) + ")");
        return;
      }
      mu.x.push_back(p.I);
      mu.y.push_back(p.mu);
      mu.sigma_x.push_back(p.I_se);
      mu.sigma_y.push_back(p.mu_se);
      flow_of_point.push_back(f.name);
    };
    if (opt.mu_points == MuPoints::flow)
      add(f.bulk);
    else
      for (const auto& p : f.layers) add(p);
  }
  return mu;
}

// mu(I) fitted to its points: the form's three parameters, or its linear limit where the data determine only
// mu_s and the slope; the small-I line beside it
MuFit fit_mu(Dataset mu, std::vector<std::string> flow_of_point, const FitSettings& opt) {
  for (double I : mu.x)
    if (!(I > 0)) throw FitError("mu(I): a point with I <= 0 (a layer without shear): check the profile flags");
  const MuI pm = paper_mu_i;
  const auto start = start_or(opt.mu_start, {pm.mu_s, pm.delta_mu, pm.I0});
  if (mu.size() < 4)
    throw FitError("mu(I): " + std::to_string(mu.size()) + " points (families " + joined(opt.mu_families) +
                   "): at least 4 needed for 3 parameters; give more flows, or use every layer's point");
  MuFit m;
  // the form's three parameters, unless the data determine only mu_s and the slope b = delta_mu/I0:
  // a singular Jacobian, a delta_mu or I0 that is not positive, or both known to less than their own
  // size (they grow together along the form's linear part). Then the linear limit mu = mu_s + b I is
  // fitted and delta_mu, I0 and mu_2 are reported as undetermined (strict: an error, as before).
  std::string degenerate;
  try {
    m.fit = fit_with_scatter(mu_i_model(), mu, start);
    const FitResult& r = m.fit.r;
    if (!(r.p[1] > 0) || !(r.p[2] > 0))
      degenerate = "the fit ended at delta_mu = " + core::shortest(r.p[1]) + ", I0 = " + core::shortest(r.p[2]) + " (must be > 0)";
    else if (r.se[1] > r.p[1] && r.se[2] > r.p[2])
      degenerate = "delta_mu = " + core::format("%.3g", r.p[1]) + " ± " + core::format("%.3g", r.se[1]) + " and I0 = " +
                   core::format("%.3g", r.p[2]) + " ± " + core::format("%.3g", r.se[2]) + " are undetermined";
  } catch (const rheology::UndeterminedError& e) {  // (no convergence from a poor start stays an error)
    degenerate = e.what();
  }
  if (!degenerate.empty() && opt.strict)
    throw FitError("mu(I): " + degenerate + ": the data do not determine the form (the points lie on its linear part)");
  if (degenerate.empty()) {
    const FitResult& r = m.fit.r;
    m.law = MuI{r.p[0], r.p[1], r.p[2]};
    m.mu_2_se = std::sqrt(scaled_cov(r, 0, 0) + scaled_cov(r, 1, 1) + 2 * scaled_cov(r, 0, 1));
    m.b_se = propagate(r, [](const std::vector<double>& p) { return p[1] / p[2]; });
  } else {
    m.fit = fit_with_scatter(rheology::mu_i_linear_model(), mu, {start[0], start[1] / start[2]});
    const FitResult& r = m.fit.r;
    m.law = MuI::linear_law(r.p[0], r.p[1]);
    m.b_se = r.se[1];
    m.mu_2_se = std::nan("");
    m.linear_reason = degenerate;
  }
  Dataset small;
  for (std::size_t i = 0; i < mu.size(); ++i)
    if (mu.x[i] <= opt.mu_small_I_max) {
      small.x.push_back(mu.x[i]);
      small.y.push_back(mu.y[i]);
      small.sigma_y.push_back(mu.sigma_y[i]);
    }
  try {
    m.small_I = fit_line(small);
  } catch (const FitError& e) {
    m.small_I_problem = e.what();
  }
  m.data = std::move(mu);
  m.data_flow = std::move(flow_of_point);
  return m;
}

// F's corner with data on both sides, or a line over the data (F0 and Phi* undetermined): f.slope and
// f.one_sided say so (strict: an error)
void one_sided_corner(FFit& f, const FitResult& r, const std::vector<Point>& pts, bool strict) {
  std::size_t below = 0, above = 0;
  for (const auto& q : pts) below += q.phi < f.law.phi_star, above += q.phi > f.law.phi_star;
  const std::size_t need = std::max<std::size_t>(3, pts.size() / 20);
  if (below < need || above < need) {
    const bool high = below < need;  // the data lie above the corner
    // dF/dPhi away from the corner: (-1 + branch) / c above it, (-1 - branch) / c below
    const double k = high ? -1.0 + f.law.branch : -1.0 - f.law.branch;
    f.slope = k / f.law.c;
    f.slope_se = std::abs(k) * r.se[3] / (f.law.c * f.law.c);
    f.one_sided = std::to_string(high ? below : above) + " of " + std::to_string(pts.size()) + " points lie " +
                  (high ? "below" : "above") + " the corner Phi* = " + core::format("%.4f", f.law.phi_star) +
                  ": the data determine F's slope on their side (" + core::format("%.3g", f.slope) + " +- " +
                  core::format("%.2g", f.slope_se) + ") and its zero, not F0 and Phi*";
    if (strict) throw FitError("F(Phi): " + f.one_sided);
  }
}

// the branch by the other criterion: the unweighted RMS of ln residuals
void branch_by_ln_rms_of(FFit& f, const std::vector<Point>& pts) {
  std::vector<int> signs;
  for (const auto& b : f.branches.branches) {
    double rms = std::nan("");
    std::size_t beyond = 0;
    if (b.ok) {
      const auto& p = b.fit.r.p;
      const Hyperbola h{p[0], p[1], std::abs(p[2]), p[3], b.sign};
      std::vector<double> gn, model;
      for (const auto& q : pts) gn.push_back(q.gn), model.push_back(h(q.phi));
      const auto r = log_rms(pts, gn, model);
      rms = r.rms[4], beyond = r.model_not_positive;
    }
    signs.push_back(b.sign);
    f.ln_rms.push_back(rms);
    f.beyond_zero.push_back(beyond);
  }
  f.branch_by_ln_rms = branch_by_ln_rms(signs, f.ln_rms, f.beyond_zero);
}

// F(Phi): the hyperbola's branches fitted to the collapse, its zero and how the data bound it, the corner's
// sides, the families' offsets, the ln I dependence and the supplement's alternative collapses
FFit fit_F(const std::vector<Point>& pts, const FitSettings& opt, const io::ProfileFile& first) {
  const Dataset data = collapse_dataset(pts);
  const Hyperbola ph = paper_hyperbola;
  if (!opt.f_start && first.table.meta.unit_system().dimension == 2)
    throw core::InputError(first.source() + ": 2-D profiles (area fractions): the paper's F(Phi), a law of "
                           "volume fractions, is no start for their hyperbola fit", core::Remedy::give_f_start);
  const auto start = start_or(opt.f_start, {ph.F0, ph.phi_star, ph.w, ph.c});
  FFit f;
  f.branches = fit_hyperbola_branches(data, start, opt.branch != Branch::plus, opt.branch != Branch::minus);
  const HyperbolaBranches::Branch* best = f.branches.best();
  f.best = static_cast<std::size_t>(best - f.branches.branches.data());
  const FitResult& r = best->fit.r;
  f.law = Hyperbola{r.p[0], r.p[1], std::abs(r.p[2]), r.p[3], best->sign};
  f.zero = f.law.zero();
  f.zero_se = std::isfinite(f.zero) ? propagate(r, [&](const std::vector<double>& p) {
    return Hyperbola{p[0], p[1], std::abs(p[2]), p[3], best->sign}.zero();
  })
                                    : 0.0;
  f.zero_check = rheology::assess_zero(pts, f.zero, 0.005, opt.F_dense_phi);
  one_sided_corner(f, r, pts, opt.strict);
  branch_by_ln_rms_of(f, pts);
  f.families = rheology::compare_families(pts, start, 0.01, opt.F_offset_window_lo, opt.F_offset_window_hi);
  f.ln_I = rheology::ln_I_dependence(pts);
  for (const auto& fam : f.families.fits) {
    std::vector<Point> own;
    for (const auto& q : pts)
      if (q.family == fam.family) own.push_back(q);
    f.ln_I_family.emplace_back(fam.family, rheology::ln_I_dependence(own));
  }
  // the comparison of the supplement, as RMS of log residuals
  f.collapses = rheology::alternative_collapses(pts, f.law);
  return f;
}

FittedLaws fit_laws(std::vector<io::ProfileFile> profiles, const FitSettings& opt) {
  if (profiles.empty()) throw core::UsageError("no profiles given");
  io::require_one_dimension(profiles);
  FittedLaws L;
  L.settings = opt;
  for (std::size_t i = 0; i < profiles.size(); ++i) L.flows.push_back(flow_points(profiles[i], static_cast<int>(i)));
  for (const auto& f : L.flows) {
    if (f.layers.empty()) L.without_layers.push_back(f.name);
    if (f.equilibrium == "no" && !f.layers.empty()) L.failed_equilibrium.push_back(f.name);
  }
  // the flows the fits use
  std::vector<Flow> used;
  for (const auto& f : L.flows)
    if (!f.layers.empty() && (opt.include_failed_equilibrium || f.equilibrium != "no")) used.push_back(f);

  if (opt.fit_mu) {
    std::vector<std::string> flow_of_point;
    Dataset mu = mu_dataset(used, opt, L, flow_of_point);
    L.mu = fit_mu(std::move(mu), std::move(flow_of_point), opt);
  }
  L.points = collapse_points(used);
  if (opt.fit_f) L.F = fit_F(L.points, opt, profiles.front());
  return L;
}

// ------------------------------------------------------------------ the tool
FitSummary run_fit(const FitOptions& opt, const core::Provenance& prov) {
  if (opt.profiles.empty()) throw core::UsageError("no profiles given");
  io::refuse_outputs_onto_inputs({opt.profiles, {opt.output, opt.report, opt.collapse_data}, {}});
  std::vector<io::ProfileFile> profiles;
  for (const auto& path : opt.profiles) {
    profiles.push_back(io::read_profile(path));
    io::require_planar(profiles.back(), "the calibration on the planar families");
    if (opt.grain_size) profiles.back().use_grain_size(*opt.grain_size);
  }
  const FittedLaws L = fit_laws(std::move(profiles), opt);
  FitSummary sum;
  sum.report = fit_report(L);
  io::OutputSet outputs;  // parameters, report and collapse data together or none (a Makefile target stays undone)
  if (!opt.collapse_data.empty() && L.F) io::write_table(opt.collapse_data, collapse_table(L), prov);
  io::write_parameters(opt.output, parameter_file(L), prov);
  if (!opt.report.empty()) io::write_text_output(opt.report, sum.report);
  outputs.commit();
  return sum;
}

}  // namespace ngf::tools

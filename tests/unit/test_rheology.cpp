// The fits of ngf-fit on synthetic data drawn from known parameters: recovery within the reported
// errors (coverage over many seeds), branch choice, and the failures that must be clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "rheology/collapses.hpp"
#include "rheology/cross_validation.hpp"
#include "rheology/laws.hpp"
#include "rheology/nlfit.hpp"

using namespace ngf::rheology;

namespace {

Dataset mu_data(const MuI& t, unsigned seed, int n = 12, double sigma = 0.005) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0, 1);
  Dataset d;
  for (int i = 0; i < n; ++i) {
    const double I = 1e-3 * std::pow(600.0, i / double(n - 1));  // 1e-3 .. 0.6
    d.x.push_back(I);
    d.y.push_back(t(I) + sigma * e(rng));
    d.sigma_y.push_back(sigma);
  }
  return d;
}

Dataset f_data(const Hyperbola& t, unsigned seed, int n = 150, double rel = 0.05, double lo = 0.45, double hi = 0.625) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> e(0, 1);
  std::uniform_real_distribution<double> u(lo, hi);
  Dataset d;
  for (int i = 0; i < n; ++i) {
    const double phi = u(rng);
    const double F = t(phi);
    const double s = rel * std::max(F, 0.05);
    d.x.push_back(phi);
    d.y.push_back(F + s * e(rng));
    d.sigma_y.push_back(s);
  }
  return d;
}

}  // namespace

TEST(MuIFit, ExactDataGivesExactParameters) {
  const MuI t = paper_mu_i;
  auto d = mu_data(t, 1, 12, 1e-9);
  const auto r = fit(mu_i_model(), d, {0.3, 0.5, 0.3});
  EXPECT_NEAR(r.p[0], t.mu_s, 1e-6);
  EXPECT_NEAR(r.p[1], t.delta_mu, 1e-5);
  EXPECT_NEAR(r.p[2], t.I0, 1e-5);
}

TEST(MuIFit, CoverageOfTheReportedErrors) {
  // over many noisy realisations, each parameter lies within 2 standard errors ~95 % of the time
  const MuI t{0.38, 0.52, 0.3};
  const int seeds = 200;
  int inside[3] = {0, 0, 0};
  for (int s = 0; s < seeds; ++s) {
    const auto r = fit(mu_i_model(), mu_data(t, 100 + s), {paper_mu_i.mu_s, paper_mu_i.delta_mu, paper_mu_i.I0});
    const double truth[3] = {t.mu_s, t.delta_mu, t.I0};
    for (int k = 0; k < 3; ++k)
      if (std::abs(r.p[k] - truth[k]) < 2 * r.se[k]) ++inside[k];
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_GT(inside[k], 0.88 * seeds) << "parameter " << k;
    EXPECT_LT(inside[k], 0.995 * seeds) << "parameter " << k << " (errors too large)";
  }
}

TEST(HyperbolaFit, PaperCurveOnTheMinusBranchVanishesNearRcp) {
  const Hyperbola h = paper_hyperbola;
  EXPECT_NEAR(h(0.45), 2.0, 0.02);  // nearly constant at low Phi
  EXPECT_LT(h(0.60), h(0.57));      // decreasing above 0.57
  EXPECT_NEAR(h.zero(), 0.6278, 2e-3);
  EXPECT_NEAR(h(h.zero()), 0, 1e-12);
  const Hyperbola printed{2.0, 0.58, h.w, 0.048, +1};  // the formula as printed
  EXPECT_TRUE(std::isnan(printed.zero()));
  EXPECT_GT(printed(0.63), 1.9);  // flat near 2 at high Phi, never zero
  for (double phi = 0.3; phi < 0.7; phi += 0.01) EXPECT_GT(printed(phi), 0);
}

TEST(HyperbolaFit, CoverageOfTheReportedErrors) {
  const Hyperbola t{1.8, 0.575, 0.015, 0.05, -1};
  const int seeds = 120;
  int inside[4] = {0, 0, 0, 0};
  const Hyperbola p = paper_hyperbola;
  for (int s = 0; s < seeds; ++s) {
    const auto r = fit(hyperbola_model(-1), f_data(t, 500 + s), {p.F0, p.phi_star, p.w, p.c});
    const double truth[4] = {t.F0, t.phi_star, t.w, t.c};
    for (int k = 0; k < 4; ++k)
      if (std::abs(std::abs(r.p[k]) - truth[k]) < 2 * r.se[k]) ++inside[k];
  }
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(inside[k], 0.86 * seeds) << "parameter " << k;
    EXPECT_LT(inside[k], 0.995 * seeds) << "parameter " << k << " (errors too large)";
  }
}

// The branch rule ngf-fit uses (fit_hyperbola_branches): on data drawn from either branch the data's
// own branch is chosen. (The other branch can only bend the other way: its w runs to zero and it is
// fitted as a sharp corner, with the larger scatter; the scatter comparison decides.)
TEST(HyperbolaFit, TheDataChooseTheirBranch) {
  const Hyperbola p = paper_hyperbola;
  const std::vector<double> start{p.F0, p.phi_star, p.w, p.c};
  for (int truth : {-1, +1}) {
    const Hyperbola t{p.F0, p.phi_star, p.w, p.c, truth};
    for (unsigned seed : {7u, 8u, 9u}) {
      const auto hb = fit_hyperbola_branches(f_data(t, seed), start, true, true);
      ASSERT_EQ(hb.branches.size(), 2u);
      const auto* best = hb.best();
      EXPECT_EQ(best->sign, truth) << "seed " << seed;
      // 5 % errors on the data: at most a small intrinsic scatter (measured 0-2.5 %), chi^2/dof ~ 1
      EXPECT_LT(best->fit.eps, 0.035) << "seed " << seed;
      EXPECT_NEAR(best->fit.r.chi2_per_dof(), 1.0, 0.3);
      for (int k = 0; k < 4; ++k) EXPECT_LT(std::abs(std::abs(best->fit.r.p[k]) - start[k]), 4 * best->fit.r.se[k] + 1e-12) << k;
    }
  }
  // asked for one branch only, the rule has that one
  const auto only = fit_hyperbola_branches(f_data(Hyperbola{p.F0, p.phi_star, p.w, p.c, +1}, 7), start, false, true);
  ASSERT_EQ(only.branches.size(), 1u);
  EXPECT_EQ(only.best()->sign, +1);
}

// The choice itself: the smaller intrinsic scatter wins, on a tie the smaller chi^2; a failed branch
// never wins; none fitted is an error naming each branch's failure.
TEST(HyperbolaFit, BranchRuleComparesScatterThenChi2) {
  auto branch = [](int sign, bool ok, double eps, double chi2) {
    HyperbolaBranches::Branch b{sign, ok, {}, ok ? "" : "failed " + std::to_string(sign)};
    b.fit.eps = eps;
    b.fit.r.chi2 = chi2;
    return b;
  };
  HyperbolaBranches h;
  h.branches = {branch(-1, true, 0.05, 10), branch(+1, true, 0.02, 90)};
  EXPECT_EQ(h.best()->sign, +1);
  h.branches = {branch(-1, true, 0.02, 10), branch(+1, true, 0.02, 90)};
  EXPECT_EQ(h.best()->sign, -1);
  h.branches = {branch(-1, false, 0, 0), branch(+1, true, 0.5, 900)};
  EXPECT_EQ(h.best()->sign, +1);
  h.branches = {branch(-1, false, 0, 0), branch(+1, false, 0, 0)};
  try {
    h.best();
    ADD_FAILURE() << "no branch fitted, yet one was chosen";
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("failed -1; failed 1"), std::string::npos) << e.what();
  }
}

TEST(Fits, FailuresAreClearErrors) {
  const Hyperbola p = paper_hyperbola;
  const std::vector<double> ps{p.F0, p.phi_star, p.w, p.c};
  // too few points
  auto few = mu_data(paper_mu_i, 1, 3);
  EXPECT_THROW(fit(mu_i_model(), few, {0.37, 0.58, 0.56}), FitError);
  // a NaN in the data
  auto nan = mu_data(paper_mu_i, 1);
  nan.y[3] = std::nan("");
  EXPECT_THROW(fit(mu_i_model(), nan, {0.37, 0.58, 0.56}), FitError);
  // a zero standard error
  auto zero = mu_data(paper_mu_i, 1);
  zero.sigma_y[2] = 0;
  EXPECT_THROW(fit(mu_i_model(), zero, {0.37, 0.58, 0.56}), FitError);
  // all points on the flat part of one branch: Phi*, w, c undetermined
  auto flat = f_data(p, 3, 80, 0.05, 0.40, 0.50);
  try {
    const auto r = fit(hyperbola_model(-1), flat, ps);
    ADD_FAILURE() << "flat data accepted: F0 " << r.p[0] << " phi* " << r.p[1] << " +- " << r.se[1];
  } catch (const FitError& e) {
    EXPECT_NE(std::string(e.what()).find("F(Phi)"), std::string::npos) << e.what();
  }
  // a start where the model is not finite: I0 = -I of a data point
  auto d = mu_data(paper_mu_i, 2);
  EXPECT_THROW(fit(mu_i_model(), d, {0.37, 0.58, -d.x[4]}), FitError);
}

// The weighted line behind "b measured without the form": exact on a line; on three points with known
// residuals, the textbook standard errors (equal weights: s^2 = chi^2/(n-2)); refuses what it cannot fit.
TEST(LineFit, ExactLineAndTextbookErrors) {
  Dataset d;
  for (double x : {0.001, 0.004, 0.01, 0.015}) {
    d.x.push_back(x);
    d.y.push_back(0.37 + 1.041 * x);
    d.sigma_y.push_back(0.001);
  }
  LineFit L = fit_line(d);
  EXPECT_NEAR(L.slope, 1.041, 1e-9);
  EXPECT_NEAR(L.intercept, 0.37, 1e-12);
  EXPECT_EQ(L.points, 4u);
  // unweighted x = 0, 1, 2 and y = 0, 2, 1: slope 0.5, intercept 0.5, residuals -0.5, 1, -0.5 (chi^2 1.5),
  // s^2 = 1.5; Sxx about the mean = 2: se(slope) = sqrt(1.5/2), se(intercept) = sqrt(1.5 (1/3 + 1/2))
  Dataset u;
  u.x = {0, 1, 2};
  u.y = {0, 2, 1};
  L = fit_line(u);
  EXPECT_NEAR(L.slope, 0.5, 1e-12);
  EXPECT_NEAR(L.intercept, 0.5, 1e-12);
  EXPECT_NEAR(L.chi2, 1.5, 1e-12);
  EXPECT_NEAR(L.slope_se, std::sqrt(0.75), 1e-12);
  EXPECT_NEAR(L.intercept_se, std::sqrt(1.5 * (1.0 / 3 + 0.5)), 1e-12);
  // with errors larger than the scatter, the errors set the standard errors (not scaled down)
  u.sigma_y = {10, 10, 10};
  L = fit_line(u);
  EXPECT_NEAR(L.slope_se, 10 * std::sqrt(0.5), 1e-9);
  Dataset two;
  two.x = {1, 2};
  two.y = {1, 2};
  EXPECT_THROW(fit_line(two), FitError);
  Dataset same;
  same.x = {1, 1, 1};
  same.y = {1, 2, 3};
  EXPECT_THROW(fit_line(same), FitError);
}

// The corner limit (w -> 0: two straight lines meeting at Phi*, dF/dw = 0 everywhere, a singular
// Jacobian): the branch is fitted at w = 0 with w bounded by its profile chi^2, and F's zero stays a
// number. Seen on real data: the second half of the long windows (scripts/long-status.sh).
TEST(HyperbolaFit, TheCornerLimitIsFittedAtWZeroWithABound) {
  const Hyperbola corner{2.0, 0.57, 0.0, 0.075, -1};
  const Hyperbola p = paper_hyperbola;
  const std::vector<double> start{p.F0, p.phi_star, p.w, p.c};
  // nearly exact data (errors 1e-7 relative): the full fit cannot determine w; the corner fit recovers
  // the rest to its errors
  {
    const auto hb = fit_hyperbola_branches(f_data(corner, 3, 150, 1e-7, 0.45, 0.645), start, true, false);
    const auto* b = hb.best();
    ASSERT_TRUE(b->w_at_bound) << "the full fit took w = " << b->fit.r.p[2];
    const double truth[4] = {corner.F0, corner.phi_star, 0, corner.c};
    for (int k : {0, 1, 3}) EXPECT_NEAR(b->fit.r.p[k], truth[k], 3 * b->fit.r.se[k]) << k;
    EXPECT_LT(b->fit.r.se[1], 1e-7);
    EXPECT_EQ(b->fit.r.p[2], 0.0);
    EXPECT_EQ(b->fit.r.se[2], 0.0);
    EXPECT_EQ(b->fit.r.covariance[2][1], 0.0);
    EXPECT_GT(b->fit.r.covariance[1][1], 0.0);
    // errors of 1e-7: the bound is within the profile's first step (span/200 ~ 1e-3)
    EXPECT_GT(b->w_upper, 0.0);
    EXPECT_LT(b->w_upper, 1e-3);
    const Hyperbola h{b->fit.r.p[0], b->fit.r.p[1], 0.0, b->fit.r.p[3], -1};
    EXPECT_NEAR(h.zero(), corner.zero(), 1e-6);
    EXPECT_NEAR(corner.zero(), 0.57 + 0.075 * 2.0 / 2, 1e-12);
  }
  // noisy data (5 %): never a failure; a bound when at the corner, a small w otherwise; F's zero near
  // the truth (its curvature term w^2/(2 c F0) is below 5e-4 for w < 0.02)
  int at_bound = 0;
  for (unsigned seed = 20; seed < 32; ++seed) {
    const auto hb = fit_hyperbola_branches(f_data(corner, seed, 150, 0.05, 0.45, 0.645), start, true, true);
    const auto* b = hb.best();
    EXPECT_EQ(b->sign, -1) << "seed " << seed;
    const double w = std::abs(b->fit.r.p[2]);
    if (b->w_at_bound) {
      ++at_bound;
      EXPECT_TRUE(std::isfinite(b->w_upper)) << "seed " << seed;
      EXPECT_LT(b->w_upper, 0.02) << "seed " << seed;
    } else {
      EXPECT_LT(w, 0.02) << "seed " << seed;
    }
    const Hyperbola h{b->fit.r.p[0], b->fit.r.p[1], w, b->fit.r.p[3], -1};
    EXPECT_NEAR(h.zero(), corner.zero(), 3e-3) << "seed " << seed;
  }
  EXPECT_GT(at_bound, 0) << "no seed reached the corner limit: the test no longer tests it";
  // too few points, or one Phi: an error for each branch, never a crash (no points crashed the corner
  // fit once: ngf-compare on a profile without collapse points)
  Dataset one_phi = f_data(corner, 5, 10, 0.05, 0.6, 0.6);
  for (const Dataset& d : {Dataset{}, f_data(corner, 5, 3), one_phi}) {
    const auto hb = fit_hyperbola_branches(d, start, true, true);
    EXPECT_THROW(hb.best(), FitError) << d.size() << " points";
  }
}


// F out of sample (rheology/cross_validation, moved from ngf-compare, issue 27): three flows on a known
// F and one flow 3x above it; without that flow the fit gives the known F back, with it not; a fit
// without enough points is a note, not a crash.
TEST(CrossValidation, FWithoutAFlowIsTheKnownF) {
  const Hyperbola truth{2.1, 0.575, 0.01, 0.06, -1};
  auto flow_on = [&](int index, ngf::io::FlowFamily fam, double factor, double phi0) {
    Flow f;
    f.name = "flow" + std::to_string(index);
    f.family = fam;
    for (int k = 0; k < 25; ++k) {
      Point p{};
      p.phi = phi0 + 0.0025 * k;
      p.phi_se = 1e-5;
      p.gn = factor * truth(p.phi);
      p.gn_se = 1e-4 * p.gn;
      p.family = fam;
      p.flow = index;
      f.layers.push_back(p);
    }
    return f;
  };
  const std::vector<Flow> flows{flow_on(0, ngf::io::family_gravity, 1, 0.55), flow_on(1, ngf::io::family_chute, 1, 0.56),
                                flow_on(2, ngf::io::family_chute, 1, 0.57), flow_on(3, ngf::io::family_gravity, 3, 0.555)};
  std::string notes;
  const auto without = fit_F_without(flows, [](std::size_t i) { return i == 3; }, notes);
  ASSERT_TRUE(without) << notes;
  EXPECT_NEAR(without->F0, truth.F0, 1e-3);
  EXPECT_NEAR(without->phi_star, truth.phi_star, 1e-4);
  EXPECT_NEAR(without->c, truth.c, 1e-3);
  EXPECT_EQ(without->branch, -1);
  for (double phi = 0.55; phi < 0.62; phi += 0.01) EXPECT_NEAR((*without)(phi) / truth(phi), 1, 1e-3) << phi;
  const auto with_all = fit_F_without(flows, [](std::size_t) { return false; }, notes);
  ASSERT_TRUE(with_all);
  EXPECT_GT(std::abs((*with_all)(0.58) / truth(0.58) - 1), 0.05) << "the outlier flow must pull the fit (0.073 measured)";
  const auto none = fit_F_without(flows, [](std::size_t) { return true; }, notes);
  EXPECT_FALSE(none);
  EXPECT_EQ(notes.rfind("- ", 0), 0u) << notes;
}

// The supplement's collapse measure: a cubic in x through ln y is reproduced exactly, and the RMS of
// the log residuals is counted per family and overall.
TEST(Collapses, CubicSmootherReproducesACubicInLogAndLogRmsCountsPerFamily) {
  std::vector<double> x, y;
  for (int i = 0; i < 12; ++i) {
    const double t = 0.5 + 0.01 * i;
    x.push_back(t);
    y.push_back(std::exp(1.0 - 2.0 * t + 3.0 * t * t - 0.5 * t * t * t));
  }
  const auto s = ngf::rheology::cubic_smoother(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(s[i] / y[i], 1.0, 1e-9) << i;
  // too few points or no spread: no curve
  EXPECT_TRUE(std::isnan(ngf::rheology::cubic_smoother({1, 2, 3, 4, 5}, {1, 2, 3, 4, 5})[0]));
  EXPECT_TRUE(std::isnan(ngf::rheology::cubic_smoother(std::vector<double>(8, 0.6), std::vector<double>(8, 2.0))[0]));

  std::vector<ngf::rheology::Point> pts(4);
  pts[0].family = pts[1].family = ngf::io::family_planar;
  pts[2].family = pts[3].family = ngf::io::family_chute;
  // ln residuals +0.1, -0.1 (planar), +0.3 (chute), one point with y <= 0 (skipped)
  const std::vector<double> model{1, 1, 1, 1}, obs{std::exp(0.1), std::exp(-0.1), std::exp(0.3), 0.0};
  const auto r = ngf::rheology::log_rms(pts, obs, model);
  EXPECT_EQ(r.skipped, 1u);
  EXPECT_EQ(r.model_not_positive, 0u);  // the skipped point is y <= 0, not beyond the model's zero
  EXPECT_EQ(r.n[ngf::io::family_planar], 2u);
  EXPECT_EQ(r.n[4], 3u);
  EXPECT_NEAR(r.rms[ngf::io::family_planar], 0.1, 1e-12);
  EXPECT_NEAR(r.rms[ngf::io::family_chute], 0.3, 1e-12);
  EXPECT_NEAR(r.rms[4], std::sqrt((0.01 + 0.01 + 0.09) / 3), 1e-12);
  // a model at or below zero where y > 0 (a point beyond a branch's zero) is skipped and counted as such,
  // one at zero where y is too is skipped only
  const auto z = ngf::rheology::log_rms(pts, {std::exp(0.1), 1.0, 1.0, 0.0}, {1, 0, -0.5, 0});
  EXPECT_EQ(z.skipped, 3u);
  EXPECT_EQ(z.model_not_positive, 2u);
  EXPECT_EQ(z.n[4], 1u);
  EXPECT_NEAR(z.rms[4], 0.1, 1e-12);
}

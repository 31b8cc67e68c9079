// rheology/f_diagnostics: F's zero against the data, F per family and the families' offsets, the ln I
// dependence at fixed Phi, on constructed points whose answers are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rheology/f_diagnostics.hpp"
#include "tools/fitted_laws.hpp"

using namespace ngf::rheology;
using ngf::io::FlowFamily;

namespace {
const Hyperbola F{2.0, 0.58, 0.0124, 0.048, -1};  // the paper's curve, zero at 0.6272

Point point(double phi, double gn, FlowFamily fam, int flow, double I = 0.01) {
  Point p{};
  p.phi = phi;
  p.phi_se = 1e-4;
  p.gn = gn;
  p.gn_se = 0.01 * gn;
  p.I = I;
  p.family = fam;
  p.flow = flow;
  return p;
}
// flows of one family on F times a factor, Phi from lo to hi
std::vector<Point> family(FlowFamily fam, int first_flow, int flows, double lo, double hi, double factor, int per_flow = 12) {
  std::vector<Point> v;
  for (int f = 0; f < flows; ++f)
    for (int k = 0; k < per_flow; ++k) {
      const double phi = lo + (hi - lo) * (k + 0.5 * f / flows) / per_flow;
      v.push_back(point(phi, factor * F(phi), fam, first_flow + f));
    }
  return v;
}
}  // namespace

TEST(FDiagnostics, GroupedMeanTakesFlowsAsTheUnits) {
  // two flows, means 1 and 3, four points each: pooled mean 2; cluster-robust se = |3-1|/2 = 1
  const GroupedMean g = grouped_mean({0.9, 1.1, 0.9, 1.1, 2.9, 3.1, 2.9, 3.1}, {0, 0, 0, 0, 1, 1, 1, 1});
  EXPECT_DOUBLE_EQ(g.mean, 2.0);
  EXPECT_NEAR(g.se, 1.0, 1e-12);
  EXPECT_EQ(g.flows, 2u);
  // one flow: the points' standard error
  const GroupedMean one = grouped_mean({1, 2, 3}, {5, 5, 5});
  EXPECT_NEAR(one.se, 1.0 / std::sqrt(3.0), 1e-12);
}

TEST(FDiagnostics, ZeroBeyondTheDensestPointIsABound) {
  // data that stop at Phi = 0.62, where F = 2 + (-0.04 - sqrt(0.04^2 + w^2))/0.048 > 0: the zero (0.6272) is beyond
  std::vector<Point> pts = family(FlowFamily::family_chute, 0, 3, 0.55, 0.62, 1.0);
  const ZeroAssessment z = assess_zero(pts, F.zero());
  EXPECT_TRUE(z.beyond_data);
  EXPECT_LE(z.densest_phi, 0.62);
  EXPECT_GT(z.densest_gn, 0.1);
  EXPECT_NEAR(z.densest_gn, F(z.densest_phi), 0.05);
  // data past the zero: measured inside
  pts.push_back(point(0.630, 0.01, FlowFamily::family_chute, 9));
  EXPECT_FALSE(assess_zero(pts, F.zero()).beyond_data);
  // no zero at all (the +sqrt branch): beyond
  EXPECT_TRUE(assess_zero(pts, std::nan("")).beyond_data);
}

TEST(FDiagnostics, AFamilyOffsetIsMeasuredAtEqualPhi) {
  // gravity 8 % above the chutes' F everywhere: its residual against the chutes' F is ln 1.08 in every bin,
  // and the chutes' against gravity's is -ln 1.08; gravity spans less Phi, so the chutes are compared only there
  std::vector<Point> pts = family(FlowFamily::family_chute, 0, 4, 0.54, 0.625, 1.0);
  const auto grav = family(FlowFamily::family_gravity, 10, 4, 0.56, 0.61, 1.08);
  pts.insert(pts.end(), grav.begin(), grav.end());
  const FamilyComparison c = compare_families(pts, {2.0, 0.58, 0.012, 0.048});
  ASSERT_EQ(c.fits.size(), 2u);
  for (const auto& f : c.fits) EXPECT_TRUE(f.ok) << f.error;
  ASSERT_EQ(c.residuals.size(), 2u);
  for (const auto& r : c.residuals) {
    const double expect = r.family == FlowFamily::family_gravity ? std::log(1.08) : -std::log(1.08);
    EXPECT_NEAR(r.overall.mean, expect, 2e-3) << ngf::io::family_name(r.family);
    EXPECT_EQ(r.overall.flows, 4u);
    for (const auto& b : r.bins) EXPECT_NEAR(b.residual.mean, expect, 5e-3);
    if (r.family == FlowFamily::family_chute)
      for (const auto& b : r.bins) EXPECT_TRUE(b.phi_hi > 0.56 - 1e-9 && b.phi_lo < 0.61 + 1e-9);
  }
  // a family too small to fit says why, and nothing is compared against it
  std::vector<Point> few = family(FlowFamily::family_chute, 0, 4, 0.54, 0.625, 1.0);
  few.push_back(point(0.58, 1.5, FlowFamily::family_planar, 20));
  const FamilyComparison c2 = compare_families(few, {2.0, 0.58, 0.012, 0.048});
  for (const auto& f : c2.fits)
    if (f.family == FlowFamily::family_planar) EXPECT_NE(f.error.find("too few"), std::string::npos);
  for (const auto& r : c2.residuals) EXPECT_NE(r.against, FlowFamily::family_planar);
}

TEST(FDiagnostics, LnIDependenceAtFixedPhi) {
  // g d/dv = F(Phi) I^0.2 with I varying independently of Phi: the within-bin slope is 0.2 exactly
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> pts;
  for (int f = 0; f < 6; ++f)
    for (int k = 0; k < 20; ++k) {
      const double phi = 0.55 + 0.06 * u(rng), I = std::exp(-8 + 6 * u(rng));
      pts.push_back(point(phi, F(phi) * std::pow(I, 0.2), FlowFamily::family_chute, f, I));
    }
  auto d = ln_I_dependence(pts, 0.0005);  // narrow bins: F barely changes inside one
  ASSERT_TRUE(d);
  EXPECT_NEAR(d->slope, 0.2, 0.01);
  EXPECT_EQ(d->flows, 6u);
  EXPECT_GT(d->se_jackknife, 0);
  // no I dependence: slope 0 within its error
  for (auto& p : pts) p.gn = F(p.phi);
  d = ln_I_dependence(pts, 0.0005);
  ASSERT_TRUE(d);
  EXPECT_LT(std::abs(d->slope), 0.01);
  // too few points
  EXPECT_FALSE(ln_I_dependence({pts[0], pts[1]}));
}

// ngf-fit's parameter file when one branch of F failed to fit (found on an analysis variant of the cell
// study: the -sqrt branch's w undetermined): that branch has no RMS of ln residuals, so the file leaves
// F_ln_rms_minus out (a NaN row made the writer refuse the whole file), names the criterion's branch and
// says the other failed; with no branch's RMS at all, neither the criterion nor its row.
TEST(FitParameters, ABranchThatFailedHasNoLnRms) {
  ngf::tools::FittedLaws L;
  ngf::tools::FFit f;
  HyperbolaBranches::Branch minus{-1}, plus{+1};
  minus.error = "w is not determined by the data";
  plus.ok = true;
  plus.fit.r.p = {0.3, 0.6, 0.0, 0.05};
  plus.fit.r.se = {0.01, 0.001, 0.0, 0.002};
  plus.fit.r.covariance.assign(4, std::vector<double>(4, 0.0));
  plus.fit.r.points = 100, plus.fit.r.dof = 96, plus.fit.r.chi2 = 96;
  f.branches.branches = {minus, plus};
  f.best = 1;
  f.law = Hyperbola{0.3, 0.6, 0.0, 0.05, +1};
  f.zero = std::nan("");
  f.ln_rms = {std::nan(""), 0.165};
  f.branch_by_ln_rms = +1;
  L.F = f;
  const ngf::io::ParameterFile pf = ngf::tools::parameter_file(L);
  EXPECT_EQ(pf.find("F_ln_rms_minus"), nullptr);
  ASSERT_NE(pf.find("F_ln_rms_plus"), nullptr);
  EXPECT_DOUBLE_EQ(pf.find("F_ln_rms_plus")->value, 0.165);
  EXPECT_DOUBLE_EQ(pf.value("F_branch_by_ln_rms"), 1);
  for (const auto& p : pf.parameters) EXPECT_TRUE(std::isfinite(p.value)) << p.name;
  EXPECT_EQ(pf.meta.text("F_branch_criteria"), "intrinsic scatter: plus (used); RMS of ln residuals: plus (agree); the other branch failed to fit");
  const std::string report = ngf::tools::fit_report(L);
  EXPECT_NE(report.find("failed (w is not determined by the data)"), std::string::npos);
  EXPECT_NE(report.find("by the RMS of ln residuals (+sqrt 0.165) the **+sqrt** branch: the criteria agree"), std::string::npos);

  L.F->ln_rms = {std::nan(""), std::nan("")};
  L.F->branch_by_ln_rms = 0;
  const ngf::io::ParameterFile none = ngf::tools::parameter_file(L);
  EXPECT_EQ(none.find("F_ln_rms_plus"), nullptr);
  EXPECT_EQ(none.find("F_branch_by_ln_rms"), nullptr);
  EXPECT_FALSE(none.meta.has("F_branch_criteria"));
  EXPECT_NE(ngf::tools::fit_report(L).find("no branch has an RMS of ln residuals"), std::string::npos);
}

// The ln-RMS criterion compares branches on the same points: a branch that puts flowing points beyond its
// zero (model <= 0 where g > 0: an unbounded ln residual) loses to one that puts fewer there, whatever
// the RMS over the points it can judge; with equal counts the smaller RMS wins; a failed branch (NaN)
// never wins, and with none fitted there is no choice.
TEST(FitParameters, LnRmsCriterionCountsPointsBeyondAZero) {
  using ngf::tools::branch_by_ln_rms;
  EXPECT_EQ(branch_by_ln_rms({-1, +1}, {0.155, 0.133}, {0, 0}), +1);
  EXPECT_EQ(branch_by_ln_rms({-1, +1}, {0.120, 0.133}, {0, 0}), -1);
  EXPECT_EQ(branch_by_ln_rms({-1, +1}, {0.120, 0.133}, {4, 0}), +1);  // minus judged on fewer points
  EXPECT_EQ(branch_by_ln_rms({-1, +1}, {0.160, 0.133}, {1, 3}), -1);
  EXPECT_EQ(branch_by_ln_rms({-1, +1}, {0.120, 0.133}, {2, 2}), -1);
  EXPECT_EQ(branch_by_ln_rms({-1, +1}, {std::nan(""), 0.2}, {0, 5}), +1);
  EXPECT_EQ(branch_by_ln_rms({-1, +1}, {std::nan(""), std::nan("")}, {0, 0}), 0);

  // the parameter file and the report say how many points a branch left out
  ngf::tools::FittedLaws L;
  ngf::tools::FFit f;
  HyperbolaBranches::Branch minus{-1}, plus{+1};
  for (auto* b : {&minus, &plus}) {
    b->ok = true;
    b->fit.r.p = {0.3, 0.6, 0.0, 0.05};
    b->fit.r.se = {0.01, 0.001, 0.0, 0.002};
    b->fit.r.covariance.assign(4, std::vector<double>(4, 0.0));
    b->fit.r.points = 100, b->fit.r.dof = 96, b->fit.r.chi2 = 96;
  }
  f.branches.branches = {minus, plus};
  f.best = 0;
  f.law = Hyperbola{0.3, 0.6, 0.0, 0.05, -1};
  f.zero = 0.64;
  f.ln_rms = {0.120, 0.133};
  f.beyond_zero = {4, 0};
  f.branch_by_ln_rms = branch_by_ln_rms({-1, +1}, f.ln_rms, f.beyond_zero);
  L.F = f;
  const ngf::io::ParameterFile pf = ngf::tools::parameter_file(L);
  EXPECT_DOUBLE_EQ(pf.value("F_branch_by_ln_rms"), 1);
  EXPECT_EQ(pf.meta.text("F_branch_criteria"),
            "intrinsic scatter: minus (used); RMS of ln residuals: plus (disagree); minus: 4 flowing points beyond its "
            "zero (left out of its RMS; the fewer such points wins first)");
  EXPECT_NE(ngf::tools::fit_report(L).find("−sqrt 0.120 with 4 flowing points beyond its zero left out, +sqrt 0.133; "
                                           "fewer points beyond a zero win first) the **+sqrt** branch: **the criteria disagree**"),
            std::string::npos);
}

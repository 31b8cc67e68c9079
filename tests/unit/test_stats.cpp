// stats/ and study/: the jackknife, the paired comparison and its verdicts, group means and bins, and the
// cell study's numbers, each against an answer known without the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

#include "io/profile_format.hpp"
#include "stats/group_mean.hpp"
#include "stats/jackknife.hpp"
#include "stats/paired.hpp"
#include "study/cell_study.hpp"

using namespace ngf;

namespace {
double mean_of(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }
double sd_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}
// the leave-one-out means of x
std::vector<double> loo_means(const std::vector<double>& x) {
  std::vector<double> t;
  const double sum = std::accumulate(x.begin(), x.end(), 0.0);
  for (double v : x) t.push_back((sum - v) / static_cast<double>(x.size() - 1));
  return t;
}
}  // namespace

// For the mean the jackknife's error is exactly the textbook s/sqrt(n) (Efron & Tibshirani, ch. 11).
TEST(Jackknife, OfTheMeanIsTheStandardErrorOfTheMean) {
  const std::vector<double> x = {0.31, 0.27, 0.35, 0.22, 0.40, 0.29, 0.33};
  EXPECT_NEAR(stats::jackknife_se(loo_means(x)), sd_of(x) / std::sqrt(7.0), 1e-14);
  const std::vector<double> two = {1.0, 3.0};  // s = sqrt(2), se = 1
  EXPECT_NEAR(stats::jackknife_se(loo_means(two)), 1.0, 1e-14);
  EXPECT_EQ(stats::jackknife_se(std::vector<double>{0.5}), 0.0);  // one estimate: no error
  EXPECT_EQ(stats::jackknife_se(std::vector<double>{}), 0.0);
}

// Its variance over many samples is the statistic's variance: the mean of n draws of N(0, sigma) has
// variance sigma^2/n, and the mean of the jackknife's variance over 4000 samples meets it to 3 %.
TEST(Jackknife, VarianceMatchesTheAnalyticOne) {
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> N(5.0, 0.2);
  const int n = 10, trials = 4000;
  double sum_var = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(n);
    for (auto& v : x) v = N(rng);
    const double se = stats::jackknife_se(loo_means(x));
    sum_var += se * se;
  }
  EXPECT_NEAR(sum_var / trials / (0.04 / n), 1.0, 0.03);
}

// Welford's update keeps an error tiny beside its value (a packing fraction's ~1e-9 on 0.6): estimates
// 1024 + k 2^-30 (exact in binary) have the jackknife error sqrt(7/8 * 42) 2^-30 exactly.
TEST(Jackknife, NoCancellationForTinyErrors) {
  stats::Jackknife j;
  for (int k = 0; k < 8; ++k) j.add(1024.0 + std::ldexp(static_cast<double>(k), -30));
  const double exact = std::sqrt(7.0 / 8 * 42) * std::ldexp(1.0, -30);
  EXPECT_NEAR(j.standard_error(), exact, 1e-9 * exact);
}

namespace {
stats::PairedInput own(double b, double se_b, double r, double se_r) {
  stats::PairedInput in;
  in.base = {b, se_b, std::nullopt};
  in.run = {r, se_r, std::nullopt};
  return in;
}
}  // namespace

TEST(PairedShift, ShiftErrorSpreadAndTheirRoles) {
  auto in = own(0.40, 0.03, 0.45, 0.04);
  in.variants = {{0.41, 0.47}, {0.39, 0.43}, {std::nullopt, 0.5}};  // the third measures one side only
  const auto s = stats::paired_shift(in);
  EXPECT_NEAR(s.shift, 0.05, 1e-15);  // run - base
  EXPECT_NEAR(s.statistical_error, 0.05, 1e-15);  // sqrt(0.03^2 + 0.04^2)
  EXPECT_EQ(s.variants_measured, 2u);
  // the variants' shifts 0.06 and 0.04 about 0.05: RMS 0.01
  EXPECT_NEAR(s.spread, 0.01, 1e-12);
  EXPECT_NEAR(s.lowest, 0.04, 1e-12);
  EXPECT_NEAR(s.highest, 0.06, 1e-12);
  EXPECT_NEAR(s.base_spread, 0.01, 1e-12);
  EXPECT_NEAR(s.run_spread, std::sqrt((0.02 * 0.02 + 0.02 * 0.02) / 2), 1e-12);
  EXPECT_NEAR(s.total_error, std::sqrt(0.05 * 0.05 + 0.01 * 0.01), 1e-12);
  EXPECT_EQ(s.outcome, stats::Outcome::not_resolved);
  // base and run swapped: the shift's sign flips, its errors do not
  auto sw = own(0.45, 0.04, 0.40, 0.03);
  sw.variants = {{0.47, 0.41}, {0.43, 0.39}};
  const auto t = stats::paired_shift(sw);
  EXPECT_NEAR(t.shift, -0.05, 1e-15);
  EXPECT_NEAR(t.total_error, s.total_error, 1e-15);
  EXPECT_NEAR(t.lowest, -0.06, 1e-12);
}

// The rule fixed before the data: resolved at 2 total errors, on either side of it.
TEST(PairedShift, VerdictFlipsAtTwoTotalErrors) {
  // statistical 0.03 (0.018, 0.024), spread 0.04 (variant shifts s +- 0.04): total 0.05, the line at 0.1
  auto at = [](double shift) {
    auto in = own(1.0, 0.018, 1.0 + shift, 0.024);
    in.variants = {{1.0, 1.0 + shift + 0.04}, {1.0, 1.0 + shift - 0.04}};
    return stats::paired_shift(in);
  };
  EXPECT_NEAR(at(0.1).total_error, 0.05, 1e-12);
  EXPECT_EQ(at(0.1001).outcome, stats::Outcome::resolved);
  EXPECT_EQ(at(0.0999).outcome, stats::Outcome::not_resolved);
  EXPECT_EQ(at(-0.1001).outcome, stats::Outcome::resolved);
  EXPECT_EQ(at(-0.0999).outcome, stats::Outcome::not_resolved);
  EXPECT_NEAR(at(0.12).in_total_errors(), 2.4, 1e-9);
}

TEST(PairedShift, NamedOutcomes) {
  // not measured on both
  stats::PairedInput none;
  none.base = {0.5, 0.1, std::nullopt};
  EXPECT_EQ(stats::paired_shift(none).outcome, stats::Outcome::not_measured);
  // no statistical error: the spread alone never resolves, however large the shift
  auto nostat = own(1.0, 0, 2.0, 0);
  nostat.variants = {{1.0, 2.01}};
  EXPECT_EQ(stats::paired_shift(nostat).outcome, stats::Outcome::not_judged_no_statistical_error);
  EXPECT_EQ(stats::paired_shift(own(1.0, 0, 2.0, 0)).outcome, stats::Outcome::not_judged_no_error);
  // a 20-flow number: the jackknife's errors are the statistical ones, the fit's own are not
  stats::PairedInput shared;
  shared.model = stats::ErrorModel::one_flow_of_many;
  shared.base = {0.42, 0.02, 0.003};
  shared.run = {0.43, 0.02, 0.004};
  EXPECT_NEAR(stats::paired_shift(shared).statistical_error, 0.005, 1e-15);
  EXPECT_EQ(stats::paired_shift(shared).outcome, stats::Outcome::resolved);
  shared.run.jackknife_se.reset();  // a side without its jackknife: no statistical error
  EXPECT_EQ(stats::paired_shift(shared).outcome, stats::Outcome::not_judged_no_error);
  // a number that does not depend on the flow: its jackknife moves on neither side, nor its value
  stats::PairedInput free = shared;
  free.base = {0.39, 0.015, 0.0};
  free.run = {0.39, 0.015, 0.0};
  EXPECT_EQ(stats::paired_shift(free).outcome, stats::Outcome::unaffected);
  // F's zero beyond the data on both sides: a resolved shift is the extrapolation moving
  auto ex = shared;
  ex.run.jackknife_se = 0.004;
  ex.extrapolated = true;
  EXPECT_EQ(stats::paired_shift(ex).outcome, stats::Outcome::extrapolation_moves);
  ex.run.value = 0.421;
  EXPECT_EQ(stats::paired_shift(ex).outcome, stats::Outcome::not_resolved);
}

// Synthetic runs of m parts, each part's value drawn about a known mean: a side's mean has the
// jackknife's error over its parts. A known shift of 6 errors is resolved in every seed, none is
// resolved in ~95 % of seeds (the rule's false-alarm rate for Gaussian noise at 2 errors: 4.6 %).
TEST(PairedShift, SyntheticRunsWithKnownShiftAndNoise) {
  const int m = 10, seeds = 400;
  const double sigma = 0.05, se_side = sigma / std::sqrt(m), se_shift = std::sqrt(2.0) * se_side;
  auto side = [&](std::mt19937_64& rng, double mu) {
    std::normal_distribution<double> N(mu, sigma);
    std::vector<double> parts(m);
    for (auto& v : parts) v = N(rng);
    return stats::SideValue{mean_of(parts), stats::jackknife_se(loo_means(parts)), std::nullopt};
  };
  int resolved_null = 0, resolved_shift = 0;
  for (int s = 0; s < seeds; ++s) {
    std::mt19937_64 rng(1000 + s);
    stats::PairedInput null_in, shift_in;
    null_in.base = side(rng, 0.3);
    null_in.run = side(rng, 0.3);
    shift_in.base = side(rng, 0.3);
    shift_in.run = side(rng, 0.3 + 6 * se_shift);
    resolved_null += stats::paired_shift(null_in).outcome == stats::Outcome::resolved;
    resolved_shift += stats::paired_shift(shift_in).outcome == stats::Outcome::resolved;
  }
  EXPECT_EQ(resolved_shift, seeds);
  // (the jackknife's error from 10 parts is itself noisy: the rate is a little above 4.6 %)
  EXPECT_GT(resolved_null, 0.02 * seeds);
  EXPECT_LT(resolved_null, 0.12 * seeds);
}

TEST(GroupMean, JackknifeOverReplicates) {
  // a group of 2 layers over 4 parts: layer values per part
  const std::vector<std::vector<double>> per_part = {{0.30, 0.50}, {0.34, 0.46}, {0.26, 0.58}, {0.30, 0.42}};
  std::vector<double> group_by_part, all(2, 0.0);
  for (const auto& p : per_part) {
    group_by_part.push_back((p[0] + p[1]) / 2);
    for (int i = 0; i < 2; ++i) all[i] += p[i] / 4;
  }
  std::vector<std::vector<double>> reps;
  for (std::size_t k = 0; k < 4; ++k) {
    std::vector<double> r(2, 0.0);
    for (std::size_t j = 0; j < 4; ++j)
      if (j != k)
        for (int i = 0; i < 2; ++i) r[i] += per_part[j][i] / 3;
    reps.push_back(r);
  }
  const auto g = stats::jackknife_group_mean(all, reps);
  EXPECT_EQ(g.count, 2u);
  EXPECT_NEAR(g.mean, 0.395, 1e-15);
  // the group mean is linear in the parts: the jackknife's error is the parts' standard error of the mean
  EXPECT_NEAR(g.standard_error, sd_of(group_by_part) / 2, 1e-14);
  EXPECT_EQ(stats::jackknife_group_mean(all, {}).standard_error, 0.0);
  EXPECT_THROW(stats::jackknife_group_mean(all, {{0.3}}), std::exception);
}

TEST(Bins, IndexAndEdges) {
  const stats::Bins b{0.625, 0.0025};
  EXPECT_EQ(b.index(0.625), 0);
  EXPECT_EQ(b.index(0.6274), 0);
  EXPECT_EQ(b.index(0.6276), 1);
  EXPECT_EQ(b.index(0.6399), 5);
  EXPECT_EQ(b.index(0.621), -2);
  EXPECT_NEAR(b.lower(5), 0.6375, 1e-15);
  EXPECT_NEAR(b.upper(5), 0.64, 1e-15);
}

namespace {
// a profile of the given layers (Phi_s, flags, g d/dv), the other columns zero
io::ProfileFile made_profile(const std::vector<double>& phi, const std::vector<double>& flags, const std::vector<double>& gn,
                             const std::string& name) {
  io::Table t;
  t.source = name;
  t.meta = {{"profile_format", io::profile_format_tag}, {"d_m", "0.0008"}, {"rho_s_kg_per_m3", "2500"}, {"kn_N_per_m", "4000"},
            {"kappa", "80000"}, {"averaged_window_s", "2.5"}, {"layer_width_m", "0.0004"}, {"family", "chute"}};
  io::ProfileColumns c;
  for (std::size_t j = 0; j < phi.size(); ++j) {
    c.layer.push_back(static_cast<double>(j));
    c.z.push_back(0.0004 * static_cast<double>(j));
    c.z_over_d.push_back(0.5 * static_cast<double>(j));
    c.flags.push_back(flags[j]);
  }
  for (int q = 0; q < io::quantity_count; ++q) {
    c.value[q].assign(phi.size(), 0.0);
    c.error[q].assign(phi.size(), 0.001);
  }
  c.value[io::q_packing_fraction_smoothed] = phi;
  c.value[io::q_normalized_fluidity] = gn;
  c.value[io::q_strain] = std::vector<double>(phi.size(), 4.0);
  io::set_profile_columns(t, std::move(c));
  t.row_line.resize(phi.size());
  return io::read_profile(std::move(t));
}
}  // namespace

// The dense end of a made-up profile: which layers count, their mean, and the jackknife over replicates.
TEST(CellStudy, DenseEndOfAKnownProfile) {
  // layers: a wall layer, two unflagged dense ones, an unflagged one below 0.63, two in the creeping core
  const std::vector<double> phi = {0.645, 0.632, 0.638, 0.60, 0.641, 0.633};
  const std::vector<double> flags = {1, 0, 0, 0, 2, 2};
  const std::vector<double> gn = {9.0, 0.30, 0.34, 0.8, 0.10, 0.20};
  const auto p = made_profile(phi, flags, gn, "p");
  // replicates: the dense pair's mean is 0.31 and 0.33 (and 0.32 in a third), the core's 0.12, 0.18, 0.15
  const auto r1 = made_profile(phi, flags, {9, 0.28, 0.34, 0.8, 0.08, 0.16}, "r1");
  const auto r2 = made_profile(phi, flags, {9, 0.30, 0.36, 0.8, 0.12, 0.24}, "r2");
  const auto r3 = made_profile(phi, flags, {9, 0.30, 0.34, 0.8, 0.10, 0.20}, "r3");
  const auto d = study::dense_end(p, {r1, r2, r3});
  EXPECT_EQ(d.unflagged, 3u);
  EXPECT_DOUBLE_EQ(*d.densest_phi, 0.638);
  ASSERT_TRUE(d.dense && d.core);
  EXPECT_EQ(d.dense->mean.count, 2u);
  EXPECT_NEAR(d.dense->mean.mean, 0.32, 1e-15);
  // leave-one-out means 0.31, 0.33, 0.32: sqrt(2/3 * 0.0002)
  EXPECT_NEAR(d.dense->mean.standard_error, std::sqrt(2.0 / 3 * 2e-4), 1e-14);
  EXPECT_EQ(d.core->mean.count, 2u);
  EXPECT_EQ(d.core->unflagged, 0u);
  EXPECT_NEAR(d.core->mean.mean, 0.15, 1e-15);
  EXPECT_NEAR(d.core->mean.standard_error, std::sqrt(2.0 / 3 * (0.03 * 0.03 + 0.03 * 0.03)), 1e-14);
  EXPECT_NEAR(d.core_mean_strain, 4.0, 1e-15);
  // 2.5 s at V0 = sqrt(6 P0/(pi rho_s)), P0 = kn/(kappa d) = 62.5 Pa: 2.5 * 0.0892 / 0.0008
  EXPECT_NEAR(d.window_d_over_V0, 2.5 * std::sqrt(6 * 62.5 / (M_PI * 2500)) / 0.0008, 1e-9);
  // a replicate that lacks a layer of the group is refused, naming it
  const auto short_rep = made_profile({0.645, 0.632}, {1, 0}, {9, 0.3}, "short");
  try {
    study::dense_end(p, {short_rep});
    FAIL() << "a replicate without the group's layers was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("short: the jackknife profile lacks layer 2"), std::string::npos) << e.what();
  }
}

TEST(CellStudy, CoreBinsAndPooled) {
  const std::vector<double> phi = {0.6251, 0.6262, 0.6301, 0.6360, 0.6440, 0.6460, 0.62};
  const std::vector<double> flags = {0, 2, 0, 2, 0, 2, 0};
  const auto base = made_profile(phi, flags, {0.5, 0.4, 0.36, 0.2, 0.3, 0.1, 0.9}, "base");
  const auto run = made_profile(phi, flags, {0.6, 0.4, 0.36, 0.3, 0.4, 0.1, 0.9}, "run");
  const auto c = study::compare_cores("x", base, {}, run, {});
  // bins 0 (0.6251, 0.6262), 2 (0.6301), 4 (0.6360), 7 (0.6440), 8 (0.6460); 0.62 in none
  ASSERT_EQ(c.bins.size(), 5u);
  EXPECT_EQ(c.bins[0].index, 0);
  EXPECT_EQ(c.bins[0].base->mean.count, 2u);
  EXPECT_EQ(c.bins[0].base->unflagged, 1u);
  EXPECT_NEAR(c.bins[0].base->mean.mean, 0.45, 1e-15);
  EXPECT_EQ(c.bins[4].index, 8);
  // pooled: 0.635-0.645, the layers at 0.6360 and 0.6440
  ASSERT_TRUE(c.pooled_base && c.pooled_run);
  EXPECT_NEAR(c.pooled_base->mean.mean, 0.25, 1e-15);
  EXPECT_NEAR(c.pooled_shift(), 0.10, 1e-15);  // run - base
}

TEST(CellStudy, HeadlineJackknifeAndTheVerdictsOfAComparison) {
  // a quantity on both sides, the jackknife's headlines moving by known amounts
  std::map<std::string, stats::SideValue> base, run;
  base["own_A"] = {0.417, 0.032, std::nullopt};
  run["own_A"] = {0.425, 0.037, std::nullopt};
  base["A_gravity"] = {0.39, 0.015, 0.0};
  run["A_gravity"] = {0.39, 0.015, 0.0};
  base["F_zero_phi"] = {0.66, 0.01, 0.0005};
  run["F_zero_phi"] = {0.664, 0.01, 0.0005};
  base["F_zero_beyond_data"] = run["F_zero_beyond_data"] = {1.0, 0, std::nullopt};
  const auto c = study::compare_runs("r", "f", "chute-fv-90", 10, false, base, run, {});
  auto find = [&](const std::string& k) {
    for (const auto& q : c.quantities)
      if (q.quantity.key == k) return q;
    throw std::runtime_error("no " + k);
  };
  EXPECT_EQ(find("own_A").shift.outcome, stats::Outcome::not_resolved);
  EXPECT_EQ(find("A_gravity").shift.outcome, stats::Outcome::unaffected);
  EXPECT_TRUE(find("F_zero_phi").extrapolated);
  EXPECT_EQ(find("F_zero_phi").shift.outcome, stats::Outcome::extrapolation_moves);
  EXPECT_EQ(find("dense_g").shift.outcome, stats::Outcome::not_measured);
  EXPECT_EQ(c.quantities.size(), study::chute_quantities().size() + study::headline_quantities().size());
}

#include "stats/bracket.hpp"

namespace {
// a layer of candidate c stops below a known threshold (H = 0.33 d a row, stops below 20.5 rows):
// runs the bisection to its end and returns the step that closed it and the tests it asked for
stats::BracketStep bisect(long lo, long hi, double tol, double threshold_rows, int& asked, bool undecided_first = false) {
  std::vector<stats::BracketTest> tests;
  asked = 0;
  for (int guard = 0; guard < 100; ++guard) {
    const auto s = stats::next_bracket_step(tests, lo, hi, tol, 300);
    if (s.kind != stats::BracketStep::test) return s;
    ++asked;
    // (the first time a candidate is run it can be undecided: it is asked again, twice as long)
    bool seen = false;
    for (const auto& t : tests) seen |= t.candidate == s.candidate;
    const auto r = undecided_first && !seen ? stats::BracketTest::undecided
                   : s.candidate < threshold_rows ? stats::BracketTest::below : stats::BracketTest::above;
    tests.push_back({s.candidate, r, 0.33 * static_cast<double>(s.candidate), s.duration});
  }
  ADD_FAILURE() << "the bisection did not close";
  return {};
}
}  // namespace

TEST(Bracket, ClosesOnAKnownThreshold) {
  int asked = 0;
  // tolerance 1 d = 3 rows: a bracket of width <= 0.99 d around 20.5 rows
  const auto s = bisect(10, 60, 1.0, 20.5, asked);
  ASSERT_EQ(s.kind, stats::BracketStep::closed);
  EXPECT_LE(s.below, 20);
  EXPECT_GE(s.above, 21);
  EXPECT_LE(s.x_above - s.x_below, 1.0);
  EXPECT_FALSE(s.at_resolution);
  EXPECT_GT(s.midpoint(), 0.33 * 20.5 - 0.5);
  EXPECT_LT(s.midpoint(), 0.33 * 20.5 + 0.5);
  EXPECT_LE(asked, 2 + 6);  // the ends, then a halving per step of a 50-row interval
  // a tolerance below one row: closed at the lattice's resolution, adjacent rows
  const auto r = bisect(10, 60, 0.1, 20.5, asked);
  EXPECT_EQ(r.kind, stats::BracketStep::closed);
  EXPECT_EQ(r.below, 20);
  EXPECT_EQ(r.above, 21);
  EXPECT_TRUE(r.at_resolution);
  // undecided tests are rerun twice as long, and the bracket is the same
  const auto u = bisect(10, 60, 0.1, 20.5, asked, true);
  EXPECT_EQ(u.below, 20);
  EXPECT_EQ(u.above, 21);
}

TEST(Bracket, RerunsAndEndsThatContradict) {
  std::vector<stats::BracketTest> t = {{10, stats::BracketTest::undecided, 3.3, 300}};
  auto s = stats::next_bracket_step(t, 10, 60, 1, 300);
  EXPECT_EQ(s.kind, stats::BracketStep::test);
  EXPECT_EQ(s.candidate, 10);
  EXPECT_EQ(s.duration, 600);
  t.push_back({10, stats::BracketTest::undecided, 3.3, 600});
  EXPECT_EQ(stats::next_bracket_step(t, 10, 60, 1, 300).duration, 1200);
  t.push_back({10, stats::BracketTest::above, 3.3, 1200});
  s = stats::next_bracket_step(t, 10, 60, 1, 300);
  EXPECT_EQ(s.kind, stats::BracketStep::failed);
  EXPECT_EQ(s.why, "the thin end did not stop");
  t = {{10, stats::BracketTest::below, 3.3, 300}, {60, stats::BracketTest::below, 19.8, 300}};
  EXPECT_EQ(stats::next_bracket_step(t, 10, 60, 1, 300).why, "the thick end did not flow");
  // the first decided test of a candidate is its result (a test is deterministic)
  t = {{10, stats::BracketTest::below, 3.3, 300}, {60, stats::BracketTest::above, 19.8, 300}, {35, stats::BracketTest::above, 11.5, 300}};
  s = stats::next_bracket_step(t, 10, 60, 1, 300);
  EXPECT_EQ(s.candidate, 22);  // (10 + 35) / 2
  EXPECT_EQ(s.below, 10);
  EXPECT_EQ(s.above, 35);
}

#include <fstream>
#include <sstream>

#include "core/material.hpp"
#include "study/travel_plan.hpp"
#include "core/error.hpp"
#include "stats/beats.hpp"

TEST(Beats, TheRuleFixedBeforeTheData) {
  EXPECT_TRUE(stats::beats(0.1, 0.21));
  EXPECT_FALSE(stats::beats(0.1, 0.2));  // strictly below half
  EXPECT_FALSE(stats::beats(0.3, 0.2));
  EXPECT_TRUE(stats::beats(0.1, 0.31, 3));
  EXPECT_EQ(stats::beat_factor, 2.0);
}

// V0 has two homes: the deck's (material.lmp, which sets the chains' sampled window in d/V0) and the
// analysis' (core/material.hpp, which reads a profile's window in d/V0): the same formula, the same number.
TEST(Material, TheDecksV0IsTheAnalysis) {
  std::ifstream in(std::string(NGF_SAMPLES) + "/../lammps-inputs/material.lmp");
  ASSERT_TRUE(in) << "no lammps-inputs/material.lmp";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string deck = ss.str();
  EXPECT_NE(deck.find("variable V0       equal sqrt(6*${P0}/(PI*${rho_s}))"), std::string::npos)
      << "material.lmp's V0 is no longer sqrt(6 P0/(pi rho_s)): change core/material.hpp with it";
  EXPECT_NE(deck.find("variable P0       equal 62.5"), std::string::npos);
  EXPECT_NE(deck.find("variable kn       equal ${kappa}*${P0}*${d}"), std::string::npos) << "P0 = kn/(kappa d) no more";
  // P0 = 62.5 Pa, rho_s = 2500: V0 = 0.21851 m/s; P0 from kn = kappa P0 d
  EXPECT_NEAR(core::reference_velocity(62.5, 2500), std::sqrt(6 * 62.5 / (std::numbers::pi * 2500)), 1e-15);
  EXPECT_NEAR(core::reference_pressure(4000, 80000, 8e-4), 62.5, 1e-12);
  EXPECT_NEAR(core::in_d_over_V0(1.0, 4000, 80000, 8e-4, 2500), 0.2185096861184158 / 8e-4, 1e-9);
}

// The step counts of a stiffness: tau = sqrt(500 kappa) steps (5000 at kappa 5e4, exactly), and a count at
// kappa 1e4 scaled by sqrt(kappa/1e4) (30000 at 2e5: 134164.08 -> 134164), rounded to the nearest step.
TEST(Material, StepsOfAStiffness) {
  EXPECT_EQ(core::steps_per_tau(5e4), 5000);
  EXPECT_EQ(core::steps_per_tau(8e4), 6325);  // sqrt(4e7) = 6324.56
  EXPECT_EQ(core::steps_at_stiffness(30000, 2e5), 134164);
  EXPECT_EQ(core::steps_at_stiffness(4000000, 1e4), 4000000);
  EXPECT_EQ(core::steps_at_stiffness(20000, 4e4), 40000);
}

// A wall's travel in steps: d/V0 = sqrt(50 kappa) steps (1000 at kappa 2e4, exactly), the same as material.lmp's
// dt = sqrt(m/(50 kn)) and V0 = sqrt(6 P0/(pi rho_s)) give from SI numbers; 10 d at 0.1 V0 take 100 d/V0.
TEST(Material, StepsOfAWallsTravel) {
  EXPECT_DOUBLE_EQ(core::steps_per_d_over_V0(2e4), 1000);
  const double d = 8e-4, P0 = 62.5, rho = 2500, kappa = 3e4;
  const double m = rho * std::numbers::pi * d * d * d / 6, kn = kappa * P0 * d;
  EXPECT_NEAR(core::steps_per_d_over_V0(kappa), d / core::reference_velocity(P0, rho) / std::sqrt(m / (50 * kn)), 1e-9);
  EXPECT_EQ(core::steps_for_travel(10, 0.1, 2e4), 100000);
  EXPECT_EQ(core::steps_for_travel(1, 0.003, 3e4), 408248);  // 1224.7449 / 0.003 = 408248.3
}

// A chain planned by the wall's travel (study/travel_plan.hpp): at kappa 2e4 and 0.1 V0 one d of travel is 10000
// steps: 15 d of approach in 3 legs of 50000, 25 d sampled in 5 parts of 5 d of 20 frames; 12 d in parts of 5 d
// rounds up to 3 legs of 40000; 30 frames make a part of 49980 steps (whole frames); a goal below one part and a
// part too short for its frames refused
TEST(Material, ATravelPlan) {
  const study::TravelPlan p = study::travel_plan(15, 5, 25, 20, 0.1, 2e4);
  EXPECT_EQ(p.approach_steps, 150000);
  EXPECT_EQ(p.n_segments, 3);
  EXPECT_EQ(p.segment_steps, 50000);
  EXPECT_EQ(p.part_steps, 50000);
  EXPECT_EQ(p.n_parts, 5);
  EXPECT_EQ(p.frames_total, 100);
  const study::TravelPlan q = study::travel_plan(12, 5, 24, 30, 0.1, 2e4);
  EXPECT_EQ(q.n_segments, 3);
  EXPECT_EQ(q.segment_steps, 40000);
  EXPECT_EQ(q.part_steps, 49980);
  EXPECT_EQ(q.n_parts, 5);
  EXPECT_EQ(study::travel_plan(0, 5, 5, 1, 0.1, 2e4).n_segments, 0);
  EXPECT_THROW(study::travel_plan(15, 5, 4, 20, 0.1, 2e4), core::UsageError);
  EXPECT_THROW(study::travel_plan(15, 1e-4, 1, 20, 0.1, 2e4), core::UsageError);
}

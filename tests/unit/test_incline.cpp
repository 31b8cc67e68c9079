// The incline study's comparisons (issue 32): a steady incline's PDE solution against the DEM, on a
// solution file made by hand so that every residual is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "io/byte_source.hpp"
#include "io/pde_format.hpp"
#include "io/stopping_brackets.hpp"
#include "tools/hstop_command.hpp"

namespace {
// nodes at z/d = 0, 0.5, ..., 2.5 (d = 1 mm), the interval's first layer at 1 d; g_dem = 10 + z/d,
// NGF's g = g_dem e^0.1, the local one g_dem e^-0.3; NGF's velocity is the DEM's
ngf::io::PdeFile made(const std::string& bottom) {
  ngf::io::Table t;
  t.source = "made.pde.tsv";
  t.meta.set(ngf::io::pde_format_key, ngf::io::pde_format_tag);
  t.meta.set(ngf::io::key::flow, "made-incline");
  t.meta.set(ngf::io::pde_key_A, "0.4");
  t.meta.set(ngf::io::pde_key_mu_s, "0.37");
  t.meta.set(ngf::io::pde_key_mu_2, "0.95");
  t.meta.set(ngf::io::pde_key_b, "1");
  t.meta.set(ngf::io::pde_key_bottom_bc, bottom);
  t.meta.set(ngf::io::pde_key_top_bc, "neumann");
  t.meta.set(ngf::io::pde_key_first_layer_d, "1");
  std::array<std::vector<double>, ngf::io::pde_column_count> c;
  for (int i = 0; i < 6; ++i) {
    const double zd = 0.5 * i, gd = 10 + zd;
    const double g = i ? gd * std::exp(0.1) : 0.0, gl = gd * std::exp(-0.3), v = 0.01 * zd;
    const double row[] = {zd * 1e-3, zd, 0.45, 100, 1e-3, g, gl, gd, 0, 0.45 * g, v, v};
    for (int k = 0; k < ngf::io::pde_column_count; ++k) c[k].push_back(row[k]);
  }
  ngf::io::set_pde_columns(t, std::move(c), {});
  return ngf::io::read_pde(std::move(t));
}
}  // namespace

TEST(Incline, SteadyProfileResidualsAreTheKnownOnes) {
  const auto s = ngf::tools::compare_steady_incline(made("zero: g = 0 at the base's surface"));
  EXPECT_EQ(s.flow, "made-incline");
  EXPECT_EQ(s.nodes, 4u) << "the nodes from the interval's first layer (1 d) up";
  EXPECT_NEAR(s.rms_ln_g_ngf, 0.1, 1e-12);
  EXPECT_NEAR(s.bias_ln_g_ngf, 0.1, 1e-12);
  EXPECT_NEAR(s.rms_ln_g_local, 0.3, 1e-12);
  EXPECT_NEAR(s.bias_ln_g_local, -0.3, 1e-12);
  EXPECT_TRUE(s.ngf_beats_local());
  EXPECT_NEAR(s.rms_v_ngf, 0, 1e-15);
  // the local velocity: mu g_local integrated from the base's velocity (0) by the trapezoid rule
  double v = 0, e = 0;
  for (int i = 1; i < 6; ++i) {
    const double a = 10 + 0.5 * (i - 1), b = 10 + 0.5 * i;
    v += 0.5 * 0.45 * std::exp(-0.3) * (a + b) * 0.5e-3;
    EXPECT_NEAR(s.v_local[i], v, 1e-15) << i;
    if (i >= 2) e += std::pow((v - 0.005 * i) / 0.025, 2);
  }
  EXPECT_NEAR(s.rms_v_local, std::sqrt(e / 4), 1e-12);
  EXPECT_THROW(ngf::tools::compare_steady_incline(made("dirichlet g = 3 1/s (DEM g at the end)")), ngf::core::InputError);
}

// The verdict over A's systematic spread is the verdict at A - spread and at A + spread, each against the
// local rheology's RMS by the stated factor: the same when both agree with it at A, changed when either
// does not (the residual RMS need not be monotonic in A).
TEST(Incline, VerdictOverTheSpreadOfAComparesBothEnds) {
  ngf::tools::StoppingComparison c;
  c.rms_local_deg = 2.0;
  c.rms_ngf_deg[0] = 0.5;  // beats: 0.5 x 2 < 2
  c.rms_ngf_at_spread_deg[0] = 0.9, c.rms_ngf_at_spread_deg[1] = 0.3;
  EXPECT_TRUE(c.ngf_beats_local());
  EXPECT_TRUE(c.verdict_holds_over_spread());
  c.rms_ngf_at_spread_deg[0] = 1.2;  // 1.2 x 2 > 2: not at A - spread
  EXPECT_FALSE(c.verdict_holds_over_spread());
  c.rms_ngf_at_spread_deg[0] = 0.9, c.rms_ngf_at_spread_deg[1] = 1.01;  // nor at A + spread
  EXPECT_FALSE(c.verdict_holds_over_spread());
  c.rms_ngf_deg[0] = 1.5, c.rms_ngf_at_spread_deg[0] = 1.4, c.rms_ngf_at_spread_deg[1] = 1.6;  // does not beat, at all three
  EXPECT_FALSE(c.ngf_beats_local());
  EXPECT_TRUE(c.verdict_holds_over_spread());
}

// The verdict over the protocols: each protocol's RMS (its brackets in place of the baseline's) against the
// local rheology's by the same factor; the same when every protocol agrees with the baseline's verdict.
TEST(Incline, VerdictOverTheProtocolsComparesEachProtocol) {
  ngf::tools::StoppingComparison c;
  c.rms_local_deg = 2.0;
  c.rms_ngf_deg[0] = 1.5;  // does not beat: 1.5 x 2 > 2
  EXPECT_TRUE(c.verdict_holds_over_protocols()) << "no protocol: nothing changes it";
  c.protocols.push_back({"cell 20 d x 20 d", {}, 1.2});
  EXPECT_TRUE(c.verdict_holds_over_protocols());
  c.protocols.push_back({"a stricter criterion", {}, 0.9});  // 0.9 x 2 < 2: beats under this one
  EXPECT_FALSE(c.verdict_holds_over_protocols());
}

// The bracket reader keeps the protocol line ("# stopped: ..."), refuses a second one, and reads a file
// without one (brackets made before hstop.sh wrote it) with an empty protocol.
TEST(Incline, BracketReaderKeepsTheProtocol) {
  const std::string tests = "#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n23\t800\t4\tstopped\t300\t10\n"
                            "23\t1000\t6\tflowing\t300\t20\n#h_stop\t23\t4\t6\t5\t1\n";
  auto src = ngf::io::bytes_source("b.tsv", "# stopped: ke < 1e-4 m G d for 20 tau; kappa 5e4; cell 20 d x 20 d\n" + tests);
  const auto b = ngf::io::read_stopping_bracket(*src);
  EXPECT_EQ(b.protocol, "ke < 1e-4 m G d for 20 tau; kappa 5e4; cell 20 d x 20 d");
  EXPECT_EQ(b.midpoint_d(), 5);
  EXPECT_EQ(b.cpu_s, 30);
  auto none = ngf::io::bytes_source("n.tsv", tests);
  EXPECT_EQ(ngf::io::read_stopping_bracket(*none).protocol, "");
  auto twice = ngf::io::bytes_source("t.tsv", "# stopped: a\n# stopped: b\n" + tests);
  try {
    ngf::io::read_stopping_bracket(*twice);
    ADD_FAILURE() << "a second protocol line read";
  } catch (const ngf::core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.tsv:2: a second protocol line"), std::string::npos) << e.what();
  }
}

#include <numbers>

#include "pde/stopping.hpp"
#include "rheology/laws.hpp"
#include "study/incline_friction.hpp"

// The prediction under the calibration's mu (issue 47): with (tau/P)/tan theta = 1 it is the tan theta
// prediction; with a ratio r each angle is atan(mu_stop(H)/r) and the local rheology's atan(mu_s/r).
TEST(Incline, UnderTauOverPTheAnglesFollowTheRatio) {
  const ngf::rheology::MuI mu = ngf::rheology::paper_mu_i;
  const std::vector<std::vector<double>> cov(3, std::vector<double>(3, 0.0));
  std::vector<ngf::io::StoppingBracket> b(4);
  const double th[] = {21, 22, 23, 25}, lo[] = {14, 7.7, 5.3, 2.7};
  for (int k = 0; k < 4; ++k) b[k].theta_deg = th[k], b[k].h_stops_d = lo[k], b[k].h_flows_d = lo[k] + 1, b[k].source = "b";
  auto c = ngf::tools::compare_stopping(mu, cov, 0.44, 0, b, 0);
  ngf::tools::compare_under_tau_over_p(c, mu, 0.44, {1.0, 1.0});
  ASSERT_TRUE(c.tau_over_p);
  EXPECT_NEAR(c.tau_over_p->rms_ngf_deg, c.rms_ngf_deg[0], 1e-12);
  EXPECT_NEAR(c.tau_over_p->rms_local_deg, c.rms_local_deg, 1e-12);
  EXPECT_EQ(c.tau_over_p->ratio_spread, 0.0);
  ngf::tools::compare_under_tau_over_p(c, mu, 0.44, {1.04, 1.06});
  const auto& t = *c.tau_over_p;
  EXPECT_NEAR(t.ratio, 1.05, 1e-12);
  EXPECT_NEAR(t.ratio_spread, std::sqrt(2) * 0.01, 1e-12);
  EXPECT_NEAR(t.local_theta_deg, std::atan(mu.mu_s / 1.05) * 180 / std::numbers::pi, 1e-12);
  for (int k = 0; k < 4; ++k) {
    const double mu_stop = ngf::pde::stopping_friction(mu, 0.44, 1, b[k].midpoint_d(), ngf::pde::SurfaceCondition::zero_flux);
    EXPECT_NEAR(t.ngf_theta_deg[k], std::atan(mu_stop / 1.05) * 180 / std::numbers::pi, 1e-12) << k;
  }
}

TEST(Incline, FrictionOverTheSlopeOfAProfile) {
  ngf::io::Table t;
  t.source = "incline.profile.tsv";
  t.meta = {{"profile_format", ngf::io::profile_format_tag}, {"d_m", "0.0008"}, {"rho_s_kg_per_m3", "2500"}, {"theta_deg", "23"}};
  ngf::io::ProfileColumns cols;
  const double slope = std::tan(23 * std::numbers::pi / 180);
  const double ratio[] = {1.2, 1.04, 1.06, 1.05, 0.9};
  const double flags[] = {1, 0, 0, 0, 2};  // the wall layer and the creeping one are left out
  for (int j = 0; j < 5; ++j) {
    cols.layer.push_back(j), cols.z.push_back(j * 4e-4), cols.z_over_d.push_back(0.5 * j), cols.flags.push_back(flags[j]);
  }
  for (int q = 0; q < ngf::io::quantity_count; ++q) cols.value[q].assign(5, 0.0), cols.error[q].assign(5, 0.0);
  for (int j = 0; j < 5; ++j) cols.value[ngf::io::q_friction_coefficient][j] = ratio[j] * slope;
  ngf::io::set_profile_columns(t, std::move(cols));
  t.row_line.resize(5);
  const auto f = ngf::study::friction_over_slope(ngf::io::read_profile(std::move(t)));
  EXPECT_EQ(f.layers, 3u);
  EXPECT_NEAR(f.mean, 1.05, 1e-12);
  EXPECT_NEAR(f.sd, 0.01, 1e-12);
  EXPECT_EQ(f.theta_deg, 23);
}

// The free-surface condition the steady inclines select (issue 47): the top band's RMS ln(g/g_dem), and the
// rule over the inclines
#include "study/surface_condition.hpp"

namespace {
// nodes at z/d = 0, 0.5, ..., 9.5, the first layer at 1 d; ln(g/g_dem) = 0.1 z/d; a zero top's last node has g = 0
ngf::io::PdeFile tall(const std::string& top) {
  ngf::io::Table t;
  t.source = "tall.pde.tsv";
  t.meta.set(ngf::io::pde_format_key, ngf::io::pde_format_tag);
  t.meta.set(ngf::io::key::flow, "tall");
  for (const char* k : {ngf::io::pde_key_A, ngf::io::pde_key_mu_s, ngf::io::pde_key_mu_2, ngf::io::pde_key_b}) t.meta.set(k, "0.5");
  t.meta.set(ngf::io::pde_key_bottom_bc, "zero: g = 0 at the base's surface");
  t.meta.set(ngf::io::pde_key_top_bc, top);
  t.meta.set(ngf::io::pde_key_first_layer_d, "1");
  std::array<std::vector<double>, ngf::io::pde_column_count> c;
  const bool zero_top = top.rfind("zero", 0) == 0;
  for (int i = 0; i < 20; ++i) {
    const double zd = 0.5 * i, gd = 10;
    const double g = i == 0 || (zero_top && i == 19) ? 0.0 : gd * std::exp(0.1 * zd), v = 0.01 * zd;
    const double row[] = {zd * 1e-3, zd, 0.45, 100, 1e-3, g, gd, gd, 0, 0.45 * g, v, v};
    for (int k = 0; k < ngf::io::pde_column_count; ++k) c[k].push_back(row[k]);
  }
  ngf::io::set_pde_columns(t, std::move(c), {});
  return ngf::io::read_pde(std::move(t));
}
double band_rms(double top_d) {  // RMS of 0.1 z/d over the nodes z/d in [top - 4, top]
  double s = 0;
  int n = 0;
  for (double zd = 0; zd <= top_d + 1e-9; zd += 0.5)
    if (zd >= top_d - ngf::study::surface_band_d - 1e-9) s += 0.01 * zd * zd, ++n;
  return std::sqrt(s / n);
}
}  // namespace

TEST(Incline, TheTopBandOfASteadyIncline) {
  const auto n = ngf::tools::compare_steady_incline(tall("neumann"));
  EXPECT_EQ(n.surface, ngf::pde::SurfaceCondition::zero_flux);
  EXPECT_EQ(n.band_nodes, 9u);  // z/d 5.5 to 9.5
  EXPECT_NEAR(n.rms_ln_g_band, band_rms(9.5), 1e-12);
  const auto z = ngf::tools::compare_steady_incline(tall("zero: g = 0 at the free surface"));
  EXPECT_EQ(z.surface, ngf::pde::SurfaceCondition::zero_fluidity);
  EXPECT_EQ(z.band_nodes, 9u);  // the surface node (g = 0) left out: z/d 5 to 9
  EXPECT_NEAR(z.rms_ln_g_band, band_rms(9.0), 1e-12);
}

TEST(Incline, TheSurfaceConditionRule) {
  auto c = ngf::study::choose_surface({{0.3, 0.8}, {0.2, 0.7}});
  EXPECT_EQ(c.selected, 0);
  EXPECT_NEAR(c.mean_band_rms[0], 0.25, 1e-15);
  EXPECT_NEAR(c.mean_band_rms[1], 0.75, 1e-15);
  EXPECT_TRUE(c.decisive);  // 2 x 0.25 < 0.75
  c = ngf::study::choose_surface({{0.3, 0.5}});
  EXPECT_EQ(c.selected, 0);
  EXPECT_FALSE(c.decisive);  // a lean: 2 x 0.3 > 0.5
  c = ngf::study::choose_surface({{0.6, 0.2}, {0.5, 0.2}});
  EXPECT_EQ(c.selected, 1);
  EXPECT_TRUE(c.decisive);
  EXPECT_THROW(ngf::study::choose_surface({}), std::invalid_argument);
}

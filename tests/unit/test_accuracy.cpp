// ngf-accuracy's figures against exact answers: a table against itself, against a scaled copy on
// another grid, flagged layers ignored, and law residuals of data built on the fitted laws.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tools/accuracy.hpp"
#include "core/error.hpp"
#include "io/parameters.hpp"
#include "rheology/laws.hpp"

using namespace ngf;

namespace {

// z in 0..1 (n rows); x = 2 + z, se = 0.01 x; flags 0 except the rows listed
io::Table linear_table(int n, double scale, std::vector<int> flagged = {}) {
  io::Table t;
  t.source = "test";
  t.columns = {{"z", "m"}, {"flags", "1"}, {"pressure", "Pa"}, {"pressure_se", "Pa"}};
  t.data.assign(4, {});
  for (int i = 0; i < n; ++i) {
    const double z = static_cast<double>(i) / (n - 1), x = scale * (2 + z);
    const bool bad = std::find(flagged.begin(), flagged.end(), i) != flagged.end();
    t.data[0].push_back(z);
    t.data[1].push_back(bad ? 1 : 0);
    t.data[2].push_back(bad ? 1e9 : x);
    t.data[3].push_back(0.01 * x);
    t.row_line.push_back(i + 1);
  }
  return t;
}

std::string parameter_file() {
  const auto path = std::filesystem::path(NGF_TEST_TMP) / ("accuracy-params-" + std::to_string(::getpid()) + ".tsv");
  std::filesystem::create_directories(path.parent_path());
  io::ParameterFile pf;
  const rheology::MuI mu = rheology::paper_mu_i;
  const rheology::Hyperbola F = rheology::paper_hyperbola;
  pf.parameters = {{"mu_s", mu.mu_s, 0, "1"},       {"delta_mu", mu.delta_mu, 0, "1"},   {"I0", mu.I0, 0, "1"},
                   {"F0", F.F0, 0, "1"},            {"F_phi_star", F.phi_star, 0, "1"}, {"F_w", F.w, 0, "1"},
                   {"F_c", F.c, 0, "1"},            {"F_branch", -1, 0, "1"}};
  io::write_parameters(path.string(), pf, {"test", "test"});
  return path.string();
}

// a profile whose layers lie on mu(I) exactly and on F(Phi) times e^shift
io::Table on_the_laws(double shift) {
  io::Table t;
  t.source = "laws";
  t.columns = {{"z", "m"},          {"flags", "1"},           {"friction_coefficient", "1"}, {"inertial_number", "1"},
               {"normalized_fluidity", "1"}, {"packing_fraction_smoothed", "1"}};
  t.data.assign(6, {});
  for (int i = 0; i < 9; ++i) {
    const double I = 0.01 * (i + 1), phi = 0.56 + 0.005 * i;
    const double row[] = {0.1 * i, 0.0, rheology::paper_mu_i(I), I, rheology::paper_hyperbola(phi) * std::exp(shift), phi};
    for (int c = 0; c < 6; ++c) t.data[c].push_back(row[c]);
    t.row_line.push_back(i + 1);
  }
  return t;
}

}  // namespace

TEST(Accuracy, ATableAgainstItselfHasNoDifference) {
  const io::Table t = linear_table(11, 1);
  const auto a = tools::assess(t, &t, nullptr, {"pressure"});
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].layers, 11u);
  EXPECT_NEAR(a[0].relative_se_median, 0.01, 1e-15);
  EXPECT_NEAR(a[0].value, 2.5, 1e-14);
  EXPECT_EQ(a[0].bias, 0);
  EXPECT_EQ(a[0].rms_difference, 0);
  EXPECT_EQ(a[0].rms_z, 0);
}

TEST(Accuracy, AScaledCopyOnAnotherGridGivesTheExactBias) {
  // x linear in z: interpolating the 5-row reference onto the 21-row table is exact
  const io::Table t = linear_table(21, 1.1), ref = linear_table(5, 1);
  const auto a = tools::assess(t, &ref, nullptr, {"pressure"});
  EXPECT_NEAR(a[0].bias, 0.1, 1e-13);
  EXPECT_NEAR(a[0].rms_difference, 0.1, 1e-13);
  EXPECT_NEAR(a[0].max_difference, 0.1, 1e-13);
  // difference 0.1 x_ref over combined se 0.01 x_ref sqrt(1.1^2 + 1)
  EXPECT_NEAR(a[0].rms_z, 10 / std::hypot(1.1, 1.0), 1e-10);
}

TEST(Accuracy, FlaggedLayersAndLayersOutsideTheReferenceAreLeftOut) {
  const io::Table t = linear_table(11, 1, {0, 5}), ref = linear_table(11, 1, {9, 10});
  const auto a = tools::assess(t, &ref, nullptr, {"pressure"});
  EXPECT_EQ(a[0].layers, 9u);
  EXPECT_EQ(a[0].max_difference, 0);  // the flagged 1e9 never enters; rows above z = 0.8 lie outside ref
  const io::Table all_flagged = linear_table(3, 1, {0, 1, 2});
  EXPECT_THROW(tools::assess(all_flagged, nullptr, nullptr, {"pressure"}), core::InputError);
  EXPECT_THROW(tools::assess(t, nullptr, nullptr, {"no_such_column"}), core::InputError);
}

TEST(Accuracy, LawResidualsOfDataOnTheLaws) {
  const io::ParameterFile params = io::read_parameters(parameter_file());
  const io::Table exact = on_the_laws(0), shifted = on_the_laws(0.05);
  const auto a = tools::assess(shifted, &exact, &params, {"friction_coefficient"});
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[1].quantity, "mu_law");
  EXPECT_NEAR(a[1].value, 0, 1e-12);
  EXPECT_NEAR(a[1].bias, 0, 1e-12);
  EXPECT_EQ(a[2].quantity, "F_law");
  EXPECT_NEAR(a[2].value, 0.05, 1e-12);
  EXPECT_NEAR(a[2].bias, 0.05, 1e-12);  // the shift against the reference, which sits on F
  std::filesystem::remove(params.source);
}

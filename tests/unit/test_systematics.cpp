// tools/systematics: the spread of headline numbers over analysis variants, and a series against a
// number, on constructed headline files whose answers are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/provenance.hpp"
#include "io/headline_format.hpp"
#include "io/systematics_format.hpp"
#include "io/table.hpp"
#include "tools/systematics.hpp"

namespace fs = std::filesystem;
using namespace ngf;

namespace {
io::HeadlineFile headline(const std::string& label, const std::vector<io::Parameter>& q) {
  io::HeadlineFile h;
  h.table.source = label + ".headline.tsv";
  h.table.meta.set(io::headline_label_key, label);
  h.table.parameters = q;
  return h;
}
}  // namespace

TEST(Systematics, SpreadOverVariantsIsTheRmsOfTheirShifts) {
  const auto base = headline("base", {{"q1", 1.0, 0.1, "1"}, {"q2", 5.0, 0.0, "1"}});
  const auto v1 = headline("v1", {{"q1", 1.3, 0.1, "1"}});  // lacks q2
  const auto v2 = headline("v2", {{"q1", 0.6, 0.1, "1"}, {"q2", 5.5, 0.0, "1"}});
  const tools::Systematics s = tools::systematics(base, {v1, v2});
  ASSERT_EQ(s.rows.size(), 2u);
  EXPECT_EQ(s.rows[0].quantity, "q1");
  EXPECT_DOUBLE_EQ(s.rows[0].value, 1.0);
  EXPECT_DOUBLE_EQ(s.rows[0].standard_error, 0.1);
  EXPECT_NEAR(s.rows[0].spread_rms, std::sqrt((0.09 + 0.16) / 2), 1e-12);
  EXPECT_NEAR(s.rows[0].max_shift, -0.4, 1e-12);
  EXPECT_EQ(s.variants[s.rows[0].max_shift_variant], "v2");
  EXPECT_EQ(s.rows[1].variants_present, 1u);
  EXPECT_NEAR(s.rows[1].spread_rms, 0.5, 1e-12);
  EXPECT_TRUE(std::isnan(s.rows[1].variant_values[0]));
  const std::string rep = tools::systematics_report(s);
  EXPECT_NE(rep.find("| q1 | 1 | 0.1 | 0.35 | -0.4 (v2) |"), std::string::npos) << rep;
  // the table carries every variant's value and names them; q2, absent from v1, is in the report only
  const io::Table t = tools::systematics_table(s);
  EXPECT_EQ(*t.meta.find("variant_1"), "v2");
  EXPECT_EQ(t.rows(), 1u);
  EXPECT_NE(t.meta.find("quantities_not_in_every_variant")->find("q2"), std::string::npos);
  EXPECT_NE(rep.find("| q2 | 5 |"), std::string::npos) << rep;
}

TEST(Systematics, RefusesWhatCannotBeCompared) {
  const auto base = headline("base", {{"q1", 1.0, 0.1, "1"}});
  EXPECT_THROW(tools::systematics(base, {}), core::UsageError);
  EXPECT_THROW(tools::systematics(base, {headline("base", {})}), core::UsageError);  // one label twice
  EXPECT_THROW(tools::series({headline("first-half", {})}), core::UsageError);       // not a number
}

TEST(Systematics, SeriesTablesEachNumberAgainstItsLabel) {
  const tools::Series s = tools::series({headline("0.5", {{"b", 0.9, 0.1, "1"}}), headline("2", {{"b", 0.95, 0.04, "1"}, {"A", 0.4, 0.02, "1"}})});
  ASSERT_EQ(s.x.size(), 2u);
  EXPECT_DOUBLE_EQ(s.x[1], 2);
  ASSERT_EQ(s.quantities.size(), 1u);  // A is missing at x = 0.5: left out, and said
  ASSERT_EQ(s.partial.size(), 1u);
  EXPECT_EQ(s.partial[0], "A");
  const io::Table t = tools::series_table(s);
  EXPECT_DOUBLE_EQ(t.column("b_se")[1], 0.04);
  EXPECT_EQ(t.find_column("A"), -1);
  EXPECT_NE(t.meta.find("quantities_not_in_every_input")->find("A"), std::string::npos);
}

TEST(Systematics, HeadlineFilesRoundTripAndOthersAreRefused) {
  const fs::path d = fs::path(NGF_TEST_TMP) / "systematics";
  fs::create_directories(d);
  io::ParameterFile p;
  p.parameters = {{"A_chute", 0.427, 0.017, "1"}};
  const core::Provenance prov = core::make_provenance("ngf-test", 0, nullptr);
  io::write_headline((d / "h.tsv").string(), p, "baseline", prov);
  const io::HeadlineFile h = io::read_headline((d / "h.tsv").string());
  EXPECT_EQ(h.label(), "baseline");
  EXPECT_DOUBLE_EQ(h.table.value("A_chute"), 0.427);
  io::write_parameters((d / "p.tsv").string(), p, prov);  // a parameter file is not a headline
  EXPECT_THROW(io::read_headline((d / "p.tsv").string()), core::InputError);
}

TEST(Systematics, TablesRoundTripThroughTheirOwnerAndOthersAreRefused) {
  const fs::path d = fs::path(NGF_TEST_TMP) / "systematics";
  fs::create_directories(d);
  const auto base = headline("base", {{"A_all", 0.42, 0.01, "1"}, {"q2", 5.0, 0.0, "1"}});
  const auto v1 = headline("v1", {{"A_all", 0.45, 0.01, "1"}});  // lacks q2
  const auto v2 = headline("v2", {{"A_all", 0.40, 0.01, "1"}, {"q2", 5.5, 0.0, "1"}});
  const core::Provenance prov = core::make_provenance("ngf-test", 0, nullptr);
  io::write_table((d / "s.tsv").string(), tools::systematics_table(tools::systematics(base, {v1, v2})), prov);
  const io::SystematicsTable s = io::read_systematics((d / "s.tsv").string());
  EXPECT_EQ(s.baseline, "base");
  ASSERT_EQ(s.variants.size(), 2u);
  EXPECT_EQ(s.variants[1], "v2");
  ASSERT_EQ(s.entries.size(), 1u);  // q2 is not in every variant
  const io::SystematicsEntry* a = s.find("A_all");
  ASSERT_NE(a, nullptr);
  EXPECT_DOUBLE_EQ(a->value, 0.42);
  EXPECT_NEAR(a->spread_rms, std::sqrt((0.03 * 0.03 + 0.02 * 0.02) / 2), 1e-15);
  EXPECT_NEAR(a->max_shift, 0.03, 1e-15);
  EXPECT_EQ(s.variants[a->max_shift_variant], "v1");
  EXPECT_DOUBLE_EQ(a->variant_values[1], 0.40);
  EXPECT_EQ(s.find("q2"), nullptr);
  // q2, absent from v1, is named in the metadata, not a row
  EXPECT_NE(io::read_table((d / "s.tsv").string()).meta.text("quantities_not_in_every_variant").find("q2"), std::string::npos);
  // a headline file is not a systematics table
  io::ParameterFile p;
  p.parameters = {{"A_all", 0.42, 0.01, "1"}};
  io::write_headline((d / "h2.tsv").string(), p, "baseline", prov);
  EXPECT_THROW(io::read_systematics((d / "h2.tsv").string()), core::InputError);
}

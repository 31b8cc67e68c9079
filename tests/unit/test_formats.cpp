// The one number parser, the one header type and the readers over bytes (issue 17).
#include <gtest/gtest.h>
#include <zlib.h>

#include <string>

#include "core/error.hpp"
#include "core/number.hpp"
#include "io/byte_source.hpp"
#include "io/header.hpp"
#include "io/parameters.hpp"
#include "io/table.hpp"

using namespace ngf;

TEST(Number, OneRuleForEveryField) {
  EXPECT_EQ(core::to_number("0.5"), 0.5);
  EXPECT_EQ(core::to_number("-1e-3"), -1e-3);
  EXPECT_EQ(core::to_number("7"), 7.0);
  for (const char* bad : {"", " 1", "1 ", "1x", "nan", "inf", "-inf", "NaN", "1e400", "+1", "0x10", "1,5"})
    EXPECT_FALSE(core::to_number(bad)) << "'" << bad << "'";
  EXPECT_EQ(core::number_field(" \t2.5\r"), 2.5);
  EXPECT_FALSE(core::number_field("  "));
  EXPECT_EQ(core::to_integer<int>("-42"), -42);
  for (const char* bad : {"", "4.0", "1e3", "99999999999", "x"}) EXPECT_FALSE(core::to_integer<int>(bad)) << bad;
  EXPECT_EQ(core::integer_field<long long>(" 12 "), 12);
  double x = 0;
  const std::string row = "3.25 4";
  EXPECT_EQ(core::scan_number(row.data(), row.data() + row.size(), x), row.data() + 4);
  EXPECT_EQ(x, 3.25);
}

TEST(Header, OrderedEntriesAndErrorsNamingTheSource) {
  io::Header h{{"flow", "chute-fv-60"}, {"d_m", "0.001"}, {"types", "2,3"}};
  h.source = "meta.txt";
  h.set("flow", "planar-V1");  // a key set again keeps its place
  ASSERT_EQ(h.entries().size(), 3u);
  EXPECT_EQ(h.entries()[0].first, "flow");
  EXPECT_EQ(h.text("flow"), "planar-V1");
  EXPECT_EQ(h.number("d_m"), 0.001);
  EXPECT_EQ(h.integers("types"), (std::vector<int>{2, 3}));
  EXPECT_FALSE(h.has("rho_s"));
  try {
    h.number("flow");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "meta.txt: 'flow = planar-V1': expected a finite number");
  }
  try {
    h.text("rho_s");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "meta.txt: no 'rho_s' in the header");
  }
  h.remove_if([](const std::string& k) { return k == "d_m"; });
  EXPECT_EQ(h.entries().size(), 2u);
}

TEST(Header, TheOneEntryRule) {
  std::string k, v;
  EXPECT_TRUE(io::parse_header_entry(" d_m = 0.001 ", k, v));
  EXPECT_EQ(k, "d_m");
  EXPECT_EQ(v, "0.001");
  EXPECT_TRUE(io::parse_header_entry("note =", k, v));
  EXPECT_EQ(v, "");
  EXPECT_TRUE(io::parse_header_entry("sel = z>=3", k, v));  // the first '=' splits
  EXPECT_EQ(v, "z>=3");
  for (const char* not_entry : {"no equals here", " = 3", "two words = 3", "command: ngf-fit --x=3"})
    EXPECT_FALSE(io::parse_header_entry(not_entry, k, v)) << not_entry;
}

namespace {
std::string gzip(const std::string& s) {
  z_stream zs{};
  deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY);
  std::string out(s.size() + 128, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(s.data()));
  zs.avail_in = static_cast<uInt>(s.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}
}  // namespace

TEST(Readers, TakeBytesAsWellAsPaths) {
  const std::string table = "# ngf-average 0\n# d_m = 0.001\n#z[m]\tphi[1]\n0.5\t0.58\n1.5\t0.6\n";
  for (const std::string& bytes : {table, gzip(table)}) {
    auto src = io::bytes_source("mem.tsv", bytes);
    const io::Table t = io::read_table(*src);
    EXPECT_EQ(t.source, "mem.tsv");
    EXPECT_EQ(t.meta.number("d_m"), 0.001);
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(t.column("phi")[1], 0.6);
    EXPECT_EQ(t.where(1), "mem.tsv:5");
  }
  auto bad = io::bytes_source("bad.tsv", "#z[m]\tphi[1]\n0.5\t0.6\n1.5x\t0.6\n");
  try {
    io::read_table(*bad);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.tsv:3: column 1 (z): '1.5x' is not a number");
  }
  auto params = io::bytes_source("p.tsv", "# mu_points = 6\n#parameter\tvalue\tstandard_error\tunit\nmu_s\t0.38\t0.01\t1\n");
  const io::ParameterFile p = io::read_parameters(*params);
  EXPECT_EQ(p.value("mu_s"), 0.38);
  EXPECT_EQ(p.meta.text("mu_points"), "6");
  auto nan_param = io::bytes_source("q.tsv", "#parameter\tvalue\tstandard_error\tunit\nmu_s\tnan\t0.01\t1\n");
  EXPECT_THROW(io::read_parameters(*nan_param), core::InputError);
}

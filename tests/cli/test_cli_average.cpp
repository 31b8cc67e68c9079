// ngf-average's command-line behaviour as a table (arguments, input, exit code, expected text), and
// end to end on the bundled samples: ngf-bin | ngf-average passes the equilibrium checks its family
// calls for, HDF5 and TSV inputs agree, parts merge.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "cli_util.hpp"

namespace {

const std::string bin = NGF_BIN, avg = NGF_AVERAGE, samples = NGF_SAMPLES;

std::string sample_meta(const std::string& f) { return samples + "/" + f + "/meta." + f + ".txt"; }
std::string sample_dump(const std::string& f) { return samples + "/" + f + "/dump." + f + ".txt.zst"; }

// ngf-bin output of a sample, made once per test binary run
std::string bins(const std::string& flow, const std::string& ext) {
  static std::map<std::string, std::string> made;
  const std::string key = flow + ext;
  if (!made.count(key)) {
    const std::string out = (tmp() / ("avg-" + flow + "." + std::to_string(::getpid()) + ext)).string();
    const auto r = sh(bin + " -q --meta " + sample_meta(flow) + " " + sample_dump(flow) + " -o " + out);
    EXPECT_EQ(r.code, 0) << r.err;
    made[key] = out;
  }
  return made[key];
}

// a profile: the shared TSV reading, with a column index that must exist
struct Profile : Tsv {
  int col(const std::string& n) const {
    const int k = find(n);
    if (k < 0) ADD_FAILURE() << "no column " << n;
    return k < 0 ? 0 : k;
  }
};
Profile parse(const std::string& text) { return Profile{parse_tsv(text)}; }

struct Case {
  const char* name;
  std::string cmd;
  int code;
  std::string expect;       // in stderr for failures, in stdout otherwise; never empty
  std::string expect_err{};  // also in stderr, whatever the exit code
};

}  // namespace

TEST(CliAverage, Table) {
  const std::string planar_tsv = bins("planar-V1", ".tsv"), gravity_h5 = bins("gravity-P1-V1", ".h5");
  const std::string truncated = (tmp() / "avg-truncated.tsv").string();
  sh("head -n 200 " + planar_tsv + " > " + truncated);
  // tension everywhere: flip the sign of the contact stress columns (9..14 after the 8 leading ones)
  const std::string tension = (tmp() / "avg-tension.tsv").string();
  sh("awk -F'\\t' 'BEGIN{OFS=\"\\t\"} /^#/ {print; next} {for (i = 17; i <= 22; i++) $i = -3 * $i; print}' " +
     planar_tsv + " > " + tension);
  const std::vector<Case> cases = {
      {"help", avg + " --help", 0, "Average ngf-bin's per-frame layer data"},
      {"version", avg + " --version", 0, "ngf-average 0.1.0"},
      {"no input", avg, 2, "ngf-average: inputs is required"},
      {"missing file", avg + " /nonexistent.h5", 1, "ngf-average: /nonexistent.h5: cannot open"},
      {"empty stdin", avg + " -", 1, "ngf-average: <stdin>: empty or not a table"},
      {"not layer data", avg + " " + samples + "/planar-V1/meta.planar-V1.txt", 1, "data before the column header"},
      {"truncated", avg + " " + truncated, 1, "is not a whole number of frames"},
      {"empty selection", avg + " --frames 50:60 " + planar_tsv, 1, "frames 50:60 selects no frames"},
      {"bad range", avg + " --frames 5 " + planar_tsv, 2, "--frames: expected FIRST:LAST"},
      {"both selections", avg + " --frames 1: --time-window 0: " + planar_tsv, 2, "--frames excludes --time-window"},
      {"bad mean velocity", avg + " --mean-velocity median " + planar_tsv, 2, "--mean-velocity: 'median' is not one of interpolated, time-average, layer"},
      {"mismatched parts", avg + " " + planar_tsv + " " + gravity_h5, 1, "parts of different flows"},
      {"P <= 0", avg + " " + tension + " -o /dev/null", 1, "Pa <= 0; mu undefined"},
      {"bad gravity", avg + " --gravity 1,2 " + planar_tsv, 2, "--gravity: expected 3 numbers"},
      {"profile to stdout", avg + " -q " + planar_tsv, 0, "# ngf-average 0.1.0\n# command: "},
      {"stdin", avg + " -q - < " + planar_tsv, 0, "\n#layer[1]\tz[m]\tz_over_d[1]\tflags[1]\tpacking_fraction[1]"},
      {"check fails on nothing to check", avg + " --check-equilibrium " + planar_tsv + " -o /dev/null", 3,
       "nothing to check"},
      {"steadiness in the report", avg + " --check-equilibrium --min-strain 1 " + planar_tsv + " -o -", 0,
       "# ngf-average 0.1.0\n# command: ",  // after the equilibrium report, on stderr
       "\nsteadiness check: the window's second half against its first (5 blocks, 15 frames each)"},
      {"steadiness in the header", avg + " -q --min-strain 1 " + planar_tsv, 0,
       "\n# steadiness_packing_fraction_smoothed = resolved "},
      {"steadiness not done", avg + " -q --block-frames 10 " + planar_tsv, 0,
       "\n# steadiness_problem = fewer than 8 blocks (3)\n"},
      // a value given that the layer data carry otherwise (issue 48): refused, or trusted and recorded
      {"d contradicted", avg + " -q --d 2e-3 " + planar_tsv, 2,
       "the grain diameter d given, 0.002, contradicts the input's d_m, 0.0008; drop --d (the input carries it), or give --trust d"},
      {"d trusted", avg + " -q --d 2e-3 --trust d " + planar_tsv, 0, "\n# d_m_given = given to ngf-average (0.002; trusted over the input's d_m, 0.0008)\n"},
      {"d the same", avg + " -q --d 8e-4 " + planar_tsv, 0, "\n# d_m_given = given to ngf-average (0.0008; agrees with the input's d_m, 0.0008)\n"},
      {"rho_s contradicted", avg + " -q --rho-s 1000 " + planar_tsv, 2, "the solid density given, 1000, contradicts the input's rho_s_kg_per_m3, 2500"},
      {"wall pressure contradicted", avg + " -q --wall-pressure 99 " + planar_tsv, 2,
       "the top wall's pressure given, 99, contradicts the input's P_wall_Pa, 62.5; drop --wall-pressure"},
      {"gravity contradicted", avg + " -q --gravity 0,0,-1 " + gravity_h5, 2,
       "the gravity given, 0,0,-1 m/s^2 (in the layers' frame), contradicts the input's gravity_m_per_s2, "},
      {"gravity trusted", avg + " -q --gravity 0,0,-1 --trust gravity " + gravity_h5, 0, "\n# gravity_m_per_s2_given = given to ngf-average (0,0,-1; trusted over"},
      {"a trust word", avg + " --trust mass " + planar_tsv, 2, "--trust: 'mass' is not one of d, rho-s, gravity, wall-pressure"},
  };
  for (const auto& c : cases) {
    ASSERT_FALSE(c.expect.empty()) << c.name << ": a case must expect something (an empty string is found anywhere)";
    const auto r = sh(c.cmd);
    EXPECT_EQ(r.code, c.code) << c.name << "\n" << r.err;
    const std::string& where = c.code == 0 ? r.out : r.err;
    EXPECT_NE(where.find(c.expect), std::string::npos) << c.name << ": expected '" << c.expect << "' in\n" << where;
    if (!c.expect_err.empty())
      EXPECT_NE(r.err.find(c.expect_err), std::string::npos) << c.name << ": expected '" << c.expect_err << "' in\n" << r.err;
    if (c.code != 0 && c.code != 2) {
      EXPECT_EQ(r.err.rfind("ngf-average: ", 0), 0u) << c.name << ": " << r.err;
    }
  }
}

TEST(CliAverage, Hdf5AndTsvInputsGiveTheSameProfile) {
  const auto a = sh(avg + " -q " + bins("planar-V1", ".h5"));
  const auto b = sh(avg + " -q " + bins("planar-V1", ".tsv"));
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const Profile pa = parse(a.out), pb = parse(b.out);
  ASSERT_EQ(pa.rows.size(), pb.rows.size());
  ASSERT_GT(pa.rows.size(), 20u);
  for (std::size_t i = 0; i < pa.rows.size(); ++i)
    for (std::size_t j = 0; j < pa.rows[i].size(); ++j)
      EXPECT_NEAR(pa.rows[i][j], pb.rows[i][j], 1e-12 * (1 + std::abs(pa.rows[i][j]))) << pa.names[j];
}

// HDF5 layer data through a pipe (ssh cat, a tar, gzip): read into memory and opened there, the same
// profile as from the path; a truncated file on a pipe is an error naming stdin
TEST(CliAverage, Hdf5ThroughAPipeIsTheFile) {
  const std::string h5 = bins("planar-V1", ".h5");
  const auto a = sh(avg + " -q " + h5);
  const auto b = sh("cat " + h5 + " | " + avg + " -q -");
  const auto c = sh("gzip -c " + h5 + " | " + avg + " -q -");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  ASSERT_EQ(c.code, 0) << c.err;
  const Profile pa = parse(a.out), pb = parse(b.out), pc = parse(c.out);
  ASSERT_GT(pa.rows.size(), 20u);
  EXPECT_EQ(pa.rows, pb.rows);
  EXPECT_EQ(pa.rows, pc.rows);
  const auto t = sh("head -c 3000 " + h5 + " | " + avg + " -q -");
  EXPECT_EQ(t.code, 1);
  EXPECT_NE(t.err.find("<stdin>: cannot open as HDF5 (damaged or truncated?)"), std::string::npos) << t.err;
}

TEST(CliAverage, PartsMergeToTheWhole) {
  // the TSV stream split at frame 15 into two files: the merged profile equals the whole one
  const std::string whole = bins("planar-V1", ".tsv");
  const std::string p1 = (tmp() / "avg-part1.tsv").string(), p2 = (tmp() / "avg-part2.tsv").string();
  sh("awk -F'\\t' '/^#/ || $1 < 15' " + whole + " > " + p1);
  sh("awk -F'\\t' '/^#/ || $1 >= 15' " + whole + " > " + p2);
  const auto a = sh(avg + " -q --block-frames 3 " + whole);
  const auto b = sh(avg + " -q --block-frames 3 " + p2 + " " + p1);
  ASSERT_EQ(b.code, 0) << b.err;
  const Profile pa = parse(a.out), pb = parse(b.out);
  ASSERT_EQ(pa.rows.size(), pb.rows.size());
  for (std::size_t i = 0; i < pa.rows.size(); ++i)
    for (std::size_t j = 0; j < pa.rows[i].size(); ++j) EXPECT_DOUBLE_EQ(pa.rows[i][j], pb.rows[i][j]) << pa.names[j];
  EXPECT_EQ(pb.meta.at("averaged_frames"), pa.meta.at("averaged_frames"));
}

TEST(CliAverage, SamplesPassTheirFamiliesEquilibriumChecks) {
  // ci samples are short (strain ~4 over the window): --min-strain 1 instead of the default 25
  for (const std::string flow : {"planar-V1", "gravity-P1-V1", "chute-fv-60"}) {
    const auto r = sh(bin + " -q --meta " + sample_meta(flow) + " " + sample_dump(flow) + " -o - | " + avg +
                      " --check-equilibrium --min-strain 1 -");
    EXPECT_EQ(r.code, 0) << flow << "\n" << r.err;
    EXPECT_NE(r.err.find("equilibrium check of " + flow + ": passed"), std::string::npos) << r.err;
    const Profile p = parse(r.out);
    EXPECT_EQ(p.meta.at("flow"), flow);
    EXPECT_EQ(p.meta.at("equilibrium_pass"), "yes");
    const bool planar = flow == "planar-V1";
    EXPECT_EQ(p.meta.at("equilibrium_zz_constant"), planar ? "imposed" : "fitted") << flow;
    // physics of the unflagged layers: dense flow, friction between mu_s-ish and mu_2, g > 0
    const int fl = p.col("flags"), phi = p.col("packing_fraction"), mu = p.col("friction_coefficient"),
              g = p.col("fluidity"), I = p.col("inertial_number"), dv = p.col("velocity_fluctuation");
    int n = 0;
    for (const auto& row : p.rows) {
      if (row[fl] != 0) continue;
      ++n;
      EXPECT_GT(row[phi], 0.45);
      EXPECT_LT(row[phi], 0.66);
      EXPECT_GT(row[mu], 0.0);
      EXPECT_LT(row[mu], 1.2);
      EXPECT_GE(row[g], 0.0);
      EXPECT_GT(row[dv], 0.0);
      EXPECT_LT(row[I], 1.0);
    }
    EXPECT_GT(n, 5) << flow;
    if (planar) {  // homogeneous shear at V_f = 1: I of order 0.01-0.1, mu near 0.4
      double mus = 0;
      for (const auto& row : p.rows)
        if (row[fl] == 0) mus += row[mu];
      EXPECT_NEAR(mus / n, 0.42, 0.08);
    }
  }
}

// ngf-accuracy over strided frame selections of one sample: the table of its command line, and the
// noise it reports behaving as sampling noise must (fewer frames of the same window: no less noise;
// the strided profile within its errors of the whole).
TEST(CliAccuracy, TableAndStridedSelections) {
  const std::string acc = NGF_ACCURACY, planar = bins("planar-V1", ".h5");
  const std::string all = (tmp() / "acc-all.tsv").string(), half = (tmp() / "acc-half.tsv").string(),
                    sixth = (tmp() / "acc-sixth.tsv").string();
  ASSERT_EQ(sh(avg + " -q --min-strain 1 " + planar + " -o " + all).code, 0);
  ASSERT_EQ(sh(avg + " -q --min-strain 1 --frames ::2 " + planar + " -o " + half).code, 0);
  ASSERT_EQ(sh(avg + " -q --min-strain 1 --frames ::6 " + planar + " -o " + sixth).code, 0);
  EXPECT_NE(parse(sh("cat " + half).out).meta.at("frame_selection").find("(16 frames)"), std::string::npos);
  const std::vector<Case> cases = {
      {"help", acc + " --help", 0, "Accuracy of a profile"},
      {"version", acc + " --version", 0, "ngf-accuracy 0.1.0"},
      {"no input", acc, 2, "ngf-accuracy: table is required"},
      {"missing file", acc + " /nonexistent.tsv", 1, "ngf-accuracy: /nonexistent.tsv: cannot open"},
      {"not a table", acc + " " + sample_meta("planar-V1"), 1, "data before the column header"},
      {"missing field", acc + " --fields bogus " + all, 1, "no column 'bogus'"},
      {"params not a parameter file", acc + " --params " + all + " " + all, 1, "(not ngf-fit output?)"},
      {"bad stride", avg + " --frames ::0 " + planar, 2, "--frames: expected FIRST:LAST[:STRIDE], integers, STRIDE >= 1"},
      {"itself", acc + " --fields packing_fraction -r " + all + " " + all, 0, "\npacking_fraction\t"},
      {"no reference: NA", acc + " --fields pressure " + all, 0, "\tNA\tNA\tNA\tNA\tNA\n"},
      {"fields, then the table, then options", acc + " --fields packing_fraction " + all + " -r " + all, 0, "\npacking_fraction\t"},
      {"two fields", acc + " --fields pressure,packing_fraction " + all, 0, "\npacking_fraction\t"},
      {"empty field list", acc + " --fields , " + all, 2, "--fields: expected a comma-separated list"},
  };
  for (const auto& c : cases) {
    const auto r = sh(c.cmd);
    EXPECT_EQ(r.code, c.code) << c.name << "\n" << r.err;
    const std::string& where = c.code == 0 ? r.out : r.err;
    EXPECT_NE(where.find(c.expect), std::string::npos) << c.name << ": expected '" << c.expect << "' in\n" << where;
  }
  // one field's row: layers, relative_se_median, value, value_se, bias, bias_se, rms, max, rms_z; a run
  // that fails, a row of another field or a short row fail the test (they read as zeros before)
  auto row = [&](const std::string& table, const std::string& field) {
    const auto r = sh(acc + " --fields " + field + " -r " + all + " " + table + " -o " + (tmp() / "acc-row.tsv").string());
    EXPECT_EQ(r.code, 0) << field << ": " << r.err;
    const auto t = sh("grep -v '^#' " + (tmp() / "acc-row.tsv").string());
    std::istringstream in(t.out);
    std::string name;
    std::vector<double> v(9, std::nan(""));
    in >> name;
    EXPECT_EQ(name, field) << t.out;
    for (double& x : v) in >> x;
    EXPECT_TRUE(bool(in)) << field << ": fewer than 9 numbers in '" << t.out << "'";
    for (double x : v) EXPECT_TRUE(std::isfinite(x)) << field << ": " << t.out;
    return v;
  };
  for (const std::string field : {"packing_fraction", "velocity_fluctuation", "pressure"}) {
    const auto self = row(all, field), h = row(half, field), s = row(sixth, field);
    EXPECT_EQ(self[4], 0) << field;  // against itself: no bias, and noise of its own
    EXPECT_GT(self[1], 0) << field;
    EXPECT_GE(h[1], 0.9 * self[1]) << field;  // fewer frames of the same window: no less noise
    EXPECT_GE(s[1], h[1] * 0.9) << field;
    EXPECT_LT(std::abs(s[4]), 3 * s[5]) << field;  // and no bias beyond the errors
  }
}

// A chain's parts with one missing between them (issue 34): refused naming both parts and the frames
// missing, with the remedy; --allow-gaps averages across it and records the gap in the profile.
TEST(CliAverage, AMissingPartIsRefused) {
  const std::string whole = bins("planar-V1", ".tsv");
  const std::string p1 = (tmp() / "gap-part1.tsv").string(), p3 = (tmp() / "gap-part3.tsv").string();
  sh("awk -F'\\t' '/^#/ || $1 < 10' " + whole + " > " + p1);
  sh("awk -F'\\t' '/^#/ || $1 >= 20' " + whole + " > " + p3);
  const auto r = sh(avg + " -q " + p1 + " " + p3 + " -o /dev/null");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find(p3 + " starts at timestep"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("10 frames after " + p1 + " ended"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--allow-gaps"), std::string::npos) << r.err;
  const auto g = sh(avg + " -q --allow-gaps " + p1 + " " + p3);
  ASSERT_EQ(g.code, 0) << g.err;
  EXPECT_NE(g.out.find("# gaps = "), std::string::npos) << "the gap is recorded in the profile";
}

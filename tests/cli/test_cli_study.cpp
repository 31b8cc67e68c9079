// ngf-study's command-line behaviour as a table (arguments, input, expected output or one-line error,
// exit code), and its tables on a plan over the bundled long chute-fv-90 against itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "cli_util.hpp"

namespace {
RunResult study(const std::string& args) { return sh(std::string(NGF_STUDY) + " " + args); }
void write(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }
}  // namespace

TEST(CliStudy, Table) {
  const fs::path d = tmp() / "study";
  fs::remove_all(d);
  fs::create_directories(d);
  const std::string head = "# stopped: test\n#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n";
  write(d / "ends.tsv", head + "23\t500\t1.8\tstopped\t300\t1\n23\t1500\t11\tflowing\t300\t1\n");
  write(d / "thick-stops.tsv", head + "23\t500\t1.8\tstopped\t300\t1\n23\t1500\t11\tstopped\t300\t1\n");
  write(d / "closed.tsv", head + "23\t875\t5.3\tstopped\t300\t1\n23\t1000\t6.3\tflowing\t300\t1\n");
  write(d / "angles.tsv", head + "23\t500\t1.8\tstopped\t300\t1\n22\t1500\t11\tflowing\t300\t1\n");
  write(d / "v.txt", "1 0.08\n2 0.07\n2 0.09\n3 0.085\n4 0.095\n");
  write(d / "v1.txt", "1 0.08\n1 0.07\n");
  write(d / "vbad.txt", "1 0.08\n2 fast\n");
  write(d / "noplan.tsv", "flow\tflow\tx\tdone\tchute-fv-90\tp\ta\t-\n");
  write(d / "badrow.tsv", "# study_plan = ngf-study-plan 1\nflow\tflow\tx\n");
  write(d / "badparts.tsv", "# study_plan = ngf-study-plan 1\ncompare\tr\tf\tmany\tchute-fv-90\n");
  write(d / "lonely.tsv", "# study_plan = ngf-study-plan 1\nside\tr\tbaseline\tbase\ta\th\t-\n");
  write(d / "oneside.tsv", "# study_plan = ngf-study-plan 1\ncompare\tr\tf\t2\tchute-fv-90\nside\tr\tbaseline\tbase\ta\th\t-\n");
  const std::string b = " --grains-per-row 36 ";
  struct Case {
    std::string name, args;
    int code;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"help", "--help", 0, "cell"},
      {"no subcommand", "", 2, "A subcommand is required"},
      {"bracket: no file yet, the thin end first", "bracket " + (d / "none.tsv").string() + " --lo 500 --hi 1500" + b, 0, "test\t500\t300\n"},
      // rows 14 and 42 of 36 grains: the middle row, 28
      {"bracket: the ends known, the middle row", "bracket " + (d / "ends.tsv").string() + " --lo 500 --hi 1500" + b, 0, "test\t1008\t300\n"},
      {"bracket: within the tolerance, closed", "bracket " + (d / "closed.tsv").string() + " --lo 875 --hi 1000" + b, 0,
       "#h_stop\t23\t5.3\t6.3\t5.800\t0.500\n"},
      {"bracket: a thick end that stopped", "bracket " + (d / "thick-stops.tsv").string() + " --lo 500 --hi 1500" + b, 1,
       (d / "thick-stops.tsv").string() + ": the thick end did not flow (the ends 500 and 1500 grains)"},
      {"bracket: tests at two angles", "bracket " + (d / "angles.tsv").string() + " --lo 500 --hi 1500" + b, 1,
       (d / "angles.tsv").string() + ":4: a test at 22 degrees in a file of 23"},
      {"bracket: ends reversed", "bracket " + (d / "ends.tsv").string() + " --lo 1500 --hi 500" + b, 2, "thin end's grains < the thick end's"},
      {"bracket: a negative tolerance", "bracket " + (d / "ends.tsv").string() + " --lo 500 --hi 1500 --tolerance -1" + b, 2,
       "--tolerance: expected a positive number, found '-1'"},
      {"bracket: no grains per row", "bracket " + (d / "ends.tsv").string() + " --lo 500 --hi 1500", 2, "--grains-per-row is required"},
      // parts 1, 2 (its last line, 0.09), 3, 4: halves 0.085 and 0.09
      {"halves", "halves " + (d / "v.txt").string(), 0, "0.085\t0.09\t0.0571\n"},
      {"halves: one part", "halves " + (d / "v1.txt").string(), 1, (d / "v1.txt").string() + ": 1 part(s): fewer than 2"},
      {"halves: a bad line", "halves " + (d / "vbad.txt").string(), 1, (d / "vbad.txt").string() + ":2: expected 'PART VALUE', got '2 fast'"},
      {"cell: not a plan", "cell " + (d / "noplan.tsv").string() + " --out-dir " + (d / "o").string(), 1,
       (d / "noplan.tsv").string() + ":1: not a study plan"},
      {"cell: a short row", "cell " + (d / "badrow.tsv").string() + " --out-dir " + (d / "o").string(), 1,
       (d / "badrow.tsv").string() + ":2: a 'flow' row has 3 fields, expected 8"},
      {"cell: parts not a count", "cell " + (d / "badparts.tsv").string() + " --out-dir " + (d / "o").string(), 1,
       ":2: parts 'many' is not a count"},
      {"cell: a side without its comparison", "cell " + (d / "lonely.tsv").string() + " --out-dir " + (d / "o").string(), 1,
       ":2: a side of 'r' not after its compare row"},
      {"cell: a comparison with one side", "cell " + (d / "oneside.tsv").string() + " --out-dir " + (d / "o").string(), 1,
       "comparison 'r' needs its baseline's base and run first"},
      {"cell: no out-dir", "cell " + (d / "badrow.tsv").string(), 2, "--out-dir is required"},
  };
  for (const auto& c : cases) {
    const RunResult r = study(c.args);
    EXPECT_EQ(r.code, c.code) << c.name << "\nstderr: " << r.err;
    const std::string& text = c.code == 0 ? r.out : r.err;
    EXPECT_NE(text.find(c.expect), std::string::npos) << c.name << ": got\n" << text.substr(0, 400);
    if (c.code != 0) EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": error is not one line: " << r.err;
  }
  EXPECT_FALSE(fs::exists(d / "o")) << "a failed run left its output directory";
}

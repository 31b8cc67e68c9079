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
      // a wall's travel: 10 d at 0.1 V0 at kappa 2e4 (d/V0 = 1000 steps)
      {"steps: a travel", "steps --kappa 2e4 --travel 10 --speed 0.1", 0, "100000\n"},
      {"steps: a travel without its speed", "steps --kappa 2e4 --travel 10", 2, "give a wall's travel and its speed together"},
      {"steps: a speed of 0", "steps --kappa 2e4 --travel 10 --speed 0", 2, "--speed: expected a positive number, found '0'"},
      {"steps: a travel plan", "steps --kappa 2e4 --speed 0.1 --plan 15,5,25 --frames 20", 0,
       "approach_steps 150000\nn_segments 3\nsegment_steps 50000\npart_steps 50000\nn_parts 5\nframes_per_part 20\nframes_total 100\n"},
      {"steps: a plan of two travels", "steps --kappa 2e4 --speed 0.1 --plan 15,5 --frames 20", 2, "a travel plan takes APPROACH,PART,GOAL"},
      {"steps: a plan without frames", "steps --kappa 2e4 --speed 0.1 --plan 15,5,25", 2, "a sampled part needs at least one frame"},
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

// ngf-study accuracy on a plan whose costs and errors are known: a base run of 100 CPU s whose sampled stage
// took 80 % of the loop time and its dump 10 %, 1000 frames (the scale's 200 charged); every 5th frame kept
TEST(CliStudy, AccuracyTablesOfAKnownPlan) {
  const fs::path d = tmp() / "study-accuracy";
  fs::remove_all(d);
  fs::create_directories(d / "run");
  write(d / "scale.lmp", "variable frames index 200\n");
  write(d / "run/meta.x.txt", "flow = x\nframes = 1000\ndump_interval_steps = 100\nn_grains_flow = 1926\nlammps_version = 2 Aug 2023\n");
  write(d / "run/time.txt", "110 s wall, 99 s user, 1 s sys\n");
  write(d / "run/log.lammps",
        "Loop time of 20 on 1 procs for 10 steps with 5 atoms\nOutput  | 1 | 1 | 1 | 0 | 5\n"
        "Loop time of 80 on 1 procs for 40 steps with 5 atoms\nOutput  | 10 | 10 | 10 | 0 | 12.5\n");
  write(d / "bin.time", "10 s user, 0 s sys\n0.25 s user, 0 s sys\n");
  write(d / "avg.time", "0.5 s user, 0 s sys\n");
  const std::string cols = "#quantity\tlayers[1]\trelative_se_median[1]\tvalue[column unit]\tvalue_se[column unit]\tbias[1]\tbias_se[1]\t"
                           "rms_difference[1]\tmax_difference[1]\trms_z[1]\n";
  auto acc = [&](double se_g) {
    return cols + "packing_fraction\t10\t0.001\t0.6\t0.001\t0\t0\t0\t0\tNA\nvelocity_fluctuation\t10\t0.01\t1\t0.1\t0\t0\t0\t0\tNA\n"
                  "friction_coefficient\t10\t0.02\t0.3\t0.01\t0\t0\t0\t0\tNA\nfluidity\t10\t" +
           std::to_string(se_g) + "\t5\t0.1\t-0.01\t0.005\t0.02\t0.04\tNA\nmu_law\t10\t0.01\t0.003\t0.002\t0.004\t0.002\tNA\tNA\tNA\n"
                                  "F_law\t10\t0.03\t-0.02\t0.01\t0.05\t0.02\tNA\tNA\tNA\n";
  };
  write(d / "sel.acc", acc(0.04));
  write(d / "naive.acc", acc(0.02));
  const std::string run = (d / "run").string();
  write(d / "plan.tsv", "# accuracy_plan = ngf-accuracy-plan 1\nscale\t" + (d / "scale.lmp").string() + "\nrun\tbase-x\tx\tbase\t" + run +
                            "\nframes\tbase-x\tstride-5\t" + (d / "bin.time").string() + "\t" + (d / "avg.time").string() + "\t" +
                            (d / "sel.acc").string() + "\t" + (d / "naive.acc").string() + "\nseries\tkappa-x\tbase-x\t1e4\tbase-x\t" +
                            (d / "sel.acc").string() + "\n");
  const RunResult r = study("accuracy " + (d / "plan.tsv").string() + " --out-dir " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream f(d / "out/tables/frames.tsv");
  const std::string frames((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  // LAMMPS: 100 (0.2 + 0.7 + 0.1/5) = 92; tools: 10/5 + 0.5 = 2.5; N_eff = 200 (0.02/0.04)^2 = 50; interval 5 x 100
  EXPECT_NE(frames.find("x\tstride-5\t200\t500\t92.0\t2.500\t0.001\t0.01\t0.02\t0.04\t50.0\t-0.01\t0.005\n"), std::string::npos) << frames;
  EXPECT_EQ(frames.rfind("# ngf-study ", 0), 0u) << "no provenance first";
  std::ifstream s(d / "out/tables/kappa-x.tsv");
  const std::string series((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
  // charged the scale's 200 of its 1000 frames: 100 (1 - 0.1 (1 - 0.2)) = 92
  EXPECT_NE(series.find("base-x\tx\t1e4\t1926\t92.00\t1.00\t10\t0.004\t0.002\t0.05\t0.02\t0\t0\n"), std::string::npos) << series;
  std::ifstream m(d / "out/README.md");
  const std::string report((std::istreambuf_iterator<char>(m)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("| x | stride-5 | 200 | 500 | 92 | 2.50 | 0.001 | 0.01 | 0.02 | 0.04 | 50.0 | 0.566 | -0.010 ± 0.005 |"), std::string::npos);
  EXPECT_TRUE(fs::exists(d / "out/plot/frames-stride.dat"));
  // a plan naming a run it has no row for, and a run without its frames: one line each, nothing written
  write(d / "orphan.tsv", "# accuracy_plan = ngf-accuracy-plan 1\nscale\ts\nframes\tbase-y\tstride-5\ta\tb\tc\td\n");
  const RunResult o = study("accuracy " + (d / "orphan.tsv").string() + " --out-dir " + (d / "out2").string());
  EXPECT_EQ(o.code, 1);
  EXPECT_NE(o.err.find("orphan.tsv:3: run 'base-y' has no run row"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(d / "out2"));
  write(d / "run/meta.nof.txt", "flow = nof\n");
  const RunResult n = study("accuracy-selections " + (d / "run/meta.nof.txt").string());
  EXPECT_EQ(n.code, 1);
  EXPECT_NE(n.err.find("frames"), std::string::npos) << n.err;
  const RunResult sel = study("accuracy-selections " + (d / "run/meta.x.txt").string());
  EXPECT_EQ(sel.code, 0) << sel.err;
  EXPECT_NE(sel.out.find("stride-3\t") == std::string::npos ? sel.out.find("first-250\t0:250\t6.25\n") : std::string::npos, std::string::npos)
      << sel.out;
}

// The accuracy study's arithmetic (study/accuracy_study.hpp) and the files it reads (a /usr/bin/time record,
// a LAMMPS log's timing, an ngf-accuracy table, the plan), against answers worked by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "io/accuracy_format.hpp"
#include "io/accuracy_plan.hpp"
#include "io/chain_ledger.hpp"
#include "io/profile_format.hpp"
#include "study/accuracy_study.hpp"

using namespace ngf;
namespace fs = std::filesystem;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const fs::path d = fs::path(NGF_TEST_TMP) / "accuracy-study";
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return (d / name).string();
}
}  // namespace

TEST(AccuracyStudy, FrameSelections) {
  const auto s5 = study::frame_selection("stride-5", 1000);
  EXPECT_EQ(s5.frames, 200u);
  EXPECT_EQ(s5.stride, 5u);
  EXPECT_EQ(s5.frames_spec, "::5");
  EXPECT_DOUBLE_EQ(s5.window, 1);
  EXPECT_EQ(study::frame_selection("stride-3", 1000).frames, 334u);  // frames 0, 3, ..., 999
  const auto f62 = study::frame_selection("first-62", 1000);
  EXPECT_EQ(f62.frames, 62u);
  EXPECT_EQ(f62.frames_spec, "0:62");
  EXPECT_DOUBLE_EQ(f62.window, 0.062);
  EXPECT_DOUBLE_EQ(study::selection_min_strain(study::frame_selection("first-250", 1000)), 6.25);
  EXPECT_DOUBLE_EQ(study::selection_min_strain(s5), 25);
  EXPECT_THROW(study::frame_selection("stride-0", 1000), core::InputError);
  EXPECT_THROW(study::frame_selection("first-2000", 1000), core::InputError);
  EXPECT_THROW(study::frame_selection("every-2", 1000), core::InputError);
  EXPECT_EQ(study::study_frame_selections().front(), "stride-1");
}

TEST(AccuracyStudy, CostsOfASelection) {
  // 100 s of CPU: 20 % before sampling, 70 % sampled compute, 10 % its dump
  const study::RunCost run{100, 0.8, 0.1};
  // every 5th frame of the whole window: all the compute, a fifth of the dump
  EXPECT_NEAR(study::selection_lammps_cost(run, study::frame_selection("stride-5", 1000), 1000), 20 + 70 + 2, 1e-12);
  // the first quarter of the window: a quarter of the compute and of the dump
  EXPECT_NEAR(study::selection_lammps_cost(run, study::frame_selection("first-250", 1000), 1000), 20 + 17.5 + 2.5, 1e-12);
  // all frames: the run itself
  EXPECT_NEAR(study::selection_lammps_cost(run, study::frame_selection("stride-1", 1000), 1000), 100, 1e-12);
  // a run of 1000 frames charged as one of 200: its dump share cut to a fifth
  EXPECT_NEAR(study::charged_lammps_cost(run, 200, 1000), 100 - 8, 1e-12);
  EXPECT_NEAR(study::charged_lammps_cost(run, 1000, 1000), 100, 1e-12);
  EXPECT_NEAR(study::selection_tools_cost(10, study::frame_selection("stride-5", 1000), 1000, 0.5), 2.5, 1e-12);
}

TEST(AccuracyStudy, EffectiveFramesAndTheCostsPowerOfKappa) {
  EXPECT_DOUBLE_EQ(study::effective_frames(200, 0.02, 0.04), 50);   // the blocks say the error is twice the naive
  EXPECT_DOUBLE_EQ(study::effective_frames(200, 0.04, 0.04), 200);  // independent frames
  EXPECT_THROW(study::effective_frames(200, 0.02, 0), core::InputError);
  const std::vector<double> kappa{1e4, 3e4, 1e5, 2e5};
  std::vector<double> cost;
  for (double k : kappa) cost.push_back(3 * std::sqrt(k));
  EXPECT_NEAR(*study::cost_exponent(kappa, cost), 0.5, 1e-12);
  for (std::size_t i = 0; i < kappa.size(); ++i) cost[i] = 7 * kappa[i];
  EXPECT_NEAR(*study::cost_exponent(kappa, cost), 1.0, 1e-12);
  EXPECT_FALSE(study::cost_exponent({1e4, 1e4}, {1, 2}).has_value());
  EXPECT_THROW(study::cost_exponent({1e4, 2e4}, {1, 0}), core::InputError);
}

TEST(AccuracyStudy, CheapestWithinATarget) {
  const std::vector<double> se{0.01, 0.03, 0.05, 0.02}, cost{100, 30, 10, 50};
  EXPECT_EQ(study::cheapest_within(se, cost, 0.05), 2u);
  EXPECT_EQ(study::cheapest_within(se, cost, 0.03), 1u);
  EXPECT_EQ(study::cheapest_within(se, cost, 0.02), 3u);
  EXPECT_FALSE(study::cheapest_within(se, cost, 0.005).has_value());
}

TEST(AccuracyStudy, HighPressureFiguresOfAKnownProfile) {
  // six layers: a wall layer (left out everywhere), five inside; shear rates put layers 3 and 4 lowest of the
  // five: the core is floor(5/3) = 1 layer, the slowest (layer 4)
  io::Table t;
  t.source = "made";
  t.meta = {{"profile_format", io::profile_format_tag}, {"d_m", "0.001"}, {"kn_N_per_m", "1000"}, {"kappa", "70000"},
            {"layer_width_m", "0.0005"}, {"family", "chute"}, {"rho_s_kg_per_m3", "2500"}};
  io::ProfileColumns c;
  const std::vector<double> P{-50, 10, -20, 40, 25, 0}, rate{1, 5, 4, 3, 0.5, 6}, phi{0.7, 0.55, 0.61, 0.62, 0.64, 0.59},
      gn{1, 0.2, std::exp(-1.0), std::exp(-2.0), std::exp(-3.0), 0.5};
  for (std::size_t j = 0; j < P.size(); ++j) {
    c.layer.push_back(static_cast<double>(j));
    c.z.push_back(0.0005 * static_cast<double>(j));
    c.z_over_d.push_back(0.5 * static_cast<double>(j));
    c.flags.push_back(j == 0 ? io::flag_wall : 0);
  }
  for (int q = 0; q < io::quantity_count; ++q) c.value[q].assign(P.size(), 0.0), c.error[q].assign(P.size(), 0.01);
  c.value[io::q_pressure] = P;
  c.value[io::q_shear_rate] = rate;
  c.value[io::q_packing_fraction_smoothed] = phi;
  c.value[io::q_normalized_fluidity] = gn;
  c.error[io::q_normalized_fluidity] = {0.1, 0.02, 0.1 * std::exp(-1.0), 0.2 * std::exp(-2.0), 0.3 * std::exp(-3.0), 0.05};
  io::set_profile_columns(t, std::move(c));
  t.row_line.resize(P.size());
  const io::ProfileFile p = io::read_profile(std::move(t));
  const auto core = study::creeping_core(p);
  ASSERT_EQ(core.size(), 1u);
  EXPECT_EQ(core[0], "2.00");
  const auto f = study::high_pressure_figures(p, 1000, core);
  EXPECT_DOUBLE_EQ(f.min_kn_over_Pd, 1000 / (40 * 0.001));  // the wall's 50 Pa left out, P = 0 has no ratio
  EXPECT_EQ(f.core_layers, 1u);
  EXPECT_DOUBLE_EQ(f.core_phi, 0.64);
  EXPECT_DOUBLE_EQ(f.core_phi_se, 0.01);
  EXPECT_EQ(f.dense_layers, 3u);                 // Phi_s 0.61, 0.62, 0.64 (not the wall's 0.7)
  EXPECT_NEAR(f.dense_ln_gnorm, -2.0, 1e-12);    // (-1 - 2 - 3) / 3
  EXPECT_NEAR(f.dense_ln_gnorm_se, 0.2, 1e-12);  // (0.1 + 0.2 + 0.3) / 3
}

TEST(AccuracyStudy, TimeFilesAndLogTiming) {
  const auto t = io::read_process_times(write("time.txt", "812.25 s wall, 800.5 s user, 3.25 s sys\n"));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_DOUBLE_EQ(t[0].wall_s, 812.25);
  EXPECT_DOUBLE_EQ(t[0].cpu_s(), 803.75);
  const auto tools = io::read_process_times(write("tools.time", "1.5 s user, 0.25 s sys\nCommand exited with non-zero status 1\n0.5 s user, 0 s sys\n"));
  ASSERT_EQ(tools.size(), 2u);
  EXPECT_DOUBLE_EQ(tools[0].cpu_s(), 1.75);
  EXPECT_DOUBLE_EQ(io::total_cpu_s(tools), 2.25);
  EXPECT_THROW(io::read_process_times(write("empty.time", "nothing\n")), core::InputError);
  const std::string log =
      "Loop time of 10 on 1 procs for 100 steps with 5 atoms\n"
      "Output  | 1 | 1 | 1 | 0.0 | 10.00\n"
      "Loop time of 30 on 1 procs for 300 steps with 5 atoms\n"
      "Pair    | 20 | 20 | 20 | 0.0 | 66.67\n"
      "Output  | 3 | 3 | 3 | 0.0 | 10.00\n";
  const auto lt = io::read_loop_timing(write("log.lammps", log));
  EXPECT_DOUBLE_EQ(lt.total_loop_s(), 40);
  EXPECT_DOUBLE_EQ(lt.last_share(), 0.75);
  EXPECT_DOUBLE_EQ(lt.last_output_share(), 3.0 / 40);
  EXPECT_THROW(io::read_loop_timing(write("cut.lammps", "Loop time of 10 on 1 procs for 100 steps with 5 atoms\n")), core::InputError);
}

TEST(AccuracyStudy, AccuracyTableRoundTrip) {
  io::AccuracyRow r{"fluidity", 12, 0.031, 2.5, 0.1, -0.02, 0.01, 0.05, 0.09, std::nan("")};
  const auto path = write("acc.tsv", "# a table\n" + io::accuracy_columns_line() + io::accuracy_row_line(r));
  const auto t = io::read_accuracy_table(path);
  const auto& back = t.at("fluidity");
  EXPECT_EQ(back.layers, 12u);
  EXPECT_DOUBLE_EQ(back.relative_se_median, 0.031);
  EXPECT_DOUBLE_EQ(back.bias, -0.02);
  EXPECT_TRUE(std::isnan(back.rms_z));
  EXPECT_THROW(t.at("mu_law"), core::InputError);
  EXPECT_THROW(io::read_accuracy_table(write("bad.tsv", "fluidity\t12\t0.1\n")), core::InputError);
}

TEST(AccuracyStudy, PlanRowsAndTheirRuns) {
  const std::string head = "# accuracy_plan = ngf-accuracy-plan 1\nscale\ts.lmp\nrun\tbase-x\tx\tbase\t/r\n";
  const auto p = io::read_accuracy_plan(write("plan.tsv", head + "series\tkappa-x\tbase-x\t1e4\tbase-x\ta.tsv\npde\tnewton\t4\tacc\to1\to2\n"));
  EXPECT_EQ(p.scale, "s.lmp");
  ASSERT_EQ(p.series.size(), 1u);
  EXPECT_EQ(p.run("base-x").series, "base");
  ASSERT_EQ(p.pde.size(), 1u);
  EXPECT_EQ(p.pde[0].outputs.size(), 2u);
  EXPECT_THROW(io::read_accuracy_plan(write("p2.tsv", head + "series\tk\tother\t1\tbase-x\ta.tsv\n")), core::InputError);  // no run row
  EXPECT_THROW(io::read_accuracy_plan(write("p3.tsv", head + "frames\tbase-x\tstride-1\n")), core::InputError);             // fields
  EXPECT_THROW(io::read_accuracy_plan(write("p4.tsv", "run\tbase-x\tx\tbase\t/r\n")), core::InputError);                   // no tag
}

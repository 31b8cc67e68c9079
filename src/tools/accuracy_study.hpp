#pragma once
// ngf-study accuracy's job as a library call: the accuracy study's plan (io/accuracy_plan.hpp: the runs of
// studies/accuracy and the ngf-accuracy tables made over them) -> its tables (a TSV per knob), the plot's
// data and the Markdown report. The numbers are study::'s (study/accuracy_study.hpp); the TSVs and the
// Markdown are accuracy_study_render's.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/accuracy_format.hpp"
#include "io/accuracy_plan.hpp"
#include "study/accuracy_study.hpp"

namespace ngf::tools {

struct AccuracyStudyTables {
  struct Frames {
    std::string flow;
    study::FrameSelection selection;
    std::int64_t interval_steps = 0;
    double lammps_cpu_s = 0, tools_cpu_s = 0, n_eff_g = 0;
    io::AccuracyRow phi, dv, mu, g;
  };
  struct Series {
    std::string table, run, flow, value, grains;
    double value_number = 0;  // the value as a number (NaN: not one)
    double lammps_cpu_s = 0, cost_ratio = 0;
    bool charged = false;  // a base run charged the scale's frames
    io::AccuracyRow mu_law, F_law, phi;
  };
  struct Exclusion {
    std::string flow, margin_d;
    io::AccuracyRow mu_law, F_law;
  };
  struct Layers {
    std::string flow, width_d, weighting;
    double tools_cpu_s = 0;
    io::AccuracyRow phi, shear_rate, g;
  };
  struct Pde {
    std::string method, refine, iterations;
    std::size_t nodes = 0;
    double solve_s = 0;  // the median over the repeats
    io::AccuracyRow g;
  };
  struct HighP {
    std::string flow, kappa;
    std::optional<double> lammps_cpu_s;  // none: the reference (the bundled profile, no run of its own)
    study::HighPressureFigures figures;
    std::size_t pde_layers = 0;
    double pde_rms = 0, micro_rms = 0;
  };
  std::vector<Frames> frames;
  std::vector<std::string> series_tables;  // in the plan's order
  std::vector<Series> series;
  std::vector<Exclusion> exclusions;
  std::vector<Layers> layers;
  std::vector<Pde> pde;
  std::vector<HighP> highp;
  // for the report's opening: the runs, their CPU seconds (user + sys) and LAMMPS's version
  std::size_t runs = 0;
  double runs_cpu_s = 0;
  std::string lammps_version;
};
AccuracyStudyTables accuracy_study_tables(const io::AccuracyPlan& plan);

// the plot's data: a file name and its "x y [lo hi]" lines
struct PlotData {
  std::string file, text;
};
struct AccuracyStudyOutput {
  std::map<std::string, std::string> tables;  // file name in tables/ -> TSV
  std::vector<PlotData> plot;                 // in plot/
  std::string report;                         // README.md
};
// machine: the report's "on N cores of CPU with M GiB" (what the study ran on); date: its day
AccuracyStudyOutput render_accuracy_study(const AccuracyStudyTables& t, const core::Provenance& prov, const std::string& machine,
                                          const std::string& date);

struct AccuracyStudyOptions {
  std::string plan;     // path or "-"
  std::string out_dir;  // tables/, plot/ and README.md under it
};
void run_study_accuracy(const AccuracyStudyOptions& opt, const core::Provenance& prov);

// "NAME <TAB> FRAMES_SPEC <TAB> MIN_STRAIN" for each of the study's frame selections of a run of the
// metadata's frames (study::frame_selection): what the shell gives ngf-average.
std::string run_study_accuracy_selections(const std::string& metadata);

}  // namespace ngf::tools

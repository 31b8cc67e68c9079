#pragma once
// The accuracy-vs-cost study's arithmetic (studies/accuracy, issue 8): what a frame selection is, what a
// setting cost, how many independent frames a block-averaged error is worth, the cost's power of kappa,
// the cheapest sampling for a target error, and the high-pressure stiffness figures of a profile. Pure
// functions over values; the study's shell runs LAMMPS and the tools, ngf-study accuracy reads their files.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/profile_format.hpp"

namespace ngf::study {

// A frame selection of a dense run (TOTAL frames over the sampled window): "stride-S" (every S-th frame of
// the same window) or "first-N" (the first N frames: a shorter window).
struct FrameSelection {
  std::string name;
  std::string frames_spec;  // ngf-average --frames: "::S" or "0:N"
  std::size_t frames = 0;   // frames kept
  std::size_t stride = 1;   // every stride-th frame (interval = stride dump intervals)
  double window = 1;        // the fraction of the sampled window they span
};
// Throws InputError for a name that is neither, a stride or count of 0, or a count beyond total.
FrameSelection frame_selection(const std::string& name, std::size_t total);
// the study's selections, densest first
const std::vector<std::string>& study_frame_selections();
// The paper's strain rule (25) scaled to a selection's window: every selection keeps the layers that reach
// strain 25 over the whole run.
inline constexpr double strain_goal = 25;
inline double selection_min_strain(const FrameSelection& s) { return strain_goal * s.window; }

// A run's LAMMPS CPU time split as its log's timing says: the stages before the sampled one (paid whatever
// is sampled), the sampled stage's compute and its output (the dump).
struct RunCost {
  double cpu_s = 0;          // the run's user + sys
  double sampled_share = 0;  // the sampled (last) stage's share of the loop time
  double output_share = 0;   // the sampled stage's output's share of the loop time
};
// What a selection of the run's frames would have cost: the stages before sampling, the window's share of the
// sampled stage's compute, and the dump of its frames.
double selection_lammps_cost(const RunCost& run, const FrameSelection& s, std::size_t total);
// A run that wrote `total` frames charged as one that wrote `charged` (the same window, the dump's share scaled).
double charged_lammps_cost(const RunCost& run, std::size_t charged, std::size_t total);
// Our tools' cost of a selection: the binning of the run's frames, its share for the frames kept, plus the
// averaging's own.
double selection_tools_cost(double binning_cpu_s, const FrameSelection& s, std::size_t total, double averaging_cpu_s);
// N_eff = N (se_naive / se)^2: the independent frames a block-averaged error se is worth (se_naive: every
// frame its own block). Throws InputError when se is not positive.
double effective_frames(std::size_t frames, double se_naive, double se);

// The cost's power of kappa: the least-squares slope of ln cost against ln kappa (sqrt would be 0.5).
// None with fewer than 2 distinct kappas; throws InputError for a value that is not positive.
std::optional<double> cost_exponent(const std::vector<double>& kappa, const std::vector<double>& cost);

// The cheapest selection whose relative error in g is at most target: the index of the least cost among
// the rows with se <= target (none: no row reaches it).
std::optional<std::size_t> cheapest_within(const std::vector<double>& se, const std::vector<double>& cost, double target);

// The high-pressure stiffness figures of one profile (issue 14) outside the wall exclusion.
struct HighPressureFigures {
  double min_kn_over_Pd = 0;  // the lowest kn/(|P| d) over the layers with P != 0
  std::size_t core_layers = 0;
  double core_phi = 0, core_phi_se = 0;  // the core's mean smoothed Phi, and the mean of its layers' se
  std::size_t dense_layers = 0;          // Phi_s > dense_phi with a positive g d/dv
  double dense_ln_gnorm = 0, dense_ln_gnorm_se = 0;  // their mean ln(g d/dv), and the mean relative se
};
// the creeping core: the heights of the third of the non-wall layers with the lowest shear rate, as z/d to
// 0.01 d ("%.2f": how another run's layers are matched to them)
std::vector<std::string> creeping_core(const io::ProfileFile& reference);
std::string core_height_label(double z_over_d);
inline constexpr double highP_dense_phi = 0.6;
// kn: the contact stiffness (N/m); core: creeping_core of the reference run, matched by z/d to 0.01 d.
HighPressureFigures high_pressure_figures(const io::ProfileFile& p, double kn, const std::vector<std::string>& core);

}  // namespace ngf::study

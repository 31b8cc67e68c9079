#pragma once
// The cell study's numbers (studies/cell): each run that changes one factor of a long flow against its
// base over the same parts. Per flow: its window, its dense end (the unflagged layers at Phi_s >= 0.63,
// and the creeping core there that the strain rule leaves out) with errors from a delete-one-part
// jackknife, its best-fit A and PDE RMS, a planar flow's bulk point against the fitted F. Per pair of
// runs: each quantity's shift with its statistical error, the spread over the analysis variants, and the
// verdict (stats/paired.hpp). Values in, result objects out: the files are read by the tool.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/comparison_summary.hpp"
#include "io/headline_format.hpp"
#include "io/parameters.hpp"
#include "io/profile_format.hpp"
#include "stats/group_mean.hpp"
#include "stats/paired.hpp"

namespace ngf::study {

// The layers of a mean over a group: which rows of a profile belong to it.
enum class LayerGroup {
  dense,    // unflagged, Phi_s >= dense_end_phi
  core,     // flagged for their strain alone (the creeping core, in no fit), Phi_s >= dense_end_phi
};
inline constexpr double core_bins_lo = 0.625, core_bins_width = 0.0025;  // core.md's bins in Phi_s
inline constexpr double pooled_lo = 0.635, pooled_hi = 0.645;           // where the gap's core and its base's meet

// A group's mean g d/dv with its jackknife error over the replicates (the profile's parts with one left
// out each; none: error 0) and how many of its layers are unflagged. Throws InputError naming the
// replicate that lacks one of the group's layers.
struct LayerMean {
  stats::GroupMean mean;
  std::size_t unflagged = 0;
};
std::optional<LayerMean> layer_mean(const io::ProfileFile& p, const std::vector<io::ProfileFile>& replicates,
                                    const std::vector<std::size_t>& rows);
std::vector<std::size_t> group_rows(const io::ProfileFile& p, LayerGroup g);

// A chute's or gravity flow's own numbers (flow.md).
struct DenseEnd {
  double window_d_over_V0 = 0;
  std::size_t unflagged = 0;
  std::optional<double> densest_phi, densest_phi_se;  // the densest unflagged layer's Phi_s
  std::optional<LayerMean> dense;                     // unflagged at Phi_s >= 0.63
  std::optional<LayerMean> core;                      // the creeping core there
  double core_mean_strain = 0;
};
DenseEnd dense_end(const io::ProfileFile& p, const std::vector<io::ProfileFile>& replicates);

// A homogeneous planar flow's bulk point as the fit uses it (rheology::flow_points), against the fitted
// F; none when the fit leaves the flow out (no layer has the strain yet, or its equilibrium failed).
struct BulkPoint {
  double I = 0, phi = 0, gn = 0, gn_se = 0, F_fit = 0;
  std::optional<double> ln_deficit() const;     // ln(g d/dv / F fit); none where either is not > 0
  double ln_deficit_se() const { return gn > 0 ? gn_se / gn : 0; }  // that of ln g d/dv (F's is common to both sides)
};
std::optional<BulkPoint> bulk_point(const io::ProfileFile& p, const io::ParameterFile& fit);

// The quantities a verdict compares.
struct Quantity {
  const char* key;
  const char* label;
  stats::ErrorModel model;
};
const std::vector<Quantity>& chute_quantities();
const std::vector<Quantity>& planar_quantities();
const std::vector<Quantity>& headline_quantities();  // the 20-flow numbers
inline constexpr const char* zero_beyond_data_key = "F_zero_beyond_data";
inline constexpr const char* zero_key = io::param::F_zero_phi;

// One side of a comparison: its analysis (profile, fit, comparison, headline) and, for the baseline
// analysis, the jackknife over the flow's parts (profiles, and headlines where made).
struct Side {
  io::ProfileFile profile;
  std::optional<io::ParameterFile> fit;           // planar flows
  std::optional<io::ComparisonSummary> summary;   // chutes and gravity flows
  io::HeadlineFile headline;
  std::vector<io::ProfileFile> replicates;        // empty: no jackknife (a variant's side)
  std::vector<io::HeadlineFile> replicate_headlines;
};
// The side's numbers by quantity key (a key absent: not measured).
std::map<std::string, stats::SideValue> side_numbers(const Side& s, const std::string& flow);
// The delete-one-part jackknife error of a headline number over the replicates' headlines: none where
// one lacks it or there are fewer than 2; 0 where all agree to 1e-9 (a number that does not depend on
// this flow).
std::optional<double> headline_jackknife_se(const std::vector<io::HeadlineFile>& hs, const std::string& key);

struct QuantityVerdict {
  Quantity quantity;
  bool extrapolated = false;  // F's zero beyond the data on both sides
  stats::SideValue base, run;
  stats::PairedShift shift;
};
struct Comparison {
  std::string id, factor, flow;
  std::size_t parts = 0;
  bool planar = false;
  std::vector<QuantityVerdict> quantities;
};
// baseline: the sides' numbers under the baseline analysis; variants: (base, run) under each variant
Comparison compare_runs(std::string id, std::string factor, std::string flow, std::size_t parts, bool planar,
                        const std::map<std::string, stats::SideValue>& base, const std::map<std::string, stats::SideValue>& run,
                        const std::vector<std::pair<std::map<std::string, stats::SideValue>, std::map<std::string, stats::SideValue>>>& variants);

// core.md: a chute run's and its base's layers at Phi_s >= 0.625 (unflagged or in the creeping core) in
// bins of 0.0025, and those at 0.635-0.645 pooled, with the run - base difference.
struct CoreBin {
  long index = 0;
  std::optional<LayerMean> base, run;
};
struct CoreComparison {
  std::string label;
  std::vector<CoreBin> bins;
  std::optional<LayerMean> pooled_base, pooled_run;
  double pooled_shift() const { return pooled_run->mean.mean - pooled_base->mean.mean; }
  double pooled_shift_se() const;
};
CoreComparison compare_cores(std::string label, const io::ProfileFile& base, const std::vector<io::ProfileFile>& base_replicates,
                             const io::ProfileFile& run, const std::vector<io::ProfileFile>& run_replicates);

}  // namespace ngf::study

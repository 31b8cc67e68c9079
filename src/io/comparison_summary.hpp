#pragma once
// ngf-compare's summary table (its -o output): a row per flow (index, family, layers, the RMS and
// largest |ln| of each pair of fluidities, the baselines' RMS), each flow named in the metadata
// ("flow_N = NAME (family)") with its own best-fit A ("flow_N_best_A = A +- se"). Its one owner: the
// writer takes the keys and columns from here, and the studies read a flow's numbers through
// read_comparison_summary.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "io/table.hpp"

namespace ngf::io {

inline constexpr const char* summary_flow_column = "flow";  // the flow's index (not key)
inline constexpr const char* summary_rms_op_pde_column = "rms_ln_op_pde";
inline constexpr const char* summary_layers_column = "layers";
inline constexpr const char* summary_rms_op_micro_column = "rms_ln_op_micro";
std::string summary_flow_key(std::size_t i);    // "flow_N": "NAME (family)"
std::string summary_best_A_key(std::size_t i);  // "flow_N_best_A": "A +- se"
std::string summary_best_A_text(double best, double se);

struct SummaryFlow {
  std::string name, family;
  std::optional<double> best_A, best_A_se;  // none: the flow has no best-fit A
  double rms_ln_op_pde = 0;                 // RMS |ln g_op/g_pde| at the comparison's A
  double rms_ln_op_micro = 0;               // RMS |ln g_op/g_micro|
  std::size_t layers = 0;                   // the layers compared
};
struct ComparisonSummary {
  std::string source;
  std::vector<SummaryFlow> flows;  // by index
  const SummaryFlow* find(const std::string& flow) const;  // nullptr when absent
};
// Throws InputError naming the file when it is not an ngf-compare summary (no flow_N lines, a flow's
// row missing, an unreadable best A).
ComparisonSummary read_comparison_summary(const std::string& path);
ComparisonSummary read_comparison_summary(const Table& t);

}  // namespace ngf::io

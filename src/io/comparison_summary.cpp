#include "io/comparison_summary.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"

namespace ngf::io {

std::string summary_flow_key(std::size_t i) { return "flow_" + std::to_string(i); }
std::string summary_best_A_key(std::size_t i) { return summary_flow_key(i) + "_best_A"; }
std::string summary_best_A_text(double best, double se) { return core::shortest(best) + " +- " + core::shortest(se); }

const SummaryFlow* ComparisonSummary::find(const std::string& flow) const {
  for (const auto& f : flows)
    if (f.name == flow) return &f;
  return nullptr;
}

namespace {
double number_in(const std::string& text, const std::string& where) {
  double x = 0;
  const char* e = text.data() + text.size();
  if (core::scan_number(text.data(), e, x) != e) throw core::InputError(where + ": '" + text + "' is not a number");
  return x;
}
}  // namespace

ComparisonSummary read_comparison_summary(const Table& t) {
  ComparisonSummary s;
  s.source = t.source;
  const auto& index = t.column(summary_flow_column);
  const auto& rms = t.column(summary_rms_op_pde_column);
  const auto& micro = t.column(summary_rms_op_micro_column);
  const auto& layers = t.column(summary_layers_column);
  for (std::size_t i = 0;; ++i) {
    const std::string* named = t.meta.find(summary_flow_key(i));
    if (!named) break;
    SummaryFlow f;
    const auto open = named->rfind(" (");
    if (open == std::string::npos || named->back() != ')')
      throw core::InputError(t.source + ": " + summary_flow_key(i) + " '" + *named + "', expected 'NAME (family)'");
    f.name = named->substr(0, open);
    f.family = named->substr(open + 2, named->size() - open - 3);
    if (const std::string* a = t.meta.find(summary_best_A_key(i))) {
      const auto pm = a->find(" +- ");
      if (pm == std::string::npos)
        throw core::InputError(t.source + ": " + summary_best_A_key(i) + " '" + *a + "', expected 'A +- se'");
      f.best_A = number_in(a->substr(0, pm), t.source + ": " + summary_best_A_key(i));
      f.best_A_se = number_in(a->substr(pm + 4), t.source + ": " + summary_best_A_key(i));
    }
    bool found = false;
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (index[r] == static_cast<double>(i)) {
        f.rms_ln_op_pde = rms[r];
        f.rms_ln_op_micro = micro[r];
        f.layers = static_cast<std::size_t>(layers[r]);
        found = true;
        break;
      }
    if (!found) throw core::InputError(t.source + ": no row for flow " + std::to_string(i) + " (" + f.name + ")");
    s.flows.push_back(f);
  }
  if (s.flows.empty()) throw core::InputError(t.source + ": not an ngf-compare summary (no " + summary_flow_key(0) + " line)");
  return s;
}

ComparisonSummary read_comparison_summary(const std::string& path) { return read_comparison_summary(read_table(path)); }

}  // namespace ngf::io

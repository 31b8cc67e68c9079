#pragma once
// A paired comparison: one number measured on a base run and on a run that differs from it in one
// factor (the cell study's stiffness, gap, grain sizes, wall spin), each side also analysed under a set
// of analysis variants. The shift run - base, its statistical error, the spread the analysis choices
// give, and the verdict by a rule fixed before the data: a shift of 2 total errors or more is resolved.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace ngf::stats {

// How the shift's statistical error is made.
enum class ErrorModel {
  // The number is the run's own (its A, its dense layers' mean): the two sides are independent runs,
  // error sqrt(se_base^2 + se_run^2).
  independent_runs,
  // The number comes from a fit over many flows that differ in this one flow only (F's zero, A per
  // family): the noise of the shift is that flow's, each side's delete-one-part jackknife over the
  // flow's parts, sqrt(jk_base^2 + jk_run^2); none when a side has no jackknife.
  one_flow_of_many,
};

struct SideValue {
  std::optional<double> value;        // none: not measured on this side
  double standard_error = 0;          // the side's own (independent_runs), or the fit's (shown only)
  std::optional<double> jackknife_se; // one_flow_of_many: the jackknife over the flow's parts
};

struct PairedInput {
  ErrorModel model = ErrorModel::independent_runs;
  SideValue base, run;
  // each analysis variant's (base, run) values; a variant that does not measure both is left out
  std::vector<std::pair<std::optional<double>, std::optional<double>>> variants;
  // the number lies beyond the data on both sides (F's zero where g d/dv has not fallen): a shift of it
  // is the fit's extrapolation moving, never a measured shift
  bool extrapolated = false;
};

inline constexpr double resolved_at_total_errors = 2;  // the rule fixed before the data

enum class Outcome {
  not_measured,           // a side lacks the number
  unaffected,             // one_flow_of_many: neither side's jackknife moves and the shift is 0
  resolved,               // |shift| >= 2 total errors, with a statistical error
  not_resolved,
  not_judged_no_statistical_error,  // no statistical error: the spread alone does not bound the noise
  not_judged_no_error,              // neither a statistical error nor a spread
  extrapolation_moves,    // resolved by the rule, but the number is an extrapolation on both sides
};
const char* outcome_name(Outcome o);  // "resolved", "not resolved", ...

struct PairedShift {
  Outcome outcome = Outcome::not_measured;
  double base = 0, run = 0, shift = 0;
  double statistical_error = 0;  // 0: none known
  std::size_t variants_measured = 0;
  double spread = 0;                  // RMS of (a variant's shift - the baseline's shift)
  double lowest = 0, highest = 0;     // of the variants' shifts
  double base_spread = 0, run_spread = 0;  // RMS of (a variant's value - the baseline's), per side
  double total_error = 0;             // sqrt(statistical^2 + spread^2) (the statistical alone without variants)
  double in_total_errors() const { return total_error > 0 ? shift / total_error : 0; }
};

PairedShift paired_shift(const PairedInput& in);

}  // namespace ngf::stats

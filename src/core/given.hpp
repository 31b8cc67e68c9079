#pragma once
// A number a run needs, given by the user (an option or a metadata file), checked against what the data
// themselves say of it: agreeing, trusted over the data, or refused. One rule for every tool that takes such
// a value (ngf-bin's rho_s, d and dt against the dump; ngf-average's d, rho_s, g and P_wall against the layer
// data), so that the tolerance test, the refusal's wording and the source recorded in the output are the same.
#include <optional>
#include <string>

#include "core/error.hpp"

namespace ngf::core {

enum class Given { option, metadata, none };

// What is checked and how a refusal reads: "WHERE: WHAT given, V, contradicts DATA_WHAT, X" (an option) or
// "WHERE: WHAT in META_FILE, V, contradicts DATA_WHAT, X" (a metadata file).
struct GivenCheck {
  std::string what;                    // "the grain diameter d"
  std::string data_what;               // "the flowing grains' mean diameter"
  std::string where;                   // the file (and line or frame) the data come from
  double tolerance = 0;                // relative: |value - data| <= tolerance |data| agrees
  Remedy remedy = Remedy::none;        // for a given option the data contradict (a usage error)
  std::string meta_file;               // the metadata file a Given::metadata value came from
  std::string option_label = "given";  // how a given option is named in the recorded source
};

// the value to use and where it came from (for the output's metadata)
struct CheckedValue {
  double value;
  std::string source;
};

// The recorded name of a value's source: the check's option label, or "the metadata's".
std::string given_label(Given given, const GivenCheck& check);

// Checks `value` (given as `given`, not Given::none) against the data's `data` (none: not carried, not
// checked). Agreeing or trusted: the value with its source. Contradicted and not trusted: throws UsageError
// (an option: the user's to drop or trust) or InputError (a metadata file: another run's?).
CheckedValue check_given(double value, Given given, std::optional<double> data, bool trusted, const GivenCheck& check);

}  // namespace ngf::core

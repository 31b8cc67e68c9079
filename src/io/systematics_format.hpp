#pragma once
// Systematics tables (ngf-systematics' output; read by ngf-hstop for A's systematic spread): per quoted
// number the baseline analysis's value and statistical error, the spread the analysis variants give (the
// RMS of their shifts from the baseline) and the largest shift, then each variant's value. One row per
// number that every variant has; its name in the metadata (quantity_N), the variants' labels likewise
// (variant_K), and "systematics_format = ngf-systematics 1".
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/table.hpp"

namespace ngf::io {

inline constexpr const char* systematics_format_key = "systematics_format";
inline constexpr const char* systematics_format_version = "ngf-systematics 1";

struct SystematicsEntry {
  std::string quantity;
  double value = 0, standard_error = 0;  // the baseline's
  double spread_rms = 0;                 // RMS of (variant - baseline)
  double max_shift = 0;                  // the largest |variant - baseline|, signed
  std::size_t max_shift_variant = 0;     // index into SystematicsTable::variants
  std::size_t variants_present = 0;
  std::vector<double> variant_values;    // one per variant
};
struct SystematicsTable {
  std::string source, baseline;
  std::vector<std::string> variants;
  std::vector<SystematicsEntry> entries;  // every variant has each (those some lack: `partial`, not here)
  std::vector<std::string> partial;        // written as one metadata line, not read back
  const SystematicsEntry* find(const std::string& quantity) const;  // nullptr when absent
};

Table systematics_to_table(const SystematicsTable& s);
// Throws InputError naming the file (and line) when it is not a systematics table.
SystematicsTable read_systematics(const std::string& path);

}  // namespace ngf::io

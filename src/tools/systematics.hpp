#pragma once
// ngf-systematics' job as a library call: headline files (ngf-compare --headline) of one baseline
// analysis and its variants (other analysis choices, windows, run lengths, cells) -> per quoted number
// its value and statistical error (the baseline's) beside the spread the variants give (the RMS of their
// shifts from the baseline, and the largest); or, for a series whose labels are numbers (CPU hours, a
// window's start), each number and its error against the label.
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/headline_format.hpp"
#include "io/systematics_format.hpp"
#include "io/table.hpp"

namespace ngf::tools {

// a quoted number's row: what the table keeps (io::SystematicsEntry: value, standard error, spread, each
// variant's value (NaN: the variant lacks it)) and its unit
struct SystematicsRow : io::SystematicsEntry {
  std::string unit;
};
struct Systematics {
  std::string baseline;               // its label
  std::vector<std::string> variants;  // their labels
  std::vector<SystematicsRow> rows;   // the baseline's quantities, in its order
};
// Throws UsageError when there is no variant or two inputs share a label.
Systematics systematics(const io::HeadlineFile& baseline, const std::vector<io::HeadlineFile>& variants);

// A series: each input's label is a number x (e.g. CPU hours); per quantity that every input has, its
// value and error at each x.
struct Series {
  std::vector<double> x;
  std::vector<std::string> labels, quantities;
  std::vector<std::vector<double>> value, se;  // [quantity][input]
  std::vector<std::string> partial;            // quantities some input lacks (left out)
};
// Throws UsageError naming a label that is not a number.
Series series(const std::vector<io::HeadlineFile>& inputs);

io::Table systematics_table(const Systematics& s);
std::string systematics_report(const Systematics& s);  // Markdown
io::Table series_table(const Series& s);

struct SystematicsOptions {
  std::vector<std::string> inputs;  // headline files; the first is the baseline
  bool series = false;
  std::string output = "-", report;
};
// Returns the report (Markdown; empty in series mode).
std::string run_systematics(const SystematicsOptions& opt, const core::Provenance& prov);

}  // namespace ngf::tools

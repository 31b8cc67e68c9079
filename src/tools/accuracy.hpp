#pragma once
// ngf-accuracy's job as a library call: accuracy figures of one profile (or any z-indexed table, e.g.
// an ngf-pde-solve output), against a reference run of the same flow and/or against fitted laws.
// Per field: the noise (the layers' relative standard errors) and, given a reference, the difference
// from it (the reference interpolated linearly in z onto this table's unflagged layers inside the
// reference's unflagged span): mean (bias), RMS, max, and the RMS in units of the combined standard
// error. Per law (with --params): the mean log residual of mu against mu(I) and of g d/dv against
// F(Phi) over the unflagged layers, i.e. how far the data sit from the fitted curves; with a reference,
// the shift of that residual against the reference run's (the shift of mu(I) and F(Phi) a knob causes).
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/accuracy_format.hpp"
#include "io/parameters.hpp"
#include "io/table.hpp"

namespace ngf::tools {

struct AccuracyOptions {
  std::string table;                // profile (or pde output) to assess
  std::string reference;            // optional: the best-resolved run of the series
  std::string parameters;           // optional: ngf-fit parameter file (the law rows)
  std::vector<std::string> fields;  // default: the profile fields the study reports (those present)
  std::string output = "-";
};

using Accuracy = io::AccuracyRow;  // the table's row (io/accuracy_format.hpp)

// Throws InputError naming the file (missing columns, no overlap, no unflagged layers).
// parameters: ngf-fit's, for the law rows (nullptr: none)
std::vector<Accuracy> assess(const io::Table& t, const io::Table* reference, const io::ParameterFile* parameters,
                             const std::vector<std::string>& fields);

// The TSV: provenance, what the columns mean, the flow's metadata, one row per quantity; NA where a
// figure is not available (no reference, no standard errors in the input).
std::string format_accuracy(const std::vector<Accuracy>& a, const io::Table& t, const io::Table* reference,
                            const core::Provenance& prov);

void run_accuracy(const AccuracyOptions& opt, const core::Provenance& prov);

}  // namespace ngf::tools

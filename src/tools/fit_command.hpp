#pragma once
// ngf-fit's job as a library call: steady profiles (ngf-average) of many flows -> the mu(I) law and
// F(Phi) with errors, the supplement's alternative collapses, a parameter file and a report.
#include <optional>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/profile_format.hpp"
#include "tools/fitted_laws.hpp"

namespace ngf::tools {

// The tool's job: the files, and what the fits are asked (FitSettings).
struct FitOptions : FitSettings {
  std::vector<std::string> profiles;
  std::string output = "-";          // parameter file
  std::string report;                // Markdown report file (always returned as text too)
  std::string collapse_data;         // TSV of every point used, with the collapse variables
  std::optional<io::GrainSize> grain_size;  // re-express the profiles' I and g d/dv with this d (default: as averaged)
};

struct FitSummary {
  std::string report;  // Markdown
};

FitSummary run_fit(const FitOptions& opt, const core::Provenance& prov);

}  // namespace ngf::tools

#pragma once
// ngf-fit's job as a library call: steady profiles (ngf-average) of many flows -> the mu(I) law and
// F(Phi) with errors, the supplement's alternative collapses, a parameter file and a report.
#include <optional>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/profile_format.hpp"

namespace ngf::tools {

struct FitOptions {
  std::vector<std::string> profiles;
  std::string output = "-";          // parameter file
  std::string report;                // Markdown report file (always returned as text too)
  std::string collapse_data;         // TSV of every point used, with the collapse variables
  std::string mu_points = "flow";    // flow: one point per flow (bulk mean); layers: every unflagged layer
  std::string mu_families = "planar";
  std::string mu_start;              // "mu_s,delta_mu,I0" (default: the paper's)
  std::string f_start;               // "F0,phi_star,w,c" (default: the paper's)
  std::string branch = "auto";       // auto | minus | plus
  bool include_failed_equilibrium = false;  // also fit flows whose equilibrium check failed
  double mu_max_I = 0.6;             // mu(I) points above this I are left out (the paper's range); <= 0: none
  bool fit_mu = true, fit_f = true;
  std::optional<io::GrainSize> grain_size;  // re-express the profiles' I and g d/dv with this d (default: as averaged)
};

struct FitSummary {
  std::string report;  // Markdown
};

FitSummary run_fit(const FitOptions& opt, const core::Provenance& prov);

}  // namespace ngf::tools

#pragma once
#include <array>
// ngf-fit's job as a library call: steady profiles (ngf-average) of many flows -> the mu(I) law and
// F(Phi) with errors, the supplement's alternative collapses, a parameter file and a report.
#include <optional>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/profile_format.hpp"

namespace ngf::tools {

// The μ(I) points: one bulk point per flow, or every unflagged layer.
enum class MuPoints { flow, layers };
// The hyperbola's branch: the data choose (both fitted), or one of them.
enum class Branch { automatic, minus, plus };
const char* to_string(MuPoints m);

struct FitOptions {
  std::vector<std::string> profiles;
  std::string output = "-";          // parameter file
  std::string report;                // Markdown report file (always returned as text too)
  std::string collapse_data;         // TSV of every point used, with the collapse variables
  MuPoints mu_points = MuPoints::flow;
  std::vector<std::string> mu_families{"planar"};
  std::optional<std::array<double, 3>> mu_start;  // mu_s, delta_mu, I0 (default: the paper's)
  std::optional<std::array<double, 4>> f_start;   // F0, phi_star, w, c (default: the paper's)
  Branch branch = Branch::automatic;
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

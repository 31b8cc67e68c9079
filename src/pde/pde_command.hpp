#pragma once
// ngf-pde-solve's job as a library call: an ngf-average profile (+ ngf-fit parameters) -> the steady
// NGF fluidity across the flow, the local solution, and the velocity the model predicts.
#include <string>

#include "core/provenance.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "pde/fluidity_pde.hpp"

namespace ngf::pde {

struct PdeOptions {
  std::string profile = "-";
  std::string output = "-";
  std::string parameters;          // ngf-fit output (mu_s, mu_2, b); flags below override
  double A = 0.44;
  double mu_s = -1, mu_2 = -1, b = -1, I0 = -1;  // < 0: from the parameter file, else the paper's
  int refine = 1;                  // nodes per layer interval
  std::string method = "newton";
  std::string bottom = "dirichlet", top = "dirichlet";
  std::string z_range;             // "Z0:Z1" in d above the bottom wall (default: the unflagged span)
  unsigned exclude_flags = 7;      // layer flags that end the default interval
  bool flat_start = false;
  double tolerance = 1e-10;
};

// A profile's PDE solution at the nodes, with what the tools print next to it.
struct ProfileSolution {
  Problem problem;
  Material material;
  std::string material_source;
  Solution solution;
  std::vector<double> velocity_pde, velocity_dem, fluidity_dem, shear_rate_pde;
  double seconds = 0;
  double d = 0;  // the flow's d_m
};

// Builds the problem from an ngf-average profile (interval, refinement, boundary values) and solves it.
ProfileSolution solve_profile(const io::ProfileFile& profile, const PdeOptions& opt);

struct PdeSummary {
  Solution solution;
  std::string report;  // convergence, for stderr
};

PdeSummary run_pde(const PdeOptions& opt, const core::Provenance& prov);

}  // namespace ngf::pde

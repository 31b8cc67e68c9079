#pragma once
// ngf-compare's job as a library call: for each flow, the three definitions of the fluidity —
// g_op = shear rate / mu (DEM), g_pde (the steady NGF equation), g_micro = F(Phi) dv/d — side by side,
// with per-flow and per-family log errors, the velocity the PDE predicts, a summary table, a Markdown
// report and figures (gnuplot).
#include <optional>
#include <string>
#include <vector>

#include "core/progress.hpp"
#include "io/profile_format.hpp"
#include "core/provenance.hpp"

namespace ngf::tools {

struct CompareOptions {
  std::vector<std::string> profiles;  // ngf-average outputs
  std::string parameters;             // ngf-fit output (mu(I) and F(Phi))
  std::vector<std::string> pde;       // ngf-pde-solve outputs (matched by flow); missing flows are solved here
  double A = 0.44;                    // for the flows solved here
  std::optional<io::GrainSize> grain_size;  // re-express the profiles' I and g d/dv with this d (default: as averaged)
  bool a_profile = true;              // the best-fit A per family and overall (solves every flow per A)
  double a_min = 0.1, a_max = 1.5, a_step = 0.02;
  std::string output = "-";           // summary TSV
  std::string report;                 // Markdown
  std::string figures;                // directory for PNGs, data and gnuplot scripts ("" = none)
  std::string headline;               // headline file: the quoted numbers, for ngf-systematics ("" = none)
  std::string label;                  // the headline's variant label ("" = the file name's stem)
  double max_log_error = -1;          // > 0: fail (exit 3) when an overall RMS |ln g_a/g_b| exceeds it
};

struct CompareSummary {
  std::string report;
  bool pass = true;
  std::string failure;
  std::vector<std::string> figures;  // PNG files written
};

// progress: as each flow starts (items: the flows done so far).
CompareSummary run_compare(const CompareOptions& opt, const core::Provenance& prov,
                           const core::ProgressFn& progress = {});

}  // namespace ngf::tools

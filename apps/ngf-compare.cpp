// ngf-compare: the three definitions of g side by side, with a summary, a report and figures.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app_common.hpp"
#include "tools/compare_command.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::CompareOptions o;
  bool quiet = false;
  app.description(
      "Compare the three definitions of the granular fluidity per flow and family: g = shear rate/mu (DEM), the "
      "steady NGF PDE, and F(Phi) dv/d; with the velocity the PDE predicts, a summary table, a Markdown report and "
      "gnuplot figures.");
  app.add_option("profiles", o.profiles, "ngf-average profiles (one per flow)")->required();
  ngf::apps::add_params(app, o.parameters, "")->required();
  app.add_option("--pde", o.pde, "an ngf-pde-solve output (repeat per flow; flows without one are solved here)")
      ->allow_extra_args(false);
  ngf::apps::add_number(app, "--A", o.A, "nonlocal amplitude for the flows solved here", ngf::apps::Sign::nonnegative);
  bool no_a_profile = false;
  app.add_flag("--no-a-profile", no_a_profile, "skip the best-fit A scan (every flow solved at each A): faster, no best-fit A");
  ngf::apps::add_number(app, "--a-min", o.a_min, "the best-fit A's scan: from this A (0: from the local solution)",
                        ngf::apps::Sign::nonnegative);
  ngf::apps::add_number(app, "--a-max", o.a_max, "the best-fit A's scan: up to this A", ngf::apps::Sign::positive);
  ngf::apps::add_number(app, "--a-step", o.a_step, "the best-fit A's scan: step", ngf::apps::Sign::positive);
  ngf::apps::add_output(app, o.output, "summary TSV");
  app.add_option("--report", o.report, "Markdown report file");
  app.add_option("--figures", o.figures, "directory for the PNG figures (with their data and gnuplot script)");
  app.add_option("--headline", o.headline, "also write the quoted numbers (fit and comparison) for ngf-systematics");
  app.add_option("--label", o.label, "the headline's label (the analysis variant; default: the headline file's stem)");
  ngf::apps::add_number(app, "--max-log-error", o.max_log_error, "exit 3 if an overall RMS |ln(g_a/g_b)| exceeds this",
                        ngf::apps::Sign::positive);
  ngf::apps::add_grain_size(app, o.grain_size, "re-express the profiles' I and g d/dv with this d: paper (d_m in I, the layer's in g d/dv), flow (d_m) or layer (default: as averaged)");
  ngf::apps::add_quiet(app, quiet, "no report or progress on stderr");
  int status = 0;
  const int rc = ngf::apps::run_tool(app, "ngf-compare", argc, argv, [&](const ngf::core::Provenance& prov) {
    o.a_profile = !no_a_profile;
    const auto s = ngf::tools::run_compare(o, prov, ngf::apps::progress_printer("ngf-compare", quiet));
    ngf::apps::progress_done(quiet);
    if (!quiet) std::fputs(s.report.c_str(), stderr);
    if (!s.pass) {
      std::fprintf(stderr, "ngf-compare: agreement not met: %s\n", s.failure.c_str());
      status = 3;
    }
  });
  return rc ? rc : status;
}

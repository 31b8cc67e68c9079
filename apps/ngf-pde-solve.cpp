// ngf-pde-solve: the steady nonlocal granular fluidity PDE across a flow's profile.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app_common.hpp"
#include "tools/pde_command.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::PdeOptions o;
  bool quiet = false;
  app.description(
      "Solve the steady NGF equation 0 = A^2 d^2 g'' - delta_mu (mu_s - mu)/(mu_2 - mu) g - b sqrt(rho_s d^2/P) mu g^2 "
      "with mu(z), P(z), d(z) from an ngf-average profile (Newton on ln g, or time stepping), and the velocity it "
      "predicts.");
  app.add_option("profile", o.profile, "ngf-average profile (- for stdin)")->required();
  app.add_option("-o,--output", o.output, "solution TSV (- for stdout)")->capture_default_str();
  app.add_option("--params", o.parameters, "ngf-fit parameter file (mu_s, mu_2, b)");
  app.add_option("--A", o.A, "nonlocal amplitude A")->capture_default_str();
  app.add_option("--mu-s", o.mu_s, "mu_s (overrides --params)");
  app.add_option("--mu-2", o.mu_2, "mu_2 (overrides --params)");
  app.add_option("--b", o.b, "b (overrides --params)");
  app.add_option("--I0", o.I0, "I0, sets b = (mu_2 - mu_s)/I0");
  app.add_option("--refine", o.refine, "nodes per layer interval (mu, P, d interpolated)")->capture_default_str();
  app.add_option("--method", o.method, "newton (globalised, on ln g) or transient (time stepping)")->capture_default_str();
  app.add_option("--bottom", o.bottom, "bottom end: dirichlet (the DEM g there) or neumann (g' = 0)")->capture_default_str();
  app.add_option("--top", o.top, "top end: dirichlet or neumann")->capture_default_str();
  app.add_option("--z-range", o.z_range, "interval Z0:Z1 in d above the bottom wall (default: the unflagged span)");
  app.add_option("--exclude-flags", o.exclude_flags, "layer flags outside the default interval (bit mask)")
      ->capture_default_str();
  app.add_flag("--flat-start", o.flat_start, "start from a constant g instead of the local solution");
  app.add_option("--tolerance", o.tolerance, "max scaled residual")->capture_default_str();
  ngf::apps::add_grain_size(app, o.grain_size, "re-express the profiles' I and g d/dv with this d: flow (d_m) or layer (default: as averaged)");
  app.add_flag("-q,--quiet", quiet, "no convergence line on stderr");
  return ngf::apps::run_tool(app, "ngf-pde-solve", argc, argv, [&](const ngf::core::Provenance& prov) {
    const auto s = ngf::tools::run_pde(o, prov);
    if (!quiet) std::fputs(("ngf-pde-solve: " + s.report).c_str(), stderr);
  });
}

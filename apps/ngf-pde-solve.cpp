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
  ngf::apps::add_output(app, o.output, "solution TSV");
  ngf::apps::add_params(app, o.parameters, "mu_s, mu_2, b");
  using ngf::apps::Sign;
  ngf::apps::add_number(app, "--A", o.A, "nonlocal amplitude A (0: the local solution)", Sign::nonnegative);
  ngf::apps::add_number(app, "--mu-s", o.mu_s, "mu_s (overrides --params)", Sign::positive);
  ngf::apps::add_number(app, "--mu-2", o.mu_2, "mu_2 (overrides --params)", Sign::positive);
  auto b = ngf::apps::add_number(app, "--b", o.b, "b (overrides --params)", Sign::positive);
  ngf::apps::add_number(app, "--I0", o.I0, "I0, sets b = (mu_2 - mu_s)/I0", Sign::positive)->excludes(b);
  ngf::apps::add_number(app, "--refine", o.refine, "nodes per layer interval (mu, P, d interpolated)", Sign::positive);
  using ngf::pde::Boundary;
  using ngf::pde::Method;
  ngf::apps::add_choice(app, "--method", o.method, {{"newton", Method::newton}, {"transient", Method::transient}},
                        "newton (globalised, on ln g) or transient (time stepping)");
  const std::vector<std::pair<std::string, Boundary::Kind>> ends{{"dirichlet", Boundary::dirichlet},
                                                                 {"neumann", Boundary::neumann}};
  auto bottom_ends = ends;
  bottom_ends.emplace_back("zero", Boundary::vanishing);
  ngf::apps::add_choice(app, "--bottom", o.bottom, bottom_ends,
                        "bottom end: dirichlet (the DEM g there), neumann (g' = 0) or zero (g = 0 at the base's surface, "
                        "z = 0: Kamrin & Henann's rough base on an incline)");
  auto top_ends = ends;
  top_ends.emplace_back("zero", Boundary::vanishing);
  ngf::apps::add_choice(app, "--top", o.top, top_ends,
                        "top end: dirichlet, neumann (g' = 0: Kamrin & Henann's free surface, as we read it) or zero (g = 0 at "
                        "the profile's free surface, a node added there)");
  auto z_range = [](const std::string& t, std::string&) -> std::optional<std::pair<std::optional<double>, std::optional<double>>> {
    const auto c = t.find(':');
    if (c == std::string::npos) return std::nullopt;
    std::pair<std::optional<double>, std::optional<double>> r;
    for (auto [part, end] : {std::pair{t.substr(0, c), &r.first}, std::pair{t.substr(c + 1), &r.second}}) {
      if (part.empty()) continue;
      const auto x = ngf::core::to_number(part);
      if (!x) return std::nullopt;
      *end = *x;
    }
    return r;
  };
  ngf::apps::add_parsed(
      app, "--z-range", "Z0:Z1", "expected Z0:Z1 in d", z_range,
      [&o](const std::pair<std::optional<double>, std::optional<double>>& r) { o.z_range = r; },
      "interval Z0:Z1 in d above the bottom wall, either end may be left out (default: the unflagged span)");
  ngf::apps::add_number(app, "--exclude-flags", o.exclude_flags, "layer flags outside the default interval (bit mask)",
                        Sign::nonnegative);
  app.add_flag("--flat-start", o.flat_start, "start from a constant g instead of the local solution");
  ngf::apps::add_number(app, "--tolerance", o.tolerance, "max scaled residual", Sign::positive);
  ngf::apps::add_grain_size(app, o.grain_size, "re-express the profiles' I and g d/dv with this d: paper (d_m in I, the layer's in g d/dv), flow (d_m) or layer (default: as averaged)");
  ngf::apps::add_quiet(app, quiet, "no convergence line on stderr");
  return ngf::apps::run_tool(app, "ngf-pde-solve", argc, argv, [&](const ngf::core::Provenance& prov) {
    const auto s = ngf::tools::run_pde(o, prov);
    if (quiet) return;
    // each line of the report as the tool's own ("ngf-pde-solve: ...")
    for (std::size_t a = 0, b; a < s.report.size(); a = b + 1) {
      b = s.report.find('\n', a);
      if (b == std::string::npos) b = s.report.size();
      std::fprintf(stderr, "ngf-pde-solve: %s\n", s.report.substr(a, b - a).c_str());
    }
  });
}

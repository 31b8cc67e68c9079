// ngf-fit: steady profiles -> mu(I) and F(Phi) with errors, and the supplement's collapse comparison.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app_common.hpp"
#include "tools/fit_command.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::FitOptions o;
  bool quiet = false, no_mu = false, no_f = false;
  app.description(
      "Fit the mu(I) law to the planar-shear profiles and the hyperbola F(Phi) = g d/dv to every flow (GSL "
      "trust region, analytic Jacobian), with errors, and compare the supplement's alternative collapses.");
  app.add_option("profiles", o.profiles, "ngf-average profiles (one per flow)")->required();
  ngf::apps::add_output(app, o.output, "parameter file (TSV)");
  app.add_option("--report", o.report, "also write the Markdown report to this file");
  app.add_option("--collapse-data", o.collapse_data, "write every point with the collapse variables (TSV)");
  using ngf::tools::Branch;
  using ngf::tools::MuPoints;
  ngf::apps::add_choice(app, "--mu-points", o.mu_points, {{"flow", MuPoints::flow}, {"layers", MuPoints::layers}},
                        "flow: one bulk point per flow; layers: every unflagged layer");
  ngf::apps::add_word_list(app, "--mu-families", o.mu_families, {"planar", "gravity", "chute"},
                           "families used for mu(I), comma-separated")
      ->default_str("planar");
  ngf::apps::add_numbers<3>(app, "--mu-start", o.mu_start, "start mu_s,delta_mu,I0 (default: the paper's)");
  ngf::apps::add_numbers<4>(app, "--f-start", o.f_start, "start F0,phi_star,w,c (default: the paper's)");
  ngf::apps::add_choice(app, "--branch", o.branch,
                        {{"auto", Branch::automatic}, {"minus", Branch::minus}, {"plus", Branch::plus}},
                        "hyperbola branch: auto (the data choose), minus, plus");
  ngf::apps::add_number(app, "--mu-max-I", o.mu_max_I, "leave mu(I) points with a larger I out (the paper's range); 0: keep all",
                        ngf::apps::Sign::nonnegative);
  ngf::apps::add_number(app, "--mu-small-I", o.mu_small_I_max,
                        "b measured without the form: the slope of the line through the mu(I) points with I at most this",
                        ngf::apps::Sign::positive);
  app.add_flag("--include-failed-equilibrium", o.include_failed_equilibrium,
               "also fit the flows whose profile failed its equilibrium check (left out by default)");
  app.add_flag("--strict", o.strict,
               "refuse a mu(I) whose form the data do not determine (default: fit its linear limit mu_s + b I and say so)");
  app.add_flag("--no-mu", no_mu, "skip the mu(I) fit");
  app.add_flag("--no-f", no_f, "skip the F(Phi) fit");
  ngf::apps::add_grain_size(app, o.grain_size, "re-express the profiles' I and g d/dv with this d: paper (d_m in I, the layer's in g d/dv), flow (d_m) or layer (default: as averaged)");
  ngf::apps::add_quiet(app, quiet, "no report on stderr");
  return ngf::apps::run_tool(app, "ngf-fit", argc, argv, [&](const ngf::core::Provenance& prov) {
    o.fit_mu = !no_mu;
    o.fit_f = !no_f;
    const auto s = ngf::tools::run_fit(o, prov);
    if (!quiet) std::fputs(s.report.c_str(), stderr);
  });
}

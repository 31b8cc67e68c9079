// ngf-hstop: NGF's stopping height h_stop(theta) on a rough incline, from a fitted mu(I) and A.
#include <CLI/CLI.hpp>

#include "app_common.hpp"
#include "tools/hstop_command.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::HstopOptions o;
  app.description(
      "The stopping height h_stop(theta) of a layer on a rough incline that NGF's linearised dynamical form "
      "predicts from ngf-fit's mu(I) and an amplitude A, nothing refitted: h_stop/d for g' = 0 and for g = 0 at "
      "the free surface (g = 0 at the base), each with its standard error from mu(I)'s covariance and --A-se, "
      "and the local rheology's angle atan(mu_s), below which every layer stops. With --measured, the DEM's stopping brackets against both: theta residuals, their RMS and a verdict, a report and a figure.");
  ngf::apps::add_params(app, o.parameters, "ngf-fit's parameter file (mu_s, delta_mu, I0 and their covariance)")->required();
  auto theta = ngf::apps::add_number_list(app, "--theta", o.theta_deg,
                                          "angles in degrees, a,b,... (between atan(mu_s) and atan(mu_2)); with --measured: "
                                          "the brackets' angles");
  auto amp = ngf::apps::add_number_list(app, "-A,--amplitude", o.A, "nonlocal amplitudes A, a,b,... (a row per angle and A)");
  auto headline = app.add_option("--headline", o.headline,
                                 "ngf-compare's headline file: A and its standard error from it (A_<--A-family>)")
                      ->excludes(amp);
  app.add_option("--A-family", o.A_family, "which headline A: planar, gravity, chute or all")
      ->check(CLI::IsMember({"planar", "gravity", "chute", "all"}))
      ->needs(headline);
  auto systematics = app.add_option("--systematics", o.systematics,
                                    "ngf-systematics' table: A's systematic error, the spread of the headline's A over the "
                                    "analysis variants, carried through h_stop and the verdict")
                         ->needs(headline);
  auto measured = app.add_option("--measured", o.measured,
                                 "stopping-height brackets (studies/incline/hstop.sh): compare them with the prediction "
                                 "(theta residuals, a verdict) instead of predicting at --theta")
                      ->excludes(theta);
  app.add_option("--steady", o.steady,
                 "with --measured: ngf-average profiles of steady inclines: solved with g = 0 at the base, g' = 0 at the "
                 "top and this A, their g(z) and v(z) against NGF and the local rheology")
      ->needs(measured);
  app.add_option("--variant", o.variants,
                 "with --measured: brackets at measured angles under another protocol (a stricter criterion, a larger "
                 "cell; hstop.sh's '# stopped:' line says which): each one's shift from the baseline bracket at its "
                 "angle, and the verdict with each protocol's brackets in place of the baseline's")
      ->needs(measured);
  systematics->needs(measured);
  app.add_option("--report", o.report, "with --measured: the comparison as Markdown")->needs(measured);
  app.add_option("--figures", o.figures, "with --measured: a directory for hstop.png (theta against H/d) and its data")
      ->needs(measured);
  ngf::apps::add_number(app, "--A-se", o.A_se, "A's standard error, for the propagated error (default 0)",
                        ngf::apps::Sign::nonnegative);
  ngf::apps::add_output(app, o.output, "prediction TSV");
  return ngf::apps::run_tool(app, "ngf-hstop", argc, argv, [&](const ngf::core::Provenance& prov) {
    if (o.A.empty() && o.headline.empty()) throw ngf::core::UsageError("give -A or --headline (where A comes from)");
    if (o.theta_deg.empty() && o.measured.empty()) throw ngf::core::UsageError("give --theta or --measured");
    ngf::tools::run_hstop(o, prov);
  });
}

// ngf-annulus: annular shear's profiles of cylindrical shells against NGF and the local rheology (issue 45).
#include <CLI/CLI.hpp>

#include "app_common.hpp"
#include "tools/annulus_command.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::AnnulusOptions o;
  app.description(
      "Annular (cylindrical Couette) shear: each ngf-average profile of cylindrical shells against NGF solved in r and the "
      "local mu(I) rheology, with ngf-fit's mu(I) and F(Phi) and an amplitude A from the planar calibration, nothing "
      "refitted: the three fluidities, omega(r), the yield radius, the creeping tail's decay length (DEM and NGF) and the "
      "verdict (does the PDE beat the local solution and a straight line by the factor 2?).");
  app.add_option("profiles", o.profiles, "ngf-average profiles of cylindrical shells (one per flow)")->required();
  ngf::apps::add_params(app, o.parameters, "ngf-fit's parameter file (mu(I) and F(Phi))")->required();
  auto amp = ngf::apps::add_number(app, "-A,--amplitude", o.A, "the nonlocal amplitude", ngf::apps::Sign::nonnegative);
  auto headline = app.add_option("--headline", o.headline, "ngf-compare's headline file: A from it (A_<--A-family>)")->excludes(amp);
  app.add_option("--A-family", o.A_family, "which headline A: planar, gravity, chute or all")
      ->check(CLI::IsMember({"planar", "gravity", "chute", "all"}))
      ->needs(headline);
  ngf::apps::add_output(app, o.output, "summary TSV (a row per flow)");
  app.add_option("--shells", o.shells, "every shell's values (TSV)");
  app.add_option("--wall-torques", o.wall_torques,
                 "per profile, in their order: its run's torque files (in.annulus's parts/torque.part-*.txt, a quoted pattern): "
                 "LAMMPS's torque on each cylinder against the stress's")
      ->allow_extra_args(false);  // one pattern per occurrence
  app.add_option("--report", o.report, "the comparison as Markdown");
  app.add_option("--figures", o.figures, "a directory for annulus_omega.png (omega and g against r/d) and its data");
  return ngf::apps::run_tool(app, "ngf-annulus", argc, argv, [&](const ngf::core::Provenance& prov) {
    if (o.A < 0 && o.headline.empty()) throw ngf::core::UsageError("give -A or --headline (where A comes from)");
    ngf::tools::run_annulus(o, prov);
  });
}

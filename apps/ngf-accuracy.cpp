// ngf-accuracy: the accuracy figures of one profile against a reference run and the fitted laws.
#include <CLI/CLI.hpp>

#include "app_common.hpp"
#include "tools/accuracy.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::AccuracyOptions o;
  app.description(
      "Accuracy of a profile (or an ngf-pde-solve output): per field the layers' relative standard errors and, "
      "against a reference run of the same flow, the bias, RMS and max difference and the RMS in standard errors; "
      "with --params the mean log residual of mu against mu(I) and of g d/dv against F(Phi), and its shift from "
      "the reference's.");
  app.add_option("table", o.table, "profile or pde TSV to assess (- for stdin)")->required();
  app.add_option("-r,--reference", o.reference, "reference TSV (the best-resolved run of the series)");
  ngf::apps::add_params(app, o.parameters, "adds the mu_law and F_law rows");
  ngf::apps::add_word_list(app, "--fields", o.fields, {}, "columns to assess, a,b,... (default: the study's fields present)");
  ngf::apps::add_output(app, o.output, "accuracy TSV");
  return ngf::apps::run_tool(app, "ngf-accuracy", argc, argv,
                             [&](const ngf::core::Provenance& prov) { ngf::tools::run_accuracy(o, prov); });
}

// ngf-systematics: headline files of a baseline analysis and its variants -> each quoted number with its
// statistical error and the spread the variants give; or a series of them against a number (CPU hours).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app_common.hpp"
#include "tools/systematics.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::SystematicsOptions o;
  bool quiet = false;
  app.description(
      "Compare the headline numbers (ngf-compare --headline) of a baseline analysis with those of its variants: "
      "per number the baseline's value and statistical error beside the spread over the variants (RMS of their "
      "shifts, and the largest). With --series the labels are numbers (e.g. CPU hours) and each number is tabled "
      "against them.");
  app.add_option("headlines", o.inputs, "headline files, the baseline first (labels: ngf-compare --label)")->required();
  ngf::apps::add_output(app, o.output, "table (TSV)");
  app.add_option("--report", o.report, "also write the Markdown report to this file");
  app.add_flag("--series", o.series, "the inputs are a series: their labels are numbers (x), no baseline");
  ngf::apps::add_quiet(app, quiet, "no report on stderr");
  return ngf::apps::run_tool(app, "ngf-systematics", argc, argv, [&](const ngf::core::Provenance& prov) {
    const std::string rep = ngf::tools::run_systematics(o, prov);
    if (!quiet && !rep.empty()) std::fputs(rep.c_str(), stderr);
  });
}

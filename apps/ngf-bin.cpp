// ngf-bin: LAMMPS dumps -> per-frame layer data (HDF5, or a TSV stream with -o -).
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <array>
#include <thread>

#include "app_common.hpp"
#include "tools/bin_command.hpp"

int main(int argc, char** argv) {
  // zlib frees its 256 KiB state after every HDF5 chunk; glibc would hand it back to the kernel each
  // time (madvise), and on a multi-threaded run every such call interrupts the other cores (TLB
  // shootdown): 0.08 s of system time against 0.03 s on the bench dump. Keep freed memory instead.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app;
  ngf::tools::BinOptions o;
  bool quiet = false;
  o.threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  app.description(
      "Bin LAMMPS dump frames into horizontal layers (Zhang & Kamrin supplement): packing fraction, mean "
      "diameter, mean velocity, granular temperature and stress per layer and frame.");
  app.add_option("dumps", o.inputs, "dump files (text, .gz, .zst, binary .bin), a LAMMPS '*' pattern, or - for stdin")
      ->required();
  ngf::apps::add_output(app, o.output, "output: FILE.h5 (HDF5), or FILE (TSV)");
  app.add_option("--meta", o.meta, "flow metadata file written by the lammps-inputs decks");
  using ngf::apps::Sign;
  ngf::apps::add_integer_list(app, "--wall-types", o.wall_types,
                              "atom types of wall grains, e.g. 2,3; each type is the bottom or the top wall by where its "
                              "grains lie against the flowing grains' centre of mass in the first frame (a type on both "
                              "sides is an error)");
  ngf::apps::add_integer_list(app, "--bottom-wall-types", o.bottom_wall_types, "atom types of the bottom wall's grains, e.g. 2,4");
  ngf::apps::add_integer_list(app, "--top-wall-types", o.top_wall_types, "atom types of the top wall's grains");
  // Z_LO,Z_HI as one argument (a CLI11 vector option would take the next argument, a dump, as well)
  ngf::apps::add_parsed(
      app, "--walls", "Z_LO,Z_HI", "expected two heights Z_LO,Z_HI in m",
      [](const std::string& text, std::string&) { return ngf::apps::numbers_of<2>(text); },
      [&o](const std::array<double, 2>& z) { o.flat_walls = {z[0], z[1]}; },
      "flat walls (fix wall/gran planes, no wall grains) at fixed heights Z_LO,Z_HI, m; a wall that moves "
      "(its height in another file) is not supported: use wall grains")
      ->excludes(app.get_option("--wall-types"), app.get_option("--bottom-wall-types"),
                 app.get_option("--top-wall-types"));
  ngf::apps::add_integer_list(app, "--flow-types", o.flow_types, "atom types of flowing grains (default: all non-wall types)");
  using ngf::binning::Origin;
  using ngf::binning::Weighting;
  ngf::apps::add_choice(app, "--weight", o.weighting,
                        {{"cross-section", Weighting::cross_section}, {"slab", Weighting::slab}},
                        "cross-section (the paper) or slab (exact volume in the slab)");
  ngf::apps::add_choice(app, "--origin", o.origin, {{"wall", Origin::bottom_wall}, {"box", Origin::box_bottom}},
                        "grid origin: wall (bottom wall surface) or box");
  ngf::apps::add_number(app, "--layer-width", o.layer_width_d, "layer width in mean diameters d", Sign::positive);
  ngf::apps::add_choice(app, "--axis", o.normal_axis, {{"x", 0}, {"y", 1}, {"z", 2}},
                        "the dump's axis the layers are normal to (the gradient direction): x, y or z; it becomes z of the "
                        "layer data, by swapping it with z (velocities, stresses, box and the metadata's gravity follow)");
  ngf::apps::add_number(app, "--layers", o.n_layers, "number of layers (default: up to the box top)", Sign::positive);
  ngf::apps::add_number(app, "--rho-s", o.rho_s, "solid density, kg/m^3 (default: --meta, else 2500)", Sign::positive);
  ngf::apps::add_number(app, "--d", o.d, "mean diameter d, m (default: --meta, else mean of the first frame)", Sign::positive);
  ngf::apps::add_number(app, "--dt", o.dt, "time step, s, when dumps lack ITEM: TIME (default: --meta)", Sign::positive);
  app.add_option("--stress-columns", o.stress_prefix,
                 "per-atom stress columns PREFIX[1..6] (default: first c_*[1] set)");
  app.add_flag("--no-stress", o.no_stress, "dumps have no per-atom stress; skip the stress");
  ngf::apps::add_word_list(app, "--binary-columns", o.binary_columns, {},
                           "column names for old binary dumps without a column header, a,b,...");
  ngf::apps::add_number(app, "-j,--threads", o.threads, "worker threads", Sign::positive);
  ngf::apps::add_quiet(app, quiet, "no progress on stderr");
  return ngf::apps::run_tool(app, "ngf-bin", argc, argv, [&](const ngf::core::Provenance& prov) {
    auto progress = ngf::apps::progress_printer("ngf-bin", quiet);
    auto sum = ngf::tools::run_bin(o, prov, progress);
    ngf::apps::progress_done(quiet);
    if (!quiet && ::isatty(2))
      std::fprintf(stderr, "ngf-bin: %lld frames, %d layers%s\n", static_cast<long long>(sum.frames), sum.n_layers,
                   sum.skipped ? " (repeated frames at file starts skipped)" : "");
  });
}

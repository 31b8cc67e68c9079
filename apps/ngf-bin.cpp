// ngf-bin: LAMMPS dumps -> per-frame layer data (HDF5, or a TSV stream with -o -).
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <sstream>
#include <map>
#include <thread>

#include "app_common.hpp"
#include "tools/bin_command.hpp"
#include "io/header.hpp"

int main(int argc, char** argv) {
  // zlib frees its 256 KiB state after every HDF5 chunk; glibc would hand it back to the kernel each
  // time (madvise), and on a multi-threaded run every such call interrupts the other cores (TLB
  // shootdown): 0.08 s of system time against 0.03 s on the bench dump. Keep freed memory instead.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app;
  ngf::tools::BinOptions o;
  std::string wall_types, bottom_wall_types, top_wall_types, flat_walls, flow_types, binary_columns;
  bool quiet = false;
  o.threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  app.description(
      "Bin LAMMPS dump frames into horizontal layers (Zhang & Kamrin supplement): packing fraction, mean "
      "diameter, mean velocity, granular temperature and stress per layer and frame.");
  app.add_option("dumps", o.inputs, "dump files (text, .gz, .zst, binary .bin), a LAMMPS '*' pattern, or - for stdin")
      ->required();
  ngf::apps::add_output(app, o.output, "output: FILE.h5 (HDF5), or FILE (TSV)");
  app.add_option("--meta", o.meta, "flow metadata file written by the lammps-inputs decks");
  app.add_option("--wall-types", wall_types,
                 "atom types of wall grains, e.g. 2,3; each type is the bottom or the top wall by where its grains lie "
                 "against the flowing grains' centre of mass in the first frame (a type on both sides is an error)")
      ->check(ngf::apps::integer_list());
  app.add_option("--bottom-wall-types", bottom_wall_types, "atom types of the bottom wall's grains, e.g. 2,4")
      ->check(ngf::apps::integer_list());
  app.add_option("--top-wall-types", top_wall_types, "atom types of the top wall's grains")
      ->check(ngf::apps::integer_list());
  // Z_LO,Z_HI as one argument (a CLI11 vector option would take the next argument, a dump, as well)
  auto two_heights = [](const std::string& text, std::vector<double>& z) {
    z.clear();
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      double v;
      if (!CLI::detail::lexical_cast(item, v)) return std::string("'" + item + "' is not a number");
      z.push_back(v);
    }
    return z.size() == 2 ? std::string() : std::string("expected two heights Z_LO,Z_HI");
  };
  app.add_option("--walls", flat_walls,
                 "flat walls (fix wall/gran planes, no wall grains) at fixed heights Z_LO,Z_HI, m; a wall that moves "
                 "(its height in another file) is not supported: use wall grains")
      ->check(CLI::Validator(
          [two_heights](std::string& t) {
            std::vector<double> z;
            return two_heights(t, z);
          },
          "Z_LO,Z_HI"))
      ->excludes(app.get_option("--wall-types"), app.get_option("--bottom-wall-types"),
                 app.get_option("--top-wall-types"));
  app.add_option("--flow-types", flow_types, "atom types of flowing grains (default: all non-wall types)")
      ->check(ngf::apps::integer_list());
  using ngf::binning::Origin;
  using ngf::binning::Weighting;
  ngf::apps::add_choice(app, "--weight", o.weighting,
                        {{"cross-section", Weighting::cross_section}, {"slab", Weighting::slab}},
                        "cross-section (the paper) or slab (exact volume in the slab)");
  ngf::apps::add_choice(app, "--origin", o.origin, {{"wall", Origin::bottom_wall}, {"box", Origin::box_bottom}},
                        "grid origin: wall (bottom wall surface) or box");
  app.add_option("--layer-width", o.layer_width_d, "layer width in mean diameters d")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--axis", o.normal_axis,
                 "the dump's axis the layers are normal to (the gradient direction): x, y or z; it becomes z of the "
                 "layer data, by swapping it with z (velocities, stresses, box and the metadata's gravity follow)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, int>{{"x", 0}, {"y", 1}, {"z", 2}}))
      ->default_str("z");
  app.add_option("--layers", o.n_layers, "number of layers (default: up to the box top)");
  app.add_option("--rho-s", o.rho_s, "solid density, kg/m^3 (default: --meta, else 2500)");
  app.add_option("--d", o.d, "mean diameter d, m (default: --meta, else mean of the first frame)");
  app.add_option("--dt", o.dt, "time step, s, when dumps lack ITEM: TIME (default: --meta)");
  app.add_option("--stress-columns", o.stress_prefix,
                 "per-atom stress columns PREFIX[1..6] (default: first c_*[1] set)");
  app.add_flag("--no-stress", o.no_stress, "dumps have no per-atom stress; skip the stress");
  app.add_option("--binary-columns", binary_columns, "column names for old binary dumps without a column header");
  app.add_option("-j,--threads", o.threads, "worker threads")->check(CLI::PositiveNumber)->capture_default_str();
  ngf::apps::add_quiet(app, quiet, "no progress on stderr");
  return ngf::apps::run_tool(app, "ngf-bin", argc, argv, [&](const ngf::core::Provenance& prov) {
    o.wall_types = ngf::io::parse_int_list(wall_types, "--wall-types");
    o.bottom_wall_types = ngf::io::parse_int_list(bottom_wall_types, "--bottom-wall-types");
    o.top_wall_types = ngf::io::parse_int_list(top_wall_types, "--top-wall-types");
    if (!flat_walls.empty()) two_heights(flat_walls, o.flat_walls);
    o.flow_types = ngf::io::parse_int_list(flow_types, "--flow-types");
    o.binary_columns = ngf::io::parse_word_list(binary_columns);
    auto progress = ngf::apps::progress_printer("ngf-bin", quiet);
    auto sum = ngf::tools::run_bin(o, prov, progress);
    ngf::apps::progress_done(quiet);
    if (!quiet && ::isatty(2))
      std::fprintf(stderr, "ngf-bin: %lld frames, %d layers%s\n", static_cast<long long>(sum.frames), sum.n_layers,
                   sum.skipped ? " (repeated frames at file starts skipped)" : "");
  });
}

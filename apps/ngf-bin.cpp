// ngf-bin: LAMMPS dumps -> per-frame layer data (HDF5, or a TSV stream with -o -).
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <array>
#include <thread>

#include "app_common.hpp"
#include "averaging/selection.hpp"
#include "core/number.hpp"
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
  ngf::apps::add_parsed(
      app, "--cylinder", "X,Y", "expected the axis' position X,Y in m",
      [](const std::string& text, std::string&) { return ngf::apps::numbers_of<2>(text); },
      [&o](const std::array<double, 2>& p) { o.cylinder_axis = p; },
      "cylindrical shells instead of layers (annular shear): about an axis along --axis through X,Y of the other two "
      "axes, m; each shell --layer-width wide from the inner cylinder's face (wall types: inner or outer by radius) to "
      "the outer's; velocities and stresses in polar components, the angular velocity, fluctuations about the local "
      "mean flow")
      ->excludes(app.get_option("--walls"))
      ->excludes(app.get_option("--origin"));
  ngf::apps::add_number(app, "--layers", o.n_layers, "number of layers (default: up to the box top)", Sign::positive);
  ngf::apps::add_number(app, "--rho-s", o.rho_s, "solid density, kg/m^3 (default: --meta, else 2500)", Sign::positive);
  ngf::apps::add_number(app, "--d", o.d, "mean diameter d, m (default: --meta, else mean of the first frame)", Sign::positive);
  ngf::apps::add_number(app, "--dt", o.dt, "time step, s, when dumps lack ITEM: TIME (default: --meta)", Sign::positive);
  app.add_option("--stress-columns", o.stress_prefix,
                 "per-atom stress columns PREFIX[1..6] (default: first c_*[1] set)");
  app.add_flag("--no-stress", o.no_stress, "dumps have no per-atom stress; skip the stress");
  ngf::apps::add_word_list(app, "--binary-columns", o.binary_columns, {},
                           "column names for old binary dumps without a column header, a,b,...");
  // frame selection, as in ngf-average (but a stream's frames are not counted in advance: no negative index)
  using Range = ngf::tools::BinOptions;
  auto frames = ngf::apps::add_parsed(
      app, "--frames", "A:B[:S]", "expected FIRST:LAST[:STRIDE], integers >= 0, STRIDE >= 1 (e.g. 100: or :50 or ::5)",
      [](const std::string& t, std::string&) -> std::optional<Range::IndexRange> {
        const auto f = ngf::averaging::parse_frame_spec(t);
        if (!f || (f->first && *f->first < 0) || (f->last && *f->last < 0)) return std::nullopt;
        return Range::IndexRange{f->first.value_or(0), f->last ? std::optional<std::int64_t>(*f->last) : std::nullopt,
                                 static_cast<std::int64_t>(f->stride)};
      },
      [&o](const Range::IndexRange& r) { o.frames = r; },
      "frames FIRST:LAST[:STRIDE] of the input (0-based, LAST exclusive, every STRIDE-th)");
  ngf::apps::add_parsed(
      app, "--timesteps", "T0:T1", "expected T0:T1, integer timesteps (e.g. 10000:)",
      [](const std::string& t, std::string&) -> std::optional<Range::TimestepRange> {
        const auto colon = t.find(':');
        if (colon == std::string::npos) return std::nullopt;
        Range::TimestepRange r;
        for (int side = 0; side < 2; ++side) {
          const std::string part = side ? t.substr(colon + 1) : t.substr(0, colon);
          if (part.empty()) continue;
          const auto v = ngf::core::to_integer<std::int64_t>(part);
          if (!v) return std::nullopt;
          (side ? r.last : r.first) = *v;
        }
        return r;
      },
      [&o](const Range::TimestepRange& r) { o.timesteps = r; }, "frames with T0 <= timestep <= T1");
  ngf::apps::add_parsed(
      app, "--time-window", "T0:T1", "expected T0:T1 in seconds (e.g. 0.5:)",
      [](const std::string& t, std::string&) { return ngf::averaging::parse_time_window(t); },
      [&o](const ngf::averaging::TimeWindow& w) { o.time_window = Range::TimeRange{w.t0, w.t1}; },
      "frames with T0 <= time <= T1 (s; without ITEM: TIME, timestep * dt)")
      ->excludes(frames);
  ngf::apps::add_choice(app, "--units", o.units, {{"si", ngf::core::Units::si}, {"lj", ngf::core::Units::lj}},
                        "the dump's unit system: si, or LAMMPS's lj (lengths in sigma, times in tau; every output "
                        "labelled so, rho_s from the grains' mass unless --rho-s); default: the dump's ITEM: UNITS, else si");
  ngf::apps::add_choice(app, "--dimension", o.dimension, {{"2", 2}, {"3", 3}},
                        "2 (disks in a plane: LAMMPS dimension 2) or 3; default: the metadata's, else from the data (no "
                        "grain moving along an axis in a box thinner than two grains there is 2-D). In 2-D: area "
                        "fractions, stresses in N/m, rho_s per area (from the grains' masses unless --rho-s)");
  std::vector<std::string> trust;
  ngf::apps::add_word_list(app, "--trust", trust, {"rho-s", "d", "dt"},
                           "keep these given values (--rho-s, --d, --dt or --meta's) where the dump's own masses, diameters or "
                           "ITEM: TIME contradict them (refused otherwise; recorded in the output either way)");
  ngf::apps::add_number(app, "-j,--threads", o.threads, "worker threads", Sign::positive);
  ngf::apps::add_quiet(app, quiet, "no progress on stderr");
  return ngf::apps::run_tool(app, "ngf-bin", argc, argv, [&](const ngf::core::Provenance& prov) {
    for (const auto& t : trust) (t == "rho-s" ? o.trust_rho_s : t == "d" ? o.trust_d : o.trust_dt) = true;
    // the selection as asked, for the output's header (the command line has it too, in the provenance)
    for (const char* name : {"--frames", "--timesteps", "--time-window"})
      if (app.count(name))
        o.selection_text += (o.selection_text.empty() ? "" : ", ") + std::string(name + 2) + " " + app[name]->as<std::string>();
    auto progress = ngf::apps::progress_printer("ngf-bin", quiet);
    auto sum = ngf::tools::run_bin(o, prov, progress);
    ngf::apps::progress_done(quiet);
    if (!quiet && sum.without_grains > 0)
      std::fprintf(stderr, "ngf-bin: %lld frames without grains skipped (before the first grains; recorded in the output)\n",
                   static_cast<long long>(sum.without_grains));
    if (!quiet && sum.not_selected > 0)
      std::fprintf(stderr, "ngf-bin: %lld frames selected, %lld left out by the selection\n",
                   static_cast<long long>(sum.frames), static_cast<long long>(sum.not_selected));
    if (!quiet && ::isatty(2))
      std::fprintf(stderr, "ngf-bin: %lld frames, %d layers%s\n", static_cast<long long>(sum.frames), sum.n_layers,
                   sum.skipped ? " (repeated frames at file starts skipped)" : "");
  });
}

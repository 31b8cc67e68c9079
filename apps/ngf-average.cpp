// ngf-average: per-frame layer data (ngf-bin) -> steady profile with error bars and equilibrium checks.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app_common.hpp"
#include "tools/average_command.hpp"

int main(int argc, char** argv) {
  CLI::App app;
  ngf::tools::AverageOptions o;
  bool quiet = false;
  auto& ps = o.profile;
  app.description(
      "Average ngf-bin's per-frame layer data over time into one steady profile (Zhang & Kamrin): Phi, d, v, "
      "dv, stress, P, tau, mu, shear rate, I, g = shear rate/mu and g d/dv, with block-averaged standard errors, "
      "layer flags, and the equilibrium checks of the supplement.");
  app.add_option("inputs", o.inputs, "ngf-bin outputs (.h5 or TSV, - for stdin); several parts of one run are merged")
      ->required();
  ngf::apps::add_output(app, o.output, "profile TSV");
  using ngf::averaging::FrameSpec;
  using ngf::averaging::TimeWindow;
  auto frames = ngf::apps::add_parsed(
      app, "--frames", "A:B[:S]", "expected FIRST:LAST[:STRIDE], integers, STRIDE >= 1 (e.g. 100: or :-10 or ::5)",
      [](const std::string& t, std::string&) { return ngf::averaging::parse_frame_spec(t); },
      [&o](const FrameSpec& f) { o.frames = f; },
      "frames FIRST:LAST[:STRIDE] (0-based, LAST exclusive; negative from the end; every STRIDE-th)");
  ngf::apps::add_parsed(
      app, "--time-window", "T0:T1", "expected T0:T1 in seconds (e.g. 0.5:)",
      [](const std::string& t, std::string&) { return ngf::averaging::parse_time_window(t); },
      [&o](const TimeWindow& w) { o.time_window = w; }, "frames with T0 <= time <= T1 (s), e.g. 0.5:")
      ->excludes(frames);
  using ngf::tools::Steady;
  ngf::apps::add_choice(app, "--steady", o.steady, {{"all", Steady::all}, {"auto", Steady::automatic}},
                        "all: every selected frame; auto: drop the start transient (MSER-5)");
  using ngf::averaging::MeanVelocity;
  ngf::apps::add_choice(app, "--mean-velocity", ps.mean_velocity,
                        {{"interpolated", MeanVelocity::interpolated}, {"time-average", MeanVelocity::time_average},
                         {"layer", MeanVelocity::layer}},
                        "mean velocity subtracted for dv: interpolated (the paper), time-average, layer");
  using ngf::apps::Sign;
  ngf::apps::add_number(app, "--phi-band", ps.phi_band_d, "smooth Phi over +- this many d", Sign::nonnegative);
  ngf::apps::add_number(app, "--gradient-half-width", ps.gradient_half_width_d,
                        "shear rate from central differences over +- this many d", Sign::positive);
  ngf::apps::add_number(app, "--wall-exclusion", ps.wall_exclusion_d, "flag layers within this many d of a wall",
                        Sign::nonnegative);
  ngf::apps::add_number(app, "--min-strain", ps.min_strain, "flag layers with less accumulated strain over the window",
                        Sign::nonnegative);
  ngf::apps::add_number(app, "--min-grains", ps.min_grains, "flag layers touched by fewer grains on average",
                        Sign::nonnegative);
  ngf::apps::add_number(app, "--block-frames", ps.block_frames, "frames per block for the errors (default: from the data)",
                        Sign::positive);
  ngf::apps::add_number(app, "--d", ps.d, "mean diameter, m (default: the input's d_m)", Sign::positive);
  ngf::apps::add_number(app, "--rho-s", ps.rho_s, "solid density, kg/m^3 (default: the input's rho_s_kg_per_m3)",
                        Sign::positive);
  ngf::apps::add_numbers<3>(app, "--gravity", o.gravity,
                            "body force gx,gy,gz in m/s^2, in the dump's frame (default: the input's gravity_m_per_s2)");
  ngf::apps::add_number(app, "--wall-pressure", o.wall_pressure, "top-wall pressure, Pa (default: the input's P_wall_Pa)",
                        Sign::nonnegative);
  app.add_flag("--check-equilibrium", o.check_equilibrium,
               "print the equilibrium report and exit 3 if a check exceeds the tolerance");
  ngf::apps::add_number(app, "--tolerance", o.tolerance, "equilibrium tolerance, relative to the largest predicted stress",
                        Sign::positive);
  ngf::apps::add_choice(app, "--wall-surface", ps.wall_surface,
                        {{"mean", ngf::averaging::WallSurface::mean}, {"face", ngf::averaging::WallSurface::face}},
                        "heights and the wall exclusion from: mean (z+R of the wall's grains) or face (what the flowing grains touch)");
  app.add_flag("--allow-gaps", o.allow_gaps,
               "average parts of a chain with one missing between them (refused by default; the gap is recorded)");
  ngf::apps::add_grain_size(app, ps.grain_size,
                            "d in I and g d/dv: paper (the flow's mean diameter d_m in I, each layer's cross-section-"
                            "weighted mean in g d/dv, as the paper), flow (d_m in both) or layer (the layer's in both)");
  std::vector<std::string> trust;
  ngf::apps::add_word_list(app, "--trust", trust, {"d", "rho-s", "gravity", "wall-pressure"},
                           "analyse with these given values (--d, --rho-s, --gravity, --wall-pressure) where the input "
                           "carries others (refused otherwise; recorded as KEY_given in the profile)");
  ngf::apps::add_quiet(app, quiet, "no report or progress on stderr");
  int status = 0;
  const int rc = ngf::apps::run_tool(app, "ngf-average", argc, argv, [&](const ngf::core::Provenance& prov) {
    for (const auto& t : trust) (t == "d" ? o.trust_d : t == "rho-s" ? o.trust_rho_s : t == "gravity" ? o.trust_gravity : o.trust_wall_pressure) = true;
    const auto res = ngf::tools::run_average(o, prov, ngf::apps::progress_printer("ngf-average", quiet));
    ngf::apps::progress_done(quiet);
    if (o.check_equilibrium || (!quiet && ::isatty(2))) std::fputs(("ngf-average: " + res.report).c_str(), stderr);
    if (o.check_equilibrium && !res.check.pass) status = 3;
  });
  return rc ? rc : status;
}

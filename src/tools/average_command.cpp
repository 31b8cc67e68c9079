#include "tools/average_command.hpp"
#include "io/metadata_keys.hpp"
#include "io/file_identity.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "averaging/selection.hpp"
#include "core/error.hpp"
#include "core/format.hpp"
#include "core/given.hpp"
#include "core/units.hpp"
#include "dump/frame.hpp"
#include "io/layer_reader.hpp"
#include "io/header.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"

namespace ngf::tools {

using namespace ngf::averaging;  // the tool of this part of the library

namespace {
std::string num6(double x) { return core::format("%.6g", x); }
// a value given that the layer data carry agrees to this (relative): they carry it at full precision
inline constexpr double given_tolerance = 1e-3;
}  // namespace

AverageResult average_series(const io::LayerSeries& merged, const AverageSettings& opt) {
  if (merged.frames() == 0) throw core::InputError(merged.source + ": no frames");
  const io::LayerSeries* series = &merged;
  ProfileSettings ps = opt.profile;
  // a value given that the layer data carry: the same, or trusted, or refused (core::check_given)
  std::vector<std::pair<std::string, std::string>> given;  // (key, source) for the profile's header
  auto check = [&](const char* key, double value, const char* what, bool trusted, core::Remedy remedy) {
    if (!merged.attributes.find(key)) return;
    const core::CheckedValue c = core::check_given(
        value, core::Given::option, merged.attributes.number(key), trusted,
        {what, "the input's " + merged.attributes.key_as_written(key), merged.source, given_tolerance, remedy, "", "given to ngf-average"});
    given.emplace_back(key, c.source);
  };
  if (ps.d > 0) check(io::key::d_m, ps.d, "the grain diameter d", opt.trust_d, core::Remedy::drop_or_trust_given_d);
  if (ps.rho_s > 0) check(io::key::rho_s_kg_per_m3, ps.rho_s, "the solid density", opt.trust_rho_s, core::Remedy::drop_or_trust_given_rho_s);
  if (opt.wall_pressure >= 0)
    check(io::key::P_wall_Pa, opt.wall_pressure, "the top wall's pressure", opt.trust_wall_pressure, core::Remedy::drop_or_trust_given_wall_pressure);
  if (!(ps.d > 0) && merged.attributes.find(io::key::d_m)) ps.d = merged.attributes.number(io::key::d_m);
  if (!(ps.rho_s > 0) && merged.attributes.find(io::key::rho_s_kg_per_m3)) ps.rho_s = merged.attributes.number(io::key::rho_s_kg_per_m3);

  // frame selection
  FrameRange r{0, merged.frames(), "all frames"};
  if (opt.frames && opt.time_window) throw core::UsageError("a frame range and a time window exclude each other");
  if (opt.frames) r = frame_range(*opt.frames, merged.frames());
  if (opt.time_window) r = select_time_window(*opt.time_window, merged.time);
  if (r.first >= r.last)
    throw core::InputError(merged.source + ": " + r.reason + " selects no frames (" + std::to_string(merged.frames()) +
                           " frames, times " + num6(merged.time.front()) + " to " +
                           num6(merged.time.back()) + " s)");
  io::LayerSeries thinned;
  if (r.stride > 1) {  // every stride-th frame, averaged as a series of its own
    thinned = thin_frames(merged, r.first, r.last, r.stride);
    series = &thinned;
    r = {0, thinned.frames(), r.reason + " (" + std::to_string(thinned.frames()) + " frames)", 1};
  }
  const io::LayerSeries& s = *series;
  if (opt.steady == Steady::automatic) {
    FrameRange st = detect_steady(s, r.first, r.last);
    st.reason = r.reason + ", then " + st.reason;
    r = st;
  }

  AverageResult res;
  res.attributes = s.attributes;
  res.source = s.source;
  res.selection = r.reason;
  res.settings = ps;
  res.profile = compute_profile(s, r.first, r.last, ps);
  const Profile& p = res.profile;
  res.first_timestep = s.timestep[p.first_frame];
  res.last_timestep = s.timestep[p.first_frame + p.frames_used - 1];
  res.flow = s.attributes.find(io::key::flow) ? *s.attributes.find(io::key::flow) : "";

  // forcing, for the equilibrium check
  Forcing f;
  if (opt.gravity) {
    // given in the dump's frame: into the layers' (the layer data's gradient axis)
    f.gravity = *opt.gravity;
    if (const std::string* ax = s.attributes.find(io::key::gradient_axis); ax && (*ax == "x" || *ax == "y"))
      f.gravity = dump::to_layer_frame(f.gravity, *ax == "x" ? 0 : 1);
  }
  if (const std::string* g = s.attributes.find(io::key::gravity_m_per_s2)) {
    const auto carried = io::parse_vector3(*g, s.source + ": gravity_m_per_s2");
    if (opt.gravity) {  // the same vector (to 1e-3 of its length), or trusted, or refused
      double d2 = 0, n2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (f.gravity[k] - carried[k]) * (f.gravity[k] - carried[k]), n2 += carried[k] * carried[k];
      const bool same = d2 <= 1e-6 * n2;
      auto text = [](const std::array<double, 3>& v) { return num6(v[0]) + "," + num6(v[1]) + "," + num6(v[2]); };
      if (!same && !opt.trust_gravity)
        throw core::UsageError(s.source + ": the gravity given, " + text(f.gravity) + " m/s^2 (in the layers' frame), contradicts the input's " +
                                   io::key::gravity_m_per_s2 + ", " + text(carried),
                               core::Remedy::drop_or_trust_given_gravity);
      given.emplace_back(io::key::gravity_m_per_s2, "given to ngf-average (" + text(f.gravity) + (same ? "; the input's " : "; trusted over the input's ") +
                                                        text(carried) + ")");
    } else {
      f.gravity = carried;
    }
  }
  const std::string* top = s.attributes.find(io::key::top_bc);
  f.top_pressure = top && *top == "pressure";  // top_bc: not a column
  f.wall_pressure = opt.wall_pressure >= 0 ? opt.wall_pressure : (s.attributes.find(io::key::P_wall_Pa) ? s.attributes.number(io::key::P_wall_Pa) : 0);
  if (opt.wall_pressure >= 0) f.top_pressure = true;
  f.free_surface = p.free_surface;
  const bool know_forcing = opt.gravity || s.attributes.find(io::key::gravity_m_per_s2);
  if (f.top_pressure && !(f.wall_pressure > 0))
    throw core::InputError(s.source + ": a pressure-controlled flow without P_wall_Pa (the top wall's pressure is not known)");
  if (p.geometry == io::LayerGeometry::cylindrical) {  // no body force: the torque and the radial balance
    res.check = check_annulus_balance(p, opt.tolerance);
    res.stress_checked = true;
    res.report = format_report(res.check, res.flow, core::unit_label("Pa", s.attributes.unit_system()));
  } else if (know_forcing) {
    res.check = check_equilibrium(p, f, opt.tolerance);
    res.stress_checked = true;
    res.report = format_report(res.check, res.flow, core::unit_label("Pa", s.attributes.unit_system()));
  } else {
    res.report = "equilibrium check: not done (no gravity in the input's metadata)\n";
    if (opt.check_equilibrium)
      throw core::UsageError(s.source + ": the equilibrium check needs the flow's gravity (none in the input's metadata)");
  }

  // the values given in place of the input's, recorded beside them ("d_m_given = given to ngf-average (...)")
  for (const auto& [key, source] : given) res.attributes.set(key + "_given", source);
  res.steadiness = check_steadiness(s, p, ps);
  res.report += format_report(res.steadiness);

  return res;
}

io::Table profile_table(const AverageResult& res) {
  const Profile& p = res.profile;
  const ProfileSettings& ps = res.settings;
  io::Table t;
  for (const auto& kv : res.attributes)
    if (kv.first != io::key::n_layers) t.meta.set(kv.first, kv.second);
  auto meta = [&](const std::string& k, const std::string& v) { t.meta.set(k, v); };
  meta(io::profile_format_key, io::profile_format_tag);
  meta("input", res.source);
  meta("frame_selection", res.selection);
  meta("averaged_frames", std::to_string(p.frames_used));
  meta("averaged_first_frame", std::to_string(p.first_frame));
  meta("averaged_first_timestep", std::to_string(res.first_timestep));
  meta(io::key::averaged_last_timestep, std::to_string(res.last_timestep));
  meta(io::key::averaged_window_s, core::shortest(p.window_s));
  meta("block_length_frames", std::to_string(p.block_length));
  meta("blocks", std::to_string(p.blocks));
  meta("block_length_choice", p.block_length_reason);
  meta("standard_errors", "delete-one-block jackknife over the blocks (derived fields from the same blocks)");
  meta("mean_velocity_for_dv", to_string(ps.mean_velocity));
  meta("phi_band_d", core::shortest(ps.phi_band_d));
  meta(io::grain_size_key, io::to_string(ps.grain_size));
  meta("wall_surface", averaging::to_string(ps.wall_surface));
  meta("shear_rate_stencil", "central differences of v over +-" + std::to_string(p.gradient_half_layers) +
                                 " layers (width " + core::shortest(2 * p.gradient_half_layers * p.layer_width / ps.d) +
                                 " d), one-sided at the ends; rate = sqrt(vx'^2 + vy'^2)");
  meta("wall_exclusion_d", core::shortest(ps.wall_exclusion_d));
  meta("min_strain", core::shortest(ps.min_strain));
  meta("min_grains", core::shortest(ps.min_grains));
  meta("gap_m", core::shortest(p.gap_m));
  meta("gap_se_m", core::shortest(p.gap_se_m));
  if (p.free_surface) {
    meta(io::key::free_surface_m, core::shortest(p.surface_m));
    meta(io::key::free_surface_sd_m, core::shortest(p.surface_sd_m));
    meta("surface_exclusion_d", core::shortest(ps.surface_exclusion_d));
  }
  if (res.stress_checked) {
    const auto& c = res.check;
    meta("equilibrium_tolerance", core::shortest(c.tolerance));
    meta("equilibrium_pass", c.pass ? "yes" : "no");
    if (std::isfinite(c.mu_expected)) {
      meta("equilibrium_mu_expected", core::shortest(c.mu_expected));
      meta("equilibrium_mu_mean", core::shortest(c.mu_mean));
      meta("equilibrium_mu_rms_deviation", core::shortest(c.mu_rms_dev));
    }
    if (!c.problem.empty()) meta("equilibrium_problem", c.problem);
    for (const auto& k : c.components) {
      auto key = [&](const char* field) { return io::equilibrium_key(k.name, field); };
      meta(key("expectation"), k.expectation);
      meta(key("layers"), std::to_string(k.layers));
      meta(key("max_rel"), core::shortest(k.max_rel));
      meta(key("rms_rel"), core::shortest(k.rms_rel));
      meta(key("noise_rel"), core::shortest(k.noise_rel));
      meta(key("max_excess_rel"), core::shortest(k.max_excess));
      meta(key("constant_Pa"), core::shortest(k.constant));
      meta(key("constant"), k.fitted ? "fitted" : "imposed");
    }
  }
  const auto& st = res.steadiness;
  if (!st.problem.empty()) meta("steadiness_problem", st.problem);
  else {
    meta("steadiness", "the window's second half against its first (" + std::to_string(st.blocks_per_half) +
                           " blocks each), per quantity: layers shifted by > 3 sigma, of those compared (how many noise "
                           "alone gives), the mean shift (ln for rates), the largest in sigma; steadiness_creeping_*: "
                           "the layers flagged only for their strain");
    for (const auto* set : {&st.unflagged, &st.creeping})
      for (const auto& d : *set)
        meta(io::steadiness_key(d.quantity, set != &st.unflagged),
             io::steadiness_text({d.resolved, d.layers, d.expected_by_chance, d.mean_shift, d.max_sigma, d.z_over_d_at_max}));
  }
  t.comments.push_back("# flags: 1 = within the wall exclusion, 2 = strain below min_strain, 4 = fewer grains than "
                       "min_grains; columns *_se are standard errors");
  const std::size_t L = p.layer.size();
  io::ProfileColumns cols;
  const bool shells = p.geometry == io::LayerGeometry::cylindrical;
  cols.geometry = p.geometry;
  if (shells) {
    meta(io::key::geometry, io::geometry_cylindrical);
    meta(io::key::inner_wall_r_m, core::shortest(p.radius_offset_m));
    if (res.stress_checked && res.check.problem.empty())
      meta(io::key::torque_per_length_N, core::shortest(averaging::annulus_torque_per_length(res.check)));
  }
  for (std::size_t j = 0; j < L; ++j) {
    cols.layer.push_back(p.layer[j]);
    const double coordinate = shells ? p.radius(j) : p.height[j];  // shells: the radius from the axis
    cols.z.push_back(coordinate);
    cols.z_over_d.push_back(coordinate / ps.d);
    cols.flags.push_back(p.flags[j]);
  }
  cols.value = p.value;
  cols.error = p.error;
  io::set_profile_columns(t, std::move(cols));
  return t;
}

AverageResult run_average(const AverageOptions& opt, const core::Provenance& prov,
                          const core::ProgressFn& progress) {
  if (opt.inputs.empty()) throw core::UsageError("no input given");
  io::refuse_outputs_onto_inputs({opt.inputs, {opt.output}, {}});
  std::vector<io::LayerSeries> parts;
  core::Progress pr;
  std::vector<std::uint64_t> sizes;
  for (const auto& in : opt.inputs) {  // the inputs' sizes (0 for stdin) for the fraction read
    std::error_code ec;
    const auto n = in == "-" ? 0 : std::filesystem::file_size(in, ec);
    sizes.push_back(ec ? 0 : n);
    pr.bytes_total += sizes.back();
  }
  for (std::size_t k = 0; k < opt.inputs.size(); ++k) {
    parts.push_back(io::read_layer_series(opt.inputs[k]));
    pr.frames += parts.back().frames();
    pr.bytes_done += sizes[k];
    if (progress) progress(pr);
  }
  const io::LayerSeries merged = io::merge_layer_series(std::move(parts), opt.allow_gaps);
  AverageResult res = average_series(merged, opt);
  io::write_table(opt.output, profile_table(res), prov);
  return res;
}

}  // namespace ngf::tools

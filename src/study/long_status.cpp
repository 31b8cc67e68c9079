#include "study/long_status.hpp"

#include <algorithm>
#include <map>

#include "io/metadata_keys.hpp"

namespace ngf::study {

FlowStatus flow_status(const io::ProfileFile& p, std::string scale) {
  FlowStatus s;
  s.flow = p.flow();
  s.family = io::family_name(p.family());
  s.scale = std::move(scale);
  const io::Header& m = p.table.meta;
  s.kappa = m.has(io::key::kappa) ? m.text(io::key::kappa) : "";
  s.window_d_over_V0 = p.window_d_over_V0();
  const auto& flags = p.flags();
  const auto& z = p.z_over_d();
  const auto& I = p.value(io::q_inertial_number);
  const auto& phi = p.value(io::q_packing_fraction_smoothed);
  double lo = 0, hi = 0;
  for (std::size_t r = 0; r < p.rows(); ++r) {
    if (flags[r] != 0) continue;
    const bool first = s.unflagged++ == 0;
    lo = first ? z[r] : std::min(lo, z[r]);
    hi = first ? z[r] : std::max(hi, z[r]);
    s.lowest_I = first ? I[r] : std::min(*s.lowest_I, I[r]);
    s.highest_phi = first ? phi[r] : std::max(*s.highest_phi, phi[r]);
  }
  s.span_d = s.unflagged ? hi - lo + m.number(io::key::layer_width_d) : 0;
  s.equilibrium_passes = p.equilibrium() == "yes";
  s.equilibrium_zz_rms_rel = p.equilibrium_rms_rel("zz").value_or(0);
  s.equilibrium_xz_rms_rel = p.equilibrium_rms_rel("xz").value_or(0);
  s.phi_drift = p.steadiness(io::q_packing_fraction_smoothed, false);
  s.creeping_phi_drift = p.steadiness(io::q_packing_fraction_smoothed, true);
  return s;
}

namespace {
void lower(std::optional<double>& a, const std::optional<double>& b) {
  if (b && (!a || *b < *a)) a = b;
}
void higher(std::optional<double>& a, const std::optional<double>& b) {
  if (b && (!a || *b > *a)) a = b;
}
}  // namespace

std::vector<FamilyGain> family_gains(const std::vector<LongFlow>& flows) {
  std::map<std::string, FamilyGain> by;
  for (const auto& f : flows) {
    FamilyGain& g = by[f.long_run.family];
    g.family = f.long_run.family;
    const bool first = g.flows++ == 0;
    g.cpu_h += f.cpu_h;
    g.layers_small += f.small_run.unflagged;
    g.layers_long += f.long_run.unflagged;
    const double ws = f.small_run.window_d_over_V0, wl = f.long_run.window_d_over_V0;
    g.window_small_lo = first ? ws : std::min(g.window_small_lo, ws);
    g.window_small_hi = first ? ws : std::max(g.window_small_hi, ws);
    g.window_long_lo = first ? wl : std::min(g.window_long_lo, wl);
    g.window_long_hi = first ? wl : std::max(g.window_long_hi, wl);
    lower(g.lowest_I_small, f.small_run.lowest_I);
    lower(g.lowest_I_long, f.long_run.lowest_I);
    higher(g.highest_phi_small, f.small_run.highest_phi);
    higher(g.highest_phi_long, f.long_run.highest_phi);
  }
  std::vector<FamilyGain> v;
  for (auto& [k, g] : by) v.push_back(g);
  return v;
}

Targets targets(const std::vector<FlowStatus>& rows, const io::Table& collapse) {
  Targets t;
  for (const auto& r : rows) {
    if (r.unflagged == 0) t.without_unflagged.push_back(r.flow);
    if (r.family == io::family_name(io::family_chute))
      t.chutes.push_back({r.flow, r.unflagged, r.lowest_I,
                          r.unflagged >= chute_min_layers && r.lowest_I && *r.lowest_I <= chute_max_lowest_I});
    if (r.family == io::family_name(io::family_gravity)) {
      t.gravity.push_back({r.flow, r.span_d, r.span_d >= gravity_min_span_d});
      lower(t.gravity_lowest_I, r.lowest_I);
    }
  }
  const auto& phi = collapse.column(io::quantity_column(io::q_packing_fraction_smoothed).name);
  const auto& gn = collapse.column(io::quantity_column(io::q_normalized_fluidity).name);
  for (std::size_t k = 0; k < collapse.rows(); ++k)
    if (phi[k] >= dense_points_phi) {
      ++t.dense_points;
      if (gn[k] <= dense_points_slow_gn) ++t.dense_slow_points;
    }
  return t;
}

}  // namespace ngf::study

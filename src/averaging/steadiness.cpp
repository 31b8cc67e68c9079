#include "averaging/steadiness.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <map>

#include "core/error.hpp"
#include "core/format.hpp"

namespace ngf::averaging {

namespace {

// the quantities checked; relative: compared in ln
constexpr std::pair<Quantity, bool> drift_quantities[] = {{io::q_packing_fraction_smoothed, false},
                                                          {io::q_shear_rate, true},
                                                          {io::q_velocity_fluctuation, true},
                                                          {io::q_normalized_fluidity, true}};

// each half's row of an input layer (a moving top wall can add or drop one at the top)
using Rows = std::map<int, std::size_t>;
Rows rows_of(const Profile& p) {
  Rows r;
  for (std::size_t k = 0; k < p.layer.size(); ++k) r[p.layer[k]] = k;
  return r;
}

QuantityDrift drift(Quantity q, bool relative, const Profile& full, const Profile& a, const Rows& row_a,
                    const Profile& b, const Rows& row_b, unsigned want_flags, double d, double chance_per_layer) {
  QuantityDrift r;
  r.quantity = q;
  r.relative = relative;
  double sum = 0;
  for (std::size_t k = 0; k < full.layer.size(); ++k) {
    if (full.flags[k] != want_flags) continue;
    const auto ia = row_a.find(full.layer[k]), ib = row_b.find(full.layer[k]);
    if (ia == row_a.end() || ib == row_b.end()) continue;
    const double va = a.value[q][ia->second], vb = b.value[q][ib->second];
    const double ea = a.error[q][ia->second], eb = b.error[q][ib->second];
    double shift, sigma;
    if (relative) {
      if (!(va > 0 && vb > 0)) continue;
      shift = std::log(vb / va);
      sigma = std::hypot(ea / va, eb / vb);
    } else {
      shift = vb - va;
      sigma = std::hypot(ea, eb);
    }
    if (!(sigma > 0) || !std::isfinite(shift)) continue;
    ++r.layers;
    sum += shift;
    const double n_sigma = std::abs(shift) / sigma;
    if (n_sigma > drift_resolved_sigma) ++r.resolved;
    if (n_sigma > r.max_sigma) {
      r.max_sigma = n_sigma;
      r.shift_at_max = shift;
      r.z_over_d_at_max = full.height[k] / d;
    }
  }
  r.mean_shift = r.layers ? sum / static_cast<double>(r.layers) : 0.0;
  r.expected_by_chance = chance_per_layer * static_cast<double>(r.layers);
  return r;
}

}  // namespace

SteadinessCheck check_steadiness(const io::LayerSeries& s, const Profile& full, const ProfileSettings& ps) {
  SteadinessCheck c;
  if (full.blocks < drift_min_blocks) {
    c.problem = "fewer than " + std::to_string(drift_min_blocks) + " blocks (" + std::to_string(full.blocks) + ")";
    return c;
  }
  // two halves of the same number of whole blocks, the last ones of the window (compute_profile also
  // drops a partial block at the start), each with the full profile's block length
  ProfileSettings half = ps;
  half.block_frames = full.block_length;
  c.blocks_per_half = full.blocks / 2;
  c.frames_per_half = c.blocks_per_half * full.block_length;
  const std::size_t end = full.first_frame + full.frames_used, mid = end - c.frames_per_half,
                    start = mid - c.frames_per_half;
  Profile a, b;
  try {
    a = compute_profile(s, start, mid, half);
    b = compute_profile(s, mid, end, half);
  } catch (const core::InputError& e) {  // a half the whole does not contradict (a layer empty of P in one half)
    c.problem = std::string("a half could not be averaged: ") + e.what();
    return c;
  }
  // each sigma has blocks - 1 degrees of freedom: the chance of a 3-sigma shift from noise alone
  const double dof = 2.0 * static_cast<double>(c.blocks_per_half - 1);
  const double chance = 2 * gsl_cdf_tdist_Q(drift_resolved_sigma, dof);
  const Rows row_a = rows_of(a), row_b = rows_of(b);
  for (const auto& [q, relative] : drift_quantities) {
    c.unflagged.push_back(drift(q, relative, full, a, row_a, b, row_b, 0, ps.d, chance));
    c.creeping.push_back(drift(q, relative, full, a, row_a, b, row_b, flag_strain, ps.d, chance));
  }
  return c;
}

std::string format_report(const SteadinessCheck& c) {
  if (!c.problem.empty()) return "steadiness check: not done (" + c.problem + ")\n";
  std::string out = "steadiness check: the window's second half against its first (" +
                    std::to_string(c.blocks_per_half) + " blocks, " + std::to_string(c.frames_per_half) +
                    " frames each); layers shifted by > 3 sigma (expected from noise alone):\n";
  auto lines = [&](const std::vector<QuantityDrift>& ds, const char* which) {
    if (ds.empty() || ds.front().layers == 0) return;
    out += std::string("  ") + which + ":\n";
    for (const auto& d : ds) {
      const char* unit = d.relative ? " in ln" : "";
      out += "    " + std::string(io::quantity_info[d.quantity].name) + ": " + std::to_string(d.resolved) + " of " +
             std::to_string(d.layers) + " (" + core::format("%.1f", d.expected_by_chance) + "), mean shift " +
             core::format("%+.3g", d.mean_shift) + unit + ", largest " + core::format("%+.3g", d.shift_at_max) + unit +
             " (" + core::format("%.1f", d.max_sigma) + " sigma) at z = " + core::format("%.2f", d.z_over_d_at_max) +
             " d\n";
    }
  };
  lines(c.unflagged, "unflagged layers");
  lines(c.creeping, "layers flagged only for their strain (the creeping zone)");
  return out;
}

}  // namespace ngf::averaging

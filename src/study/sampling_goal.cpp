#include "study/sampling_goal.hpp"

#include <algorithm>

#include "core/format.hpp"
#include "io/metadata_keys.hpp"

namespace ngf::study {

GoalState sampling_goal(const io::ProfileFile& p, const SamplingGoal& g) {
  GoalState s;
  s.window_d_over_V0 = p.window_d_over_V0();
  const auto& flags = p.flags();
  const auto& z = p.z_over_d();
  double lo = 0, hi = 0;
  for (std::size_t r = 0; r < p.rows(); ++r) {
    const unsigned f = static_cast<unsigned>(flags[r]);
    if (!(f & io::flag_wall) && !(f & io::flag_grains)) {
      ++s.inner;
      if (f & io::flag_strain) ++s.short_of_strain;
    }
    if (f == 0) {
      lo = s.unflagged ? std::min(lo, z[r]) : z[r];
      hi = s.unflagged ? std::max(hi, z[r]) : z[r];
      ++s.unflagged;
    }
  }
  s.unflagged_span_d = s.unflagged ? hi - lo + p.table.meta.number(io::key::layer_width_d) : 0;
  const bool strain = g.min_span_d > 0 ? s.unflagged_span_d >= g.min_span_d : s.short_of_strain <= g.max_short;
  s.met = s.window_d_over_V0 >= g.window_d_over_V0 && strain && s.inner > 0;
  return s;
}

std::string goal_reckoning(const GoalState& s, const SamplingGoal& g) {
  std::string r = "window " + core::format("%.0f", s.window_d_over_V0) + " d/V0 (goal " + core::format("%g", g.window_d_over_V0) +
                  "), inner layers " + std::to_string(s.inner) + ", ";
  if (g.min_span_d > 0)
    return r + "unflagged span " + core::format("%.4g", s.unflagged_span_d) + " d (goal >= " + core::format("%g", g.min_span_d) + ")";
  return r + "short of strain " + std::to_string(s.short_of_strain) + " (goal <= " + std::to_string(g.max_short) + ")";
}

}  // namespace ngf::study

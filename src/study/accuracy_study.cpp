#include "study/accuracy_study.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"

namespace ngf::study {

namespace {
std::size_t count_in(const std::string& text, const std::string& what) {
  double x = 0;
  const char* e = text.data() + text.size();
  if (text.empty() || core::scan_number(text.data(), e, x) != e || !(x >= 1) || x != std::floor(x))
    throw core::InputError("frame selection '" + what + "': '" + text + "' is not a positive count");
  return static_cast<std::size_t>(x);
}
bool unflagged_wall(const io::ProfileFile& p, std::size_t i) {
  return (static_cast<unsigned>(p.flags()[i]) & io::flag_wall) == 0;
}
}  // namespace

FrameSelection frame_selection(const std::string& name, std::size_t total) {
  FrameSelection s;
  s.name = name;
  if (name.rfind("stride-", 0) == 0) {
    s.stride = count_in(name.substr(7), name);
    s.frames = (total + s.stride - 1) / s.stride;
    s.frames_spec = "::" + std::to_string(s.stride);
    s.window = 1;
  } else if (name.rfind("first-", 0) == 0) {
    s.frames = count_in(name.substr(6), name);
    if (s.frames > total)
      throw core::InputError("frame selection '" + name + "': more frames than the run's " + std::to_string(total));
    s.frames_spec = "0:" + std::to_string(s.frames);
    s.window = static_cast<double>(s.frames) / static_cast<double>(total);
  } else {
    throw core::InputError("frame selection '" + name + "', expected stride-S or first-N");
  }
  return s;
}

const std::vector<std::string>& study_frame_selections() {
  static const std::vector<std::string> names{"stride-1",  "stride-2",  "stride-5",  "stride-10", "stride-20",
                                              "stride-50", "first-500", "first-250", "first-125", "first-62"};
  return names;
}

double selection_lammps_cost(const RunCost& r, const FrameSelection& s, std::size_t total) {
  const double kept = static_cast<double>(s.frames) / static_cast<double>(total);
  return r.cpu_s * ((1 - r.sampled_share) + (r.sampled_share - r.output_share) * s.window + r.output_share * kept);
}

double charged_lammps_cost(const RunCost& r, std::size_t charged, std::size_t total) {
  return r.cpu_s * (1 - r.output_share * (1 - static_cast<double>(charged) / static_cast<double>(total)));
}

double selection_tools_cost(double binning_cpu_s, const FrameSelection& s, std::size_t total, double averaging_cpu_s) {
  return binning_cpu_s * static_cast<double>(s.frames) / static_cast<double>(total) + averaging_cpu_s;
}

double effective_frames(std::size_t frames, double se_naive, double se) {
  if (!(se > 0) || !std::isfinite(se_naive)) throw core::InputError("N_eff: the block-averaged error is not a positive number");
  const double r = se_naive / se;
  return static_cast<double>(frames) * r * r;
}

std::optional<double> cost_exponent(const std::vector<double>& kappa, const std::vector<double>& cost) {
  if (kappa.size() != cost.size()) throw core::InputError("the cost's power of kappa: as many costs as kappas needed");
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::set<double> distinct;
  for (std::size_t i = 0; i < kappa.size(); ++i) {
    if (!(kappa[i] > 0) || !(cost[i] > 0)) throw core::InputError("the cost's power of kappa: a kappa or cost that is not positive");
    const double x = std::log(kappa[i]), y = std::log(cost[i]);
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    distinct.insert(kappa[i]);
  }
  if (distinct.size() < 2) return std::nullopt;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

std::optional<std::size_t> cheapest_within(const std::vector<double>& se, const std::vector<double>& cost, double target) {
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < se.size() && i < cost.size(); ++i)
    if (se[i] <= target && (!best || cost[i] < cost[*best])) best = i;
  return best;
}

std::string core_height_label(double z_over_d) { return core::format("%.2f", z_over_d); }

std::vector<std::string> creeping_core(const io::ProfileFile& ref) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < ref.rows(); ++i)
    if (unflagged_wall(ref, i)) rows.push_back(i);
  const auto& rate = ref.value(io::q_shear_rate);
  std::stable_sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return rate[a] < rate[b]; });
  std::vector<std::string> core;
  for (std::size_t k = 0; k < rows.size() / 3; ++k) core.push_back(core_height_label(ref.z_over_d()[rows[k]]));
  return core;
}

HighPressureFigures high_pressure_figures(const io::ProfileFile& p, double kn, const std::vector<std::string>& core) {
  const std::set<std::string> in_core(core.begin(), core.end());
  const auto& P = p.value(io::q_pressure);
  const auto& phi = p.value(io::q_packing_fraction_smoothed);
  const auto& phi_se = p.error(io::q_packing_fraction_smoothed);
  const auto& gn = p.value(io::q_normalized_fluidity);
  const auto& gn_se = p.error(io::q_normalized_fluidity);
  const double d = p.d();
  HighPressureFigures f;
  bool any_pressure = false;
  for (std::size_t i = 0; i < p.rows(); ++i) {
    if (!unflagged_wall(p, i)) continue;
    const double pressure = std::abs(P[i]);
    if (pressure > 0) {
      const double r = kn / (pressure * d);
      if (!any_pressure || r < f.min_kn_over_Pd) f.min_kn_over_Pd = r;
      any_pressure = true;
    }
    if (in_core.count(core_height_label(p.z_over_d()[i]))) ++f.core_layers, f.core_phi += phi[i], f.core_phi_se += phi_se[i];
    if (phi[i] > highP_dense_phi && gn[i] > 0)
      ++f.dense_layers, f.dense_ln_gnorm += std::log(gn[i]), f.dense_ln_gnorm_se += gn_se[i] / gn[i];
  }
  if (!any_pressure) throw core::InputError(p.source() + ": no layer outside the walls with a pressure");
  if (f.core_layers) f.core_phi /= f.core_layers, f.core_phi_se /= f.core_layers;
  if (f.dense_layers) f.dense_ln_gnorm /= f.dense_layers, f.dense_ln_gnorm_se /= f.dense_layers;
  return f;
}

}  // namespace ngf::study

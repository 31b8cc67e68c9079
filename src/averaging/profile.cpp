#include "averaging/profile.hpp"
#include "stats/jackknife.hpp"
#include "io/metadata_keys.hpp"

#include <algorithm>
#include <cmath>

#include "averaging/blocking.hpp"
#include "core/error.hpp"

namespace ngf::averaging {

using namespace io;  // the layer data's field names (io/layer_schema.hpp)


const char* to_string(WallSurface w) {
  return w == WallSurface::face ? "the faces the flowing grains touch (wall_*_face_z)" : "mean z+R / z-R of each wall's grains";
}

const char* to_string(MeanVelocity m) {
  switch (m) {
    case MeanVelocity::interpolated: return "interpolated";
    case MeanVelocity::time_average: return "time-average";
    case MeanVelocity::layer: return "layer";
  }
  return "?";
}

namespace {

// Per-frame layer quantities that are averaged directly (everything else derives from their means).
enum Primary : int {
  p_phi,
  p_diameter,
  p_count,
  p_vx,
  p_vy,
  p_vz,
  p_vsq,
  p_temperature,  // per-frame T (interpolated or own-layer mean); unused for time-average
  p_sxx,
  p_syy,
  p_szz,
  p_sxy,
  p_sxz,
  p_syz,
  primary_count
};

using Means = std::array<std::vector<double>, primary_count>;  // [primary][output layer]

struct Grid {
  std::vector<int> layer;
  std::vector<double> height;
  double width = 0;
  bool shells = false;        // cylindrical shells: the velocity's y slot holds omega
  double radius_offset = 0;   // shells: the radius of height 0 (the inner cylinder's surface)
};

// Everything derived from one set of means (the estimate itself, or a leave-one-block-out copy).
class Deriver {
 public:
  Deriver(const Grid& g, const ProfileSettings& ps, double window_s, int half_layers)
      : g_(g), ps_(ps), window_(window_s), m_(half_layers) {}

  void operator()(const Means& M, std::array<std::vector<double>, quantity_count>& q) const {
    const std::size_t L = g_.layer.size();
    for (auto& v : q) v.assign(L, 0.0);
    const double band = ps_.phi_band_d * ps_.d;
    for (std::size_t k = 0; k < L; ++k) {
      q[q_packing_fraction][k] = M[p_phi][k];
      q[q_mean_diameter][k] = M[p_diameter][k];
      q[q_grain_count][k] = M[p_count][k];
      q[q_velocity_x][k] = M[p_vx][k];
      q[q_velocity_y][k] = M[p_vy][k];
      q[q_velocity_z][k] = M[p_vz][k];
      double T = ps_.mean_velocity == MeanVelocity::time_average
                     ? M[p_vsq][k] - (M[p_vx][k] * M[p_vx][k] + M[p_vy][k] * M[p_vy][k] + M[p_vz][k] * M[p_vz][k])
                     : M[p_temperature][k];
      T = std::max(T, 0.0);  // round-off of vsq - v^2 in an empty layer
      q[q_granular_temperature][k] = T;
      q[q_velocity_fluctuation][k] = std::sqrt(T);
      // Phi smoothed: plain mean over the layers within the band (truncated at the ends)
      double s = 0;
      int n = 0;
      for (std::size_t j = 0; j < L; ++j)
        if (std::abs(g_.height[j] - g_.height[k]) <= band + 1e-9 * g_.width) {
          s += M[p_phi][j];
          ++n;
        }
      q[q_packing_fraction_smoothed][k] = s / n;
      const double sxx = M[p_sxx][k], syy = M[p_syy][k], szz = M[p_szz][k];
      const double sxy = M[p_sxy][k], sxz = M[p_sxz][k], syz = M[p_syz][k];
      q[q_stress_xx][k] = sxx;
      q[q_stress_yy][k] = syy;
      q[q_stress_zz][k] = szz;
      q[q_stress_xy][k] = sxy;
      q[q_stress_xz][k] = sxz;
      q[q_stress_yz][k] = syz;
      const double P = -(sxx + syy + szz) / 3;
      const double dxx = sxx + P, dyy = syy + P, dzz = szz + P;
      const double tau = std::sqrt(0.5 * (dxx * dxx + dyy * dyy + dzz * dzz) + sxy * sxy + sxz * sxz + syz * syz);
      q[q_pressure][k] = P;
      q[q_shear_stress][k] = tau;
      // shear rate: the equivalent rate sqrt(2 D':D') of v(z) = (vx, vy, 0), central differences over
      // +-m layers, one-sided within m layers of the ends; shells: of v_theta(r) = omega(r) r, |r d omega/dr|
      const std::size_t a = k >= static_cast<std::size_t>(m_) ? k - m_ : 0;
      const std::size_t b = std::min(L - 1, k + m_);
      double gdot = 0;
      if (b > a) {
        const double dz = g_.height[b] - g_.height[a];
        const double dvx = (M[p_vx][b] - M[p_vx][a]) / dz;
        const double dvy = (M[p_vy][b] - M[p_vy][a]) / dz;
        gdot = g_.shells ? std::abs((g_.radius_offset + g_.height[k]) * dvy) : std::sqrt(dvx * dvx + dvy * dvy);
      }
      q[q_shear_rate][k] = gdot;
      q[q_strain][k] = gdot * window_;
      const double d_I = io::grain_diameter(io::layer_d_in_inertial_number(ps_.grain_size), M[p_diameter][k], ps_.d);
      const double d_g = io::grain_diameter(io::layer_d_in_fluidity(ps_.grain_size), M[p_diameter][k], ps_.d);
      if (P > 0) {
        const double mu = tau / P;
        q[q_friction_coefficient][k] = mu;
        q[q_inertial_number][k] = gdot * d_I / std::sqrt(P / ps_.rho_s);
        q[q_fluidity][k] = mu > 0 ? gdot / mu : 0.0;
        const double dv = std::sqrt(T);
        q[q_normalized_fluidity][k] = dv > 0 ? q[q_fluidity][k] * d_g / dv : 0.0;
      }
    }
  }

 private:
  const Grid& g_;
  const ProfileSettings& ps_;
  double window_;
  int m_;
};

}  // namespace

Profile compute_profile(const io::LayerSeries& s, std::size_t first, std::size_t last, const ProfileSettings& ps) {
  if (!(ps.d > 0)) throw core::UsageError("the mean diameter d is unknown (no d_m in the input)", core::Remedy::give_grain_diameter);
  if (!(ps.rho_s > 0))
    throw core::UsageError("the solid density is unknown (no rho_s_kg_per_m3 in the input)", core::Remedy::give_solid_density);
  if (last > s.frames()) last = s.frames();
  if (first >= last) throw core::InputError(s.source + ": the frame selection is empty (" + std::to_string(s.frames()) +
                                            " frames in the input)");
  const std::size_t N0 = last - first;
  if (N0 < 2) throw core::InputError(s.source + ": one frame selected; error bars need at least 2");
  for (Field f : {packing_fraction, mean_diameter, grain_count, velocity_x, velocity_y, velocity_z,
                  granular_temperature, stress_contact_xx, stress_kinetic_xx})
    if (!s.has(f)) throw core::InputError(s.source + ": no field " + io::field_info_for(s.geometry())[f].name + " in the layer data");
  if (ps.mean_velocity != MeanVelocity::interpolated && !s.has(velocity_square_mean))
    throw core::InputError(s.source + ": the mean velocity '" + to_string(ps.mean_velocity) +
                               "' needs the field velocity_square_mean (not in this layer data)",
                           core::Remedy::rebin_with_velocity_square);

  Profile pr;
  pr.settings = ps;
  pr.layer_width = s.layer_width;
  pr.geometry = s.geometry();
  const bool shells = pr.geometry == io::LayerGeometry::cylindrical;
  if (shells && ps.mean_velocity != MeanVelocity::interpolated)
    throw core::UsageError(s.source + ": cylindrical shells take the fluctuations about the local mean flow (ngf-bin's, interpolated) only");
  const int n = s.n_layers;
  const double w = s.layer_width;

  // the gap and each layer centre's height above the bottom wall surface, averaged over the frames; the
  // surface: the mean z + R (z - R) of the wall's grains, or the face the flowing grains touch
  const bool face = ps.wall_surface == WallSurface::face;
  if (face && !s.has_wall_faces())
    throw core::InputError(s.source + ": no wall faces in this layer data (written before them: rerun ngf-bin)");
  const std::vector<double>& bottom = face ? s.wall_bottom_face_z : s.wall_bottom_z;
  // a free top: the grid goes to the box top (the grains above the surface count in the balance), the
  // surface is the frames' free_surface_z (layer data of 2026-12-17 had it in wall_top_face_z, said by
  // their top_boundary attribute)
  pr.free_surface = s.has_free_surface() || s.attributes.find(io::key::top_boundary) != nullptr;
  const std::vector<double>& surface = s.has_free_surface() ? s.free_surface_z : s.wall_top_face_z;
  const std::vector<double>& top = face && !pr.free_surface ? s.wall_top_face_z : s.wall_top_z;
  if (pr.free_surface) {
    double sum = 0, sum2 = 0;
    for (std::size_t i = first; i < last; ++i) {
      const double h = surface[i] - bottom[i];
      sum += h;
      sum2 += h * h;
    }
    pr.surface_m = sum / N0;
    pr.surface_sd_m = std::sqrt(std::max(0.0, sum2 / N0 - pr.surface_m * pr.surface_m));
  }
  std::vector<double> gaps(N0);
  for (std::size_t i = 0; i < N0; ++i) gaps[i] = top[first + i] - bottom[first + i];
  double offset = 0;
  for (std::size_t i = first; i < last; ++i) offset += s.origin_z[i] - bottom[i];
  offset /= N0;
  for (double gp : gaps) pr.gap_m += gp / N0;
  Grid g;
  g.width = w;
  g.shells = shells;
  if (shells) {  // the inner cylinder's surface, averaged over the frames: height 0
    for (std::size_t i = first; i < last; ++i) pr.radius_offset_m += bottom[i] / N0;
    g.radius_offset = pr.radius_offset_m;
  }
  for (int k = 0; k < n; ++k) {
    const double h = offset + (k + 0.5) * w;
    if (h > 0 && h < pr.gap_m) {
      g.layer.push_back(k);
      g.height.push_back(h);
    }
  }
  const std::size_t L = g.layer.size();
  if (L < 3) throw core::InputError(s.source + ": fewer than 3 layers between the walls (gap " +
                                    std::to_string(pr.gap_m) + " m, layer width " + std::to_string(w) + " m)");

  // per-frame primary series, [primary][layer][frame]
  std::vector<std::vector<std::vector<double>>> series(primary_count,
                                                       std::vector<std::vector<double>>(L, std::vector<double>(N0)));
  for (std::size_t i = 0; i < N0; ++i) {
    const std::size_t fr = first + i;
    for (std::size_t j = 0; j < L; ++j) {
      const int k = g.layer[j];
      auto put = [&](Primary p, double v) { series[p][j][i] = v; };
      put(p_phi, s.at(packing_fraction, fr, k));
      put(p_diameter, s.at(mean_diameter, fr, k));
      put(p_count, s.at(grain_count, fr, k));
      const double vx = s.at(velocity_x, fr, k), vy = s.at(velocity_y, fr, k), vz = s.at(velocity_z, fr, k);
      put(p_vx, vx);
      put(p_vy, vy);
      put(p_vz, vz);
      const double vsq = s.has(velocity_square_mean) ? s.at(velocity_square_mean, fr, k) : 0.0;
      put(p_vsq, vsq);
      put(p_temperature, ps.mean_velocity == MeanVelocity::layer ? vsq - (vx * vx + vy * vy + vz * vz)
                                                                 : s.at(granular_temperature, fr, k));
      for (int a = 0; a < 6; ++a)
        put(static_cast<Primary>(p_sxx + a), s.at(static_cast<Field>(stress_contact_xx + a), fr, k) +
                                                 s.at(static_cast<Field>(stress_kinetic_xx + a), fr, k));
    }
  }

  // mean grain counts and the wall flag decide which layers choose the block length
  pr.flags.assign(L, 0);
  std::vector<double> count_mean(L, 0);
  for (std::size_t j = 0; j < L; ++j) {
    for (double c : series[p_count][j]) count_mean[j] += c;
    count_mean[j] /= N0;
    const double excl = ps.wall_exclusion_d * ps.d;
    const bool near_top = pr.free_surface ? g.height[j] > pr.surface_m - ps.surface_exclusion_d * ps.d
                                          : g.height[j] > pr.gap_m - excl;
    if (g.height[j] < excl || near_top) pr.flags[j] |= flag_wall;
    if (count_mean[j] < ps.min_grains) pr.flags[j] |= flag_grains;
  }

  // block length: per field, the median over the layers of the automated blocking length; the largest
  // of these fields' medians; at least 8 blocks
  std::size_t B = 1;
  if (ps.block_frames > 0) {
    B = ps.block_frames;
    if (N0 / B < 2)
      throw core::UsageError("blocks of " + std::to_string(B) + " frames leave fewer than 2 blocks in " +
                                 std::to_string(N0) + " frames",
                             core::Remedy::fewer_block_frames);
    pr.block_length_reason = "given: " + std::to_string(B) + " frames per block";
    pr.block_length_settled = true;
  } else {
    bool all_settled = true;
    std::string detail;
    const std::pair<Primary, const char*> tested[] = {
        {p_phi, "phi"}, {p_vx, "vx"}, {p_temperature, "T"}, {p_sxz, "sxz"}, {p_szz, "szz"}};
    for (const auto& [p, name] : tested) {
      std::vector<std::span<const double>> xs;
      for (std::size_t j = 0; j < L; ++j)
        if (!(pr.flags[j] & (flag_wall | flag_grains))) xs.emplace_back(series[p][j]);
      if (xs.empty())
        for (std::size_t j = 0; j < L; ++j) xs.emplace_back(series[p][j]);
      bool settled = false;
      const std::size_t m = optimal_block_length_pooled(xs, &settled);
      all_settled = all_settled && settled;
      detail += std::string(detail.empty() ? "" : ", ") + name + " " + std::to_string(m);
      B = std::max(B, m);
    }
    // twice the shortest length the test accepts: block means at the acceptance edge still carry
    // ~15 % of residual correlation (measured on AR(1) data, tests/unit/test_averaging.cpp)
    B *= 2;
    const std::size_t cap = std::max<std::size_t>(1, N0 / 8);
    const bool capped = B > cap;
    B = std::min(B, cap);
    pr.block_length_settled = all_settled && !capped;
    pr.block_length_reason = "automated blocking (Jonsson 2018) pooled over the bulk layers, frames per block: " + detail +
                             "; twice the largest" + (capped ? "; capped to leave 8 blocks" : "") +
                             (all_settled ? "" : "; not settled in every layer: too few frames for independent blocks");
  }
  const std::size_t nb = N0 / B;
  const std::size_t N = nb * B;
  const std::size_t skip = N0 - N;  // the partial block at the start is dropped
  pr.block_length = B;
  pr.blocks = nb;
  pr.frames_used = N;
  pr.first_frame = first + skip;
  {
    std::vector<double> tail(gaps.begin() + skip, gaps.end());
    const auto me = block_mean_error(tail, B);
    pr.gap_m = me.mean;
    pr.gap_se_m = me.standard_error;
  }
  // sampled duration: N frames of the mean interval
  const std::size_t f0 = pr.first_frame, f1 = last - 1;
  const double interval = N > 1 ? (s.time[f1] - s.time[f0]) / (N - 1) : 0.0;
  pr.window_s = interval * N;
  pr.gradient_half_layers = std::max(1, static_cast<int>(std::lround(ps.gradient_half_width_d * ps.d / w)));

  // block means and the total
  std::vector<Means> block(nb);
  Means total;
  for (int p = 0; p < primary_count; ++p) total[p].assign(L, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    for (int p = 0; p < primary_count; ++p) {
      block[b][p].assign(L, 0.0);
      for (std::size_t j = 0; j < L; ++j) {
        double sum = 0;
        for (std::size_t t = 0; t < B; ++t) sum += series[p][j][skip + b * B + t];
        block[b][p][j] = sum / B;
        total[p][j] += sum / B / nb;
      }
    }
  }
  Deriver derive(g, ps, pr.window_s, pr.gradient_half_layers);
  derive(total, pr.value);
  // delete-one-block jackknife (stats/jackknife.hpp): each field again from the blocks but one
  std::array<std::vector<stats::Jackknife>, quantity_count> jk;
  std::array<std::vector<double>, quantity_count> q;
  for (int k = 0; k < quantity_count; ++k) jk[k].assign(L, stats::Jackknife{});
  Means loo;
  for (std::size_t b = 0; b < nb; ++b) {
    for (int p = 0; p < primary_count; ++p) {
      loo[p].resize(L);
      for (std::size_t j = 0; j < L; ++j)
        loo[p][j] = (static_cast<double>(nb) * total[p][j] - block[b][p][j]) / static_cast<double>(nb - 1);
    }
    derive(loo, q);
    for (int k = 0; k < quantity_count; ++k)
      for (std::size_t j = 0; j < L; ++j) jk[k][j].add(q[k][j]);
  }
  for (int k = 0; k < quantity_count; ++k) {
    pr.error[k].assign(L, 0.0);
    for (std::size_t j = 0; j < L; ++j) pr.error[k][j] = jk[k][j].standard_error();
  }
  for (std::size_t j = 0; j < L; ++j) {
    if (pr.value[q_strain][j] < ps.min_strain) pr.flags[j] |= flag_strain;
    if (!(pr.value[q_pressure][j] > 0) && !(pr.flags[j] & flag_grains))
      throw core::InputError(s.source + ": layer " + std::to_string(g.layer[j]) + " (z = " +
                             std::to_string(g.height[j] / ps.d) + " d above the bottom wall, " +
                             std::to_string(count_mean[j]) + " grains): mean pressure P = " +
                             std::to_string(pr.value[q_pressure][j]) +
                             " Pa <= 0; mu undefined (dumps without stress, or a stress sign error?)");
  }
  pr.layer = g.layer;
  pr.height = g.height;
  return pr;
}

}  // namespace ngf::averaging

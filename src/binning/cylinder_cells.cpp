#include "binning/cylinder_cells.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "binning/geometry.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace ngf::binning {

namespace {
bool contains(const std::vector<int>& v, int t) { return std::find(v.begin(), v.end(), t) != v.end(); }
enum Role : unsigned char { ignore, flow, inner, outer };
Role role_of(const GrainClasses& c, int t) {
  if (contains(c.bottom_wall_types, t)) return inner;
  if (contains(c.top_wall_types, t)) return outer;
  if (contains(c.wall_types, t)) return ignore;
  return c.flow_types.empty() || contains(c.flow_types, t) ? flow : ignore;
}

// the linear interpolant of a row of cell values at radius s (cell centres the nodes, empty cells bridged
// between their occupied neighbours, the end values beyond the outer occupied centres)
struct RowInterpolant {
  std::vector<double> v;  // per cell, bridged
  double r_min = 0, dr = 0;
  double at(double s) const {
    const int n = static_cast<int>(v.size());
    const double t = (s - r_min) / dr - 0.5;
    if (t <= 0) return v.front();
    if (t >= n - 1) return v.back();
    const int k = static_cast<int>(t);
    return v[k] + (t - k) * (v[k + 1] - v[k]);
  }
};
RowInterpolant bridged(const std::vector<double>& value, const std::vector<double>& weight, double r_min, double dr) {
  const int n = static_cast<int>(value.size());
  RowInterpolant out{std::vector<double>(n, 0.0), r_min, dr};
  std::vector<int> occupied;
  for (int k = 0; k < n; ++k)
    if (weight[k] > 0) occupied.push_back(k);
  if (occupied.empty()) return out;
  for (int k = 0; k <= occupied.front(); ++k) out.v[k] = value[occupied.front()];
  for (int k = occupied.back(); k < n; ++k) out.v[k] = value[occupied.back()];
  for (std::size_t j = 0; j + 1 < occupied.size(); ++j) {
    const int a = occupied[j], b = occupied[j + 1];
    for (int k = a; k <= b; ++k) out.v[k] = value[a] + (value[b] - value[a]) * (k - a) / static_cast<double>(b - a);
  }
  return out;
}
}  // namespace

GrainClasses resolve_cylinder_walls(const GrainClasses& c, const CylinderAxis& axis, const dump::Frame& f) {
  GrainClasses out = c;
  out.wall_types.clear();
  double r_flow_min = INFINITY, r_flow_max = -INFINITY;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (role_of(c, f.type[i]) == flow) {
      const double r = polar_position(axis, f.x[i], f.y[i]).r;
      r_flow_min = std::min(r_flow_min, r), r_flow_max = std::max(r_flow_max, r);
    }
  if (!(r_flow_max >= r_flow_min)) throw core::InputError(f.header.where() + ": no flowing grains in the first frame");
  for (int t : c.wall_types) {
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.type[i] == t) {
        const double r = polar_position(axis, f.x[i], f.y[i]).r;
        lo = std::min(lo, r), hi = std::max(hi, r);
      }
    if (!(hi >= lo)) throw core::InputError(f.header.where() + ": wall type " + std::to_string(t) + " has no grains");
    if (hi < r_flow_min) out.bottom_wall_types.push_back(t);
    else if (lo > r_flow_max) out.top_wall_types.push_back(t);
    else
      throw core::InputError(f.header.where() + ": wall type " + std::to_string(t) + "'s grains lie at r = " + core::shortest(lo) + " to " +
                                 core::shortest(hi) + ", among the flowing grains' (" + core::shortest(r_flow_min) + " to " +
                                 core::shortest(r_flow_max) + "): neither the inner nor the outer cylinder (a bottom? the axis?)",
                             core::Remedy::give_cylinder_walls);
  }
  return out;
}

Plane cylinder_plane(const dump::Frame& f, int asked) {
  double largest = 0;
  for (double di : f.diameter) largest = std::max(largest, di);
  const bool still = std::all_of(f.vz.begin(), f.vz.end(), [](double v) { return v == 0; });
  const bool flat = still && f.header.box.length(2) < 2 * largest;
  if (asked == 3 && flat)
    throw core::InputError(f.header.where() + ": 3-D asked for, but no grain moves along the axis and the box is " +
                           core::shortest(f.header.box.length(2)) + " thick there: disks in a plane");
  if (asked == 2 && !still) throw core::InputError(f.header.where() + ": 2-D asked for, but grains move along the axis");
  return Plane{asked ? asked : flat ? 2 : 3, 2};
}

CylinderBinner::CylinderBinner(CylinderSettings s) : s_(std::move(s)) {
  if (!(s_.grid.dr > 0) || s_.grid.n_r < 1 || s_.grid.r_min < 0 || (s_.grid.n_z > 0 && !(s_.grid.dz > 0)))
    throw core::InputError("cylindrical cells: a grid without cells (dr, n_r, or dz and n_z)");
}

CylinderBinner::WallRadii CylinderBinner::wall_radii(const dump::Frame& f) const {
  struct Side {
    double sum = 0, diam = 0, outermost = 0, face_sum = 0;
    std::size_t n = 0, face_n = 0;
  } in, out;
  in.outermost = -INFINITY, out.outermost = INFINITY;
  auto edge = [&](std::size_t i, Role r) {  // the radius of the face a wall grain turns to the flow
    const double s = polar_position(s_.grid.axis, f.x[i], f.y[i]).r;
    return r == inner ? s + 0.5 * f.diameter[i] : s - 0.5 * f.diameter[i];
  };
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Role r = role_of(s_.classes, f.type[i]);
    if (r != inner && r != outer) continue;
    Side& w = r == inner ? in : out;
    const double e = edge(i, r);
    w.sum += e, w.diam += f.diameter[i], ++w.n;
    w.outermost = r == inner ? std::max(w.outermost, e) : std::min(w.outermost, e);
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Role r = role_of(s_.classes, f.type[i]);
    if (r != inner && r != outer) continue;
    Side& w = r == inner ? in : out;
    const double e = edge(i, r), reach = w.diam / static_cast<double>(w.n);
    if (r == inner ? e >= w.outermost - reach : e <= w.outermost + reach) w.face_sum += e, ++w.face_n;
  }
  WallRadii w;
  w.outer = w.outer_face = s_.grid.r_min + s_.grid.n_r * s_.grid.dr;
  if (in.n) w.inner = in.sum / static_cast<double>(in.n), w.inner_face = in.face_sum / static_cast<double>(in.face_n);
  if (out.n) w.outer = out.sum / static_cast<double>(out.n), w.outer_face = out.face_sum / static_cast<double>(out.face_n);
  return w;
}

LayerFrame CylinderBinner::bin(const dump::Frame& f) const {
  const dump::FrameHeader& h = f.header;
  const CellGrid& g = s_.grid;
  const bool two_d = s_.dimension == 2, rings = g.n_z > 0;
  const int nz = rings ? g.n_z : 1, nc = g.cells();
  LayerFrame out;
  out.timestep = h.timestep;
  if (h.has_time) out.time = h.time;
  else if (s_.dt > 0) out.time = static_cast<double>(h.timestep) * s_.dt;
  else throw core::InputError(h.where() + ": the dump has no ITEM: TIME and no time step is known", core::Remedy::give_time_step);
  const bool stress = s_.stress && !f.stress[0].empty();
  if (s_.stress && !stress) throw core::InputError(h.where() + ": the dump has no per-atom stress columns");
  if (f.x.size() != f.size()) throw core::InputError(h.where() + ": no in-plane coordinates read (the cells need each grain's radius)");
  const WallRadii wr = wall_radii(f);
  out.wall_bottom_z = wr.inner, out.wall_top_z = wr.outer, out.wall_bottom_face_z = wr.inner_face, out.wall_top_face_z = wr.outer_face;
  out.origin_z = g.r_min;
  const double height = rings ? g.dz : h.box.length(2);
  auto measure = [&](int ir) {  // the cell's volume (2-D: area)
    const double a = g.r_lo(ir), b = a + g.dr;
    return std::numbers::pi * (b * b - a * a) * (two_d ? 1.0 : height);
  };
  for (auto& v : out.field) v.assign(nc, 0.0);
  std::vector<double> theta_sum(nc, 0.0), r_sum(nc, 0.0);  // sum w v_theta and sum w r, for omega

  // Calls fn(cell, weight) for each cell the grain reaches, weight its volume (2-D: area) there.
  auto for_cells = [&](double s, double zc, double R, auto&& fn) {
    const int i0 = std::max(0, static_cast<int>(std::floor((s - R - g.r_min) / g.dr)));
    const int i1 = std::min(g.n_r - 1, static_cast<int>(std::floor((s + R - g.r_min) / g.dr)));
    int z0 = 0, z1 = 0;
    if (rings) {
      z0 = std::max(0, static_cast<int>(std::floor((zc - R - g.z_min) / g.dz)));
      z1 = std::min(g.n_z - 1, static_cast<int>(std::floor((zc + R - g.z_min) / g.dz)));
    }
    for (int iz = z0; iz <= z1; ++iz)
      for (int ir = i0; ir <= i1; ++ir) {
        const double a = g.r_lo(ir), b = a + g.dr;
        double wt;
        if (two_d) wt = disk_overlap_area(R, s, b) - disk_overlap_area(R, s, a);
        else if (!rings) wt = sphere_volume_in_shell(s, R, a, b);
        else {
          const double lo = g.z_min + iz * g.dz - zc, hi = lo + g.dz;
          wt = sphere_volume_within_radius(s, R, b, lo, hi) - sphere_volume_within_radius(s, R, a, lo, hi);
        }
        if (wt > 0) fn(g.index(ir, iz), wt);
      }
  };

  auto& W = out.field[packing_fraction];
  std::int64_t nflow = 0, outside = 0, example = -1;
  const bool has_inner = !s_.classes.bottom_wall_types.empty(), has_outer = !s_.classes.top_wall_types.empty();
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (role_of(s_.classes, f.type[i]) != flow) continue;
    ++nflow;
    const PolarPosition p = polar_position(g.axis, f.x[i], f.y[i]);
    const double d = f.diameter[i];
    if ((has_inner && p.r < wr.inner_face - d) || (has_outer && p.r > wr.outer_face + d))
      if (outside++ == 0) example = f.id[i];
    const auto v = polar_components({f.vx[i], f.vy[i], f.vz[i]}, p.theta);
    const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    std::array<double, 6> sp{};
    if (stress) sp = polar_stress({f.stress[0][i], f.stress[1][i], f.stress[2][i], f.stress[3][i], f.stress[4][i], f.stress[5][i]}, p.theta);
    const double inv_vol = 1.0 / grain_measure(d, s_.dimension);
    for_cells(p.r, f.z[i], 0.5 * d, [&](int k, double wt) {
      W[k] += wt;
      out.field[mean_diameter][k] += wt * d;
      out.field[grain_count][k] += 1;
      out.field[velocity_x][k] += wt * v[0];
      theta_sum[k] += wt * v[1];
      r_sum[k] += wt * p.r;
      out.field[velocity_z][k] += wt * v[2];
      out.field[velocity_square_mean][k] += wt * v2;
      if (stress)
        for (int a = 0; a < 6; ++a) out.field[stress_contact_xx + a][k] += wt * inv_vol * sp[a];
    });
  }
  out.flow_grains = nflow;
  if (outside > std::max<std::int64_t>(2, nflow / 200))
    throw core::InputError(h.where() + ": " + std::to_string(outside) + " of " + std::to_string(nflow) +
                           " flowing grains lie more than a diameter beyond the cylinders' faces (r = " + core::shortest(wr.inner_face) +
                           " and " + core::shortest(wr.outer_face) + " m; e.g. id " + std::to_string(example) +
                           "): wrong wall or flow types, or another axis");
  for (int k = 0; k < nc; ++k)
    if (W[k] > 0) {
      for (Field q : {mean_diameter, velocity_x, velocity_z, velocity_square_mean}) out.field[q][k] /= W[k];
      out.field[velocity_y][k] = r_sum[k] > 0 ? theta_sum[k] / r_sum[k] : 0.0;
    }
  // the local mean flow, row by row in z: v_r, omega and v_z interpolated in r
  std::vector<std::array<RowInterpolant, 3>> mean(nz);
  for (int iz = 0; iz < nz; ++iz) {
    std::vector<double> w(W.begin() + iz * g.n_r, W.begin() + (iz + 1) * g.n_r);
    for (int c = 0; c < 3; ++c) {
      const auto& src = out.field[velocity_x + c];
      mean[iz][c] = bridged(std::vector<double>(src.begin() + iz * g.n_r, src.begin() + (iz + 1) * g.n_r), w, g.r_min, g.dr);
    }
  }
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (role_of(s_.classes, f.type[i]) != flow) continue;
    const PolarPosition p = polar_position(g.axis, f.x[i], f.y[i]);
    const int iz = rings ? std::clamp(static_cast<int>(std::floor((f.z[i] - g.z_min) / g.dz)), 0, g.n_z - 1) : 0;
    const auto v = polar_components({f.vx[i], f.vy[i], f.vz[i]}, p.theta);
    const double dv[3] = {v[0] - mean[iz][0].at(p.r), v[1] - mean[iz][1].at(p.r) * p.r, v[2] - mean[iz][2].at(p.r)};
    const double dv2 = dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2];
    const double d = f.diameter[i];
    const double m_over_v = f.mass.empty() ? s_.rho_s : f.mass[i] / grain_measure(d, s_.dimension);
    const double kin[6] = {dv[0] * dv[0], dv[1] * dv[1], dv[2] * dv[2], dv[0] * dv[1], dv[0] * dv[2], dv[1] * dv[2]};
    for_cells(p.r, f.z[i], 0.5 * d, [&](int k, double wt) {
      out.field[granular_temperature][k] += wt * dv2;
      for (int a = 0; a < 6; ++a) out.field[stress_kinetic_xx + a][k] -= wt * m_over_v * kin[a];  // Cauchy sign: compressive
    });
  }
  for (int k = 0; k < nc; ++k) {
    const double m = measure(k % g.n_r);
    if (W[k] > 0) out.field[granular_temperature][k] /= W[k];
    for (int a = 0; a < 6; ++a) out.field[stress_contact_xx + a][k] /= m, out.field[stress_kinetic_xx + a][k] /= m;
    W[k] /= m;
  }
  return out;
}

std::optional<SectorImbalance> theta_imbalance(const dump::Frame& f, const CellGrid& grid, const GrainClasses& c) {
  constexpr int sectors = 8;
  std::vector<std::array<int, sectors>> count(static_cast<std::size_t>(grid.n_r), std::array<int, sectors>{});
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!is_flow(c, f.type[i])) continue;
    const double dx = f.x[i] - grid.axis.x0, dy = f.y[i] - grid.axis.y0;
    const int ir = static_cast<int>(std::floor((std::hypot(dx, dy) - grid.r_min) / grid.dr));
    if (ir < 0 || ir >= grid.n_r) continue;
    const double t = std::atan2(dy, dx) + std::numbers::pi;  // 0 .. 2 pi
    const int k = std::min(sectors - 1, static_cast<int>(t / (2 * std::numbers::pi) * sectors));
    ++count[static_cast<std::size_t>(ir)][static_cast<std::size_t>(k)];
  }
  std::optional<SectorImbalance> worst;
  double worst_ratio = 1.0 / 3;
  for (int ir = 0; ir < grid.n_r; ++ir) {
    const auto& n = count[static_cast<std::size_t>(ir)];
    int total = 0;
    for (int v : n) total += v;
    const double mean = static_cast<double>(total) / sectors;
    const int fewest = *std::min_element(n.begin(), n.end());
    const double ratio = fewest / std::max(mean, 1e-300);
    if (ratio < worst_ratio && fewest < mean - 5 * std::sqrt(mean)) worst_ratio = ratio, worst = SectorImbalance{grid.r_mid(ir), fewest, total, mean};
  }
  return worst;
}

}  // namespace ngf::binning

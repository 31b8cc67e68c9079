#include "binning/layers.hpp"

#include <algorithm>
#include <cmath>

#include "binning/geometry.hpp"
#include "core/error.hpp"
#include "core/format.hpp"

namespace ngf::binning {


const char* to_string(Weighting w) { return w == Weighting::slab ? "slab" : "cross-section"; }

namespace {
bool contains(const std::vector<int>& v, int t) { return std::find(v.begin(), v.end(), t) != v.end(); }
bool is_wall(const GrainClasses& c, int t) {
  return contains(c.bottom_wall_types, t) || contains(c.top_wall_types, t) || contains(c.wall_types, t);
}


unsigned char classify_type(const GrainClasses& c, int t, unsigned char flow_role, unsigned char bottom_role,
                            unsigned char top_role, unsigned char ignore_role) {
  if (contains(c.bottom_wall_types, t)) return bottom_role;
  if (contains(c.top_wall_types, t)) return top_role;
  if (c.flow_types.empty() || contains(c.flow_types, t)) return flow_role;
  return ignore_role;
}
}  // namespace

bool is_flow(const GrainClasses& c, int t) {
  return !is_wall(c, t) && (c.flow_types.empty() || contains(c.flow_types, t));
}

bool has_flowing_grains(const GrainClasses& c, const dump::Frame& f) {
  for (std::size_t i = 0; i < f.size(); ++i)
    if (is_flow(c, f.type[i])) return true;
  return false;
}

FrameCarries frame_carries(const GrainClasses& c, const dump::Frame& f, int dimension) {
  FrameCarries k;
  double rho = 0, d = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!is_flow(c, f.type[i])) continue;
    ++k.grains;
    d += f.diameter[i];
    if (!f.mass.empty()) rho += f.mass[i] / grain_measure(f.diameter[i], dimension);
  }
  if (k.grains) {
    k.mean_diameter = d / static_cast<double>(k.grains);
    if (!f.mass.empty()) k.density = rho / static_cast<double>(k.grains);
  }
  return k;
}

Plane find_plane(const dump::Frame& f, int normal_axis, int asked) {
  double largest = 0;
  for (double di : f.diameter) largest = std::max(largest, di);
  const std::array<const std::vector<double>*, 3> v{&f.vx, &f.vy, &f.vz};
  auto still = [&](int a) { return std::all_of(v[a]->begin(), v[a]->end(), [](double x) { return x == 0; }); };
  auto thin = [&](int a) { return f.header.box.length(a) < 2 * largest; };
  // across the layers' normal: the layers would cut the plane into lines
  if (thin(2) && still(2) && f.size() > 1)
    throw core::InputError(f.header.where() + ": the box is " + core::shortest(f.header.box.length(2)) + " thick along " +
                           dump::axis_name(normal_axis) + ", the layers' normal, and no grain moves along it: a 2-D run in the "
                           "plane of the other two axes, whose layers must be normal to one of them (the gradient axis)");
  // an axis no grain moves along is across the plane of a 2-D run if the box is thin there (a LAMMPS
  // 2-D box may be of any thickness: then the run must say so, asked); a thick box where no grain moves
  // along one axis while they move along the other is either, and is refused rather than guessed; a
  // frame with every grain at rest is taken for 3-D unless the run says otherwise
  Plane out;
  for (int a = 0; a < 2; ++a) {
    const double thick = f.header.box.length(a);
    if (still(a) && (thin(a) || asked == 2)) {
      if (out.dimension != 2 || thin(a)) out = Plane{2, a};  // both at rest: the thin one
    } else if (still(a) && !still(1 - a) && asked == 0) {
      throw core::InputError(f.header.where() + ": no grain moves along " + dump::dump_axis_name(normal_axis, a) + " (the box " +
                                 core::shortest(thick) + " thick there) while they move along " + dump::dump_axis_name(normal_axis, 1 - a) +
                                 ": a 2-D run (LAMMPS dimension 2) or a 3-D one, which the data do not tell",
                             core::Remedy::give_dimension);
    } else if (thick <= largest * (1 + 1e-9)) {
      throw core::InputError(f.header.where() + ": the box is " + core::shortest(thick) + " thick along " + dump::dump_axis_name(normal_axis, a) +
                             ", no more than its largest grain (" + core::shortest(largest) +
                             "), and the grains move along it: a monolayer of spheres, neither a 3-D packing nor a 2-D "
                             "one (not supported)");
    }
  }
  if (asked == 3 && out.dimension == 2)
    throw core::InputError(f.header.where() + ": 3-D asked for, but no grain moves along " + dump::dump_axis_name(normal_axis, out.out_of_plane) +
                           " (the box " + core::shortest(f.header.box.length(out.out_of_plane)) + " thick there): a 2-D run");
  if (asked == 2 && out.dimension == 3)
    throw core::InputError(f.header.where() + ": 2-D asked for, but the grains move along every horizontal axis: a 3-D run");
  return out;
}

double free_surface_height(const std::vector<double>& phi, double origin, double w, double skip) {
  const std::size_t n = phi.size();
  double total = 0;
  for (double p : phi) total += p;
  if (!(total > 0)) return origin;
  std::size_t median = 0;
  for (double acc = 0; median < n; ++median) {
    acc += phi[median];
    if (acc >= 0.5 * total) break;
  }
  const std::size_t k0 = std::min(median, static_cast<std::size_t>(std::max(0.0, std::ceil(skip / w - 0.5))));
  double bulk = 0;
  for (std::size_t k = k0; k <= median; ++k) bulk += phi[k];
  bulk /= static_cast<double>(median - k0 + 1);
  const double half = 0.5 * bulk;
  for (std::size_t k = median + 1; k < n; ++k)
    if (phi[k] < half) {
      const double a = phi[k - 1], b = phi[k];
      return origin + (static_cast<double>(k) - 0.5 + (a > b ? (a - half) / (a - b) : 0.0)) * w;
    }
  return origin + static_cast<double>(n) * w;
}

GrainClasses resolve_wall_types(const GrainClasses& c, const dump::Frame& f) {
  GrainClasses out = c;
  out.wall_types.clear();
  double zflow = 0;
  std::size_t nflow = 0;
  for (std::size_t i = 0; i < f.size(); ++i)
    if (is_flow(c, f.type[i])) {
      zflow += f.z[i];
      ++nflow;
    }
  if (nflow == 0) throw core::InputError(f.header.where() + ": no flowing grains in this frame (check the wall and flow types)");
  zflow /= static_cast<double>(nflow);
  // every wall type, whether given as bottom, top or either, is checked against the flow's centre
  enum Side { below_flow, above_flow };
  auto side_of = [&](int t) {
    std::size_t below = 0, above = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.type[i] == t) (f.z[i] < zflow ? below : above)++;
    if (below + above == 0)
      throw core::InputError(f.header.where() + ": wall type " + std::to_string(t) + " has no grains in this frame");
    if (below && above)
      throw core::InputError(f.header.where() + ": wall type " + std::to_string(t) + " straddles the flowing packing (" +
                             std::to_string(below) + " grains below its centre of mass at z = " + core::shortest(zflow) +
                             " m, " + std::to_string(above) + " above): give each wall its own atom type");
    return below ? below_flow : above_flow;
  };
  for (int t : c.wall_types) (side_of(t) == below_flow ? out.bottom_wall_types : out.top_wall_types).push_back(t);
  for (int t : c.bottom_wall_types)
    if (side_of(t) != below_flow)
      throw core::InputError(f.header.where() + ": bottom-wall type " + std::to_string(t) +
                             " lies above the flowing grains' centre of mass at z = " + core::shortest(zflow) +
                             " m: the walls are swapped");
  for (int t : c.top_wall_types)
    if (side_of(t) != above_flow)
      throw core::InputError(f.header.where() + ": top-wall type " + std::to_string(t) +
                             " lies below the flowing grains' centre of mass at z = " + core::shortest(zflow) +
                             " m: the walls are swapped");
  return out;
}

LayerBinner::LayerBinner(BinSettings s) : s_(std::move(s)) {
  if (!(s_.layer_width > 0)) throw core::UsageError("layer width must be positive");
  if (s_.n_layers <= 0) throw core::UsageError("number of layers must be positive");
  if (!s_.classes.wall_types.empty())
    throw core::UsageError("wall types not yet told apart into bottom and top (resolve_wall_types)");
  if (s_.flat_walls && !(s_.flat_walls->at(0) < s_.flat_walls->at(1)))
    throw core::UsageError("flat walls: the bottom wall must lie below the top wall");
  for (int t = 0; t < 256; ++t) type_role_[t] = classify_type(s_.classes, t, flow, bottom, top, ignore);
}

LayerBinner::Role LayerBinner::role(const dump::Frame& f, std::size_t i) const {
  const int t = f.type[i];
  const unsigned char r = (t >= 0 && t < 256) ? type_role_[t] : classify_type(s_.classes, t, flow, bottom, top, ignore);
  return static_cast<Role>(r);
}

LayerBinner::WallHeights LayerBinner::wall_heights(const dump::Frame& f) const {
  if (s_.flat_walls) {
    const auto [lo, hi] = *s_.flat_walls;
    return WallHeights{lo, hi, lo, hi};
  }
  // the grains' surface heights facing the flow (bottom: z + R, top: R - z, so that larger is nearer);
  // two passes over the frame, no per-frame storage: sums, counts and the outermost, then the face
  struct Side {
    double sum = 0, diam = 0, outer = -1e300, face_sum = 0;
    std::size_t n = 0, face_n = 0;
  } b, t;
  auto height = [&](std::size_t i, Role r) {
    return r == bottom ? f.z[i] + 0.5 * f.diameter[i] : 0.5 * f.diameter[i] - f.z[i];
  };
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Role r = role(f, i);
    if (r != bottom && r != top) continue;
    Side& w = r == bottom ? b : t;
    const double e = height(i, r);
    w.sum += e;
    w.diam += f.diameter[i];
    w.outer = std::max(w.outer, e);
    ++w.n;
  }
  if (s_.origin == Origin::bottom_wall && b.n == 0)
    throw core::InputError(f.header.where() +
                               ": no bottom-wall grains in this frame (the wall types are not known, or wrong)",
                           core::Remedy::give_wall_types);
  // the face: the mean over the grains within one mean wall-grain diameter of the outermost one
  for (std::size_t i = 0; i < f.size(); ++i) {
    const Role r = role(f, i);
    if (r != bottom && r != top) continue;
    Side& w = r == bottom ? b : t;
    const double e = height(i, r);
    if (e >= w.outer - w.diam / static_cast<double>(w.n)) {
      w.face_sum += e;
      ++w.face_n;
    }
  }
  WallHeights w;
  w.bottom = w.bottom_face = f.header.box.lo[2];
  w.top = w.top_face = f.header.box.hi[2];
  if (b.n) {
    w.bottom = b.sum / static_cast<double>(b.n);
    w.bottom_face = b.face_sum / static_cast<double>(b.face_n);
  }
  if (t.n) {
    w.top = -t.sum / static_cast<double>(t.n);
    w.top_face = -t.face_sum / static_cast<double>(t.face_n);
  }
  return w;
}

LayerFrame LayerBinner::bin(const dump::Frame& f) const {
  const dump::FrameHeader& h = f.header;
  const int n = s_.n_layers;
  const double w = s_.layer_width;
  const bool two_d = s_.plane.dimension == 2;
  // the layer's cross-section: an area in 3-D, the in-plane length in 2-D
  const double area = two_d ? h.box.length(1 - s_.plane.out_of_plane) : h.box.length(0) * h.box.length(1);
  LayerFrame out;
  out.timestep = h.timestep;
  if (h.has_time) {
    out.time = h.time;
  } else if (s_.dt > 0) {
    out.time = static_cast<double>(h.timestep) * s_.dt;
  } else {
    throw core::InputError(h.where() + ": the dump has no ITEM: TIME and no time step is known",
                           core::Remedy::give_time_step);
  }
  const WallHeights wh = wall_heights(f);
  out.wall_bottom_z = wh.bottom;
  out.wall_top_z = wh.top;
  out.wall_bottom_face_z = wh.bottom_face;
  out.wall_top_face_z = wh.top_face;
  const double z0 = s_.origin == Origin::bottom_wall ? out.wall_bottom_z : h.box.lo[2];
  out.origin_z = z0;
  for (auto& v : out.field) v.assign(n, 0.0);
  auto& W = out.field[packing_fraction];  // sum of weights (m^2) until normalised
  auto& Wd = out.field[mean_diameter];
  auto& count = out.field[grain_count];
  auto& Vx = out.field[velocity_x];
  auto& Vy = out.field[velocity_y];
  auto& Vz = out.field[velocity_z];
  auto& V2 = out.field[velocity_square_mean];
  const bool cross = s_.weighting == Weighting::cross_section;
  const bool stress = s_.stress && !f.stress[0].empty();
  if (s_.stress && !stress) throw core::InputError(h.where() + ": the dump has no per-atom stress columns");

  // Calls fn(k, weight) for each layer k the grain reaches, weight in m^2 (2-D: m).
  auto for_layers = [&](double zc, double R, auto&& fn) {
    const double rel = zc - z0;
    int k0 = static_cast<int>(std::floor((rel - R) / w));
    int k1 = static_cast<int>(std::floor((rel + R) / w));
    k0 = std::max(k0, 0);
    k1 = std::min(k1, n - 1);
    for (int k = k0; k <= k1; ++k) {
      double wt;
      const double mid = z0 + (k + 0.5) * w - zc;
      if (two_d) wt = cross ? chord_length(R, mid) : disk_strip_area(R, zc, z0 + k * w, z0 + (k + 1) * w) / w;
      else wt = cross ? cross_section_area(R, mid) : sphere_slab_volume(R, zc, z0 + k * w, z0 + (k + 1) * w) / w;
      if (wt > 0) fn(k, wt);
    }
  };

  if (wh.bottom_face >= wh.top_face)
    throw core::InputError(h.where() + ": the bottom wall's face (z = " + core::shortest(wh.bottom_face) +
                           " m) is not below the top wall's (z = " + core::shortest(wh.top_face) + " m): walls swapped?");
  // flowing grains more than their own diameter beyond a wall's face: wrong wall types, or a leak
  const bool has_bottom = s_.flat_walls || !s_.classes.bottom_wall_types.empty();
  const bool has_top = s_.flat_walls || !s_.classes.top_wall_types.empty();
  std::int64_t nflow = 0, outside = 0, example = -1;
  double example_z = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (role(f, i) != flow) continue;
    ++nflow;
    if ((has_bottom && f.z[i] < wh.bottom_face - f.diameter[i]) || (has_top && f.z[i] > wh.top_face + f.diameter[i])) {
      if (outside++ == 0) {
        example = f.id[i];
        example_z = f.z[i];
      }
    }
    const double R = 0.5 * f.diameter[i];
    const double d = f.diameter[i];
    const double vxi = f.vx[i], vyi = f.vy[i], vzi = f.vz[i];
    const double v2i = vxi * vxi + vyi * vyi + vzi * vzi;
    const double inv_vol = 1.0 / grain_measure(d, s_.plane.dimension);
    for_layers(f.z[i], R, [&](int k, double wt) {
      W[k] += wt;
      Wd[k] += wt * d;
      count[k] += 1;
      Vx[k] += wt * vxi;
      Vy[k] += wt * vyi;
      Vz[k] += wt * vzi;
      V2[k] += wt * v2i;
      if (stress) {
        const double c = wt * inv_vol;
        for (int a = 0; a < 6; ++a) out.field[stress_contact_xx + a][k] += c * f.stress[a][i];
      }
    });
  }
  out.flow_grains = nflow;
  // a grain or two that slipped through a wall is tolerated (our decks reflect them at the box bounds)
  if (outside > std::max<std::int64_t>(2, nflow / 200))
    throw core::InputError(h.where() + ": " + std::to_string(outside) + " of " + std::to_string(nflow) +
                           " flowing grains lie more than a diameter outside the walls (faces at z = " +
                           core::shortest(wh.bottom_face) + " and " + core::shortest(wh.top_face) + " m; e.g. id " +
                           std::to_string(example) + " at z = " + core::shortest(example_z) +
                           " m): wrong wall or flow types, or walls at other heights");
  for (int k = 0; k < n; ++k) {
    if (W[k] > 0) {
      Wd[k] /= W[k];
      Vx[k] /= W[k];
      Vy[k] /= W[k];
      Vz[k] /= W[k];
      V2[k] /= W[k];
    }
  }
  // Mean velocity interpolated between layer centres; empty layers are bridged linearly between
  // their occupied neighbours, and heights beyond the outer occupied centres take the end value.
  std::vector<int> occupied;
  occupied.reserve(n);
  for (int k = 0; k < n; ++k)
    if (W[k] > 0) occupied.push_back(k);
  std::array<std::vector<double>, 3> vm;
  for (auto& v : vm) v.assign(n, 0.0);
  if (!occupied.empty()) {
    const std::array<const std::vector<double>*, 3> src{&Vx, &Vy, &Vz};
    for (int c = 0; c < 3; ++c) {
      const auto& s = *src[c];
      for (int k = 0; k <= occupied.front(); ++k) vm[c][k] = s[occupied.front()];
      for (int k = occupied.back(); k < n; ++k) vm[c][k] = s[occupied.back()];
      for (std::size_t j = 0; j + 1 < occupied.size(); ++j) {
        const int a = occupied[j], b = occupied[j + 1];
        for (int k = a; k <= b; ++k) vm[c][k] = s[a] + (s[b] - s[a]) * (k - a) / static_cast<double>(b - a);
      }
    }
  }
  // Interpolated mean velocity at height zc (all three components at once).
  auto mean_velocity_at = [&](double zc) -> std::array<double, 3> {
    const double t = (zc - z0) / w - 0.5;  // in layer-centre units
    int k = 0;
    double a = 0;
    if (t >= n - 1) {
      k = n - 1;
    } else if (t > 0) {
      k = static_cast<int>(t);
      a = t - k;
    }
    const int k1 = std::min(k + 1, n - 1);
    return {vm[0][k] + a * (vm[0][k1] - vm[0][k]), vm[1][k] + a * (vm[1][k1] - vm[1][k]),
            vm[2][k] + a * (vm[2][k1] - vm[2][k])};
  };

  auto& T = out.field[granular_temperature];
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (role(f, i) != flow) continue;
    const double zc = f.z[i];
    const double d = f.diameter[i];
    const auto vmean = mean_velocity_at(zc);
    const double dvx = f.vx[i] - vmean[0];
    const double dvy = f.vy[i] - vmean[1];
    const double dvz = f.vz[i] - vmean[2];
    const double dv2 = dvx * dvx + dvy * dvy + dvz * dvz;
    // mass per volume (2-D: per area): rho_s when the dump has no mass column
    const double m_over_v = f.mass.empty() ? s_.rho_s : f.mass[i] / grain_measure(d, s_.plane.dimension);
    const double kin[6] = {dvx * dvx, dvy * dvy, dvz * dvz, dvx * dvy, dvx * dvz, dvy * dvz};
    for_layers(zc, 0.5 * d, [&](int k, double wt) {
      T[k] += wt * dv2;
      const double c = -wt * m_over_v;  // Cauchy sign: kinetic stress is compressive
      for (int a = 0; a < 6; ++a) out.field[stress_kinetic_xx + a][k] += c * kin[a];
    });
  }
  for (int k = 0; k < n; ++k) {
    if (W[k] > 0) T[k] /= W[k];
    for (int a = 0; a < 6; ++a) {
      out.field[stress_contact_xx + a][k] /= area;
      out.field[stress_kinetic_xx + a][k] /= area;
    }
    W[k] /= area;  // packing fraction
  }
  if (s_.free_surface_skip > 0) out.free_surface_z = free_surface_height(W, z0, w, s_.free_surface_skip);
  return out;
}

}  // namespace ngf::binning

#include "io/layer_reader.hpp"
#include "io/metadata_keys.hpp"

#include <hdf5.h>

#include <algorithm>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/error.hpp"
#include "core/number.hpp"
#include "io/hdf5_util.hpp"
#include "io/table.hpp"

namespace ngf::io {

LayerGeometry LayerSeries::geometry() const {
  const std::string* g = attributes.find(key::geometry);
  return g && *g == geometry_cylindrical ? LayerGeometry::cylindrical : LayerGeometry::planar;
}

namespace {

const std::string hdf5_signature("\x89HDF\r\n\x1a\n", 8);

bool is_hdf5(const std::string& path) {
  if (path == "-") return false;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;  // the TSV path reports the error
  char m[8] = {};
  const std::size_t n = std::fread(m, 1, 8, f);
  std::fclose(f);
  return n == 8 && std::string(m, 8) == hdf5_signature;
}

void fill_origin(LayerSeries& s) {
  if (s.geometry() == LayerGeometry::cylindrical) {  // shells: a fixed inner radius
    s.origin_z.assign(s.frames(), s.attributes.number(io::key::grid_r_min_m));
    return;
  }
  const std::string* o = s.attributes.find(io::key::grid_origin);
  const bool box = o && o->rfind("box", 0) == 0;
  s.origin_z = box ? std::vector<double>(s.frames(), s.attributes.number(io::key::box_z_lo_m)) : s.wall_bottom_z;
}

LayerSeries from_table(const Table& t) {
  LayerSeries s;
  s.source = t.source;
  s.attributes = t.meta;
  const std::string* fmt = t.meta.find("format");
  if (!fmt || fmt->rfind("ngf-layers-tsv", 0) != 0)
    throw core::InputError(t.source + ": not ngf-bin layer data (no '# format = ngf-layers-tsv' line)");
  s.layer_width = t.meta.number(io::key::layer_width_m);
  const double nl = t.meta.number(io::key::n_layers);
  if (!(nl >= 1 && nl <= 1e6 && nl == std::floor(nl)))
    throw core::InputError(t.source + ": n_layers = " + t.meta.text(io::key::n_layers) + " is not a layer count");
  s.n_layers = static_cast<int>(nl);
  if (!(s.layer_width > 0)) throw core::InputError(t.source + ": layer_width_m must be positive");
  const auto& frame = t.column("frame");
  const auto& layer = t.column("layer");
  const auto& ts = t.column("timestep");
  const auto& tm = t.column("time");
  const auto& zb = t.column("wall_bottom_z");
  const auto& zt = t.column("wall_top_z");
  const int cfb = t.find_column("wall_bottom_face_z"), cft = t.find_column("wall_top_face_z");
  const int cfs = t.find_column("free_surface_z");
  const auto& ng = t.column("flow_grains");
  const std::size_t n = static_cast<std::size_t>(s.n_layers);
  if (t.rows() % n != 0)
    throw core::InputError(t.source + ": " + std::to_string(t.rows()) + " rows is not a whole number of frames of " +
                           std::to_string(n) + " layers (truncated?)");
  const std::size_t nf = t.rows() / n;
  std::array<int, field_count> col;
  const auto& names = field_info_for(s.geometry());
  for (int f = 0; f < field_count; ++f) col[f] = t.find_column(names[f].name);
  for (int f = 0; f < field_count; ++f)
    if (col[f] >= 0) s.field[f].resize(nf * n);
  for (std::size_t i = 0; i < nf; ++i) {
    const std::size_t r0 = i * n;
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t r = r0 + k;
      if (layer[r] != static_cast<double>(k) || frame[r] != frame[r0] || ts[r] != ts[r0])
        throw core::InputError(t.where(r) + ": expected layer " + std::to_string(k) + " of the frame starting at line " +
                               std::to_string(t.row_line[r0]));
      for (int f = 0; f < field_count; ++f)
        if (col[f] >= 0) s.field[f][r] = t.data[col[f]][r];
    }
    s.timestep.push_back(static_cast<std::int64_t>(ts[r0]));
    s.flow_grains.push_back(static_cast<std::int64_t>(ng[r0]));
    s.time.push_back(tm[r0]);
    s.wall_bottom_z.push_back(zb[r0]);
    s.wall_top_z.push_back(zt[r0]);
    if (cfb >= 0 && cft >= 0) {
      s.wall_bottom_face_z.push_back(t.data[cfb][r0]);
      s.wall_top_face_z.push_back(t.data[cft][r0]);
    }
    if (cfs >= 0) s.free_surface_z.push_back(t.data[cfs][r0]);
  }
  fill_origin(s);
  return s;
}

// ---------------------------------------------------------------- HDF5
std::string read_attr_string(const char* name, hid_t a) {
  h5::Handle type(h5::check(H5Aget_type(a), std::string("type of ") + name), H5Tclose);
  if (H5Tget_class(type) == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      char* p = nullptr;
      h5::Handle mt(H5Tget_native_type(type, H5T_DIR_ASCEND), H5Tclose);
      h5::check(H5Aread(a, mt, &p), std::string("read ") + name);
      std::string s = p ? p : "";
      H5free_memory(p);
      return s;
    }
    const std::size_t n = H5Tget_size(type);
    std::string s(n, '\0');
    h5::check(H5Aread(a, type, s.data()), std::string("read ") + name);
    s.resize(std::strlen(s.c_str()));
    return s;
  }
  double x = 0;
  h5::check(H5Aread(a, H5T_NATIVE_DOUBLE, &x), std::string("read ") + name);
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

herr_t collect_attr(hid_t obj, const char* name, const H5A_info_t*, void* op) {
  auto* out = static_cast<Header*>(op);
  h5::Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (a.id < 0) return -1;
  out->set(name, read_attr_string(name, a));
  return 0;
}

template <class T>
std::vector<T> read_dataset(hid_t file, const std::string& name, hid_t type, std::size_t expect, const std::string& src,
                            bool optional = false) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) {
    if (optional) return {};
    throw core::InputError(src + ": no dataset /" + name + " (not written by ngf-bin?)");
  }
  h5::Handle ds(h5::check(H5Dopen2(file, name.c_str(), H5P_DEFAULT), "open " + name), H5Dclose);
  h5::Handle sp(h5::check(H5Dget_space(ds), "space of " + name), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(sp);
  if (n < 0 || static_cast<std::size_t>(n) != expect)
    throw core::InputError(src + ": /" + name + " has " + std::to_string(n) + " values, expected " +
                           std::to_string(expect));
  std::vector<T> v(expect);
  if (expect) h5::check(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read " + name);
  return v;
}

LayerSeries from_hdf5(hid_t f, const std::string& path) {
  LayerSeries s;
  s.source = path;
  hsize_t idx = 0;
  if (H5Aiterate2(f, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attr, &s.attributes) < 0)
    throw core::InputError(path + ": cannot read the file's attributes");
  const std::string* fmt = s.attributes.find("format");
  if (!fmt || *fmt != "ngf-layers") throw core::InputError(path + ": not ngf-bin layer data (format attribute)");
  // provenance attributes are the writer's own, not the flow's
  s.attributes.remove_if([](const std::string& k) {
    return k == "provenance" || k == "command" || k == "tool" || k == "format" || k == "format_version";
  });
  s.layer_width = s.attributes.number(io::key::layer_width_m);
  const double nl = s.attributes.number(io::key::n_layers);
  if (!(nl >= 1 && nl <= 1e6 && nl == std::floor(nl))) throw core::InputError(path + ": n_layers is not a layer count");
  if (!(s.layer_width > 0)) throw core::InputError(path + ": layer_width_m must be positive");
  s.n_layers = static_cast<int>(nl);
  h5::Handle ds(H5Dopen2(f, "frames/timestep", H5P_DEFAULT), H5Dclose);
  if (ds.id < 0) throw core::InputError(path + ": no dataset /frames/timestep");
  h5::Handle sp(h5::check(H5Dget_space(ds), "space"), H5Sclose);
  const std::size_t nf = static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp));
  s.timestep = read_dataset<std::int64_t>(f, "frames/timestep", H5T_NATIVE_INT64, nf, path);
  s.flow_grains = read_dataset<std::int64_t>(f, "frames/flow_grains", H5T_NATIVE_INT64, nf, path);
  s.time = read_dataset<double>(f, "frames/time", H5T_NATIVE_DOUBLE, nf, path);
  s.wall_bottom_z = read_dataset<double>(f, "frames/wall_bottom_z", H5T_NATIVE_DOUBLE, nf, path);
  s.wall_top_z = read_dataset<double>(f, "frames/wall_top_z", H5T_NATIVE_DOUBLE, nf, path);
  s.origin_z = read_dataset<double>(f, "frames/origin_z", H5T_NATIVE_DOUBLE, nf, path);
  s.wall_bottom_face_z = read_dataset<double>(f, "frames/wall_bottom_face_z", H5T_NATIVE_DOUBLE, nf, path, true);
  s.wall_top_face_z = read_dataset<double>(f, "frames/wall_top_face_z", H5T_NATIVE_DOUBLE, nf, path, true);
  if (s.wall_bottom_face_z.empty() != s.wall_top_face_z.empty())
    throw core::InputError(path + ": one of frames/wall_bottom_face_z and frames/wall_top_face_z is missing");
  s.free_surface_z = read_dataset<double>(f, "frames/free_surface_z", H5T_NATIVE_DOUBLE, nf, path, true);
  for (int k = 0; k < field_count; ++k)
    s.field[k] = read_dataset<double>(f, std::string("layers/") + field_info_for(s.geometry())[k].name, H5T_NATIVE_DOUBLE,
                                      nf * s.n_layers, path, /*optional=*/true);
  return s;
}

LayerSeries from_hdf5_file(const std::string& path) {
  h5::silence_errors();
  h5::Handle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (f.id < 0) throw core::InputError(path + ": cannot open as HDF5 (damaged or truncated?)");
  return from_hdf5(f, path);
}

// An HDF5 file held in memory (from a pipe): the core driver opens the image without a file.
LayerSeries from_hdf5_image(std::string image, const std::string& name) {
  h5::silence_errors();
  h5::Handle fapl(h5::check(H5Pcreate(H5P_FILE_ACCESS), "file access list"), H5Pclose);
  h5::check(H5Pset_fapl_core(fapl, 1 << 20, 0), "core driver");
  h5::check(H5Pset_file_image(fapl, image.data(), image.size()), "file image");
  h5::Handle f(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose);
  if (f.id < 0) throw core::InputError(name + ": cannot open as HDF5 (damaged or truncated?)");
  return from_hdf5(f, name);
}

}  // namespace

namespace {
LayerSeries checked(LayerSeries s);  // refuses non-finite values
}  // namespace

// HDF5 or the TSV stream, told apart by the first bytes (after gzip or zstd, as for files); HDF5 from a
// pipe is read into memory (up to 4 GiB) and opened as an image.
LayerSeries read_layer_series(ByteSource& raw) {
  PeekedSource src(raw);
  if (src.peek(8) == hdf5_signature)
    return checked(from_hdf5_image(read_all(src, std::size_t{4} << 30, "layer data"), src.name()));
  return checked(from_table(read_table(src)));
}

LayerSeries read_layer_series(const std::string& path) {
  if (path == "-") {
    auto src = open_source(path);
    return read_layer_series(*src);
  }
  return checked(is_hdf5(path) ? from_hdf5_file(path) : from_table(read_table(path)));
}


void LayerSeries::append_frame(const LayerSeries& from, std::size_t i) {
  timestep.push_back(from.timestep[i]);
  flow_grains.push_back(from.flow_grains[i]);
  time.push_back(from.time[i]);
  wall_bottom_z.push_back(from.wall_bottom_z[i]);
  wall_top_z.push_back(from.wall_top_z[i]);
  origin_z.push_back(from.origin_z[i]);
  if (from.has_wall_faces()) {
    wall_bottom_face_z.push_back(from.wall_bottom_face_z[i]);
    wall_top_face_z.push_back(from.wall_top_face_z[i]);
  }
  if (from.has_free_surface()) free_surface_z.push_back(from.free_surface_z[i]);
  const std::size_t L = static_cast<std::size_t>(from.n_layers);
  for (std::size_t f = 0; f < from.field.size(); ++f)
    if (!from.field[f].empty())
      field[f].insert(field[f].end(), from.field[f].begin() + static_cast<std::ptrdiff_t>(i * L),
                      from.field[f].begin() + static_cast<std::ptrdiff_t>((i + 1) * L));
}

namespace {
// the frame interval of a series in timesteps: its metadata's, else the smallest spacing of its frames
std::int64_t frame_interval(const LayerSeries& s) {
  if (const std::string* v = s.attributes.find(key::dump_interval_steps))
    if (const auto x = core::to_number(*v); x && *x > 0) return static_cast<std::int64_t>(*x);
  std::int64_t m = 0;
  for (std::size_t i = 1; i < s.frames(); ++i)
    if (const auto d = s.timestep[i] - s.timestep[i - 1]; d > 0 && (m == 0 || d < m)) m = d;
  return m;
}
}  // namespace

LayerSeries merge_layer_series(std::vector<LayerSeries> parts, bool allow_gaps) {
  if (parts.empty()) throw core::UsageError("no layer data given");
  if (parts.size() == 1) return std::move(parts.front());
  const LayerSeries& a = parts.front();
  auto same = [&](const LayerSeries& b, const char* key) {
    const std::string *x = a.attributes.find(key), *y = b.attributes.find(key);
    return (!x && !y) || (x && y && *x == *y);
  };
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const LayerSeries& b = parts[p];
    if (!same(b, key::flow))
      throw core::InputError(b.source + ": flow '" + (b.attributes.find(io::key::flow) ? *b.attributes.find(io::key::flow) : "?") +
                             "' differs from " + a.source + " ('" + (a.attributes.find(io::key::flow) ? *a.attributes.find(io::key::flow) : "?") +
                             "'): parts of different flows");
    if (b.n_layers != a.n_layers || std::abs(b.layer_width - a.layer_width) > 1e-12 * a.layer_width ||
        !same(b, key::grid_origin) || !same(b, key::weighting))
      throw core::InputError(b.source + ": layer grid (" + std::to_string(b.n_layers) + " layers of " +
                             std::to_string(b.layer_width) + " m, origin and weighting) differs from " + a.source);
    if (b.has_wall_faces() != a.has_wall_faces())
      throw core::InputError(b.source + ": wall faces present in one part only (layer data of another ngf-bin version)");
    for (int f = 0; f < field_count; ++f)
      if (b.has(static_cast<Field>(f)) != a.has(static_cast<Field>(f)))
        throw core::InputError(b.source + ": field " + field_info_for(a.geometry())[f].name + " present in one part only");
  }
  std::sort(parts.begin(), parts.end(), [](const LayerSeries& x, const LayerSeries& y) {
    return (x.frames() ? x.timestep.front() : 0) < (y.frames() ? y.timestep.front() : 0);
  });
  // a part missing between two others: the series is not continuous
  std::string gaps;
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const LayerSeries &x = parts[p - 1], &y = parts[p];
    if (!x.frames() || !y.frames()) continue;
    const std::int64_t step = std::max(frame_interval(x), frame_interval(y));
    const std::int64_t jump = y.timestep.front() - x.timestep.back();
    if (step > 0 && 2 * jump > 3 * step) {
      const std::string what = y.source + " starts at timestep " + std::to_string(y.timestep.front()) + ", " +
                               std::to_string(jump / step - 1) + " frames after " + x.source + " ended (timestep " +
                               std::to_string(x.timestep.back()) + ", frames every " + std::to_string(step) + " steps)";
      if (!allow_gaps)
        throw core::InputError(what + ": a part is missing between them; the window would not be continuous",
                               core::Remedy::allow_gaps);
      gaps += (gaps.empty() ? "" : "; ") + what;
    }
  }
  LayerSeries out;
  out.source = parts.front().source;
  for (std::size_t p = 1; p < parts.size(); ++p) out.source += "+" + parts[p].source;
  out.attributes = parts.front().attributes;
  if (!gaps.empty()) out.attributes.set("gaps", gaps + " (averaged across, as asked)");
  out.layer_width = parts.front().layer_width;
  out.n_layers = parts.front().n_layers;
  for (const LayerSeries& s : parts) {
    for (std::size_t i = 0; i < s.frames(); ++i) {
      if (!out.timestep.empty() && s.timestep[i] <= out.timestep.back()) {
        if (s.timestep[i] == out.timestep.back() && i == 0) continue;  // repeated boundary frame
        throw core::InputError(s.source + ": frame " + std::to_string(i) + " (timestep " +
                               std::to_string(s.timestep[i]) + ") overlaps the previous part (last timestep " +
                               std::to_string(out.timestep.back()) + ")");
      }
      out.append_frame(s, i);
    }
  }
  return out;
}

namespace {
LayerSeries checked(LayerSeries s) {
  for (std::size_t i = 0; i < s.frames(); ++i)
    if (!std::isfinite(s.time[i]) || !std::isfinite(s.wall_bottom_z[i]) || !std::isfinite(s.wall_top_z[i]))
      throw core::InputError(s.source + ": frame " + std::to_string(i) + " (timestep " + std::to_string(s.timestep[i]) +
                             "): non-finite time or wall height");
  for (int f = 0; f < field_count; ++f)
    for (std::size_t j = 0; j < s.field[f].size(); ++j)
      if (!std::isfinite(s.field[f][j]))
        throw core::InputError(s.source + ": frame " + std::to_string(j / s.n_layers) + " layer " +
                               std::to_string(j % s.n_layers) + ": " + field_info_for(s.geometry())[f].name + " is not finite");
  return s;
}
}  // namespace

}  // namespace ngf::io

#include "io/layer_writer.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_util.hpp"

namespace ngf::io {

namespace {


bool ends_with(const std::string& s, const std::string& suf) {
  return s.size() >= suf.size() && s.compare(s.size() - suf.size(), suf.size(), suf) == 0;
}

// ---------------------------------------------------------------- TSV
class TsvWriter final : public LayerWriter {
 public:
  TsvWriter(const std::string& path, const LayerFileHeader& h) : header_(h) {
    if (path == "-") {
      fp_ = stdout;
    } else {
      file_ = std::make_unique<AtomicFile>(path);
      fp_ = std::fopen(file_->temp_path().c_str(), "w");
      if (!fp_) throw core::IoError(path + ": cannot create output: " + std::strerror(errno));
    }
    std::string s = h.provenance.header();
    s += "# format = ngf-layers-tsv 1\n";
    for (const auto& [k, v] : h.attributes) s += "# " + k + " = " + v + "\n";
    s += "#frame\ttimestep\ttime[s]\twall_bottom_z[m]\twall_top_z[m]\twall_bottom_face_z[m]\twall_top_face_z[m]"
         "\tflow_grains\tlayer\tz[m]";
    for (const auto& f : field_info) s += std::string("\t") + f.name + "[" + f.unit + "]";
    s += "\n";
    put(s);
  }
  ~TsvWriter() override {
    if (fp_ && fp_ != stdout) std::fclose(fp_);
  }

  void write(const LayerFrame& fr) override {
    line_.clear();
    for (int k = 0; k < header_.n_layers; ++k) {
      num(frame_);
      num(fr.timestep);
      num(fr.time);
      num(fr.wall_bottom_z);
      num(fr.wall_top_z);
      num(fr.wall_bottom_face_z);
      num(fr.wall_top_face_z);
      num(fr.flow_grains);
      num(static_cast<std::int64_t>(k));
      num((k + 0.5) * header_.layer_width);
      for (int f = 0; f < field_count; ++f) num(fr.field[f][k]);
      line_.back() = '\n';
    }
    put(line_);
    ++frame_;
  }

  void close() override {
    if (std::fflush(fp_) != 0) throw core::IoError("cannot write output: " + std::string(std::strerror(errno)));
    if (file_) {
      if (std::fclose(fp_) != 0) {
        fp_ = nullptr;
        throw core::IoError(file_->final_path() + ": write failed");
      }
      fp_ = nullptr;
      file_->commit();
    }
  }

 private:
  void put(const std::string& s) {
    if (std::fwrite(s.data(), 1, s.size(), fp_) != s.size())
      throw core::IoError("cannot write output: " + std::string(std::strerror(errno)));
  }
  template <class T>
  void num(T v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    line_.append(buf, r.ptr);
    line_ += '\t';
  }

  LayerFileHeader header_;
  std::unique_ptr<AtomicFile> file_;
  std::FILE* fp_ = nullptr;
  std::string line_;
  std::int64_t frame_ = 0;
};

// ---------------------------------------------------------------- HDF5
using H5Handle = h5::Handle;
using h5::check;

void attr_text(hid_t obj, const std::string& key, const std::string& value) {
  H5Handle type(check(H5Tcopy(H5T_C_S1), "type"), H5Tclose);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  H5Tset_cset(type, H5T_CSET_UTF8);
  H5Handle space(check(H5Screate(H5S_SCALAR), "space"), H5Sclose);
  H5Handle a(check(H5Acreate2(obj, key.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + key), H5Aclose);
  const char* s = value.empty() ? "" : value.c_str();
  check(H5Awrite(a, type, s), "attribute write");
}

void attr_number(hid_t obj, const std::string& key, double value) {
  H5Handle space(check(H5Screate(H5S_SCALAR), "space"), H5Sclose);
  H5Handle a(check(H5Acreate2(obj, key.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + key),
             H5Aclose);
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, &value), "attribute write");
}

class Hdf5Writer final : public LayerWriter {
 public:
  static constexpr hsize_t kChunkFrames = 64;

  Hdf5Writer(const std::string& path, const LayerFileHeader& h) : header_(h), file_(path) {
    h5::silence_errors();
    // the HDF5 1.10 file format: compact chunk indexes and attribute storage (a 23-frame part of a long
    // chain: 269 KB with the default, 1.8 format; readers need HDF5 >= 1.10)
    H5Handle fapl(check(H5Pcreate(H5P_FILE_ACCESS), "file access plist"), H5Pclose);
    check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V110, H5F_LIBVER_V110), "file format version");
    f_ = H5Handle(check(H5Fcreate(file_.temp_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "create " + path),
                  H5Fclose);
    attr_text(f_, "format", "ngf-layers");
    attr_number(f_, "format_version", 1);
    attr_text(f_, "tool", h.provenance.tool);
    attr_text(f_, "provenance", h.provenance.header());
    attr_text(f_, "command", h.provenance.command_line);
    for (const auto& [k, v] : h.attributes) {
      double x;
      auto r = std::from_chars(v.data(), v.data() + v.size(), x);
      if (!v.empty() && r.ec == std::errc() && r.ptr == v.data() + v.size())
        attr_number(f_, k, x);
      else
        attr_text(f_, k, v);
    }
    H5Handle gf(check(H5Gcreate2(f_, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group frames"), H5Gclose);
    H5Handle gl(check(H5Gcreate2(f_, "layers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group layers"), H5Gclose);
    const hsize_t n = static_cast<hsize_t>(h.n_layers);
    {  // layer centres above the grid origin
      std::vector<double> z(n);
      for (hsize_t k = 0; k < n; ++k) z[k] = (k + 0.5) * h.layer_width;
      H5Handle sp(check(H5Screate_simple(1, &n, nullptr), "space"), H5Sclose);
      H5Handle ds(check(H5Dcreate2(gl, "z", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "z"),
                  H5Dclose);
      check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, z.data()), "write z");
      attr_text(ds, "unit", "m");
      attr_text(ds, "description", "layer centre height above the grid origin (frames/origin_z)");
    }
    // order as in flush()
    frame_ds_.push_back(make(gf, "timestep", 1, H5T_NATIVE_INT64, "1"));
    frame_ds_.push_back(make(gf, "flow_grains", 1, H5T_NATIVE_INT64, "1"));
    frame_ds_.push_back(make(gf, "time", 1, H5T_NATIVE_DOUBLE, "s"));
    frame_ds_.push_back(make(gf, "wall_bottom_z", 1, H5T_NATIVE_DOUBLE, "m"));
    frame_ds_.push_back(make(gf, "wall_top_z", 1, H5T_NATIVE_DOUBLE, "m"));
    frame_ds_.push_back(make(gf, "origin_z", 1, H5T_NATIVE_DOUBLE, "m"));
    frame_ds_.push_back(make(gf, "wall_bottom_face_z", 1, H5T_NATIVE_DOUBLE, "m"));
    frame_ds_.push_back(make(gf, "wall_top_face_z", 1, H5T_NATIVE_DOUBLE, "m"));
    for (const auto& fi : field_info) field_ds_.push_back(make(gl, fi.name, 2, H5T_NATIVE_DOUBLE, fi.unit));
    buf_fields_.resize(field_count);
  }

  void write(const LayerFrame& fr) override {
    buf_ts_.push_back(fr.timestep);
    buf_ng_.push_back(fr.flow_grains);
    buf_time_.push_back(fr.time);
    buf_zb_.push_back(fr.wall_bottom_z);
    buf_zt_.push_back(fr.wall_top_z);
    buf_z0_.push_back(fr.origin_z);
    buf_fb_.push_back(fr.wall_bottom_face_z);
    buf_ft_.push_back(fr.wall_top_face_z);
    for (int f = 0; f < field_count; ++f)
      buf_fields_[f].insert(buf_fields_[f].end(), fr.field[f].begin(), fr.field[f].end());
    if (buf_ts_.size() == kChunkFrames) flush();
  }

  void close() override {
    flush();
    frame_ds_.clear();
    field_ds_.clear();
    if (H5Fclose(f_.id) < 0) throw core::IoError(file_.final_path() + ": HDF5 close failed");
    f_.id = -1;
    file_.commit();
  }

 private:
  H5Handle make(hid_t group, const char* name, int rank, hid_t type, const char* unit) {
    hsize_t dims[2] = {0, static_cast<hsize_t>(header_.n_layers)};
    hsize_t maxd[2] = {H5S_UNLIMITED, static_cast<hsize_t>(header_.n_layers)};
    hsize_t chunk[2] = {kChunkFrames, static_cast<hsize_t>(header_.n_layers)};
    H5Handle sp(check(H5Screate_simple(rank, dims, maxd), "space"), H5Sclose);
    H5Handle pl(check(H5Pcreate(H5P_DATASET_CREATE), "plist"), H5Pclose);
    H5Pset_chunk(pl, rank, chunk);
    // byte shuffle + deflate: layer data of long chains are kept in the repository (1.6x smaller)
    H5Pset_shuffle(pl);
    H5Pset_deflate(pl, 6);
    H5Handle ds(check(H5Dcreate2(group, name, type, sp, H5P_DEFAULT, pl, H5P_DEFAULT), std::string("dataset ") + name),
                H5Dclose);
    attr_text(ds, "unit", unit);
    return ds;
  }

  void append(hid_t ds, int rank, hid_t type, const void* data, hsize_t frames) {
    hsize_t n = static_cast<hsize_t>(header_.n_layers);
    hsize_t newdims[2] = {written_ + frames, n};
    check(H5Dset_extent(ds, newdims), "extend");
    H5Handle fs(check(H5Dget_space(ds), "space"), H5Sclose);
    hsize_t start[2] = {written_, 0}, count[2] = {frames, n};
    check(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr), "select");
    H5Handle ms(check(H5Screate_simple(rank, count, nullptr), "space"), H5Sclose);
    check(H5Dwrite(ds, type, ms, fs, H5P_DEFAULT, data), "write");
  }

  void flush() {
    const hsize_t m = buf_ts_.size();
    if (m == 0) return;
    append(frame_ds_[0], 1, H5T_NATIVE_INT64, buf_ts_.data(), m);
    append(frame_ds_[1], 1, H5T_NATIVE_INT64, buf_ng_.data(), m);
    append(frame_ds_[2], 1, H5T_NATIVE_DOUBLE, buf_time_.data(), m);
    append(frame_ds_[3], 1, H5T_NATIVE_DOUBLE, buf_zb_.data(), m);
    append(frame_ds_[4], 1, H5T_NATIVE_DOUBLE, buf_zt_.data(), m);
    append(frame_ds_[5], 1, H5T_NATIVE_DOUBLE, buf_z0_.data(), m);
    append(frame_ds_[6], 1, H5T_NATIVE_DOUBLE, buf_fb_.data(), m);
    append(frame_ds_[7], 1, H5T_NATIVE_DOUBLE, buf_ft_.data(), m);
    for (int f = 0; f < field_count; ++f) {
      append(field_ds_[f], 2, H5T_NATIVE_DOUBLE, buf_fields_[f].data(), m);
      buf_fields_[f].clear();
    }
    written_ += m;
    buf_ts_.clear();
    buf_ng_.clear();
    buf_time_.clear();
    buf_zb_.clear();
    buf_zt_.clear();
    buf_z0_.clear();
    buf_fb_.clear();
    buf_ft_.clear();
  }

  LayerFileHeader header_;
  AtomicFile file_;
  H5Handle f_;
  std::vector<H5Handle> frame_ds_, field_ds_;
  hsize_t written_ = 0;
  std::vector<std::int64_t> buf_ts_, buf_ng_;
  std::vector<double> buf_time_, buf_zb_, buf_zt_, buf_z0_, buf_fb_, buf_ft_;
  std::vector<std::vector<double>> buf_fields_;
};

}  // namespace

std::unique_ptr<LayerWriter> open_layer_writer(const std::string& path, const LayerFileHeader& header) {
  if (ends_with(path, ".h5") || ends_with(path, ".hdf5")) return std::make_unique<Hdf5Writer>(path, header);
  return std::make_unique<TsvWriter>(path, header);
}

}  // namespace ngf::io

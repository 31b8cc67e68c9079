#include "io/layer_writer.hpp"
#include "io/metadata_keys.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <array>
#include <charconv>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <cstdio>
#include <cstring>

#include "core/error.hpp"
#include "core/units.hpp"
#include "core/number.hpp"
#include "io/atomic_file.hpp"
#include "io/hdf5_util.hpp"

namespace ngf::io {

namespace {


// a unit as this file's header's unit system writes it
std::string unit_in(const LayerFileHeader& h, const char* si) {
  return core::unit_label(si, h.attributes.unit_system());
}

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
    s += h.attributes.lines();
    const std::string m = unit_in(h, "m");
    s += "#frame\ttimestep\ttime[" + unit_in(h, "s") + "]\twall_bottom_z[" + m + "]\twall_top_z[" + m +
         "]\twall_bottom_face_z[" + m + "]\twall_top_face_z[" + m + "]" + (h.free_surface ? "\tfree_surface_z[" + m + "]" : "") +
         "\tflow_grains\tlayer\t" + (h.geometry == LayerGeometry::cylindrical ? "r[" : "z[") + m + "]";
    for (const auto& f : field_info_for(h.geometry)) s += std::string("\t") + f.name + "[" + unit_in(h, f.unit) + "]";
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
      if (header_.free_surface) num(fr.free_surface_z);
      num(fr.flow_grains);
      num(static_cast<std::int64_t>(k));
      // a layer's height above the grid's origin; a shell's radius
      num((header_.geometry == LayerGeometry::cylindrical ? fr.origin_z : 0.0) + (k + 0.5) * header_.layer_width);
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

  Hdf5Writer(const std::string& path, const LayerFileHeader& h, bool background)
      : header_(h), file_(path), background_(background) {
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
      const std::string name = h.attributes.key_as_written(k);
      if (const auto x = core::to_number(v))
        attr_number(f_, name, *x);
      else
        attr_text(f_, name, v);
    }
    H5Handle gf(check(H5Gcreate2(f_, "frames", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group frames"), H5Gclose);  // not key
    H5Handle gl(check(H5Gcreate2(f_, "layers", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "group layers"), H5Gclose);
    const hsize_t n = static_cast<hsize_t>(h.n_layers);
    {  // layer centres above the grid origin
      std::vector<double> z(n);
      for (hsize_t k = 0; k < n; ++k) z[k] = (k + 0.5) * h.layer_width;
      H5Handle sp(check(H5Screate_simple(1, &n, nullptr), "space"), H5Sclose);
      H5Handle ds(check(H5Dcreate2(gl, "z", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "z"),
                  H5Dclose);
      check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, z.data()), "write z");
      attr_text(ds, "unit", unit("m"));
      attr_text(ds, "description", "layer centre height above the grid origin (frames/origin_z)");
    }
    // order as in flush()
    frame_ds_.push_back(make(gf, "timestep", 1, H5T_NATIVE_INT64, "1"));
    frame_ds_.push_back(make(gf, "flow_grains", 1, H5T_NATIVE_INT64, "1"));
    frame_ds_.push_back(make(gf, "time", 1, H5T_NATIVE_DOUBLE, unit("s")));
    frame_ds_.push_back(make(gf, "wall_bottom_z", 1, H5T_NATIVE_DOUBLE, unit("m")));
    frame_ds_.push_back(make(gf, "wall_top_z", 1, H5T_NATIVE_DOUBLE, unit("m")));
    frame_ds_.push_back(make(gf, "origin_z", 1, H5T_NATIVE_DOUBLE, unit("m")));
    frame_ds_.push_back(make(gf, "wall_bottom_face_z", 1, H5T_NATIVE_DOUBLE, unit("m")));
    frame_ds_.push_back(make(gf, "wall_top_face_z", 1, H5T_NATIVE_DOUBLE, unit("m")));
    free_surface_ = h.free_surface;
    if (free_surface_) frame_ds_.push_back(make(gf, "free_surface_z", 1, H5T_NATIVE_DOUBLE, unit("m")));
    for (const auto& fi : field_info_for(h.geometry)) field_ds_.push_back(make(gl, fi.name, 2, H5T_NATIVE_DOUBLE, unit(fi.unit)));
  }

  void write(const LayerFrame& fr) override {
    Batch& n = next_;
    n.ts.push_back(fr.timestep);
    n.ng.push_back(fr.flow_grains);
    n.time.push_back(fr.time);
    n.zb.push_back(fr.wall_bottom_z);
    n.zt.push_back(fr.wall_top_z);
    n.z0.push_back(fr.origin_z);
    n.fb.push_back(fr.wall_bottom_face_z);
    n.ft.push_back(fr.wall_top_face_z);
    if (free_surface_) n.fs.push_back(fr.free_surface_z);
    for (int f = 0; f < field_count; ++f) n.fields[f].insert(n.fields[f].end(), fr.field[f].begin(), fr.field[f].end());
    if (n.ts.size() != kChunkFrames) return;
    if (background_) {
      hand_to_flusher();
    } else {
      write_batch(n);
    }
  }

  ~Hdf5Writer() override { stop_flusher(false); }  // an unfinished file (error path): no HDF5 call in flight

  void close() override {
    stop_flusher(true);
    write_batch(next_);
    frame_ds_.clear();
    field_ds_.clear();
    if (H5Fclose(f_.id) < 0) {
      f_.id = -1;  // HDF5 keeps a file whose close failed; it is not closed again here
      const std::string cause = h5::first_cause();
      throw core::IoError(file_.final_path() + ": HDF5 close failed" + (cause.empty() ? "" : " (" + cause + ")"));
    }
    f_.id = -1;
    file_.commit();
  }

 private:
  std::string unit(const char* si) const { return unit_in(header_, si); }
  H5Handle make(hid_t group, const char* name, int rank, hid_t type, const std::string& unit) {
    hsize_t dims[2] = {0, static_cast<hsize_t>(header_.n_layers)};
    hsize_t maxd[2] = {H5S_UNLIMITED, static_cast<hsize_t>(header_.n_layers)};
    hsize_t chunk[2] = {kChunkFrames, static_cast<hsize_t>(header_.n_layers)};
    H5Handle sp(check(H5Screate_simple(rank, dims, maxd), "space"), H5Sclose);
    H5Handle pl(check(H5Pcreate(H5P_DATASET_CREATE), "plist"), H5Pclose);
    H5Pset_chunk(pl, rank, chunk);
    // byte shuffle + deflate: layer data of long chains are kept in the repository (1.6x smaller)
    H5Pset_shuffle(pl);
    H5Pset_deflate(pl, 1);
    // No chunk cache: a full chunk is compressed and written within the H5Dwrite that fills it, on the
    // flusher thread. With HDF5's default 1 MiB cache a short file's chunks all stay cached and are
    // compressed by H5Fclose, serially, at the end (14 % of a two-thread run's CPU).
    H5Handle ap(check(H5Pcreate(H5P_DATASET_ACCESS), "plist"), H5Pclose);
    H5Pset_chunk_cache(ap, 0, 0, 1.0);
    H5Handle ds(check(H5Dcreate2(group, name, type, sp, H5P_DEFAULT, pl, ap), std::string("dataset ") + name),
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

  // The frames of one chunk, buffered until written.
  struct Batch {
    std::vector<std::int64_t> ts, ng;
    std::vector<double> time, zb, zt, z0, fb, ft, fs;
    std::array<std::vector<double>, field_count> fields;
    void clear() {
      for (auto* v : {&ts, &ng}) v->clear();
      for (auto* v : {&time, &zb, &zt, &z0, &fb, &ft, &fs}) v->clear();
      for (auto& v : fields) v.clear();
    }
  };

  void write_batch(Batch& b) {
    try {
      write_batch_unnamed(b);
    } catch (const core::IoError& e) {  // the file it was writing, then HDF5's first cause
      throw core::IoError(file_.final_path() + ": " + e.what());
    }
  }
  void write_batch_unnamed(Batch& b) {
    const hsize_t m = b.ts.size();
    if (m == 0) return;
    append(frame_ds_[0], 1, H5T_NATIVE_INT64, b.ts.data(), m);
    append(frame_ds_[1], 1, H5T_NATIVE_INT64, b.ng.data(), m);
    append(frame_ds_[2], 1, H5T_NATIVE_DOUBLE, b.time.data(), m);
    append(frame_ds_[3], 1, H5T_NATIVE_DOUBLE, b.zb.data(), m);
    append(frame_ds_[4], 1, H5T_NATIVE_DOUBLE, b.zt.data(), m);
    append(frame_ds_[5], 1, H5T_NATIVE_DOUBLE, b.z0.data(), m);
    append(frame_ds_[6], 1, H5T_NATIVE_DOUBLE, b.fb.data(), m);
    append(frame_ds_[7], 1, H5T_NATIVE_DOUBLE, b.ft.data(), m);
    if (free_surface_) append(frame_ds_[8], 1, H5T_NATIVE_DOUBLE, b.fs.data(), m);
    for (int f = 0; f < field_count; ++f) append(field_ds_[f], 2, H5T_NATIVE_DOUBLE, b.fields[f].data(), m);
    written_ += m;
    b.clear();
  }

  // Full chunks are written (and compressed by HDF5) on a thread of their own, one at a time, so that
  // the frame loop's thread goes on reading meanwhile. HDF5 is called by one thread at a time: this one
  // while a chunk is in flight, the caller before the first chunk and after stop_flusher().
  void hand_to_flusher() {
    std::unique_lock lk(mu_);
    cv_.wait(lk, [&] { return !busy_; });
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    std::swap(next_, in_flight_);
    busy_ = true;
    if (!flusher_.joinable()) flusher_ = std::thread([this] { flusher_loop(); });
    lk.unlock();
    cv_.notify_all();
  }
  void flusher_loop() {
    h5::silence_errors();  // this thread's error stack too
    std::unique_lock lk(mu_);
    for (;;) {
      cv_.wait(lk, [&] { return busy_ || stopping_; });
      if (!busy_) return;
      lk.unlock();
      std::exception_ptr e;
      try {
        write_batch(in_flight_);
      } catch (...) {
        e = std::current_exception();
        in_flight_.clear();
      }
      lk.lock();
      error_ = e;
      busy_ = false;
      cv_.notify_all();
    }
  }
  // Waits for the chunk in flight and ends the thread; rethrows its error if asked (not in the destructor).
  void stop_flusher(bool rethrow) {
    {
      std::unique_lock lk(mu_);
      cv_.wait(lk, [&] { return !busy_; });
      stopping_ = true;
    }
    cv_.notify_all();
    if (flusher_.joinable()) flusher_.join();
    if (error_ && rethrow) std::rethrow_exception(std::exchange(error_, nullptr));
  }

  LayerFileHeader header_;
  AtomicFile file_;
  H5Handle f_;
  std::vector<H5Handle> frame_ds_, field_ds_;
  bool free_surface_ = false;  // the header's: frames/free_surface_z is frame_ds_[8]
  hsize_t written_ = 0;
  Batch next_, in_flight_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  bool background_;
  std::thread flusher_;  // started on the first full chunk; joined before the HDF5 handles close
};

}  // namespace

std::unique_ptr<LayerWriter> open_layer_writer(const std::string& path, const LayerFileHeader& header,
                                               const WriterOptions& options) {
  if (ends_with(path, ".h5") || ends_with(path, ".hdf5"))
    return std::make_unique<Hdf5Writer>(path, header, options.background);
  return std::make_unique<TsvWriter>(path, header);
}

}  // namespace ngf::io

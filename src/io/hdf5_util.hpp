#pragma once
// Small RAII and error helpers over the HDF5 C API, shared by the layer writer and reader.
#include <hdf5.h>

#include <string>

#include "core/error.hpp"

namespace ngf::io::h5 {

struct Handle {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  Handle() = default;
  Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Handle(Handle&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  Handle& operator=(Handle&& o) noexcept {
    reset();
    id = o.id;
    close = o.close;
    o.id = -1;
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  void reset() {
    if (id >= 0 && close) close(id);
    id = -1;
  }
  operator hid_t() const { return id; }
};

inline hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw core::IoError("HDF5: " + what + " failed");
  return id;
}

// HDF5 prints its own error stack unless told not to; the library never prints.
inline void silence_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

}  // namespace ngf::io::h5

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

// The first cause on this thread's HDF5 error stack (the innermost entry: "file write failed ...
// errno = 28, error message = 'No space left on device'"), "" if none; the stack is cleared.
inline std::string first_cause() {
  std::string cause;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD,
           [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
             if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
             return 0;
           },
           &cause);
  H5Eclear2(H5E_DEFAULT);
  // the operating system's message where HDF5 quotes it ("... error message = 'No space left on device', ..."),
  // else the first line
  if (const auto a = cause.find("error message = '"); a != std::string::npos) {
    const auto b = cause.find('\'', a + 17);
    return cause.substr(a + 17, b == std::string::npos ? std::string::npos : b - a - 17);
  }
  return cause.substr(0, cause.find('\n'));
}

inline hid_t check(hid_t id, const std::string& what) {
  if (id < 0) {
    const std::string cause = first_cause();
    throw core::IoError("HDF5: " + what + " failed" + (cause.empty() ? "" : " (" + cause + ")"));
  }
  return id;
}

// HDF5 prints its own error stack unless told not to (per thread: each thread that calls HDF5 calls
// this); the library never prints. And no HDF5 clean-up at exit: after a failed write (a full disk)
// H5Fclose fails and leaves the file open, and HDF5's own atexit handler then retries the close and
// crashes (SIGSEGV in H5F__close_cb, HDF5 1.10.8): the error is reported and the temporary file removed
// by then, and the process's exit closes what is left.
inline void silence_errors() {
  static const bool once = [] { return H5dont_atexit() >= 0; }();
  (void)once;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

}  // namespace ngf::io::h5

#include "io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <csignal>
#include <cstdio>
#include <cerrno>  // program_invocation_short_name (GNU)
#include <cstring>

#include "core/error.hpp"

namespace ngf::io {

namespace {
// One pending temporary file is enough for our tools (each writes one output).
char g_pending[4096];
std::atomic<bool> g_has_pending{false};

extern "C" void on_signal(int sig) {
  if (g_has_pending.load()) ::unlink(g_pending);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// A mapped input that another process truncates while it is read raises SIGBUS on the next access:
// one line naming the file, no output left behind, exit 1 (not a crash).
char g_mapped[4096] = "an input file";
extern "C" void on_bus_error(int) {
  if (g_has_pending.load()) ::unlink(g_pending);
  static const char a[] = ": ", b[] = ": the file shrank while it was read (another process truncated or rewrote it)\n";
  [[maybe_unused]] ssize_t w = ::write(2, "\r", 1);
  w = ::write(2, program_invocation_short_name, std::strlen(program_invocation_short_name));
  w = ::write(2, a, sizeof a - 1);
  w = ::write(2, g_mapped, std::strlen(g_mapped));
  w = ::write(2, b, sizeof b - 1);
  ::_exit(1);
}
}  // namespace

void note_mapped_input(const std::string& path) {
  if (path.size() < sizeof g_mapped) std::memcpy(g_mapped, path.c_str(), path.size() + 1);
  std::signal(SIGBUS, on_bus_error);
}

void install_cleanup_handlers() {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, on_signal);
}

AtomicFile::AtomicFile(std::string final_path) : final_(std::move(final_path)), target_(final_) {
  // a symbolic link is followed: the temporary file goes next to the file it names, which the rename
  // then replaces (-o /dev/stdout with stdout a file: /dev/stdout itself, a link, stays; renaming over it
  // replaced it with a regular file, seen as root)
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path p = final_;
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {  // a link may name a file yet to be made
    const fs::path t = fs::read_symlink(p, ec);
    if (ec) break;
    p = t.is_absolute() ? t : p.parent_path() / t;
  }
  target_ = p.string();
  struct stat st;
  if (::stat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    // a device, FIFO or socket (-o /dev/null, -o /dev/stdout on a pipe): written in place. Renaming a
    // temporary file over it would replace /dev/null with a regular file (seen as root).
    direct_ = true;
    temp_ = final_;
    return;
  }
  temp_ = target_ + ".tmp." + std::to_string(::getpid());
  if (temp_.size() < sizeof g_pending) {
    std::memcpy(g_pending, temp_.c_str(), temp_.size() + 1);
    g_has_pending = true;
  }
}

AtomicFile::~AtomicFile() {
  if (direct_) return;
  if (!committed_) ::unlink(temp_.c_str());
  g_has_pending = false;
}

void AtomicFile::commit() {
  if (direct_) {
    committed_ = true;
    return;
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw core::IoError(final_ + ": cannot rename the finished output into place: " + std::strerror(errno));
  committed_ = true;
  g_has_pending = false;
}

void write_text_output(const std::string& path, const std::string& text) {
  if (path == "-") {
    if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
      throw core::IoError("cannot write to stdout: " + std::string(std::strerror(errno)));
    return;
  }
  AtomicFile out(path);
  std::FILE* fp = std::fopen(out.temp_path().c_str(), "w");
  if (!fp) throw core::IoError(path + ": cannot create output: " + std::strerror(errno));
  const bool ok = std::fwrite(text.data(), 1, text.size(), fp) == text.size();
  if (std::fclose(fp) != 0 || !ok) throw core::IoError(path + ": write failed: " + std::strerror(errno));
  out.commit();
}

}  // namespace ngf::io

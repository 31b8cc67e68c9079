#include "io/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <csignal>
#include <cstdio>
#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace ngf::io {

namespace {
// The temporary files a signal must remove: a fixed table (a handler may not allocate), one slot per
// output in progress or held by an OutputSet.
constexpr int kSlots = 64;
char g_pending[kSlots][4096];
std::atomic<bool> g_used[kSlots];

int take_slot(const std::string& path) {
  if (path.size() >= sizeof g_pending[0]) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_used[i].load() || !g_used[i].compare_exchange_strong(expected, true)) continue;
    std::memcpy(g_pending[i], path.c_str(), path.size() + 1);
    return i;
  }
  return -1;  // more outputs than slots: that file is not removed by a signal (never, for our tools)
}
void free_slot(int slot) {
  if (slot >= 0) g_used[slot] = false;
}

extern "C" void on_signal(int sig) {
  for (int i = 0; i < kSlots; ++i)
    if (g_used[i].load()) ::unlink(g_pending[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

OutputSet* g_output_set = nullptr;  // the one alive, if any (our tools are single-threaded where they write)

}  // namespace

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
  slot_ = take_slot(temp_);
}

AtomicFile::~AtomicFile() {
  if (direct_ || committed_) return;
  ::unlink(temp_.c_str());
  free_slot(slot_);
}

void AtomicFile::commit() {
  if (direct_) {
    committed_ = true;
    return;
  }
  if (OutputSet::hold(temp_, target_, slot_)) {  // renamed with the run's other outputs
    committed_ = true;
    return;
  }
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw core::IoError(final_ + ": cannot rename the finished output into place: " + std::strerror(errno));
  committed_ = true;
  free_slot(slot_);
}

OutputSet::OutputSet() {
  if (g_output_set) throw core::Error("internal: one OutputSet at a time");
  g_output_set = this;
}

OutputSet::~OutputSet() {
  g_output_set = nullptr;
  if (committed_) return;
  for (const auto& h : held_) {
    ::unlink(h.temp.c_str());
    free_slot(h.slot);
  }
  std::error_code ec;
  for (const auto& [staging, dir] : staged_) std::filesystem::remove_all(staging, ec);
}

bool OutputSet::hold(const std::string& temp, const std::string& target, int slot) {
  OutputSet* set = g_output_set;
  if (!set) return false;
  const std::string parent = std::filesystem::path(target).parent_path().string();
  for (const auto& [staging, dir] : set->staged_)
    if (parent == staging) return false;  // inside a staging directory: in place at once
  set->held_.push_back({temp, target, slot});
  return true;
}

std::string OutputSet::stage_directory(const std::string& dir) {
  namespace fs = std::filesystem;
  fs::path final_dir = fs::path(dir).lexically_normal();
  if (final_dir.filename().empty()) final_dir = final_dir.parent_path();  // "figs/"
  const fs::path staging = final_dir.string() + ".tmp." + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging, ec);
  if (!fs::create_directories(staging, ec) && ec)
    throw core::IoError(staging.string() + ": cannot create the staging directory for " + dir + ": " + ec.message());
  staged_.emplace_back(staging.string(), final_dir.string());
  return staging.string();
}

void OutputSet::commit() {
  namespace fs = std::filesystem;
  for (const auto& h : held_) {
    if (std::rename(h.temp.c_str(), h.target.c_str()) != 0)
      throw core::IoError(h.target + ": cannot rename the finished output into place: " + std::strerror(errno));
    free_slot(h.slot);
  }
  held_.clear();
  for (const auto& [staging, dir] : staged_) {
    std::error_code ec;
    if (!fs::exists(dir, ec)) {
      if (!fs::create_directories(fs::path(dir).parent_path().empty() ? fs::path(".") : fs::path(dir).parent_path(), ec) && ec)
        throw core::IoError(dir + ": cannot create the directory: " + ec.message());
      fs::rename(staging, dir, ec);
      if (ec) throw core::IoError(dir + ": cannot move the finished files into place: " + ec.message());
      continue;
    }
    for (const auto& e : fs::directory_iterator(staging)) {  // an existing directory: file by file
      fs::rename(e.path(), fs::path(dir) / e.path().filename(), ec);
      if (ec) throw core::IoError((fs::path(dir) / e.path().filename()).string() + ": cannot move into place: " + ec.message());
    }
    fs::remove_all(staging, ec);
  }
  staged_.clear();
  committed_ = true;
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

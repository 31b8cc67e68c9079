#include "core/progress.hpp"

#include <cmath>
#include <cstdio>

namespace ngf::core {

namespace {
std::string size_text(double bytes) {
  char b[32];
  if (bytes >= 1e9)
    std::snprintf(b, sizeof b, "%.2f GB", bytes / 1e9);
  else
    std::snprintf(b, sizeof b, "%.0f MB", bytes / 1e6);
  return b;
}
std::string time_text(double s) {
  char b[32];
  if (s >= 3600)
    std::snprintf(b, sizeof b, "%.0f h %02.0f min", std::floor(s / 3600), std::floor(std::fmod(s, 3600) / 60));
  else if (s >= 60)
    std::snprintf(b, sizeof b, "%.0f min %02.0f s", std::floor(s / 60), std::floor(std::fmod(s, 60)));
  else
    std::snprintf(b, sizeof b, "%.0f s", std::ceil(s));
  return b;
}
}  // namespace

std::string progress_line(const Progress& p, double seconds) {
  if (p.items_total > 0) {
    const double f = std::min(1.0, static_cast<double>(p.items_done) / static_cast<double>(p.items_total));
    char b[96];
    std::snprintf(b, sizeof b, "%.1f %% (%lld of %lld %s), ", 100 * f, static_cast<long long>(p.items_done),
                  static_cast<long long>(p.items_total), p.unit);
    std::string line(b);
    line += f > 0 ? time_text(seconds * (1 - f) / f) + " left" : std::string("time left unknown");
    return line;
  }
  const double rate = seconds > 0 ? static_cast<double>(p.bytes_done) / seconds : 0;
  char r[32];
  std::snprintf(r, sizeof r, "%.0f MB/s", rate / 1e6);
  const std::string frames = std::to_string(p.frames) + " frames";
  if (p.bytes_total == 0) return frames + ", " + size_text(static_cast<double>(p.bytes_done)) + ", " + r;
  const double f = std::min(1.0, static_cast<double>(p.bytes_done) / static_cast<double>(p.bytes_total));
  char pc[16];
  std::snprintf(pc, sizeof pc, "%.1f %%", 100 * f);
  std::string left = rate > 0 ? time_text(static_cast<double>(p.bytes_total - std::min(p.bytes_total, p.bytes_done)) / rate) +
                                    " left"
                              : "time left unknown";
  return std::string(pc) + " of " + size_text(static_cast<double>(p.bytes_total)) + ", " + r + ", " + left + ", " + frames;
}

}  // namespace ngf::core

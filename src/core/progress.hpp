#pragma once
// How far a long job is, for a progress line: frames done and bytes of input consumed (of the files'
// total when known; 0 when the input is a pipe).
#include <cstdint>
#include <functional>
#include <string>

namespace ngf::core {

struct Progress {
  std::int64_t frames = 0;
  std::uint64_t bytes_done = 0;   // bytes read from the input files (compressed bytes for .gz/.zst)
  std::uint64_t bytes_total = 0;  // their total size; 0: unknown (stdin, a pipe)
  // work counted in items instead of bytes (e.g. flows solved): used when items_total > 0
  std::int64_t items_done = 0;
  std::int64_t items_total = 0;
  const char* unit = "items";
};

// Called by long library work as it goes (empty: nobody listens).
using ProgressFn = std::function<void(const Progress&)>;

// One progress line after `seconds` of work, e.g. "37.2 % of 1.21 GB, 210 MB/s, 4 s left, 1234 frames"
// or, without a total, "1234 frames, 850 MB, 210 MB/s"; counted in items, "35.0 % (7 of 20 flows), 3 s left".
std::string progress_line(const Progress& p, double seconds);

}  // namespace ngf::core

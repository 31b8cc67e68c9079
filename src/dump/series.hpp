#pragma once
// A time series of frames over one or many dump files, in timestep order.
#include <memory>
#include <string>
#include <vector>

#include "dump/reader.hpp"

namespace ngf::dump {

// Expands LAMMPS '*' patterns ("dump.*.txt") that are not existing files into the matching files,
// sorted by the number in place of '*'; other paths pass through ("-" is stdin).
std::vector<std::string> expand_inputs(const std::vector<std::string>& paths);

class DumpSeries {
 public:
  DumpSeries(std::vector<std::string> paths, ReaderOptions opt);
  // Next raw frame across all files. Timesteps must increase; a frame that repeats the previous
  // timestep at the start of the next file (a restarted run) is skipped.
  bool next(RawFrame& raw);
  const ReaderOptions& options() const { return opt_; }
  std::int64_t frames_read() const { return count_; }
  std::int64_t frames_skipped() const { return skipped_; }
  // input bytes consumed so far, and the files' total (0 when an input is stdin or not a regular file)
  std::uint64_t bytes_done() const { return done_bytes_ + (scanner_ ? scanner_->bytes_in() : 0); }
  std::uint64_t bytes_total() const { return total_bytes_; }

 private:
  std::vector<std::string> paths_;
  ReaderOptions opt_;
  std::size_t file_ = 0;
  std::unique_ptr<Scanner> scanner_;
  bool first_in_file_ = true;
  bool have_last_ = false;
  std::int64_t last_timestep_ = 0;
  std::int64_t count_ = 0, skipped_ = 0;
  std::uint64_t done_bytes_ = 0, total_bytes_ = 0;
};

}  // namespace ngf::dump

#include "dump/series.hpp"

#include <filesystem>

#include <glob.h>
#include <sys/stat.h>

#include <algorithm>

#include "core/error.hpp"
#include "core/number.hpp"

namespace ngf::dump {

std::vector<std::string> expand_inputs(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const auto& p : paths) {
    struct stat st;
    const auto star = p.find('*');
    if (p == "-" || star == std::string::npos || ::stat(p.c_str(), &st) == 0) {
      out.push_back(p);
      continue;
    }
    glob_t g{};
    int rc = ::glob(p.c_str(), 0, nullptr, &g);
    if (rc != 0) {
      ::globfree(&g);
      throw core::IoError(p + ": no files match this pattern");
    }
    const std::string prefix = p.substr(0, star), suffix = p.substr(star + 1);
    std::vector<std::pair<long long, std::string>> found;
    for (std::size_t i = 0; i < g.gl_pathc; ++i) {
      std::string f = g.gl_pathv[i];
      long long num = -1;
      if (f.size() >= prefix.size() + suffix.size()) {
        std::string mid = f.substr(prefix.size(), f.size() - prefix.size() - suffix.size());
        num = core::to_integer<long long>(mid).value_or(-1);
      }
      found.emplace_back(num, f);
    }
    ::globfree(&g);
    std::sort(found.begin(), found.end());
    for (auto& f : found) out.push_back(std::move(f.second));
  }
  return out;
}

DumpSeries::DumpSeries(std::vector<std::string> paths, ReaderOptions opt)
    : paths_(expand_inputs(paths)), opt_(std::move(opt)) {
  if (paths_.empty()) throw core::UsageError("no input dump files given");
  std::error_code ec;
  for (const auto& p : paths_) {
    if (p == "-" || !std::filesystem::is_regular_file(p, ec)) {
      total_bytes_ = 0;
      break;
    }
    total_bytes_ += std::filesystem::file_size(p, ec);
  }
}

bool DumpSeries::next(RawFrame& raw) {
  for (;;) {
    if (!scanner_) {
      if (file_ >= paths_.size()) return false;
      scanner_ = open_scanner(paths_[file_], opt_);
      first_in_file_ = true;
    }
    if (!scanner_->next(raw)) {
      if (first_in_file_) throw core::InputError(paths_[file_] + ": no frames in this file");
      done_bytes_ += scanner_->bytes_in();
      scanner_.reset();
      ++file_;
      continue;
    }
    const bool boundary = first_in_file_;
    first_in_file_ = false;
    if (have_last_ && raw.header.timestep <= last_timestep_) {
      if (boundary && raw.header.timestep == last_timestep_) {
        ++skipped_;
        continue;
      }
      throw core::InputError(raw.header.where() + ": timestep " + std::to_string(raw.header.timestep) +
                             " does not follow timestep " + std::to_string(last_timestep_) +
                             " (frames must be in increasing timestep order)");
    }
    have_last_ = true;
    last_timestep_ = raw.header.timestep;
    raw.header.index = count_++;
    return true;
  }
}

}  // namespace ngf::dump

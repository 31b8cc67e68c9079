#include "io/ave_time_format.hpp"

#include <sstream>

#include "core/error.hpp"
#include "core/number.hpp"
#include "io/byte_source.hpp"

namespace ngf::io {

namespace {
std::vector<std::string> split_words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}
}  // namespace

const std::vector<double>& AveTimeFile::column(const std::string& name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return data[k + 1];
  throw core::InputError(source + ": no column '" + name + "' (not in.annulus's torques?)");
}

AveTimeFile read_ave_time(const std::string& path) {
  auto src = open_source(path);
  AveTimeFile f;
  f.source = src->name();
  std::istringstream in(read_all(*src, std::size_t{1} << 28, "a fix ave/time file"));
  std::string line;
  std::size_t n = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++n;
    const auto w = split_words(line);
    if (w.empty()) continue;
    if (w[0] == "#") {
      if (w.size() >= 2 && w[1] == "TimeStep") {
        f.names.assign(w.begin() + 2, w.end());
        f.data.assign(f.names.size() + 1, {});
        header = true;
      }
      continue;
    }
    if (!header) throw core::InputError(f.source + ":" + std::to_string(n) + ": a row before the '# TimeStep ...' header (not a fix ave/time file)");
    if (w.size() != f.data.size())
      throw core::InputError(f.source + ":" + std::to_string(n) + ": " + std::to_string(w.size()) + " fields, expected " +
                             std::to_string(f.data.size()) + " (TimeStep and the header's names)");
    for (std::size_t k = 0; k < w.size(); ++k) {
      const auto x = core::number_field(w[k]);
      if (!x) throw core::InputError(f.source + ":" + std::to_string(n) + ": field " + std::to_string(k + 1) + " '" + w[k] + "' is not a number");
      f.data[k].push_back(*x);
    }
  }
  if (!header) throw core::InputError(f.source + ": no '# TimeStep ...' header (not a fix ave/time file)");
  if (f.rows() == 0) throw core::InputError(f.source + ": no rows");
  return f;
}

}  // namespace ngf::io

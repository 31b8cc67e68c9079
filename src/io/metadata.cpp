#include "io/metadata.hpp"

#include <charconv>
#include <fstream>

#include "core/error.hpp"

namespace ngf::io {

namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}
}  // namespace

Metadata Metadata::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::IoError(path + ": cannot open metadata file");
  Metadata m;
  m.path_ = path;
  std::string line;
  std::int64_t no = 0;
  while (std::getline(in, line)) {
    ++no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto eq = t.find('=');
    if (eq == std::string::npos || trim(t.substr(0, eq)).empty())
      throw core::InputError(core::at(path, no) + ": expected 'key = value', found '" + t.substr(0, 60) + "'");
    m.entries_[trim(t.substr(0, eq))] = trim(t.substr(eq + 1));
  }
  return m;
}

const std::string& Metadata::text(const std::string& key) const {
  auto it = entries_.find(key);
  if (it == entries_.end()) throw core::InputError(path_ + ": metadata has no '" + key + "'");
  return it->second;
}

double Metadata::number(const std::string& key) const {
  const std::string& v = text(key);
  double x;
  auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (r.ec != std::errc() || r.ptr != v.data() + v.size())
    throw core::InputError(path_ + ": metadata '" + key + "' = '" + v + "' is not a number");
  return x;
}

std::vector<int> parse_int_list(const std::string& s, const std::string& what) {
  std::vector<int> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == ',' || s[i] == '\t')) ++i;
    if (i == s.size()) break;
    int v;
    auto r = std::from_chars(s.data() + i, s.data() + s.size(), v);
    if (r.ec != std::errc()) throw core::UsageError(what + ": expected a list of integers, found '" + s + "'");
    out.push_back(v);
    i = r.ptr - s.data();
    if (i < s.size() && !(s[i] == ' ' || s[i] == ',' || s[i] == '\t'))
      throw core::UsageError(what + ": expected a list of integers, found '" + s + "'");
  }
  return out;
}

std::vector<std::string> parse_word_list(const std::string& s) {
  std::vector<std::string> out;
  std::string w;
  for (char c : s + " ") {
    if (c == ' ' || c == ',' || c == '\t') {
      if (!w.empty()) out.push_back(w);
      w.clear();
    } else {
      w += c;
    }
  }
  return out;
}

std::vector<int> Metadata::integers(const std::string& key) const {
  return parse_int_list(text(key), path_ + ": metadata '" + key + "'");
}

std::array<double, 3> parse_vector3(const std::string& s, const std::string& what) {
  std::array<double, 3> v{};
  std::string t = s;
  for (char& c : t)
    if (c == ',') c = ' ';
  int n = 0;
  const char* p = t.data();
  const char* end = p + t.size();
  while (p < end && n < 4) {
    while (p < end && *p == ' ') ++p;
    if (p == end) break;
    double x;
    auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc()) throw core::InputError(what + ": '" + s + "' is not three numbers");
    if (n < 3) v[n] = x;
    ++n;
    p = r.ptr;
  }
  if (n != 3) throw core::InputError(what + ": '" + s + "' is not three numbers (gx gy gz)");
  return v;
}

FlowFamily parse_family(const std::string& name) {
  if (name == "planar") return family_planar;
  if (name == "gravity") return family_gravity;
  if (name == "chute") return family_chute;
  return family_other;
}

const char* family_name(int code) {
  static const char* names[] = {"planar", "gravity", "chute", "other"};
  return names[code >= 0 && code < 4 ? code : 3];
}

}  // namespace ngf::io

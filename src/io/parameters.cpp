#include "io/parameters.hpp"

#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/byte_source.hpp"

namespace ngf::io {

const Parameter* ParameterFile::find(const std::string& name) const {
  for (const auto& p : parameters)
    if (p.name == name) return &p;
  return nullptr;
}

double ParameterFile::value(const std::string& name) const {
  const Parameter* p = find(name);
  if (!p) throw core::InputError(source + ": no parameter '" + name + "'");
  return p->value;
}

const std::string* ParameterFile::find_meta(const std::string& key) const {
  for (const auto& [k, v] : meta)
    if (k == key) return &v;
  return nullptr;
}

namespace {
bool number(const std::string& s, double& x) {
  auto r = fast_float::from_chars(s.data(), s.data() + s.size(), x);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(x);
}
}  // namespace

ParameterFile read_parameters(const std::string& path) {
  auto src = open_source(path);
  std::string text;
  char buf[1 << 14];
  for (std::size_t n; (n = src->read(buf, sizeof buf)) > 0;) {
    text.append(buf, n);
    if (text.size() > (std::size_t(16) << 20)) throw core::InputError(path + ": larger than 16 MiB: not a parameter file");
  }
  ParameterFile f;
  f.source = path == "-" ? "<stdin>" : path;
  std::istringstream in(text);
  std::string line;
  long lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (line.rfind("#parameter\t", 0) == 0) {
        header = true;
        continue;
      }
      const auto eq = line.find(" = ");
      if (line.size() > 2 && line[1] == ' ' && eq != std::string::npos) {
        const std::string key = line.substr(2, eq - 2);
        if (key.find(' ') == std::string::npos && key.find(':') == std::string::npos)
          f.meta.emplace_back(key, line.substr(eq + 3));
      }
      continue;
    }
    const std::string where = core::at(f.source, lineno);
    if (!header) throw core::InputError(where + ": data before the '#parameter<TAB>value<TAB>…' header (not ngf-fit output?)");
    std::vector<std::string> cells;
    std::size_t a = 0;
    for (;;) {
      const auto b = line.find('\t', a);
      cells.push_back(line.substr(a, b == std::string::npos ? b : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    if (cells.size() != 4) throw core::InputError(where + ": expected 4 columns (parameter, value, standard_error, unit)");
    Parameter p;
    p.name = cells[0];
    p.unit = cells[3];
    if (!number(cells[1], p.value)) throw core::InputError(where + ": " + p.name + ": '" + cells[1] + "' is not a finite number");
    if (!number(cells[2], p.standard_error) || p.standard_error < 0)
      throw core::InputError(where + ": " + p.name + ": standard error '" + cells[2] + "' is not a number >= 0");
    f.parameters.push_back(p);
  }
  if (!header) throw core::InputError(f.source + ": no '#parameter<TAB>value<TAB>standard_error<TAB>unit' header");
  return f;
}

void write_parameters(const std::string& path, const ParameterFile& f, const core::Provenance& prov) {
  std::string s = prov.header();
  for (const auto& [k, v] : f.meta) s += "# " + k + " = " + v + "\n";
  s += "#parameter\tvalue\tstandard_error\tunit\n";
  char buf[32];
  for (const auto& p : f.parameters) {
    if (!std::isfinite(p.value) || !std::isfinite(p.standard_error))
      throw core::Error("internal: non-finite parameter " + p.name);
    s += p.name + "\t";
    s.append(buf, std::to_chars(buf, buf + sizeof buf, p.value).ptr);
    s += "\t";
    s.append(buf, std::to_chars(buf, buf + sizeof buf, p.standard_error).ptr);
    s += "\t" + p.unit + "\n";
  }
  write_text_output(path, s);
}

}  // namespace ngf::io

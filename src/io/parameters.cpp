#include "io/parameters.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "core/number.hpp"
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

ParameterFile read_parameters(const std::string& path) {
  auto src = open_source(path);
  return read_parameters(*src);
}

ParameterFile read_parameters(ByteSource& src) {
  const std::string text = read_all(src, std::size_t{16} << 20, "a parameter file");
  ParameterFile f;
  f.source = src.name();
  f.meta.source = f.source;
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
      std::string key, value;
      if (parse_header_entry(std::string_view(line).substr(1), key, value)) f.meta.set(key, std::move(value));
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
    const auto value = core::to_number(cells[1]), se = core::to_number(cells[2]);
    if (value) p.value = *value;
    if (se) p.standard_error = *se;
    if (!value) throw core::InputError(where + ": " + p.name + ": '" + cells[1] + "' is not a finite number");
    if (!se || p.standard_error < 0)
      throw core::InputError(where + ": " + p.name + ": standard error '" + cells[2] + "' is not a number >= 0");
    f.parameters.push_back(p);
  }
  if (!header) throw core::InputError(f.source + ": no '#parameter<TAB>value<TAB>standard_error<TAB>unit' header");
  return f;
}

void write_parameters(const std::string& path, const ParameterFile& f, const core::Provenance& prov) {
  std::string s = prov.header();
  s += f.meta.lines();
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

#include "io/chain_ledger.hpp"

#include <sstream>
#include <vector>

#include "core/error.hpp"
#include "core/number.hpp"
#include "io/byte_source.hpp"
#include "io/table.hpp"

namespace ngf::io {

LedgerTotals read_ledger(const std::string& path) {
  auto src = open_source(path);
  LedgerTotals t;
  t.source = src->name();
  for (const auto& r : read_text_rows(*src, "a chain's ledger")) {
    const auto& f = r.fields;
    const auto wall = f.size() >= 10 ? core::number_field(f[8]) : std::nullopt;
    const auto cpu = f.size() >= 10 ? core::number_field(f[9]) : std::nullopt;
    if (!wall || !cpu) throw core::InputError(t.source + ":" + std::to_string(r.line) + ": expected a leg's wall_s and cpu_s (fields 9 and 10)");
    ++t.legs;
    t.wall_s += *wall;
    t.cpu_s += *cpu;
  }
  return t;
}

double read_loop_steps(const std::string& log_path) {
  auto src = open_source(log_path);
  std::istringstream in(read_all(*src, std::size_t{1} << 30, "a LAMMPS log"));
  std::string line;
  double steps = 0;
  std::size_t runs = 0;
  const std::string head = "Loop time of ";
  while (std::getline(in, line)) {
    if (line.rfind(head, 0) != 0) continue;
    std::vector<std::string> w;
    std::stringstream ss(line);
    for (std::string x; ss >> x;) w.push_back(x);
    // Loop time of T on P procs for N steps with A atoms
    const auto n = w.size() > 9 && w[9] == "steps" ? core::number_field(w[8]) : std::nullopt;
    if (!n) throw core::InputError(src->name() + ": a 'Loop time' line without its steps: '" + line + "'");
    steps += *n;
    ++runs;
  }
  if (!runs) throw core::InputError(src->name() + ": no 'Loop time' line (not a LAMMPS log, or no run finished)");
  return steps;
}

std::vector<std::pair<std::string, double>> read_index_variables(const std::string& path) {
  auto src = open_source(path);
  std::istringstream in(read_all(*src, std::size_t{1} << 24, "a LAMMPS input"));
  std::vector<std::pair<std::string, double>> v;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::stringstream ss(line);
    std::string w0, name, style, value;
    if (!(ss >> w0 >> name >> style >> value) || w0 != "variable" || style != "index") continue;
    const auto x = core::number_field(value);
    if (!x) throw core::InputError(src->name() + ":" + std::to_string(n) + ": variable " + name + " = '" + value + "' is not a number");
    v.emplace_back(name, *x);
  }
  return v;
}

}  // namespace ngf::io

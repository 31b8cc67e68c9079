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

namespace {
std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> w;
  std::stringstream ss(line);
  for (std::string x; ss >> x;) w.push_back(x);
  return w;
}
}  // namespace

std::vector<ProcessTime> read_process_times(const std::string& path) {
  auto src = open_source(path);
  std::istringstream in(read_all(*src, std::size_t{1} << 24, "a time file"));
  std::vector<ProcessTime> out;
  std::string line;
  while (std::getline(in, line)) {
    // "X s wall, Y s user, Z s sys": each number before its "s NAME" pair
    const auto w = words(line);
    ProcessTime t;
    bool user = false, sys = false;
    for (std::size_t i = 0; i + 2 < w.size(); ++i) {
      if (w[i + 1] != "s") continue;
      const auto x = core::number_field(w[i]);
      if (!x) continue;
      if (w[i + 2] == "wall,") t.wall_s = *x;
      if (w[i + 2] == "user,") t.user_s = *x, user = true;
      if (w[i + 2] == "sys") t.sys_s = *x, sys = true;
    }
    if (user && sys) out.push_back(t);
  }
  if (out.empty()) throw core::InputError(src->name() + ": no '... s user, ... s sys' line (not a /usr/bin/time record)");
  return out;
}

double total_cpu_s(const std::vector<ProcessTime>& t) {
  double s = 0;
  for (const auto& x : t) s += x.cpu_s();
  return s;
}

double LoopTiming::total_loop_s() const {
  double s = 0;
  for (double x : loop_s) s += x;
  return s;
}

LoopTiming read_loop_timing(const std::string& log_path) {
  auto src = open_source(log_path);
  std::istringstream in(read_all(*src, std::size_t{1} << 30, "a LAMMPS log"));
  LoopTiming t;
  bool output_after_last = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Loop time of ", 0) == 0) {
      const auto w = words(line);
      const auto x = w.size() > 3 ? core::number_field(w[3]) : std::nullopt;
      if (!x) throw core::InputError(src->name() + ": a 'Loop time' line without its time: '" + line + "'");
      t.loop_s.push_back(*x);
      output_after_last = false;
    } else if (line.rfind("Output  |", 0) == 0) {  // "Output  | min | avg | max | %varavg | %total"
      const auto w = words(line);
      const auto x = w.size() > 2 ? core::number_field(w[2]) : std::nullopt;
      if (!x) throw core::InputError(src->name() + ": an 'Output' timing line without its time: '" + line + "'");
      t.last_output_s = *x;
      output_after_last = true;
    }
  }
  if (t.loop_s.empty()) throw core::InputError(src->name() + ": no 'Loop time' line (not a LAMMPS log, or no run finished)");
  if (!output_after_last) throw core::InputError(src->name() + ": no 'Output' timing line after the last run's 'Loop time'");
  if (!(t.total_loop_s() > 0)) throw core::InputError(src->name() + ": the runs' loop times sum to zero");
  return t;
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

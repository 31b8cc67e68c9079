#pragma once
// A chain's CPU ledger (lammps-inputs/chain-lib.sh writes it, a line per leg: leg, started_utc, host, np,
// start_stage, start_part, end_stage, end_part, wall_s, cpu_s, exit, under a "#leg..." header; a leg cut off
// by studies/incline/stop.sh is a line "orphan-PID ..." of its own). The reading side's one owner: the
// ledgers' sums (scripts/ledger.sh, the studies' costs) are read here.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace ngf::io {

struct LedgerTotals {
  std::string source;
  std::size_t legs = 0;
  double wall_s = 0, cpu_s = 0;
};
// Throws InputError naming the file and line of a leg whose wall or CPU time is not a number.
LedgerTotals read_ledger(const std::string& path);

// The steps a chain ran: the sum over its LAMMPS log's "Loop time of T on P procs for N steps with A atoms"
// lines (every run of every leg). Throws InputError naming the file when it has none.
double read_loop_steps(const std::string& log_path);

// A LAMMPS input's index variables ("variable NAME index VALUE"), as (name, value) in file order (the scale
// files' step counts). Throws InputError naming the file and line of one whose value is not a number.
std::vector<std::pair<std::string, double>> read_index_variables(const std::string& path);

}  // namespace ngf::io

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

// A process's times as /usr/bin/time writes them ("-f '%e s wall, %U s user, %S s sys'", or without the wall
// part; "-a" appends a line per process): a line each, in file order. Lines of another kind (a "Command
// exited with non-zero status" note) are skipped. Throws InputError naming the file when no line has both
// the user and the sys seconds.
struct ProcessTime {
  double wall_s = -1;  // < 0: the line gives none
  double user_s = 0, sys_s = 0;
  double cpu_s() const { return user_s + sys_s; }
};
std::vector<ProcessTime> read_process_times(const std::string& path);
double total_cpu_s(const std::vector<ProcessTime>& t);  // the sum of user + sys over the lines

// A LAMMPS log's timing: each run's "Loop time of T ..." (in order) and the last run's "Output" line of
// its timing breakdown (its dump and thermo output, min over procs, s). Throws InputError naming the file
// when it has no Loop time line, or no Output line after the last one.
struct LoopTiming {
  std::vector<double> loop_s;
  double last_output_s = 0;
  double total_loop_s() const;
  double last_share() const { return loop_s.back() / total_loop_s(); }       // the last run's share of the loop time
  double last_output_share() const { return last_output_s / total_loop_s(); }  // its output's share of it
};
LoopTiming read_loop_timing(const std::string& log_path);

// A LAMMPS input's index variables ("variable NAME index VALUE"), as (name, value) in file order (the scale
// files' step counts). Throws InputError naming the file and line of one whose value is not a number.
std::vector<std::pair<std::string, double>> read_index_variables(const std::string& path);

}  // namespace ngf::io

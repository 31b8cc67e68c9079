#pragma once
// Stopping-height brackets (studies/incline/hstop.sh writes them; ngf-hstop --measured reads them): one
// angle per file, a row per stopping test (theta_deg, n_grains, H_d, result stopped|flowing, tau_run,
// cpu_s; result stopped, flowing, undecided for a test rerun longer, or killed for one cut off before its
// end, whose CPU counts and whose H_d is not read) under a "#theta_deg..." header, and, once the bisection has closed, one line
//   #h_stop <TAB> theta_deg <TAB> H_stops_d <TAB> H_flows_d <TAB> midpoint_d <TAB> half_width_d
// (the thickest layer seen to stop and the thinnest seen to flow). A first line
//   # stopped: <the criterion, the start, kappa and the cell>
// states the protocol that made it (hstop.sh writes it with the file). This file is the reading side's
// one owner; the shell script is the writing side.
#include <string>
#include <vector>

#include "io/byte_source.hpp"

namespace ngf::io {

struct StoppingBracket {
  std::string source;
  std::string protocol;  // the "# stopped: " line's text: the criterion, start, kappa and cell ("" if none)
  double theta_deg = 0;
  double h_stops_d = 0, h_flows_d = 0;  // H/d of the thickest layer that stopped, the thinnest that flowed
  int tests = 0;                        // the stopping tests behind it (reruns counted)
  double cpu_s = 0;                     // their CPU time
  double midpoint_d() const { return 0.5 * (h_stops_d + h_flows_d); }
  double half_width_d() const { return 0.5 * (h_flows_d - h_stops_d); }
};

// The file's tests as they stand (a bisection still running, or closed), for the bisection's next step.
struct StoppingTest {
  double theta_deg = 0, n_grains = 0, h_d = 0, tau_run = 0, cpu_s = 0;
  std::string result;  // stopped, flowing, undecided, killed
  int line = 0;
};
struct StoppingTests {
  std::string source, protocol;
  std::vector<StoppingTest> tests;
  bool closed = false;  // a #h_stop line is there
};
// Throws InputError naming the file and line of a malformed line, a test at another angle or a second
// #h_stop line.
StoppingTests read_stopping_tests(const std::string& path);
StoppingTests read_stopping_tests(ByteSource& src);

// Throws InputError naming the file and line: no #h_stop line (the bisection has not closed), a test
// row at another angle, a bracket the tests contradict (a layer at or above h_flows that stopped, or at
// or below h_stops that flowed), or a malformed line.
StoppingBracket read_stopping_bracket(const std::string& path);
StoppingBracket read_stopping_bracket(ByteSource& src);

}  // namespace ngf::io

#include "io/stopping_brackets.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"
#include "io/table.hpp"

namespace ngf::io {

namespace {
const std::string protocol_prefix = "# stopped: ";
}  // namespace

namespace {
// the file's lines: its tests and protocol into t, the #h_stop line into b (when there is one)
void parse(ByteSource& src, StoppingTests& t, StoppingBracket& b) {
  const std::string text = read_all(src, std::size_t{1} << 24, "a stopping-height bracket");
  t.source = b.source = src.name();
  std::stringstream ss(text);
  std::string line;
  int n = 0;
  auto where = [&](int l) { return b.source + ":" + std::to_string(l) + ": "; };
  auto number = [&](const std::string& s, const char* what) {
    const auto v = core::number_field(s);
    if (!v) throw core::InputError(where(n) + "expected a number for " + what + ", got '" + s + "'");
    return *v;
  };
  while (std::getline(ss, line)) {
    ++n;
    if (line.empty()) continue;
    const auto f = tab_fields(line);
    if (f[0] == "#h_stop") {
      if (f.size() < 4) throw core::InputError(where(n) + "expected #h_stop, theta_deg, H_stops_d, H_flows_d, ...");
      if (t.closed) throw core::InputError(where(n) + "a second #h_stop line (one angle per file)");
      const double th = number(f[1], "theta_deg");  // (a field, not key)
      if (!t.tests.empty() && th != b.theta_deg)
        throw core::InputError(where(n) + "#h_stop at " + core::shortest(th) + " degrees, the tests at " + core::shortest(b.theta_deg));
      b.theta_deg = th;
      b.h_stops_d = number(f[2], "H_stops_d");
      b.h_flows_d = number(f[3], "H_flows_d");
      if (!(b.h_stops_d > 0) || !(b.h_flows_d > b.h_stops_d))
        throw core::InputError(where(n) + "expected 0 < H_stops_d < H_flows_d, got " + core::shortest(b.h_stops_d) + " and " +
                               core::shortest(b.h_flows_d));
      t.closed = true;
      continue;
    }
    if (line.rfind(protocol_prefix, 0) == 0) {
      if (!b.protocol.empty()) throw core::InputError(where(n) + "a second protocol line");
      t.protocol = b.protocol = line.substr(protocol_prefix.size());
      continue;
    }
    if (line[0] == '#') continue;
    if (f.size() < 6) throw core::InputError(where(n) + "expected theta_deg, n_grains, H_d, result, tau_run, cpu_s");
    const double th = number(f[0], "theta_deg");  // (a field, not key)
    if ((!t.tests.empty() || t.closed) && th != b.theta_deg)
      throw core::InputError(where(n) + "a test at " + core::shortest(th) + " degrees in a file of " + core::shortest(b.theta_deg));
    b.theta_deg = th;
    if (f[3] != "stopped" && f[3] != "flowing" && f[3] != "undecided" && f[3] != "killed")
      throw core::InputError(where(n) + "expected the result stopped, flowing, undecided or killed, got '" + f[3] + "'");
    StoppingTest x;
    x.theta_deg = th;
    x.n_grains = number(f[1], "n_grains");
    x.result = f[3];
    // (a killed test was cut off before its end, studies/incline/stop.sh: its CPU only)
    x.h_d = f[3] == "killed" ? 0 : number(f[2], "H_d");
    x.tau_run = number(f[4], "tau_run");
    x.cpu_s = number(f[5], "cpu_s");
    x.line = n;
    t.tests.push_back(x);
  }
}
}  // namespace

StoppingTests read_stopping_tests(ByteSource& src) {
  StoppingTests t;
  StoppingBracket b;
  parse(src, t, b);
  return t;
}
StoppingTests read_stopping_tests(const std::string& path) {
  auto src = open_source(path);
  return read_stopping_tests(*src);
}

StoppingBracket read_stopping_bracket(ByteSource& src) {
  StoppingTests t;
  StoppingBracket b;
  parse(src, t, b);
  for (const auto& x : t.tests) {
    b.cpu_s += x.cpu_s;
    ++b.tests;
  }
  if (!t.closed)
    throw core::InputError(b.source + ": no #h_stop line: the bisection has not closed (" + std::to_string(b.tests) +
                           " tests so far)");
  for (const auto& x : t.tests) {
    if (x.result == "stopped" && x.h_d > b.h_stops_d)
      throw core::InputError(b.source + ":" + std::to_string(x.line) + ": a layer of " + core::shortest(x.h_d) +
                             " d stopped, above the bracket's " + core::shortest(b.h_stops_d) + " d");
    if (x.result == "flowing" && x.h_d < b.h_flows_d)
      throw core::InputError(b.source + ":" + std::to_string(x.line) + ": a layer of " + core::shortest(x.h_d) +
                             " d flowed, below the bracket's " + core::shortest(b.h_flows_d) + " d");
  }
  return b;
}

StoppingBracket read_stopping_bracket(const std::string& path) {
  auto src = open_source(path);
  return read_stopping_bracket(*src);
}

}  // namespace ngf::io

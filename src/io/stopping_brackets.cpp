#include "io/stopping_brackets.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"

namespace ngf::io {

namespace {
const std::string protocol_prefix = "# stopped: ";
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  std::string x;
  while (std::getline(ss, x, '\t')) f.push_back(x);
  return f;
}
}  // namespace

StoppingBracket read_stopping_bracket(ByteSource& src) {
  const std::string text = read_all(src, std::size_t{1} << 24, "a stopping-height bracket");
  StoppingBracket b;
  b.source = src.name();
  struct Test { double h; bool stopped; int line; };
  std::vector<Test> tests;
  bool closed = false;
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
    const auto f = fields(line);
    if (f[0] == "#h_stop") {
      if (f.size() < 4) throw core::InputError(where(n) + "expected #h_stop, theta_deg, H_stops_d, H_flows_d, ...");
      if (closed) throw core::InputError(where(n) + "a second #h_stop line (one angle per file)");
      const double th = number(f[1], "theta_deg");
      if (!tests.empty() && th != b.theta_deg)
        throw core::InputError(where(n) + "#h_stop at " + core::shortest(th) + " degrees, the tests at " + core::shortest(b.theta_deg));
      b.theta_deg = th;
      b.h_stops_d = number(f[2], "H_stops_d");
      b.h_flows_d = number(f[3], "H_flows_d");
      if (!(b.h_stops_d > 0) || !(b.h_flows_d > b.h_stops_d))
        throw core::InputError(where(n) + "expected 0 < H_stops_d < H_flows_d, got " + core::shortest(b.h_stops_d) + " and " +
                               core::shortest(b.h_flows_d));
      closed = true;
      continue;
    }
    if (line.rfind(protocol_prefix, 0) == 0) {
      if (!b.protocol.empty()) throw core::InputError(where(n) + "a second protocol line");
      b.protocol = line.substr(protocol_prefix.size());
      continue;
    }
    if (line[0] == '#') continue;
    if (f.size() < 6) throw core::InputError(where(n) + "expected theta_deg, n_grains, H_d, result, tau_run, cpu_s");
    const double th = number(f[0], "theta_deg");
    if ((!tests.empty() || closed) && th != b.theta_deg)
      throw core::InputError(where(n) + "a test at " + core::shortest(th) + " degrees in a file of " + core::shortest(b.theta_deg));
    b.theta_deg = th;
    if (f[3] != "stopped" && f[3] != "flowing" && f[3] != "undecided" && f[3] != "killed")
      throw core::InputError(where(n) + "expected the result stopped, flowing, undecided or killed, got '" + f[3] + "'");
    b.cpu_s += number(f[5], "cpu_s");
    ++b.tests;
    if (f[3] == "killed") continue;  // cut off before its end (studies/incline/stop.sh): its CPU only
    if (f[3] != "undecided") tests.push_back({number(f[2], "H_d"), f[3] == "stopped", n});  // (rerun longer)
  }
  if (!closed)
    throw core::InputError(b.source + ": no #h_stop line: the bisection has not closed (" + std::to_string(b.tests) +
                           " tests so far)");
  for (const Test& t : tests) {
    if (t.stopped && t.h > b.h_stops_d)
      throw core::InputError(where(t.line) + "a layer of " + core::shortest(t.h) + " d stopped, above the bracket's " +
                             core::shortest(b.h_stops_d) + " d");
    if (!t.stopped && t.h < b.h_flows_d)
      throw core::InputError(where(t.line) + "a layer of " + core::shortest(t.h) + " d flowed, below the bracket's " +
                             core::shortest(b.h_flows_d) + " d");
  }
  return b;
}

StoppingBracket read_stopping_bracket(const std::string& path) {
  auto src = open_source(path);
  return read_stopping_bracket(*src);
}

}  // namespace ngf::io

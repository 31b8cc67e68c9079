// ngf-study bracket: the stopping-height bisection's next step (stats/bracket.hpp) from the tests so far;
// ngf-study halves: a per-part series' halves and their drift (the steady inclines); ngf-study goal: a
// chain's sampling goal.
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"
#include "io/byte_source.hpp"
#include "stats/group_mean.hpp"
#include "io/stopping_brackets.hpp"
#include "stats/bracket.hpp"
#include "tools/study_command.hpp"

namespace ngf::tools {

std::string run_study_bracket(const BracketOptions& opt) {
  if (!(opt.grains_per_row > 0) || !(opt.lo_grains > 0) || !(opt.hi_grains > opt.lo_grains))
    throw core::UsageError("expected 0 < the thin end's grains < the thick end's, and grains per row > 0");
  const auto row_of = [&](double n) { return static_cast<long>(std::ceil(n / opt.grains_per_row)); };
  io::StoppingTests t;
  if (std::filesystem::exists(opt.tests)) t = io::read_stopping_tests(opt.tests);
  if (t.closed) return "done\n";  // (its #h_stop line is there: nothing to run)
  std::vector<stats::BracketTest> tests;
  for (const auto& x : t.tests) {
    if (x.result == "killed") continue;
    const auto r = x.result == "stopped"   ? stats::BracketTest::below
                   : x.result == "flowing" ? stats::BracketTest::above
                                           : stats::BracketTest::undecided;
    tests.push_back({row_of(x.n_grains), r, x.h_d, x.tau_run});
  }
  const long lo = row_of(opt.lo_grains), hi = row_of(opt.hi_grains);
  const stats::BracketStep s = stats::next_bracket_step(tests, lo, hi, opt.tolerance_d, opt.first_tau);
  switch (s.kind) {
    case stats::BracketStep::test: {
      // the ends as given; a layer between them as whole rows
      const double n = s.candidate == lo ? opt.lo_grains : s.candidate == hi ? opt.hi_grains : s.candidate * opt.grains_per_row;
      return "test\t" + core::shortest(n) + "\t" + core::shortest(s.duration) + "\n";
    }
    case stats::BracketStep::closed:
      return "#h_stop\t" + core::shortest(t.tests.front().theta_deg) + "\t" + core::shortest(s.x_below) + "\t" +
             core::shortest(s.x_above) + "\t" + core::format("%.3f", s.midpoint()) + "\t" + core::format("%.3f", s.half_width()) + "\n";
    case stats::BracketStep::failed: break;
  }
  throw core::InputError(t.source + ": " + s.why + " (the ends " + core::shortest(opt.lo_grains) + " and " +
                         core::shortest(opt.hi_grains) + " grains)");
}

GoalResult run_study_goal(const GoalOptions& opt) {
  const study::GoalState s = study::sampling_goal(io::read_profile(opt.profile), opt.goal);
  return {study::goal_reckoning(s, opt.goal) + "\n", s.met};
}

std::string run_study_halves(const std::string& path) {
  auto src = io::open_source(path);
  const std::string text = io::read_all(*src, std::size_t{1} << 24, "a per-part series");
  std::map<double, double> by_part;  // (the last line of a part counts)
  std::size_t line = 0, a = 0;
  while (a < text.size()) {
    const std::size_t b = std::min(text.find('\n', a), text.size());
    const std::string l = text.substr(a, b - a);
    a = b + 1;
    ++line;
    if (l.empty() || l[0] == '#') continue;
    const auto sp = l.find(' ');
    const auto part = sp == std::string::npos ? std::nullopt : core::number_field(l.substr(0, sp));
    const auto value = sp == std::string::npos ? std::nullopt : core::number_field(l.substr(sp + 1));
    if (!part || !value) throw core::InputError(src->name() + ":" + std::to_string(line) + ": expected 'PART VALUE', got '" + l + "'");
    by_part[*part] = *value;
  }
  if (by_part.size() < 2)
    throw core::InputError(src->name() + ": " + std::to_string(by_part.size()) + " part(s): fewer than 2, no halves to compare");
  std::vector<double> v;
  for (const auto& [p, x] : by_part) v.push_back(x);
  const stats::Halves h = stats::halves(v);
  return core::format("%.6g", h.first) + "\t" + core::format("%.6g", h.second) + "\t" + core::format("%.4f", h.drift) + "\n";
}

}  // namespace ngf::tools

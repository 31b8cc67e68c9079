#include "stats/bracket.hpp"

#include <algorithm>

namespace ngf::stats {

namespace {
// the candidate's first decided test, or the duration of its next run
struct Decision {
  const BracketTest* decided = nullptr;
  double next_duration = 0;
};
Decision decide(const std::vector<BracketTest>& tests, long c, double first_duration) {
  Decision d;
  double longest_undecided = 0;
  for (const auto& t : tests) {
    if (t.candidate != c) continue;
    if (t.result != BracketTest::undecided) {
      d.decided = &t;
      return d;
    }
    longest_undecided = std::max(longest_undecided, t.duration);
  }
  d.next_duration = longest_undecided > 0 ? 2 * longest_undecided : first_duration;
  return d;
}
}  // namespace

BracketStep next_bracket_step(const std::vector<BracketTest>& tests, long lo, long hi, double tolerance, double first_duration) {
  BracketStep s;
  if (!(lo < hi)) {
    s.why = "the thin end is not below the thick end";
    return s;
  }
  auto ask = [&](long c) {
    BracketStep t;
    t.kind = BracketStep::test;
    t.candidate = c;
    t.duration = decide(tests, c, first_duration).next_duration;
    return t;
  };
  const Decision dl = decide(tests, lo, first_duration);
  if (!dl.decided) return ask(lo);
  if (dl.decided->result != BracketTest::below) {
    s.why = "the thin end did not stop";
    return s;
  }
  const Decision dh = decide(tests, hi, first_duration);
  if (!dh.decided) return ask(hi);
  if (dh.decided->result != BracketTest::above) {
    s.why = "the thick end did not flow";
    return s;
  }
  long b = lo, a = hi;
  double xb = dl.decided->x, xa = dh.decided->x;
  while (xa - xb > tolerance && a - b > 1) {
    const long mid = (b + a) / 2;
    const Decision dm = decide(tests, mid, first_duration);
    if (!dm.decided) {
      BracketStep t = ask(mid);
      t.below = b, t.above = a, t.x_below = xb, t.x_above = xa;
      return t;
    }
    if (dm.decided->result == BracketTest::below)
      b = mid, xb = dm.decided->x;
    else
      a = mid, xa = dm.decided->x;
  }
  s.kind = BracketStep::closed;
  s.below = b, s.above = a, s.x_below = xb, s.x_above = xa;
  s.at_resolution = !(xa - xb <= tolerance);
  return s;
}

}  // namespace ngf::stats

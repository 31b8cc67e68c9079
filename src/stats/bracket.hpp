#pragma once
// A bisection for a threshold on a lattice of candidates (the incline deck's whole rows of grains): each
// test of a candidate finds it below the threshold (the layer stops), above it (it flows), or undecided
// (it went quiet too late: run again twice as long), with a measured position x (the layer's H/d). The
// search state says what to test next, or that the bracket is closed: the thickest layer below and the
// thinnest above are within the tolerance in x, or adjacent on the lattice.
#include <optional>
#include <string>
#include <vector>

namespace ngf::stats {

struct BracketTest {
  long candidate = 0;
  enum Result { below, above, undecided } result = undecided;
  double x = 0;         // the measured position (read for decided tests)
  double duration = 0;  // how long it ran
};

struct BracketStep {
  enum Kind { test, closed, failed } kind = failed;
  long candidate = 0;   // test: the candidate to run next
  double duration = 0;  // test: for how long (an undecided one's rerun: twice its longest)
  double x_below = 0, x_above = 0;  // closed (and open): the bracket so far
  long below = 0, above = 0;        // its candidates
  bool at_resolution = false;       // closed: adjacent candidates, the tolerance not reached
  std::string why;                  // failed: what the tests contradict
  double midpoint() const { return 0.5 * (x_below + x_above); }
  double half_width() const { return 0.5 * (x_above - x_below); }
};

// lo must be below the threshold and hi above it (else failed); tolerance in x; first_duration for a
// candidate never tested. A candidate tested more than once takes its first decided result (a test is
// deterministic: the same candidate, seed and criterion give the same result).
BracketStep next_bracket_step(const std::vector<BracketTest>& tests, long lo, long hi, double tolerance, double first_duration);

}  // namespace ngf::stats

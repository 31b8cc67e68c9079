#pragma once
// What a shorter window would have cost (the systematics' cost curve, studies/systematics/run.sh): a
// chain's CPU time splits into the steps before sampling, paid whatever is sampled, and the sampled
// steps; the first fraction x of the window costs cpu * (steps - sampled + x sampled) / steps.
namespace ngf::study {

struct ChainCost {
  double cpu_h = 0;         // the chain's ledger
  double steps = 0;         // all the steps it ran (its log)
  double sampled_steps = 0; // of them, the sampled window's
};
double cost_of_window_fraction(const ChainCost& c, double fraction);

}  // namespace ngf::study

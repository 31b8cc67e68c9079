#include "study/cost.hpp"

namespace ngf::study {

double cost_of_window_fraction(const ChainCost& c, double x) {
  return c.cpu_h * (c.steps - c.sampled_steps + x * c.sampled_steps) / c.steps;
}

}  // namespace ngf::study

#include "stats/group_mean.hpp"

#include <cmath>
#include <stdexcept>

#include "stats/jackknife.hpp"

namespace ngf::stats {

namespace {
double mean_of(std::span<const double> v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
}  // namespace

GroupMean jackknife_group_mean(std::span<const double> values, const std::vector<std::vector<double>>& replicates) {
  if (values.empty()) throw std::invalid_argument("a group mean of no layers");
  GroupMean g;
  g.count = values.size();
  g.mean = mean_of(values);
  Jackknife jk;
  for (const auto& r : replicates) {
    if (r.size() != values.size()) throw std::invalid_argument("a jackknife replicate lacks layers of the group");
    jk.add(mean_of(r));
  }
  g.standard_error = jk.standard_error();
  return g;
}

long Bins::index(double x) const { return static_cast<long>(std::floor((x - lo) / width)); }

}  // namespace ngf::stats

namespace ngf::stats {

Halves halves(std::span<const double> v) {
  if (v.size() < 2) throw std::invalid_argument("a series of fewer than 2 values has no halves");
  Halves h;
  h.each = v.size() / 2;
  for (std::size_t k = 0; k < h.each; ++k) {
    h.first += v[k] / static_cast<double>(h.each);
    h.second += v[v.size() - h.each + k] / static_cast<double>(h.each);
  }
  h.drift = (h.second - h.first) / ((h.first + h.second) / 2);
  return h;
}

}  // namespace ngf::stats

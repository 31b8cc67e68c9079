#pragma once
// A mean over a group of layers (the dense layers of a flow, a bin in Phi_s) with its error from a
// delete-one-part jackknife: the flow's parts averaged again with one part left out each time, and the
// same layers' mean in each. The layers' own errors are not independent (neighbouring layers share the
// shear-rate stencil and the Phi smoothing, a creeping core moves as one), the jackknife over parts is.
#include <cstddef>
#include <span>
#include <vector>

namespace ngf::stats {

struct GroupMean {
  double mean = 0, standard_error = 0;  // standard_error 0: fewer than 2 replicates
  std::size_t count = 0;
};
// values: the group's layers in the analysis of all parts; replicates[k]: the same layers, in the same
// order, with part k left out. Throws std::invalid_argument when a replicate has another count of layers
// or the group is empty.
GroupMean jackknife_group_mean(std::span<const double> values, const std::vector<std::vector<double>>& replicates);

// Bins of a stated width from lo: the index of x's bin (floor((x - lo)/width)), and its edges.
struct Bins {
  double lo = 0, width = 1;
  long index(double x) const;
  double lower(long k) const { return lo + width * static_cast<double>(k); }
  double upper(long k) const { return lo + width * static_cast<double>(k + 1); }
};

}  // namespace ngf::stats

namespace ngf::stats {

// A series' steadiness by its halves: the mean of its first floor(n/2) values against that of its last
// floor(n/2) (the middle one of an odd count in neither), and the drift between them relative to their mean,
// (second - first)/((first + second)/2). Throws std::invalid_argument with fewer than 2 values.
struct Halves {
  double first = 0, second = 0, drift = 0;
  std::size_t each = 0;
};
Halves halves(std::span<const double> series);

}  // namespace ngf::stats

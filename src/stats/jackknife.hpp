#pragma once
// The delete-one jackknife (Efron & Stein): m estimates theta_k of a quantity, each made with one of m
// blocks left out (a profile's blocks of frames, a chain's parts, the flows of a fit), give the error of
// the estimate from all m blocks as sqrt((m - 1)/m * sum_k (theta_k - mean)^2). The project's one
// implementation: the profile's errors (averaging), F's ln I slope (rheology) and the studies' means
// and shifts use it.
#include <cstddef>
#include <span>

namespace ngf::stats {

// The leave-one-out estimates, added one at a time: Welford's running mean and sum of squares (no
// cancellation for a quantity whose error is tiny beside its value, such as a packing fraction).
class Jackknife {
 public:
  void add(double estimate) {
    ++n_;
    const double delta = estimate - mean_;
    mean_ += delta / static_cast<double>(n_);
    m2_ += delta * (estimate - mean_);
  }
  std::size_t count() const { return n_; }
  double mean() const { return mean_; }  // of the leave-one-out estimates
  // the jackknife's standard error; 0 with fewer than 2 estimates (no error can be told)
  double standard_error() const;

 private:
  std::size_t n_ = 0;
  double mean_ = 0, m2_ = 0;
};

// The standard error from the leave-one-out estimates (0 with fewer than 2).
double jackknife_se(std::span<const double> leave_one_out);

}  // namespace ngf::stats

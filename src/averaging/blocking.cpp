#include "averaging/blocking.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace ngf::averaging {

namespace {

// Blocking levels of the last 2^d values: per level i (block means of 2^i values) the term
// n_i (gamma_i / s_i)^2 of Jonsson's M statistic, gamma_i the lag-1 autocovariance and s_i the
// variance of the level's series. A constant series (no variance above round-off) gives zeros.
std::vector<double> level_terms(std::span<const double> x, int d) {
  const std::size_t n0 = std::size_t(1) << d;
  std::vector<double> y(x.end() - n0, x.end());
  double mu = 0;
  for (double v : y) mu += v;
  mu /= n0;
  std::vector<double> term(d, 0.0);
  double s0 = -1;
  for (int i = 0; i < d; ++i) {
    const std::size_t n = y.size();
    double s = 0, g = 0;
    for (std::size_t j = 0; j < n; ++j) s += (y[j] - mu) * (y[j] - mu);
    for (std::size_t j = 0; j + 1 < n; ++j) g += (y[j] - mu) * (y[j + 1] - mu);
    s /= n;
    g /= n;
    if (s0 < 0) s0 = s;
    if (!(s0 > 1e-24 * mu * mu) || !(s > 0)) return std::vector<double>(d, 0.0);
    term[i] = n * (g / s) * (g / s);
    for (std::size_t j = 0; j < n / 2; ++j) y[j] = 0.5 * (y[2 * j] + y[2 * j + 1]);
    y.resize(n / 2);
  }
  return term;
}

int levels_for(std::size_t n) {
  int d = 0;
  while ((std::size_t(2) << d) <= n) ++d;  // 2^d <= n
  return d;
}

}  // namespace

std::size_t optimal_block_length(std::span<const double> x, bool* settled) {
  return optimal_block_length_pooled({x}, settled);
}

std::size_t optimal_block_length_pooled(const std::vector<std::span<const double>>& xs, bool* settled) {
  if (settled) *settled = false;
  if (xs.empty()) return 1;
  std::size_t n = xs.front().size();
  for (const auto& x : xs) n = std::min(n, x.size());
  if (n < 4) return 1;
  const int d = levels_for(n);
  std::vector<double> term(d, 0.0);
  for (const auto& x : xs) {
    const auto t = level_terms(x.subspan(x.size() - n), d);
    for (int i = 0; i < d; ++i) term[i] += t[i];
  }
  const double m = static_cast<double>(xs.size());
  // first level k whose M_k = sum_{i>=k} term_i is compatible with chi^2 of m (d - k) degrees of
  // freedom at 99 %: the block means of 2^k values show no lag-1 correlation
  std::vector<double> Mk(d);
  double M = 0;
  for (int i = d - 1; i >= 0; --i) Mk[i] = (M += term[i]);
  for (int k = 0; k < d - 1; ++k) {
    if (Mk[k] < gsl_cdf_chisq_Pinv(0.99, m * (d - k))) {
      if (settled) *settled = true;
      return std::size_t(1) << k;
    }
  }
  return std::size_t(1) << (d > 1 ? d - 2 : 0);  // keep >= 4 blocks
}

MeanError block_mean_error(std::span<const double> x, std::size_t block_length) {
  if (block_length == 0) throw core::UsageError("block length must be positive");
  const std::size_t nb = x.size() / block_length;
  if (nb < 2) throw core::UsageError("block averaging needs at least 2 blocks (" + std::to_string(x.size()) +
                                     " values, blocks of " + std::to_string(block_length) + ")");
  const std::size_t start = x.size() - nb * block_length;
  std::vector<double> m(nb, 0.0);
  for (std::size_t b = 0; b < nb; ++b) {
    double s = 0;
    for (std::size_t j = 0; j < block_length; ++j) s += x[start + b * block_length + j];
    m[b] = s / block_length;
  }
  double mean = 0;
  for (double v : m) mean += v;
  mean /= nb;
  double var = 0;
  for (double v : m) var += (v - mean) * (v - mean);
  var /= (nb - 1);
  return {mean, std::sqrt(var / nb), block_length, nb};
}

}  // namespace ngf::averaging

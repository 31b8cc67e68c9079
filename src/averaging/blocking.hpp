#pragma once
// Standard errors of time averages of correlated frames, by block averaging.
#include <cstddef>
#include <span>
#include <vector>

namespace ngf::averaging {

// Block length (frames per block, a power of two) beyond which block means are uncorrelated, from
// the data: the automated blocking test of Jonsson, Phys. Rev. E 98, 043304 (2018). The series is
// cut to its last 2^n values for the test. Returns 1 for fewer than 4 values; with a series too
// short for the test to settle it returns the length leaving 4 blocks and sets *settled = false.
std::size_t optimal_block_length(std::span<const double> x, bool* settled = nullptr);

// The same test pooled over several series with one correlation time (the layers of a flow): the
// statistics add up, so a few hundred frames of many layers resolve correlations that one short
// series cannot. Series are cut to the shortest; constant series contribute nothing.
std::size_t optimal_block_length_pooled(const std::vector<std::span<const double>>& xs, bool* settled = nullptr);

struct MeanError {
  double mean = 0;
  double standard_error = 0;
  std::size_t block_length = 1, blocks = 0;
};

// Mean and standard error from the means of consecutive blocks of block_length values; uses the
// last blocks*block_length values (a partial block at the start is dropped). Needs >= 2 blocks.
MeanError block_mean_error(std::span<const double> x, std::size_t block_length);

}  // namespace ngf::averaging

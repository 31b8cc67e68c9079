#include "study/surface_condition.hpp"

#include <stdexcept>

#include "stats/beats.hpp"

namespace ngf::study {

SurfaceChoice choose_surface(const std::vector<std::array<double, 2>>& band_rms) {
  if (band_rms.empty()) throw std::invalid_argument("choose_surface: no steady incline");
  SurfaceChoice c;
  for (const auto& r : band_rms)
    for (int k = 0; k < 2; ++k) c.mean_band_rms[k] += r[k] / static_cast<double>(band_rms.size());
  c.selected = c.mean_band_rms[1] < c.mean_band_rms[0] ? 1 : 0;
  c.decisive = stats::beats(c.mean_band_rms[c.selected], c.mean_band_rms[1 - c.selected]);
  return c;
}

}  // namespace ngf::study

#pragma once
// Which free-surface condition the steady inclines select (issue 47): g' = 0 (the condition fixed before the
// data, Kamrin & Henann's as we read it; their paper's text was not available to us) or g = 0 at the free
// surface (what g_loc ~ sqrt(P) -> 0 there suggests). Decided by data that are not the stopping brackets: each
// steady incline's NGF solution under each condition (the calibration's mu(I) and A, nothing refitted) against
// its measured g(z) in the top band of its compared layers. The rule, stated before the numbers: the
// condition with the smaller mean over the inclines of the band's RMS ln(g_pde/g_dem) is selected; the
// selection is decisive when it beats the other by the project's factor (stats::beats), else it is a lean.
#include <array>
#include <vector>

namespace ngf::study {

inline constexpr double surface_band_d = 4;  // the top band: the compared nodes within this many d of the highest

struct SurfaceChoice {
  std::array<double, 2> mean_band_rms{0, 0};  // [zero_flux, zero_fluidity], over the inclines
  int selected = 0;                            // 0: g' = 0, 1: g = 0
  bool decisive = false;
};
// band_rms[i] = {incline i's band RMS under g' = 0, under g = 0}. Throws std::invalid_argument when empty.
SurfaceChoice choose_surface(const std::vector<std::array<double, 2>>& band_rms);

}  // namespace ngf::study

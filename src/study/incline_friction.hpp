#pragma once
// The friction an incline's layers carry against the slope's (issue 47): on a steady incline the balance
// gives sigma_xz/sigma_zz = tan theta, while the mu the calibration uses, tau/P from the deviator, exceeds
// it by the normal-stress differences. The ratio (tau/P)/tan theta over the flow's unflagged layers puts
// the h_stop prediction, made in tan theta, on the calibration's mu.
#include <cstddef>

#include "io/profile_format.hpp"

namespace ngf::study {

struct FrictionRatio {
  double theta_deg = 0;
  double mean = 0, sd = 0;  // (tau/P)/tan theta: the unflagged layers' mean and standard deviation
  std::size_t layers = 0;
};
// Throws InputError naming the profile when it has no theta_deg or no unflagged layer.
FrictionRatio friction_over_slope(const io::ProfileFile& incline);

}  // namespace ngf::study

#pragma once
// Exact geometry of a sphere cut by horizontal planes.
#include <cmath>
#include <numbers>

namespace ngf::binning {

// Area of the sphere's cross-section with the plane at height dz from its centre (the paper's weight).
inline double cross_section_area(double radius, double dz) {
  const double s = radius * radius - dz * dz;
  return s > 0 ? std::numbers::pi * s : 0.0;
}

// Volume of the sphere (centre zc) between the planes z = a and z = b (a <= b), exactly.
inline double sphere_slab_volume(double radius, double zc, double a, double b) {
  const double lo = std::fmax(a - zc, -radius), hi = std::fmin(b - zc, radius);
  if (hi <= lo) return 0.0;
  auto prim = [radius](double t) { return radius * radius * t - t * t * t / 3.0; };
  return std::numbers::pi * (prim(hi) - prim(lo));
}

inline double sphere_volume(double diameter) { return std::numbers::pi / 6.0 * diameter * diameter * diameter; }

}  // namespace ngf::binning

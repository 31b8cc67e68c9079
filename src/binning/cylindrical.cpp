#include "binning/cylindrical.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace ngf::binning {

namespace {
// the area of a circle's segment of height h (0 <= h <= 2R) in the angle it subtends, R^2 (theta - sin theta
// cos theta), theta = acos(1 - h/R) = 2 asin(sqrt(h/(2R))); a series where theta is small (a thin
// segment of a large circle: a shell's boundary cutting a grain), which the difference would cancel
double segment_area(double R, double h) {
  const double t = 2 * std::asin(std::sqrt(std::clamp(h / (2 * R), 0.0, 1.0)));
  if (t < 1e-2) {
    const double t3 = t * t * t;
    return R * R * (2 * t3 / 3 - 2 * t3 * t * t / 15 + 4 * t3 * t3 * t / 315);
  }
  return R * R * (t - std::sin(t) * std::cos(t));
}
}  // namespace

double disk_overlap_area(double a, double s, double r) {
  if (!(a > 0) || !(r > 0)) return 0;
  if (s >= a + r) return 0;
  if (s <= std::abs(r - a)) return std::numbers::pi * std::min(a, r) * std::min(a, r);
  // the lens: a segment of each circle, cut by the common chord; the segments' heights in a form that
  // does not cancel (h_a = a - (s^2 + a^2 - r^2)/(2 s), h_r likewise)
  const double h_a = (r * r - (s - a) * (s - a)) / (2 * s), h_r = (a * a - (s - r) * (s - r)) / (2 * s);
  return segment_area(a, h_a) + segment_area(r, h_r);
}

namespace {
// 20-point Gauss-Legendre on [-1, 1]
constexpr std::array<double, 10> kX = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271,
                                        0.6360536807265150, 0.7463319064601508, 0.8391169718222188, 0.9122344282513259,
                                        0.9639719272779138, 0.9931285991850949};
constexpr std::array<double, 10> kW = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766,
                                        0.1181945319615184, 0.1019301198172404, 0.0832767415767048, 0.0626720483341091,
                                        0.0406014298003869, 0.0176140071391521};

// integral of f over [lo, hi] in u = the sphere's height, substituted h = R sin(t) on the pieces so that
// the slices' radius sqrt(R^2 - h^2) = R cos(t) is smooth at the poles
template <class F>
double gauss(double lo, double hi, F&& f) {
  const double m = 0.5 * (lo + hi), w = 0.5 * (hi - lo);
  double s = 0;
  for (std::size_t k = 0; k < kX.size(); ++k) s += kW[k] * (f(m - w * kX[k]) + f(m + w * kX[k]));
  return s * w;
}
}  // namespace

double sphere_volume_within_radius(double s, double R, double r, double z1, double z2) {
  if (!(R > 0) || !(r > 0)) return 0;
  const double lo_h = std::max(-R, z1), hi_h = std::min(R, z2);
  if (!(hi_h > lo_h)) return 0;
  // in t = asin(h / R): dh = R cos t dt, the slice's radius R cos t
  const double t_lo = std::asin(std::clamp(lo_h / R, -1.0, 1.0)), t_hi = std::asin(std::clamp(hi_h / R, -1.0, 1.0));
  // the kinks: where a slice's circle (radius R cos t) starts to cross r (R cos t = |r - s|) and where it
  // reaches beyond it (R cos t = r + s); split there
  std::vector<double> cuts = {t_lo, t_hi};
  for (double rho : {std::abs(r - s), r + s})
    if (rho < R) {
      const double t = std::acos(rho / R);
      for (double c : {-t, t})
        if (c > t_lo && c < t_hi) cuts.push_back(c);
    }
  std::sort(cuts.begin(), cuts.end());
  // (at a kink the lens area goes as |t - t_c|^(3/2): each piece's ends get pieces of their own, an eighth
  // and a 64th of its length, so that the quadrature's error stays below 1e-7 of the sphere's volume)
  auto slice = [&](double t) { return disk_overlap_area(R * std::cos(t), s, r) * R * std::cos(t); };
  double v = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double a = cuts[k], b = cuts[k + 1], w = b - a;
    const double x[] = {a, a + w / 64, a + w / 8, b - w / 8, b - w / 64, b};
    for (int j = 0; j < 5; ++j) v += gauss(x[j], x[j + 1], slice);
  }
  return v;
}

double sphere_volume_within_radius(double s, double R, double r) { return sphere_volume_within_radius(s, R, r, -R, R); }

PolarPosition polar_position(const CylinderAxis& a, double x, double y) {
  const double dx = x - a.x0, dy = y - a.y0;
  return {std::hypot(dx, dy), std::atan2(dy, dx)};
}

std::array<double, 3> polar_components(const std::array<double, 3>& v, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {v[0] * c + v[1] * s, -v[0] * s + v[1] * c, v[2]};
}

std::array<double, 6> polar_stress(const std::array<double, 6>& t, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  const double xx = t[0], yy = t[1], zz = t[2], xy = t[3], xz = t[4], yz = t[5];
  return {xx * c * c + 2 * xy * s * c + yy * s * s,   // rr
          xx * s * s - 2 * xy * s * c + yy * c * c,   // theta theta
          zz,                                          // zz
          (yy - xx) * s * c + xy * (c * c - s * s),    // r theta
          xz * c + yz * s,                             // r z
          -xz * s + yz * c};                           // theta z
}

}  // namespace ngf::binning

#include "averaging/selection.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "core/error.hpp"
#include "core/number.hpp"

namespace ngf::averaging {

namespace {
bool parse_double(const std::string& s, double& x) {
  const auto v = core::to_number(s);
  if (v) x = *v;
  return v.has_value();
}
bool parse_long(const std::string& s, long long& x) {
  const auto v = core::to_integer<long long>(s);
  if (v) x = *v;
  return v.has_value();
}
}  // namespace

std::optional<FrameSpec> parse_frame_spec(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return std::nullopt;
  std::string a = spec.substr(0, colon), b = spec.substr(colon + 1), c;
  if (const auto second = b.find(':'); second != std::string::npos) {
    c = b.substr(second + 1);
    b = b.substr(0, second);
  }
  FrameSpec f;
  f.text = spec;
  long long v;
  if (!a.empty()) {
    if (!parse_long(a, v)) return std::nullopt;
    f.first = v;
  }
  if (!b.empty()) {
    if (!parse_long(b, v)) return std::nullopt;
    f.last = v;
  }
  if (!c.empty()) {
    if (!parse_long(c, v) || v < 1) return std::nullopt;
    f.stride = static_cast<std::size_t>(v);
  }
  return f;
}

FrameRange frame_range(const FrameSpec& spec, std::size_t frames) {
  const long long n = static_cast<long long>(frames);
  auto index = [&](const std::optional<long long>& t, long long dflt) {
    if (!t) return dflt;
    long long v = *t;
    if (v < 0) v += n;
    return std::min(std::max(v, 0LL), n);
  };
  FrameRange r;
  r.first = static_cast<std::size_t>(index(spec.first, 0));
  r.last = static_cast<std::size_t>(index(spec.last, n));
  r.stride = spec.stride;
  r.reason = "frames " + spec.text;
  return r;
}

io::LayerSeries thin_frames(const io::LayerSeries& s, std::size_t first, std::size_t last, std::size_t stride) {
  io::LayerSeries t;
  t.source = s.source;
  t.attributes = s.attributes;
  t.layer_width = s.layer_width;
  t.n_layers = s.n_layers;
  for (std::size_t f = first; f < last && f < s.frames(); f += stride) t.append_frame(s, f);
  return t;
}

std::optional<TimeWindow> parse_time_window(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return std::nullopt;
  TimeWindow w;
  w.text = spec;
  const std::string a = spec.substr(0, colon), b = spec.substr(colon + 1);
  double t;
  if (!a.empty()) {
    if (!parse_double(a, t)) return std::nullopt;
    w.t0 = t;
  }
  if (!b.empty()) {
    if (!parse_double(b, t)) return std::nullopt;
    w.t1 = t;
  }
  return w;
}

FrameRange select_time_window(const TimeWindow& w, const std::vector<double>& time) {
  const double t0 = w.t0.value_or(-std::numeric_limits<double>::infinity());
  const double t1 = w.t1.value_or(std::numeric_limits<double>::infinity());
  FrameRange r;
  r.first = time.size();
  r.last = 0;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] >= t0 && time[i] <= t1) {
      r.first = std::min(r.first, i);
      r.last = i + 1;
    }
  if (r.last == 0) r.first = 0;
  r.reason = "time window " + w.text + " s";
  return r;
}

std::size_t mser_truncation(std::span<const double> x) {
  constexpr std::size_t batch = 5;
  const std::size_t nb = x.size() / batch;
  if (nb < 4) return 0;
  const std::size_t start = x.size() - nb * batch;  // batches aligned to the end
  std::vector<double> y(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    double s = 0;
    for (std::size_t j = 0; j < batch; ++j) s += x[start + b * batch + j];
    y[b] = s / batch;
  }
  // suffix sums give each candidate's statistic in O(1)
  std::vector<double> s1(nb + 1, 0.0), s2(nb + 1, 0.0);
  for (std::size_t b = nb; b-- > 0;) {
    s1[b] = s1[b + 1] + y[b];
    s2[b] = s2[b + 1] + y[b] * y[b];
  }
  std::size_t best = 0;
  double best_z = std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d <= nb / 2; ++d) {
    const double m = static_cast<double>(nb - d);
    const double var = std::max(0.0, s2[d] - s1[d] * s1[d] / m);
    const double z = var / (m * m);
    if (z < best_z) {
      best_z = z;
      best = d;
    }
  }
  return best == 0 ? 0 : start + best * batch;
}

FrameRange detect_steady(const io::LayerSeries& s, std::size_t first, std::size_t last) {
  const std::size_t N = last > first ? last - first : 0;
  std::vector<double> gap(N), szz(N), vx(N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t f = first + i;
    gap[i] = s.wall_top_z[f] - s.wall_bottom_z[f];
    double a = 0, b = 0, wsum = 0;
    for (int k = 0; k < s.n_layers; ++k) {
      const double h = s.origin_z[f] + (k + 0.5) * s.layer_width - s.wall_bottom_z[f];
      if (h <= 0 || h >= gap[i]) continue;
      const double phi = s.at(io::packing_fraction, f, k);
      a += s.at(io::stress_contact_zz, f, k) + s.at(io::stress_kinetic_zz, f, k);
      b += phi * s.at(io::velocity_x, f, k);
      wsum += phi;
    }
    szz[i] = a;
    vx[i] = wsum > 0 ? b / wsum : 0;
  }
  const std::size_t tg = mser_truncation(gap), ts = mser_truncation(szz), tv = mser_truncation(vx);
  const std::size_t t = std::max(tg, std::max(ts, tv));
  FrameRange r;
  r.first = first + t;
  r.last = last;
  r.reason = "steady state by MSER-5 (wall gap from frame " + std::to_string(first + tg) + ", wall load from " +
             std::to_string(first + ts) + ", mean velocity from " + std::to_string(first + tv) + ")";
  return r;
}

}  // namespace ngf::averaging

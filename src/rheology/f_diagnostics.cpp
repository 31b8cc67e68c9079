#include "rheology/f_diagnostics.hpp"
#include "stats/jackknife.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace ngf::rheology {

GroupedMean grouped_mean(const std::vector<double>& values, const std::vector<int>& flow) {
  GroupedMean g;
  g.points = values.size();
  if (values.empty()) return g;
  std::map<int, std::pair<double, std::size_t>> per;  // flow -> (sum, count)
  double sum = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    auto& p = per[flow[i]];
    p.first += values[i];
    ++p.second;
  }
  const double n = static_cast<double>(values.size());
  g.mean = sum / n;
  g.flows = per.size();
  if (per.size() >= 2) {
    // the pooled mean's cluster-robust variance: flows are the independent units
    double v = 0;
    for (const auto& [f, p] : per) {
      const double nk = static_cast<double>(p.second), mk = p.first / nk;
      v += nk * nk * (mk - g.mean) * (mk - g.mean);
    }
    const double k = static_cast<double>(per.size());
    g.se = std::sqrt(v / (n * n) * k / (k - 1));
  } else if (values.size() >= 2) {
    double v = 0;
    for (double x : values) v += (x - g.mean) * (x - g.mean);
    g.se = std::sqrt(v / (n - 1) / n);
  }
  return g;
}

ZeroAssessment assess_zero(const std::vector<Point>& points, double zero, double band, double dense_phi) {
  ZeroAssessment z;
  if (points.empty()) return z;
  z.densest_phi = points.front().phi;
  for (const auto& p : points) z.densest_phi = std::max(z.densest_phi, p.phi);
  std::vector<double> gn;
  std::vector<int> flow;
  for (const auto& p : points)
    if (p.phi >= z.densest_phi - band) {
      gn.push_back(p.gn);
      flow.push_back(p.flow);
    }
  const GroupedMean m = grouped_mean(gn, flow);
  z.densest_gn = m.mean;
  z.densest_gn_se = m.se;
  z.densest_points = m.points;
  z.densest_flows = m.flows;
  z.beyond_data = !std::isfinite(zero) || zero > z.densest_phi;
  z.dense_phi = dense_phi;
  gn.clear();
  flow.clear();
  for (const auto& p : points)
    if (p.phi >= dense_phi) gn.push_back(p.gn), flow.push_back(p.flow);
  const GroupedMean d = grouped_mean(gn, flow);
  z.dense = {d.mean, d.se, d.points, d.flows};
  return z;
}

FamilyComparison compare_families(const std::vector<Point>& points, const std::vector<double>& start, double bin_width,
                                  double window_lo, double window_hi) {
  FamilyComparison c;
  std::set<int> families;
  for (const auto& p : points) families.insert(static_cast<int>(p.family));
  for (int fam : families) {
    FamilyF f;
    f.family = static_cast<io::FlowFamily>(fam);
    std::vector<Point> own;
    for (const auto& p : points)
      if (static_cast<int>(p.family) == fam) own.push_back(p);
    f.points = own.size();
    f.phi_min = own.front().phi;
    f.phi_max = own.front().phi;
    for (const auto& p : own) f.phi_min = std::min(f.phi_min, p.phi), f.phi_max = std::max(f.phi_max, p.phi);
    try {
      if (own.size() < 6) throw FitError(std::to_string(own.size()) + " points: too few for the hyperbola's 4 parameters");
      const HyperbolaBranches b = fit_hyperbola_branches(collapse_dataset(own), start, true, true);
      const HyperbolaBranches::Branch* best = b.best();
      const auto& p = best->fit.r.p;
      f.law = Hyperbola{p[0], p[1], std::abs(p[2]), p[3], best->sign};
      f.ok = true;
    } catch (const FitError& e) {
      f.error = e.what();
    }
    c.fits.push_back(f);
  }
  for (const auto& a : c.fits)
    for (const auto& b : c.fits) {
      if (a.family == b.family || !b.ok) continue;
      FamilyResiduals r;
      r.family = a.family;
      r.against = b.family;
      std::vector<double> all, win;
      std::vector<int> all_flow, win_flow;
      std::map<long, std::pair<std::vector<double>, std::vector<int>>> bins;
      for (const auto& p : points) {
        if (p.family != a.family || p.phi < b.phi_min || p.phi > b.phi_max) continue;
        const double F = b.law(p.phi);
        if (!(p.gn > 0) || !(F > 0)) continue;
        const double res = std::log(p.gn / F);
        all.push_back(res);
        all_flow.push_back(p.flow);
        if (p.phi >= window_lo && p.phi <= window_hi) win.push_back(res), win_flow.push_back(p.flow);
        auto& bin = bins[static_cast<long>(std::floor(p.phi / bin_width))];
        bin.first.push_back(res);
        bin.second.push_back(p.flow);
      }
      if (all.empty()) continue;
      r.overall = grouped_mean(all, all_flow);
      r.window = grouped_mean(win, win_flow);
      for (const auto& [k, v] : bins)
        r.bins.push_back({static_cast<double>(k) * bin_width, static_cast<double>(k + 1) * bin_width, grouped_mean(v.first, v.second)});
      c.residuals.push_back(r);
    }
  return c;
}

namespace {
struct SlopeSums {
  double sxy = 0, sxx = 0, see = 0;
  std::size_t points = 0, bins = 0;
};
// the within-bin slope of y on x over the points not of flow `without`
SlopeSums within_bin_slope(const std::vector<Point>& points, double w, int without) {
  std::map<long, std::vector<std::pair<double, double>>> bins;
  for (const auto& p : points)
    if (p.flow != without && p.I > 0 && p.gn > 0)
      bins[static_cast<long>(std::floor(p.phi / w))].push_back({std::log(p.I), std::log(p.gn)});
  SlopeSums s;
  std::vector<std::vector<std::pair<double, double>>> centred;
  for (auto& [k, v] : bins) {
    if (v.size() < 2) continue;
    double xm = 0, ym = 0;
    for (auto [x, y] : v) xm += x, ym += y;
    xm /= static_cast<double>(v.size());
    ym /= static_cast<double>(v.size());
    for (auto& [x, y] : v) x -= xm, y -= ym;
    for (auto [x, y] : v) s.sxy += x * y, s.sxx += x * x;
    s.points += v.size();
    ++s.bins;
    centred.push_back(v);
  }
  if (s.sxx > 0) {
    const double b = s.sxy / s.sxx;
    for (const auto& v : centred)
      for (auto [x, y] : v) s.see += (y - b * x) * (y - b * x);
  }
  return s;
}
}  // namespace

std::optional<LnIDependence> ln_I_dependence(const std::vector<Point>& points, double bin_width) {
  const SlopeSums s = within_bin_slope(points, bin_width, -1);
  if (s.points < s.bins + 2 || !(s.sxx > 0)) return std::nullopt;
  LnIDependence d;
  d.slope = s.sxy / s.sxx;
  d.points = s.points;
  d.bins = s.bins;
  d.se = std::sqrt(s.see / static_cast<double>(s.points - s.bins - 1) / s.sxx);
  std::set<int> flows;
  for (const auto& p : points)
    if (p.I > 0 && p.gn > 0) flows.insert(p.flow);
  d.flows = flows.size();
  std::vector<double> jk;
  for (int f : flows) {
    const SlopeSums t = within_bin_slope(points, bin_width, f);
    if (t.sxx > 0) jk.push_back(t.sxy / t.sxx);
  }
  d.se_jackknife = stats::jackknife_se(jk);  // (0 with fewer than 2 flows)
  return d;
}

}  // namespace ngf::rheology

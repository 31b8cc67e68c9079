#include "stats/paired.hpp"

#include <cmath>

namespace ngf::stats {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::not_measured: return "not measured";
    case Outcome::unaffected: return "unaffected";
    case Outcome::resolved: return "resolved";
    case Outcome::not_resolved: return "not resolved";
    case Outcome::not_judged_no_statistical_error: return "not judged: no statistical error";
    case Outcome::not_judged_no_error: return "not judged: no error";
    case Outcome::extrapolation_moves: return "the extrapolation moves";
  }
  return "";
}

PairedShift paired_shift(const PairedInput& in) {
  PairedShift r;
  if (!in.base.value || !in.run.value) return r;
  r.base = *in.base.value;
  r.run = *in.run.value;
  r.shift = r.run - r.base;
  if (in.model == ErrorModel::independent_runs)
    r.statistical_error = std::hypot(in.base.standard_error, in.run.standard_error);
  else if (in.base.jackknife_se && in.run.jackknife_se)
    r.statistical_error = std::hypot(*in.base.jackknife_se, *in.run.jackknife_se);
  double s2 = 0, sb2 = 0, sr2 = 0;
  for (const auto& [vb, vr] : in.variants) {
    if (!vb || !vr) continue;
    const double dv = *vr - *vb;
    ++r.variants_measured;
    s2 += (dv - r.shift) * (dv - r.shift);
    sb2 += (*vb - r.base) * (*vb - r.base);
    sr2 += (*vr - r.run) * (*vr - r.run);
    if (r.variants_measured == 1 || dv < r.lowest) r.lowest = dv;
    if (r.variants_measured == 1 || dv > r.highest) r.highest = dv;
  }
  if (r.variants_measured) {
    const double c = static_cast<double>(r.variants_measured);
    r.spread = std::sqrt(s2 / c);
    r.base_spread = std::sqrt(sb2 / c);
    r.run_spread = std::sqrt(sr2 / c);
  }
  r.total_error = std::hypot(r.statistical_error, r.spread);
  // a number of the many-flow fit whose jackknife moves on neither side, and whose value does not
  // move, does not depend on this flow at all (A of the gravity flows, for a chute run)
  if (in.model == ErrorModel::one_flow_of_many && in.base.jackknife_se && in.run.jackknife_se &&
      *in.base.jackknife_se == 0 && *in.run.jackknife_se == 0 && r.shift == 0) {
    r.outcome = Outcome::unaffected;
    return r;
  }
  if (!(r.statistical_error > 0)) {
    // (the spread alone does not bound the noise: never resolved)
    r.outcome = r.total_error > 0 ? Outcome::not_judged_no_statistical_error : Outcome::not_judged_no_error;
    return r;
  }
  const bool resolved = r.shift * r.shift >= resolved_at_total_errors * resolved_at_total_errors * r.total_error * r.total_error;
  r.outcome = !resolved ? Outcome::not_resolved : (in.extrapolated ? Outcome::extrapolation_moves : Outcome::resolved);
  return r;
}

}  // namespace ngf::stats

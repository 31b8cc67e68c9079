#include "study/cell_study.hpp"

#include <cmath>
#include <unordered_map>

#include "core/error.hpp"
#include "rheology/f_diagnostics.hpp"
#include "rheology/laws.hpp"
#include "rheology/points.hpp"
#include "stats/jackknife.hpp"

namespace ngf::study {

namespace {
bool unflagged(double f) { return f == 0; }
bool strain_only(double f) { return f == static_cast<double>(io::flag_strain); }
double phi_s(const io::ProfileFile& p, std::size_t r) { return p.value(io::q_packing_fraction_smoothed)[r]; }

// the rows of a profile's layers, by layer index
std::unordered_map<long, std::size_t> rows_by_layer(const io::ProfileFile& p) {
  std::unordered_map<long, std::size_t> m;
  const auto& layer = p.layer();
  for (std::size_t r = 0; r < p.rows(); ++r) m[std::lround(layer[r])] = r;
  return m;
}
}  // namespace

std::vector<std::size_t> group_rows(const io::ProfileFile& p, LayerGroup g) {
  std::vector<std::size_t> rows;
  const auto& flags = p.flags();
  for (std::size_t r = 0; r < p.rows(); ++r) {
    if (!(phi_s(p, r) >= rheology::dense_end_phi)) continue;
    if (g == LayerGroup::dense ? unflagged(flags[r]) : strain_only(flags[r])) rows.push_back(r);
  }
  return rows;
}

std::optional<LayerMean> layer_mean(const io::ProfileFile& p, const std::vector<io::ProfileFile>& replicates,
                                    const std::vector<std::size_t>& rows) {
  if (rows.empty()) return std::nullopt;
  const auto& gn = p.value(io::q_normalized_fluidity);
  const auto& layer = p.layer();
  LayerMean m;
  std::vector<double> values;
  for (std::size_t r : rows) {
    values.push_back(gn[r]);
    m.unflagged += unflagged(p.flags()[r]);
  }
  std::vector<std::vector<double>> reps;
  for (const auto& q : replicates) {
    const auto by_layer = rows_by_layer(q);
    const auto& qg = q.value(io::q_normalized_fluidity);
    std::vector<double> v;
    for (std::size_t r : rows) {
      const auto it = by_layer.find(std::lround(layer[r]));
      if (it == by_layer.end())
        throw core::InputError(q.source() + ": the jackknife profile lacks layer " + std::to_string(std::lround(layer[r])) +
                               " of " + p.source());
      v.push_back(qg[it->second]);
    }
    reps.push_back(std::move(v));
  }
  m.mean = stats::jackknife_group_mean(values, reps);
  return m;
}

DenseEnd dense_end(const io::ProfileFile& p, const std::vector<io::ProfileFile>& replicates) {
  DenseEnd d;
  d.window_d_over_V0 = p.window_d_over_V0();
  const auto& flags = p.flags();
  const auto& phi_se = p.error(io::q_packing_fraction_smoothed);
  for (std::size_t r = 0; r < p.rows(); ++r) {
    if (!unflagged(flags[r])) continue;
    ++d.unflagged;
    if (!d.densest_phi || phi_s(p, r) > *d.densest_phi) {
      d.densest_phi = phi_s(p, r);
      d.densest_phi_se = phi_se[r];
    }
  }
  d.dense = layer_mean(p, replicates, group_rows(p, LayerGroup::dense));
  const auto core_rows = group_rows(p, LayerGroup::core);
  d.core = layer_mean(p, replicates, core_rows);
  for (std::size_t r : core_rows) d.core_mean_strain += p.value(io::q_strain)[r] / static_cast<double>(core_rows.size());
  return d;
}

std::optional<double> BulkPoint::ln_deficit() const {
  if (!(F_fit > 0) || !(gn > 0)) return std::nullopt;
  return std::log(gn / F_fit);
}

std::optional<BulkPoint> bulk_point(const io::ProfileFile& p, const io::ParameterFile& fit) {
  const rheology::Flow f = rheology::flow_points(p, 0);
  // (as ngf-fit: a flow with no unflagged layer, or whose equilibrium check failed, is not in the fit)
  if (f.layers.empty() || f.equilibrium == "no") return std::nullopt;
  const rheology::Hyperbola F = rheology::hyperbola_from(fit);
  return BulkPoint{f.bulk.I, f.bulk.phi, f.bulk.gn, f.bulk.gn_se, F(f.bulk.phi)};
}

const std::vector<Quantity>& chute_quantities() {
  static const std::vector<Quantity> q = {
      {"own_A", "the flow's own A", stats::ErrorModel::independent_runs},
      {"dense_g", "the flow's g·d/δv at Φs ≥ 0.63", stats::ErrorModel::independent_runs},
      {"densest_phi", "the flow's densest unflagged Φs", stats::ErrorModel::independent_runs}};
  return q;
}
const std::vector<Quantity>& planar_quantities() {
  static const std::vector<Quantity> q = {
      {"bulk_g", "the flow's bulk g·d/δv", stats::ErrorModel::independent_runs},
      {"bulk_deficit", "its ln deficit below F (fit)", stats::ErrorModel::independent_runs}};
  return q;
}
const std::vector<Quantity>& headline_quantities() {
  static const std::vector<Quantity> q = {
      {zero_key, "F's fitted zero (20 flows)", stats::ErrorModel::one_flow_of_many},
      {"F_at_densest_phi", "F at the 20 flows' densest Φ (the bound on the zero)", stats::ErrorModel::one_flow_of_many},
      {"A_chute", "A, chutes (20 flows)", stats::ErrorModel::one_flow_of_many},
      {"A_gravity", "A, gravity flows (20 flows)", stats::ErrorModel::one_flow_of_many},
      {"F_offset_gravity_vs_chute_window", "gravity − chute offset at Φs 0.57–0.59", stats::ErrorModel::one_flow_of_many},
      {"pde_rms_all", "PDE RMS, all (20 flows)", stats::ErrorModel::one_flow_of_many}};
  return q;
}

std::optional<double> headline_jackknife_se(const std::vector<io::HeadlineFile>& hs, const std::string& key) {
  if (hs.size() < 2) return std::nullopt;
  std::vector<double> v;
  for (const auto& h : hs) {
    const io::Parameter* p = h.table.find(key);
    if (!p || !std::isfinite(p->value)) return std::nullopt;
    v.push_back(p->value);
  }
  const double e = stats::jackknife_se(v);
  // (rounding alone: the number does not depend on this flow's parts)
  return e <= 1e-9 * std::fabs(v.front()) ? 0.0 : e;
}

std::map<std::string, stats::SideValue> side_numbers(const Side& s, const std::string& flow) {
  std::map<std::string, stats::SideValue> n;
  if (s.profile.family() == io::family_planar) {
    if (!s.fit) throw core::InputError(s.profile.source() + ": a planar flow's side needs its fit's parameters");
    if (const auto b = bulk_point(s.profile, *s.fit)) {
      n["bulk_g"] = {b->gn, b->gn_se, std::nullopt};
      if (const auto l = b->ln_deficit()) n["bulk_deficit"] = {*l, b->ln_deficit_se(), std::nullopt};
    }
  } else {
    if (!s.summary) throw core::InputError(s.profile.source() + ": a side needs its comparison's summary");
    const io::SummaryFlow* f = s.summary->find(flow);
    if (!f) throw core::InputError(s.summary->source + ": no flow " + flow);
    if (f->best_A) n["own_A"] = {*f->best_A, *f->best_A_se, std::nullopt};
    const DenseEnd d = dense_end(s.profile, s.replicates);
    if (d.dense) n["dense_g"] = {d.dense->mean.mean, d.dense->mean.standard_error, std::nullopt};
    if (d.densest_phi) n["densest_phi"] = {*d.densest_phi, *d.densest_phi_se, std::nullopt};
  }
  for (const auto& q : headline_quantities()) {
    const io::Parameter* p = s.headline.table.find(q.key);
    if (!p || !std::isfinite(p->value)) continue;
    n[q.key] = {p->value, p->standard_error, headline_jackknife_se(s.replicate_headlines, q.key)};
  }
  if (const io::Parameter* p = s.headline.table.find(zero_beyond_data_key)) n[zero_beyond_data_key] = {p->value, 0, std::nullopt};
  return n;
}

Comparison compare_runs(std::string id, std::string factor, std::string flow, std::size_t parts, bool planar,
                        const std::map<std::string, stats::SideValue>& base, const std::map<std::string, stats::SideValue>& run,
                        const std::vector<std::pair<std::map<std::string, stats::SideValue>, std::map<std::string, stats::SideValue>>>& variants) {
  Comparison c{std::move(id), std::move(factor), std::move(flow), parts, planar, {}};
  auto value = [](const std::map<std::string, stats::SideValue>& m, const std::string& k) -> std::optional<double> {
    const auto it = m.find(k);
    return it == m.end() ? std::nullopt : it->second.value;
  };
  auto beyond = [&](const std::map<std::string, stats::SideValue>& m) { return value(m, zero_beyond_data_key) == 1.0; };
  std::vector<Quantity> qs = c.planar ? planar_quantities() : chute_quantities();
  for (const auto& q : headline_quantities()) qs.push_back(q);
  for (const auto& q : qs) {
    QuantityVerdict v;
    v.quantity = q;
    v.extrapolated = q.key == std::string(zero_key) && beyond(base) && beyond(run);
    stats::PairedInput in;
    in.model = q.model;
    in.extrapolated = v.extrapolated;
    if (const auto it = base.find(q.key); it != base.end()) v.base = it->second;
    if (const auto it = run.find(q.key); it != run.end()) v.run = it->second;
    in.base = v.base;
    in.run = v.run;
    for (const auto& [vb, vr] : variants) in.variants.emplace_back(value(vb, q.key), value(vr, q.key));
    v.shift = stats::paired_shift(in);
    c.quantities.push_back(v);
  }
  return c;
}

double CoreComparison::pooled_shift_se() const {
  return std::hypot(pooled_base->mean.standard_error, pooled_run->mean.standard_error);
}

namespace {
// the layers at Phi_s >= 0.625, unflagged or in the creeping core, by bin; and those pooled
std::map<long, std::vector<std::size_t>> bin_rows(const io::ProfileFile& p) {
  std::map<long, std::vector<std::size_t>> bins;
  const stats::Bins b{core_bins_lo, core_bins_width};
  const auto& flags = p.flags();
  for (std::size_t r = 0; r < p.rows(); ++r)
    if (phi_s(p, r) >= core_bins_lo && (unflagged(flags[r]) || strain_only(flags[r]))) bins[b.index(phi_s(p, r))].push_back(r);
  return bins;
}
std::vector<std::size_t> pooled_rows(const io::ProfileFile& p) {
  std::vector<std::size_t> rows;
  const auto& flags = p.flags();
  for (std::size_t r = 0; r < p.rows(); ++r)
    if (phi_s(p, r) >= pooled_lo && phi_s(p, r) < pooled_hi && (unflagged(flags[r]) || strain_only(flags[r]))) rows.push_back(r);
  return rows;
}
}  // namespace

CoreComparison compare_cores(std::string label, const io::ProfileFile& base, const std::vector<io::ProfileFile>& base_replicates,
                             const io::ProfileFile& run, const std::vector<io::ProfileFile>& run_replicates) {
  CoreComparison c;
  c.label = std::move(label);
  const auto bb = bin_rows(base), br = bin_rows(run);
  std::map<long, CoreBin> bins;
  for (const auto& [k, rows] : bb) bins[k].base = layer_mean(base, base_replicates, rows);
  for (const auto& [k, rows] : br) bins[k].run = layer_mean(run, run_replicates, rows);
  for (auto& [k, b] : bins) {
    b.index = k;
    c.bins.push_back(b);
  }
  c.pooled_base = layer_mean(base, base_replicates, pooled_rows(base));
  c.pooled_run = layer_mean(run, run_replicates, pooled_rows(run));
  return c;
}

}  // namespace ngf::study

#include "tools/accuracy.hpp"
#include "io/metadata_keys.hpp"
#include "io/file_identity.hpp"

#include <optional>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "io/atomic_file.hpp"
#include "io/parameters.hpp"
#include "io/pde_format.hpp"
#include "io/profile_format.hpp"
#include "rheology/laws.hpp"

namespace ngf::tools {


namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// the profile's quantities that the study compares, and the PDE's g
const std::vector<std::string> default_fields = [] {
  using namespace io;
  std::vector<std::string> f;
  for (Quantity q : {q_packing_fraction, q_packing_fraction_smoothed, q_velocity_x, q_velocity_fluctuation, q_pressure,
                     q_friction_coefficient, q_shear_rate, q_inertial_number, q_fluidity, q_normalized_fluidity})
    f.push_back(quantity_info[q].name);
  f.push_back(pde_columns[pde_fluidity].name);
  return f;
}();

// z and the rows that count (flags == 0, or every row without a flags column)
struct Rows {
  std::vector<double> z;
  std::vector<std::size_t> row;
};
Rows usable(const io::Table& t) {
  const std::vector<double>& z = t.column(io::profile_z_column);
  const int f = t.find_column(io::profile_flags_column);
  Rows r;
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (f < 0 || t.data[static_cast<std::size_t>(f)][i] == 0) {
      if (!r.z.empty() && !(z[i] > r.z.back())) throw core::InputError(t.where(i) + ": z must increase");
      r.z.push_back(z[i]);
      r.row.push_back(i);
    }
  if (r.row.empty()) throw core::InputError(t.source + ": no unflagged layers");
  return r;
}

std::vector<double> pick(const std::vector<double>& col, const Rows& r) {
  std::vector<double> v;
  for (std::size_t i : r.row) v.push_back(col[i]);
  return v;
}
std::vector<double> se_of(const io::Table& t, const std::string& field, const Rows& r) {
  const int k = t.find_column(field + "_se");
  return k < 0 ? std::vector<double>(r.row.size(), nan) : pick(t.data[static_cast<std::size_t>(k)], r);
}
double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return nan;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? nan : std::sqrt(s / static_cast<double>(v.size()));
}
double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? nan : s / static_cast<double>(v.size());
}

// Per layer values and errors of one quantity (a field, or a law's log residual).
struct Series {
  std::vector<double> z, x, se;
};

Accuracy compare_series(const std::string& name, const Series& s, const Series* ref, bool relative,
                        const std::string& where) {
  Accuracy a;
  a.quantity = name;
  a.layers = s.x.size();
  std::vector<double> rel;
  for (std::size_t i = 0; i < s.x.size(); ++i) rel.push_back(relative ? s.se[i] / std::abs(s.x[i]) : s.se[i]);
  a.relative_se_median = median(rel);
  a.value = mean(s.x);
  a.value_se = rms(s.se);  // an upper bound: the layers' errors fully correlated (they share the frames)
  a.bias = a.bias_se = a.rms_difference = a.max_difference = a.rms_z = nan;
  if (!ref) return a;
  // the reference on this table's layers, inside its own span
  std::vector<double> d, z;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (s.z[i] < ref->z.front() - 1e-12 || s.z[i] > ref->z.back() + 1e-12) continue;
    const double xr = core::interpolate(ref->z, ref->x, s.z[i]), sr = core::interpolate(ref->z, ref->se, s.z[i]);
    const double diff = relative ? (s.x[i] - xr) / std::abs(xr) : s.x[i] - xr;
    const double se = std::hypot(s.se[i], sr) / (relative ? std::abs(xr) : 1.0);
    d.push_back(diff);
    z.push_back(diff / se);
  }
  if (d.empty()) throw core::InputError(where + ": " + name + ": no unflagged layer inside the reference's unflagged span");
  if (relative) {
    a.bias = mean(d);
    a.bias_se = rms(s.se) / std::abs(mean(ref->x));  // fully correlated bound, as value_se
  } else {  // law rows: the shift of the mean residual
    a.bias = a.value - mean(ref->x);
    a.bias_se = std::hypot(a.value_se, rms(ref->se));
  }
  a.rms_difference = rms(d);
  a.max_difference = 0;
  for (double x : d) a.max_difference = std::max(a.max_difference, std::abs(x));
  a.rms_z = rms(z);
  return a;
}

Series field_series(const io::Table& t, const std::string& f, const Rows& r) {
  Series s;
  s.z = r.z;
  s.x = pick(t.column(f), r);
  s.se = se_of(t, f, r);
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (!std::isfinite(s.x[i])) throw core::InputError(t.where(r.row[i]) + ": " + f + " is not a number");
  return s;
}

// ln(mu / mu(I)) and ln((g d/dv) / F(Phi)) per unflagged layer; errors include the abscissa's through
// the law's slope (effective variance)
Series law_series(const io::Table& t, const Rows& r, const io::ParameterFile& pf, bool mu_law) {
  Series s;
  const std::string y = io::quantity_column(mu_law ? io::q_friction_coefficient : io::q_normalized_fluidity).name;
  const std::string x = io::quantity_column(mu_law ? io::q_inertial_number : io::q_packing_fraction_smoothed).name;
  const std::vector<double> yv = pick(t.column(y), r), xv = pick(t.column(x), r);
  const std::vector<double> ys = se_of(t, y, r), xs = se_of(t, x, r);
  const rheology::MuI mu = rheology::mu_i_from(pf);
  const rheology::Hyperbola F = rheology::hyperbola_from(pf);
  auto law = [&](double v) { return mu_law ? mu(v) : F(v); };
  for (std::size_t i = 0; i < yv.size(); ++i) {
    const double L = law(xv[i]);
    if (!(yv[i] > 0) || !(L > 0)) continue;  // outside the law's positive range (e.g. F = 0 past its zero)
    const double h = 1e-6 * std::max(std::abs(xv[i]), 1e-3);
    const double slope = (law(xv[i] + h) - law(xv[i] - h)) / (2 * h);
    s.z.push_back(r.z[i]);
    s.x.push_back(std::log(yv[i] / L));
    s.se.push_back(std::hypot(ys[i] / yv[i], slope * xs[i] / L));
  }
  if (s.x.empty()) throw core::InputError(t.source + ": no unflagged layer where " + y + " and the law are positive");
  return s;
}

}  // namespace

std::vector<Accuracy> assess(const io::Table& t, const io::Table* reference, const io::ParameterFile* parameters,
                             const std::vector<std::string>& fields) {
  const Rows r = usable(t);
  Rows rr;
  if (reference) rr = usable(*reference);
  std::vector<std::string> names = fields;
  if (names.empty())
    for (const std::string& f : default_fields)
      if (t.find_column(f) >= 0 && (!reference || reference->find_column(f) >= 0)) names.push_back(f);
  if (names.empty() && !parameters) throw core::InputError(t.source + ": none of the study's fields is in the table");
  std::vector<Accuracy> out;
  for (const std::string& f : names) {
    const Series sr = reference ? field_series(*reference, f, rr) : Series{};
    out.push_back(compare_series(f, field_series(t, f, r), reference ? &sr : nullptr, true, t.source));
  }
  if (parameters) {
    const io::ParameterFile& pf = *parameters;
    for (bool mu_law : {true, false}) {
      const Series sr = reference ? law_series(*reference, rr, pf, mu_law) : Series{};
      out.push_back(compare_series(mu_law ? io::accuracy_mu_law : io::accuracy_F_law, law_series(t, r, pf, mu_law), reference ? &sr : nullptr,
                                   false, t.source));
    }
  }
  return out;
}

std::string format_accuracy(const std::vector<Accuracy>& a, const io::Table& t, const io::Table* reference,
                            const core::Provenance& prov) {
  std::string o = prov.header();
  o += "# quantity: a column of the input (field rows relative to |value|) or a law over the unflagged layers: "
       "mu_law = ln(mu/mu(I)), F_law = ln((g d/dv)/F(Phi))\n"
       "# relative_se_median: median over layers of se/|x| (law rows: of the log residual's se); value: mean over "
       "layers (law rows: the mean log residual); value_se: RMS of the layers' se, the bound for fully correlated "
       "layers (they share the frames)\n"
       "# against the reference: bias = mean (x - x_ref)/|x_ref| (law rows: the shift of the mean log residual), "
       "bias_se as value_se, RMS and max |difference|, rms_z = RMS of difference/combined se\n"
       "# NA: not available (no reference, or the input has no standard errors)\n";
  io::Header h;
  for (const char* k : {io::key::flow, io::key::family, io::key::scale, io::key::kappa, io::key::layer_width_d, io::key::weighting, "averaged_frames"})
    if (const std::string* v = t.meta.find(k)) h.set(k, *v);
  h.set("table", t.source);
  h.set("reference", reference ? reference->source : "none");
  o += h.lines();
  o += io::accuracy_columns_line();
  for (const Accuracy& x : a) o += io::accuracy_row_line(x);
  return o;
}

void run_accuracy(const AccuracyOptions& opt, const core::Provenance& prov) {
  io::refuse_outputs_onto_inputs({{opt.table, opt.reference, opt.parameters}, {opt.output}, {}});
  const io::Table t = io::read_table(opt.table);
  io::Table ref;
  if (!opt.reference.empty()) ref = io::read_table(opt.reference);
  const io::Table* rp = opt.reference.empty() ? nullptr : &ref;
  std::optional<io::ParameterFile> pf;
  if (!opt.parameters.empty()) pf = io::read_parameters(opt.parameters);
  io::write_text_output(opt.output, format_accuracy(assess(t, rp, pf ? &*pf : nullptr, opt.fields), t, rp, prov));
}

}  // namespace ngf::tools

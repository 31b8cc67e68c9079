#include "io/systematics_format.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"

namespace ngf::io {

namespace {
const char* const col_quantity = "quantity";
const char* const col_value = "value";
const char* const col_se = "standard_error";
const char* const col_spread = "spread_rms";
const char* const col_max_shift = "max_shift";
const char* const col_max_variant = "max_shift_variant";
const char* const col_present = "variants_present";
const char* const key_baseline = "baseline";
const char* const key_partial = "quantities_not_in_every_variant";
std::string quantity_key(std::size_t i) { return "quantity_" + std::to_string(i); }
std::string variant_key(std::size_t k) { return "variant_" + std::to_string(k); }
}  // namespace

const SystematicsEntry* SystematicsTable::find(const std::string& quantity) const {
  for (const auto& e : entries)
    if (e.quantity == quantity) return &e;
  return nullptr;
}

Table systematics_to_table(const SystematicsTable& s) {
  Table t;
  t.meta.set(systematics_format_key, systematics_format_version);
  t.meta.set(key_baseline, s.baseline);
  for (std::size_t k = 0; k < s.variants.size(); ++k) t.meta.set(variant_key(k), s.variants[k]);
  for (std::size_t i = 0; i < s.entries.size(); ++i) t.meta.set(quantity_key(i), s.entries[i].quantity);
  t.comments.push_back("# per quantity (quantity_N): the baseline's value and standard error; spread_rms = RMS of the "
                       "variants' shifts from the baseline (the systematic error the analysis choices give); max_shift = "
                       "the largest shift, signed, in variant max_shift_variant; then each variant's value");
  t.columns = {{col_quantity, "1"}, {col_value, ""},       {col_se, ""},     {col_spread, ""},
               {col_max_shift, ""}, {col_max_variant, "1"}, {col_present, "1"}};
  for (std::size_t k = 0; k < s.variants.size(); ++k) t.columns.push_back({variant_key(k), ""});
  t.data.assign(t.columns.size(), {});
  for (std::size_t i = 0; i < s.entries.size(); ++i) {
    const auto& e = s.entries[i];
    std::vector<double> row{static_cast<double>(i), e.value, e.standard_error, e.spread_rms, e.max_shift,
           static_cast<double>(e.max_shift_variant), static_cast<double>(e.variants_present)};
    row.insert(row.end(), e.variant_values.begin(), e.variant_values.end());
    row.resize(t.columns.size(), NAN);
    for (std::size_t c = 0; c < row.size(); ++c) t.data[c].push_back(row[c]);
    t.row_line.push_back(0);
  }
  if (!s.partial.empty()) {
    std::string p;
    for (const auto& q : s.partial) p += (p.empty() ? "" : ", ") + q;
    t.meta.set(key_partial, p + " (rows left out; see the report)");
  }
  return t;
}

SystematicsTable read_systematics(const std::string& path) {
  const Table t = read_table(path);
  require_format(t, systematics_format_key, systematics_format_version, "a systematics table (ngf-systematics)");
  SystematicsTable s;
  s.source = t.source;
  s.baseline = t.meta.text(key_baseline);
  for (std::size_t k = 0; t.meta.has(variant_key(k)); ++k) s.variants.push_back(t.meta.text(variant_key(k)));
  const auto &q = t.column(col_quantity), &value = t.column(col_value), &se = t.column(col_se),
             &spread = t.column(col_spread), &shift = t.column(col_max_shift), &shift_variant = t.column(col_max_variant),
             &present = t.column(col_present);
  std::vector<const std::vector<double>*> variant;
  for (std::size_t k = 0; k < s.variants.size(); ++k) variant.push_back(&t.column(variant_key(k)));
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double qi = q[r];
    if (!(qi >= 0) || qi != std::floor(qi) || !t.meta.has(quantity_key(static_cast<std::size_t>(qi))))
      throw core::InputError(t.where(r) + ": quantity index " + core::format("%g", qi) + " has no quantity_N line");
    SystematicsEntry e;
    e.quantity = t.meta.text(quantity_key(static_cast<std::size_t>(qi)));
    e.value = value[r], e.standard_error = se[r], e.spread_rms = spread[r], e.max_shift = shift[r];
    e.max_shift_variant = static_cast<std::size_t>(shift_variant[r]);
    e.variants_present = static_cast<std::size_t>(present[r]);
    for (const auto* v : variant) e.variant_values.push_back((*v)[r]);
    if (!std::isfinite(e.value) || !(e.standard_error >= 0) || !(e.spread_rms >= 0))
      throw core::InputError(t.where(r) + ": " + e.quantity + ": value, standard error or spread not a finite number >= 0");
    s.entries.push_back(std::move(e));
  }
  return s;
}

}  // namespace ngf::io

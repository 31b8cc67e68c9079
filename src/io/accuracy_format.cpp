#include "io/accuracy_format.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"
#include "io/byte_source.hpp"
#include "io/table.hpp"

namespace ngf::io {

namespace {
constexpr const char* columns =
    "#quantity\tlayers[1]\trelative_se_median[1]\tvalue[column unit]\tvalue_se[column unit]\tbias[1]\tbias_se[1]\t"
    "rms_difference[1]\tmax_difference[1]\trms_z[1]\n";
constexpr std::size_t n_fields = 10;
}  // namespace

std::string accuracy_columns_line() { return columns; }

std::string accuracy_row_line(const AccuracyRow& x) {
  std::string o = x.quantity + "\t" + std::to_string(x.layers);
  for (double v : {x.relative_se_median, x.value, x.value_se, x.bias, x.bias_se, x.rms_difference, x.max_difference, x.rms_z})
    o.append("\t").append(std::isfinite(v) ? core::shortest(v) : "NA");
  return o + "\n";
}

const AccuracyRow* AccuracyTable::find(const std::string& quantity) const {
  for (const auto& r : rows)
    if (r.quantity == quantity) return &r;
  return nullptr;
}

const AccuracyRow& AccuracyTable::at(const std::string& quantity) const {
  if (const AccuracyRow* r = find(quantity)) return *r;
  throw core::InputError(source + ": no row for " + quantity + " (not an ngf-accuracy table of it)");
}

AccuracyTable read_accuracy_table(const std::string& path) {
  auto src = open_source(path);
  AccuracyTable t;
  t.source = src->name();
  for (const auto& r : read_text_rows(*src, "an ngf-accuracy table")) {
    const auto& f = r.fields;
    auto fail = [&](const std::string& what) { throw core::InputError(t.source + ":" + std::to_string(r.line) + ": " + what); };
    if (f.size() != n_fields) fail(std::to_string(f.size()) + " fields, expected " + std::to_string(n_fields) + " (an ngf-accuracy row)");
    AccuracyRow a;
    a.quantity = f[0];
    const auto layers = core::number_field(f[1]);
    if (!layers || *layers < 0 || *layers != std::floor(*layers)) fail("layers '" + f[1] + "' is not a count");
    a.layers = static_cast<std::size_t>(*layers);
    double* v[] = {&a.relative_se_median, &a.value, &a.value_se, &a.bias, &a.bias_se, &a.rms_difference, &a.max_difference, &a.rms_z};
    for (std::size_t k = 0; k < 8; ++k) {
      if (f[k + 2] == "NA") {
        *v[k] = std::numeric_limits<double>::quiet_NaN();
        continue;
      }
      const auto x = core::number_field(f[k + 2]);
      if (!x) fail("'" + f[k + 2] + "' is not a number or NA");
      *v[k] = *x;
    }
    t.rows.push_back(std::move(a));
  }
  return t;
}

}  // namespace ngf::io

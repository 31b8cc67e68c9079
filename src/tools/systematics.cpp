#include "tools/systematics.hpp"

#include <cmath>
#include <set>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/number.hpp"
#include "io/atomic_file.hpp"
#include "io/file_identity.hpp"

namespace ngf::tools {

Systematics systematics(const io::HeadlineFile& baseline, const std::vector<io::HeadlineFile>& variants) {
  if (variants.empty()) throw core::UsageError("a baseline and at least one variant are needed");
  Systematics s;
  s.baseline = baseline.label();
  std::set<std::string> seen{s.baseline};
  for (const auto& v : variants) {
    if (!seen.insert(v.label()).second)
      throw core::UsageError(v.table.source + ": label '" + v.label() + "' is used twice: give each input its own label");
    s.variants.push_back(v.label());
  }
  for (const auto& p : baseline.table.parameters) {
    SystematicsRow r;
    r.quantity = p.name;
    r.unit = p.unit;
    r.value = p.value;
    r.standard_error = p.standard_error;
    double sum2 = 0;
    for (std::size_t k = 0; k < variants.size(); ++k) {
      const io::Parameter* q = variants[k].table.find(p.name);
      r.variant_values.push_back(q ? q->value : std::nan(""));
      if (!q) continue;
      const double d = q->value - p.value;
      sum2 += d * d;
      if (!r.variants_present || std::abs(d) > std::abs(r.max_shift)) r.max_shift = d, r.max_shift_variant = k;
      ++r.variants_present;
    }
    r.spread_rms = r.variants_present ? std::sqrt(sum2 / static_cast<double>(r.variants_present)) : std::nan("");
    s.rows.push_back(r);
  }
  return s;
}

Series series(const std::vector<io::HeadlineFile>& inputs) {
  Series s;
  std::set<std::string> names;
  for (const auto& h : inputs) {
    const auto x = core::to_number(h.label());
    if (!x) throw core::UsageError(h.table.source + ": label '" + h.label() + "' is not a number (a series needs numeric labels)");
    s.x.push_back(*x);
    s.labels.push_back(h.label());
    for (const auto& p : h.table.parameters)
      if (names.insert(p.name).second) s.quantities.push_back(p.name);
  }
  // only the quantities every input has (a number missing at one x has no place in the table)
  std::vector<std::string> every;
  for (const auto& q : s.quantities) {
    std::vector<double> v, e;
    for (const auto& h : inputs)
      if (const io::Parameter* p = h.table.find(q)) v.push_back(p->value), e.push_back(p->standard_error);
    if (v.size() < inputs.size()) {
      s.partial.push_back(q);
      continue;
    }
    every.push_back(q);
    s.value.push_back(v);
    s.se.push_back(e);
  }
  s.quantities = every;
  return s;
}

io::Table systematics_table(const Systematics& s) {
  io::SystematicsTable t;
  t.baseline = s.baseline;
  t.variants = s.variants;
  for (const auto& r : s.rows) {
    // quantities some variant lacks: in the report, not in the numeric table
    if (r.variants_present < s.variants.size()) {
      t.partial.push_back(r.quantity);
      continue;
    }
    t.entries.push_back(r);
  }
  return io::systematics_to_table(t);
}

std::string systematics_report(const Systematics& s) {
  std::string rep = "# Systematic errors\n\nBaseline **" + s.baseline + "** against " + std::to_string(s.variants.size()) +
                    " variants. Each number: the baseline's value ± its statistical error, and the spread over the "
                    "variants (RMS of their shifts from the baseline) with the largest shift and where it comes from.\n\n"
                    "| quantity | value | statistical error | spread over variants (RMS) | largest shift |\n|---|---|---|---|---|\n";
  for (const auto& r : s.rows)
    rep += "| " + r.quantity + " | " + core::format("%.4g", r.value) + " | " + core::format("%.2g", r.standard_error) + " | " +
           (r.variants_present ? core::format("%.2g", r.spread_rms) : std::string("–")) + " | " +
           (r.variants_present ? core::format("%+.2g", r.max_shift) + " (" + s.variants[r.max_shift_variant] + ")"
                               : std::string("–")) + " |\n";
  rep += "\nEach variant's shift from the baseline (in units of the baseline's statistical error where it has one):\n\n| quantity |";
  for (const auto& v : s.variants) rep += " " + v + " |";
  rep += "\n|---|";
  for (std::size_t k = 0; k < s.variants.size(); ++k) rep += "---|";
  rep += "\n";
  for (const auto& r : s.rows) {
    rep += "| " + r.quantity + " |";
    for (std::size_t k = 0; k < r.variant_values.size(); ++k) {
      const double d = r.variant_values[k] - r.value;
      rep += std::isfinite(d) ? " " + core::format("%+.3g", d) + (r.standard_error > 0 ? " (" + core::format("%+.1f", d / r.standard_error) + "σ)" : "") + " |"
                              : " – |";
    }
    rep += "\n";
  }
  return rep;
}

io::Table series_table(const Series& s) {
  io::Table t;
  for (std::size_t i = 0; i < s.labels.size(); ++i) t.meta.set("input_" + std::to_string(i), s.labels[i]);
  t.comments.push_back("# one row per input, x = its label; per quantity its value and standard error");
  std::string partial;
  for (const auto& q : s.partial) partial += (partial.empty() ? "" : ", ") + q;
  if (!partial.empty()) t.meta.set("quantities_not_in_every_input", partial + " (left out)");
  t.columns = {{"x", ""}};
  for (const auto& q : s.quantities) t.columns.push_back({q, ""}), t.columns.push_back({q + "_se", ""});
  t.data.assign(t.columns.size(), {});
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    t.data[0].push_back(s.x[i]);
    for (std::size_t q = 0; q < s.quantities.size(); ++q) {
      t.data[1 + 2 * q].push_back(s.value[q][i]);
      t.data[2 + 2 * q].push_back(s.se[q][i]);
    }
    t.row_line.push_back(0);
  }
  return t;
}

std::string run_systematics(const SystematicsOptions& opt, const core::Provenance& prov) {
  if (opt.inputs.empty()) throw core::UsageError("no headline files given");
  io::refuse_outputs_onto_inputs({opt.inputs, {opt.output, opt.report}, {}});
  std::vector<io::HeadlineFile> in;
  for (const auto& p : opt.inputs) in.push_back(io::read_headline(p));
  if (opt.series) {
    io::write_table(opt.output, series_table(series(in)), prov);
    return "";
  }
  const Systematics s = systematics(in.front(), std::vector<io::HeadlineFile>(in.begin() + 1, in.end()));
  const std::string rep = systematics_report(s);
  io::OutputSet outputs;  // the table and the report together or neither
  io::write_table(opt.output, systematics_table(s), prov);
  if (!opt.report.empty()) io::write_text_output(opt.report, rep);
  outputs.commit();
  return rep;
}

}  // namespace ngf::tools

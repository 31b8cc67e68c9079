// The cell study's tables as Markdown (ngf-study cell): each cell formatted from the result objects of
// study/cell_study.hpp; no number is computed here but the text of one.
#include <map>

#include "core/format.hpp"
#include "tools/study_command.hpp"

namespace ngf::tools {

namespace {
using core::format;

std::string provenance_comment(const core::Provenance& prov) {
  return "<!--\n" + prov.header() + "-->\n";
}
std::string pm(double value, double se, const char* vspec, const char* espec) {
  return format(vspec, value) + " ± " + format(espec, se);
}

std::string flow_row(const CellStudyTables::FlowRow& f) {
  const auto& r = f.row;
  std::string s = "| " + r.name + " | " + r.state + " | " + format("%.3g", f.window_d_over_V0) + " | ";
  if (r.table == "planar") {
    if (!f.bulk) return s + "no layer reaches the strain 25 yet | | |  |\n";
    const auto& b = *f.bulk;
    std::string ln = "–";
    if (const auto l = b.ln_deficit()) {
      const double rel = b.ln_deficit_se();
      ln = format("%+.3f", *l) + (rel > 0 ? " (" + format("%+.1f", *l / rel) + " σ)" : "");
    }
    return s + format("%.3g", b.I) + " | " + format("%.4f", b.phi) + " | " + pm(b.gn, b.gn_se, "%.3f", "%.3f") + " | " + ln + " |\n";
  }
  const auto& d = *f.dense;
  s += std::to_string(d.unflagged) + " | " + (d.densest_phi ? format("%.4f", *d.densest_phi) : std::string("no layer")) + " | ";
  s += d.dense ? pm(d.dense->mean.mean, d.dense->mean.standard_error, "%.3f", "%.3f") + " (" + std::to_string(d.dense->mean.count) + ")"
               : std::string("no layer");
  s += " | ";
  s += f.summary->best_A ? pm(*f.summary->best_A, *f.summary->best_A_se, "%.3f", "%.3f") : std::string("none");
  s += " | " + format("%.3f", f.summary->rms_ln_op_pde) + " | ";
  s += d.core ? pm(d.core->mean.mean, d.core->mean.standard_error, "%.3f", "%.3f") + " (" + std::to_string(d.core->mean.count) +
                    "; strain " + format("%.3g", d.core_mean_strain) + ")"
              : std::string("no layer");
  return s + " |\n";
}

std::string error_text(double e) { return e > 0 ? " ± " + format("%.2g", e) : std::string(" (no statistical error)"); }

std::string verdict_text(const stats::PairedShift& s) {
  const std::string k = format("%+.1f", s.in_total_errors());
  switch (s.outcome) {
    case stats::Outcome::unaffected: return "unaffected: the number does not depend on this flow";
    case stats::Outcome::resolved: return "**resolved** (" + k + " total errors)";
    case stats::Outcome::not_resolved: return "no resolved shift (" + k + " total errors)";
    case stats::Outcome::not_judged_no_statistical_error: return "not judged: no statistical error (" + k + " spreads)";
    case stats::Outcome::not_judged_no_error: return "not judged: no error";
    case stats::Outcome::extrapolation_moves: return "the extrapolation moves (" + k + " total errors): no measured shift of the zero";
    case stats::Outcome::not_measured: return "not measured on both";
  }
  return "";
}

std::string label_of(const study::QuantityVerdict& v) {
  std::string l = v.quantity.label;
  if (v.extrapolated) l += ", beyond the data on both sides (an extrapolation; the bound: the next row)";
  return l;
}

// a verdict row, and its summary.md cell
std::string verdict_row(const study::Comparison& c, const study::QuantityVerdict& v, std::string& cell) {
  const std::string head = "| " + c.id + " (" + c.factor + ") | " + std::to_string(c.parts) + " | " + label_of(v) + " | ";
  const auto& s = v.shift;
  if (s.outcome == stats::Outcome::not_measured) {
    auto side = [](const stats::SideValue& x) {
      return x.value ? format("%.4g", *x.value) + error_text(x.standard_error) : std::string("no layer");
    };
    cell = "–";
    return head + side(v.base) + " | " + side(v.run) + " | | | | not measured on both |\n";
  }
  const bool c_any = s.variants_measured > 0;
  const bool unaffected = s.outcome == stats::Outcome::unaffected;
  const std::string vs = c_any ? " (" + format("%.2g", s.base_spread) + ")" : "";
  const std::string vr = c_any ? " (" + format("%.2g", s.run_spread) + ")" : "";
  const std::string sp = c_any ? format("%.2g", s.spread) + " (" + std::to_string(s.variants_measured) + ")" : "no variant measures it";
  const std::string range = c_any ? format("%+.3g", s.lowest) + " … " + format("%+.3g", s.highest) : "";
  std::string row = head + format("%.4g", s.base) + error_text(v.base.standard_error) + vs + " | " + format("%.4g", s.run) +
                    error_text(v.run.standard_error) + vr + " | " + format("%+.3g", s.shift) +
                    (unaffected ? "" : error_text(s.statistical_error)) + " | " + sp + " | " + range + " | " + verdict_text(s) + " |\n";
  if (unaffected) {
    cell = "unaffected";
  } else {
    cell = format("%+.2g", s.shift) + (s.statistical_error > 0 ? " ± " + format("%.2g", s.statistical_error) : "") + " (" +
           (c_any ? format("%.2g", s.spread) : "–") + ")" + (v.extrapolated ? ", extrapolated" : "");
    if (s.outcome == stats::Outcome::resolved) cell = "**" + cell + "**";
  }
  return row;
}

std::string mean_cell(const std::optional<study::LayerMean>& m) {
  if (!m) return "";
  return pm(m->mean.mean, m->mean.standard_error, "%.3f", "%.3f") + " (" + std::to_string(m->unflagged) + " of " +
         std::to_string(m->mean.count) + ")";
}

std::string core_rows(const study::CoreComparison& c) {
  std::string s;
  const stats::Bins b{study::core_bins_lo, study::core_bins_width};
  for (const auto& bin : c.bins)
    s += "| " + c.label + " | " + format("%.4f", b.lower(bin.index)) + "–" + format("%.4f", b.upper(bin.index)) + " | " +
         mean_cell(bin.base) + " | " + mean_cell(bin.run) + " |\n";
  if (c.pooled_base && c.pooled_run)
    s += "| " + c.label + " | " + format("%.3f", study::pooled_lo) + "–" + format("%.3f", study::pooled_hi) + ", pooled | " +
         mean_cell(c.pooled_base) + " | " + mean_cell(c.pooled_run) + "; run − base " + format("%+.3f", c.pooled_shift()) + " ± " +
         format("%.3f", c.pooled_shift_se()) + " |\n";
  return s;
}

// summary.md's table of one kind of run: a row per run that has the first quantity's cell
std::string summary_table(const std::string& title, const std::vector<study::Quantity>& qs,
                          const std::vector<std::string>& ids, const std::map<std::pair<std::string, std::string>, std::string>& cells) {
  std::string rows;
  for (const auto& id : ids) {
    if (!cells.count({id, qs.front().key})) continue;
    rows += "| " + id;
    for (const auto& q : qs) {
      const auto it = cells.find({id, q.key});
      rows += " | " + (it == cells.end() ? std::string() : it->second);
    }
    rows += " |\n";
  }
  if (rows.empty()) return "";
  std::string s = title + "\n\n| run |";
  for (const auto& q : qs) s += std::string(" ") + q.label + " |";
  s += "\n|---|";
  for (std::size_t k = 0; k < qs.size(); ++k) s += "---|";
  return s + "\n" + rows + "\n";
}
}  // namespace

CellStudyMarkdown render_cell_study(const CellStudyTables& t, const core::Provenance& prov) {
  CellStudyMarkdown md;
  const std::string pv = provenance_comment(prov);
  md.flow = pv +
            "| run | state | window (d/V0) | unflagged layers | densest unflagged Φs | g·d/δv at Φs ≥ 0.63 (layers) | A of the flow | "
            "PDE RMS \\|ln\\| (A = 0.44) | below the strain rule: g·d/δv at Φs ≥ 0.63, mean ± its error (layers; their mean strain) |\n"
            "|---|---|---|---|---|---|---|---|---|\n";
  md.planar = pv + "| run | state | window (d/V0) | I | Φs | g·d/δv | ln(g·d/δv / F fit) |\n|---|---|---|---|---|---|---|\n";
  md.core = pv +
            "| run (against its base, over the same parts) | Φs | base: g·d/δv ± its error (unflagged of all layers) | run: g·d/δv ± "
            "its error (unflagged of all layers) |\n|---|---|---|---|\n";
  md.verdicts = pv +
                "| run (the one change) | parts | quantity | base ± statistical error (spread over the variants) | run ± statistical "
                "error (spread) | shift ± statistical error | spread over the analysis variants (RMS; variants measuring it) | the "
                "variants' shifts (lowest … highest) | verdict |\n|---|---|---|---|---|---|---|---|---|\n";
  std::map<std::pair<std::string, std::string>, std::string> cells;
  std::vector<std::string> ids;
  for (const auto& e : t.order) {
    switch (e.kind) {
      case io::PlanEntry::flow: {
        const auto& f = t.flows[e.index];
        (f.row.table == "planar" ? md.planar : md.flow) += flow_row(f);
        break;
      }
      case io::PlanEntry::note: {
        const auto& n = t.notes[e.index].note;
        (n.table == "planar" ? md.planar : md.flow) += "| " + n.name + " | " + n.state + " | | | | | | | |\n";
        break;
      }
      case io::PlanEntry::comparison: {
        const auto& c = t.comparisons[e.index];
        ids.push_back(c.id);
        for (const auto& v : c.quantities) {
          std::string cell;
          md.verdicts += verdict_row(c, v, cell);
          cells[{c.id, v.quantity.key}] = cell;
        }
        break;
      }
      case io::PlanEntry::core: md.core += core_rows(t.cores[e.index]); break;
    }
  }
  std::vector<study::Quantity> chute = study::chute_quantities(), planar = study::planar_quantities();
  for (const auto& q : study::headline_quantities()) chute.push_back(q), planar.push_back(q);
  md.summary = pv +
               "Each run's shift from its base over the same parts: the shift ± its statistical error (the spread over\n"
               "the analysis variants); in bold where it is 2 total errors or more (verdicts.md has each side, the\n"
               "variants' range and the parts compared).\n\n" +
               summary_table("Chutes:", chute, ids, cells) + summary_table("Planar flows:", planar, ids, cells);
  return md;
}

}  // namespace ngf::tools

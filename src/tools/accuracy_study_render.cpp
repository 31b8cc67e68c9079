// The accuracy study's TSVs, plot data and report (ngf-study accuracy): rendering only, every number from
// AccuracyStudyTables (accuracy_study_command.cpp, study/accuracy_study.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/format.hpp"
#include "tools/accuracy_study.hpp"

namespace ngf::tools {

namespace {
// printf into a string (several arguments; core::format takes one number)
template <class... A>
std::string format(const char* fmt, A... a) {
  const int len = std::snprintf(nullptr, 0, fmt, a...);
  std::string o(static_cast<std::size_t>(len > 0 ? len : 0), '\0');
  if (len > 0) std::snprintf(o.data(), o.size() + 1, fmt, a...);
  return o;
}
std::string v(double x) { return std::isfinite(x) ? core::shortest(x) : "NA"; }
std::string n(std::size_t x) { return std::to_string(x); }
std::string f(const char* fmt, double x) { return std::isfinite(x) ? format(fmt, x) : "NA"; }
std::string pm(const char* fmt, double x, double e) {  // "+x ± e": fmt signed ("%+.3f"), e unsigned
  std::string unsigned_fmt(fmt);
  if (const auto plus = unsigned_fmt.find('+'); plus != std::string::npos) unsigned_fmt.erase(plus, 1);
  return std::isfinite(x) ? format(fmt, x) + " ± " + format(unsigned_fmt.c_str(), e) : "NA";
}
std::string row(std::initializer_list<std::string> cells) {
  std::string o;
  for (const auto& c : cells) o += (o.empty() ? "" : "\t") + c;
  return o + "\n";
}
std::string md(std::initializer_list<std::string> cells) {
  std::string o = "|";
  for (const auto& c : cells) o += " " + c + " |";
  return o + "\n";
}
std::string cost_text(const AccuracyStudyTables::Series& s) { return format(s.charged ? "%.2f" : "%.3f", s.lammps_cpu_s); }

std::string frames_tsv(const AccuracyStudyTables& t, const core::Provenance& prov) {
  std::string o = prov.header() +
                  "#flow\tselection\tframes[1]\tinterval_steps[1]\tlammps_cpu_s[s]\ttools_cpu_s[s]\tse_phi[1]\tse_dv[1]\tse_mu[1]\t"
                  "se_g[1]\tN_eff_g[1]\tbias_g[1]\tbias_g_se[1]\n";
  for (const auto& r : t.frames)
    o += row({r.flow, r.selection.name, n(r.selection.frames), std::to_string(r.interval_steps), format("%.1f", r.lammps_cpu_s),
              format("%.3f", r.tools_cpu_s), v(r.phi.relative_se_median), v(r.dv.relative_se_median), v(r.mu.relative_se_median),
              v(r.g.relative_se_median), format("%.1f", r.n_eff_g), v(r.g.bias), v(r.g.bias_se)});
  return o;
}
std::string series_tsv(const AccuracyStudyTables& t, const std::string& table, const core::Provenance& prov) {
  std::string o = prov.header() +
                  "#run\tflow\tvalue\tgrains[1]\tlammps_cpu_s[s]\tcost_ratio[1]\tlayers[1]\tshift_mu_law[1]\tshift_mu_law_se[1]\t"
                  "shift_F_law[1]\tshift_F_law_se[1]\tbias_phi[1]\tbias_phi_se[1]\n";
  for (const auto& r : t.series)
    if (r.table == table)
      o += row({r.run, r.flow, r.value, r.grains, cost_text(r), format("%.2f", r.cost_ratio), n(r.mu_law.layers), v(r.mu_law.bias),
                v(r.mu_law.bias_se), v(r.F_law.bias), v(r.F_law.bias_se), v(r.phi.bias), v(r.phi.bias_se)});
  return o;
}
std::string exclusion_tsv(const AccuracyStudyTables& t, const core::Provenance& prov) {
  std::string o = prov.header() +
                  "#flow\twall_exclusion_d[d]\tlayers[1]\tshift_mu_law[1]\tshift_mu_law_se[1]\tshift_F_law[1]\tshift_F_law_se[1]\n";
  for (const auto& r : t.exclusions)
    o += row({r.flow, r.margin_d, n(r.mu_law.layers), v(r.mu_law.bias), v(r.mu_law.bias_se), v(r.F_law.bias), v(r.F_law.bias_se)});
  return o;
}
std::string layers_tsv(const AccuracyStudyTables& t, const core::Provenance& prov) {
  std::string o = prov.header() +
                  "#flow\tlayer_width_d[d]\tweighting\ttools_cpu_s[s]\tlayers[1]\tse_phi[1]\tbias_phi[1]\trms_phi[1]\tse_shear_rate[1]\t"
                  "bias_shear_rate[1]\trms_shear_rate[1]\trms_g[1]\n";
  for (const auto& r : t.layers)
    o += row({r.flow, r.width_d, r.weighting, format("%.3f", r.tools_cpu_s), n(r.phi.layers), v(r.phi.relative_se_median), v(r.phi.bias),
              v(r.phi.rms_difference), v(r.shear_rate.relative_se_median), v(r.shear_rate.bias), v(r.shear_rate.rms_difference),
              v(r.g.rms_difference)});
  return o;
}
std::string pde_tsv(const AccuracyStudyTables& t, const core::Provenance& prov) {
  std::string o = prov.header() + "#method\trefine[1]\tnodes[1]\tsolve_s[s]\titerations[1]\trms_g[1]\tmax_g[1]\n";
  for (const auto& r : t.pde)
    o += row({r.method, r.refine, n(r.nodes), v(r.solve_s), r.iterations, v(r.g.rms_difference), v(r.g.max_difference)});
  return o;
}
std::string highp_tsv(const AccuracyStudyTables& t, const core::Provenance& prov) {
  std::string o = prov.header() +
                  "#flow\tkappa[1]\tlammps_cpu_s[s]\tmin_kn_over_Pd[1]\tcore_layers[1]\tcore_phi[1]\tcore_phi_se[1]\tdense_layers[1]\t"
                  "dense_ln_gnorm[1]\tdense_ln_gnorm_se[1]\tpde_layers[1]\tpde_rms_ln[1]\tmicro_rms_ln[1]\n";
  for (const auto& r : t.highp) {
    const auto& x = r.figures;
    o += row({r.flow, r.kappa, r.lammps_cpu_s ? format("%.0f", *r.lammps_cpu_s) : "NA", format("%.0f", x.min_kn_over_Pd), n(x.core_layers),
              format("%.5f", x.core_phi), format("%.5f", x.core_phi_se), n(x.dense_layers), format("%.4f", x.dense_ln_gnorm),
              format("%.4f", x.dense_ln_gnorm_se), n(r.pde_layers), v(r.pde_rms), v(r.micro_rms)});
  }
  return o;
}

// the plot's points: x y 0 (no error bar), or x e lo hi (|shift| with its error bar, lo kept above zero for
// the log axis at a tenth of e); sorted by x
struct Point {
  double x, y, lo, hi;
  bool bar;
};
PlotData plot_file(const std::string& file, std::vector<Point> pts) {
  std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  std::string o;
  for (const auto& p : pts)
    o += p.bar ? format("%.6g %.6g %.6g %.6g\n", p.x, p.y, p.lo, p.hi) : format("%.6g %.6g 0\n", p.x, p.y);
  return {file, o};
}
Point shift_point(double x, double shift, double se) {
  const double e = std::abs(shift);
  return {x, e, std::max(e - se, e / 10), e + se, true};
}

std::vector<PlotData> plot_data(const AccuracyStudyTables& t) {
  std::vector<Point> stride, window, layers, newton, transient;
  for (const auto& r : t.frames) {
    const Point p{r.lammps_cpu_s + r.tools_cpu_s, r.g.relative_se_median, 0, 0, false};
    const bool is_stride = r.selection.name.rfind("stride-", 0) == 0;
    if (is_stride) stride.push_back(p);
    if (!is_stride || r.selection.stride == 1) window.push_back(p);
  }
  std::vector<PlotData> out{plot_file("frames-stride.dat", stride), plot_file("frames-window.dat", window)};
  for (const auto& table : t.series_tables) {
    std::vector<Point> pts;
    for (const auto& r : t.series)
      if (r.table == table && r.F_law.bias != 0 && std::isfinite(r.F_law.bias)) pts.push_back(shift_point(r.lammps_cpu_s, r.F_law.bias, r.F_law.bias_se));
    out.push_back(plot_file(table + ".dat", pts));
  }
  for (const auto& r : t.layers)
    if (r.weighting == "cross-section") layers.push_back({r.tools_cpu_s, r.g.rms_difference, 0, 0, false});  // (a weighting's name)
  for (const auto& r : t.pde) (r.method == "newton" ? newton : transient).push_back({r.solve_s, r.g.rms_difference, 0, 0, false});
  out.push_back(plot_file("layers.dat", layers));
  out.push_back(plot_file("pde-newton.dat", newton));
  out.push_back(plot_file("pde-transient.dat", transient));
  return out;
}

std::vector<std::string> flows_of_frames(const AccuracyStudyTables& t) {
  std::vector<std::string> flows;
  for (const auto& r : t.frames)
    if (std::find(flows.begin(), flows.end(), r.flow) == flows.end()) flows.push_back(r.flow);
  return flows;
}

std::string frames_section(const AccuracyStudyTables& t) {
  std::string o =
      "## Frames: how many, how far apart\n"
      "`base-*` runs write 1000 frames over the sampled window. *stride-s* keeps every s-th frame of the\n"
      "same window; *first-N* keeps the first N frames (a shorter window: a shorter run). Reference: all\n"
      "1000 frames. se: median over layers of the relative standard error (block averaging). N_eff =\n"
      "N (se_naive/se)², se_naive the error with every frame its own block: N_eff ≈ N while frames are\n"
      "independent; N_eff stops growing when they are not. (The strain criterion, 25 over the window, is scaled to each\n"
      "window, so that every selection keeps the same layers.) LAMMPS cost: the stages before\n"
      "sampling, the window's share of the sampled stage, and the dump cost of its frames (from the log).\n\n"
      "| flow | selection | frames | interval (steps) | LAMMPS CPU s | tools CPU s | se Φ | se δv | se μ | se g | N_eff (g) | se g · √N | bias g |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.frames)
    o += md({r.flow, r.selection.name, n(r.selection.frames), std::to_string(r.interval_steps), format("%.0f", r.lammps_cpu_s),
             format("%.2f", r.tools_cpu_s), f("%.2g", r.phi.relative_se_median), f("%.2g", r.dv.relative_se_median),
             f("%.2g", r.mu.relative_se_median), f("%.2g", r.g.relative_se_median), format("%.1f", r.n_eff_g),
             f("%.3f", r.g.relative_se_median * std::sqrt(static_cast<double>(r.selection.frames))), pm("%+.3f", r.g.bias, r.g.bias_se)});
  o += "\nThe block-averaged error follows 1/√N_eff, not 1/√N: while frames are independent (few, far apart)\n"
       "N_eff ≈ N and se g · √N stays constant; once they are closer than the correlation time, more frames\n"
       "of the same window add nothing (N_eff saturates, se g · √N grows). A longer window (first-N rows) is\n"
       "what lowers the error, ∝ 1/√(window).\n\n";
  for (const auto& flow : flows_of_frames(t)) {
    const AccuracyStudyTables::Frames *first = nullptr, *last = nullptr;
    for (const auto& r : t.frames)
      if (r.flow == flow && r.selection.name.rfind("stride-", 0) == 0) {
        if (!first) first = &r;
        last = &r;
      }
    if (!first) continue;
    const double fewer = static_cast<double>(first->selection.frames) / static_cast<double>(last->selection.frames);
    o += format("%s: se g %.3g with %d frames, %.3g with %d (×%.2f for ×%.0f fewer frames; independent frames would give ×%.2f); N_eff %s of %d.\n\n",
                flow.c_str(), first->g.relative_se_median, static_cast<int>(first->selection.frames), last->g.relative_se_median,
                static_cast<int>(last->selection.frames), last->g.relative_se_median / first->g.relative_se_median, fewer,
                std::sqrt(fewer), format("%.1f", first->n_eff_g).c_str(), static_cast<int>(first->selection.frames));
  }
  o += "**Cheapest sampling for a target error in g** (from the rows above; the stages before sampling are\n"
       "paid in every row):\n\n"
       "| flow | target se g | cheapest selection | LAMMPS CPU s |\n"
       "|---|---|---|---|\n";
  for (double target : {0.1, 0.05, 0.03, 0.02})
    for (const auto& flow : flows_of_frames(t)) {
      std::vector<const AccuracyStudyTables::Frames*> rows;
      std::vector<double> se, cost;
      for (const auto& r : t.frames)
        if (r.flow == flow) rows.push_back(&r), se.push_back(r.g.relative_se_median), cost.push_back(r.lammps_cpu_s + r.tools_cpu_s);
      if (const auto k = study::cheapest_within(se, cost, target))
        o += md({flow, v(target), rows[*k]->selection.name + " (" + n(rows[*k]->selection.frames) + " frames)", format("%.0f", cost[*k])});
    }
  return o;
}

std::string kappa_section(const AccuracyStudyTables& t) {
  std::string o =
      "\n## Grain stiffness κ = kn/(P0 d)\n"
      "Every step count scales with sqrt(κ/10⁴), so each stage covers the same physical time and strain:\n"
      "the cost should grow as sqrt(κ). Reference: κ = 2·10⁵ (the paper's).\n\n";
  for (const auto& table : t.series_tables) {
    if (table.rfind("kappa-", 0) != 0) continue;  // (the study's table names)
    std::vector<double> kappa, cost;
    std::vector<const AccuracyStudyTables::Series*> rows;
    for (const auto& r : t.series)
      if (r.table == table) {
        rows.push_back(&r);
        kappa.push_back(r.value_number);
        cost.push_back(r.lammps_cpu_s);
      }
    const auto power = study::cost_exponent(kappa, cost);
    o += "**" + table.substr(6) + "**: " +
         (power ? "LAMMPS cost ∝ κ^" + format("%.2f", *power) + " (least squares over the " + n(rows.size()) + " runs; sqrt would be 0.50)"
                : std::string("one κ: no power of κ")) +
         "\n\n"
         "| κ | LAMMPS CPU s | cost ratio | sqrt(κ/10⁴) | layers | shift μ(I) | shift F(Φ) | bias Φ |\n"
         "|---|---|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const auto& r = *rows[k];
      o += md({r.value, format("%.0f", r.lammps_cpu_s), format("%.2f", r.cost_ratio), format("%.2f", std::sqrt(kappa[k] / 1e4)), n(r.mu_law.layers),
               pm("%+.3f", r.mu_law.bias, r.mu_law.bias_se), pm("%+.3f", r.F_law.bias, r.F_law.bias_se), pm("%+.4f", r.phi.bias, r.phi.bias_se)});
    }
    o += "\n";
  }
  return o;
}

std::string highp_section(const AccuracyStudyTables& t) {
  std::string o =
      "### Stiffness where the pressure is high (issue 14)\n"
      "The chutes run at ~4-7 P0 and the gravity flows reach ~4 P0 at the bottom wall, so κ = 10⁴ at P0\n"
      "leaves kn/(P d) at 1400-3000 there. Each flow at κ = 10⁴ (the bundled small profile: same deck, seed\n"
      "and window) and at κ = 7·10⁴ (kn/(P d) ≥ 10⁴ in every layer), steps scaled by sqrt(κ/10⁴); laws fitted\n"
      "on the 20 bundled profiles (`analyse.sh`). Core: the third of the non-wall layers with the\n"
      "lowest shear rate at κ = 10⁴; dense: layers with Φs > 0.6; PDE: RMS |ln g_pde/g_op| over the\n"
      "unflagged layers as ngf-compare reports it (end nodes included); micro: RMS |ln g_micro/g_op|.\n\n"
      "| flow | κ | LAMMPS CPU s | min kn/(P d) | core layers | core Φs | dense layers | mean ln(g d/δv), dense | PDE RMS | micro RMS |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.highp) {
    const auto& x = r.figures;
    o += md({r.flow, r.kappa, r.lammps_cpu_s ? format("%.0f", *r.lammps_cpu_s) : "NA", format("%.0f", x.min_kn_over_Pd), n(x.core_layers),
             format("%.4f", x.core_phi) + " ± " + format("%.4f", x.core_phi_se), n(x.dense_layers),
             format("%+.3f", x.dense_ln_gnorm) + " ± " + format("%.3f", x.dense_ln_gnorm_se),
             format("%.3f", r.pde_rms) + " (" + n(r.pde_layers) + " layers)", format("%.3f", r.micro_rms)});
  }
  return o;
}

std::string size_and_analysis_sections(const AccuracyStudyTables& t) {
  std::string o =
      "\n## System size\n"
      "Box height (grain count, and with it the gap: at the same V_f the shear rate halves as the gap\n"
      "doubles) and box width (x), at the small scale's other settings. Reference: the largest of each. At\n"
      "the same V_f a taller box shears more slowly, so Φ and μ differ through I: the law shifts, not bias Φ,\n"
      "are the size effect there.\n\n"
      "| series | value | flowing grains | LAMMPS CPU s | cost ratio | layers | shift μ(I) | shift F(Φ) | bias Φ |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.series)
    if (r.table.rfind("kappa-", 0) != 0)
      o += md({r.table, r.value + "×", r.grains, format("%.0f", r.lammps_cpu_s), format("%.2f", r.cost_ratio), n(r.mu_law.layers),
               pm("%+.3f", r.mu_law.bias, r.mu_law.bias_se), pm("%+.3f", r.F_law.bias, r.F_law.bias_se), pm("%+.4f", r.phi.bias, r.phi.bias_se)});
  o += "\n## Wall-exclusion margin\n"
       "Layers within the margin of a wall are flagged and left out (the paper excludes 4 d, our default).\n"
       "Analysis only: no extra LAMMPS. Reference: 6 d.\n\n"
       "| flow | margin (d) | layers | shift μ(I) | shift F(Φ) |\n"
       "|---|---|---|---|---|\n";
  for (const auto& r : t.exclusions)
    o += md({r.flow, r.margin_d, n(r.mu_law.layers), pm("%+.3f", r.mu_law.bias, r.mu_law.bias_se), pm("%+.3f", r.F_law.bias, r.F_law.bias_se)});
  o += "\n## Layer width and weighting\n"
       "ngf-bin's layer width and its weighting of a grain into layers: cross-section (the paper: the area of\n"
       "the grain's cut at the layer centre) or slab (the exact volume of the grain inside the layer).\n"
       "Reference: 0.25 d, cross-section. se: median relative standard error; bias and RMS: relative\n"
       "difference from the reference, interpolated onto each layer centre. The shear rate comes from\n"
       "central differences over ±1 d at every width.\n\n"
       "| flow | width (d) | weighting | tools CPU s | layers | se Φ | bias Φ | RMS Φ | se γ̇ | bias γ̇ | RMS γ̇ | RMS g |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.layers)
    o += md({r.flow, r.width_d, r.weighting, format("%.2f", r.tools_cpu_s), n(r.phi.layers), f("%.2g", r.phi.relative_se_median), f("%+.4f", r.phi.bias),
             f("%.4f", r.phi.rms_difference), f("%.2g", r.shear_rate.relative_se_median), f("%+.4f", r.shear_rate.bias),
             f("%.4f", r.shear_rate.rms_difference), f("%.4f", r.g.rms_difference)});
  o += "\n## PDE grid and method\n"
       "`ngf-pde-solve` refined k times on the bundled small-scale `chute-fv-60` profile (flowing at both walls,\n"
       "creeping between), Newton and the semi-implicit transient to the same tolerance (1e-10 scaled residual).\n"
       "Error: RMS and max relative difference of g_pde from Newton at k = 256, at each grid's nodes.\n\n"
       "| method | k | nodes | solve s (median of 5) | iterations / steps | RMS error g | max error g |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const auto& r : t.pde)
    o += md({r.method, r.refine, n(r.nodes), format("%.3g", r.solve_s), r.iterations, f("%.2g", r.g.rms_difference), f("%.2g", r.g.max_difference)});
  return o;
}
}  // namespace

AccuracyStudyOutput render_accuracy_study(const AccuracyStudyTables& t, const core::Provenance& prov, const std::string& machine,
                                          const std::string& date) {
  AccuracyStudyOutput out;
  out.tables["frames.tsv"] = frames_tsv(t, prov);
  for (const auto& table : t.series_tables) out.tables[table + ".tsv"] = series_tsv(t, table, prov);
  out.tables["exclusion.tsv"] = exclusion_tsv(t, prov);
  out.tables["layers.tsv"] = layers_tsv(t, prov);
  out.tables["pde.tsv"] = pde_tsv(t, prov);
  out.tables["stiffness-highP.tsv"] = highp_tsv(t, prov);
  out.plot = plot_data(t);
  std::string& o = out.report;
  o = "# Accuracy against cost: the measured study\n\n"
      "Made by `make accuracy-study` (`studies/accuracy/`) on " + date + ", on " + machine + ", Debian's LAMMPS " + t.lammps_version +
      ", one core per LAMMPS run\n(" + n(t.runs) + " runs, " + format("%.0f", t.runs_cpu_s) + " CPU seconds in all, user + sys).\n\n"
      "Every knob is varied alone about the `small` scale's defaults: 1926 grains (10 d × 6.25 d × ~20 d),\n"
      "κ = kn/(P0 d) = 10⁴, layers 0.5 d, cross-section weighting, wall exclusion 4 d, 200 frames over a strain\n"
      "of ~25. Two flows carry the study: `planar-V1` (homogeneous shear, μ(I) side) and `gravity-P1-V1`\n"
      "(shear against gravity: Φ and I vary through the depth, the F(Φ) side). Accuracy is measured against\n"
      "the best-resolved run of each series. Costs are CPU seconds: LAMMPS from each run's `/usr/bin/time`,\n"
      "our tools from `/usr/bin/time`, the PDE solver from its own timer (`solve_seconds`, median of 5).\n"
      "Every number here is computed by `ngf-study accuracy` (src/study/accuracy_study.hpp) from the files the\n"
      "study's shell made; the tables are in `tables/`.\n\n"
      "**Yardstick for the laws.** `mu_law` = ln(μ/μ(I)) and `F_law` = ln((g d/δv)/F(Φ)), averaged over a\n"
      "profile's unflagged layers, with μ(I) and F(Φ) fitted to the 20 bundled small-scale profiles. A knob's\n"
      "*shift* is the change of that mean residual from the reference run: the relative shift of μ(I) (or of\n"
      "F(Φ), i.e. of g at given Φ and δv) that the knob causes at the flow's I and Φ. ± is the standard error\n"
      "taken as if the layers' errors were fully correlated (they share the frames): an upper bound; were\n"
      "they independent it would be ± divided by √layers. A shift beyond its ± is resolved for certain.\n\n"
      "![accuracy against cost](accuracy-cost.png)\n\n"
      "Each point is one setting; the y axis is the knob's figure for the error in g (the frames' relative\n"
      "standard error; the stiffness and size shifts of F_law; the layer width's and PDE grid's RMS relative\n"
      "difference in g). The reference run of each series has no point (its error is zero by definition).\n\n";
  o += frames_section(t) + kappa_section(t) + highp_section(t) + size_and_analysis_sections(t);
  o += "\n## Extending the ranges\n"
       "The ranges were chosen so that the LAMMPS runs fit in ~26 min on 2 cores (`make -j2`). To extend:\n"
       "add rows to `studies/accuracy/runs.tsv` (any `-var` override of `lammps-inputs/scale-small.lmp`:\n"
       "`kappa`, `box_x_d`/`lattice_nx`, `lattice_nz`, `frames`, `strain_sample`, ...; a `kappa` row scales\n"
       "the step counts itself), add the run to the matching `series` lines of `analyse.sh`, and run\n"
       "`make accuracy-study` again: finished runs are kept. Full refits of μ(I) and F(Φ) per setting need\n"
       "all 20 flows per setting (`make reproduce SCALE=...` with a scale file of that setting): ×20 the cost.\n";
  return out;
}

}  // namespace ngf::tools

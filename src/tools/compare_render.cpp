// ngf-compare's renderers: the summary table, the headline and the Markdown report of a Comparison.
#include "tools/compare_command.hpp"
#include "io/metadata_keys.hpp"
#include "io/file_identity.hpp"
#include "io/comparison_summary.hpp"
#include "io/headline_format.hpp"
#include "tools/comparison.hpp"
#include "pde/a_scan.hpp"
#include "rheology/cross_validation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>
#include <optional>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "core/process.hpp"
#include "io/atomic_file.hpp"
#include "io/figure_data.hpp"
#include "averaging/equilibrium.hpp"
#include "io/header.hpp"
#include "io/parameters.hpp"
#include "io/pde_format.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "pde/profile_problem.hpp"
#include "rheology/laws.hpp"
#include "rheology/points.hpp"

namespace ngf::tools {

namespace {

std::string row(const std::string& name, const Pairs& p, const std::string& extra = "") {
  auto cell = [](const LogStats& s) { return s.n ? core::format("%.3f", s.rms()) + " / " + core::format("%.3f", s.max) : "—"; };
  return "| " + name + " | " + std::to_string(p.op_micro.n) + " | " + cell(p.op_pde) + " | " + cell(p.op_micro) + " | " +
         cell(p.pde_micro) + " |" + extra + "\n";
}

}  // namespace

bool tests_nonlocal(const Pairs& p) {
  return p.op_pde.n && stats::beats(p.op_pde.rms(), p.op_local.rms()) && stats::beats(p.op_pde.rms(), p.op_line.rms());
}

io::ParameterFile headline_table(const Comparison& c, const io::ParameterFile& fit) {
  io::ParameterFile h;
  h.meta.set("parameters", c.parameters_source);
  for (const char* n : io::headline_fit_parameters)
    if (const io::Parameter* p = fit.find(n)) h.parameters.push_back(*p);
  auto add = [&](const std::string& family, const AProfile& A, const Pairs& pairs) {
    if (std::isfinite(A.best) && std::isfinite(A.se)) h.parameters.push_back({io::headline_A(family), A.best, A.se, "1"});
    if (pairs.op_pde.n) h.parameters.push_back({io::headline_pde_rms(family), pairs.op_pde.rms(), 0, "1"});
    if (pairs.op_micro.n) h.parameters.push_back({io::headline_micro_rms(family), pairs.op_micro.rms(), 0, "1"});
  };
  for (int k = 0; k < 4; ++k) add(io::family_name(k), c.fam_A[k], c.fam[k]);
  add("all", c.all_A, c.all);
  return h;
}

io::Table summary_table(const Comparison& c) {
  io::Table st;
  st.meta.set("parameters", c.parameters_source);
  st.meta.set("F", "F0 = " + core::shortest(c.F.F0) + ", phi_star = " + core::shortest(c.F.phi_star) + ", w = " + core::shortest(c.F.w) +
                                ", c = " + core::shortest(c.F.c) + ", branch " + (c.F.branch < 0 ? "minus" : "plus"));
  st.comments.push_back("# errors are ln(g_a/g_b) over each flow's unflagged layers strictly inside its PDE interval "
                        "(the two end layers carry the PDE's Dirichlet values and are left out); bias = mean signed ln; "
                        "baselines: local = the local mu(I) solution (A -> 0; zero where mu <= mu_s, floored at " +
                        core::shortest(kLocalFloor) + " of the flow's median g_op), line = straight line in ln g between "
                        "the PDE's boundary values; family: 0 planar, 1 gravity, 2 chute, 3 other");
  // columns, not keys
  st.columns = {{io::summary_flow_column, "1"}, {"family", "1"}, {io::summary_layers_column, "1"}, {io::summary_rms_op_pde_column, "1"},
                {"max_ln_op_pde", "1"}, {io::summary_rms_op_micro_column, "1"}, {"max_ln_op_micro", "1"}, {"rms_ln_pde_micro", "1"},
                {"max_ln_pde_micro", "1"}, {"velocity_rel_rms", "1"}, {"bias_ln_op_pde", "1"}, {"bias_ln_op_micro", "1"},
                {"rms_ln_op_local", "1"}, {"local_zero_layers", "1"}, {"rms_ln_op_line", "1"}};
  st.data.assign(st.columns.size(), {});
  for (std::size_t i = 0; i < c.flows.size(); ++i) {
    const auto& f = c.flows[i];
    st.meta.set(io::summary_flow_key(i), f.name + " (" + io::family_name(f.family) + ")");
    if (!f.interval_text.empty()) st.meta.set(io::summary_flow_key(i) + "_pde_interval", f.interval_text);
    if (std::isfinite(f.a_profile.best) && std::isfinite(f.a_profile.se))
      st.meta.set(io::summary_best_A_key(i), io::summary_best_A_text(f.a_profile.best, f.a_profile.se));
    const double rowv[] = {static_cast<double>(i), static_cast<double>(f.family), static_cast<double>(f.layers.size()),
                           f.pairs.op_pde.rms(), f.pairs.op_pde.max, f.pairs.op_micro.rms(), f.pairs.op_micro.max,
                           f.pairs.pde_micro.rms(), f.pairs.pde_micro.max, f.velocity_rel_rms, f.pairs.op_pde.bias(),
                           f.pairs.op_micro.bias(), f.pairs.op_local.rms(), static_cast<double>(f.pairs.local_zero),
                           f.pairs.op_line.rms()};
    for (std::size_t c = 0; c < st.columns.size(); ++c) st.data[c].push_back(rowv[c]);
  }
  st.meta.set("overall_rms_ln_op_pde", core::shortest(c.all.op_pde.rms()));
  st.meta.set("overall_rms_ln_op_micro", core::shortest(c.all.op_micro.rms()));
  st.meta.set("overall_rms_ln_pde_micro", core::shortest(c.all.pde_micro.rms()));
  st.meta.set("overall_bias_ln_op_pde", core::shortest(c.all.op_pde.bias()));
  st.meta.set("overall_rms_ln_op_local", core::shortest(c.all.op_local.rms()));
  st.meta.set("overall_rms_ln_op_line", core::shortest(c.all.op_line.rms()));
  st.meta.set("overall_rms_ln_op_micro_without_family", core::shortest(c.all_cv_family.rms()));
  st.meta.set("overall_rms_ln_op_micro_without_flow", core::shortest(c.all_cv_flow.rms()));
  for (int k = 0; k < 4; ++k) {
    if (!c.fam[k].op_pde.n) continue;
    const std::string pre = std::string("family_") + io::family_name(k) + "_";
    st.meta.set(pre + "rms_ln_op_pde", core::shortest(c.fam[k].op_pde.rms()));
    st.meta.set(pre + "bias_ln_op_pde", core::shortest(c.fam[k].op_pde.bias()));
    st.meta.set(pre + "rms_ln_op_local", core::shortest(c.fam[k].op_local.rms()));
    st.meta.set(pre + "rms_ln_op_line", core::shortest(c.fam[k].op_line.rms()));
    st.meta.set(pre + "tests_nonlocal", tests_nonlocal(c.fam[k]) ? "yes" : "no");
    st.meta.set(pre + "rms_ln_op_micro", core::shortest(c.fam[k].op_micro.rms()));
    if (c.fam_cv_family[k].n) st.meta.set(pre + "rms_ln_op_micro_without_family", core::shortest(c.fam_cv_family[k].rms()));
    if (c.fam_cv_flow[k].n) st.meta.set(pre + "rms_ln_op_micro_without_flow", core::shortest(c.fam_cv_flow[k].rms()));
    if (std::isfinite(c.fam_A[k].best) && std::isfinite(c.fam_A[k].se)) {
      st.meta.set(pre + "best_A", core::shortest(c.fam_A[k].best));
      st.meta.set(pre + "best_A_se", core::shortest(c.fam_A[k].se));
    }
  }
  if (std::isfinite(c.all_A.best) && std::isfinite(c.all_A.se)) {
    st.meta.set("overall_best_A", core::shortest(c.all_A.best));
    st.meta.set("overall_best_A_se", core::shortest(c.all_A.se));
    st.meta.set("overall_rms_ln_op_pde_at_best_A", core::shortest(c.all_fitted.rms()));
    st.meta.set("overall_bias_ln_op_pde_at_best_A", core::shortest(c.all_fitted.bias()));
  }

  return st;
}

std::string comparison_report(const Comparison& c) {
  std::string rep = "# ngf-compare: the three definitions of the granular fluidity\n\n";
  rep += "g_op = γ̇/μ from the DEM profile; g_pde from the steady NGF equation with the fitted μ(I) (Dirichlet "
         "ends at g_op); g_micro = F(Φ)·δv/d with the fitted F (" +
         std::string(c.F.branch < 0 ? "−sqrt" : "+sqrt") + " branch, F = 0 at Φ = " + core::format("%.4f", c.F.zero()) +
         "). Entries: RMS / max of |ln(g_a/g_b)| over the unflagged layers.\n\n";
  rep += "| flow | layers | op vs pde | op vs micro | pde vs micro | velocity (RMS / max\\|v\\|) |\n|---|---|---|---|---|---|\n";
  for (const auto& f : c.flows)
    rep += f.layers.empty() ? "| " + f.name + " | 0 | — | — | — | " + f.pde_source + " |\n"
                            : row(f.name, f.pairs, " " + core::format("%.3f", f.velocity_rel_rms) + " |");
  rep += "\n| family | layers | op vs pde | op vs micro | pde vs micro |\n|---|---|---|---|---|\n";
  for (int k = 0; k < 4; ++k)
    if (c.fam[k].op_micro.n || c.fam[k].op_pde.n) rep += row(io::family_name(k), c.fam[k]);
  rep += row("**all**", c.all);
  rep += "\nInterior layers only: the two layers at the ends of each PDE interval carry the PDE's boundary values "
         "(g_op itself) and are left out of every statistic.\n\n### Does the PDE beat the baselines?\n\n"
         "Local: the local μ(I) solution (A → 0), zero where μ ≤ μs (those layers floored at " +
         core::shortest(kLocalFloor) + " × the flow's median g_op). Line: a straight line in ln g between the PDE's "
         "two boundary values. Bias: mean signed ln(g_op/g_pde) (> 0: the PDE is below the DEM).\n\n"
         "| family | layers | PDE RMS / bias | PDE at the fitted A: RMS / bias | local RMS (layers at 0) | line RMS | best-fit A ± SE | tests the nonlocal model? |\n"
         "|---|---|---|---|---|---|---|---|\n";
  auto base_row = [&](const std::string& name, const Pairs& p, const LogStats& fitted, const AProfile& a) {
    return "| " + name + " | " + std::to_string(p.op_pde.n) + " | " + core::format("%.3f", p.op_pde.rms()) + " / " +
           core::format("%+.3f", p.op_pde.bias()) + " | " +
           (fitted.n ? core::format("%.3f", fitted.rms()) + " / " + core::format("%+.3f", fitted.bias()) : std::string("—")) +
           " | " + core::format("%.3f", p.op_local.rms()) + " (" +
           std::to_string(p.local_zero) + ") | " + core::format("%.3f", p.op_line.rms()) + " | " +
           (std::isfinite(a.best) ? core::format("%.3f", a.best) + (std::isfinite(a.se) ? " ± " + core::format("%.3f", a.se) : " (grid edge)")
                                  : std::string("—")) +
           " | " + (tests_nonlocal(p) ? "yes" : "**no**: the PDE does not beat both baselines by a factor " + core::shortest(kBeats)) + " |\n";
  };
  for (int k = 0; k < 4; ++k)
    if (c.fam[k].op_pde.n) rep += base_row(io::family_name(k), c.fam[k], c.fam_fitted[k], c.fam_A[k]);
  rep += base_row("**all**", c.all, c.all_fitted, c.all_A);
  if (c.settings.a_profile)
    rep += "\nThe fitted-A column is in-sample: A is fitted to the same layers it is then compared on.\n"
           "\nBest-fit A: the minimum of Σ ln²(g_op/g_pde(A)) over the interior layers, A from " + core::shortest(c.settings.a_min) +
           " to " + core::shortest(c.settings.a_max) + " in steps of " + core::shortest(c.settings.a_step) +
           " (every flow solved at each A with the fitted μ(I)); its standard error from the curvature, with one "
           "independent layer per 2 d. The PDE columns above use A = " + core::shortest(c.settings.A) +
           " (the paper's 0.44 unless another is asked for).\n";
  for (const auto& f : c.flows)
    if (!f.a_profile_failure.empty()) rep += "- " + f.name + ": no A profile (" + f.a_profile_failure + ")\n";
  rep += "\n### g = F(Φ)·δv/d out of sample\n\nF fitted as ngf-fit does (both branches, intrinsic scatter; planar "
         "flows as one bulk point each) on the other families, or on every flow but the one predicted; RMS / bias of "
         "ln(g_op/g_micro) over the same interior layers as above. In-sample: F from the parameter file (fitted on "
         "all the flows).\n\n| family | layers | in-sample | without the family | without the flow |\n|---|---|---|---|---|\n";
  auto cv_cell = [](const LogStats& x) {
    return x.n ? core::format("%.3f", x.rms()) + " / " + core::format("%+.3f", x.bias()) : std::string("—");
  };
  for (int k = 0; k < 4; ++k)
    if (c.fam[k].op_micro.n)
      rep += "| " + std::string(io::family_name(k)) + " | " + std::to_string(c.fam[k].op_micro.n) + " | " + cv_cell(c.fam[k].op_micro) +
             " | " + cv_cell(c.fam_cv_family[k]) + " | " + cv_cell(c.fam_cv_flow[k]) + " |\n";
  rep += "| **all** | " + std::to_string(c.all.op_micro.n) + " | " + cv_cell(c.all.op_micro) + " | " + cv_cell(c.all_cv_family) +
         " | " + cv_cell(c.all_cv_flow) + " |\n";
  if (!c.cv_notes.empty()) rep += "\nFits that failed:\n" + c.cv_notes;
  rep += "\n### The PDE intervals\n\nEach flow's PDE spans its unflagged layers (Dirichlet g_op at both ends); what bounds each "
         "end: the wall exclusion (wall), or the edge of the span the strain rule accepts (strain edge: the creeping "
         "layers beyond have strain < min_strain and are not compared).\n\n";
  for (const auto& f : c.flows)
    if (!f.interval_text.empty()) rep += "- " + f.name + ": z = " + f.interval_text + "\n";
  if (!c.points_problem.empty()) rep += "\nFlows left out of the cross-validation: " + c.points_problem + "\n";
  if (c.all.op_micro.skipped)
    rep += "\n" + std::to_string(c.all.op_micro.skipped) + " layers have g_op or g_micro <= 0 (F(Φ) < 0 above Φ = " +
           core::format("%.4f", c.F.zero()) + ", or no shear) and are left out of the log errors.\n";
  if (c.settings.max_log_error > 0)
    rep += "\nLargest accepted overall RMS |ln| " + core::format("%.3f", c.settings.max_log_error) + ": " +
           (c.pass ? "met" : "NOT met (" + c.failure + ")") + "\n";
  return rep;
}

}  // namespace ngf::tools

#include "tools/pde_command.hpp"
#include "io/metadata_keys.hpp"
#include "io/file_identity.hpp"

#include "pde/profile_problem.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/number.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "io/parameters.hpp"
#include "io/pde_format.hpp"
#include "io/table.hpp"
#include "rheology/laws.hpp"

namespace ngf::tools {

using namespace ngf::pde;  // the tool of this part of the library

namespace {

// The boundary layers' resolution in words, for the output's header and the warning on stderr.
std::string resolution_words(const ProfileSolution& ps) {
  const Resolution& res = ps.solution.resolution;
  const Problem& pr = ps.problem;
  const double d_flow = ps.d;
  return
      !res.applies ? std::string("A = 0: the local solution has no boundary layers")
                   : "the smallest nonlocal length xi = " + core::format("%.3g", res.width / d_flow) + " d (at z = " +
                         core::format("%.4g", pr.z[res.node] / d_flow) + " d) against the node spacing " +
                         core::format("%.3g", res.spacing / d_flow) + " d there; the grid's error in ln g across the "
                         "creeping zone at most " + core::format("%.2g", res.ln_g_error) +
                         (res.resolved() ? ": the grid resolves the boundary layers"
                          : res.min_ratio >= 1
                              ? ": the boundary layers are wider than the node spacing, but ln g's grid error accumulates "
                                "across the creeping zone beyond 0.05: ln g there depends on the grid at that level (a finer "
                                "grid lowers the bound as the spacing squared), the flowing layers do not"
                              : std::string(": the grid does not resolve them; g within a few xi of that node depends on the grid") +
                                    (res.ln_g_error > 0 ? ", and ln g across the creeping zone" : "") +
                                    " (a finer grid resolves them), the layers away from it do not");
}

}  // namespace

// The tool's choices as the library's values: the material (flags, else the parameter file, else the
// paper's mu(I)), the interval and the solver.
ProfileSolution solve_as_asked(const io::ProfileFile& pf, const io::ParameterFile* parameters, const PdeSettings& opt) {
  Material m;
  const rheology::MuI mu = parameters ? rheology::mu_i_from(*parameters) : rheology::paper_mu_i;
  m = material_from(mu, opt.A, pf.rho_s());
  if (opt.mu_s >= 0) m.mu_s = opt.mu_s;
  if (opt.mu_2 >= 0) m.mu_2 = opt.mu_2;
  if (opt.b >= 0 && opt.I0 >= 0) throw core::UsageError("b and I0 both given: one sets the other");
  if (opt.b >= 0) m.b = opt.b;
  if (opt.I0 > 0) m.b = (m.mu_2 - m.mu_s) / opt.I0;
  Interval iv;
  iv.refine = opt.refine;
  iv.exclude_flags = opt.exclude_flags;
  iv.bottom = opt.bottom;
  iv.top = opt.top;
  if (opt.z_range) {
    iv.by_height = true;
    if (opt.z_range->first) iv.z0_d = *opt.z_range->first;
    if (opt.z_range->second) iv.z1_d = *opt.z_range->second;
  }
  SolveOptions so;
  so.method = opt.method;
  so.flat_start = opt.flat_start;
  so.tolerance = opt.tolerance;
  ProfileSolution ps = solve_profile(pf, m, iv, so);
  ps.material_source = parameters ? parameters->source : "the paper's mu_s, mu_2, b";
  return ps;
}

io::Table pde_table(const ProfileSolution& ps, const io::Table& t, const PdeSettings& opt) {
  const Problem& pr = ps.problem;
  const Material& m = ps.material;
  const Solution& s = ps.solution;
  const std::string& source = ps.material_source;
  const double d_flow = ps.d, seconds = ps.seconds;
  const std::size_t n = pr.z.size();
  const auto& v = ps.velocity_pde;
  const auto& vdem = ps.velocity_dem;
  const auto& gdem = ps.fluidity_dem;
  const auto& rate = ps.shear_rate_pde;
  io::Table out;
  for (const char* k : {io::key::flow, io::key::family, io::key::top_bc, io::key::units, io::key::d_m,
                        io::key::rho_s_kg_per_m3, io::key::P_wall_Pa, io::key::V_wall_m_per_s, io::key::gravity_m_per_s2,
                        io::key::scale})
    if (t.meta.find(k)) out.meta.set(k, *t.meta.find(k));
  auto meta = [&](const std::string& k, const std::string& v2) { out.meta.set(k, v2); };
  meta(io::pde_format_key, io::pde_format_tag);
  meta("profile", t.source);
  const bool shells = pr.coordinate == pde::Coordinate::radial;
  if (shells) meta(io::key::geometry, io::geometry_cylindrical);
  meta("equation", shells ? "0 = A^2 d^2 (g'' + g'/r) - delta_mu (mu_s - mu)/(mu_2 - mu) g - b sqrt(rho_s d^2/P) mu g^2 (r from the axis)"
                          : "0 = A^2 d^2 g'' - delta_mu (mu_s - mu)/(mu_2 - mu) g - b sqrt(rho_s d^2/P) mu g^2");
  meta(io::pde_key_A, core::shortest(m.A));
  meta(io::pde_key_mu_s, core::shortest(m.mu_s));
  meta(io::pde_key_mu_2, core::shortest(m.mu_2));
  meta(io::pde_key_b, core::shortest(m.b));
  meta("material_from", source);
  meta("interval_d", core::shortest(pr.z.front() / d_flow) + " to " + core::shortest(pr.z.back() / d_flow));
  meta(io::pde_key_nodes, std::to_string(n));
  meta("refine", std::to_string(opt.refine));
  auto end = [](Boundary::Kind k, double g) {
    return k == Boundary::dirichlet ? "dirichlet g = " + core::shortest(g) + " 1/s (DEM g at the end)"
           : k == Boundary::vanishing ? std::string("zero: g = 0 at the base's surface (z = 0, a node added there)")
                                      : std::string("neumann");
  };
  auto top_end = [&](Boundary::Kind k, double g) {
    return k == Boundary::vanishing ? std::string("zero: g = 0 at the free surface (z = H, a node added there)") : end(k, g);
  };
  meta(io::pde_key_first_layer_d, core::shortest(ps.first_layer_z / d_flow));
  meta(io::pde_key_bottom_bc, end(opt.bottom, pr.bottom.g));
  meta(io::pde_key_top_bc, top_end(opt.top, pr.top.g));
  meta("method", to_string(opt.method));
  meta("start", opt.flat_start ? "flat" : "local solution");
  meta(io::pde_key_iterations, std::to_string(s.iterations));
  meta("residual_norm", core::shortest(s.residual_norm));
  meta("continuation", s.continuation ? "yes" : "no");
  meta("convergence", s.log);
  meta(io::pde_key_solve_seconds, core::shortest(seconds));
  const Resolution& res = s.resolution;
  const std::string resolution_text = resolution_words(ps);
  meta("boundary_layers", resolution_text);
  if (res.applies) {
    meta("boundary_layer_width_min_d", core::shortest(res.width / d_flow));
    meta("boundary_layer_node_spacing_d", core::shortest(res.spacing / d_flow));
    meta("creeping_ln_g_grid_error_bound", core::shortest(res.ln_g_error));
  }
  meta("boundary_layers_resolved", res.resolved() ? "yes" : "no");
  std::vector<double> zd(n);
  for (std::size_t i = 0; i < n; ++i) zd[i] = pr.z[i] / d_flow;
  bool finite_log = true;  // (a zero end's ln g is -inf: no column, as files hold finite numbers only)
  for (double x : s.log_g) finite_log = finite_log && std::isfinite(x);
  // ln g stays representable where g itself would underflow
  io::set_pde_columns(out, {pr.z, zd, pr.mu, pr.P, pr.d, s.g, s.g_local, gdem, s.residual, rate, v, vdem},
                      finite_log ? s.log_g : std::vector<double>{}, shells ? io::LayerGeometry::cylindrical : io::LayerGeometry::planar);
  return out;
}

PdeSummary run_pde(const PdeOptions& opt, const core::Provenance& prov) {
  io::refuse_outputs_onto_inputs({{opt.profile, opt.parameters}, {opt.output}, {}});
  io::ProfileFile pf = io::read_profile(opt.profile);
  if (opt.grain_size) pf.use_grain_size(*opt.grain_size);
  const io::Table& t = pf.table;
  std::optional<io::ParameterFile> params;
  if (!opt.parameters.empty()) params = io::read_parameters(opt.parameters);
  ProfileSolution ps = solve_as_asked(pf, params ? &*params : nullptr, opt);
  io::write_table(opt.output, pde_table(ps, t, opt), prov);
  const Solution& s = ps.solution;
  const Resolution& res = s.resolution;
  PdeSummary sum;
  sum.solution = s;
  char b[256];
  std::snprintf(b, sizeof b, "%s: %zu nodes, %d iterations, scaled residual %.3g, %.3g s\n", sum.solution.log.c_str(),
                ps.problem.z.size(), sum.solution.iterations, sum.solution.residual_norm, ps.seconds);
  sum.report = b;
  if (!res.resolved()) sum.report += "warning: " + resolution_words(ps) + "\n";
  return sum;
}

}  // namespace ngf::tools

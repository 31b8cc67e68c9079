#include "pde/pde_command.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/interpolate.hpp"
#include "io/parameters.hpp"
#include "io/pde_format.hpp"
#include "io/table.hpp"
#include "rheology/laws.hpp"

namespace ngf::pde {

namespace {
Boundary::Kind kind(const std::string& s, const char* which) {
  if (s == "dirichlet") return Boundary::dirichlet;
  if (s == "neumann") return Boundary::neumann;
  throw core::UsageError(std::string("--") + which + " '" + s + "': expected dirichlet or neumann");
}
}  // namespace

ProfileSolution solve_profile(const io::ProfileFile& pf, const PdeOptions& opt) {
  if (opt.refine < 1 || opt.refine > 100000) throw core::UsageError("--refine must be between 1 and 100000");
  const io::Table& t = pf.table;
  const double d_flow = pf.d();

  // material: flags, else the parameter file, else the paper's values
  Material m;
  m.A = opt.A;
  m.rho_s = pf.rho_s();
  const rheology::MuI paper = rheology::paper_mu_i;
  m.mu_s = paper.mu_s;
  m.mu_2 = paper.mu_2();
  m.b = paper.b();
  std::string source = "the paper's mu_s, mu_2, b";
  if (!opt.parameters.empty()) {
    const io::ParameterFile pf = io::read_parameters(opt.parameters);
    m.mu_s = pf.value("mu_s");
    m.mu_2 = pf.value("mu_2");
    m.b = pf.value("b");
    source = opt.parameters;
  }
  if (opt.mu_s >= 0) m.mu_s = opt.mu_s;
  if (opt.mu_2 >= 0) m.mu_2 = opt.mu_2;
  if (opt.b >= 0 && opt.I0 >= 0) throw core::UsageError("give --b or --I0, not both");
  if (opt.b >= 0) m.b = opt.b;
  if (opt.I0 > 0) m.b = (m.mu_2 - m.mu_s) / opt.I0;

  // the interval
  using namespace io;
  const auto &z = pf.z(), &flags = pf.flags(), &mu = pf.value(q_friction_coefficient), &P = pf.value(q_pressure),
             &dd = pf.value(q_mean_diameter), &g = pf.value(q_fluidity), &vx = pf.value(q_velocity_x),
             &sxz = pf.value(q_stress_xz);
  const auto& layer = pf.layer();
  std::size_t lo = t.rows(), hi = 0;
  if (!opt.z_range.empty()) {
    const auto c = opt.z_range.find(':');
    double z0 = -1e300, z1 = 1e300;
    auto parse = [&](const std::string& s, double& x) {
      if (s.empty()) return;
      auto r = std::from_chars(s.data(), s.data() + s.size(), x);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        throw core::UsageError("--z-range '" + opt.z_range + "': expected Z0:Z1 in d");
    };
    if (c == std::string::npos) throw core::UsageError("--z-range '" + opt.z_range + "': expected Z0:Z1 in d");
    parse(opt.z_range.substr(0, c), z0);
    parse(opt.z_range.substr(c + 1), z1);
    for (std::size_t r = 0; r < t.rows(); ++r)
      if (z[r] / d_flow >= z0 && z[r] / d_flow <= z1) {
        lo = std::min(lo, r);
        hi = r;
      }
  } else {
    for (std::size_t r = 0; r < t.rows(); ++r)
      if ((static_cast<unsigned>(flags[r]) & opt.exclude_flags) == 0) {
        lo = std::min(lo, r);
        hi = r;
      }
  }
  if (lo >= t.rows() || hi < lo + 2)
    throw core::InputError(t.source + ": the interval holds fewer than 3 layers (all flagged? give --z-range)");

  // nodes: the layers, or k nodes per layer interval with mu, P, d interpolated linearly
  Problem pr;
  const std::vector<double> zl(z.begin() + lo, z.begin() + hi + 1);
  auto sub = [&](const std::vector<double>& v) { return std::vector<double>(v.begin() + lo, v.begin() + hi + 1); };
  const auto mul = sub(mu), Pl = sub(P), dl = sub(dd);
  for (std::size_t r = 0; r + 1 < zl.size(); ++r)
    for (int k = 0; k < opt.refine; ++k) pr.z.push_back(zl[r] + (zl[r + 1] - zl[r]) * k / opt.refine);
  pr.z.push_back(zl.back());
  for (double zz : pr.z) {
    pr.mu.push_back(core::interpolate(zl, mul, zz));
    pr.P.push_back(core::interpolate(zl, Pl, zz));
    pr.d.push_back(std::max(core::interpolate(zl, dl, zz), 0.0));
  }
  for (std::size_t i = 0; i < pr.z.size(); ++i) {
    if (!(pr.d[i] > 0)) pr.d[i] = d_flow;
    char b[96];
    const std::size_t r = lo + i / opt.refine;
    std::snprintf(b, sizeof b, "%s:%lld: layer %.0f (z = %.4g d)", t.source.c_str(),
                  static_cast<long long>(t.row_line[std::min(r, hi)]), layer[std::min(r, hi)], pr.z[i] / d_flow);
    pr.label.push_back(b);
  }
  pr.bottom = {kind(opt.bottom, "bottom"), g[lo]};
  pr.top = {kind(opt.top, "top"), g[hi]};
  SolveOptions so;
  so.method = parse_method(opt.method);
  so.flat_start = opt.flat_start;
  so.tolerance = opt.tolerance;
  const auto t0 = std::chrono::steady_clock::now();
  Solution s = solve(pr, m, so);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // the velocity the model predicts: dv/dz = sign(sigma_xz) g mu from the bottom of the interval
  const std::size_t n = pr.z.size();
  std::vector<double> v(n), vdem(n), gdem(n), sx(n), rate(n);
  const auto vl = sub(vx), gl = sub(g), sl = sub(sxz);
  for (std::size_t i = 0; i < n; ++i) {
    vdem[i] = core::interpolate(zl, vl, pr.z[i]);
    gdem[i] = core::interpolate(zl, gl, pr.z[i]);
    sx[i] = core::interpolate(zl, sl, pr.z[i]);
    rate[i] = s.g[i] * pr.mu[i];
  }
  v[0] = vdem[0];
  for (std::size_t i = 1; i < n; ++i) {
    const double r0 = std::copysign(rate[i - 1], sx[i - 1]), r1 = std::copysign(rate[i], sx[i]);
    v[i] = v[i - 1] + 0.5 * (r0 + r1) * (pr.z[i] - pr.z[i - 1]);
  }

  ProfileSolution ps;
  ps.problem = std::move(pr);
  ps.material = m;
  ps.material_source = source;
  ps.solution = std::move(s);
  ps.velocity_pde = std::move(v);
  ps.velocity_dem = std::move(vdem);
  ps.fluidity_dem = std::move(gdem);
  ps.shear_rate_pde = std::move(rate);
  ps.seconds = seconds;
  ps.d = d_flow;
  return ps;
}

PdeSummary run_pde(const PdeOptions& opt, const core::Provenance& prov) {
  const io::ProfileFile pf = io::read_profile(opt.profile);
  const io::Table& t = pf.table;
  ProfileSolution ps = solve_profile(pf, opt);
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
  for (const char* k : {"flow", "family", "top_bc", "d_m", "rho_s_kg_per_m3", "P_wall_Pa", "V_wall_m_per_s",
                        "gravity_m_per_s2", "scale"})
    if (t.find_meta(k)) out.meta.emplace_back(k, *t.find_meta(k));
  auto meta = [&](const std::string& k, const std::string& v2) { out.meta.emplace_back(k, v2); };
  meta(io::pde_format_key, io::pde_format_tag);
  meta("profile", t.source);
  meta("equation", "0 = A^2 d^2 g'' - delta_mu (mu_s - mu)/(mu_2 - mu) g - b sqrt(rho_s d^2/P) mu g^2");
  meta("A", core::shortest(m.A));
  meta("mu_s", core::shortest(m.mu_s));
  meta("mu_2", core::shortest(m.mu_2));
  meta("b", core::shortest(m.b));
  meta("material_from", source);
  meta("interval_d", core::shortest(pr.z.front() / d_flow) + " to " + core::shortest(pr.z.back() / d_flow));
  meta("nodes", std::to_string(n));
  meta("refine", std::to_string(opt.refine));
  meta("bottom_bc", opt.bottom + (opt.bottom == "dirichlet" ? " g = " + core::shortest(pr.bottom.g) + " 1/s (DEM g at the end)" : ""));
  meta("top_bc_pde", opt.top + (opt.top == "dirichlet" ? " g = " + core::shortest(pr.top.g) + " 1/s (DEM g at the end)" : ""));
  meta("method", opt.method);  // validated by solve_profile
  meta("start", opt.flat_start ? "flat" : "local solution");
  meta("iterations", std::to_string(s.iterations));
  meta("residual_norm", core::shortest(s.residual_norm));
  meta("continuation", s.continuation ? "yes" : "no");
  meta("convergence", s.log);
  meta("solve_seconds", core::shortest(seconds));
  std::vector<double> zd(n);
  for (std::size_t i = 0; i < n; ++i) zd[i] = pr.z[i] / d_flow;
  bool finite_log = true;
  for (double x : s.log_g) finite_log = finite_log && std::isfinite(x);
  // ln g stays representable where g itself would underflow
  io::set_pde_columns(out, {pr.z, zd, pr.mu, pr.P, pr.d, s.g, s.g_local, gdem, s.residual, rate, v, vdem},
                      finite_log ? s.log_g : std::vector<double>{});
  io::write_table(opt.output, out, prov);
  PdeSummary sum;
  sum.solution = s;
  char b[256];
  std::snprintf(b, sizeof b, "%s: %zu nodes, %d iterations, scaled residual %.3g, %.3g s\n", sum.solution.log.c_str(), n,
                sum.solution.iterations, sum.solution.residual_norm, seconds);
  sum.report = b;
  return sum;
}

}  // namespace ngf::pde

// ngf-fit, ngf-pde-solve and ngf-compare from the command line: bad-input tables, the chain on the
// 20 bundled small-scale profiles with physical sanity checks, issue 14's targets on the 20 long-scale
// ones, and ngf-compare on constructed inputs with known answers.
#include <gtest/gtest.h>

#include <fstream>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

#include "cli_util.hpp"

namespace {

const std::string fit = NGF_FIT, pde = NGF_PDE, cmp = NGF_COMPARE, samples = NGF_SAMPLES;
const std::string profiles_dir = samples + "/profiles-small";

std::string all_profiles() { return profiles_dir + "/*.profile.tsv"; }

// a parameter file's values by name (standard_error: their standard errors instead)
std::map<std::string, double> parameters(const std::string& text, bool standard_error = false) {
  std::map<std::string, double> p;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string name;
    double v = 0, se = 0;
    ls >> name >> v >> se;
    p[name] = standard_error ? se : v;
  }
  return p;
}

std::map<std::string, std::string> header(const std::string& text) { return parse_tsv(text).meta; }

// columns of a TSV table by name
std::map<std::string, std::vector<double>> columns(const std::string& text) {
  const Tsv t = parse_tsv(text);
  std::map<std::string, std::vector<double>> c;
  for (const auto& n : t.names) c[n] = t.column(n);
  return c;
}

struct Case {
  const char* name;
  std::string cmd;
  int code;
  std::string expect;
};

void run_table(const std::vector<Case>& cases, const std::string& tool) {
  for (const auto& c : cases) {
    const auto r = sh(c.cmd);
    EXPECT_EQ(r.code, c.code) << c.name << "\n" << r.err;
    const std::string& where = c.code == 0 ? r.out + r.err : r.err;
    EXPECT_NE(where.find(c.expect), std::string::npos) << c.name << ": expected '" << c.expect << "' in\n" << where;
    if (c.code == 1) EXPECT_EQ(r.err.rfind(tool + ": ", 0), 0u) << c.name << ": " << r.err;
  }
}

// An awk filter over a profile: BODY runs on each data row with c["name"] the column of each name, the
// row printed after it (numbers at full precision).
std::string edit_rows(const std::string& body) {
  return "awk -F'\\t' 'BEGIN {OFS = \"\\t\"; CONVFMT = \"%.17g\"} /^#layer/ {for (i = 1; i <= NF; i++) {n = $i; "
         "sub(/\\[.*/, \"\", n); sub(/^#/, \"\", n); c[n] = i}} /^#/ {print; next} {" + body + "; print}'";
}
// An awk filter that rewrites column NAME of a profile's data rows with EXPR (unflagged rows only).
std::string edit_column(const std::string& name, const std::string& expr) {
  return edit_rows("if ($c[\"flags\"] == 0) $c[\"" + name + "\"] = " + expr);
}

}  // namespace

TEST(CliFit, Table) {
  const std::string one = profiles_dir + "/planar-V1.profile.tsv";
  const std::string zero_dv = (tmp() / "fit-zero-dv.tsv").string();
  sh(edit_column("velocity_fluctuation", "0") + " " + one + " > " + zero_dv);
  run_table(
      {
          {"help", fit + " --help", 0, "Fit the mu(I) law"},
          {"version", fit + " --version", 0, "ngf-fit 0.1.0"},
          {"no input", fit, 2, "ngf-fit: profiles is required"},
          {"missing file", fit + " /nonexistent.tsv", 1, "/nonexistent.tsv: cannot open"},
          {"not a profile", fit + " " + samples + "/planar-V1/meta.planar-V1.txt", 1, "data before the column header"},
          {"zero dv", fit + " " + zero_dv, 1, "velocity fluctuation 0 in an unflagged layer"},
          {"too few points", fit + " " + one, 1, "at least 4 needed"},
          {"bad branch", fit + " --branch up " + one, 2, "--branch: 'up' is not one of auto, minus, plus"},
          {"bad start", fit + " --no-f --mu-start 0.3,0.5 " + all_profiles(), 2, "--mu-start: expected 3 numbers"},
          {"poor start", fit + " --no-f --mu-start 5,-3,1e-9 " + all_profiles() + " -o /dev/null", 1,
           "mu(I): no convergence in 500 iterations"},
      },
      "ngf-fit");
}

TEST(CliFit, TwentyBundledFlowsGivePhysicalLaws) {
  const auto r = sh(fit + " " + all_profiles() + " -o -");
  ASSERT_EQ(r.code, 0) << r.err;
  auto p = parameters(r.out);
  const auto h = header(r.out);
  EXPECT_EQ(h.at("profiles"), "20");
  EXPECT_GT(p.at("mu_s"), 0.25);
  EXPECT_LT(p.at("mu_s"), 0.5);
  EXPECT_GT(p.at("mu_2"), p.at("mu_s"));
  EXPECT_EQ(p.at("F_branch"), -1);  // the branch the paper's text describes
  // F decreasing above 0.58, zero below 0.66
  auto F = [&](double phi) {
    const double u = phi - p.at("F_phi_star");
    return p.at("F0") + (-u - std::sqrt(u * u + p.at("F_w") * p.at("F_w"))) / p.at("F_c");
  };
  EXPECT_LT(F(0.60), F(0.58));
  EXPECT_LT(F(0.62), F(0.60));
  EXPECT_GT(p.at("F_zero_phi"), 0.58);
  EXPECT_LT(p.at("F_zero_phi"), 0.66);
  // b measured without the form: the small-I slope (profiles-small: V0.25 at I = 0.0157 and the three
  // slow planar flows, which have no unflagged layers there, leave fewer than 3 points: none), and
  // each point against the fit and the paper
  EXPECT_NE(r.err.find("b measured without the form: none (line fit: 0 points"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("| planar-V1 | 0.0"), std::string::npos) << r.err;
  const auto wide = sh(fit + " --mu-small-I 0.1 " + all_profiles() + " -o -");
  ASSERT_EQ(wide.code, 0) << wide.err;
  const auto pw = parameters(wide.out);
  EXPECT_GT(pw.at("mu_small_I_slope"), 0.3);  // mu rises with I
  EXPECT_LT(pw.at("mu_small_I_slope"), 1.5);
  EXPECT_NEAR(pw.at("mu_small_I_intercept"), pw.at("mu_s"), 0.02);
  EXPECT_EQ(header(wide.out).at("mu_small_I_points"), "3 (I <= 0.1)");
  // the planar flows' points against F, in order of I: each row's F fit is the fitted F at its Phi_s and
  // its ln residual is ln(g d/dv / F fit)
  {
    std::istringstream rep(r.err);
    std::string line;
    std::vector<double> Is;
    while (std::getline(rep, line)) {
      if (line.rfind("| planar-V", 0) != 0 || std::count(line.begin(), line.end(), '|') != 9) continue;
      std::vector<std::string> cell;
      std::istringstream ls(line.substr(1));
      for (std::string c; std::getline(ls, c, '|');) cell.push_back(c);
      const double I = std::stod(cell[1]), phi = std::stod(cell[2]), gn = std::stod(cell[3]), Ffit = std::stod(cell[4]),
                   ln = std::stod(cell[5]);
      const double slope = std::abs(F(phi + 1e-4) - F(phi)) / 1e-4;  // Phi_s is printed to 1e-4
      EXPECT_NEAR(Ffit, F(phi), 1e-3 + slope * 5e-5) << line;
      EXPECT_NEAR(ln, std::log(gn / Ffit), 2e-3) << line;
      Is.push_back(I);
    }
    EXPECT_EQ(Is.size(), 6u) << "planar-V0.25 to V9 (V16 failed its equilibrium check, the slow three have no layers)";
    EXPECT_TRUE(std::is_sorted(Is.begin(), Is.end()));
  }
  // the report compares the supplement's alternatives
  EXPECT_NE(r.err.find("equation of state"), std::string::npos);
  EXPECT_NE(r.err.find("paper's hyperbola"), std::string::npos);
}

TEST(CliPde, Table) {
  const std::string one = profiles_dir + "/planar-V1.profile.tsv";
  const std::string bad_mu = (tmp() / "pde-mu2.tsv").string();
  sh(edit_column("friction_coefficient", "0.97") + " " + one + " > " + bad_mu);
  run_table(
      {
          {"help", pde + " --help", 0, "Solve the steady NGF equation"},
          {"version", pde + " --version", 0, "ngf-pde-solve 0.1.0"},
          {"no input", pde, 2, "ngf-pde-solve: profile is required"},
          {"missing file", pde + " /nonexistent.tsv", 1, "/nonexistent.tsv: cannot open"},
          {"bad method", pde + " --method euler " + one, 2, "--method: 'euler' is not one of newton, transient"},
          {"bad bc", pde + " --top free " + one, 2, "--top: 'free' is not one of dirichlet, neumann"},
          {"mu >= mu_2", pde + " " + bad_mu, 1, "no steady local solution exists there"},
          {"empty range", pde + " --z-range 100:200 " + one, 1, "fewer than 3 layers"},
          {"bad z-range", pde + " --z-range 3:x " + one, 2, "--z-range: expected Z0:Z1 in d"},
          {"both b and I0", pde + " --b 1 --I0 0.5 " + one, 2, "--b excludes --I0"},
          {"ok", pde + " " + one, 0, "newton converged"},
      },
      "ngf-pde-solve");
  const auto bad = sh(pde + " " + bad_mu + " -o /dev/null");
  EXPECT_NE(bad.err.find("pde-mu2.tsv:"), std::string::npos) << "names the file and line: " << bad.err;
}

TEST(CliPde, NewtonAndTransientAgreeOnEveryBundledFlow) {
  const auto list = sh("ls " + all_profiles());
  std::istringstream in(list.out);
  std::string f;
  int n = 0;
  while (std::getline(in, f)) {
    const auto a = sh(pde + " -q " + f + " --refine 4");
    if (a.code != 0) {  // flows without 3 unflagged layers have no interval: that must be the reason
      EXPECT_NE(a.err.find("fewer than 3 layers"), std::string::npos) << f << ": " << a.err;
      continue;
    }
    const auto b = sh(pde + " -q --method transient " + f + " --refine 4");
    ASSERT_EQ(b.code, 0) << f << ": " << b.err;
    EXPECT_LT(std::stod(header(a.out).at("residual_norm")), 1e-10);
    const auto ga = columns(a.out).at("fluidity_pde"), gb = columns(b.out).at("fluidity_pde");
    ASSERT_EQ(ga.size(), gb.size());
    for (std::size_t i = 0; i < ga.size(); ++i) {
      ASSERT_GT(ga[i], 0) << f;
      EXPECT_NEAR(gb[i] / ga[i], 1.0, 1e-7) << f << " node " << i;
    }
    ++n;
  }
  EXPECT_GE(n, 10);
}

namespace {
// A homogeneous flow where the three definitions agree exactly: mu and P constant, g_op = the local
// mu(I) solution (which is then the PDE solution too), and dv such that F(Phi) dv/d = g_op.
struct Constructed {
  double mu_s = 0.37, delta_mu = 0.58, I0 = 0.56, F0 = 2.0, phi_star = 0.58, w = 0.0124, c = 0.048;
  double mu = 0.45, P = 62.5, phi = 0.57, d = 8e-4, rho = 2500;
  double F() const {
    const double u = phi - phi_star;
    return F0 + (-u - std::sqrt(u * u + w * w)) / c;
  }
  double g() const {
    const double b = delta_mu / I0;
    return std::sqrt(P / (rho * d * d)) * delta_mu * (mu - mu_s) / (b * mu * (mu_s + delta_mu - mu));
  }
  std::string params() const {
    std::string s = "# ngf-fit 0.1.0\n# command: constructed\n#parameter\tvalue\tstandard_error\tunit\n";
    auto row = [&](const char* n, double v) { s += std::string(n) + "\t" + std::to_string(v) + "\t0\t1\n"; };
    char b[64];
    auto rowx = [&](const char* n, double v) {
      std::snprintf(b, sizeof b, "%.17g", v);
      s += std::string(n) + "\t" + b + "\t0\t1\n";
    };
    rowx("mu_s", mu_s);
    rowx("delta_mu", delta_mu);
    rowx("I0", I0);
    rowx("mu_2", mu_s + delta_mu);
    rowx("b", delta_mu / I0);
    rowx("F0", F0);
    rowx("F_phi_star", phi_star);
    rowx("F_w", w);
    rowx("F_c", c);
    row("F_branch", -1);
    return s;
  }
  std::string profile(double dv_factor) const {
    std::string s =
        "# ngf-average 0.1.0\n# command: constructed\n# profile_format = ngf-profile 1\n# flow = constructed\n"
        "# family = planar\n# d_m = 0.0008\n# rho_s_kg_per_m3 = 2500\n# layer_width_m = 0.0004\n"
        "#layer[1]\tz[m]\tflags[1]\tpacking_fraction[1]\tpacking_fraction_smoothed[1]\tmean_diameter[m]\t"
        "velocity_x[m/s]\tvelocity_fluctuation[m/s]\tstress_zz[Pa]\tstress_xz[Pa]\tpressure[Pa]\tshear_stress[Pa]\t"
        "friction_coefficient[1]\tshear_rate[1/s]\tinertial_number[1]\tfluidity[1/s]\tnormalized_fluidity[1]\n";
    const double gd = g() * mu, dv = g() * d / F() * dv_factor;
    char b[512];
    for (int k = 0; k < 30; ++k) {
      const double z = (k + 0.5) * 4e-4;
      std::snprintf(b, sizeof b, "%d\t%.17g\t0\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n",
                    k, z, phi, phi, d, gd * z, dv, -P, mu * P, P, mu * P, mu, gd, gd * d / std::sqrt(P / rho), g(),
                    g() * d / dv);
      s += b;
    }
    return s;
  }
};
}  // namespace

TEST(CliCompare, ExactAgreementGivesZeroAndAKnownFactorIsReported) {
  Constructed c;
  const auto dir = tmp();
  const std::string params = (dir / "cmp-params.tsv").string(), exact = (dir / "cmp-exact.tsv").string(),
                    off = (dir / "cmp-off.tsv").string();
  std::ofstream(params) << c.params();
  std::ofstream(exact) << c.profile(1.0);
  std::ofstream(off) << c.profile(2.0);  // dv twice too large: g_micro = 2 g_op
  auto r = sh(cmp + " -q --params " + params + " " + exact);
  ASSERT_EQ(r.code, 0) << r.err;
  auto col = columns(r.out);
  EXPECT_NEAR(col.at("rms_ln_op_pde")[0], 0, 1e-9);
  EXPECT_NEAR(col.at("rms_ln_op_micro")[0], 0, 1e-9);
  EXPECT_NEAR(col.at("rms_ln_pde_micro")[0], 0, 1e-9);
  r = sh(cmp + " -q --params " + params + " " + off);
  ASSERT_EQ(r.code, 0) << r.err;
  col = columns(r.out);
  EXPECT_NEAR(col.at("rms_ln_op_micro")[0], std::log(2.0), 1e-9);
  EXPECT_NEAR(col.at("max_ln_pde_micro")[0], std::log(2.0), 1e-9);
  EXPECT_NEAR(col.at("rms_ln_op_pde")[0], 0, 1e-9);
  // the Makefile's gate
  r = sh(cmp + " -q --max-log-error 0.5 --params " + params + " " + off + " -o /dev/null");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("op vs micro: RMS |ln| 0.693 > 0.500"), std::string::npos) << r.err;
  run_table(
      {
          {"no params", cmp + " " + exact, 2, "--params is required"},
          {"params without F", cmp + " --params " + exact + " " + exact, 1, "data before the '#parameter"},
          {"A scan upside down", cmp + " --params " + params + " --a-min 0.5 --a-max 0.2 " + exact + " -o /dev/null", 2,
           "the A scan needs its largest A above its smallest (0.5 to 0.2)"},
      },
      "ngf-compare");
}

TEST(CliCompare, ChainOnTheTwentyBundledFlows) {
  const auto dir = tmp() / "chain";
  fs::create_directories(dir);
  const std::string params = (dir / "parameters.tsv").string();
  auto r = sh(fit + " -q " + all_profiles() + " -o " + params + " --collapse-data " + (dir / "collapse.tsv").string());
  ASSERT_EQ(r.code, 0) << r.err;
  r = sh(cmp + " -q --params " + params + " " + all_profiles() + " --report " + (dir / "report.md").string() +
         " --figures " + (dir / "figures").string() + " -o " + (dir / "summary.tsv").string());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* png : {"collapse.png", "mu_I.png", "alternatives.png", "equilibrium.png", "g_planar.png",
                          "g_gravity.png", "g_chute.png"})
    EXPECT_GT(fs::exists(dir / "figures" / png) ? fs::file_size(dir / "figures" / png) : 0, 10000u) << png;
  const std::string rep = slurp(dir / "report.md");
  EXPECT_NE(rep.find("| **all** |"), std::string::npos);
  // the figure's collapse points are the fit's (a planar flow's bulk point, the other flows' layers),
  // plus those of the flows the fit leaves out (failed equilibrium, I above its range)
  std::vector<std::pair<double, double>> figure;
  {
    std::istringstream in(slurp(dir / "figures" / "collapse.dat"));
    std::string line;
    std::vector<std::string> names;  // the figure data name their columns on the first line after the comment
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      if (names.empty()) {
        for (std::string w; ls >> w;) names.push_back(w);
        continue;
      }
      std::map<std::string, double> v;
      for (const auto& n : names) ls >> v[n];
      ASSERT_FALSE(ls.fail()) << line;
      figure.emplace_back(v.at("phi_smoothed"), v.at("g_d_over_dv"));
    }
    ASSERT_EQ(names, (std::vector<std::string>{"phi_smoothed", "g_d_over_dv", "family_code"}));
  }
  const auto fitted = columns(slurp(dir / "collapse.tsv"));
  const auto &phi = fitted.at("packing_fraction_smoothed"), &gn = fitted.at("normalized_fluidity");
  ASSERT_GT(phi.size(), 100u);
  EXPECT_LE(phi.size(), figure.size());
  for (std::size_t i = 0; i < phi.size(); ++i)
    EXPECT_TRUE(std::any_of(figure.begin(), figure.end(), [&](const auto& p) {
      return std::abs(p.first - phi[i]) <= 1e-12 * phi[i] && std::abs(p.second - gn[i]) <= 1e-12 * gn[i];
    })) << "fit point " << i << " (" << phi[i] << ", " << gn[i] << ") is not in the figure";
  // the agreement reached on these 20 small-scale flows (make demo's summary: overall RMS |ln| 0.049
  // for g_op against g_micro, 0.088 against g_pde): a regression to twice that fails
  const auto h = header(slurp(dir / "summary.tsv"));
  EXPECT_LT(std::stod(h.at("overall_rms_ln_op_micro")), 0.098);
  EXPECT_LT(std::stod(h.at("overall_rms_ln_op_pde")), 0.18);
}

// A run that fails after its first output leaves none of them (issue 34): ngf-fit whose report cannot be
// written keeps no parameter file or collapse data (a Makefile would take the target as made), and
// ngf-compare whose last output fails leaves no figures directory, no summary, no staging directory; a
// successful run into an existing figures directory replaces its files.
TEST(CliCompare, AFailedRunLeavesNoneOfItsOutputs) {
  const auto dir = tmp() / "all-or-nothing";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string params = (dir / "parameters.tsv").string(), collapse = (dir / "collapse.tsv").string();
  auto r = sh(fit + " -q " + all_profiles() + " -o " + params + " --collapse-data " + collapse + " --report " +
              (dir / "missing" / "r.md").string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("missing/r.md: cannot create output"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(params)) << "a failed run left its parameter file";
  EXPECT_FALSE(fs::exists(collapse)) << "a failed run left its collapse data";
  ASSERT_EQ(sh(fit + " -q " + all_profiles() + " -o " + params).code, 0);
  const auto figures = dir / "figures", summary = dir / "summary.tsv";
  r = sh(cmp + " -q --params " + params + " " + all_profiles() + " --figures " + figures.string() + " -o " +
         summary.string() + " --headline " + (dir / "missing" / "h.tsv").string());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_FALSE(fs::exists(figures)) << "a failed run left its figures directory";
  EXPECT_FALSE(fs::exists(summary)) << "a failed run left its summary";
  std::size_t left = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++left;
  EXPECT_EQ(left, 1u) << "only the parameter file: no temporary or staging files";
  // into an existing directory with an old figure: replaced, and the directory's other files kept
  fs::create_directories(figures);
  std::ofstream(figures / "collapse.png") << "old";
  std::ofstream(figures / "notes.txt") << "mine";
  r = sh(cmp + " -q --params " + params + " " + all_profiles() + " --figures " + figures.string() + " -o " + summary.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_GT(fs::file_size(figures / "collapse.png"), 10000u);
  EXPECT_EQ(slurp(figures / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(summary));
}

namespace {
// A chute-like profile (flowing at both walls, creeping between: mu from 0.55 down to 0 and back) whose
// g_op is given per layer; the rest of its columns consistent with it.
std::string chute_profile(const std::vector<double>& g) {
  const std::size_t n = g.size();
  std::string s =
      "# ngf-average 0.1.0\n# command: constructed\n# profile_format = ngf-profile 1\n# flow = synthetic-chute\n"
      "# family = chute\n# d_m = 0.0008\n# rho_s_kg_per_m3 = 2500\n# layer_width_m = 0.0004\n"
      "#layer[1]\tz[m]\tflags[1]\tpacking_fraction[1]\tpacking_fraction_smoothed[1]\tmean_diameter[m]\t"
      "velocity_x[m/s]\tvelocity_fluctuation[m/s]\tstress_zz[Pa]\tstress_xz[Pa]\tpressure[Pa]\tshear_stress[Pa]\t"
      "friction_coefficient[1]\tshear_rate[1/s]\tinertial_number[1]\tfluidity[1/s]\tnormalized_fluidity[1]\n";
  char b[512];
  double v = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = (k + 0.5) / n, z = (k + 0.5) * 4e-4, mu = 0.55 * std::abs(2 * x - 1) + 0.01, P = 300 + 100 * x;
    const double gd = g[k] * mu, dv = 0.01;
    v += gd * 4e-4;
    std::snprintf(b, sizeof b, "%zu\t%.17g\t0\t0.6\t0.6\t8e-4\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n",
                  k, z, v, dv, -P, mu * P, P, mu * P, mu, gd, gd * 8e-4 / std::sqrt(P / 2500), g[k], g[k] * 8e-4 / dv);
    s += b;
  }
  return s;
}
}  // namespace

// Synthetic profiles built from the NGF equation at A = 0.6 (ngf-pde-solve on a chute-like profile):
// ngf-compare's best-fit A is 0.6, exactly without noise and within its standard error with a 3 %
// deterministic scatter on g_op; the local and straight-line baselines are far worse there.
TEST(CliCompare, SyntheticNgfProfileGivesItsA) {
  Constructed c;
  const auto dir = tmp() / "synthetic-A";
  fs::create_directories(dir);
  const std::string params = (dir / "params.tsv").string(), start = (dir / "start.tsv").string(),
                    sol = (dir / "pde.tsv").string();
  std::ofstream(params) << c.params();
  std::vector<double> g(40, 50.0);  // only the two ends matter: the PDE's Dirichlet values
  g.front() = 120;
  g.back() = 150;
  std::ofstream(start) << chute_profile(g);
  auto r = sh(pde + " -q --params " + params + " --A 0.6 " + start + " -o " + sol);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto gp = parse_tsv(slurp(sol)).column("fluidity_pde");
  ASSERT_EQ(gp.size(), g.size());
  for (double noise : {0.0, 0.03}) {
    std::vector<double> gs = gp;
    for (std::size_t k = 1; k + 1 < gs.size(); ++k) gs[k] *= 1 + noise * std::sin(7.3 * k);
    const std::string prof = (dir / ("synthetic-" + std::to_string(noise) + ".tsv")).string();
    std::ofstream(prof) << chute_profile(gs);
    r = sh(cmp + " -q --params " + params + " " + prof + " -o -");
    ASSERT_EQ(r.code, 0) << r.err;
    const auto h = header(r.out);
    const double A = std::stod(h.at("overall_best_A")), se = std::stod(h.at("overall_best_A_se"));
    if (noise == 0) {
      EXPECT_NEAR(A, 0.6, 2e-3);
    } else {
      EXPECT_NEAR(A, 0.6, 2 * se) << "A " << A << " +- " << se;
      EXPECT_LT(se, 0.1);
    }
    EXPECT_EQ(h.at("family_chute_tests_nonlocal"), "yes");
    EXPECT_GT(std::stod(h.at("family_chute_rms_ln_op_line")), 3 * std::stod(h.at("family_chute_rms_ln_op_pde")));
    std::printf("noise %.2f: best A %.4f +- %.4f, PDE %.4f, line %s, local %s\n", noise, A, se,
                std::stod(h.at("family_chute_rms_ln_op_pde")), h.at("family_chute_rms_ln_op_line").c_str(),
                h.at("family_chute_rms_ln_op_local").c_str());
  }
}

namespace {
struct ngf_test_hyperbola {  // the paper's F(Phi), -sqrt branch (as Constructed's)
  double F0 = 2.0, phi_star = 0.58, w = 0.0124, c = 0.048;
  double operator()(double phi) const {
    const double u = phi - phi_star;
    return F0 + (-u - std::sqrt(u * u + w * w)) / c;
  }
};
// A profile of n layers where g d/dv = F(Phi) exactly (F the paper's hyperbola), Phi(x) along the
// height x in (0, 1); mu 0.45 (flowing, below mu_2), P 100 Pa, dv 0.01 m/s; standard errors 1 %.
std::string known_f_profile(const std::string& flow, const std::string& family, int n, double phi0, double phi1,
                            double factor = 1) {
  const ngf_test_hyperbola F;
  std::string s = "# ngf-average 0.1.0\n# command: constructed\n# profile_format = ngf-profile 1\n# flow = " + flow +
                  "\n# family = " + family + "\n# d_m = 0.0008\n# rho_s_kg_per_m3 = 2500\n# layer_width_m = 0.0004\n"
                  "#layer[1]\tz[m]\tflags[1]\tpacking_fraction[1]\tpacking_fraction_smoothed[1]\tpacking_fraction_smoothed_se[1]\t"
                  "mean_diameter[m]\tvelocity_x[m/s]\tvelocity_fluctuation[m/s]\tstress_zz[Pa]\tstress_xz[Pa]\tpressure[Pa]\t"
                  "shear_stress[Pa]\tfriction_coefficient[1]\tfriction_coefficient_se[1]\tshear_rate[1/s]\tinertial_number[1]\t"
                  "inertial_number_se[1]\tfluidity[1/s]\tnormalized_fluidity[1]\tnormalized_fluidity_se[1]\n";
  char b[640];
  double v = 0;
  for (int k = 0; k < n; ++k) {
    const double x = (k + 0.5) / n, z = (k + 0.5) * 4e-4, phi = phi0 + (phi1 - phi0) * x, mu = 0.45, P = 100, dv = 0.01;
    const double gn = factor * F(phi), g = gn * dv / 8e-4, gd = g * mu, I = gd * 8e-4 / std::sqrt(P / 2500);
    v += gd * 4e-4;
    std::snprintf(b, sizeof b,
                  "%d\t%.17g\t0\t%.17g\t%.17g\t1e-4\t8e-4\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t0.001\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n",
                  k, z, phi, phi, v, dv, -P, mu * P, P, mu * P, mu, gd, I, 0.01 * I, g, gn, 0.01 * gn);
    s += b;
  }
  return s;
}
}  // namespace

// Three families on a known F (the paper's): the F fitted on two of them predicts the third's
// g = F(Phi) dv/d (leave-one-family-out RMS |ln| below 1e-3), as it does leaving out one flow.
TEST(CliCompare, KnownFIsPredictedByTheOtherFamilies) {
  Constructed c;
  const auto dir = tmp() / "known-F";
  fs::create_directories(dir);
  const std::string params = (dir / "params.tsv").string();
  std::ofstream(params) << c.params();
  std::string files;
  for (const auto& [flow, fam, n, p0, p1] : {std::tuple{"kf-planar", "planar", 30, 0.52, 0.52},
                                             std::tuple{"kf-gravity", "gravity", 40, 0.45, 0.615},
                                             std::tuple{"kf-chute", "chute", 40, 0.47, 0.62}}) {
    const std::string f = (dir / (std::string(flow) + ".tsv")).string();
    std::ofstream(f) << known_f_profile(flow, fam, n, p0, p1);
    files += " " + f;
  }
  auto r = sh(cmp + " -q --params " + params + files + " -o -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto h = header(r.out);
  for (const char* fam : {"gravity", "chute"}) {
    const std::string pre = std::string("family_") + fam + "_";
    EXPECT_LT(std::stod(h.at(pre + "rms_ln_op_micro")), 1e-6) << fam;  // in-sample: the very F
    EXPECT_LT(std::stod(h.at(pre + "rms_ln_op_micro_without_family")), 1e-3) << fam;
    EXPECT_LT(std::stod(h.at(pre + "rms_ln_op_micro_without_flow")), 1e-3) << fam;
  }
  // the control: a chute on 1.3 F is not predicted by the other families (ln 1.3 = 0.26)
  const std::string off = (dir / "kf-chute-off.tsv").string();
  std::ofstream(off) << known_f_profile("kf-chute", "chute", 40, 0.47, 0.62, 1.3);
  r = sh(cmp + " -q --params " + params + " " + (dir / "kf-planar.tsv").string() + " " + (dir / "kf-gravity.tsv").string() +
         " " + off + " -o -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NEAR(std::stod(header(r.out).at("family_chute_rms_ln_op_micro_without_family")), std::log(1.3), 0.01);
}

// The fits' points: planar-V16 fails its equilibrium check and is left out unless asked; asked, its bulk
// I = 0.935 lies beyond the paper's range and is left out of mu(I) unless --mu-max-I 0 (then mu(I) has
// its 7th point); a lower --mu-max-I drops the points above it, naming them.
TEST(CliFit, FailedEquilibriumAndLargeIAreLeftOut) {
  auto report = [&](const std::string& args) {
    const auto rep = tmp() / "fit-points.md";
    const auto r = sh(fit + " -q " + args + " " + all_profiles() + " -o /dev/null --report " + rep.string());
    EXPECT_EQ(r.code, 0) << args << ": " << r.err;
    return slurp(rep);
  };
  std::string r = report("");
  EXPECT_NE(r.find("Failed their equilibrium check (not used: their stresses are not trusted): planar-V16"), std::string::npos);
  EXPECT_NE(r.find("6 points (flow, families planar)"), std::string::npos);
  r = report("--include-failed-equilibrium");
  EXPECT_NE(r.find("I > 0.6 (not used): planar-V16 (I = 0.935)"), std::string::npos) << r.substr(0, 600);
  EXPECT_NE(r.find("6 points (flow, families planar)"), std::string::npos);
  r = report("--include-failed-equilibrium --mu-max-I 0");
  EXPECT_NE(r.find("7 points (flow, families planar)"), std::string::npos);
  r = report("--mu-max-I 0.3");
  EXPECT_NE(r.find("I > 0.3 (not used): planar-V9 (I = 0.547)"), std::string::npos) << r.substr(0, 600);
  EXPECT_NE(r.find("5 points (flow, families planar)"), std::string::npos);
  EXPECT_EQ(sh(fit + " -q --mu-max-I -1 " + all_profiles() + " -o -").code, 2) << "a negative limit is a usage error";
}

// Issue 14's targets, from the 20 bundled long-scale profiles (data-samples/profiles-long, made by
// `make reproduce SCALE=long && make bundle-profiles SCALE=long`) by our own tools: every flow has unflagged
// layers; each chute at least 26 of them and one at I <= 1.5e-3; each gravity flow an unflagged span of
// at least 6 d and the family one layer at I <= 2e-3; at least 5 collapse points at Phi_s >= 0.625 with
// g d/dv <= 0.3 (issue 14's target; the fitted zero's statistical error below 0.002, though the zero lies beyond the data:
// a bound, checked below); b within 0.1 of the paper's 1.041.
TEST(CliFit, TheLongProfilesMeetTheirTargets) {
  const std::string dir = samples + "/profiles-long";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  std::size_t flows = 0;
  double gravity_lowest_I = 1;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string path = e.path().string();
    if (path.size() < 12 || path.substr(path.size() - 12) != ".profile.tsv") continue;
    ++flows;
    const Tsv t = parse_tsv(slurp(e.path()));
    const std::string flow = t.meta.at("flow"), family = t.meta.at("family");
    const auto flags = t.column("flags"), I = t.column("inertial_number"), z = t.column("z_over_d");
    ASSERT_EQ(flags.size(), I.size()) << path;
    std::size_t unflagged = 0;
    double lowest_I = 1, z_lo = 1e9, z_hi = -1e9;
    for (std::size_t k = 0; k < flags.size(); ++k) {
      if (flags[k] != 0) continue;
      ++unflagged;
      lowest_I = std::min(lowest_I, I[k]);
      z_lo = std::min(z_lo, z[k]);
      z_hi = std::max(z_hi, z[k]);
    }
    EXPECT_GT(unflagged, 0u) << flow;
    const double span_d = z_hi - z_lo + std::stod(t.meta.at("layer_width_m")) / std::stod(t.meta.at("d_m"));
    if (family == "chute") {
      EXPECT_GE(unflagged, 26u) << flow;
      EXPECT_LE(lowest_I, 1.5e-3) << flow;
    } else if (family == "gravity") {
      EXPECT_GE(span_d, 6 - 1e-9) << flow;
      gravity_lowest_I = std::min(gravity_lowest_I, lowest_I);
    }
  }
  EXPECT_EQ(flows, 20u);
  EXPECT_LE(gravity_lowest_I, 2e-3);

  const auto collapse = (tmp() / "long-collapse.tsv").string(), params = (tmp() / "long-parameters.tsv").string();
  const auto r = sh(fit + " -q " + dir + "/*.profile.tsv --collapse-data " + collapse + " -o " + params);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto value = parameters(slurp(params)), error = parameters(slurp(params), true);
  const auto points = columns(slurp(collapse));
  const auto &phi = points.at("packing_fraction_smoothed"), &gn = points.at("normalized_fluidity");
  std::size_t dense_slow = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) dense_slow += phi[i] >= 0.625 && gn[i] <= 0.3;
  EXPECT_GE(dense_slow, 5u);
  EXPECT_EQ(value.at("F_branch"), -1);
  EXPECT_GT(value.at("F_zero_phi"), 0.63);
  EXPECT_LT(value.at("F_zero_phi"), 0.66);
  EXPECT_LT(error.at("F_zero_phi"), 0.002);
  EXPECT_NEAR(value.at("b"), 1.041, 0.1);        // the paper's b (its fit of the planar flows)
  EXPECT_NEAR(value.at("mu_s"), 0.3704, 0.005);  // the paper's mu_s, from the same fit

  // what the data show, no more (issue 30): the densest unflagged chute layers have not fallen, so F's
  // zero is beyond the data, a bound (the densest Phi, 0.641, with F there 0.29 +- 0.02 measured); the
  // two branch criteria disagree (scatter: minus; RMS of ln: plus, 0.133 against 0.155); at equal Phi the
  // gravity layers lie above the chutes' F (+0.029 +- 0.015 overall, +0.05 to +0.11 at 0.57-0.59) and
  // ln(g d/dv) rises with ln I at fixed Phi (+0.12 over all points, +0.28 in the gravity flows)
  EXPECT_EQ(value.at("F_zero_beyond_data"), 1);
  EXPECT_LT(value.at("F_densest_phi"), value.at("F_zero_phi"));
  EXPECT_GT(value.at("F_at_densest_phi"), 3 * error.at("F_at_densest_phi"));
  EXPECT_EQ(value.at("F_branch_by_ln_rms"), 1);
  EXPECT_LT(value.at("F_ln_rms_plus"), value.at("F_ln_rms_minus"));
  EXPECT_NE(header(slurp(params)).at("F_branch_criteria").find("(disagree)"), std::string::npos);
  EXPECT_GT(value.at("F_offset_gravity_vs_chute"), 0);
  EXPECT_LT(value.at("F_offset_chute_vs_gravity"), 0);
  EXPECT_GT(value.at("F_lnI_slope_gravity"), 3 * error.at("F_lnI_slope_gravity"));
  EXPECT_GT(value.at("F_lnI_slope"), 3 * error.at("F_lnI_slope"));

  // with the creeping zones resolved, the gravity flows and the chutes test the nonlocal model (the PDE
  // beats the local and straight-line baselines by 2x) and fix A (measured: 0.390 +- 0.015 and 0.427 +-
  // 0.017, the paper's 0.44); overall RMS |ln| 0.118 against the PDE and 0.155 against F(Phi) dv/d
  const auto summary = (tmp() / "long-summary.tsv").string();
  const auto c = sh(cmp + " -q --params " + params + " " + dir + "/*.profile.tsv -o " + summary);
  ASSERT_EQ(c.code, 0) << c.err;
  const auto h = header(slurp(summary));
  EXPECT_EQ(h.at("family_chute_tests_nonlocal"), "yes");
  EXPECT_EQ(h.at("family_gravity_tests_nonlocal"), "yes");
  // the paper's A = 0.44, within 0.05 (about twice our statistical and systematic errors, 0.017 and 0.019)
  EXPECT_NEAR(std::stod(h.at("family_chute_best_A")), 0.44, 0.05);
  EXPECT_LT(std::stod(h.at("family_chute_best_A_se")), 0.03);
  // the steady PDE reproduces g better than the microscopic formula it is built on does (the paper's
  // Fig. 4: the PDE's profiles lie on the DEM's)
  EXPECT_LT(std::stod(h.at("overall_rms_ln_op_pde")), std::stod(h.at("overall_rms_ln_op_micro")));
  // pinned for regression, not targets: this run's values (gravity A 0.390, 0.05 below the paper's: the
  // open question of issue 30), RMS |ln| 0.118 against the PDE and 0.155 against F(Phi) dv/d
  EXPECT_NEAR(std::stod(h.at("family_gravity_best_A")), 0.390, 0.04);
  EXPECT_LT(std::stod(h.at("overall_rms_ln_op_pde")), 0.14);
  EXPECT_LT(std::stod(h.at("overall_rms_ln_op_micro")), 0.18);
}

// ngf-systematics end to end: ngf-compare's headline of the 20 long profiles as the baseline, and a
// variant made from it by hand with known shifts (b +0.05, A_chute -0.02): the table gives exactly those.
TEST(CliSystematics, TableAndAKnownShift) {
  const std::string sys = NGF_SYSTEMATICS, dir = samples + "/profiles-long";
  const auto params = (tmp() / "sys-parameters.tsv").string(), base = (tmp() / "sys-base.headline.tsv").string();
  ASSERT_EQ(sh(fit + " -q " + dir + "/*.profile.tsv -o " + params).code, 0);
  const auto c = sh(cmp + " -q --params " + params + " " + dir + "/*.profile.tsv -o /dev/null --headline " + base + " --label long");
  ASSERT_EQ(c.code, 0) << c.err;
  const auto h = parameters(slurp(base));
  for (const char* q : {"mu_s", "b", "F_zero_phi", "F_zero_beyond_data", "F_mean_gn_dense", "F_offset_gravity_vs_chute_window",
                        "A_chute", "A_gravity", "pde_rms_chute", "pde_rms_all"})
    EXPECT_TRUE(h.count(q)) << q;
  const auto variant = (tmp() / "sys-variant.headline.tsv").string();
  sh("awk -F'\\t' 'BEGIN {OFS = \"\\t\"; CONVFMT = \"%.17g\"} $1 == \"b\" {$2 += 0.05} $1 == \"A_chute\" {$2 -= 0.02} "
     "/^# headline_label/ {$0 = \"# headline_label = shifted\"} {print}' " + base + " > " + variant);
  const auto out = (tmp() / "sys.tsv").string();
  const auto r = sh(sys + " " + base + " " + variant + " -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("| b | "), std::string::npos) << r.err;
  const Tsv t = parse_tsv(slurp(out));
  const auto spread = t.column("spread_rms"), shift = t.column("max_shift");
  for (std::size_t i = 0; i < spread.size(); ++i) {
    const std::string q = t.meta.at("quantity_" + std::to_string(i));
    const double expect = q == "b" ? 0.05 : q == "A_chute" ? -0.02 : 0.0;
    EXPECT_NEAR(shift[i], expect, 1e-9) << q;
    EXPECT_NEAR(spread[i], std::abs(expect), 1e-9) << q;
  }
  run_table(
      {
          {"help", sys + " --help", 0, "Compare the headline numbers"},
          {"no input", sys, 2, "ngf-systematics: headlines is required"},
          {"only a baseline", sys + " " + base, 2, "a baseline and at least one variant are needed"},
          {"not a headline", sys + " " + params + " " + base, 1, "not a headline file"},
          {"one label twice", sys + " " + base + " " + base, 2, "label 'long' is used twice"},
          {"series needs numbers", sys + " --series " + base, 2, "label 'long' is not a number"},
          {"output onto an input", sys + " " + base + " " + variant + " -o " + variant, 2, "refusing to write over an input"},
      },
      "ngf-systematics");
}

// Downstream inputs that contradict themselves or each other are refused with one line naming the file
// and the contradiction (issue 34): a --pde solution of another flow, two solutions of one flow, one made
// with another mu(I) or A; a parameter file whose derived rows disagree with the fitted ones.
TEST(CliCompare, ContradictoryInputsAreRefused) {
  const std::string dir = samples + "/profiles-long", c60 = dir + "/chute-fv-60.profile.tsv", pv1 = dir + "/planar-V1.profile.tsv";
  const auto params = (tmp() / "contra-params.tsv").string();
  ASSERT_EQ(sh(fit + " -q " + dir + "/*.profile.tsv -o " + params).code, 0);
  const auto pde_pv1 = (tmp() / "contra-pv1.pde.tsv").string(), pde_c60 = (tmp() / "contra-c60.pde.tsv").string(),
             pde_c60_A = (tmp() / "contra-c60-A.pde.tsv").string(), pde_c60_paper = (tmp() / "contra-c60-paper.pde.tsv").string();
  ASSERT_EQ(sh(pde + " -q --params " + params + " " + pv1 + " -o " + pde_pv1).code, 0);
  ASSERT_EQ(sh(pde + " -q --params " + params + " " + c60 + " -o " + pde_c60).code, 0);
  ASSERT_EQ(sh(pde + " -q --params " + params + " --A 0.6 " + c60 + " -o " + pde_c60_A).code, 0);
  ASSERT_EQ(sh(pde + " -q " + c60 + " -o " + pde_c60_paper).code, 0);  // the paper's mu(I)
  // mu_2 edited below mu_s; b edited
  const auto mu2 = (tmp() / "contra-mu2.tsv").string(), bed = (tmp() / "contra-b.tsv").string();
  sh("awk -F'\\t' 'BEGIN {OFS = \"\\t\"} $1 == \"mu_2\" {$2 = 0.2} {print}' " + params + " > " + mu2);
  sh("awk -F'\\t' 'BEGIN {OFS = \"\\t\"} $1 == \"b\" {$2 = 1.5} {print}' " + params + " > " + bed);
  const std::string base = cmp + " -q --no-a-profile --params " + params + " " + c60 + " -o /dev/null";
  run_table(
      {
          {"pde of another flow", base + " --pde " + pde_pv1, 1, "a PDE solution of flow 'planar-V1', which none of the profiles is"},
          {"two pde of one flow", base + " --pde " + pde_c60 + " --pde " + pde_c60_A, 1, "a second PDE solution of flow 'chute-fv-60'"},
          {"pde at another A", base + " --pde " + pde_c60_A, 1, "solved with A = 0.6, not the 0.44 given here"},
          {"pde with another mu(I)", base + " --pde " + pde_c60_paper, 1, "solved with mu_s = 0.3704, not the"},
          {"pde that fits", base + " --pde " + pde_c60, 0, ""},
          {"b row edited (compare)", cmp + " -q --no-a-profile --params " + bed + " " + c60 + " -o /dev/null", 1,
           "contra-b.tsv: b = 1.5 but delta_mu / I0 = 0.95879"},
      },
      "ngf-compare");
  run_table({{"mu_2 row edited", pde + " --params " + mu2 + " " + c60 + " -o /dev/null", 1,
              "contra-mu2.tsv: mu_2 = 0.2 but mu_s + delta_mu = 0.9863"}},
            "ngf-pde-solve");
}

// A mu(I) whose form the data do not determine (issue 29): the 10 long planar profiles with mu set to
// 0.38 + 0.5 I in every unflagged layer (a linear law: delta_mu and I0 grow together without bound).
// Before, ngf-fit "converged" to mu_2 = 22.8 +- 116 and I0 = 44 +- 231 and handed that mu_2 to the PDE;
// now it fits the linear limit, says which combination the data determine, reports delta_mu, I0 and
// mu_2 as undetermined, and the later tools run on it (the PDE in the limit mu_2 -> infinity);
// --strict refuses.
TEST(CliFit, ALinearMuOfIIsFittedAsTheFormsLimit) {
  const std::string dir = (tmp() / "linear-mu").string();
  sh("mkdir -p " + dir);
  for (const auto& e : fs::directory_iterator(samples + "/profiles-long")) {
    const std::string n = e.path().filename().string();
    if (n.rfind("planar-", 0) == 0)
      sh(edit_column("friction_coefficient", "0.38 + 0.5 * $c[\"inertial_number\"]") + " " + e.path().string() + " > " + dir + "/" + n);
  }
  const auto params = dir + "/parameters.tsv";
  const auto r = sh(fit + " --no-f " + dir + "/planar-*.tsv -o " + params);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("The form is degenerate on these data"), std::string::npos) << r.err;
  const auto p = parameters(slurp(params)), se = parameters(slurp(params), true);
  EXPECT_NEAR(p.at("b"), 0.5, 3 * se.at("b"));
  EXPECT_NEAR(p.at("mu_s"), 0.38, 3 * se.at("mu_s"));
  EXPECT_LT(se.at("b"), 0.02);
  EXPECT_EQ(p.count("mu_2") + p.count("delta_mu") + p.count("I0"), 0u) << "undetermined: not reported as numbers";
  EXPECT_EQ(header(slurp(params)).at("mu_form").rfind("linear: mu = mu_s + b I", 0), 0u);
  const auto strict = sh(fit + " --strict --no-f " + dir + "/planar-*.tsv -o /dev/null");
  EXPECT_EQ(strict.code, 1);
  EXPECT_NE(strict.err.find("the data do not determine the form"), std::string::npos) << strict.err;
  // the later tools on what is determined
  const auto pdeout = dir + "/v1.pde.tsv";
  const auto s = sh(pde + " -q --params " + params + " " + dir + "/planar-V1.profile.tsv -o " + pdeout);
  ASSERT_EQ(s.code, 0) << s.err;
  EXPECT_EQ(header(slurp(pdeout)).at("mu_2"), "inf");
  const auto both = dir + "/both.tsv";
  ASSERT_EQ(sh(fit + " -q " + dir + "/planar-*.tsv " + samples + "/profiles-long/chute-*.tsv " + samples + "/profiles-long/gravity-*.tsv -o " + both).code, 0);
  const auto c = sh(cmp + " -q --no-a-profile --params " + both + " --pde " + pdeout + " " + dir + "/planar-V1.profile.tsv " +
                    samples + "/profiles-long/chute-fv-60.profile.tsv -o /dev/null");
  EXPECT_EQ(c.code, 0) << c.err;
}

// F points on one side of the corner only (issue 29): the 5 long chutes with their layers below
// Phi_s = 0.6 flagged and g d/dv set to the line 2 - 2 (Phi - 0.57)/0.075 (3 % ripple), the -sqrt
// branch's part above Phi* = 0.57. The data determine the slope (-26.67) and the zero (0.645), not F0 and
// Phi*: ngf-fit says so (F_undetermined, F_slope_over_data) and --strict refuses. The long data are not
// one-sided (no F_undetermined).
TEST(CliFit, FPointsOnOneSideOfTheCornerAreSaidToBe) {
  const std::string dir = (tmp() / "one-sided").string();
  sh("mkdir -p " + dir);
  for (const auto& e : fs::directory_iterator(samples + "/profiles-long")) {
    const std::string n = e.path().filename().string();
    if (n.rfind("chute-", 0) == 0)
      sh(edit_rows("p = $c[\"packing_fraction_smoothed\"]; if ($c[\"flags\"] == 0) {if (p < 0.6) $c[\"flags\"] = 2; else "
                   "$c[\"normalized_fluidity\"] = (2 - 2 * (p - 0.57) / 0.075) * (1 + 0.03 * sin(1e4 * p))}") +
         " " + e.path().string() + " > " + dir + "/" + n);
  }
  const auto params = dir + "/parameters.tsv";
  const auto r = sh(fit + " --no-mu " + dir + "/chute-*.tsv -o " + params);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("F0 and Φ\\* are undetermined"), std::string::npos) << r.err;
  const auto h = header(slurp(params));
  ASSERT_TRUE(h.count("F_undetermined"));
  const auto p = parameters(slurp(params)), se = parameters(slurp(params), true);
  EXPECT_NEAR(p.at("F_slope_over_data"), -2 / 0.075, 3 * se.at("F_slope_over_data"));
  EXPECT_NEAR(p.at("F_zero_phi"), 0.645, 0.005);
  const auto strict = sh(fit + " --strict --no-mu " + dir + "/chute-*.tsv -o /dev/null");
  EXPECT_EQ(strict.code, 1);
  EXPECT_NE(strict.err.find("not F0 and Phi*"), std::string::npos) << strict.err;
  const auto all = (tmp() / "one-sided-long.tsv").string();
  ASSERT_EQ(sh(fit + " -q " + samples + "/profiles-long/*.profile.tsv -o " + all).code, 0);
  EXPECT_FALSE(header(slurp(all)).count("F_undetermined"));
}

// ngf-hstop end to end on the fit of the 20 long profiles: h_stop/d = k H/d = (pi/2 or pi) A / sqrt(c),
// c = delta_mu (tan theta - mu_s)/(mu_2 - tan theta), from the parameter file's own values; the zero-
// fluidity surface twice the zero-flux one; errors grow with A_se; angles outside (atan mu_s, atan mu_2)
// and bad lists refused.
// The comparison with measured brackets: brackets built around NGF's own h_stop (g' = 0) at four angles
// must give theta_stop(H_mid) = theta exactly (RMS 0) and the local residuals atan(mu_s) - theta; A from
// a headline file; the report, the figure and the refusals.
TEST(CliHstop, ComparisonWithMeasuredBrackets) {
  const std::string hstop = NGF_HSTOP, dir = samples + "/profiles-long";
  const auto params = (tmp() / "hstop-cmp-parameters.tsv").string();
  ASSERT_EQ(sh(fit + " -q " + dir + "/*.profile.tsv -o " + params).code, 0);
  const auto p = parameters(slurp(params));
  const double mu_s = p.at("mu_s"), dmu = p.at("delta_mu"), A = 0.43, A_se = 0.02;
  const auto headline = (tmp() / "hstop-headline.tsv").string();
  std::ofstream(headline) << "# ngf-compare test\n# headline_format = ngf-headline 1\n#parameter\tvalue\tstandard_error\tunit\n"
                          << "A_all\t" << A << "\t" << A_se << "\t1\nA_chute\t0.5\t0.01\t1\n";
  std::vector<std::string> files;
  const double thetas[] = {21, 22, 23, 25};
  for (double th : thetas) {
    const double m = std::tan(th * M_PI / 180), c = dmu * (m - mu_s) / (mu_s + dmu - m);
    const double h = M_PI / 2 * A / std::sqrt(c);
    const auto f = (tmp() / ("hstop-" + std::to_string(static_cast<int>(th)) + ".tsv")).string();
    std::ofstream out(f);
    out.precision(17);
    out << "# stopped: test criterion; kappa 5e4; cell 10 d x 10 d\n#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n"
                     << th << "\t500\t" << h - 0.4 << "\tstopped\t300\t10\n"
                     << th << "\t900\t" << h + 0.4 << "\tundecided\t300\t20\n"
                     << th << "\t900\t" << h + 0.4 << "\tflowing\t600\t30\n"
                     << th << "\t700\t0\tkilled\t0\t5\n"  // cut off by a session's end: CPU only
                     << "#h_stop\t" << th << "\t" << h - 0.4 << "\t" << h + 0.4 << "\t" << h << "\t0.4\n";
    files.push_back(f);
  }
  const auto figs = (tmp() / "hstop-figures").string(), report = (tmp() / "hstop-report.md").string();
  fs::remove_all(figs);
  auto r = sh(hstop + " --params " + params + " --headline " + headline + " --measured " + files[3] + " " + files[0] + " " +
              files[1] + " " + files[2] + " --report " + report + " --figures " + figs);
  ASSERT_EQ(r.code, 0) << r.err;
  const Tsv t = parse_tsv(r.out);
  const auto th = t.column("theta_deg"), ts = t.column("theta_stop_zero_flux_deg"), loc = t.column("theta_stop_local_deg"),
             tests = t.column("tests"), hf = t.column("h_stop_zero_flux_d");
  ASSERT_EQ(th.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(th[i], thetas[i]) << "sorted by angle";
    EXPECT_NEAR(ts[i], th[i], 1e-9) << i;
    EXPECT_NEAR(loc[i], std::atan(mu_s) * 180 / M_PI, 1e-9);
    EXPECT_EQ(tests[i], 4) << "the undecided and the killed test counted";
    EXPECT_GT(t.column("theta_stop_zero_fluidity_deg")[i], th[i]) << "g = 0 at the surface: thicker, so steeper at H_mid";
    EXPECT_GT(t.column("theta_stop_zero_flux_bracket_deg")[i], 0);
    EXPECT_GT(t.column("theta_stop_zero_flux_se_deg")[i], 0);
    EXPECT_NEAR(t.column("midpoint_over_h_stop_zero_flux")[i], 1, 1e-9) << "the brackets are centred on NGF's h_stop";
    EXPECT_NEAR(t.column("A_at_midpoint")[i], A, 1e-9);
  }
  EXPECT_NEAR(std::stod(t.meta.at("rms_theta_residual_zero_flux_deg")), 0, 1e-4);
  double s = 0;
  for (double x : thetas) s += std::pow(std::atan(mu_s) * 180 / M_PI - x, 2);
  EXPECT_NEAR(std::stod(t.meta.at("rms_theta_residual_local_deg")), std::sqrt(s / 4), 1e-4);
  EXPECT_EQ(t.meta.at("verdict").rfind("NGF beats", 0), 0u) << t.meta.at("verdict");
  EXPECT_NE(t.meta.at("A_from").find("A_all of"), std::string::npos);
  EXPECT_GT(fs::file_size(figs + "/hstop.png"), 1000u);
  EXPECT_NE(slurp(report).find("**Verdict**"), std::string::npos);
  EXPECT_NE(slurp(report).find("scale every NGF h_stop above by 1.163 (A_chute = 0.500)"), std::string::npos) << slurp(report);
  // A's systematic spread (an ngf-systematics table): the residuals at A - spread and A + spread are those
  // of the same comparison run at those A (the verdict is the same at both ends here: NGF at A is exact)
  const double spread = 0.03;
  const auto syst = (tmp() / "hstop-systematics.tsv").string();
  std::ofstream(syst) << "# ngf-systematics test\n# systematics_format = ngf-systematics 1\n# baseline = base\n"
                         "# variant_0 = v0\n# variant_1 = v1\n# quantity_0 = A_chute\n# quantity_1 = A_all\n"
                         "#quantity[1]\tvalue\tstandard_error\tspread_rms\tmax_shift\tmax_shift_variant[1]\tvariants_present[1]\tvariant_0\tvariant_1\n"
                         "0\t0.5\t0.01\t0.2\t0.2\t0\t2\t0.7\t0.3\n"
                      << "1\t" << A << "\t" << A_se << "\t" << spread << "\t" << spread << "\t1\t2\t" << A - spread << "\t" << A + spread << "\n";
  const auto sr = (tmp() / "hstop-syst-report.md").string();
  const auto ws = sh(hstop + " --params " + params + " --headline " + headline + " --systematics " + syst + " --measured " +
                     files[0] + " " + files[1] + " " + files[2] + " " + files[3] + " --report " + sr);
  ASSERT_EQ(ws.code, 0) << ws.err;
  const Tsv tw = parse_tsv(ws.out);
  for (int j = 0; j < 2; ++j) {
    const auto at = parse_tsv(sh(hstop + " --params " + params + " -A " + std::to_string(A + (j ? spread : -spread)) +
                                 " --measured " + files[0] + " " + files[1] + " " + files[2] + " " + files[3]).out);
    EXPECT_NEAR(std::stod(tw.meta.at(j ? "rms_theta_residual_zero_flux_at_A_plus_spread_deg" : "rms_theta_residual_zero_flux_at_A_minus_spread_deg")),
                std::stod(at.meta.at("rms_theta_residual_zero_flux_deg")), 1e-4) << j;
    EXPECT_GT(std::stod(at.meta.at("rms_theta_residual_zero_flux_deg")), 0.01) << "off the A the brackets were built with";
  }
  EXPECT_EQ(tw.meta.at("verdict_over_A_spread"), "the same");
  EXPECT_NE(tw.meta.at("A_systematic_spread").find("0.0300 (spread_rms of A_all over 2 variants"), std::string::npos) << tw.meta.at("A_systematic_spread");
  EXPECT_NE(slurp(sr).find("every NGF h_stop above carries a systematic +- 7.0 %"), std::string::npos) << slurp(sr);
  // brackets under other protocols (--variant): at 23 degrees one centred on the baseline's (no shift,
  // the RMS still 0) under a stricter criterion, and at 22 and 25 degrees thicker ones in a larger cell
  // (brackets that do not overlap the baseline's: resolved), whose RMS is that of their own residuals
  // over the four angles, the two others 0
  auto bracket = [&](double th, double lo, double hi, const std::string& protocol, const std::string& name) {
    const auto f = (tmp() / name).string();
    std::ofstream out(f);
    out.precision(17);
    out << "# stopped: " << protocol << "\n#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n" << th << "\t600\t" << lo
        << "\tstopped\t300\t10\n" << th << "\t800\t" << hi << "\tflowing\t300\t10\n#h_stop\t" << th << "\t" << lo << "\t" << hi << "\n";
    return f;
  };
  const std::string cell = "test criterion; kappa 5e4; cell 20 d x 20 d";
  const double h22 = hf[1], h25 = hf[3];
  const auto v23 = bracket(23, hf[2] - 0.2, hf[2] + 0.2, "a stricter criterion; kappa 5e4; cell 10 d x 10 d", "hstop-v23.tsv");
  const auto v22 = bracket(22, h22 + 0.5, h22 + 0.9, cell, "hstop-v22.tsv"), v25 = bracket(25, h25 - 1.5, h25 - 0.5, cell, "hstop-v25.tsv");
  const auto vr = (tmp() / "hstop-variant-report.md").string();
  const auto wv = sh(hstop + " --params " + params + " --headline " + headline + " --measured " + files[0] + " " + files[1] + " " +
                     files[2] + " " + files[3] + " --variant " + v25 + " " + v23 + " " + v22 + " --report " + vr);
  ASSERT_EQ(wv.code, 0) << wv.err;
  const Tsv tv = parse_tsv(wv.out);
  EXPECT_EQ(tv.meta.at("protocol_0"), "cell 20 d x 20 d") << "what the variant changes, not its whole protocol";
  EXPECT_EQ(tv.meta.at("protocol_1"), "a stricter criterion");
  EXPECT_NEAR(std::stod(tv.meta.at("protocol_1_rms_theta_residual_zero_flux_deg")), 0, 1e-4) << "centred as the baseline";
  EXPECT_NE(tv.meta.at("protocol_1_at_23_deg").find("midpoint_shift_d 0.000 shift_range_d -0.600 0.600 not_resolved"), std::string::npos)
      << tv.meta.at("protocol_1_at_23_deg");
  EXPECT_NE(tv.meta.at("protocol_0_at_22_deg").find("midpoint_shift_d 0.700 shift_range_d 0.100 1.300 resolved"), std::string::npos)
      << tv.meta.at("protocol_0_at_22_deg");
  EXPECT_NE(tv.meta.at("protocol_0_at_25_deg").find("midpoint_shift_d -1.000 shift_range_d -1.900 -0.100 resolved"), std::string::npos)
      << tv.meta.at("protocol_0_at_25_deg");
  {
    const auto own = parse_tsv(sh(hstop + " --params " + params + " -A " + std::to_string(A) + " --measured " + v22 + " " + v25).out);
    const auto r = own.column("theta_stop_zero_flux_deg");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_NEAR(std::stod(tv.meta.at("protocol_0_rms_theta_residual_zero_flux_deg")),
                std::sqrt((std::pow(r[0] - 22, 2) + std::pow(r[1] - 25, 2)) / 4), 1e-4);
  }
  EXPECT_EQ(tv.meta.at("verdict_over_protocols"), "changes") << "NGF beats the local rheology at the baseline, not with the cell's";
  EXPECT_NE(slurp(vr).find("| cell 20 d x 20 d | 22 |"), std::string::npos) << slurp(vr);
  EXPECT_NE(slurp(vr).find("The verdict changes under a protocol measured"), std::string::npos) << slurp(vr);
  // repeats (only the seed differs) at 22 degrees, midpoints moved by +1 and -1 d: the packings' standard
  // deviation over the 3 draws (0, +1, -1) is 1 d, so the larger cell's 0.7 d is not resolved though the
  // brackets do not overlap; with one repeat the scatter is not known and the shift stands
  const std::string seed = "test criterion; kappa 5e4; cell 10 d x 10 d; seed ";
  const auto r22a = bracket(22, h22 + 0.8, h22 + 1.2, seed + "9", "hstop-r22a.tsv"), r22b = bracket(22, h22 - 1.2, h22 - 0.8, seed + "10", "hstop-r22b.tsv");
  const auto wr = sh(hstop + " --params " + params + " --headline " + headline + " --measured " + files[1] + " --variant " + v22 + " " + r22a + " " + r22b);
  ASSERT_EQ(wr.code, 0) << wr.err;
  const Tsv trp = parse_tsv(wr.out);
  EXPECT_EQ(trp.meta.at("protocol_1"), "seed 9");
  EXPECT_NE(trp.meta.at("protocol_1_at_22_deg").find("midpoint_shift_d 1.000 shift_range_d 0.400 1.600 repeat"), std::string::npos)
      << trp.meta.at("protocol_1_at_22_deg");
  EXPECT_NE(trp.meta.at("protocol_0_at_22_deg").find("shift_range_d 0.100 1.300 not_resolved packing_sd_d 1.000 over 3 draws"), std::string::npos)
      << trp.meta.at("protocol_0_at_22_deg");
  const Tsv one = parse_tsv(sh(hstop + " --params " + params + " --headline " + headline + " --measured " + files[1] + " --variant " + v22 + " " + r22a).out);
  EXPECT_NE(one.meta.at("protocol_0_at_22_deg").find("shift_range_d 0.100 1.300 resolved"), std::string::npos) << one.meta.at("protocol_0_at_22_deg");
  EXPECT_EQ(one.meta.at("protocol_0_at_22_deg").find("packing_sd_d"), std::string::npos) << "one repeat: no standard deviation";
  // another family's A: another prediction
  const Tsv chute = parse_tsv(sh(hstop + " --params " + params + " --headline " + headline + " --A-family chute --measured " + files[0]).out);
  EXPECT_NEAR(chute.column("h_stop_zero_flux_d")[0], hf[0] * 0.5 / A, 1e-9 * hf[0]);
  // the brackets were built around A's h_stop: at another A the midpoint ratio is A / 0.5, and the A that
  // would put h_stop at the midpoint is A again
  EXPECT_NEAR(chute.column("midpoint_over_h_stop_zero_flux")[0], A / 0.5, 1e-9);
  EXPECT_NEAR(chute.column("A_at_midpoint")[0], A, 1e-9);
  EXPECT_EQ(chute.meta.at("verdict").rfind("none yet: 1 angle measured", 0), 0u) << chute.meta.at("verdict");
  // refusals
  const auto walls = dir + "/planar-V1.profile.tsv";
  const auto open = (tmp() / "hstop-open.tsv").string(), bad = (tmp() / "hstop-bad.tsv").string();
  std::ofstream(open) << "#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n22\t500\t2\tstopped\t300\t10\n";
  const auto noproto = (tmp() / "hstop-noproto.tsv").string();
  std::ofstream(noproto) << "#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n22\t500\t2\tstopped\t300\t10\n22\t900\t4\tflowing\t300\t10\n#h_stop\t22\t2\t4\n";
  std::ofstream(bad) << "#theta_deg\tn_grains\tH_d\tresult\ttau_run\tcpu_s\n22\t500\t9\tstopped\t300\t10\n#h_stop\t22\t7\t8\t7.5\t0.5\n";
  struct Case { std::string args, expect; int code; };
  for (const Case& c : std::vector<Case>{
           {"--headline " + headline + " --measured " + open, "no #h_stop line: the bisection has not closed (1 tests", 1},
           {"--headline " + headline + " --measured " + bad, ":2: a layer of 9 d stopped, above the bracket's 7 d", 1},
           {"--headline " + headline + " --measured " + files[0] + " " + files[0], "a second bracket at 21 degrees", 1},
           {"--headline " + headline + " -A 0.4 --measured " + files[0], "excludes", 2},
           {"--headline " + headline + " --A-family planar --measured " + files[0], "no A_planar", 1},
           {"-A 0.4 --systematics " + syst + " --measured " + files[0], "--systematics requires --headline", 2},
           {"--headline " + headline + " --systematics " + walls + " --measured " + files[0], "not a systematics table", 1},
           {"--headline " + headline + " --A-family gravity --systematics " + syst + " --measured " + files[0], "no A_gravity", 1},
           {"--headline " + headline + " --theta 22 --measured " + files[0], "excludes", 2},
           {"-A 0.4 --theta 22 --report x.md", "--report requires --measured", 2},
           {"--measured " + files[0], "give -A or --headline", 2},
           {"-A 0.4", "give --theta or --measured", 2},
           {"--headline " + headline + " --measured " + files[0] + " --steady " + walls, "not a free-surface flow (no free_surface_m; top_bc pressure)", 1},
           {"-A 0.4 --theta 22 --steady " + walls, "--steady requires --measured", 2},
           {"-A 0.4 --theta 22 --variant " + v22, "--variant requires --measured", 2},
           {"--headline " + headline + " --measured " + files[0] + " --variant " + open, "no #h_stop line", 1},
           {"--headline " + headline + " --measured " + files[0] + " --variant " + files[1], "where no baseline bracket was given", 1},
           {"--headline " + headline + " --measured " + files[1] + " --variant " + files[1], "the protocol of the baseline bracket at 22 degrees", 1},
           {"--headline " + headline + " --measured " + files[1] + " --variant " + v22 + " " + v22, "a second bracket of one protocol at 22 degrees", 1},
           {"--headline " + headline + " --measured " + files[1] + " --variant " + noproto, "no protocol line", 1}}) {
    const auto q = sh(hstop + " --params " + params + " " + c.args);
    EXPECT_EQ(q.code, c.code) << c.args << ": " << q.err;
    EXPECT_NE(q.err.find(c.expect), std::string::npos) << c.args << ": " << q.err;
    EXPECT_EQ(std::count(q.err.begin(), q.err.end(), '\n'), 1) << q.err;
  }
}

TEST(CliHstop, PredictionFromTheFitAndRefusals) {
  const std::string hstop = NGF_HSTOP, dir = samples + "/profiles-long";
  const auto params = (tmp() / "hstop-parameters.tsv").string();
  ASSERT_EQ(sh(fit + " -q " + dir + "/*.profile.tsv -o " + params).code, 0);
  const auto p = parameters(slurp(params));
  const double mu_s = p.at("mu_s"), dmu = p.at("delta_mu");
  auto r = sh(hstop + " --params " + params + " --theta 21,22 -A 0.427,0.39 --A-se 0.017");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("# ngf-hstop ", 0), 0u);
  const Tsv t = parse_tsv(r.out);
  const auto th = t.column("theta_deg"), A = t.column("A"), hf = t.column("h_stop_zero_flux_d"),
             hz = t.column("h_stop_zero_fluidity_d"), se = t.column("h_stop_zero_flux_se_d");
  ASSERT_EQ(th.size(), 4u);
  for (std::size_t i = 0; i < th.size(); ++i) {
    const double m = std::tan(th[i] * M_PI / 180), c = dmu * (m - mu_s) / (mu_s + dmu - m);
    EXPECT_NEAR(hf[i], M_PI / 2 * A[i] / std::sqrt(c), 1e-9 * hf[i]) << i;
    EXPECT_NEAR(hz[i], 2 * hf[i], 1e-9 * hz[i]) << i;
    EXPECT_GT(se[i], 0.017 / A[i] * hf[i]) << i;  // A's share alone, and mu(I)'s on top
  }
  EXPECT_NEAR(std::stod(t.meta.at("theta_stop_local_deg")), std::atan(mu_s) * 180 / M_PI, 1e-3);
  const auto without = parse_tsv(sh(hstop + " --params " + params + " --theta 21 -A 0.427").out);
  EXPECT_LT(without.column("h_stop_zero_flux_se_d")[0], se[0]);
  struct Case { std::string args, expect; int code; };
  for (const Case& c : std::vector<Case>{
           {"--theta 20 -A 0.4", "h_stop exists only between atan(mu_s)", 1},
           {"--theta 50 -A 0.4", "h_stop exists only between atan(mu_s)", 1},
           {"--theta 21,x -A 0.4", "--theta: expected a comma-separated list of numbers", 2},
           {"--theta 21 -A 0.4 --A-se -1", "--A-se", 2},
           {"--theta 21 -A 0", "the amplitude A must be positive", 2}}) {
    const auto q = sh(hstop + " --params " + params + " " + c.args);
    EXPECT_EQ(q.code, c.code) << c.args << ": " << q.err;
    EXPECT_NE(q.err.find(c.expect), std::string::npos) << c.args << ": " << q.err;
    EXPECT_EQ(std::count(q.err.begin(), q.err.end(), '\n'), 1) << q.err;
  }
}

// ngf-annulus as a table: the bundled 0.3 V0 annulus against the long flows' fit (one row, its LAMMPS torques
// per part read), and what it refuses in one line: no A, A twice, a planar profile, torque files for some profiles
// and not all
TEST(CliAnnulus, Table) {
  const std::string annulus = NGF_ANNULUS, dir = samples + "/profiles-long";
  const auto params = (tmp() / "annulus-parameters.tsv").string();
  ASSERT_EQ(sh(fit + " -q " + dir + "/*.profile.tsv -o " + params).code, 0);
  const std::string shells = samples + "/annulus/annulus-V0.3.profile.tsv", planar = dir + "/planar-V1.profile.tsv";
  const std::string torques = " --wall-torques '" + samples + "/annulus/annulus-V0.3/parts/torque.part-*.txt'";
  const auto out = (tmp() / "annulus.tsv").string();
  struct Case {
    std::string name, args;
    int code;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {"a run", "--params " + params + " -A 0.425 " + shells + torques + " -o -", 0, "annulus-V0.3"},
      {"no A", "--params " + params + " " + shells + " -o " + out, 2, "give -A or --headline"},
      {"A twice", "--params " + params + " -A 0.4 --headline " + params + " " + shells + " -o " + out, 2, "excludes"},
      {"a planar profile", "--params " + params + " -A 0.4 " + planar + " -o " + out, 1, "not a profile of cylindrical shells"},
      {"torques of one of two", "--params " + params + " -A 0.4 " + shells + " " + shells + torques + " -o " + out, 2,
       "give the torque files of every profile's run, or of none (1 for 2 profiles)"},
  };
  for (const auto& c : cases) {
    const RunResult r = sh(annulus + " " + c.args);
    EXPECT_EQ(r.code, c.code) << c.name << "\nstderr: " << r.err;
    EXPECT_NE((c.code == 0 ? r.out : r.err).find(c.expect), std::string::npos) << c.name << ": " << (c.code == 0 ? r.out : r.err).substr(0, 400);
    if (c.code != 0) {
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": " << r.err;
      EXPECT_FALSE(fs::exists(out)) << c.name;
    }
  }
  // the run's LAMMPS torques: five parts, the inner one the stress's within 3 standard errors
  const Tsv t = parse_tsv(sh(annulus + " --params " + params + " -A 0.425 " + shells + torques + " -o -").out);
  ASSERT_EQ(t.column("torque_parts").size(), 1u);
  EXPECT_EQ(t.column("torque_parts")[0], 5);
  EXPECT_LT(std::abs(t.column("torque_inner_lammps")[0] - t.column("torque_per_length")[0]), 3 * t.column("torque_inner_lammps_se")[0]);
}

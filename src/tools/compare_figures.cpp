// ngf-compare's figures: the data files, the gnuplot script and its PNGs of a Comparison.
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

namespace fs = std::filesystem;

void write_file(const fs::path& p, const std::string& s) { io::write_text_output(p.string(), s); }

// gnuplot's conditional column: the value where cond holds, else no point
std::string when(const std::string& cond, const std::string& value) { return "(" + cond + " ? " + value + " : 1/0)"; }
std::string pos(const std::string& c) { return c + " > 0"; }

// the per-flow data files of the figures, by the flow's index
struct FlowFiles {
  std::vector<io::FigureData> g, gpde, v, stress;
};

// g(z) with its residual panels, and the velocity, of a family's flows
std::string family_script(const std::vector<FlowResult>& flows, const FlowFiles& files, int k, std::vector<std::string>& pngs) {
  std::string gp;
  auto index_of = [&](const FlowResult* f) { return static_cast<std::size_t>(f - flows.data()); };
  std::vector<const FlowResult*> members;
  for (const auto& f : flows)
    if (f.family == k && !f.layers.empty()) members.push_back(&f);
  if (members.empty()) return gp;
  const int cols = members.size() > 4 ? 4 : static_cast<int>(members.size());
  const int rows = static_cast<int>((members.size() + cols - 1) / cols);
  const std::string fam_name = io::family_name(k);
  // each flow's g(z) panel with its residual panel under it (ln of g_pde/g_op and g_micro/g_op)
  gp += "set output 'g_" + fam_name + ".png'\nset terminal pngcairo size " + std::to_string(300 * cols + 200) + "," +
        std::to_string(420 * rows + 120) + " font ',9' noenhanced\nset multiplot layout " + std::to_string(2 * rows) + "," +
        std::to_string(cols) + " title 'g(z), " + fam_name +
        " flows (paper Fig. 3): g_op (filled; grey: flagged layers), g_pde (line), g_micro (open); under each, ln(g_pde/g_op) "
        "(line) and ln(g_micro/g_op) (open)'\nset xlabel 'z/d'\n";
  for (int row = 0; row < rows; ++row) {
    for (int col = 0; col < cols; ++col) {  // the g panels of this row
      const std::size_t i = static_cast<std::size_t>(row * cols + col);
      if (i >= members.size()) {
        gp += "set multiplot next\n";
        continue;
      }
      const io::FigureData& G = files.g[index_of(members[i])];
      const io::FigureData& Gn = files.gpde[index_of(members[i])];
      const std::string z = G.col("z_over_d"), ok = G.col("flags") + "==0", flagged = G.col("flags") + "!=0";
      gp += "set logscale y\nset ylabel 'g [1/s]'\nset title '" + members[i]->name + "'\nplot '" + G.file() + "' u " + z + ":" +
            when(ok, G.col("g_op")) + " w p pt 7 ps 0.7 lc 1 t 'op', '' u " + z + ":" +
            when(flagged + " && " + pos(G.col("g_op")), G.col("g_op")) + " w p pt 7 ps 0.5 lc rgb 'gray70' notitle, '" + Gn.file() +
            "' u " + Gn.col("z_over_d") + ":" + Gn.col("g_pde") + " w l lw 2 lc 2 t 'pde', '" + G.file() + "' u " + z + ":" +
            when(ok + " && " + pos(G.col("g_micro")), G.col("g_micro")) + " w p pt 6 ps 0.7 lc 3 t 'micro', '' u " + z + ":" +
            when(flagged + " && " + pos(G.col("g_micro")), G.col("g_micro")) + " w p pt 6 ps 0.5 lc rgb 'gray70' notitle\n";
    }
    for (int col = 0; col < cols; ++col) {  // their residual panels
      const std::size_t i = static_cast<std::size_t>(row * cols + col);
      if (i >= members.size()) {
        gp += "set multiplot next\n";
        continue;
      }
      const io::FigureData& G = files.g[index_of(members[i])];
      const std::string z = G.col("z_over_d"), op = G.col("g_op");
      auto ln_ratio = [&](const std::string& c2) {
        return when(G.col("flags") + "==0 && " + pos(op) + " && " + pos(c2), "log(" + c2 + "/" + op + ")");
      };
      gp += "unset logscale y\nset ylabel 'ln(g / g_op)'\nset title ''\nplot 0 w l lc rgb 'gray50' dt 2 notitle, '" + G.file() +
            "' u " + z + ":" + ln_ratio(G.col("g_pde")) + " w lp pt 7 ps 0.4 lc 2 t 'pde', '' u " + z + ":" +
            ln_ratio(G.col("g_micro")) + " w p pt 6 ps 0.6 lc 3 t 'micro'\n";
    }
  }
  gp += "unset multiplot\nunset logscale y\n";
  gp += "set output 'velocity_" + fam_name + ".png'\nset multiplot layout " + std::to_string(rows) + "," +
        std::to_string(cols) + " title 'velocity: DEM (points) and predicted by the PDE (line), " + fam_name +
        "'\nset xlabel 'z/d'\nset ylabel 'v_x [m/s]'\n";
  for (const auto* f : members) {
    const io::FigureData& V = files.v[index_of(f)];
    gp += "set title '" + f->name + "'\nplot '" + V.file() + "' u " + V.col("z_over_d") + ":" + V.col("v_dem") +
          " w p pt 7 ps 0.6 lc 1 t 'DEM', '' u " + V.col("z_over_d") + ":" + V.col("v_pde") + " w l lw 2 lc 2 t 'PDE'\n";
  }
  gp += "unset multiplot\n";
  pngs.push_back("g_" + fam_name + ".png");
  pngs.push_back("velocity_" + fam_name + ".png");
  return gp;
}

// the residuals, ln(g_pde/g_op) and ln(g_micro/g_op) against z, per family (issue 15)
std::string residuals_script(const std::vector<FlowResult>& flows, const FlowFiles& files, std::vector<std::string>& pngs) {
  std::string gp;
  std::string lists[3];
  const io::FigureData* G = nullptr;  // the column names, the same in every flow's g file
  for (std::size_t i = 0; i < flows.size(); ++i)
    if (flows[i].family < 3 && !flows[i].layers.empty()) {
      lists[flows[i].family] += (lists[flows[i].family].empty() ? "" : " ") + flows[i].name;
      G = &files.g[i];
    }
  gp += "set output 'residuals.png'\nset terminal pngcairo size 1400,700 font ',10' noenhanced\nset multiplot layout 2,3 "
        "title 'residuals of the two predictions against g_op = shear rate/mu (unflagged layers; one line per flow)'\n"
        "set xlabel 'z/d'\nset key off\n";
  for (int row = 0; row < 2; ++row)
    for (int k = 0; k < 3; ++k) {
      gp += std::string("set title '") + io::family_name(k) + "'\nset ylabel '" + (row == 0 ? "ln(g_pde/g_op)" : "ln(g_micro/g_op)") + "'\n";
      if (lists[k].empty()) {
        gp += "set xrange [0:1]\nplot 1/0\nset autoscale x\n";
        continue;
      }
      const std::string op = G->col("g_op"), other = G->col(row == 0 ? "g_pde" : "g_micro");
      gp += "plot 0 w l lc rgb 'gray50' dt 2, for [f in '" + lists[k] + "'] 'g_'.f.'.dat' u " + G->col("z_over_d") + ":" +
            when(G->col("flags") + "==0 && " + pos(op) + " && " + pos(other), "log(" + other + "/" + op + ")") + " w lp pt 7 ps 0.4\n";
    }
  gp += "unset multiplot\nset key default\n";
  pngs.push_back("residuals.png");
  return gp;
}

// the A profile: sum of ln^2(g_op/g_pde(A)) over the interior layers, relative to its minimum
template <class Put>
std::string a_profile_script(const std::array<AProfile, 4>& fam_A, const AProfile& all_A, Put&& put, std::vector<std::string>& pngs) {
  std::string gp;
  io::FigureData a("a_profile.dat", {"A", "S_planar", "S_gravity", "S_chute", "S_all"},
                   "S(A)/S_min per family and over all (0: family absent)");
  for (std::size_t i = 0; i < all_A.A.size(); ++i) {
    std::vector<double> r{all_A.A[i]};
    for (const AProfile* p : {&fam_A[0], &fam_A[1], &fam_A[2], &all_A}) {
      const double mn = p->S.empty() ? 0 : *std::min_element(p->S.begin(), p->S.end());
      r.push_back(p->S.empty() || !(mn > 0) ? 0.0 : p->S[i] / mn);
    }
    a.add(r);
  }
  put(a);
  gp += "set output 'a_profile.png'\nset terminal pngcairo size 800,560 font ',10' noenhanced\n"
        "set title 'the nonlocal amplitude the data prefer: sum ln^2(g_op/g_pde(A)) over the interior layers'\n"
        "set xlabel 'A'\nset ylabel 'S(A) / S_min'\nset logscale y\nset key top center\n"
        "set arrow from 0.44, graph 0 to 0.44, graph 1 nohead dt 2 lc rgb 'gray40'\nplot ";
  const std::pair<const char*, const char*> curves[] = {
      {"S_planar", "lw 2 t 'planar'"}, {"S_gravity", "lw 2 t 'gravity'"}, {"S_chute", "lw 2 t 'chute'"},
      {"S_all", "lw 3 lc rgb 'black' t 'all (dashed: the paper, 0.44)'"}};
  bool first = true;
  for (const auto& [column, style] : curves) {
    gp += (first ? "'" + a.file() + "'" : std::string(", ''")) + " u " + a.col("A") + ":" + when(pos(a.col(column)), a.col(column)) +
          " w l " + style;
    first = false;
  }
  gp += "\nunset arrow\nunset logscale y\nset key default\n";
  pngs.push_back("a_profile.png");
  return gp;
}

// the supplement's stress figure: one flow per family (the paper's: planar V_f = 9, gravity P2-V1, chute 60)
std::string equilibrium_script(const std::vector<FlowResult>& flows, const FlowFiles& files, std::vector<std::string>& pngs) {
  std::string gp;
  auto index_of = [&](const FlowResult* f) { return static_cast<std::size_t>(f - flows.data()); };
  std::vector<const FlowResult*> eq;
  for (const char* want : {"planar-V9", "gravity-P2-V1", "chute-fv-60"})
    for (const auto& f : flows)
      if (f.name == want && !f.layers.empty()) eq.push_back(&f);
  for (int k = 0; k < 3 && eq.size() < 3; ++k)
    for (const auto& f : flows)
      if (f.family == k && !f.layers.empty() &&
          std::none_of(eq.begin(), eq.end(), [&](const FlowResult* e) { return e->family == k; })) {
        eq.push_back(&f);
        break;
      }
  if (!eq.empty()) {
    gp += "set output 'equilibrium.png'\nset terminal pngcairo size 1400,500 font ',10' noenhanced\nset multiplot layout 1," +
          std::to_string(eq.size()) +
          " title 'equilibrium check (supplement): measured (points) and predicted (lines); flagged layers open'\n"
          "set xlabel 'z/d'\nset ylabel 'stress [Pa]'\n";
    for (const auto* f : eq) {
      const io::FigureData& S = files.stress[index_of(f)];
      const std::string z = S.col("z_over_d"), ok = S.col("flags") + "==0", flagged = S.col("flags") + "!=0";
      gp += "set title '" + f->name + "'\nplot '" + S.file() + "' u " + z + ":" + when(ok, S.col("minus_szz")) +
            " w p pt 7 lc rgb 'black' t '-sigma_zz', '' u " + z + ":" + when(flagged, S.col("minus_szz")) +
            " w p pt 6 lc rgb 'black' notitle, '' u " + z + ":" + S.col("minus_szz_pred") +
            " w l lw 2 dt 4 lc rgb 'orange' t 'predicted', '' u " + z + ":" + when(ok, S.col("sxz")) +
            " w p pt 7 lc rgb 'blue' t 'sigma_xz', '' u " + z + ":" + when(flagged, S.col("sxz")) +
            " w p pt 6 lc rgb 'blue' notitle, '' u " + z + ":" + S.col("sxz_pred") + " w l lw 2 dt 4 lc rgb 'orange' notitle\n";
    }
    gp += "unset multiplot\n";
    pngs.push_back("equilibrium.png");
  }
  return gp;
}

// the laws' figures: the collapse against F(Phi), mu(I), the supplement's alternative collapses. Markers as in
// the paper (crosses planar, circles gravity, triangles chute); every column by its name, asked of the data
// object that wrote it
std::string laws_script(const io::FigureData& C, const io::FigureData& M, const io::FigureData& Al, const io::FigureData& Fc,
                        const io::FigureData& Mc) {
  std::string gp = std::string("# written by ngf-compare; run: gnuplot figures.gp (in this directory)\n") +
                   io::figure_data_gnuplot_setup() +
                   "set terminal pngcairo size 1100,800 font ',11' noenhanced\nset grid\n"
                   "pt(f) = f == 0 ? 2 : (f == 1 ? 7 : 9)\nlc(f) = f == 0 ? 1 : (f == 1 ? 2 : 3)\n"
                   "set output 'collapse.png'\nset title 'g d/dv against Phi (paper Fig. 2)'\nset xlabel 'Phi (smoothed +-2d)'\n"
                   "set ylabel 'g d / dv'\nset logscale y\nset yrange [0.01:*]\n";
  gp += "plot for [f=0:2] '" + C.file() + "' u " + C.col("phi_smoothed") + ":" + when(C.col("family_code") + "==f", C.col("g_d_over_dv")) +
        " w p pt pt(f) lc lc(f) ps 1.3 t word('planar gravity chute', f+1), \\\n"
        "  '" + Fc.file() + "' u " + Fc.col("phi") + ":" + when(pos(Fc.col("F_fit")), Fc.col("F_fit")) + " w l lw 2 lc rgb 'black' t 'fitted F', \\\n"
        "  '" + Fc.file() + "' u " + Fc.col("phi") + ":" + when(pos(Fc.col("F_paper")), Fc.col("F_paper")) +
        " w l lw 2 dt 2 lc rgb 'gray40' t 'paper F (-sqrt branch)'\n"
        "unset logscale y\nset yrange [*:*]\n"
        "set output 'mu_I.png'\nset title 'mu(I)'\nset logscale x\nset xlabel 'I'\nset ylabel 'mu'\n";
  gp += "plot for [f=0:2] '" + M.file() + "' u " + M.col("I") + ":" + when(M.col("family_code") + "==f", M.col("mu")) +
        " w p pt pt(f) lc lc(f) ps 1.3 t word('planar gravity chute', f+1), \\\n"
        "  '" + Mc.file() + "' u " + Mc.col("I") + ":" + Mc.col("mu_fit") + " w l lw 2 lc rgb 'black' t 'fit', '" + Mc.file() +
        "' u " + Mc.col("I") + ":" + Mc.col("mu_paper") + " w l lw 2 dt 2 lc rgb 'gray40' t 'paper'\n"
        "unset logscale x\n"
        "set output 'alternatives.png'\nset multiplot layout 2,2 title 'the supplement''s alternative collapses'\nset logscale y\n"
        "set xlabel 'dv / sqrt(P/rho_s)'\nset ylabel 'g d/dv'\nset logscale x\n";
  const std::string in_family = Al.col("family_code") + "==f";
  gp += "plot for [f=0:2] '" + Al.file() + "' u " + when(in_family, Al.col("dv_norm")) + ":" + Al.col("g_d_over_dv") +
        " w p pt pt(f) lc lc(f) t word('planar gravity chute', f+1)\n"
        "unset logscale x\nset xlabel 'Phi'\nset ylabel 'g d sqrt(rho_s/P)'\n";
  const std::pair<const char*, const char*> alt_panels[] = {
      {"g_P", nullptr}, {"eos", "P / (rho_s dv^2)"}, {"kinetic", "d rho_s dv / eta"}};
  for (const auto& [column, label] : alt_panels) {
    if (label) gp += std::string("set ylabel '") + label + "'\n";
    gp += "plot for [f=0:2] '" + Al.file() + "' u " + when(in_family, Al.col("phi")) + ":" + Al.col(column) +
          " w p pt pt(f) lc lc(f) notitle\n";
  }
  gp += "unset multiplot\nunset logscale y\n";
  return gp;
}

}  // namespace

// What write_figures writes into its directory: files with these endings (the names follow the flows).
std::vector<std::string> figure_endings() { return {".dat", ".png", ".gp"}; }

std::vector<std::string> write_figures(const Comparison& c, const std::string& figures_dir) {
  const auto& flows = c.flows;
  const auto& fam_A = c.fam_A;
  const auto& all_A = c.all_A;
  const rheology::Hyperbola& F = c.F;
  const CompareSettings& opt = c.settings;
  const rheology::Hyperbola Fp = rheology::paper_hyperbola;
  std::vector<std::string> written;
  // ---------------------------------------------------------------- figures
  {
    const fs::path dir(figures_dir);
    fs::create_directories(dir);
    auto put = [&](const io::FigureData& d) { write_file(dir / d.file(), d.text()); };
    // the fit's own points (rheology::flow_points): a planar flow's bulk point, the other flows' layers
    io::FigureData collapse("collapse.dat", {"phi_smoothed", "g_d_over_dv", "family_code"},
                            "g d/dv against the smoothed Phi; family_code 0 planar (one bulk point per flow), 1 gravity, 2 chute");
    io::FigureData muI("mu_I.dat", {"I", "mu", "family_code"}, "mu against I; family_code as in collapse.dat");
    io::FigureData alt("alternatives.dat", {"family_code", "phi", "g_d_over_dv", "dv_norm", "g_P", "eos", "kinetic"},
                       "the supplement's alternative collapses: dv/sqrt(P/rho_s), g d sqrt(rho_s/P), P/(rho_s dv^2), "
                       "d rho_s dv/eta");
    for (const auto& f : c.points) {
      if (f.layers.empty()) continue;
      const bool planar = f.family == io::family_planar;
      for (const rheology::Point& p : planar ? std::vector<rheology::Point>{f.bulk} : f.layers) {
        const double fam = f.family;
        collapse.add({p.phi, p.gn, fam});
        muI.add({p.I, p.mu, fam});
        alt.add({fam, p.phi, p.gn, rheology::normalized_velocity_fluctuation(p.dv, p.P, p.rho_s),
                 rheology::pressure_scaled_fluidity(p.g, p.d, p.rho_s, p.P), rheology::equation_of_state_ratio(p.P, p.rho_s, p.dv),
                 rheology::kinetic_viscosity_ratio(p.d, p.rho_s, p.dv, p.gdot, p.tau)});
      }
    }
    io::FigureData curve("F_curve.dat", {"phi", "F_fit", "F_paper"}, "the fitted F(Phi) and the paper's (-sqrt branch)");
    for (double phi = 0.40; phi <= 0.66; phi += 0.001) curve.add({phi, F(phi), Fp(phi)});
    io::FigureData mucurve("mu_I_curve.dat", {"I", "mu_fit", "mu_paper"}, "the fitted mu(I) and the paper's");
    const rheology::MuI mp = rheology::paper_mu_i;
    const rheology::MuI mf = c.mu_fit;
    for (double lI = -4; lI <= 0.01; lI += 0.02) {
      const double I = std::pow(10.0, lI);
      mucurve.add({I, mf(I), mp(I)});
    }
    for (const auto* d : {&collapse, &muI, &alt, &curve, &mucurve}) put(*d);
    // per flow: g(z) of the three definitions, velocities, stresses; the first flow's files name the
    // columns for the script (every flow's have the same)
    FlowFiles files;
    for (const auto& f : flows) {
      io::FigureData gz("g_" + f.name + ".dat", {"z_over_d", "g_op", "g_pde", "g_micro", "flags"},
                        "every layer of the PDE interval; g in 1/s; flags as in the profile");
      for (std::size_t k = 0; k < f.interval.size(); ++k) {
        const auto& L = f.interval[k];
        gz.add({L.z_d, L.g_op, L.g_pde, std::max(L.g_micro, 0.0), static_cast<double>(f.interval_flags[k])});
      }
      io::FigureData gn("gpde_" + f.name + ".dat", {"z_over_d", "g_pde"}, "the PDE's nodes; g in 1/s");
      for (std::size_t k = 0; k < f.node_z_d.size(); ++k) gn.add({f.node_z_d[k], f.node_g[k]});
      io::FigureData vz("v_" + f.name + ".dat", {"z_over_d", "v_dem", "v_pde"}, "velocity in m/s at the PDE's nodes");
      for (std::size_t k = 0; k < f.node_z_d.size(); ++k) vz.add({f.node_z_d[k], f.v_dem[k], f.v_pde[k]});
      io::FigureData sz("stress_" + f.name + ".dat", {"z_over_d", "minus_szz", "minus_szz_pred", "sxz", "sxz_pred", "flags"},
                        "stresses in Pa, measured and predicted by the equilibrium check");
      for (std::size_t r = 0; r < f.all_z_d.size(); ++r)
        sz.add({f.all_z_d[r], -f.szz[r], -f.szz_pred[r], f.sxz[r], f.sxz_pred[r], static_cast<double>(f.flags[r])});
      for (const auto* d : {&gz, &gn, &vz, &sz}) put(*d);
      files.g.push_back(std::move(gz));
      files.gpde.push_back(std::move(gn));
      files.v.push_back(std::move(vz));
      files.stress.push_back(std::move(sz));
    }
    std::string gp = laws_script(collapse, muI, alt, curve, mucurve);
    std::vector<std::string> pngs = {"collapse.png", "mu_I.png", "alternatives.png"};
    for (int k = 0; k < 3; ++k) gp += family_script(flows, files, k, pngs);
    gp += residuals_script(flows, files, pngs);
    // the A profile: sum of ln^2(g_op/g_pde(A)) over the interior layers, relative to its minimum
    if (opt.a_profile && !all_A.A.empty()) gp += a_profile_script(fam_A, all_A, put, pngs);
    gp += equilibrium_script(flows, files, pngs);
    write_file(dir / "figures.gp", gp);
    const int rc = core::run_program({"gnuplot", "figures.gp"}, dir.string(), (dir / "gnuplot.log").string());
    if (rc == 127) throw core::IoError(dir.string() + ": gnuplot could not be started (is it installed?)");
    if (rc != 0) {  // the directory is a staging one, removed with the failure: the log goes in the message
      std::ifstream log(dir / "gnuplot.log");
      std::string line, last;
      while (std::getline(log, line))
        if (!line.empty()) last = line;
      throw core::IoError("gnuplot failed with status " + std::to_string(rc) + (last.empty() ? "" : ": " + last.substr(0, 200)));
    }
    for (const auto& p : pngs) {
      if (!fs::exists(dir / p) || fs::file_size(dir / p) == 0) throw core::IoError((dir / p).string() + ": not written by gnuplot");
      written.push_back((dir / p).string());
    }
  }
  return written;
}


}  // namespace ngf::tools

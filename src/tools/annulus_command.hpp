#pragma once
// ngf-annulus's job as a library call (issue 45): annular shear's profiles of cylindrical shells against NGF
// and the local mu(I) rheology, with mu(I) and A from the planar calibration and nothing refitted. Per flow:
// the three fluidities (g = shear rate/mu, F(Phi) dv/d, the steady NGF PDE in r with Dirichlet g at the
// interval's ends) and the baselines the PDE must beat (the local solution, zero beyond the yield radius where
// mu = mu_s; the straight line in ln g between the PDE's ends), the angular velocity each predicts (integrated
// inwards from the outer end of the interval, where it takes the DEM's value; the local one from 0 at the
// yield radius), and the creeping tail beyond the yield radius: the decay length of omega, DEM against NGF.
// compare_annuli fills the result from values; the renderers know no physics.
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/provenance.hpp"
#include "io/ave_time_format.hpp"
#include "io/parameters.hpp"
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "rheology/laws.hpp"
#include "tools/comparison.hpp"

namespace ngf::tools {

// A shell inside the PDE interval: the DEM's values and the models'.
struct AnnulusShell {
  double r_d = 0, omega = 0, omega_se = 0, mu = 0, P = 0, I = 0;
  double g_op = 0, g_micro = 0, g_pde = 0, g_local = 0, omega_pde = 0, omega_local = 0;
  int flags = 0;
  bool compared = false;  // unflagged and inside the interval (not at its ends, which carry the boundary values)
  bool in_tail = false;   // beyond the yield radius (or anywhere, when mu <= mu_s from the interval's inner end), omega
                          // resolved (|omega| > 3 standard errors), not at a wall
};

// ln|omega| = a - (r/d) / lambda over the tail's shells: lambda in d and its standard error (NaN without 3 shells)
struct TailDecay {
  double lambda_d = std::numeric_limits<double>::quiet_NaN(), lambda_se_d = std::numeric_limits<double>::quiet_NaN();
  std::size_t shells = 0;
  std::string note;  // why there is none
};
// fits the decay length to (r/d, omega, omega's standard error: empty for equal weights) (a rising or flat
// omega has no decay length: NaN, said in note)
TailDecay fit_tail_decay(const std::vector<double>& r_d, const std::vector<double>& omega, const std::vector<double>& omega_se);

// The torque per unit length LAMMPS sums on each cylinder (r x F of its grains, in.annulus's fix ave/time per
// sampled part): the mean over the parts of each part's mean, over the run's length along the axis, and its
// standard error from the parts' scatter (a part is 5 d of the inner face's travel: taken as independent).
// Throws InputError naming the file for a run without the torque columns.
struct WallTorques {
  double inner = 0, inner_se = 0, outer = 0, outer_se = 0;  // N (per unit length: N m / m)
  std::size_t parts = 0;
};
WallTorques wall_torques(const std::vector<io::AveTimeFile>& parts, double length_z_m);

struct AnnulusFlow {
  std::string name, source, pde_log;
  double inner_speed_V0 = std::numeric_limits<double>::quiet_NaN();  // the metadata's, if any
  double I_inner = 0;            // the first compared shell's inertial number
  double mu_inner = 0, mu_outer = 0;
  double r_yield_d = std::numeric_limits<double>::quiet_NaN();  // where the DEM's mu falls through mu_s (NaN: not in the interval)
  bool creeps_from_inner_end = false;  // mu <= mu_s already at the interval's inner end: the whole interval is the tail
  double torque_per_length = std::numeric_limits<double>::quiet_NaN();  // N (the profile's, from the stress)
  double r0_d = 0, r1_d = 0;     // the PDE interval
  std::vector<AnnulusShell> shells;
  Pairs pairs;                   // over the compared shells
  LogStats omega_pde, omega_local;  // ln(omega_model/omega_dem) over the shells where omega is resolved
  TailDecay tail_dem, tail_ngf;
  std::optional<WallTorques> walls;  // when the run's torque files are given
  bool tests_nonlocal() const { return tools::tests_nonlocal(pairs); }
};

struct AnnulusComparison {
  std::string parameters_source, A_source;
  double A = 0;
  rheology::MuI mu;
  rheology::Hyperbola F;
  std::vector<AnnulusFlow> flows;
  Pairs all;
};

// Throws InputError naming the file for a profile that is not of cylindrical shells, or whose interval holds
// fewer than 3 shells.
// wall_torque_parts: per profile, its run's torque files (empty: none given; else one entry per profile).
AnnulusComparison compare_annuli(const std::vector<io::ProfileFile>& profiles, const rheology::MuI& mu, const rheology::Hyperbola& F, double A,
                                 const std::vector<std::vector<io::AveTimeFile>>& wall_torque_parts = {});

// renderers (tools/annulus_render.cpp): the per-flow summary, the shells of every flow, the Markdown report, and
// the figures (omega(r) on a log scale with DEM, NGF and local, as Koval et al.'s; g(r) with the three fluidities);
// write_annulus_figures returns the PNGs' paths
io::Table annulus_summary_table(const AnnulusComparison& c);
io::Table annulus_shells_table(const AnnulusComparison& c);
std::string annulus_report(const AnnulusComparison& c);
std::vector<std::string> write_annulus_figures(const AnnulusComparison& c, const std::string& dir);

struct AnnulusOptions {
  std::vector<std::string> profiles;
  std::string parameters, headline, A_family = "all";
  double A = -1;  // < 0: from the headline
  std::string output = "-", shells, report, figures;
  std::vector<std::string> wall_torques;  // per profile, in its order: a file pattern of its run's torque files
};
void run_annulus(const AnnulusOptions& opt, const core::Provenance& prov);

}  // namespace ngf::tools

// ngf-fit's collapse table (--collapse-data): every point with the collapse variables.
#include "io/profile_format.hpp"
#include "io/table.hpp"
#include "tools/fit_command.hpp"
#include "tools/fitted_laws.hpp"

namespace ngf::tools {

io::Table collapse_table(const FittedLaws& L) {
  io::Table t;
  t.meta.set("collapse_of", std::to_string(L.flows.size()) + " profiles");
  for (std::size_t i = 0; i < L.flows.size(); ++i)
    t.meta.set("flow_" + std::to_string(i), L.flows[i].name + " " + io::family_name(L.flows[i].family));
  t.comments.push_back("# family: 0 planar (one bulk point per flow), 1 gravity, 2 chute, 3 other");
  t.columns = {{"flow", "1"},  // columns, not keys
               {"family", "1"},
               io::quantity_column(io::q_packing_fraction_smoothed),
               io::quantity_error_column(io::q_packing_fraction_smoothed),
               io::quantity_column(io::q_normalized_fluidity),
               io::quantity_error_column(io::q_normalized_fluidity),
               {"F_fit", "1"},
               {"F_paper", "1"},
               io::quantity_column(io::q_friction_coefficient),
               io::quantity_column(io::q_inertial_number),
               {"normalized_velocity_fluctuation", "1"},
               {"fluidity_pressure_scaled", "1"},
               {"pressure_over_rho_dv2", "1"},
               {"kinetic_viscosity_ratio", "1"}};
  t.data.assign(t.columns.size(), {});
  if (!L.F) return t;
  const Collapses& c = L.F->collapses;
  for (std::size_t i = 0; i < L.points.size(); ++i) {
    const auto& p = L.points[i];
    const double row[] = {static_cast<double>(p.flow), static_cast<double>(p.family), p.phi, p.phi_se, p.gn,
                          p.gn_se, c.F_fit[i], c.F_paper[i], p.mu, p.I, c.dv_normalized[i], c.g_pressure_scaled[i],
                          c.eos[i], c.kinetic[i]};
    for (std::size_t k = 0; k < t.columns.size(); ++k) t.data[k].push_back(row[k]);
  }
  return t;
}

}  // namespace ngf::tools

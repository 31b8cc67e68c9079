#pragma once
// The output format of ngf-pde-solve (read back by ngf-compare and the accuracy study): per node its
// height, the DEM's mu, P and d it was solved with, the three fluidities, the residual, the PDE's shear
// rate and velocity beside the DEM's, and ln g where it is representable. The format's one owner.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "io/layer_schema.hpp"
#include "io/table.hpp"
#include "io/metadata_keys.hpp"

namespace ngf::io {

enum PdeColumn : int {
  pde_z,
  pde_z_over_d,
  pde_friction_coefficient,
  pde_pressure,
  pde_mean_diameter,
  pde_fluidity,        // g of the PDE
  pde_fluidity_local,  // the local solution g_loc
  pde_fluidity_dem,    // g = shear rate / mu of the DEM, at the nodes
  pde_residual,
  pde_shear_rate,
  pde_velocity,
  pde_velocity_dem,
  pde_column_count
};
extern const std::array<Column, pde_column_count> pde_columns;  // names and units, in file order
// a solution across cylindrical shells (key::geometry): its nodes' radius from the axis (r, r_over_d) and the
// angular velocity (angular_velocity_pde, angular_velocity_dem, 1/s) in place of z, z_over_d and the velocity
const std::array<Column, pde_column_count>& pde_columns_for(LayerGeometry g);
inline constexpr const char* pde_ln_fluidity_column = "ln_fluidity_pde";  // optional last column, ln(1/s)
inline constexpr const char* pde_format_key = "pde_format";  // the metadata line naming the format
inline constexpr const char* pde_format_tag = "ngf-pde 1";

// The material the solution was made with, in the metadata (the writer and PdeFile's accessors).
inline constexpr const char* pde_key_A = "A";
inline constexpr const char* pde_key_mu_s = "mu_s";
inline constexpr const char* pde_key_mu_2 = "mu_2";
inline constexpr const char* pde_key_b = "b";
// the ends' conditions, in words ("dirichlet g = ...", "neumann", "zero: g = 0 at the base's surface ...")
inline constexpr const char* pde_key_bottom_bc = "bottom_bc";
inline constexpr const char* pde_key_top_bc = "top_bc_pde";
// z/d of the interval's first layer: below it (a zero base's nodes) the DEM columns come from the flagged
// layers near the base, which the comparisons leave out
inline constexpr const char* pde_key_first_layer_d = "interval_first_layer_d";
// the solve's own record (the accuracy study reads them: nodes, Newton iterations or transient steps, the
// solver's CPU seconds by its own timer)
inline constexpr const char* pde_key_nodes = "nodes";
inline constexpr const char* pde_key_iterations = "iterations";
inline constexpr const char* pde_key_solve_seconds = "solve_seconds";

// The writer's side: the columns in order (ln_g empty: no ln g column).
void set_pde_columns(Table& t, std::array<std::vector<double>, pde_column_count> cols, std::vector<double> ln_g,
                     LayerGeometry geometry = LayerGeometry::planar);

// An ngf-pde-solve output as read back.
class PdeFile {
 public:
  Table table;
  const std::string& source() const { return table.source; }
  const std::vector<double>& column(PdeColumn c) const { return table.data[c]; }
  const std::string& flow() const { return table.meta.text(io::key::flow); }
  // the material it was solved with (InputError naming the file when a key is missing)
  double A() const { return table.meta.number(pde_key_A); }
  double mu_s() const { return table.meta.number(pde_key_mu_s); }
  // "inf": solved with the linear mu(I)'s limit
  double mu_2() const {
    const std::string* v = table.meta.find(pde_key_mu_2);
    return v && *v == "inf" ? INFINITY : table.meta.number(pde_key_mu_2);
  }
  double b() const { return table.meta.number(pde_key_b); }
  // an incline's conditions: g = 0 at the base's surface (its first node), g' = 0 at the top
  bool bottom_vanishes() const { return starts(pde_key_bottom_bc, "zero"); }
  bool top_zero_flux() const { return starts(pde_key_top_bc, "neumann"); }
  bool top_vanishes() const { return starts(pde_key_top_bc, "zero"); }  // g = 0 at the free surface (its last node)
  // z/d of the interval's first layer (the first node where the file has none)
  double first_layer_d() const {
    return table.meta.find(pde_key_first_layer_d) ? table.meta.number(pde_key_first_layer_d) : column(pde_z_over_d).front();
  }

 private:
  bool starts(const char* key, const char* word) const {
    const std::string* v = table.meta.find(key);
    return v && v->rfind(word, 0) == 0;
  }
};
// Throws InputError naming the file if it is not ngf-pde-solve output of this version.
PdeFile read_pde(const std::string& path);
PdeFile read_pde(ByteSource& src);
PdeFile read_pde(Table table);  // a table already read

}  // namespace ngf::io

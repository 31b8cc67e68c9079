#include "io/pde_format.hpp"
#include "io/metadata_keys.hpp"

#include "core/error.hpp"

namespace ngf::io {

const std::array<Column, pde_column_count> pde_columns = {{
    {"z", "m"},
    {"z_over_d", "1"},
    {"friction_coefficient", "1"},
    {"pressure", "Pa"},
    {"mean_diameter", "m"},
    {"fluidity_pde", "1/s"},
    {"fluidity_local", "1/s"},
    {"fluidity_dem", "1/s"},
    {"residual", "1/s"},
    {"shear_rate_pde", "1/s"},
    {"velocity_pde", "m/s"},
    {"velocity_dem", "m/s"},
}};

namespace {
const auto cylindrical_pde_columns = [] {
  std::array<Column, pde_column_count> c = pde_columns;
  c[pde_z] = {"r", "m"};
  c[pde_z_over_d] = {"r_over_d", "1"};
  c[pde_velocity] = {"angular_velocity_pde", "1/s"};
  c[pde_velocity_dem] = {"angular_velocity_dem", "1/s"};
  return c;
}();
LayerGeometry geometry_of(const Table& t) {
  const std::string* g = t.meta.find(key::geometry);
  return g && *g == geometry_cylindrical ? LayerGeometry::cylindrical : LayerGeometry::planar;
}
}  // namespace

auto pde_columns_for(LayerGeometry g) -> const std::array<Column, pde_column_count>& {
  return g == LayerGeometry::cylindrical ? cylindrical_pde_columns : pde_columns;
}

void set_pde_columns(Table& t, std::array<std::vector<double>, pde_column_count> cols, std::vector<double> ln_g, LayerGeometry geometry) {
  const auto& names = pde_columns_for(geometry);
  t.columns.assign(names.begin(), names.end());
  t.data.clear();
  for (auto& c : cols) t.data.push_back(std::move(c));
  if (!ln_g.empty()) {
    t.columns.push_back({pde_ln_fluidity_column, "ln(1/s)"});
    t.data.push_back(std::move(ln_g));
  }
}

PdeFile read_pde(const std::string& path) { return read_pde(read_table(path)); }
PdeFile read_pde(ByteSource& src) { return read_pde(read_table(src)); }

PdeFile read_pde(Table table) {
  PdeFile p;
  p.table = std::move(table);
  const Table& t = p.table;
  require_format(t, pde_format_key, pde_format_tag, "ngf-pde-solve output");
  if (!t.meta.find(io::key::flow)) throw core::InputError(t.source + ": no flow name in the header");
  const auto& names = pde_columns_for(geometry_of(t));
  for (std::size_t k = 0; k < names.size(); ++k)
    if (k >= t.columns.size() || t.columns[k].name != names[k].name)
      throw core::InputError(t.source + ": column " + std::to_string(k + 1) + " is '" +
                             (k < t.columns.size() ? t.columns[k].name : std::string("missing")) + "', expected '" +
                             names[k].name + "' (" + pde_format_tag + ")");
  return p;
}

}  // namespace ngf::io

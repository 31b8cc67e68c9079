#include "io/profile_format.hpp"

#include "core/error.hpp"

namespace ngf::io {

const std::array<QuantityInfo, quantity_count> quantity_info = {{
    {"packing_fraction", "1"},
    {"packing_fraction_smoothed", "1"},
    {"mean_diameter", "m"},
    {"grain_count", "1"},
    {"velocity_x", "m/s"},
    {"velocity_y", "m/s"},
    {"velocity_z", "m/s"},
    {"granular_temperature", "m^2/s^2"},
    {"velocity_fluctuation", "m/s"},
    {"stress_xx", "Pa"},
    {"stress_yy", "Pa"},
    {"stress_zz", "Pa"},
    {"stress_xy", "Pa"},
    {"stress_xz", "Pa"},
    {"stress_yz", "Pa"},
    {"pressure", "Pa"},
    {"shear_stress", "Pa"},
    {"friction_coefficient", "1"},
    {"shear_rate", "1/s"},
    {"inertial_number", "1"},
    {"fluidity", "1/s"},
    {"normalized_fluidity", "1"},
    {"strain", "1"},
}};

namespace {
const std::array<Column, 4> kLayerColumns = {{{"layer", "1"}, {profile_z_column, "m"}, {"z_over_d", "1"}, {profile_flags_column, "1"}}};
}  // namespace

void set_profile_columns(Table& t, ProfileColumns c) {
  t.columns.assign(kLayerColumns.begin(), kLayerColumns.end());
  t.data = {std::move(c.layer), std::move(c.z), std::move(c.z_over_d), std::move(c.flags)};
  for (int q = 0; q < quantity_count; ++q) {
    t.columns.push_back({quantity_info[q].name, quantity_info[q].unit});
    t.data.push_back(std::move(c.value[q]));
    t.columns.push_back({std::string(quantity_info[q].name) + "_se", quantity_info[q].unit});
    t.data.push_back(std::move(c.error[q]));
  }
}

ProfileFile read_profile(const std::string& path) { return read_profile(read_table(path)); }
ProfileFile read_profile(ByteSource& src) { return read_profile(read_table(src)); }

ProfileFile read_profile(Table table) {
  ProfileFile p;
  p.table = std::move(table);
  const Table& t = p.table;
  require_format(t, profile_format_key, profile_format_tag, "an ngf-average profile");
  if (const std::string* g = t.meta.find(grain_size_key)) {
    if (*g == to_string(GrainSize::flow))
      p.grain_size_ = GrainSize::flow;
    else if (*g != to_string(GrainSize::layer))
      throw core::InputError(t.source + ": grain_size '" + *g + "', expected '" + to_string(GrainSize::flow) + "' or '" +
                             to_string(GrainSize::layer) + "'");
  }
  p.layer_col_ = t.find_column(kLayerColumns[0].name);
  p.z_col_ = t.find_column(profile_z_column);
  p.flags_col_ = t.find_column(profile_flags_column);
  for (int q = 0; q < quantity_count; ++q) {
    p.value_col_[q] = t.find_column(quantity_info[q].name);
    p.error_col_[q] = t.find_column(std::string(quantity_info[q].name) + "_se");
  }
  return p;
}

const std::vector<double>& ProfileFile::at(int col, const char* name, const char* suffix) const {
  if (col < 0) throw core::InputError(table.source + ": no column '" + name + suffix + "' (" + profile_format_tag + ")");
  return table.data[static_cast<std::size_t>(col)];
}

Column quantity_column(Quantity q) { return {quantity_info[q].name, quantity_info[q].unit}; }
Column quantity_error_column(Quantity q) { return {std::string(quantity_info[q].name) + "_se", quantity_info[q].unit}; }

const char* to_string(GrainSize g) { return g == GrainSize::flow ? "flow (d_m)" : "layer (mean_diameter)"; }

double ProfileFile::grain_diameter(std::size_t row) const {
  if (grain_size() == GrainSize::flow) return d();
  const double dl = value(q_mean_diameter)[row];
  return dl > 0 ? dl : d();
}

void ProfileFile::use_grain_size(GrainSize want) {
  const GrainSize have = grain_size();
  if (want == have) return;
  std::vector<double> ratio(rows());  // d_want / d_have per layer
  const double dm = d();
  const auto& dl = value(q_mean_diameter);
  for (std::size_t r = 0; r < rows(); ++r) {
    const double layer_d = dl[r] > 0 ? dl[r] : dm;
    ratio[r] = want == GrainSize::flow ? dm / layer_d : layer_d / dm;
  }
  for (Quantity q : {q_inertial_number, q_normalized_fluidity})
    for (int col : {value_col_[q], error_col_[q]})
      if (col >= 0)  // (a hand-made profile may lack the errors)
        for (std::size_t r = 0; r < rows(); ++r) table.data[static_cast<std::size_t>(col)][r] *= ratio[r];
  table.meta.set(grain_size_key, to_string(want));
  grain_size_ = want;
}

std::string ProfileFile::flow() const {
  const std::string* f = table.meta.find("flow");
  return f ? *f : table.source;
}
FlowFamily ProfileFile::family() const {
  const std::string* f = table.meta.find("family");
  return parse_family(f ? *f : "");
}
double ProfileFile::d() const { return table.meta.number("d_m"); }
double ProfileFile::rho_s() const { return table.meta.number("rho_s_kg_per_m3"); }
double ProfileFile::layer_width() const { return table.meta.number("layer_width_m"); }
std::string ProfileFile::equilibrium() const {
  const std::string* e = table.meta.find("equilibrium_pass");
  return e ? *e : "not checked";
}

}  // namespace ngf::io

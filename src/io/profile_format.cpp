#include "io/profile_format.hpp"

#include "core/format.hpp"
#include "core/material.hpp"
#include "core/number.hpp"
#include "io/metadata_keys.hpp"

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
const auto cylindrical_quantity_info = [] {
  std::array<QuantityInfo, quantity_count> q = quantity_info;
  q[q_velocity_x] = {"velocity_r", "m/s"};
  q[q_velocity_y] = {"angular_velocity", "1/s"};
  q[q_stress_xx] = {"stress_rr", "Pa"};
  q[q_stress_yy] = {"stress_tt", "Pa"};
  q[q_stress_xy] = {"stress_rt", "Pa"};
  q[q_stress_xz] = {"stress_rz", "Pa"};
  q[q_stress_yz] = {"stress_tz", "Pa"};
  return q;
}();
}  // namespace

auto quantity_info_for(LayerGeometry g) -> const std::array<QuantityInfo, quantity_count>& {  // (a trailing return type: the contracts find the quantity table by its first line)
  return g == LayerGeometry::cylindrical ? cylindrical_quantity_info : quantity_info;
}
const char* profile_coordinate_column(LayerGeometry g) { return g == LayerGeometry::cylindrical ? "r" : profile_z_column; }
const char* profile_coordinate_over_d_column(LayerGeometry g) {
  return g == LayerGeometry::cylindrical ? "r_over_d" : profile_z_over_d_column;
}

void require_planar(const ProfileFile& p, const std::string& job) {
  if (p.geometry() == LayerGeometry::cylindrical)
    throw core::InputError(p.source() + ": a profile of cylindrical shells: " + job + " is planar only (not built for shells yet)");
}

void set_profile_columns(Table& t, ProfileColumns c) {
  t.columns = {{"layer", "1"}, {profile_coordinate_column(c.geometry), "m"}, {profile_coordinate_over_d_column(c.geometry), "1"},
               {profile_flags_column, "1"}};
  t.data = {std::move(c.layer), std::move(c.z), std::move(c.z_over_d), std::move(c.flags)};
  const auto& names = quantity_info_for(c.geometry);
  for (int q = 0; q < quantity_count; ++q) {
    t.columns.push_back({names[q].name, names[q].unit});
    t.data.push_back(std::move(c.value[q]));
    t.columns.push_back({std::string(names[q].name) + "_se", names[q].unit});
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
    bool known = false;
    for (GrainSize k : {GrainSize::paper, GrainSize::flow, GrainSize::layer})
      if (*g == to_string(k)) p.grain_size_ = k, known = true;
    if (!known)
      throw core::InputError(t.source + ": grain_size '" + *g + "', expected '" + to_string(GrainSize::paper) + "', '" +
                             to_string(GrainSize::flow) + "' or '" + to_string(GrainSize::layer) + "'");
  }
  if (const std::string* g = t.meta.find(key::geometry)) {
    if (*g != geometry_cylindrical)
      throw core::InputError(t.source + ": geometry '" + *g + "', expected '" + geometry_cylindrical + "' (or none: planar layers)");
    p.geometry_ = LayerGeometry::cylindrical;
  }
  p.layer_col_ = t.find_column("layer");
  p.z_col_ = t.find_column(profile_coordinate_column(p.geometry_));
  p.flags_col_ = t.find_column(profile_flags_column);
  p.z_over_d_col_ = t.find_column(profile_coordinate_over_d_column(p.geometry_));
  const auto& names = quantity_info_for(p.geometry_);
  for (int q = 0; q < quantity_count; ++q) {
    p.value_col_[q] = t.find_column(names[q].name);
    p.error_col_[q] = t.find_column(std::string(names[q].name) + "_se");
  }
  return p;
}

const std::vector<double>& ProfileFile::at(int col, const char* name, const char* suffix) const {
  if (col < 0) throw core::InputError(table.source + ": no column '" + name + suffix + "' (" + profile_format_tag + ")");
  return table.data[static_cast<std::size_t>(col)];
}

Column quantity_column(Quantity q) { return {quantity_info[q].name, quantity_info[q].unit}; }
Column quantity_error_column(Quantity q) { return {std::string(quantity_info[q].name) + "_se", quantity_info[q].unit}; }

const char* to_string(GrainSize g) {
  switch (g) {
    case GrainSize::paper: return "paper (d_m in I, mean_diameter in g d/dv)";
    case GrainSize::flow: return "flow (d_m)";
    case GrainSize::layer: return "layer (mean_diameter)";
  }
  return "";
}

namespace {
double layer_or_flow_d(const ProfileFile& p, std::size_t row, bool layer) {
  return layer ? grain_diameter(true, p.value(q_mean_diameter)[row], p.d()) : p.d();
}
}  // namespace

double ProfileFile::inertial_diameter(std::size_t row) const {
  return layer_or_flow_d(*this, row, layer_d_in_inertial_number(grain_size()));
}
double ProfileFile::fluidity_diameter(std::size_t row) const {
  return layer_or_flow_d(*this, row, layer_d_in_fluidity(grain_size()));
}

void ProfileFile::use_grain_size(GrainSize want) {
  const GrainSize have = grain_size();
  if (want == have) return;
  // each quantity scales with its own d: the ratio d_want / d_have per layer
  const std::pair<Quantity, bool (*)(GrainSize)> scaled[] = {{q_inertial_number, layer_d_in_inertial_number},
                                                              {q_normalized_fluidity, layer_d_in_fluidity}};
  for (const auto& [q, uses_layer_d] : scaled) {
    if (uses_layer_d(want) == uses_layer_d(have)) continue;
    std::vector<double> ratio(rows());
    for (std::size_t r = 0; r < rows(); ++r)
      ratio[r] = layer_or_flow_d(*this, r, uses_layer_d(want)) / layer_or_flow_d(*this, r, uses_layer_d(have));
    for (int col : {value_col_[q], error_col_[q]})
      if (col >= 0)  // (a hand-made profile may lack the errors)
        for (std::size_t r = 0; r < rows(); ++r) table.data[static_cast<std::size_t>(col)][r] *= ratio[r];
  }
  table.meta.set(grain_size_key, to_string(want));
  grain_size_ = want;
}

std::string ProfileFile::flow() const {
  const std::string* f = table.meta.find(io::key::flow);
  return f ? *f : table.source;
}
FlowFamily ProfileFile::family() const {
  const std::string* f = table.meta.find(io::key::family);
  return parse_family(f ? *f : "");
}
double ProfileFile::d() const { return table.meta.number(io::key::d_m); }
double ProfileFile::rho_s() const { return table.meta.number(io::key::rho_s_kg_per_m3); }
double ProfileFile::layer_width() const { return table.meta.number(io::key::layer_width_m); }
std::string steadiness_key(Quantity q, bool creeping) {
  return std::string("steadiness_") + (creeping ? "creeping_" : "") + quantity_info[q].name;
}
std::string equilibrium_key(const std::string& component, const std::string& field) {
  return "equilibrium_" + component + "_" + field;
}
std::optional<double> ProfileFile::equilibrium_rms_rel(const std::string& component) const {
  const std::string k = equilibrium_key(component, "rms_rel");
  if (!table.meta.has(k)) return std::nullopt;
  return table.meta.number(k);
}
std::string steadiness_text(const SteadinessEntry& d) {
  return "resolved " + std::to_string(d.resolved) + " of " + std::to_string(d.layers) + " (" + core::format("%.2f", d.expected_by_chance) +
         " by chance), mean shift " + core::format("%+.4g", d.mean_shift) + ", largest " + core::format("%.2f", d.max_sigma) +
         " sigma at z = " + core::format("%.2f", d.z_over_d_at_max) + " d";
}
std::optional<SteadinessEntry> ProfileFile::steadiness(Quantity q, bool creeping) const {
  const std::string key = steadiness_key(q, creeping);
  const std::string* t = table.meta.find(key);
  if (!t) return std::nullopt;
  // "resolved R of N (E by chance), mean shift S, largest M sigma at z = Z d"
  std::vector<std::string> w;
  std::string cur;
  for (char c : *t + " ") {
    if (c == ' ' || c == '(' || c == ')' || c == ',') {
      if (!cur.empty()) w.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  auto num = [&](std::size_t k) {
    // (the mean shift is written with its sign, "+0.0014")
    const auto v = k < w.size() ? core::number_field(w[k][0] == '+' ? w[k].substr(1) : w[k]) : std::nullopt;
    if (!v) throw core::InputError(table.source + ": " + key + " '" + *t + "' is not a steadiness line");
    return *v;
  };
  if (w.size() != 18 || w[0] != "resolved" || w[2] != "of" || w[8] != "shift" || w[10] != "largest")
    throw core::InputError(table.source + ": " + key + " '" + *t + "' is not a steadiness line");
  return SteadinessEntry{static_cast<std::size_t>(num(1)), static_cast<std::size_t>(num(3)), num(4), num(9), num(11), num(16)};
}
double ProfileFile::window_d_over_V0() const {
  const Header& m = table.meta;
  return core::in_d_over_V0(m.number(key::averaged_window_s), m.number(key::kn_N_per_m), m.number(key::kappa), d(), rho_s());
}
std::string ProfileFile::equilibrium() const {
  const std::string* e = table.meta.find("equilibrium_pass");
  return e ? *e : "not checked";
}

void require_one_dimension(const std::vector<ProfileFile>& profiles) {
  for (const auto& p : profiles)
    if (p.table.meta.unit_system().dimension != profiles.front().table.meta.unit_system().dimension)
      throw core::InputError(p.source() + ": a " + std::to_string(p.table.meta.unit_system().dimension) + "-D profile among " +
                             std::to_string(profiles.front().table.meta.unit_system().dimension) + "-D ones (" +
                             profiles.front().source() + "): area and volume fractions do not share one F(Phi)");
}

}  // namespace ngf::io

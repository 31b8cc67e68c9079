#pragma once
// The steady profile's format (ngf-average writes it; ngf-fit, ngf-pde-solve, ngf-compare and the
// accuracy study read it): per layer its index, height, z/d, flags, and each quantity with its
// standard error (QUANTITY and QUANTITY_se columns), under metadata lines. The format's one owner: the
// writer builds its columns here and the readers get typed columns, never names.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "io/flow_family.hpp"
#include "io/header.hpp"
#include "io/layer_schema.hpp"
#include "io/table.hpp"

namespace ngf::io {

enum Quantity : int {
  q_packing_fraction,
  q_packing_fraction_smoothed,
  q_mean_diameter,
  q_grain_count,
  q_velocity_x,
  q_velocity_y,
  q_velocity_z,
  q_granular_temperature,
  q_velocity_fluctuation,
  q_stress_xx,
  q_stress_yy,
  q_stress_zz,
  q_stress_xy,
  q_stress_xz,
  q_stress_yz,
  q_pressure,
  q_shear_stress,
  q_friction_coefficient,
  q_shear_rate,
  q_inertial_number,
  q_fluidity,
  q_normalized_fluidity,
  q_strain,
  quantity_count
};
struct QuantityInfo {
  const char* name;
  const char* unit;
};
extern const std::array<QuantityInfo, quantity_count> quantity_info;  // planar layers'
// A profile of cylindrical shells (io/layer_schema.hpp, key::geometry) names its polar quantities as such:
// velocity_r, angular_velocity (1/s), velocity_z, stress_rr, tt, zz, rt, rz, tz; its layers by their radius
// (r, r_over_d: from the axis) instead of z and z_over_d.
const std::array<QuantityInfo, quantity_count>& quantity_info_for(LayerGeometry g);
const char* profile_coordinate_column(LayerGeometry g);          // "z" or "r"
const char* profile_coordinate_over_d_column(LayerGeometry g);   // "z_over_d" or "r_over_d"
// A quantity's column in a profile, and the column of its standard error.
Column quantity_column(Quantity q);
Column quantity_error_column(Quantity q);

inline constexpr const char* profile_format_key = "profile_format";  // the metadata line naming the format
inline constexpr const char* profile_format_tag = "ngf-profile 1";
// the layer columns' names (for tools that read profiles and PDE outputs alike, by name)
inline constexpr const char* profile_z_column = "z";
inline constexpr const char* profile_flags_column = "flags";
inline constexpr const char* profile_z_over_d_column = "z_over_d";
// the flags column: why a layer is left out of the comparisons (0: it is not)
enum LayerFlag : unsigned {
  flag_wall = 1,    // centre within the wall exclusion of either wall
  flag_strain = 2,  // accumulated strain over the sampling window below the minimum
  flag_grains = 4,  // too few grains (mean count of grains touching the layer)
};

// The grain size d in I = shear rate d / sqrt(P/rho_s) (and in the PDE) and in g d/dv: the flow's mean
// diameter d_m, or each layer's own cross-section-weighted mean (mean_diameter, ~3.5 % above d_m in
// our flows). paper: the paper's, d_m in I ("the (mean) particle size d"; the material's "mean diameter
// d = 0.0008 m") and the layer's in g d/dv ("for added precision, here we evaluate d as the layer-wise
// mean particle size", for F(Phi)); flow: d_m in both; layer: the layer's in both. Recorded in the
// metadata line grain_size; a profile without it used the layer's.
enum class GrainSize { paper, flow, layer };
inline constexpr const char* grain_size_key = "grain_size";
const char* to_string(GrainSize g);  // "paper (d_m in I, mean_diameter in g d/dv)", "flow (d_m)", "layer (mean_diameter)"
inline bool layer_d_in_inertial_number(GrainSize g) { return g == GrainSize::layer; }
inline bool layer_d_in_fluidity(GrainSize g) { return g != GrainSize::flow; }
// the d a layer's quantity uses: its own mean diameter where it has one (a layer with no grains has
// 0), else the flow's d_m
inline double grain_diameter(bool use_layer_d, double layer_mean_d, double d_m) {
  return use_layer_d && layer_mean_d > 0 ? layer_mean_d : d_m;
}

// The layer columns of a profile table (the writer's side): layer index, height (m), z/d, flags, then
// each quantity and its standard error.
struct ProfileColumns {
  LayerGeometry geometry = LayerGeometry::planar;  // the columns' names
  std::vector<double> layer, z, z_over_d, flags;   // shells: z the radius, z_over_d r/d
  std::array<std::vector<double>, quantity_count> value, error;
};
void set_profile_columns(Table& t, ProfileColumns c);

// The window's halves compared, per quantity (ngf-average's steadiness check): the layers whose shift
// between the halves is resolved (> 3 sigma) of those compared, how many noise alone gives, the mean
// shift (ln for rates), the largest in sigma and where. A metadata line each, steadiness_QUANTITY for the
// unflagged layers and steadiness_creeping_QUANTITY for those flagged only for their strain.
struct SteadinessEntry {
  std::size_t resolved = 0, layers = 0;
  double expected_by_chance = 0, mean_shift = 0, max_sigma = 0, z_over_d_at_max = 0;
};
std::string steadiness_key(Quantity q, bool creeping);
// the equilibrium check's lines of a stress component ("zz", "xz"): equilibrium_COMPONENT_FIELD
std::string equilibrium_key(const std::string& component, const std::string& field);
std::string steadiness_text(const SteadinessEntry& e);

// A profile as read back: typed columns and the metadata the readers need.
class ProfileFile {
 public:
  Table table;  // the metadata and rows (for messages: table.where(row))
  std::size_t rows() const { return table.rows(); }
  const std::string& source() const { return table.source; }
  // the columns; each throws InputError naming the file if the profile lacks it (a profile made by
  // hand, or cut down, needs only the columns its reader uses, in any order)
  const std::vector<double>& layer() const { return at(layer_col_, "layer"); }
  // the layers' coordinate: z (planar), or the shells' radius r from the axis
  const std::vector<double>& z() const { return at(z_col_, profile_coordinate_column(geometry_)); }
  const std::vector<double>& flags() const { return at(flags_col_, profile_flags_column); }
  const std::vector<double>& z_over_d() const { return at(z_over_d_col_, profile_coordinate_over_d_column(geometry_)); }
  const std::vector<double>& value(Quantity q) const { return at(value_col_[q], quantity_info_for(geometry_)[q].name); }
  const std::vector<double>& error(Quantity q) const { return at(error_col_[q], quantity_info_for(geometry_)[q].name, "_se"); }
  LayerGeometry geometry() const { return geometry_; }  // the metadata's key::geometry
  std::string flow() const;        // the metadata's flow name, else the file name
  FlowFamily family() const;       // the metadata's family (family_other if none)
  double d() const;                // d_m: the flow's mean diameter, m
  double rho_s() const;            // rho_s_kg_per_m3
  double layer_width() const;      // layer_width_m
  // the averaged window in d/V0 (core/material.hpp: V0 from kn, kappa, d and rho_s of the metadata)
  double window_d_over_V0() const;
  std::string equilibrium() const; // equilibrium_pass: yes, no, or "not checked"
  // the steadiness line of a quantity (none: the profile has none, made before the check or without it);
  // throws InputError naming the file for a line that is not one
  std::optional<SteadinessEntry> steadiness(Quantity q, bool creeping) const;
  // the RMS relative deviation of a stress component from its balance (none: not checked)
  std::optional<double> equilibrium_rms_rel(const std::string& component) const;
  GrainSize grain_size() const { return grain_size_; }  // the d the profile's I and g d/dv were computed with
  double inertial_diameter(std::size_t row) const;  // that d in a layer's I (and the PDE's), m
  double fluidity_diameter(std::size_t row) const;  // that d in a layer's g d/dv (and F(Phi) dv/d), m
  // Re-expresses I and g d/dv (values and errors, each proportional to its d) with another grain size.
  void use_grain_size(GrainSize g);

 private:
  friend ProfileFile read_profile(Table table);
  const std::vector<double>& at(int col, const char* name, const char* suffix = "") const;
  int layer_col_ = -1, z_col_ = -1, flags_col_ = -1, z_over_d_col_ = -1;
  GrainSize grain_size_ = GrainSize::layer;  // read once from the metadata (the diameters run per row)
  LayerGeometry geometry_ = LayerGeometry::planar;
  std::array<int, quantity_count> value_col_{}, error_col_{};
};

// The profiles of one fit or comparison are all 2-D or all 3-D: an area fraction and a volume fraction
// on one F(Phi) axis mean nothing. Throws InputError naming the first profile that differs.
void require_one_dimension(const std::vector<ProfileFile>& profiles);
// A tool whose model is planar (the PDE in z, the comparisons, the stopping height) refuses a profile of
// cylindrical shells: throws InputError naming the file and what cannot be done (job).
void require_planar(const ProfileFile& p, const std::string& job);

// Reads an ngf-average profile (path or "-"); throws InputError naming the file if it is not one
// (no profile_format line, or another version).
ProfileFile read_profile(const std::string& path);
ProfileFile read_profile(ByteSource& src);
ProfileFile read_profile(Table table);  // a table already read

}  // namespace ngf::io

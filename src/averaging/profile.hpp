#pragma once
// Steady profiles from per-frame layer data (Zhang & Kamrin, supplement "The averaging method"):
// each layer's instantaneous values averaged arithmetically over the selected frames, derived fields
// (P, tau, mu, shear rate, I, g, g d/dv) computed from the averages, and standard errors from block
// averaging (a delete-one-block jackknife, so derived fields get theirs from the same blocks).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "io/layer_reader.hpp"

namespace ngf::averaging {

enum class MeanVelocity {
  interpolated,  // the paper: about the instantaneous layer means interpolated to each grain (ngf-bin's T)
  time_average,  // about the time-averaged layer mean (includes the layer's own temporal fluctuation)
  layer,         // about the instantaneous mean of the grain's own layer (no interpolation)
};
MeanVelocity parse_mean_velocity(const std::string& s);
const char* to_string(MeanVelocity m);

enum LayerFlag : unsigned {
  flag_wall = 1,    // centre within the wall exclusion of either wall
  flag_strain = 2,  // accumulated strain over the sampling window below the minimum
  flag_grains = 4,  // too few grains (mean count of grains touching the layer)
};

// The fields of a profile, each with a value and a standard error per layer.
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
extern const std::array<QuantityInfo, quantity_count> quantity_info;

struct ProfileSettings {
  double d = 0;                       // m, the flow's mean diameter (z/d, band widths)
  double rho_s = 0;                   // kg/m^3
  double phi_band_d = 2;              // Phi smoothed over +- this many d
  double gradient_half_width_d = 1;   // shear rate: central differences over +- this many d
  double wall_exclusion_d = 4;
  double min_strain = 25;
  double min_grains = 10;
  MeanVelocity mean_velocity = MeanVelocity::interpolated;
  std::size_t block_frames = 0;       // 0: chosen from the data
};

struct Profile {
  // per output layer (the layers whose centres lie between the walls)
  std::vector<int> layer;              // index in the input grid
  std::vector<double> height;          // m above the bottom wall surface (time average)
  std::vector<unsigned> flags;
  std::array<std::vector<double>, quantity_count> value, error;  // error: standard error
  // the sampling
  std::size_t frames_used = 0, first_frame = 0;  // input frame indices [first_frame, first_frame + frames_used)
  std::size_t block_length = 1, blocks = 0;
  bool block_length_settled = false;
  std::string block_length_reason;
  double window_s = 0;                 // sampled duration (frames x mean interval)
  double gap_m = 0;                    // mean distance between the wall surfaces
  double gap_se_m = 0;
  int gradient_half_layers = 1;        // stencil half width in layers
  double layer_width = 0;
  ProfileSettings settings;
};

// Averages frames [first, last) of s. Throws InputError for empty selections, layers with P <= 0
// that have grains, and fields the chosen options need but the input lacks.
Profile compute_profile(const io::LayerSeries& s, std::size_t first, std::size_t last, const ProfileSettings& ps);

}  // namespace ngf::averaging

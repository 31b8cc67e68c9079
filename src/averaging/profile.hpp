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
#include "io/profile_format.hpp"

namespace ngf::averaging {

enum class MeanVelocity {
  interpolated,  // the paper: about the instantaneous layer means interpolated to each grain (ngf-bin's T)
  time_average,  // about the time-averaged layer mean (includes the layer's own temporal fluctuation)
  layer,         // about the instantaneous mean of the grain's own layer (no interpolation)
};
const char* to_string(MeanVelocity m);

// The wall surface heights are measured from (and the wall exclusion counted from): the mean z + R of
// the bottom wall's grains and z - R of the top wall's (as before), or the faces the flowing grains
// touch (ngf-bin's wall_*_face_z: the grains within one diameter of the wall's edge).
enum class WallSurface { mean, face };
const char* to_string(WallSurface w);

using io::LayerFlag;  // the profile's layer flags (io/profile_format.hpp)
using enum io::LayerFlag;

// The fields of a profile, each with a value and a standard error per layer.
// the profile's quantities (io/profile_format.hpp), under the averaging's names
using io::Quantity;
using enum io::Quantity;
using io::QuantityInfo;
using io::quantity_info;

struct ProfileSettings {
  double d = 0;                       // m, the flow's mean diameter (z/d, band widths)
  double rho_s = 0;                   // kg/m^3
  double phi_band_d = 2;              // Phi smoothed over +- this many d
  double gradient_half_width_d = 1;   // shear rate: central differences over +- this many d
  double wall_exclusion_d = 4;
  // a free top (the layer data's top_boundary): layers within this many d below the mean free surface,
  // and all above it, carry the wall flag (the half-density surface; its grains saltate and the layer
  // there is not dense)
  double surface_exclusion_d = 1;
  double min_strain = 25;
  double min_grains = 10;
  MeanVelocity mean_velocity = MeanVelocity::interpolated;
  std::size_t block_frames = 0;       // 0: chosen from the data
  io::GrainSize grain_size = io::GrainSize::paper;
  WallSurface wall_surface = WallSurface::mean;  // where heights and the wall exclusion start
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
  double gap_m = 0;                    // mean distance between the wall surfaces (free top: to the box top)
  bool free_surface = false;           // the top is a free surface (no top wall)
  double surface_m = 0, surface_sd_m = 0;  // free top: the surface's mean height above the base, its SD over frames
  double gap_se_m = 0;
  int gradient_half_layers = 1;        // stencil half width in layers
  double layer_width = 0;
  // the layer data's geometry (io::LayerSeries::geometry); cylindrical shells: the heights are above the
  // inner cylinder's surface, whose mean radius is radius_offset_m, and the shear rate is |r d omega/dr|
  io::LayerGeometry geometry = io::LayerGeometry::planar;
  double radius_offset_m = 0;
  double radius(std::size_t j) const { return radius_offset_m + height[j]; }  // shells: from the axis, m
  ProfileSettings settings;
};

// Averages frames [first, last) of s. Throws InputError for empty selections, layers with P <= 0
// that have grains, and fields the chosen options need but the input lacks.
Profile compute_profile(const io::LayerSeries& s, std::size_t first, std::size_t last, const ProfileSettings& ps);

}  // namespace ngf::averaging

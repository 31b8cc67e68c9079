#pragma once
// The keys of the flow's metadata as they travel through the files (the deck's meta.FLOW.txt, the layer
// data's attributes, the profiles' and PDE outputs' headers): their one owner. Code reads and writes
// them by these names, never as literals (scripts/check-contracts.sh). A key named for its SI unit is
// written in lj's units in an lj run (core/units.hpp, io::Header).
namespace ngf::io::key {

// the flow
inline constexpr const char* flow = "flow";
inline constexpr const char* family = "family";
inline constexpr const char* top_bc = "top_bc";
inline constexpr const char* top_boundary = "top_boundary";  // set by ngf-bin when the top is a free surface
// ngf-average's profile of a free-surface flow: the surface's mean height above the base and its SD over frames
inline constexpr const char* free_surface_m = "free_surface_m";
inline constexpr const char* free_surface_sd_m = "free_surface_sd_m";
inline constexpr const char* scale = "scale";
inline constexpr const char* kappa = "kappa";
inline constexpr const char* theta_deg = "theta_deg";  // the incline's (or chute's) angle
inline constexpr const char* kn_N_per_m = "kn_N_per_m";
inline constexpr const char* averaged_window_s = "averaged_window_s";  // ngf-average: the sampled window
inline constexpr const char* averaged_last_timestep = "averaged_last_timestep";  // ngf-average: its last frame's timestep
inline constexpr const char* units = "units";  // "lj"; absent: SI
inline constexpr const char* dimension = "dimension";
// the run's record (the deck's metadata.lmp): its dump's spacing and frames, its flowing grains, its LAMMPS
inline constexpr const char* dump_interval_steps = "dump_interval_steps";
inline constexpr const char* frames = "frames";
inline constexpr const char* n_grains_flow = "n_grains_flow";
inline constexpr const char* lammps_version = "lammps_version";  // "2": disks in a plane (LAMMPS dimension 2); absent: 3
// the material and the forcing
inline constexpr const char* d_m = "d_m";
inline constexpr const char* rho_s_kg_per_m3 = "rho_s_kg_per_m3";
inline constexpr const char* P_wall_Pa = "P_wall_Pa";
inline constexpr const char* V_wall_m_per_s = "V_wall_m_per_s";
inline constexpr const char* gravity_m_per_s2 = "gravity_m_per_s2";
inline constexpr const char* gravity_dump_frame_m_per_s2 = "gravity_dump_frame_m_per_s2";
inline constexpr const char* dt_s = "dt_s";
// where ngf-bin took rho_s, d and dt from, and what the dump's own columns said of them
inline constexpr const char* rho_s_source = "rho_s_source";
inline constexpr const char* d_source = "d_source";
inline constexpr const char* dt_source = "dt_source";
// the grains' classes
inline constexpr const char* flow_types = "flow_types";
inline constexpr const char* bottom_wall_types = "bottom_wall_types";
inline constexpr const char* top_wall_types = "top_wall_types";
// the binning
inline constexpr const char* geometry = "geometry";  // io::geometry_cylindrical; absent: planar layers
inline constexpr const char* axis_x_m = "axis_x_m";  // cylindrical shells: the axis' position in the layers' x-y plane
inline constexpr const char* axis_y_m = "axis_y_m";
inline constexpr const char* grid_r_min_m = "grid_r_min_m";  // cylindrical shells: the first shell's inner radius
// a profile of shells: the inner cylinder's surface radius (height 0 of the wall exclusion), and the torque per
// unit length on each cylinder from the balance r^2 sigma_rt = C, 2 pi C (N m/m)
inline constexpr const char* inner_wall_r_m = "inner_wall_r_m";
inline constexpr const char* torque_per_length_N = "torque_per_length_N";
// in.annulus: the inner cylinder's face speed in V0 (core/material.hpp)
inline constexpr const char* inner_surface_speed_V0 = "inner_surface_speed_V0";
inline constexpr const char* length_z_m = "length_z_m";  // in.annulus: the periodic length along the axis
inline constexpr const char* layer_width_m = "layer_width_m";
inline constexpr const char* layer_width_d = "layer_width_d";
inline constexpr const char* n_layers = "n_layers";
inline constexpr const char* weighting = "weighting";
inline constexpr const char* grid_origin = "grid_origin";
inline constexpr const char* gradient_axis = "gradient_axis";
inline constexpr const char* box_x_m = "box_x_m";
inline constexpr const char* box_y_m = "box_y_m";
inline constexpr const char* box_z_lo_m = "box_z_lo_m";
inline constexpr const char* box_z_hi_m = "box_z_hi_m";

}  // namespace ngf::io::key

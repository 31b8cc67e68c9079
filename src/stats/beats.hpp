#pragma once
// The rule fixed before the data for "a model beats a baseline" (the three-g comparison's PDE against the
// local solution and a straight line, NGF's h_stop against the local rheology's, a steady incline's g):
// its RMS residual is below the baseline's divided by the factor, 2.
namespace ngf::stats {

inline constexpr double beat_factor = 2;
inline bool beats(double rms_model, double rms_baseline, double factor = beat_factor) { return factor * rms_model < rms_baseline; }

}  // namespace ngf::stats

#pragma once
// The stopping height of a layer on a rough incline from NGF's dynamical form (Kamrin & Henann, Soft
// Matter 2015, as this project reads it; issue 32): near arrest g is small, the g^2 term drops, and
// on an incline mu = tan(theta) is uniform, so the linearised equation is
//   t0 dg/dt = A^2 d^2 g'' + c(mu) g,   c(mu) = delta_mu (mu - mu_s)/(mu_2 - mu)   (linear law: mu - mu_s),
// with g = 0 at the rough base (z = 0: the base does not fluidise the layer; with a zero-flux base the
// slowest mode is uniform and no thickness dependence is left). At the free surface (z = H) either zero
// fluidity flux, g'(H) = 0 (the slowest mode sin(pi z/(2H)), a quarter wave: NGF's free-surface condition
// since Henann & Kamrin 2013 and Kamrin & Henann's on the incline, whose H_stop is the q = 1/2 formula
// below), or g(H) = 0 (sin(pi z/H), a half wave, shown beside it: it doubles H_stop). The mode
// grows when c(mu) > A^2 d^2 k^2, so a layer thinner than
//   H_stop = q pi A d / sqrt(c(mu)),   q = 1/2 (zero flux) or 1 (zero fluidity)
// comes to rest. The local rheology (A = 0) has no thickness dependence: theta_stop = atan(mu_s).
#include "rheology/laws.hpp"

namespace ngf::pde {

enum class SurfaceCondition { zero_flux, zero_fluidity };
const char* to_string(SurfaceCondition c);  // "zero_flux" / "zero_fluidity"

// c(mu) of the linearised equation (1/1; <= 0 at or below mu_s, +inf at or above mu_2).
double stopping_rate(const rheology::MuI& mu_law, double mu);

// H_stop (m) at friction mu = tan(theta): +inf for mu <= mu_s, 0 for mu >= mu_2.
double stopping_height(const rheology::MuI& mu_law, double A, double d, double mu, SurfaceCondition surface);

// The inverse: the mu = tan(theta_stop) at which a layer of thickness H (m) stops (mu_s for H -> inf).
double stopping_friction(const rheology::MuI& mu_law, double A, double d, double H, SurfaceCondition surface);
// theta_stop(H) in degrees, H in grain diameters: atan of the friction at which the layer stops
double stopping_angle_deg(const rheology::MuI& mu_law, double A, double H_d, SurfaceCondition surface);
// both surface conditions, the one fixed before the data first
inline constexpr SurfaceCondition surface_conditions[2] = {SurfaceCondition::zero_flux, SurfaceCondition::zero_fluidity};

// The slowest growth rate of the linearised problem on [0, H] discretised as the PDE solver does
// (second differences on n intervals, g = 0 at z = 0; at z = H a mirror node, or g = 0): the largest
// eigenvalue of A^2 d^2 D2 + c(mu) (in 1/1: t0 = 1). Positive: the layer flows; negative: it stops.
double slowest_growth_rate(const rheology::MuI& mu_law, double A, double d, double mu, double H, int n,
                           SurfaceCondition surface);

}  // namespace ngf::pde

#pragma once
// The data points of the fits (ngf-fit) and of the cross-validated F (ngf-compare): per flow its
// unflagged layers, and for homogeneous planar flows one bulk point; the F(Phi) collapse takes the bulk
// point of a planar flow and every layer of the others.
#include <string>
#include <vector>

#include "io/flow_family.hpp"
#include "io/header.hpp"
#include "io/profile_format.hpp"
#include "rheology/nlfit.hpp"

namespace ngf::rheology {

// One data point: a layer, or the bulk of a homogeneous planar flow.
struct Point {
  double phi, phi_se, gn, gn_se, mu, mu_se, I, I_se;
  double dv, P, tau, gdot, g, d, rho_s;  // d: the d of g d/dv (the profile's fluidity_diameter)
  io::FlowFamily family;
  int flow;
};


struct Flow {
  std::string name, source, equilibrium;  // equilibrium: the profile's equilibrium_pass
  io::FlowFamily family = io::family_other;
  std::vector<Point> layers;  // unflagged
  Point bulk{};               // the flow's mean (homogeneous planar flows: over every non-wall layer)
  std::size_t bulk_layers = 0;  // layers in that mean
};

// A profile's points; index numbers the flow. Throws InputError naming the row for a non-finite value,
// dv <= 0 or P <= 0 in an unflagged layer.
Flow flow_points(const io::ProfileFile& profile, int index);

// The points of the F(Phi) collapse: planar flows' bulk points, the other flows' layers.
std::vector<Point> collapse_points(const std::vector<Flow>& flows);
// Phi (with its error as x error) against g d/dv (with its error) for the hyperbola fit.
Dataset collapse_dataset(const std::vector<Point>& points);

}  // namespace ngf::rheology

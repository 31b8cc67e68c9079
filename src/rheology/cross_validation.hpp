#pragma once
// F(Phi) out of sample (issue 15): the hyperbola fitted as ngf-fit fits it (both branches, intrinsic
// scatter, the data choose the branch), from the paper's start, on every flow but those left out;
// ngf-compare predicts g d/dv of the left-out layers with it, a family at a time or a flow at a time.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rheology/laws.hpp"
#include "rheology/points.hpp"

namespace ngf::rheology {

// F fitted on the flows leave_out(i) does not name; nullopt when that fit fails (its reason appended
// to notes as a Markdown list item).
std::optional<Hyperbola> fit_F_without(const std::vector<Flow>& flows, const std::function<bool(std::size_t)>& leave_out,
                                       std::string& notes);

}  // namespace ngf::rheology

#include "rheology/cross_validation.hpp"

#include <cmath>

#include "core/error.hpp"

namespace ngf::rheology {

std::optional<Hyperbola> fit_F_without(const std::vector<Flow>& flows, const std::function<bool(std::size_t)>& leave_out,
                                       std::string& notes) {
  const std::vector<double> start{paper_hyperbola.F0, paper_hyperbola.phi_star, paper_hyperbola.w, paper_hyperbola.c};
  std::vector<Flow> keep;
  for (std::size_t i = 0; i < flows.size(); ++i)
    if (!leave_out(i)) keep.push_back(flows[i]);
  try {
    const auto hb = fit_hyperbola_branches(collapse_dataset(collapse_points(keep)), start, true, true);
    const auto* b = hb.best();
    return Hyperbola{b->fit.r.p[0], b->fit.r.p[1], std::abs(b->fit.r.p[2]), b->fit.r.p[3], b->sign};
  } catch (const core::Error& e) {
    notes += std::string("- ") + e.what() + "\n";
    return std::nullopt;
  }
}

}  // namespace ngf::rheology

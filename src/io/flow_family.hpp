#pragma once
// The flow families of flows.tsv, as small codes for tables and plots: 0 planar, 1 gravity, 2 chute,
// 3 anything else.
#include <string>

namespace ngf::io {

enum FlowFamily : int { family_planar, family_gravity, family_chute, family_other };
FlowFamily parse_family(const std::string& name);
const char* family_name(int code);

}  // namespace ngf::io

#include "io/flow_family.hpp"

namespace ngf::io {

FlowFamily parse_family(const std::string& name) {
  if (name == "planar") return family_planar;
  if (name == "gravity") return family_gravity;
  if (name == "chute") return family_chute;
  return family_other;
}

const char* family_name(int code) {
  static const char* names[] = {"planar", "gravity", "chute", "other"};
  return names[code >= 0 && code < 4 ? code : 3];
}

}  // namespace ngf::io

#pragma once
// Numbers as text for headers, reports and messages.
#include <charconv>
#include <cstdio>
#include <string>

namespace ngf::core {

// Shortest text that reads back to the same double.
inline std::string shortest(double x) {
  char b[32];
  return std::string(b, std::to_chars(b, b + sizeof b, x).ptr);
}

// printf-style formatting of one number, for reports ("%.3f").
inline std::string format(const char* spec, double x) {
  char b[64];
  std::snprintf(b, sizeof b, spec, x);
  return b;
}

// words joined with a separator ("a,b,c")
template <class Words>
std::string joined(const Words& words, const char* sep = ",") {
  std::string s;
  for (const auto& w : words) s += (s.empty() ? "" : sep) + std::string(w);
  return s;
}

}  // namespace ngf::core

#include "core/units.hpp"

#include <array>
#include <utility>

namespace ngf::core {

namespace {
// SI symbol -> lj, for unit labels
constexpr std::array<std::pair<std::string_view, std::string_view>, 6> kSymbols{{
    {"kg", "mass"}, {"Pa", "epsilon/sigma^3"}, {"N", "epsilon/sigma"}, {"J", "epsilon"}, {"m", "sigma"}, {"s", "tau"}}};
// key suffixes, longest first: SI -> lj
constexpr std::array<std::pair<std::string_view, std::string_view>, 9> kSuffixes{{
    {"_kg_per_m3", "_mass_per_sigma3"},
    {"_m_per_s2", "_sigma_per_tau2"},
    {"_m_per_s", "_sigma_per_tau"},
    {"_N_per_m", "_epsilon_per_sigma2"},
    {"_per_s", "_per_tau"},
    {"_Pa", "_epsilon_per_sigma3"},
    {"_kg", "_mass"},
    {"_m", "_sigma"},
    {"_s", "_tau"},
}};
bool ends_with(std::string_view s, std::string_view suf) {
  return s.size() > suf.size() && s.substr(s.size() - suf.size()) == suf;
}
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
}  // namespace

std::string unit_label(std::string_view si, Units u) {
  if (u == Units::si) return std::string(si);
  std::string out;
  std::size_t i = 0;
  while (i < si.size()) {
    if (!is_letter(si[i])) {
      out += si[i++];
      continue;
    }
    std::size_t j = i;
    while (j < si.size() && is_letter(si[j])) ++j;
    const std::string_view word = si.substr(i, j - i);
    std::string_view lj = word;
    for (const auto& [s, l] : kSymbols)
      if (word == s) lj = l;
    out += lj;
    i = j;
  }
  return out;
}

std::string key_in_units(const std::string& key, Units u) {
  if (u == Units::si || ends_with(key, "mu_s") || key == "mu_s") return key;  // a friction coefficient, not seconds: not param, not key
  for (const auto& [si, lj] : kSuffixes)
    if (ends_with(key, si)) return key.substr(0, key.size() - si.size()) + std::string(lj);
  return key;
}

std::string canonical_key(const std::string& key) {
  for (const auto& [si, lj] : kSuffixes)
    if (ends_with(key, lj)) return key.substr(0, key.size() - lj.size()) + std::string(si);
  return key;
}

}  // namespace ngf::core

#pragma once
// The one number parser. Every number the project reads from text (dump rows and headers, tables,
// parameter files, metadata, attributes, option values) goes through here, with one rule: a number is
// the whole field, in C locale notation, and finite ("nan" and "inf" are refused: a silent NaN is a
// wrong answer). Blanks (space, tab, CR) around a field are the caller's to strip or to refuse; the
// *_field functions strip them. scan_number is the in-place form for the row loops.
#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <system_error>

namespace ngf::core {

// A finite number at p (no leading blanks); the end of it, or nullptr if there is none. The caller
// checks what follows (a separator or the end of the field).
inline const char* scan_number(const char* p, const char* e, double& x) {
  const auto r = fast_float::from_chars(p, e, x);
  if (r.ec != std::errc() || !std::isfinite(x)) return nullptr;
  return r.ptr;
}

// A decimal integer at p (no leading blanks, optional '-'); the end of it, or nullptr.
template <class Int>
inline const char* scan_integer(const char* p, const char* e, Int& x) {
  const auto r = std::from_chars(p, e, x);
  if (r.ec != std::errc()) return nullptr;
  return r.ptr;
}

// The whole of s is one finite number (integer) with nothing around it.
inline std::optional<double> to_number(std::string_view s) {
  double x;
  const char* end = scan_number(s.data(), s.data() + s.size(), x);
  if (!end || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return x;
}
template <class Int = std::int64_t>
inline std::optional<Int> to_integer(std::string_view s) {
  Int x;
  const char* end = scan_integer(s.data(), s.data() + s.size(), x);
  if (!end || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return x;
}

inline std::string_view strip_blanks(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}
// As to_number / to_integer, blanks around the field allowed.
inline std::optional<double> number_field(std::string_view s) { return to_number(strip_blanks(s)); }
template <class Int = std::int64_t>
inline std::optional<Int> integer_field(std::string_view s) {
  return to_integer<Int>(strip_blanks(s));
}

}  // namespace ngf::core

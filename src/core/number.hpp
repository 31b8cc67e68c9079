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
#include <cstring>
#include <optional>
#include <string_view>
#include <system_error>

namespace ngf::core {

namespace detail {
inline bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
inline bool is_digit(char c) { return static_cast<unsigned>(c - '0') < 10; }

// Eight bytes at once (SWAR): whether all are digits.
inline std::uint64_t load8(const char* s) {
  std::uint64_t v;
  std::memcpy(&v, s, 8);
  return v;
}
inline bool eight_digits(std::uint64_t v) {
  return !(((v + 0x4646464646464646) | (v - 0x3030303030303030)) & 0x8080808080808080);
}
// Digits from s on, into m (m may wrap past 19 digits: the caller counts them); the end of them. One
// at a time: the fields this path takes have few (eight at a time cost more than they saved on ours).
inline const char* accumulate_digits(const char* s, const char* e, std::uint64_t& m) {
  while (s < e && is_digit(*s)) m = m * 10 + static_cast<unsigned>(*s++ - '0');
  return s;
}
// For check_number, whose fields may have 17 or 20 digits.
inline const char* skip_digits(const char* s, const char* e) {
  while (e - s >= 8 && eight_digits(load8(s))) s += 8;
  while (s < e && is_digit(*s)) ++s;
  return s;
}

// Clinger's fast path, for the plain decimals a dump is mostly made of ([-]digits[.digits][e[+-]digits],
// at most 19 digits, then a separator or the end): when the digits m < 2^53 and the power of ten
// |q| <= 22, m and 10^|q| are exact doubles and one IEEE multiply or divide rounds m*10^q correctly,
// the same double fast_float gives (tests/unit: Number.*), in a third of its time on our dumps. Anything
// else is nullptr, and scan_number hands the field to fast_float; long is set when the reason was the
// number of digits (a column written with more is not worth the fast path's scan again).
inline const char* scan_plain_decimal(const char* p, const char* e, double& x, bool& long_digits) {
  static constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                      1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const char* s = p;
  const bool negative = s < e && *s == '-';
  if (negative) ++s;
  std::uint64_t m = 0;
  int digits = 0, q = 0;
  const char* d = s;
  s = accumulate_digits(s, e, m);
  digits = static_cast<int>(s - d);  // leading zeros included: at worst a needless fallback
  if (digits == 0) return nullptr;
  if (s < e && *s == '.') {
    const char* f = ++s;
    s = accumulate_digits(s, e, m);
    if (s == f) return nullptr;  // "1." and the like: fast_float's
    q = -static_cast<int>(s - f);
    digits += static_cast<int>(s - f);
  }
  long_digits = digits > 19;
  if (long_digits) return nullptr;  // m may have wrapped
  if (s < e && (*s == 'e' || *s == 'E')) {
    ++s;
    const bool down = s < e && *s == '-';
    if (s < e && (*s == '-' || *s == '+')) ++s;
    const char* x0 = s;
    int ex = 0;
    while (s < e && static_cast<unsigned>(*s - '0') < 10 && s - x0 < 4) ex = ex * 10 + (*s++ - '0');
    if (s == x0 || (s < e && static_cast<unsigned>(*s - '0') < 10)) return nullptr;
    q += down ? -ex : ex;
  }
  if (s < e && !is_separator(*s)) return nullptr;
  long_digits = m > (std::uint64_t{1} << 53);
  if (long_digits || q < -22 || q > 22) return nullptr;
  double v = static_cast<double>(m);
  v = q < 0 ? v / kPow10[-q] : v * kPow10[q];
  x = negative ? -v : v;
  return s;
}
}  // namespace detail

// What a row loop learns about a column's numbers: whether the fast path is worth trying (a column
// written with 17 digits goes to fast_float at once, not after a failed fast scan each time).
struct ColumnHint {
  bool try_plain = true;
};

// A finite number at p (no leading blanks); the end of it, or nullptr if there is none. The caller
// checks what follows (a separator or the end of the field).
inline const char* scan_number(const char* p, const char* e, double& x, ColumnHint& hint) {
  if (hint.try_plain) {
    bool long_digits = false;
    if (const char* q = detail::scan_plain_decimal(p, e, x, long_digits)) return q;
    hint.try_plain = !long_digits;
  }
  const auto r = fast_float::from_chars(p, e, x);
  if (r.ec != std::errc() || !std::isfinite(x)) return nullptr;
  return r.ptr;
}
inline const char* scan_number(const char* p, const char* e, double& x) {
  ColumnHint hint;
  return scan_number(p, e, x, hint);
}

// As scan_number, for a field whose value is not needed: that it is a finite number is checked, its
// value not computed. A plain decimal ([-]digits[.digits][e[+-]digits], then a separator or the end)
// whose magnitude stays below 10^300 is finite however many digits it has; anything else is parsed.
inline const char* check_number(const char* p, const char* e, ColumnHint& hint) {
  const char* s = p;
  if (s < e && *s == '-') ++s;
  const char* d = s;
  s = detail::skip_digits(s, e);
  const long int_digits = s - d;
  bool plain = int_digits > 0;
  if (plain && s < e && *s == '.') {
    const char* f = ++s;
    s = detail::skip_digits(s, e);
    plain = s > f;
  }
  long ex = 0;
  if (plain && s < e && (*s == 'e' || *s == 'E')) {
    ++s;
    const bool down = s < e && *s == '-';
    if (s < e && (*s == '-' || *s == '+')) ++s;
    const char* x0 = s;
    while (s < e && static_cast<unsigned>(*s - '0') < 10 && s - x0 < 4) ex = ex * 10 + (*s++ - '0');
    plain = s > x0 && !(s < e && static_cast<unsigned>(*s - '0') < 10);
    if (down) ex = -ex;
  }
  if (plain && (s == e || detail::is_separator(*s)) && int_digits + ex < 300 && ex > -300) return s;
  double x;
  return scan_number(p, e, x, hint);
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

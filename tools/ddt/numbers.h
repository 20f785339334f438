// Numbers in the ddt program's text files and options: decimal only, read exactly as written
// (correctly rounded), with every problem named. A hexadecimal float, a number that overflows or
// underflows a double, and trailing text are refused rather than read as something else: `0x10` is
// not 16, and `1e-400` is not 0.
#ifndef DDT_TOOL_NUMBERS_H
#define DDT_TOOL_NUMBERS_H

#include "errors.h"

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace ddt {

enum class Number_status { ok, malformed, not_finite, overflow, underflow };

namespace internal {

inline bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i])
      return false;
  return true;
}

inline std::size_t skip_digits(std::string_view s, std::size_t i) {
  while (i < s.size() && s[i] >= '0' && s[i] <= '9')
    ++i;
  return i;
}

// [+-] (digits [. digits] | . digits) [(e|E) [+-] digits], nothing else.
inline bool is_decimal_literal(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-'))
    ++i;
  const std::size_t integer_end = skip_digits(s, i);
  bool digits = integer_end > i;
  i = integer_end;
  if (i < s.size() && s[i] == '.') {
    const std::size_t fraction_end = skip_digits(s, i + 1);
    digits = digits || fraction_end > i + 1;
    i = fraction_end;
  }
  if (!digits)
    return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-'))
      ++i;
    const std::size_t exponent_end = skip_digits(s, i);
    if (exponent_end == i)
      return false;
    i = exponent_end;
  }
  return i == s.size();
}

inline bool is_non_finite_word(std::string_view s) {
  if (!s.empty() && (s[0] == '+' || s[0] == '-'))
    s.remove_prefix(1);
  return equals_ignoring_case(s, "nan") || equals_ignoring_case(s, "inf") ||
         equals_ignoring_case(s, "infinity");
}

} // namespace internal

/// Reads all of `text` as a decimal number into `value` (correctly rounded). `value` is set only
/// when the status is `ok`; subnormal results count as underflow (no data of ours lives there).
inline Number_status parse_decimal(std::string_view text, double& value) {
  if (internal::is_non_finite_word(text))
    return Number_status::not_finite;
  if (!internal::is_decimal_literal(text))
    return Number_status::malformed;
  // from_chars takes no '+' sign
  const std::string_view digits = text[0] == '+' ? text.substr(1) : text;
  double x = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), x);
  if (result.ec == std::errc::result_out_of_range) {
    // from_chars leaves x unset; the C library says which way it went
    const double approximate = std::strtod(std::string(digits).c_str(), nullptr);
    return std::fabs(approximate) >= 1 ? Number_status::overflow : Number_status::underflow;
  }
  if (result.ec != std::errc() || result.ptr != digits.data() + digits.size())
    return Number_status::malformed;
  if (std::isinf(x))
    return Number_status::overflow;
  if (x != 0 && std::fabs(x) < DBL_MIN)
    return Number_status::underflow;
  value = x;
  return Number_status::ok;
}

/// True iff `text` is a finite decimal number that a double holds (see parse_decimal).
inline bool parse_double(const std::string& text, double& value) {
  return parse_decimal(text, value) == Number_status::ok;
}

/// What is wrong with `text`, as a phrase for a message: "'0x10' is not a decimal number".
inline std::string number_problem(std::string_view text, Number_status status) {
  const std::string q = quote_input(text);
  switch (status) {
  case Number_status::ok:
    return q + " is a number";
  case Number_status::malformed:
    return text.empty() ? std::string("empty field") : q + " is not a decimal number";
  case Number_status::not_finite:
    return q + " is not a finite number";
  case Number_status::overflow:
    return q + " is too large for a double (above 1.8e308 in magnitude)";
  case Number_status::underflow:
    return q + " is too small for a double (nonzero, below 2.2e-308 in magnitude)";
  }
  return q;
}

/// Reads all of `text` as a non-negative decimal integer no larger than `max`.
inline bool parse_unsigned(std::string_view text, std::uint64_t max, std::uint64_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos)
    return false;
  std::uint64_t x = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), x);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() || x > max)
    return false;
  value = x;
  return true;
}

/// Shortest text that reads back as the same double (`nan` for NaN).
inline std::string format_double(double x) {
  if (std::isnan(x))
    return "nan";
  char buffer[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, x);
    if (std::strtod(buffer, nullptr) == x)
      break;
  }
  return buffer;
}

} // namespace ddt

#endif // DDT_TOOL_NUMBERS_H

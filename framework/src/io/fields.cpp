#include "imanav/io/fields.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace imanav::io {
namespace {

// By character: string_view::find_first_of(" \t") calls memchr on the
// two-character set once per character scanned.
bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view trimBlanks(std::string_view text) {
  std::size_t first = 0, last = text.size();
  while (first < last && isBlank(text[first])) ++first;
  while (last > first && isBlank(text[last - 1])) --last;
  return text.substr(first, last - first);
}

std::string quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out.append("'").append(text).append("'");
  return out;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

int decimalDigitsOf(std::int64_t nanos_per_unit) {
  int digits = 0;
  while (nanos_per_unit > 1 && nanos_per_unit % 10 == 0) {
    nanos_per_unit /= 10;
    ++digits;
  }
  return nanos_per_unit == 1 ? digits : -1;
}

Parsed<Timestamp> timeThroughDouble(std::string_view text, std::int64_t nanos_per_unit) {
  const Parsed<double> number = parseFiniteDouble(text);
  if (!number.value) return {std::nullopt, number.problem};
  const double nanos = *number.value * static_cast<double>(nanos_per_unit);
  if (std::fabs(nanos) >= 9.2e18) return {std::nullopt, quoted(text) + " is out of the int64 nanosecond range"};
  return {static_cast<Timestamp>(std::llround(nanos)), {}};
}

}  // namespace

void splitFields(std::string_view line, Delimiter delimiter, std::vector<std::string_view>& fields) {
  fields.clear();
  if (delimiter == Delimiter::Comma) {
    std::size_t start = 0;
    while (true) {
      const auto comma = line.find(',', start);
      fields.push_back(trimBlanks(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    return;
  }
  const std::size_t n = line.size();
  std::size_t pos = 0;
  while (true) {
    while (pos < n && isBlank(line[pos])) ++pos;
    if (pos == n) break;
    const std::size_t begin = pos;
    while (pos < n && !isBlank(line[pos])) ++pos;
    fields.push_back(line.substr(begin, pos - begin));
  }
}

Parsed<Timestamp> parseDecimalNanos(std::string_view text, std::int64_t nanos_per_unit) {
  const int unit_digits = decimalDigitsOf(nanos_per_unit);
  if (unit_digits < 0 || unit_digits > 9) return {std::nullopt, "internal: time unit is not a power of ten"};
  if (text.empty()) return {std::nullopt, "empty field, expected a time"};
  if (text.find_first_of("eE") != std::string_view::npos) return timeThroughDouble(text, nanos_per_unit);

  std::size_t pos = 0;
  const bool negative = text[0] == '-';
  if (text[0] == '-' || text[0] == '+') pos = 1;
  const std::int64_t whole_limit = (std::numeric_limits<std::int64_t>::max() - nanos_per_unit) / nanos_per_unit;
  std::int64_t whole = 0;
  std::size_t digit_count = 0;
  for (; pos < text.size() && isDigit(text[pos]); ++pos, ++digit_count) {
    const int digit = text[pos] - '0';
    if (whole > (whole_limit - digit) / 10) {
      return {std::nullopt, quoted(text) + " is out of the int64 nanosecond range"};
    }
    whole = whole * 10 + digit;
  }
  std::int64_t fraction = 0;
  int fraction_digits = 0;
  bool round_up = false;
  if (pos < text.size() && text[pos] == '.') {
    for (++pos; pos < text.size() && isDigit(text[pos]); ++pos, ++digit_count) {
      if (fraction_digits < unit_digits) {
        fraction = fraction * 10 + (text[pos] - '0');
      } else if (fraction_digits == unit_digits) {
        round_up = text[pos] >= '5';
      }
      ++fraction_digits;
    }
  }
  if (pos != text.size() || digit_count == 0) {
    const Parsed<double> number = parseFiniteDouble(text);
    return {std::nullopt, number.value ? quoted(text) + " is not a decimal time" : number.problem};
  }
  for (int d = fraction_digits; d < unit_digits; ++d) fraction *= 10;
  const std::int64_t magnitude = whole * nanos_per_unit + fraction + (round_up ? 1 : 0);
  return {negative ? -magnitude : magnitude, {}};
}

void appendDouble(std::string& out, double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("cannot write a NaN or infinite value");
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

void appendFixed(std::string& out, double value, int decimals) {
  if (!std::isfinite(value)) throw std::invalid_argument("cannot write a NaN or infinite value");
  if (decimals < 0 || decimals > 9) throw std::invalid_argument("appendFixed: decimals must be in [0, 9]");
  constexpr std::uint64_t kPow10[] = {1,         10,         100,         1000,         10000,
                                      100000,    1000000,    10000000,    100000000,    1000000000};
  int exponent = 0;
  const double fraction = std::frexp(std::abs(value), &exponent);  // |value| = fraction 2^exponent, fraction in [0.5, 1)
  if (value == 0.0 || exponent <= 33) {
    // |value| = m 2^-s exactly (m < 2^53), so |value| 10^d = m 10^d 2^-s:
    // an integer below 2^83 shifted right by s, rounded half to even.
    const auto mantissa = static_cast<std::uint64_t>(std::ldexp(fraction, 53));
    const int shift = 53 - exponent;
    const unsigned __int128 product = static_cast<unsigned __int128>(mantissa) * kPow10[decimals];
    std::uint64_t scaled = 0;
    if (value != 0.0 && shift < 128) {
      const unsigned __int128 one = 1;
      const unsigned __int128 rest = product & ((one << shift) - 1), half = one << (shift - 1);
      scaled = static_cast<std::uint64_t>(product >> shift);
      if (rest > half || (rest == half && (scaled & 1U) != 0)) ++scaled;
    }
    if (std::signbit(value)) out += '-';
    std::array<char, 24> digits{};
    const std::uint64_t unit = kPow10[decimals];
    out.append(digits.data(), std::to_chars(digits.data(), digits.data() + digits.size(), scaled / unit).ptr);
    if (decimals == 0) return;
    out += '.';
    std::uint64_t rest = scaled % unit;
    const std::size_t at = out.size();
    out.append(static_cast<std::size_t>(decimals), '0');
    for (int k = decimals - 1; k >= 0 && rest != 0; --k, rest /= 10) out[at + static_cast<std::size_t>(k)] = static_cast<char>('0' + rest % 10);
    return;
  }
  std::array<char, 400> buffer{};
  out.append(buffer.data(),
             std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed, decimals).ptr);
}

std::string formatDouble(double value) {
  std::string out;
  appendDouble(out, value);
  return out;
}

std::string describeDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return formatDouble(value);
}

void appendSeconds(std::string& out, Timestamp t) {
  const std::uint64_t magnitude = t < 0 ? 0 - static_cast<std::uint64_t>(t) : static_cast<std::uint64_t>(t);
  if (t < 0) out += '-';
  std::array<char, 24> buffer{};
  const auto whole_end = std::to_chars(buffer.data(), buffer.data() + buffer.size(),
                                       magnitude / static_cast<std::uint64_t>(kNanosPerSecond)).ptr;
  out.append(buffer.data(), whole_end);
  out += '.';
  std::uint64_t fraction = magnitude % static_cast<std::uint64_t>(kNanosPerSecond);
  std::array<char, 9> digits{};
  for (int i = 8; i >= 0; --i) {
    digits[static_cast<std::size_t>(i)] = static_cast<char>('0' + fraction % 10);
    fraction /= 10;
  }
  out.append(digits.data(), digits.size());
}

std::string formatSeconds(Timestamp t) {
  std::string out;
  appendSeconds(out, t);
  return out;
}

}  // namespace imanav::io

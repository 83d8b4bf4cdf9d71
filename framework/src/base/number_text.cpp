#include "imanav/base/number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace imanav {
namespace {

std::string quoted(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out.append("'").append(text).append("'");
  return out;
}

}  // namespace

Parsed<double> parseFiniteDouble(std::string_view text) {
  if (text.empty()) return {std::nullopt, "empty field, expected a number"};
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) return {std::nullopt, quoted(text) + " is out of the double range"};
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() || digits.front() == '+') {
    return {std::nullopt, quoted(text) + " is not a number"};
  }
  if (std::isnan(value)) return {std::nullopt, "NaN value " + quoted(text) + " is not allowed"};
  if (std::isinf(value)) return {std::nullopt, "infinite value " + quoted(text) + " is not allowed"};
  return {value, {}};
}

Parsed<std::int64_t> parseInteger(std::string_view text) {
  if (text.empty()) return {std::nullopt, "empty field, expected an integer"};
  std::string_view digits = text;
  if (digits.front() == '+') digits.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) return {std::nullopt, quoted(text) + " is out of the int64 range"};
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() || digits.front() == '+') {
    return {std::nullopt, quoted(text) + " is not an integer"};
  }
  return {value, {}};
}

Parsed<bool> parseFlag(std::string_view text) {
  static constexpr std::array<std::string_view, 9> kTrue{"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"};
  static constexpr std::array<std::string_view, 9> kFalse{"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"};
  for (const auto word : kTrue) {
    if (text == word) return {true, {}};
  }
  for (const auto word : kFalse) {
    if (text == word) return {false, {}};
  }
  return {std::nullopt, quoted(text) + " is not a boolean"};
}

}  // namespace imanav

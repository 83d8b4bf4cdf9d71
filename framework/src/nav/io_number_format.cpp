#include "imanav/nav/io/number_format.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace imanav::nav::io {

void appendDouble(std::string& out, double value) {
  if (!std::isfinite(value)) throw std::invalid_argument("cannot write a NaN or infinite value");
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

std::string formatDouble(double value) {
  std::string out;
  appendDouble(out, value);
  return out;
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

}  // namespace imanav::nav::io

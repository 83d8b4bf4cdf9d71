#pragma once
// Numbers in text files: splitting a line into fields, parsing numeric fields
// strictly, and writing numbers that read back to the identical bits.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "imanav/base/number_text.hpp"
#include "imanav/time.hpp"

namespace imanav::io {

// Splitting a text line into fields; numeric fields are parsed with the one
// grammar of imanav/base/number_text.hpp (parseFiniteDouble, parseInteger).
enum class Delimiter {
  Comma,       // fields separated by ',', blanks around each field ignored
  Whitespace,  // fields separated by runs of spaces or tabs
};

// Fields are views into line. A comma-separated line "a,,b" has an empty middle field.
void splitFields(std::string_view line, Delimiter delimiter, std::vector<std::string_view>& fields);

// A time value in a unit of nanos_per_unit nanoseconds (1e9 for seconds, 1 for
// nanoseconds), converted exactly: "1234567.123456789" s gives 1234567123456789 ns
// with no floating-point rounding. Digits finer than 1 ns are rounded half away
// from zero. Exponent notation is accepted and converted through double.
Parsed<Timestamp> parseDecimalNanos(std::string_view text, std::int64_t nanos_per_unit);

// Writing numbers so that reading them back gives the identical bits.
// Shortest text that parses back to exactly the same double (std::to_chars).
// Throws std::invalid_argument for NaN or infinity.
std::string formatDouble(double value);
void appendDouble(std::string& out, double value);
// A number in a message: formatDouble's text, or nan, inf, -inf (never throws).
std::string describeDouble(double value);

// printf("%.*f", decimals, value) for decimals in [0, 9] (the same bytes as
// std::to_chars fixed: the exact binary value rounded half to even), by
// integer arithmetic for |value| < 2^33 (to_chars beyond). Throws
// std::invalid_argument for NaN or infinity, or decimals out of range.
void appendFixed(std::string& out, double value, int decimals);

// Seconds with exactly nine decimals, e.g. -1.000000005; exact for every int64 ns.
std::string formatSeconds(Timestamp t);
void appendSeconds(std::string& out, Timestamp t);

}  // namespace imanav::io

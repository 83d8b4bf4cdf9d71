#pragma once
// The text grammar of numbers and flags, one for every reader of imanav
// (YAML configuration, parameters, data files): the whole text must be
// consumed, and NaN or infinity is never accepted.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace imanav {

// The outcome of parsing one text: a value, or what is wrong with the text.
template <class T>
struct Parsed {
  std::optional<T> value;
  std::string problem;  // set when value is empty
};

// A finite double in decimal or exponent notation; a leading '+' is allowed.
Parsed<double> parseFiniteDouble(std::string_view text);

// A decimal integer, optional sign.
Parsed<std::int64_t> parseInteger(std::string_view text);

// true, True, TRUE, yes, Yes, YES, on, On, ON and their false/no/off
// counterparts (the YAML 1.1 booleans without the one-letter forms).
Parsed<bool> parseFlag(std::string_view text);

}  // namespace imanav

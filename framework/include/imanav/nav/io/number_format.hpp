#pragma once
// Writing numbers so that reading them back gives the identical bits.
#include <string>

#include "imanav/time.hpp"

namespace imanav::nav::io {

// Shortest text that parses back to exactly the same double (std::to_chars).
// Throws std::invalid_argument for NaN or infinity.
std::string formatDouble(double value);
void appendDouble(std::string& out, double value);

// Seconds with exactly nine decimals, e.g. -1.000000005; exact for every int64 ns.
std::string formatSeconds(Timestamp t);
void appendSeconds(std::string& out, Timestamp t);

}  // namespace imanav::nav::io

#pragma once
// Physical quantities written as text ("10 deg/h", "300 ug/sqrt(Hz)") and
// their conversion to SI. A unit expression is a product/quotient of known
// unit symbols, each optionally raised to an integer power (^) or wrapped in
// sqrt(...). Dimensions are tracked as exponents of angle, length and time
// (half-integer exponents allowed), so "deg/h/sqrt(Hz)" and "deg/sqrt(h)" are
// both accepted as rad/sqrt(s), while "Hz" is not accepted as rad/s.
//
// Symbols: angle rad mrad urad deg arcmin arcsec; length m mm cm km ft;
// time s ms us ns min h hr; frequency Hz kHz; acceleration g mg ug (standard
// gravity 9.80665 m/s^2; "g" is never gram here); ratios 1 % ppm ppb;
// shorthands dph (deg/h), dps (deg/s); UTF-8 aliases µg μg µrad µs and ° (deg).
#include <stdexcept>
#include <string>
#include <string_view>

namespace imanav::units {

class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Standard gravity used by the units g, mg, ug.
inline constexpr double kStandardGravity = 9.80665;

// Parses "<number> [unit]" and returns the value expressed in si_unit, which
// is itself a unit expression of conversion factor 1 (rad, rad/s, rad/s^2,
// rad/sqrt(s), rad/s/sqrt(s), m/s^2, m/s/sqrt(s), m/s^2/sqrt(s), m, m/s, s,
// Hz, 1). A bare number is taken as already in si_unit. Throws UnitError on a
// malformed text, an unknown unit or a dimension mismatch.
double parseQuantity(std::string_view text, std::string_view si_unit);

// Converts v from from_unit to si_unit (same rules as parseQuantity).
double convert(double v, std::string_view from_unit, std::string_view si_unit);

// Human-readable list of the accepted unit symbols (used in error messages).
std::string acceptedUnits();

}  // namespace imanav::units

#include "imanav/base/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

namespace imanav::units {
namespace {

// Dimension exponents, doubled so that sqrt() stays integral:
// [angle, length, time].
struct Dim {
  std::array<int, 3> e2{0, 0, 0};
  bool operator==(const Dim&) const = default;
};

struct Quantity {
  double factor = 1.0;  // SI value of one unit
  Dim dim;
};

Quantity mul(const Quantity& a, const Quantity& b) {
  Quantity r{a.factor * b.factor, a.dim};
  for (int i = 0; i < 3; ++i) r.dim.e2[i] += b.dim.e2[i];
  return r;
}

Quantity powq(const Quantity& a, int num, int den) {
  // a^(num/den) with den in {1, 2}; exponents must stay integral when doubled.
  Quantity r{std::pow(a.factor, static_cast<double>(num) / den), a.dim};
  for (int i = 0; i < 3; ++i) {
    const int v = a.dim.e2[i] * num;
    if (v % den != 0) throw UnitError("unit exponent not representable");
    r.dim.e2[i] = v / den;
  }
  return r;
}

struct Symbol {
  std::string_view name;
  double factor;
  Dim dim;
};

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr Dim kAngle{{2, 0, 0}};
constexpr Dim kLength{{0, 2, 0}};
constexpr Dim kTime{{0, 0, 2}};
constexpr Dim kFreq{{0, 0, -2}};
constexpr Dim kAccel{{0, 2, -4}};
constexpr Dim kRate{{2, 0, -2}};
constexpr Dim kNone{{0, 0, 0}};

constexpr std::array kSymbols{
    Symbol{"rad", 1.0, kAngle},
    Symbol{"mrad", 1e-3, kAngle},
    Symbol{"urad", 1e-6, kAngle},
    Symbol{"deg", kDeg, kAngle},
    Symbol{"arcmin", kDeg / 60.0, kAngle},
    Symbol{"arcsec", kDeg / 3600.0, kAngle},
    Symbol{"m", 1.0, kLength},
    Symbol{"mm", 1e-3, kLength},
    Symbol{"cm", 1e-2, kLength},
    Symbol{"km", 1e3, kLength},
    Symbol{"ft", 0.3048, kLength},
    Symbol{"s", 1.0, kTime},
    Symbol{"ms", 1e-3, kTime},
    Symbol{"us", 1e-6, kTime},
    Symbol{"ns", 1e-9, kTime},
    Symbol{"min", 60.0, kTime},
    Symbol{"h", 3600.0, kTime},
    Symbol{"hr", 3600.0, kTime},
    Symbol{"Hz", 1.0, kFreq},
    Symbol{"kHz", 1e3, kFreq},
    Symbol{"g", kStandardGravity, kAccel},
    Symbol{"mg", 1e-3 * kStandardGravity, kAccel},
    Symbol{"ug", 1e-6 * kStandardGravity, kAccel},
    Symbol{"\u00b5g", 1e-6 * kStandardGravity, kAccel},  // micro sign
    Symbol{"\u03bcg", 1e-6 * kStandardGravity, kAccel},  // Greek mu
    Symbol{"Gal", 1e-2, kAccel},  // gal (CGS): 1 cm/s^2
    Symbol{"mGal", 1e-5, kAccel},
    Symbol{"uGal", 1e-8, kAccel},
    Symbol{"\u00b5Gal", 1e-8, kAccel},  // micro sign
    Symbol{"\u03bcGal", 1e-8, kAccel},  // Greek mu
    Symbol{"\u00b5rad", 1e-6, kAngle},
    Symbol{"\u00b5s", 1e-6, kTime},
    Symbol{"\u00b0", kDeg, kAngle},  // degree sign
    Symbol{"1", 1.0, kNone},
    Symbol{"%", 1e-2, kNone},
    Symbol{"ppm", 1e-6, kNone},
    Symbol{"ppb", 1e-9, kNone},
    Symbol{"dph", kDeg / 3600.0, kRate},
    Symbol{"dps", kDeg, kRate},
};

std::string dimString(const Dim& d) {
  static constexpr std::array<std::string_view, 3> names{"rad", "m", "s"};
  std::ostringstream os;
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    if (d.e2[i] == 0) continue;
    if (any) os << '*';
    os << names[i];
    if (d.e2[i] != 2) os << '^' << (d.e2[i] % 2 == 0 ? std::to_string(d.e2[i] / 2) : std::to_string(d.e2[i]) + "/2");
    any = true;
  }
  return any ? os.str() : "1";
}

// Recursive-descent parser for unit expressions:
//   expr   := term (('*' | '/') term)*
//   term   := factor ('^' integer)?
//   factor := symbol | '(' expr ')' | 'sqrt' '(' expr ')'
class Parser {
 public:
  explicit Parser(std::string_view text) : s_(text) {}

  Quantity parse() {
    skipSpace();
    Quantity q = expr();
    skipSpace();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(s_.substr(pos_)) + "'");
    return q;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw UnitError("invalid unit '" + std::string(s_) + "': " + why + "; accepted units: " + acceptedUnits());
  }

  void skipSpace() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }

  bool accept(char c) {
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }

  Quantity expr() {
    Quantity q = term();
    for (;;) {
      if (accept('*')) {
        q = mul(q, term());
      } else if (accept('/')) {
        q = mul(q, powq(term(), -1, 1));
      } else {
        return q;
      }
    }
  }

  Quantity term() {
    Quantity q = factor();
    if (accept('^')) {
      skipSpace();
      int sign = 1;
      if (pos_ < s_.size() && (s_[pos_] == '-' || s_[pos_] == '+')) sign = s_[pos_++] == '-' ? -1 : 1;
      int n = 0;
      const auto* first = s_.data() + pos_;
      const auto [ptr, ec] = std::from_chars(first, s_.data() + s_.size(), n);
      if (ec != std::errc{}) fail("expected an integer exponent after '^'");
      pos_ += static_cast<std::size_t>(ptr - first);
      q = powq(q, sign * n, 1);
    }
    return q;
  }

  Quantity factor() {
    skipSpace();
    if (accept('(')) {
      Quantity q = expr();
      if (!accept(')')) fail("missing ')'");
      return q;
    }
    const std::size_t start = pos_;
    // Identifier: ASCII letters/digits, '%', and UTF-8 bytes (for the micro and degree signs).
    auto ident = [](unsigned char c) { return std::isalnum(c) || c == '%' || c >= 0x80; };
    while (pos_ < s_.size() && ident(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    const std::string_view name = s_.substr(start, pos_ - start);
    if (name.empty()) fail("expected a unit symbol");
    if (name == "sqrt") {
      if (!accept('(')) fail("expected '(' after sqrt");
      Quantity q = expr();
      if (!accept(')')) fail("missing ')' after sqrt(");
      return powq(q, 1, 2);
    }
    for (const auto& sym : kSymbols) {
      if (sym.name == name) return Quantity{sym.factor, sym.dim};
    }
    fail("unknown unit symbol '" + std::string(name) + "'");
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

Quantity parseUnit(std::string_view unit) { return Parser(unit).parse(); }

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string acceptedUnits() {
  std::string out;
  for (const auto& sym : kSymbols) {
    if (!out.empty()) out += ' ';
    out += sym.name;
  }
  return out + " (combine with * / ^n sqrt())";
}

double convert(double v, std::string_view from_unit, std::string_view si_unit) {
  const Quantity target = parseUnit(trim(si_unit));
  const std::string_view from = trim(from_unit);
  const Quantity source = from.empty() ? target : parseUnit(from);
  if (!(source.dim == target.dim)) {
    throw UnitError("unit '" + std::string(from) + "' has dimension " + dimString(source.dim) + ", expected " +
                    std::string(trim(si_unit)) + " (dimension " + dimString(target.dim) + "); accepted units: " +
                    acceptedUnits());
  }
  return v * source.factor / target.factor;
}

double parseQuantity(std::string_view text, std::string_view si_unit) {
  const std::string_view t = trim(text);
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc{} || t.empty()) {
    throw UnitError("cannot read a number in quantity '" + std::string(text) + "' (expected e.g. '10 deg/h')");
  }
  if (!std::isfinite(value)) throw UnitError("non-finite value in quantity '" + std::string(text) + "'");
  const std::string_view unit = t.substr(static_cast<std::size_t>(ptr - t.data()));
  return convert(value, unit, si_unit);
}

}  // namespace imanav::units

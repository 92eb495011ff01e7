#include "core/units.h"

#include <cctype>
#include <optional>
#include <utility>

namespace tailsim::units {
namespace {

struct Symbol {
  std::string_view name;
  double scale;
  Dimension dimension;
  // Abbreviations of a whole quotient ("fps", "psf", "dps2") take no power: "fps2"
  // would read as (ft/s)^2 where a writer may have meant ft/s^2.
  bool takes_power = true;
  double offset = 0.0;  // non-zero only for degC and degF, which must stand alone
};

constexpr Dimension kPower{2, 1, -3, 0, 0};
constexpr double kMile = 5280.0 * kFoot;
// Conventional mercury column: density 13595.1 kg/m^3 under standard gravity (NIST SP 811).
constexpr double kInchOfMercury = 13595.1 * kStandardGravity * kInch;
constexpr double kHorsepower = 550.0 * kFoot * kPoundForce;  // mechanical: 550 ft-lbf/s

// Every symbol parse() knows. Case matters ("K" kelvin, "kN" kilonewton).
constexpr std::array kSymbols{
    Symbol{"m", 1.0, dim::kLength},
    Symbol{"km", 1e3, dim::kLength},
    Symbol{"cm", 1e-2, dim::kLength},
    Symbol{"mm", 1e-3, dim::kLength},
    Symbol{"ft", kFoot, dim::kLength},
    Symbol{"in", kInch, dim::kLength},
    Symbol{"nmi", kNauticalMile, dim::kLength},
    Symbol{"kg", 1.0, dim::kMass},
    Symbol{"lbm", kPoundMass, dim::kMass},
    Symbol{"slug", kSlug, dim::kMass},
    Symbol{"g", kStandardGravity, dim::kAcceleration},
    Symbol{"s", 1.0, dim::kTime},
    Symbol{"min", 60.0, dim::kTime},
    Symbol{"h", 3600.0, dim::kTime},
    Symbol{"hr", 3600.0, dim::kTime},
    Symbol{"rad", 1.0, dim::kAngle},
    Symbol{"deg", kDegree, dim::kAngle},
    Symbol{"N", 1.0, dim::kForce},
    Symbol{"kN", 1e3, dim::kForce},
    Symbol{"lbf", kPoundForce, dim::kForce},
    Symbol{"Pa", 1.0, dim::kPressure},
    Symbol{"hPa", 1e2, dim::kPressure},
    Symbol{"kPa", 1e3, dim::kPressure},
    Symbol{"psi", kPoundForce / (kInch * kInch), dim::kPressure, false},
    Symbol{"psf", kPoundForce / (kFoot * kFoot), dim::kPressure, false},
    Symbol{"inHg", kInchOfMercury, dim::kPressure, false},
    Symbol{"K", 1.0, dim::kTemperature},
    Symbol{"degC", 1.0, dim::kTemperature, false, 273.15},
    Symbol{"degF", 5.0 / 9.0, dim::kTemperature, false, 459.67 * 5.0 / 9.0},
    Symbol{"Hz", 1.0, Dimension{0, 0, -1, 0, 0}},
    Symbol{"rpm", 2.0 * std::numbers::pi / 60.0, dim::kAngularRate, false},
    Symbol{"kt", kKnot, dim::kSpeed, false},
    Symbol{"kts", kKnot, dim::kSpeed, false},
    Symbol{"knot", kKnot, dim::kSpeed, false},
    Symbol{"mph", kMile / 3600.0, dim::kSpeed, false},
    Symbol{"fps", kFoot, dim::kSpeed, false},
    Symbol{"dps", kDegree, dim::kAngularRate, false},
    Symbol{"dps2", kDegree, dim::kAngularAcceleration, false},
    // The CLI contract's CSV column suffix for a hinge moment (hinge_moment_ftlbf).
    Symbol{"ftlbf", kFoot * kPoundForce, dim::kMoment, false},
    Symbol{"W", 1.0, kPower},
    Symbol{"hp", kHorsepower, kPower},
    Symbol{"shp", kHorsepower, kPower},
    Symbol{"percent", 1e-2, dim::kNone, false},
};

const Symbol* find_symbol(std::string_view name) {
  for (const Symbol& s : kSymbols)
    if (s.name == name) return &s;
  return nullptr;
}

std::string known_symbols() {
  std::string list = "1";
  for (const Symbol& s : kSymbols) list += ", " + std::string(s.name);
  return list;
}

bool is_separator(char c) { return c == '-' || c == '*' || c == '.'; }
bool is_letter(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

struct Factor {
  double scale = 1.0;
  Dimension dimension;
};

// Reads "[-]d" at text[i] (one digit, 1..9, the only powers a unit needs).
std::optional<int> read_power(std::string_view text, std::size_t& i) {
  const bool negative = i < text.size() && text[i] == '-';
  if (negative) ++i;
  if (i >= text.size() || !is_digit(text[i]) || text[i] == '0') return std::nullopt;
  const int n = text[i++] - '0';
  if (i < text.size() && is_digit(text[i])) return std::nullopt;
  return negative ? -n : n;
}

// One side of the '/': factors joined by '-', '*' or '.', each a symbol with an optional
// power ("ft2", "s^2", "m^-1"). `whole` is the full unit text, for error messages.
Factor parse_product(std::string_view text, std::string_view whole) {
  const auto fail = [&](const std::string& why) -> UnknownUnit {
    return UnknownUnit(std::string(whole), why);
  };
  if (text.empty()) throw fail("a side of '/' is empty");
  Factor product;
  std::size_t i = 0;
  while (true) {
    const std::size_t start = i;
    while (i < text.size() && is_letter(text[i])) ++i;
    std::string_view name = text.substr(start, i - start);
    if (name.empty()) {
      throw fail(i < text.size() ? "unexpected '" + std::string(1, text[i]) + "'"
                                 : "missing symbol after a separator");
    }
    std::size_t digits_end = i;
    while (digits_end < text.size() && is_digit(text[digits_end])) ++digits_end;
    if (digits_end > i && find_symbol(text.substr(start, digits_end - start)) != nullptr) {
      name = text.substr(start, digits_end - start);  // a symbol spelled with digits: dps2
      i = digits_end;
    }
    if (name == "lb") throw fail("ambiguous: write lbf (force) or lbm (mass)");
    const Symbol* symbol = find_symbol(name);
    if (symbol == nullptr) {
      throw fail("unknown symbol '" + std::string(name) + "'; known symbols: " + known_symbols());
    }
    if (symbol->offset != 0.0) {
      throw fail("'" + std::string(name) +
                 "' has an offset and must stand alone; use K for temperature in a product");
    }
    int power = 1;
    if (i < text.size() && (is_digit(text[i]) || text[i] == '^')) {
      if (text[i] == '^') ++i;
      const std::optional<int> n = read_power(text, i);
      if (!n)
        throw fail("power after '" + std::string(name) +
                   "' must be one digit 1..9, "
                   "optionally negative after '^'");
      if (!symbol->takes_power) {
        throw fail("'" + std::string(name) + "' abbreviates a quotient and takes no power");
      }
      power = *n;
    }
    for (int k = 0; k < (power < 0 ? -power : power); ++k) {
      product.scale = power < 0 ? product.scale / symbol->scale : product.scale * symbol->scale;
    }
    product.dimension = product.dimension * symbol->dimension.pow(power);
    if (i == text.size()) return product;
    if (!is_separator(text[i])) throw fail("unexpected '" + std::string(1, text[i]) + "'");
    ++i;
  }
}

void append_power(std::string& out, std::string_view symbol, int power) {
  if (!out.empty()) out += '-';
  out += symbol;
  if (power != 1) out += std::to_string(power);
}

}  // namespace

Dimension Dimension::operator*(const Dimension& o) const {
  return {length + o.length, mass + o.mass, time + o.time, angle + o.angle,
          temperature + o.temperature};
}

Dimension Dimension::operator/(const Dimension& o) const { return *this * o.pow(-1); }

Dimension Dimension::pow(int n) const {
  return {length * n, mass * n, time * n, angle * n, temperature * n};
}

std::string Dimension::to_string() const {
  const std::array<std::pair<std::string_view, int>, 5> parts{
      {{"m", length}, {"kg", mass}, {"s", time}, {"rad", angle}, {"K", temperature}}};
  std::string out;
  for (const auto& [symbol, power] : parts) {
    if (power == 0) continue;
    if (!out.empty()) out += ' ';
    out += symbol;
    if (power != 1) out.append("^").append(std::to_string(power));
  }
  return out.empty() ? "1" : out;
}

std::string Unit::si_text() const { return units::si_text(dimension); }

UnknownUnit::UnknownUnit(std::string unit, std::string reason)
    : std::invalid_argument(std::string("unit '").append(unit).append("': ").append(reason)),
      unit_(std::move(unit)),
      reason_(std::move(reason)) {}

Unit parse(std::string_view text) {
  const std::string whole(text);
  if (text.empty()) throw UnknownUnit(whole, "empty unit; write 1 for a dimensionless value");
  if (const Symbol* s = find_symbol(text); s != nullptr && s->offset != 0.0) {
    return Unit{whole, s->scale, s->offset, s->dimension};
  }
  const std::size_t slash = text.find('/');
  const std::string_view numerator = text.substr(0, slash);
  Factor top;
  if (numerator != "1") top = parse_product(numerator, text);
  if (slash == std::string_view::npos) return Unit{whole, top.scale, 0.0, top.dimension};

  const std::string_view denominator = text.substr(slash + 1);
  if (denominator.find('/') != std::string_view::npos) {
    throw UnknownUnit(whole,
                      "more than one '/'; put every divisor after a single '/', "
                      "e.g. m/s2 or kg/m-s");
  }
  const Factor bottom = parse_product(denominator, text);
  return Unit{whole, top.scale / bottom.scale, 0.0, top.dimension / bottom.dimension};
}

std::string si_text(const Dimension& d) {
  if (d == dim::kForce) return "N";
  if (d == dim::kPressure) return "Pa";
  const std::array<std::pair<std::string_view, int>, 5> parts{
      {{"kg", d.mass}, {"m", d.length}, {"K", d.temperature}, {"rad", d.angle}, {"s", d.time}}};
  std::string top, bottom;
  for (const auto& [symbol, power] : parts) {
    if (power > 0) append_power(top, symbol, power);
    if (power < 0) append_power(bottom, symbol, -power);
  }
  std::string text = top.empty() ? std::string(1, '1') : std::move(top);
  if (!bottom.empty()) text.append(1, '/').append(bottom);
  return text;
}

}  // namespace tailsim::units

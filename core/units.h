#pragma once
/// Units at the edges: parse the unit strings of file headers and CLI options, convert
/// to and from SI. Inside tailsim every value is SI (m, kg, s, N, Pa, K) with angles in
/// radians. The grammar is small and strict: products joined by '-', '*' or '.',
/// at most one '/' (all after it divides), integer powers as a suffix ("ft2", "s^2").
/// Flight-test conventions: "g" is standard gravity 9.80665 m/s^2 (not gram), "lbf" is
/// pound-force, "lbm" pound-mass; a bare "lb" is refused as ambiguous. See docs/units.md.

#include <array>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

namespace tailsim::units {

// Exact definitions (NIST SP 811, ISO 80000).
inline constexpr double kFoot = 0.3048;                               // m
inline constexpr double kInch = 0.0254;                               // m
inline constexpr double kNauticalMile = 1852.0;                       // m
inline constexpr double kKnot = kNauticalMile / 3600.0;               // m/s
inline constexpr double kStandardGravity = 9.80665;                   // m/s^2
inline constexpr double kPoundMass = 0.45359237;                      // kg
inline constexpr double kPoundForce = kPoundMass * kStandardGravity;  // N
inline constexpr double kSlug = kPoundForce / kFoot;                  // kg
inline constexpr double kDegree = std::numbers::pi / 180.0;           // rad

inline constexpr double deg_to_rad(double deg) { return deg * kDegree; }
inline constexpr double rad_to_deg(double rad) { return rad / kDegree; }

/// Exponents of the base dimensions. Angle is tracked as a dimension of its own so that
/// "alpha_ft" or "q_1/s" is caught, even though SI treats the radian as 1.
struct Dimension {
  int length = 0, mass = 0, time = 0, angle = 0, temperature = 0;
  friend bool operator==(const Dimension&, const Dimension&) = default;
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  Dimension pow(int n) const;
  /// e.g. "m kg^-1 s^-2 rad"; "1" when dimensionless.
  std::string to_string() const;
};

namespace dim {
inline constexpr Dimension kNone{};
inline constexpr Dimension kLength{1, 0, 0, 0, 0};
inline constexpr Dimension kMass{0, 1, 0, 0, 0};
inline constexpr Dimension kTime{0, 0, 1, 0, 0};
inline constexpr Dimension kAngle{0, 0, 0, 1, 0};
inline constexpr Dimension kTemperature{0, 0, 0, 0, 1};
inline constexpr Dimension kSpeed{1, 0, -1, 0, 0};
inline constexpr Dimension kAcceleration{1, 0, -2, 0, 0};
inline constexpr Dimension kAngularRate{0, 0, -1, 1, 0};
inline constexpr Dimension kAngularAcceleration{0, 0, -2, 1, 0};
inline constexpr Dimension kForce{1, 1, -2, 0, 0};
inline constexpr Dimension kPressure{-1, 1, -2, 0, 0};
inline constexpr Dimension kDensity{-3, 1, 0, 0, 0};
inline constexpr Dimension kInertia{2, 1, 0, 0, 0};
inline constexpr Dimension kArea{2, 0, 0, 0, 0};
inline constexpr Dimension kMoment{2, 1, -2, 0, 0};
}  // namespace dim

/// A parsed unit: value_SI = value * scale + offset (offset only for degC/degF).
struct Unit {
  std::string text;  ///< as written, e.g. "deg/s2"
  double scale = 1.0;
  double offset = 0.0;
  Dimension dimension;

  double to_si(double value) const { return value * scale + offset; }
  double from_si(double value_si) const { return (value_si - offset) / scale; }
  /// The SI spelling of this unit's dimension, e.g. "rad/s", "m/s2", "kg-m2", "1".
  std::string si_text() const;
};

/// Thrown by parse() for a unit it does not know; what() names the unit and the symbols
/// it does know. Readers catch it and rethrow an InputError with the file and column.
class UnknownUnit : public std::invalid_argument {
 public:
  UnknownUnit(std::string unit, std::string reason);
  const std::string& unit() const noexcept { return unit_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string unit_;
  std::string reason_;
};

/// Parses `text` ("ft/s", "slug-ft2", "lbf/ft2", "deg/s2", "1", ...). Throws UnknownUnit.
Unit parse(std::string_view text);

/// The SI unit of a dimension ("m/s", "rad/s2", "kg-m2", "1", ...), parseable by parse().
std::string si_text(const Dimension& d);

}  // namespace tailsim::units

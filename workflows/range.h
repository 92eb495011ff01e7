#pragma once
/// Range: the allowed values of one number in a configuration file, in the unit the file
/// writes it in. Every number tailsim reads from a TOML file has one (a table of them per
/// file format, beside its reader, stated in the format's docs page), so a runaway or
/// nonsense value (1e9 ft², a negative speed, nan) is an InputError naming the key and the
/// range instead of a crash, an exhausted memory or a silent result far downstream.

#include <string>
#include <string_view>

namespace tailsim::workflows {

struct Range {
  double lo = 0.0, hi = 0.0;  ///< inclusive bounds
  std::string_view unit{};    ///< as the file's key names it ("ft^2", "deg", "kt"); empty: none

  /// False for NaN and the infinities.
  constexpr bool contains(double v) const { return v >= lo && v <= hi; }
  /// "lo..hi unit", e.g. "5..21500 ft^2".
  std::string text() const;
};

}  // namespace tailsim::workflows

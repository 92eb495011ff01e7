#pragma once
/// Maneuver: one flight-test time history, as read from a CSV, SIDPAC .mat or tailsim
/// campaign HDF5 file. Every channel holds SI values (m, kg, s, N, Pa, rad) and remembers
/// the unit it was written in, so tools can show values in the file's own unit. Channels
/// keep the file's order; the time channel is always named `t` (seconds from the file's
/// own origin). Invariants, checked on construction: a `t` channel, unique names, equal
/// lengths, at least two samples. Reading-time checks (required channels, finite values,
/// monotonic and regular time) live in maneuver_checks.h.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/ice_state.h"
#include "core/units.h"

namespace tailsim::flight_data {

/// A record's ice state: "clean", "iced", or "unknown" when it does not say (nullopt).
std::string_view to_string(const std::optional<IceState>& ice);
/// Reads to_string()'s text into `ice`; false, `ice` untouched, for any other text.
bool read_ice_state(std::string_view text, std::optional<IceState>& ice);

/// The aircraft configuration a maneuver was flown in (what a database is scheduled on).
struct Configuration {
  std::optional<double> flap_rad;            ///< trailing-edge flap deflection
  std::optional<double> thrust_coefficient;  ///< SIDPAC CT = thrust / (qbar S)
  std::optional<double> power_w;             ///< engine power
  std::optional<IceState> ice;               ///< nullopt: the record does not say
  friend bool operator==(const Configuration&, const Configuration&) = default;
};

struct MassProperties {
  double mass_kg = 0.0;
  double ixx_kg_m2 = 0.0, iyy_kg_m2 = 0.0, izz_kg_m2 = 0.0, ixz_kg_m2 = 0.0;  ///< body axes
  /// Centre of gravity (xcg, ycg, zcg) in the aircraft's station frame, as recorded.
  std::optional<std::array<double, 3>> cg_m;
  friend bool operator==(const MassProperties&, const MassProperties&) = default;
};

struct ReferenceGeometry {
  double area_m2 = 0.0;  ///< wing reference area S
  double span_m = 0.0;   ///< wing span b
  double chord_m = 0.0;  ///< mean aerodynamic chord cbar
  friend bool operator==(const ReferenceGeometry&, const ReferenceGeometry&) = default;
};

struct Metadata {
  std::string source_file;  ///< path the maneuver was read from
  std::string aircraft;
  std::string maneuver_id;  ///< never empty: the file's maneuver key, else the file stem
  std::string test_date;    ///< as written in the file
  std::string description;
  Configuration configuration;
  std::optional<MassProperties> mass_properties;
  std::optional<ReferenceGeometry> reference_geometry;
  std::vector<std::pair<std::string, std::string>> other;  ///< remaining keys, file order
  friend bool operator==(const Metadata&, const Metadata&) = default;
};

struct Channel {
  std::string name;
  units::Unit unit;        ///< the unit the file wrote the values in
  std::vector<double> si;  ///< values in SI (units::si_text(unit.dimension))

  /// The values in the file's own unit.
  std::vector<double> in_source_unit() const;
};

class Maneuver {
 public:
  /// Throws InputError (located in metadata.source_file) if an invariant is violated.
  Maneuver(Metadata metadata, std::vector<Channel> channels);

  const Metadata& metadata() const noexcept { return metadata_; }
  const std::vector<Channel>& channels() const noexcept { return channels_; }  ///< file order

  std::size_t samples() const noexcept { return time().size(); }
  std::span<const double> time() const noexcept { return channels_[time_index_].si; }
  double duration_s() const;         ///< last minus first time
  double sample_interval_s() const;  ///< median of the time steps
  double rate_hz() const;            ///< 1 / sample_interval_s()

  bool has(std::string_view name) const;
  /// Throws InputError naming the maneuver, file, channel and the channels available.
  const Channel& channel(std::string_view name) const;
  std::span<const double> values(std::string_view name) const { return channel(name).si; }

  /// Samples [begin, end) of every channel, metadata unchanged. Throws InputError unless
  /// begin + 2 <= end <= samples().
  Maneuver slice(std::size_t begin, std::size_t end) const;

 private:
  Metadata metadata_;
  std::vector<Channel> channels_;
  std::size_t time_index_ = 0;
};

}  // namespace tailsim::flight_data

#include "flight_data/maneuver_metadata.h"

#include <cmath>
#include <optional>

#include "core/quoted_text.h"
#include "flight_data/channel_vocabulary.h"
#include "flight_data/number_text.h"

namespace tailsim::flight_data {
namespace {

// MATLAB writes an empty array as "[]"; the NASA CSV export kept that spelling.
std::string value_of(const MetadataEntry& e) {
  const std::string_view v = trim(e.value);
  return v == "[]" ? std::string() : std::string(v);
}

// Mean of channel `name`, else the value of a `<name>_<unit>` key in SI, else nothing.
std::optional<double> quantity(std::string_view name, std::span<const MetadataEntry> entries,
                               std::span<const Channel> channels) {
  for (const Channel& c : channels) {
    if (c.name != name) continue;
    // About the first sample, so that a constant channel gives exactly its value.
    const double first = c.si.front();
    double sum = 0.0;
    for (const double x : c.si) sum += x - first;
    return first + sum / static_cast<double>(c.si.size());
  }
  for (const MetadataEntry& e : entries) {
    const std::string_view key = trim(e.key);
    const std::size_t cut = key.rfind('_');
    if (cut == std::string_view::npos || key.substr(0, cut) != name) continue;
    const std::string value = value_of(e);
    if (value.empty()) continue;
    const units::Unit unit = channel_unit(name, key.substr(cut + 1), e.where);
    const std::optional<double> number = parse_number(value);
    if (!number || !std::isfinite(*number)) {
      throw InputError(
          e.where,
          "metadata " + quoted_text(key) + ": " + quoted_text(value) + " is not a finite number",
          "write a decimal number, e.g. '# " + printable_text(key) + ": 1.5'");
    }
    return unit.to_si(*number);
  }
  return std::nullopt;
}

}  // namespace

Metadata make_metadata(const std::filesystem::path& file, std::span<const MetadataEntry> entries,
                       std::span<const Channel> channels) {
  Metadata m;
  m.source_file = file.string();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const MetadataEntry& e = entries[i];
    const std::string key(trim(e.key));
    for (std::size_t j = 0; j < i; ++j) {
      if (trim(entries[j].key) == key) {
        throw InputError(e.where, "metadata key " + quoted_text(key) + " is given twice",
                         "keep one " + quoted_text(key) + " entry");
      }
    }
    std::string value = value_of(e);
    if (key == "aircraft") {
      m.aircraft = std::move(value);
    } else if (key == "maneuver") {
      m.maneuver_id = std::move(value);
    } else if (key == "test_date") {
      m.test_date = std::move(value);
    } else if (key == "description") {
      m.description = std::move(value);
    } else if (key == "ice") {
      if (!read_ice_state(value.empty() ? "unknown" : value, m.configuration.ice)) {
        throw InputError(e.where, "metadata 'ice': " + quoted_text(value) + " is not an ice state",
                         "write 'ice: clean', 'ice: iced' or 'ice: unknown'");
      }
    } else {
      m.other.emplace_back(key, std::move(value));
    }
  }
  if (m.maneuver_id.empty()) m.maneuver_id = file.stem().string();

  const auto q = [&](std::string_view name) { return quantity(name, entries, channels); };
  m.configuration.flap_rad = q("te_flap");
  m.configuration.thrust_coefficient = q("CT");
  m.configuration.power_w = q("power");

  const auto mass = q("mass"), ixx = q("Ixx"), iyy = q("Iyy"), izz = q("Izz"), ixz = q("Ixz");
  if (mass && ixx && iyy && izz && ixz) {
    MassProperties mp{*mass, *ixx, *iyy, *izz, *ixz, std::nullopt};
    const auto x = q("xcg"), y = q("ycg"), z = q("zcg");
    if (x && y && z) mp.cg_m = std::array{*x, *y, *z};
    m.mass_properties = mp;
  }
  const auto area = q("S"), span = q("b"), chord = q("cbar");
  if (area && span && chord) m.reference_geometry = ReferenceGeometry{*area, *span, *chord};
  return m;
}

}  // namespace tailsim::flight_data

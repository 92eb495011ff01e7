#include "workflows/records_mass_properties.h"

#include <algorithm>

namespace tailsim::workflows {

std::optional<AircraftMassProperties> records_mass_properties(
    std::span<const flight_data::Maneuver> records, std::string source) {
  if (records.empty() || std::any_of(records.begin(), records.end(),
                                     [](const auto& m) { return !m.metadata().mass_properties; }))
    return std::nullopt;
  const bool cg = std::all_of(records.begin(), records.end(), [](const auto& m) {
    return m.metadata().mass_properties->cg_m.has_value();
  });
  AircraftMassProperties sum;
  CgLocation at;
  for (const flight_data::Maneuver& m : records) {
    const flight_data::MassProperties& p = *m.metadata().mass_properties;
    sum.mass += p.mass_kg;
    sum.ixx += p.ixx_kg_m2;
    sum.iyy += p.iyy_kg_m2;
    sum.izz += p.izz_kg_m2;
    sum.ixz += p.ixz_kg_m2;
    if (cg) {
      at.station += (*p.cg_m)[0];
      at.waterline += (*p.cg_m)[2];
    }
  }
  const double n = static_cast<double>(records.size());
  AircraftMassProperties mean{sum.mass / n, sum.ixx / n,  sum.iyy / n,      sum.izz / n,
                              sum.ixz / n,  std::nullopt, std::move(source)};
  if (cg) mean.cg = CgLocation{at.station / n, at.waterline / n};
  return mean;
}

}  // namespace tailsim::workflows

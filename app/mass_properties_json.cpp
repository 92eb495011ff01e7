#include "app/mass_properties_json.h"

#include <fmt/format.h>

namespace tailsim::cli {

nlohmann::json mass_properties_json(const std::optional<AircraftMassProperties>& m) {
  if (!m) return nullptr;
  return {{"mass_kg", m->mass},
          {"ixx_kg_m2", m->ixx},
          {"iyy_kg_m2", m->iyy},
          {"izz_kg_m2", m->izz},
          {"ixz_kg_m2", m->ixz},
          {"cg_station_m", m->cg ? nlohmann::json(m->cg->station) : nlohmann::json(nullptr)},
          {"cg_waterline_m", m->cg ? nlohmann::json(m->cg->waterline) : nlohmann::json(nullptr)},
          {"source", m->source}};
}

std::string mass_properties_text(const std::optional<AircraftMassProperties>& m) {
  if (!m) return "mass properties: not recorded\n";
  return fmt::format(
      "mass properties ({}):\n"
      "  mass {:.6g} kg   Ixx {:.6g}  Iyy {:.6g}  Izz {:.6g}  Ixz {:.6g} kg m^2\n"
      "  c.g. {}\n",
      m->source, m->mass, m->ixx, m->iyy, m->izz, m->ixz,
      m->cg ? fmt::format("station {:.4f} m, waterline {:.4f} m", m->cg->station, m->cg->waterline)
            : std::string("not recorded"));
}

}  // namespace tailsim::cli

#include "core/mass_properties_hdf5.h"

#include "core/input_error.h"

namespace tailsim {

void write_mass_properties(const hdf5::Group& root, const AircraftMassProperties& m) {
  const hdf5::Group g = root.create_group(kMassPropertiesGroup);
  g.write_double_attribute("mass", m.mass);
  g.write_double_attribute("ixx", m.ixx);
  g.write_double_attribute("iyy", m.iyy);
  g.write_double_attribute("izz", m.izz);
  g.write_double_attribute("ixz", m.ixz);
  if (m.cg) {
    g.write_double_attribute("cg_station", m.cg->station);
    g.write_double_attribute("cg_waterline", m.cg->waterline);
  }
  g.write_string_attribute("source", m.source);
}

std::optional<AircraftMassProperties> read_mass_properties(const hdf5::Group& root) {
  if (!root.is_group(kMassPropertiesGroup)) return std::nullopt;
  const hdf5::Group g = root.open_group(kMassPropertiesGroup);
  AircraftMassProperties m;
  m.mass = g.read_double_attribute("mass");
  m.ixx = g.read_double_attribute("ixx");
  m.iyy = g.read_double_attribute("iyy");
  m.izz = g.read_double_attribute("izz");
  m.ixz = g.read_double_attribute("ixz");
  if (g.has_attribute("cg_station") || g.has_attribute("cg_waterline"))
    m.cg =
        CgLocation{g.read_double_attribute("cg_station"), g.read_double_attribute("cg_waterline")};
  m.source = g.read_string_attribute("source");
  try {
    check_mass_properties(m);
  } catch (const InputError& e) {
    throw g.error(e.problem(), e.fix());
  }
  return m;
}

}  // namespace tailsim

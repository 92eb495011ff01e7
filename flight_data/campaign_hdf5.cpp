#include "flight_data/campaign_hdf5.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "flight_data/channel_vocabulary.h"
#include "flight_data/location.h"

namespace tailsim::flight_data {
namespace {

constexpr const char* kSchema = "tailsim-campaign";
constexpr const char* kVersion = "1.0";
constexpr const char* kMajor = "1";

// HDF5 link names cannot hold '/' and "." means the group itself.
void check_name(const std::string& name, const std::string& what, const Maneuver& m) {
  if (!name.empty() && name != "." && name.find('/') == std::string::npos) return;
  throw InputError(in_file(m.metadata().source_file, name),
                   what + " '" + name + "' cannot name an HDF5 object",
                   "rename it: not empty, not '.', without '/'");
}

void write_optional(const hdf5::Group& g, const char* name, const std::optional<double>& x) {
  if (x) g.write_double_attribute(name, *x);
}

std::optional<double> read_optional(const hdf5::Group& g, const char* name) {
  if (!g.has_attribute(name)) return std::nullopt;
  return g.read_double_attribute(name);
}

std::vector<double> read_fixed(const hdf5::Group& g, const char* name, std::size_t n) {
  std::vector<double> x = g.read_doubles_attribute(name);
  if (x.size() != n) {
    throw g.error("attribute '" + std::string(name) + "' has " + std::to_string(x.size()) +
                      " values, expected " + std::to_string(n),
                  "write the campaign again with tailsim");
  }
  return x;
}

void write_maneuver(const hdf5::Group& all, const Maneuver& m) {
  const Metadata& md = m.metadata();
  const hdf5::Group g = all.create_group(md.maneuver_id);
  g.write_string_attribute("source_file", md.source_file);
  g.write_string_attribute("aircraft", md.aircraft);
  g.write_string_attribute("test_date", md.test_date);
  g.write_string_attribute("description", md.description);
  g.write_string_attribute("ice", to_string(md.configuration.ice));
  write_optional(g, "flap_rad", md.configuration.flap_rad);
  write_optional(g, "thrust_coefficient", md.configuration.thrust_coefficient);
  write_optional(g, "power_W", md.configuration.power_w);
  if (const auto& mp = md.mass_properties) {
    g.write_double_attribute("mass_kg", mp->mass_kg);
    const std::array inertia{mp->ixx_kg_m2, mp->iyy_kg_m2, mp->izz_kg_m2, mp->ixz_kg_m2};
    g.write_doubles_attribute("inertia_kg_m2", inertia);
    if (mp->cg_m) g.write_doubles_attribute("cg_m", *mp->cg_m);
  }
  if (const auto& geometry = md.reference_geometry) {
    g.write_double_attribute("reference_area_m2", geometry->area_m2);
    g.write_double_attribute("span_m", geometry->span_m);
    g.write_double_attribute("chord_m", geometry->chord_m);
  }
  if (!md.other.empty()) {
    std::vector<std::string> keys, values;
    for (const auto& [k, v] : md.other) {
      keys.push_back(k);
      values.push_back(v);
    }
    g.write_strings_attribute("other_keys", keys);
    g.write_strings_attribute("other_values", values);
  }
  std::vector<std::string> names;
  const hdf5::Group channels = g.create_group("channels");
  for (const Channel& c : m.channels()) {
    const hdf5::Dataset d = channels.write_array(c.name, c.si);
    d.write_string_attribute("unit", units::si_text(c.unit.dimension));
    d.write_string_attribute("source_unit", c.unit.text);
    names.push_back(c.name);
  }
  g.write_strings_attribute("channels", names);
}

Metadata read_metadata(const hdf5::Group& g, const std::string& id) {
  Metadata md;
  md.maneuver_id = id;
  md.source_file = g.read_string_attribute("source_file");
  md.aircraft = g.read_string_attribute("aircraft");
  md.test_date = g.read_string_attribute("test_date");
  md.description = g.read_string_attribute("description");
  const std::string ice = g.read_string_attribute("ice");
  if (!read_ice_state(ice, md.configuration.ice)) {
    throw g.error("attribute 'ice' is '" + ice + "', not unknown, clean or iced",
                  "write the campaign again with tailsim");
  }
  md.configuration.flap_rad = read_optional(g, "flap_rad");
  md.configuration.thrust_coefficient = read_optional(g, "thrust_coefficient");
  md.configuration.power_w = read_optional(g, "power_W");
  if (g.has_attribute("mass_kg")) {
    const std::vector<double> inertia = read_fixed(g, "inertia_kg_m2", 4);
    MassProperties mp{g.read_double_attribute("mass_kg"),
                      inertia[0],
                      inertia[1],
                      inertia[2],
                      inertia[3],
                      std::nullopt};
    if (g.has_attribute("cg_m")) {
      const std::vector<double> cg = read_fixed(g, "cg_m", 3);
      mp.cg_m = std::array{cg[0], cg[1], cg[2]};
    }
    md.mass_properties = mp;
  }
  if (g.has_attribute("reference_area_m2")) {
    md.reference_geometry =
        ReferenceGeometry{g.read_double_attribute("reference_area_m2"),
                          g.read_double_attribute("span_m"), g.read_double_attribute("chord_m")};
  }
  if (g.has_attribute("other_keys")) {
    const std::vector<std::string> keys = g.read_strings_attribute("other_keys");
    const std::vector<std::string> values = g.read_strings_attribute("other_values");
    if (keys.size() != values.size()) {
      throw g.error("other_keys and other_values differ in length",
                    "write the campaign again with tailsim");
    }
    for (std::size_t i = 0; i < keys.size(); ++i) md.other.emplace_back(keys[i], values[i]);
  }
  return md;
}

std::vector<Channel> read_channels(const hdf5::Group& g, const std::string& file) {
  std::vector<Channel> channels;
  const hdf5::Group group = g.open_group("channels");
  for (const std::string& name : g.read_strings_attribute("channels")) {
    const hdf5::Dataset d = group.open_dataset(name);
    units::Unit unit =
        channel_unit(name, d.read_string_attribute("source_unit"), in_file(file, d.path()));
    const std::string si = d.read_string_attribute("unit");
    if (si != units::si_text(unit.dimension)) {
      throw d.error("unit '" + si + "' is not the SI unit of source_unit '" + unit.text + "' (" +
                        units::si_text(unit.dimension) + ")",
                    "write the campaign again with tailsim");
    }
    channels.push_back({name, std::move(unit), group.read_array(name)});
  }
  return channels;
}

}  // namespace

void write_campaign(const std::filesystem::path& path, std::span<const Maneuver> maneuvers,
                    Publish mode) {
  for (std::size_t i = 0; i < maneuvers.size(); ++i) {
    const Maneuver& m = maneuvers[i];
    check_name(m.metadata().maneuver_id, "maneuver id", m);
    for (const Channel& c : m.channels()) check_name(c.name, "channel", m);
    for (std::size_t j = 0; j < i; ++j) {
      if (maneuvers[j].metadata().maneuver_id == m.metadata().maneuver_id) {
        throw InputError(in_file(path.string()),
                         "maneuvers from " + maneuvers[j].metadata().source_file + " and " +
                             m.metadata().source_file + " share the id '" +
                             m.metadata().maneuver_id + "'",
                         "give each maneuver of a campaign its own id (metadata 'maneuver')");
      }
    }
  }
  hdf5::write_file(path, mode, [&](const hdf5::Group& root) {
    root.write_string_attribute("schema", kSchema);
    root.write_string_attribute("version", kVersion);
    const hdf5::Group all = root.create_group("maneuvers");
    for (const Maneuver& m : maneuvers) write_maneuver(all, m);
  });
}

std::vector<Maneuver> read_campaign(const std::filesystem::path& path,
                                    const CheckOptions& options) {
  const std::string file = path.string();
  const hdf5::File h5 = hdf5::File::open(path);
  const hdf5::Group root = h5.root();
  if (!root.has_attribute("schema") || root.read_string_attribute("schema") != kSchema) {
    throw root.error(
        "not a tailsim campaign (root attribute schema is not '" + std::string(kSchema) + "')",
        "give a campaign file written by tailsim, or read the CSV or .mat files");
  }
  const std::string version = root.read_string_attribute("version");
  if (version.substr(0, version.find('.')) != kMajor) {
    throw root.error("campaign schema version " + version +
                         " is not readable by this tailsim, "
                         "which reads versions " +
                         kMajor + ".x",
                     "read it with the tailsim release that wrote it, or export the "
                     "maneuvers to CSV");
  }
  std::vector<Maneuver> maneuvers;
  const hdf5::Group all = root.open_group("maneuvers");
  for (const std::string& id : all.children()) {
    const hdf5::Group g = all.open_group(id);
    std::vector<Channel> channels = read_channels(g, file);
    try {
      maneuvers.emplace_back(read_metadata(g, id), std::move(channels));
    } catch (const InputError& e) {
      throw e.in_file(file);  // the invariant errors name the original source file
    }
    check_maneuver(maneuvers.back(), options, SampleOrigin{file, {}});
  }
  return maneuvers;
}

}  // namespace tailsim::flight_data

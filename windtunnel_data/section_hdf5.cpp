#include "windtunnel_data/section_hdf5.h"

#include <fmt/format.h>

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/hdf5_file.h"
#include "core/quoted_text.h"
#include "core/units.h"
#include "windtunnel_data/section_checks.h"

namespace tailsim::windtunnel_data {
namespace {

constexpr const char* kSchema = "tailsim-section-data";
constexpr const char* kVersion = "1.0";

struct Series {
  const char* name;
  std::vector<double> SectionRun::*values;
  units::Dimension dimension;
};

constexpr std::array<Series, 5> kSeries{{{"alpha", &SectionRun::alpha, units::dim::kAngle},
                                         {"Cl", &SectionRun::cl, units::dim::kNone},
                                         {"Cd", &SectionRun::cd, units::dim::kNone},
                                         {"Cm", &SectionRun::cm, units::dim::kNone},
                                         {"Ch", &SectionRun::ch, units::dim::kNone}}};

void write_run(const hdf5::Group& runs, const SectionRun& r) {
  if (r.id.empty() || r.id == "." || r.id.find('/') != std::string::npos) {
    throw std::invalid_argument(
        fmt::format("run id {} cannot name an HDF5 group", quoted_text(r.id)));
  }
  const hdf5::Group g = runs.create_group(r.id);
  g.write_string_attribute("facility", r.facility);
  g.write_string_attribute("section", r.section);
  g.write_string_attribute("ice", r.ice);
  g.write_double_attribute("speed_m_s", r.speed);
  g.write_double_attribute("reynolds", r.reynolds);
  g.write_double_attribute("elevator_rad", r.elevator);
  g.write_string_attribute("source", r.provenance.source);
  g.write_string_attribute("date", r.provenance.date);
  g.write_string_attribute("generator", r.provenance.generator);
  g.write_int_attribute("synthetic", r.provenance.synthetic ? 1 : 0);
  if (r.provenance.seed)
    g.write_int_attribute("seed", static_cast<std::int64_t>(*r.provenance.seed));
  for (const Series& s : kSeries) {
    g.write_array(s.name, r.*s.values).write_string_attribute("unit", units::si_text(s.dimension));
  }
}

SectionRun read_run(const hdf5::Group& runs, const std::string& id) {
  const hdf5::Group g = runs.open_group(id);
  SectionRun r;
  r.id = id;
  r.facility = g.read_string_attribute("facility");
  r.section = g.read_string_attribute("section");
  r.ice = g.read_string_attribute("ice");
  r.speed = g.read_double_attribute("speed_m_s");
  r.reynolds = g.read_double_attribute("reynolds");
  r.elevator = g.read_double_attribute("elevator_rad");
  r.provenance.source = g.read_string_attribute("source");
  r.provenance.date = g.read_string_attribute("date");
  r.provenance.generator = g.read_string_attribute("generator");
  r.provenance.synthetic = g.read_int_attribute("synthetic") != 0;
  if (g.has_attribute("seed")) {
    r.provenance.seed = static_cast<std::uint64_t>(g.read_int_attribute("seed"));
  }
  for (const Series& s : kSeries) {
    const hdf5::Dataset d = g.open_dataset(s.name);
    const std::string text = d.read_string_attribute("unit");
    units::Unit unit;
    try {
      unit = units::parse(text);
    } catch (const units::UnknownUnit& e) {
      throw d.error(fmt::format("unknown unit {}: {}", quoted_text(text),
                                printable_text(e.reason(), std::string::npos)),
                    "write the unit in the spelling of docs/units.md");
    }
    if (!(unit.dimension == s.dimension)) {
      throw d.error(fmt::format("unit {} is not a unit of {}", quoted_text(text),
                                units::si_text(s.dimension)),
                    "write the dataset in a unit of the right kind");
    }
    std::vector<double> values = g.read_array(s.name);
    for (double& x : values) x = unit.to_si(x);
    r.*s.values = std::move(values);
  }
  return r;
}

}  // namespace

void write_section_hdf5(const std::filesystem::path& path, const SectionDataSet& data,
                        Publish mode) {
  check_section_data(data, [&](std::size_t run, std::optional<std::size_t> point) {
    InputLocation where;
    where.file = path.string();
    where.channel = data.runs[run].id;
    where.sample = point;
    return where;
  });
  hdf5::write_file(path, mode, [&](const hdf5::Group& root) {
    root.write_string_attribute("schema", kSchema);
    root.write_string_attribute("version", kVersion);
    root.write_string_attribute("title", data.title);
    const hdf5::Group runs = root.create_group("runs");
    for (const SectionRun& r : data.runs) write_run(runs, r);
  });
}

SectionDataSet read_section_hdf5(const std::filesystem::path& path) {
  const hdf5::File file = hdf5::File::open(path);
  const hdf5::Group root = file.root();
  const std::string schema = root.read_string_attribute("schema");
  const std::string version = root.read_string_attribute("version");
  if (schema != kSchema) {
    throw root.error(fmt::format("schema {} is not '{}'", quoted_text(schema), kSchema),
                     "read this file with the tool that wrote it");
  }
  if (version.substr(0, version.find('.')) != "1") {
    throw root.error(
        fmt::format("schema version {} is not supported (this tailsim reads 1.x)", version),
        "convert the file with the tailsim that wrote it, or upgrade tailsim");
  }
  SectionDataSet data;
  data.title = root.read_string_attribute("title");
  const hdf5::Group runs = root.open_group("runs");
  for (const std::string& id : runs.children()) data.runs.push_back(read_run(runs, id));
  check_section_data(data, [&](std::size_t run, std::optional<std::size_t> point) {
    InputLocation where;
    where.file = file.name();
    where.channel = fmt::format("/runs/{}{}", data.runs[run].id, point ? "/alpha" : "");
    where.sample = point;
    return where;
  });
  return data;
}

}  // namespace tailsim::windtunnel_data

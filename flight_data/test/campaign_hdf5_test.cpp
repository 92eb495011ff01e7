#include "flight_data/campaign_hdf5.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "flight_data/read_maneuver.h"
#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;
using test::TempDir;

Channel channel(const char* name, const char* unit, std::vector<double> si) {
  return {name, units::parse(unit), std::move(si)};
}

CheckOptions no_required() {
  CheckOptions options;
  options.required_channels = {};
  return options;
}

// Everything Metadata can hold, with awkward doubles (not exact in decimal).
Maneuver full() {
  Metadata md;
  md.source_file = "/data/flight 7/run_17.csv";
  md.aircraft = "Twin Otter";
  md.maneuver_id = "17";
  md.test_date = "14Feb02";
  md.description = "0 alpha, rdr 2-1-1, ail dblet — café";
  md.configuration = {0.1 / 3.0, 0.0577479572, 1.1e6 / 7.0, IceState::iced};
  md.mass_properties =
      MassProperties{4952.3 / 3.0, 28339.1, 32887.9,
                     52148.6,      1527.97, std::array{5.23494 / 3.0, 0.01778, -0.31242}};
  md.reference_geometry = ReferenceGeometry{39.2498, 19.8100, 1.97999};
  md.other = {{"source", "x.mat"}, {"pilot", ""}, {"tail", "N607NA"}};
  const double tiny = std::numeric_limits<double>::denorm_min();
  return Maneuver(md, {channel("V", "ft/s", {73.7, 1.0 / 3.0, -0.0, 1e300}),
                       channel("t", "s", {0.0, 0.02, 0.04, 0.06}),
                       channel("alpha", "deg", {tiny, -tiny, 0.1, std::nextafter(0.1, 1.0)}),
                       channel("oat", "degC", {273.15, 280.0, 290.0, 300.0})});
}

Maneuver minimal(const char* id) {
  Metadata md;
  md.source_file = "m.mat";
  md.maneuver_id = id;
  return Maneuver(md, {channel("t", "s", {0.0, 0.5, 1.0})});
}

bool bit_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST_CASE("a campaign round trip is bit-exact, metadata included", "[campaign]") {
  const TempDir dir;
  const auto path = dir.path() / "campaign.h5";
  const std::vector<Maneuver> written{minimal("b_minimal"), full()};
  write_campaign(path, written);

  const std::vector<Maneuver> read = read_campaign(path, no_required());
  REQUIRE(read.size() == 2);
  // Sorted by id: "17" < "b_minimal".
  for (const auto& [original, copy] :
       {std::pair{&written[1], &read[0]}, std::pair{&written[0], &read[1]}}) {
    INFO(original->metadata().maneuver_id);
    CHECK(copy->metadata() == original->metadata());
    REQUIRE(copy->channels().size() == original->channels().size());
    for (std::size_t i = 0; i < original->channels().size(); ++i) {
      const Channel& a = original->channels()[i];
      const Channel& b = copy->channels()[i];
      CHECK(b.name == a.name);  // file order kept, not alphabetical
      CHECK(b.unit.text == a.unit.text);
      CHECK(b.unit.scale == a.unit.scale);
      CHECK(b.unit.offset == a.unit.offset);
      CHECK(b.unit.dimension == a.unit.dimension);
      CHECK(bit_equal(b.si, a.si));
    }
  }
  CHECK(std::signbit(read[0].values("V")[2]));  // -0.0 survives

  const hdf5::File h5 = hdf5::File::open(path);
  CHECK(h5.root().read_string_attribute("schema") == "tailsim-campaign");
  CHECK(h5.root().read_string_attribute("version") == "1.0");
  const hdf5::Dataset v = h5.root().open_group("maneuvers/17/channels").open_dataset("V");
  CHECK(v.read_string_attribute("unit") == "m/s");
  CHECK(v.read_string_attribute("source_unit") == "ft/s");

  CHECK(read_maneuvers(path, no_required()).size() == 2);
}

TEST_CASE("read_campaign refuses another schema or an unknown major version", "[campaign]") {
  const TempDir dir;
  const auto future = dir.path() / "future.h5";
  hdf5::write_file(future, Publish::replace, [](const hdf5::Group& root) {
    root.write_string_attribute("schema", "tailsim-campaign");
    root.write_string_attribute("version", "2.0");
    root.create_group("maneuvers");
  });
  const InputError e = input_error_from([&] { read_campaign(future); });
  CHECK(e.where().file == future.string());
  CHECK_THAT(e.problem(), Catch::Matchers::Contains("version 2.0"));
  CHECK_THAT(e.problem(), Catch::Matchers::Contains("reads versions 1.x"));

  const auto minor = dir.path() / "minor.h5";
  hdf5::write_file(minor, Publish::replace, [](const hdf5::Group& root) {
    root.write_string_attribute("schema", "tailsim-campaign");
    root.write_string_attribute("version", "1.7");
    root.create_group("maneuvers");
  });
  CHECK(read_campaign(minor).empty());

  const auto table = dir.path() / "table.h5";
  hdf5::write_file(table, Publish::replace, [](const hdf5::Group& root) {
    root.write_string_attribute("schema", "tailsim-table");
  });
  CHECK_THAT(input_error_from([&] { read_campaign(table); }).problem(),
             Catch::Matchers::Contains("not a tailsim campaign"));
}

TEST_CASE("a failed campaign write leaves no file", "[campaign]") {
  const TempDir dir;
  const auto path = dir.path() / "c.h5";

  const std::vector<Maneuver> same_id{minimal("x"), minimal("x")};
  CHECK_THAT(input_error_from([&] { write_campaign(path, same_id); }).problem(),
             Catch::Matchers::Contains("share the id 'x'"));
  const std::vector<Maneuver> slash{minimal("a/b")};
  CHECK_THAT(input_error_from([&] { write_campaign(path, slash); }).problem(),
             Catch::Matchers::Contains("cannot name an HDF5 object"));

  // A failure inside HDF5 half-way through: an attribute is limited to 64 KiB, and each
  // variable-length string takes 16 bytes of it, so 5000 other keys do not fit.
  Metadata md = full().metadata();
  md.maneuver_id = "huge";
  md.other.assign(5000, {"key", "value"});
  const std::vector<Maneuver> too_big{minimal("a"), Maneuver(md, full().channels())};
  CHECK_NOTHROW(input_error_from([&] { write_campaign(path, too_big); }));
  CHECK(std::filesystem::is_empty(dir.path()));  // no target, no temporary left

  // no_clobber refuses an existing file and leaves it as it was.
  const std::vector<Maneuver> one{minimal("a")};
  write_campaign(path, one);
  const std::vector<Maneuver> other{minimal("b")};
  CHECK_NOTHROW(input_error_from([&] { write_campaign(path, other, Publish::no_clobber); }));
  CHECK(read_campaign(path, no_required()).front().metadata().maneuver_id == "a");
}

TEST_CASE("read_campaign runs the maneuver checks and names the campaign file", "[campaign]") {
  const TempDir dir;
  const auto path = dir.path() / "nan.h5";
  Metadata md;
  md.source_file = "orig.csv";
  md.maneuver_id = "with_nan";
  const std::vector<Maneuver> bad{
      Maneuver(md, {channel("t", "s", {0, 1, 2}), channel("alpha", "deg", {0, std::nan(""), 0})})};
  write_campaign(path, bad);
  const InputError e = input_error_from([&] { read_campaign(path, no_required()); });
  CHECK(e.where().file == path.string());
  CHECK(e.where().channel == "alpha");
  CHECK(e.where().sample == 1u);

  const InputError required = input_error_from([&] { read_campaign(path); });
  CHECK(required.where().channel == "V");
}

}  // namespace
}  // namespace tailsim::flight_data

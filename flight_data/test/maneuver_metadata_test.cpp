#include "flight_data/maneuver_metadata.h"

#include <catch2/catch.hpp>

#include <vector>

#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;

// Published conversion factors (NIST SP 811, Appendix B), given to 7 digits there.
constexpr double kSlugKg = 14.59390;
constexpr double kSlugFt2KgM2 = 1.355818;
constexpr double kHorsepowerW = 745.6999;
constexpr double kSevenDigits = 1e-6;

MetadataEntry entry(std::string key, std::string value, std::size_t line) {
  InputLocation where;
  where.file = "dir/run_07.csv";
  where.line = line;
  return {std::move(key), std::move(value), where};
}

Channel channel(const char* name, const char* unit, std::vector<double> in_unit) {
  const units::Unit u = units::parse(unit);
  for (double& x : in_unit) x = u.to_si(x);
  return {name, u, std::move(in_unit)};
}

TEST_CASE("the maneuver id is the maneuver key, else the file stem", "[metadata]") {
  const std::vector<MetadataEntry> named{entry("maneuver", "17", 1)};
  CHECK(make_metadata("dir/run_07.csv", named, {}).maneuver_id == "17");
  for (const char* empty : {"", "[]", "  "}) {
    const std::vector<MetadataEntry> e{entry("maneuver", empty, 1)};
    CHECK(make_metadata("dir/run_07.csv", e, {}).maneuver_id == "run_07");
  }
  CHECK(make_metadata("dir/run_07.mat", {}, {}).maneuver_id == "run_07");
}

TEST_CASE("named keys fill their fields, the others are kept in order", "[metadata]") {
  const std::vector<MetadataEntry> entries{
      entry("source", "x.mat", 1), entry("aircraft", "Twin Otter", 2),
      entry("test_date", "[]", 3), entry("description", " rdr 2-1-1 ", 4),
      entry("pilot", "[]", 5),     entry("ice", "iced", 6),
      entry("tail", "N607NA", 7)};
  const Metadata m = make_metadata("dir/run_07.csv", entries, {});
  CHECK(m.source_file == "dir/run_07.csv");
  CHECK(m.aircraft == "Twin Otter");
  CHECK(m.test_date.empty());
  CHECK(m.description == "rdr 2-1-1");
  CHECK(m.configuration.ice == IceState::iced);
  CHECK(m.other == std::vector<std::pair<std::string, std::string>>{
                       {"source", "x.mat"}, {"pilot", ""}, {"tail", "N607NA"}});
}

TEST_CASE("a bad ice state or a repeated key is an error at its line", "[metadata]") {
  const std::vector<MetadataEntry> bad_ice{entry("aircraft", "x", 1), entry("ice", "rime", 2)};
  const InputError e = input_error_from([&] { make_metadata("run.csv", bad_ice, {}); });
  CHECK(e.where().file == "dir/run_07.csv");
  CHECK(e.where().line == 2u);
  CHECK(e.problem() == "metadata 'ice': 'rime' is not an ice state");

  const std::vector<MetadataEntry> twice{entry("maneuver", "1", 1), entry("maneuver", "2", 3)};
  const InputError d = input_error_from([&] { make_metadata("run.csv", twice, {}); });
  CHECK(d.where().line == 3u);
  CHECK(d.problem() == "metadata key 'maneuver' is given twice");
}

TEST_CASE("mass properties, geometry and configuration are channel means", "[metadata]") {
  const std::vector<Channel> channels{channel("t", "s", {0, 1}),
                                      channel("mass", "slug", {340, 338}),
                                      channel("Ixx", "slug-ft2", {20902, 20902}),
                                      channel("Iyy", "slug-ft2", {24257, 24257}),
                                      channel("Izz", "slug-ft2", {38463, 38463}),
                                      channel("Ixz", "slug-ft2", {1127, 1127}),
                                      channel("S", "ft2", {422.48, 422.48}),
                                      channel("b", "ft", {65, 65}),
                                      channel("cbar", "ft", {6.5, 6.5}),
                                      channel("te_flap", "deg", {10, 20}),
                                      channel("CT", "1", {0.05, 0.07})};
  const Metadata m = make_metadata("f.mat", {}, channels);
  REQUIRE(m.mass_properties);
  CHECK(m.mass_properties->mass_kg == Approx(339 * kSlugKg).epsilon(kSevenDigits));
  CHECK(m.mass_properties->ixx_kg_m2 == Approx(20902 * kSlugFt2KgM2).epsilon(kSevenDigits));
  CHECK(m.mass_properties->ixz_kg_m2 == Approx(1127 * kSlugFt2KgM2).epsilon(kSevenDigits));
  CHECK(!m.mass_properties->cg_m);  // no xcg, ycg, zcg channels
  REQUIRE(m.reference_geometry);
  // ft = 0.3048 m exactly; one rounding in the product, one in the mean's division.
  CHECK(m.reference_geometry->area_m2 == Approx(422.48 * 0.3048 * 0.3048).epsilon(1e-15));
  CHECK(m.reference_geometry->span_m == Approx(65 * 0.3048).epsilon(1e-15));
  CHECK(m.reference_geometry->chord_m == Approx(6.5 * 0.3048).epsilon(1e-15));
  REQUIRE(m.configuration.flap_rad);
  CHECK(*m.configuration.flap_rad == Approx(15 * 0.017453292519943295).epsilon(1e-15));
  REQUIRE(m.configuration.thrust_coefficient);
  CHECK(*m.configuration.thrust_coefficient == Approx(0.06).epsilon(1e-15));
  CHECK(!m.configuration.power_w);
}

TEST_CASE("<channel>_<unit> keys give quantities that have no channel", "[metadata]") {
  const std::vector<MetadataEntry> entries{
      entry("mass_slug", "339", 1),      entry("Ixx_slug-ft2", "20902", 2),
      entry("Iyy_slug-ft2", "24257", 3), entry("Izz_slug-ft2", "38463", 4),
      entry("Ixz_slug-ft2", "1127", 5),  entry("xcg_in", "206.1", 6),
      entry("ycg_in", "0.7", 7),         entry("zcg_in", "12.3", 8),
      entry("S_ft2", "[]", 9),           entry("power_hp", "1100", 10),
      entry("b_ft", "65", 11),           entry("cbar_ft", "6.5", 12)};
  const std::vector<Channel> channels{channel("t", "s", {0, 1}), channel("S", "ft2", {400, 400})};
  const Metadata m = make_metadata("f.csv", entries, channels);
  REQUIRE(m.mass_properties);
  CHECK(m.mass_properties->mass_kg == Approx(339 * kSlugKg).epsilon(kSevenDigits));
  REQUIRE(m.mass_properties->cg_m);
  CHECK((*m.mass_properties->cg_m)[0] == Approx(206.1 * 0.0254).epsilon(1e-15));
  REQUIRE(m.configuration.power_w);
  CHECK(*m.configuration.power_w == Approx(1100 * kHorsepowerW).epsilon(kSevenDigits));
  REQUIRE(m.reference_geometry);  // S from its channel, b and cbar from keys
  CHECK(m.reference_geometry->area_m2 == Approx(400 * 0.3048 * 0.3048).epsilon(1e-15));
  CHECK(m.reference_geometry->span_m == Approx(65 * 0.3048).epsilon(1e-15));
  CHECK(m.other.size() == entries.size());  // the keys are kept as written, too
}

TEST_CASE("a quantity key with a wrong unit or a non-number is an error at its line",
          "[metadata]") {
  const std::vector<MetadataEntry> wrong_unit{entry("mass_ft", "3", 4)};
  const InputError u = input_error_from([&] { make_metadata("f.csv", wrong_unit, {}); });
  CHECK(u.where().line == 4u);
  CHECK_THAT(u.problem(), Catch::Matchers::Contains("does not fit channel 'mass'"));

  const std::vector<MetadataEntry> not_number{entry("b_ft", "sixty", 5)};
  const InputError n = input_error_from([&] { make_metadata("f.csv", not_number, {}); });
  CHECK(n.where().line == 5u);
  CHECK(n.problem() == "metadata 'b_ft': 'sixty' is not a finite number");
}

}  // namespace
}  // namespace tailsim::flight_data

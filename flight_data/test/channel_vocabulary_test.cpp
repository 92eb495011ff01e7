#include "flight_data/channel_vocabulary.h"

#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;

TEST_CASE("known channels have the dimension of their usual flight-test unit", "[vocabulary]") {
  // The units SIDPAC writes (fds.varunits of the NASA Twin Otter files), parsed
  // independently of the vocabulary's own dimension table.
  const std::pair<const char*, const char*> usual[] = {
      {"t", "s"},           {"time", "s"},
      {"V", "ft/s"},        {"beta", "deg"},
      {"alpha", "deg"},     {"p", "deg/s"},
      {"q", "deg/s"},       {"r", "deg/s"},
      {"phi", "deg"},       {"theta", "deg"},
      {"psi", "deg"},       {"ax", "g"},
      {"ay", "g"},          {"az", "g"},
      {"elevator", "deg"},  {"aileron", "deg"},
      {"rudder", "deg"},    {"te_flap", "deg"},
      {"le_flap", "deg"},   {"qbar", "psf"},
      {"mach", "1"},        {"rho", "slug/ft3"},
      {"alt", "ft"},        {"lon_stick", "in"},
      {"lat_stick", "in"},  {"rudder_pedal", "in"},
      {"throttle", "deg"},  {"thrust", "lbf"},
      {"thrust2", "lbf"},   {"thrust3", "lbf"},
      {"thrust4", "lbf"},   {"pdot", "dps2"},
      {"qdot", "deg/s2"},   {"rdot", "deg/s2"},
      {"xcg", "in"},        {"ycg", "in"},
      {"zcg", "in"},        {"mass", "slug"},
      {"Ixx", "slug-ft2"},  {"Iyy", "slug-ft2"},
      {"Izz", "slug-ft2"},  {"Ixz", "slug-ft2"},
      {"ax_meas", "g"},     {"ay_meas", "g"},
      {"az_meas", "g"},     {"alphadot", "dps"},
      {"betadot", "deg/s"}, {"roll_tv", "deg"},
      {"pitch_tv", "deg"},  {"yaw_tv", "deg"},
      {"CX", "1"},          {"CY", "1"},
      {"CZ", "1"},          {"Cl", "1"},
      {"Cm", "1"},          {"Cn", "1"},
      {"CD", "1"},          {"CYw", "1"},
      {"CL", "1"},          {"CT", "1"},
      {"phat", "1"},        {"qhat", "1"},
      {"rhat", "1"},        {"u", "fps"},
      {"v", "ft/s"},        {"w", "ft/s"},
      {"S", "ft2"},         {"b", "ft"},
      {"cbar", "ft"},       {"power", "hp"},
  };
  CHECK(known_channels().size() == std::size(usual));
  for (const auto& [name, unit] : usual) {
    INFO(name << " in " << unit);
    const KnownChannel* k = find_known_channel(name);
    REQUIRE(k != nullptr);
    CHECK(k->dimension == units::parse(unit).dimension);
    CHECK_NOTHROW(channel_unit(name, unit, {}));
  }
  std::set<std::string_view> names;
  for (const KnownChannel& k : known_channels()) names.insert(k.name);
  CHECK(names.size() == known_channels().size());
}

TEST_CASE("names are case-sensitive: Cl is roll moment, CL lift, ALPHA unknown", "[vocabulary]") {
  REQUIRE(find_known_channel("Cl") != nullptr);
  REQUIRE(find_known_channel("CL") != nullptr);
  CHECK(find_known_channel("Cl")->description != find_known_channel("CL")->description);
  CHECK(find_known_channel("ALPHA") == nullptr);
}

TEST_CASE("a known channel in a unit of the wrong dimension is an input error", "[vocabulary]") {
  InputLocation where;
  where.file = "f.csv";
  where.line = 1;
  where.column = 3;
  where.channel = "alpha";
  const InputError e = input_error_from([&] { channel_unit("alpha", "ft", where); });
  CHECK(e.where().file == "f.csv");
  CHECK(e.where().line == 1u);
  CHECK(e.where().column == 3u);
  CHECK(e.where().channel == "alpha");
  CHECK(e.problem() ==
        "unit 'ft' (m) does not fit channel 'alpha' (angle of attack; expected: angle, SI rad)");
  CHECK_THAT(e.fix(), Catch::Matchers::Contains("alpha_rad"));

  // Angles are a dimension of their own, so a rate in 1/s is caught too.
  CHECK_THAT(input_error_from([] { channel_unit("q", "1/s", {}); }).problem(),
             Catch::Matchers::Contains("expected: angular rate, SI rad/s"));
  CHECK_THAT(input_error_from([] { channel_unit("CX", "deg", {}); }).problem(),
             Catch::Matchers::Contains("expected: dimensionless, SI 1"));
}

TEST_CASE("unknown channels keep any unit that parses, unknown units are refused", "[vocabulary]") {
  CHECK(channel_unit("probe_temp", "degC", {}).offset == 273.15);
  const InputError e = input_error_from([] { channel_unit("probe", "furlong", {}); });
  CHECK_THAT(e.problem(), Catch::Matchers::Contains("unknown unit 'furlong'"));
  CHECK_THAT(input_error_from([] { channel_unit("V", "lb", {}); }).problem(),
             Catch::Matchers::Contains("ambiguous"));
}

}  // namespace
}  // namespace tailsim::flight_data

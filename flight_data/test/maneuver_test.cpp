#include "flight_data/maneuver.h"

#include <catch2/catch.hpp>

#include <vector>

#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;

Metadata named(const char* id) {
  Metadata md;
  md.source_file = "f1.csv";
  md.maneuver_id = id;
  return md;
}

Channel channel(const char* name, const char* unit, std::vector<double> si) {
  return {name, units::parse(unit), std::move(si)};
}

TEST_CASE("Maneuver accessors: samples, duration, median interval, rate", "[maneuver]") {
  // Steps 0.1, 0.1, 0.15, 0.1: the median 0.1 ignores the one long step.
  const Maneuver m(named("a"), {channel("alpha", "deg", {1, 2, 3, 4, 5}),
                                channel("t", "s", {0.0, 0.1, 0.2, 0.35, 0.45})});
  CHECK(m.samples() == 5);
  CHECK(m.duration_s() == 0.45);
  CHECK(m.sample_interval_s() == Approx(0.1).epsilon(1e-14));  // differences of decimals
  CHECK(m.rate_hz() == Approx(10.0).epsilon(1e-14));
  CHECK(m.time()[3] == 0.35);
  CHECK(m.channels()[0].name == "alpha");  // file order kept, t need not be first
  CHECK(m.has("alpha"));
  CHECK(!m.has("beta"));
  CHECK(m.values("alpha")[4] == 5.0);

  // Even number of steps 1, 2, 3, 4 (unsorted): median (2 + 3) / 2.
  const Maneuver even(named("b"), {channel("t", "s", {0, 3, 7, 8, 10})});
  CHECK(even.sample_interval_s() == 2.5);
}

TEST_CASE("Maneuver::channel names the maneuver, file and the channels it has", "[maneuver]") {
  const Maneuver m(named("f1_017"), {channel("t", "s", {0, 1}), channel("V", "ft/s", {1, 2})});
  const InputError e = input_error_from([&] { m.channel("beta"); });
  CHECK(e.where().file == "f1.csv");
  CHECK(e.where().channel == "beta");
  CHECK(e.problem() == "maneuver 'f1_017' has no channel 'beta'; it has: t, V");
}

TEST_CASE("Maneuver enforces its invariants", "[maneuver]") {
  const InputError no_t = input_error_from([] {
    Maneuver(named("x"), {channel("alpha", "deg", {1, 2})});
  });
  CHECK(no_t.where().channel == "t");
  CHECK(no_t.where().file == "f1.csv");

  const InputError one_sample =
      input_error_from([] { Maneuver(named("x"), {channel("t", "s", {0})}); });
  CHECK(one_sample.problem() == "maneuver 'x': has 1 sample(s)");

  const InputError length = input_error_from([] {
    Maneuver(named("x"), {channel("t", "s", {0, 1, 2}), channel("q", "deg/s", {1, 2})});
  });
  CHECK(length.where().channel == "q");
  CHECK(length.problem() == "maneuver 'x': has 2 samples but t has 3");

  const InputError twice = input_error_from([] {
    Maneuver(named("x"), {channel("t", "s", {0, 1}), channel("q", "deg/s", {1, 2}),
                          channel("q", "rad/s", {1, 2})});
  });
  CHECK(twice.where().channel == "q");
  CHECK(twice.problem() == "maneuver 'x': appears twice");
}

TEST_CASE("Maneuver::slice cuts every channel and keeps the metadata", "[maneuver]") {
  const Maneuver m(named("s"), {channel("t", "s", {0, 1, 2, 3, 4}),
                                channel("p", "deg/s", {10, 11, 12, 13, 14})});
  const Maneuver cut = m.slice(1, 4);
  CHECK(cut.samples() == 3);
  CHECK(std::vector<double>(cut.time().begin(), cut.time().end()) == std::vector<double>{1, 2, 3});
  CHECK(cut.channel("p").si == std::vector<double>{11, 12, 13});
  CHECK(cut.channel("p").unit.text == "deg/s");
  CHECK(cut.metadata() == m.metadata());

  CHECK(m.slice(3, 5).samples() == 2);
  CHECK_THAT(input_error_from([&] { m.slice(3, 6); }).problem(),
             Catch::Matchers::Contains("slice [3, 6)"));
  CHECK_NOTHROW(input_error_from([&] { m.slice(2, 3); }));
  CHECK_NOTHROW(input_error_from([&] { m.slice(4, 2); }));
}

TEST_CASE("Channel::in_source_unit undoes the SI conversion", "[maneuver]") {
  const Channel v = channel("V", "ft/s", {0.3048, 30.48});
  const std::vector<double> ft_s = v.in_source_unit();
  // One division by 0.3048: within 1 ulp of the exact quotient.
  CHECK(ft_s[0] == Approx(1.0).epsilon(2.3e-16));
  CHECK(ft_s[1] == Approx(100.0).epsilon(2.3e-16));
}

TEST_CASE("ice states convert to and from text", "[maneuver]") {
  for (const std::optional<IceState> s :
       {std::optional<IceState>{}, std::optional{IceState::clean}, std::optional{IceState::iced}}) {
    std::optional<IceState> read = IceState::iced;
    CHECK(read_ice_state(to_string(s), read));
    CHECK(read == s);
  }
  CHECK(to_string(IceState::iced) == "iced");
  CHECK(!parse_ice_state("Iced"));
  std::optional<IceState> untouched = IceState::clean;
  CHECK_FALSE(read_ice_state("Iced", untouched));
  CHECK(untouched == IceState::clean);
}

}  // namespace
}  // namespace tailsim::flight_data

#include "core/table_envelope.h"

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/units.h"

using namespace tailsim;
using Catch::Matchers::Contains;
using units::kDegree;

namespace {

std::vector<double> degrees(std::initializer_list<double> d) {
  std::vector<double> r;
  for (double x : d) r.push_back(x * kDegree);
  return r;
}

}  // namespace

TEST_CASE("a flap axis flown at 0 and 20 deg: exact statuses per breakpoint") {
  // Database flaps 0, 10, 20, 30, 40; flown 0 and 20 (as degrees turned to rad: the match
  // must survive the rounding).
  const std::vector<double> b = degrees({0, 10, 20, 30, 40});
  CHECK(value_statuses(b, degrees({0, 20}), kStatusEstimated, "", "hold_nearest") ==
        std::vector<std::string>{"estimated", "interpolated", "estimated",
                                 "extrapolated: hold_nearest", "extrapolated: hold_nearest"});
  // A builder that fills the interior flap by a rule says so.
  CHECK(value_statuses(b, degrees({0, 20}), kStatusEstimated, "highest_tested_flap",
                       "highest_tested_flap")[1] == "extrapolated: highest_tested_flap");
  // No data at all: everything extrapolated.
  CHECK(value_statuses(b, {}, kStatusEstimated, "", "hold_nearest") ==
        std::vector<std::string>(5, "extrapolated: hold_nearest"));
}

TEST_CASE("an alpha axis with data over -4.3..12.6 deg: exact statuses per breakpoint") {
  const std::vector<double> b = degrees({-20, -5, -4.3, 0, 12, 12.6, 13, 20});
  CHECK(range_statuses(b, -4.3 * kDegree, 12.6 * kDegree, kStatusReference, "mirror", "stall") ==
        std::vector<std::string>{"extrapolated: mirror", "extrapolated: mirror", "reference",
                                 "reference", "reference", "reference", "extrapolated: stall",
                                 "extrapolated: stall"});
}

TEST_CASE("an envelope must fit its table") {
  const GriddedTable t("CZq_wb", "1/rad", "",
                       {Axis{"alpha", "rad", degrees({-2, 0, 2}), OutOfRange::clamp},
                        Axis{"flap", "rad", degrees({0, 10}), OutOfRange::clamp}},
                       std::vector<double>(6, 1.0));
  TableEnvelope e{"hand-made",
                  {{"alpha", "rad", -0.03, 0.03}, {"flap", "rad", 0.0, 0.0}},
                  {{"estimated", "estimated", "estimated"}, {"estimated", "interpolated"}}};
  CHECK_NOTHROW(check_envelope(e, t, "/wing_body/CZq_wb"));
  TableEnvelope short_axis = e;
  short_axis.status[1].pop_back();
  CHECK_THROWS_WITH(check_envelope(short_axis, t, "/wing_body/CZq_wb"),
                    Contains("1 statuses along axis 'flap', which has 2"));
  TableEnvelope unknown = e;
  unknown.status[0][1] = "guessed";
  CHECK_THROWS_WITH(check_envelope(unknown, t, "/wing_body/CZq_wb"),
                    Contains("unknown breakpoint status 'guessed'"));
  TableEnvelope bare = e;
  bare.status[0][1] = "extrapolated: ";  // a rule must be named
  CHECK_THROWS_AS(check_envelope(bare, t, "/wing_body/CZq_wb"), InputError);
  TableEnvelope inverted = e;
  inverted.covered[0] = {"alpha", "rad", 0.1, -0.1};
  CHECK_THROWS_WITH(check_envelope(inverted, t, "/wing_body/CZq_wb"),
                    Contains("covered range of 'alpha'"));
}

TEST_CASE("envelope differences and the one-line summary") {
  const TableEnvelope a{"flight test",
                        {{"flap", "rad", 0.0, 10 * kDegree}},
                        {{"estimated", "estimated", "extrapolated: hold_nearest"}}};
  TableEnvelope b = a;
  CHECK(envelope_difference(&a, &b).empty());
  CHECK(envelope_difference(nullptr, nullptr).empty());
  CHECK(envelope_difference(&a, nullptr) == "not recorded in B");
  b.covered[0].max = 20 * kDegree;
  b.status[0][2] = "estimated";
  CHECK(envelope_difference(&a, &b) == "covered flap, statuses of axis 1");

  const TableGrid grid({Axis{"flap", "rad", degrees({0, 10, 20}), OutOfRange::clamp}});
  CHECK(envelope_summary(a, grid) ==
        "flight test; covered flap 0..10 deg; flap: 0..10 deg estimated, 20 deg extrapolated: "
        "hold_nearest");
}

// The mass properties a database estimated from flight records holds: the records' mean,
// the c.g. only when every record states one, nothing when a record states none.
#include "workflows/records_mass_properties.h"

#include <catch2/catch.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/units.h"

namespace {

using namespace tailsim;
using flight_data::Maneuver;

Maneuver record(std::optional<flight_data::MassProperties> mp) {
  flight_data::Metadata md;
  // From std::string, not a literal: g++ 12 warns falsely (-Wrestrict) on assigning one.
  md.source_file = std::string("m.csv");
  md.maneuver_id = std::string("m");
  md.mass_properties = mp;
  return Maneuver(md, {{"t", units::parse("s"), {0.0, 0.02}}});
}

TEST_CASE("records' mass properties: the mean, the c.g. when all state it") {
  // Two loadings chosen so the means are exact in binary: (4000 + 5000)/2 = 4500, ...
  const std::vector<Maneuver> both = {
      record(flight_data::MassProperties{4000.0, 20000.0, 30000.0, 40000.0, 1000.0,
                                         std::array<double, 3>{5.0, 0.5, 0.25}}),
      record(flight_data::MassProperties{5000.0, 22000.0, 34000.0, 44000.0, 2000.0,
                                         std::array<double, 3>{5.5, -0.5, 0.75}})};
  const std::optional<AircraftMassProperties> m = workflows::records_mass_properties(both, "two");
  REQUIRE(m);
  CHECK(m->mass == 4500.0);
  CHECK(m->ixx == 21000.0);
  CHECK(m->iyy == 32000.0);
  CHECK(m->izz == 42000.0);
  CHECK(m->ixz == 1500.0);
  REQUIRE(m->cg);
  CHECK(m->cg->station == 5.25);   // x
  CHECK(m->cg->waterline == 0.5);  // z (y, the buttline, is not kept)
  CHECK(m->source == "two");

  std::vector<Maneuver> one_cg = both;
  one_cg[1] = record(flight_data::MassProperties{5000.0, 22000.0, 34000.0, 44000.0, 2000.0, {}});
  const auto no_cg = workflows::records_mass_properties(one_cg, "x");
  REQUIRE(no_cg);
  CHECK(no_cg->mass == 4500.0);
  CHECK_FALSE(no_cg->cg);

  std::vector<Maneuver> unstated = both;
  unstated.push_back(record(std::nullopt));
  CHECK_FALSE(workflows::records_mass_properties(unstated, "x"));
  CHECK_FALSE(workflows::records_mass_properties({}, "x"));
}

}  // namespace

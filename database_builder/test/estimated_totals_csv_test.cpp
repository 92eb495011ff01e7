// The estimated-totals CSV: the shipped reference file is the reference totals; round
// trip; strict columns and header.
#include "database_builder/estimated_totals_csv.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <string>

#include "core/input_error.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/temp_dir.h"

using namespace tailsim;
using namespace tailsim::database_builder;
using namespace tailsim::synthetic;

namespace {

// Degrees are written with 17 digits and converted back: 1 ulp of rounding in each
// conversion, so compare to 4 ulp relative.
void same(double a, double b) {
  CHECK(std::abs(a - b) <= 4e-16 * std::max(std::abs(a), std::abs(b)));
}

void same(const EstimatedTotals& a, const EstimatedTotals& b) {
  REQUIRE(a.configurations.size() == b.configurations.size());
  CHECK(a.cx_includes_thrust == b.cx_includes_thrust);
  for (std::size_t i = 0; i < a.configurations.size(); ++i) {
    const auto& x = a.configurations[i];
    const auto& y = b.configurations[i];
    same(x.flap, y.flap);
    same(x.thrust_coefficient, y.thrust_coefficient);
    same(x.alpha_min, y.alpha_min);
    same(x.alpha_max, y.alpha_max);
    REQUIRE(x.points.size() == y.points.size());
    for (std::size_t k = 0; k < x.points.size(); ++k) {
      const auto& p = x.points[k];
      const auto& q = y.points[k];
      same(p.alpha, q.alpha);
      same(p.elevator, q.elevator);
      for (const auto m :
           {&TotalsAtAlpha::cx, &TotalsAtAlpha::cz, &TotalsAtAlpha::cm, &TotalsAtAlpha::cz_q,
            &TotalsAtAlpha::cm_q, &TotalsAtAlpha::cz_elevator, &TotalsAtAlpha::cm_elevator}) {
        CHECK((p.*m).value == (q.*m).value);  // written with 17 digits: exact
        CHECK((p.*m).std_error == (q.*m).std_error);
      }
      CHECK(p.lateral.cn_rudder.value == q.lateral.cn_rudder.value);
      CHECK(p.lateral.cy_beta.value == q.lateral.cy_beta.value);
      REQUIRE(p.elevator_sides.has_value() == q.elevator_sides.has_value());
      if (p.elevator_sides) {
        CHECK(p.elevator_sides->cm_up.value == q.elevator_sides->cm_up.value);
        CHECK(p.elevator_sides->cm_up.std_error == q.elevator_sides->cm_up.std_error);
        CHECK(p.elevator_sides->cm_down.value == q.elevator_sides->cm_down.value);
        CHECK(p.elevator_sides->cm_down.std_error == q.elevator_sides->cm_down.std_error);
      }
    }
  }
}

std::string shipped() {
  return std::string(TAILSIM_SOURCE_DIR) + "/data/campaigns/reference_totals.csv";
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("the shipped totals file holds the reference totals", "[totals_csv]") {
  same(read_estimated_totals_csv(shipped()), reference_twin_otter_totals());
}

TEST_CASE("estimated totals round trip through CSV", "[totals_csv]") {
  const test::TempDir dir;
  EstimatedTotals t = reference_twin_otter_totals();
  t.cx_includes_thrust = true;
  t.configurations[2].points[3].cm_q = {-33.3, 1.25};
  const auto path = dir.path() / "t.csv";
  write_estimated_totals_csv(path, t);
  same(read_estimated_totals_csv(path), t);
}

TEST_CASE("Cm's elevator slopes per side round trip, and a partial set is refused",
          "[totals_csv]") {
  const test::TempDir dir;
  EstimatedTotals t = reference_twin_otter_totals();
  // One configuration with slopes per side, the others without: their cells stay empty.
  for (auto& p : t.configurations[1].points)
    p.elevator_sides = ElevatorSides{{-1.9 + p.alpha, 0.021}, {-1.5, 0.034}};
  const auto path = dir.path() / "sides.csv";
  write_estimated_totals_csv(path, t);
  same(read_estimated_totals_csv(path), t);
  const std::string text = text_of(path);
  CHECK(text.find("Cmde_down_se_per_rad") != std::string::npos);
  // Three of the four columns.
  std::string partial = text;
  partial.replace(partial.find(",Cmde_down_se_per_rad"), 21, "");
  const auto bad = dir.write("partial.csv", partial);
  CHECK_THROWS_WITH(read_estimated_totals_csv(bad), Catch::Contains("incomplete"));
  // Without any, the file has none of the columns (the shipped format, unchanged).
  const auto none = dir.path() / "none.csv";
  write_estimated_totals_csv(none, reference_twin_otter_totals());
  CHECK(text_of(none).find("Cmde_up") == std::string::npos);
}

TEST_CASE("the totals CSV is read strictly", "[totals_csv]") {
  const test::TempDir dir;
  const std::string good = text_of(shipped());
  const auto refused = [&](std::string text, const std::string& says) {
    const auto p = dir.write("bad.csv", text);
    try {
      read_estimated_totals_csv(p);
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(std::string(e.what()).find(says) != std::string::npos);
    }
  };
  std::string unknown = good;
  unknown.replace(unknown.find("CZq_per_rad"), 11, "CZq_per_deg");
  refused(unknown, "CZq_per_deg");
  std::string schema = good;
  schema.replace(schema.find("1.0"), 3, "2.0");
  refused(schema, "schema");
  std::string number = good;
  const auto row = number.find("\n0,0,") + 1;
  number.replace(row, 3, "x,0");
  refused(number, "not a finite number");
  std::string missing = good;  // drop the last configuration: the grid is incomplete
  const auto last = missing.find("\n10,0.14");
  REQUIRE(last != std::string::npos);
  missing.erase(last + 1);
  refused(missing, "complete grid");
}

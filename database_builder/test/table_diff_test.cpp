#include "database_builder/table_diff.h"

#include <catch2/catch.hpp>
#include <cmath>

namespace {

using namespace tailsim;
using namespace tailsim::database_builder;

GriddedTable t1(std::vector<double> b, std::vector<double> v, const char* unit = "1") {
  return GriddedTable("T", unit, "", {Axis{"alpha", "rad", std::move(b)}}, std::move(v));
}

TEST_CASE("diff on one grid: max, where and RMS by hand") {
  // Changes 0, 0.5, -2, 1 at alpha 0..3: max 2 at alpha = 2, RMS sqrt(5.25 / 4).
  const GriddedTable a = t1({0, 1, 2, 3}, {1, 1, 1, 1});
  const GriddedTable b = t1({0, 1, 2, 3}, {1, 1.5, -1, 2});
  const TableDifference d = diff_tables("/x/T", a, b);
  CHECK(d.status == DiffStatus::compared);
  CHECK_FALSE(d.resampled);
  CHECK(d.points == 4);
  CHECK(d.max_abs == 2.0);
  REQUIRE(d.where.size() == 1);
  CHECK(d.where[0].axis == "alpha");
  CHECK(d.where[0].value == 2.0);
  CHECK(d.value_a == 1.0);
  CHECK(d.value_b == -1.0);
  CHECK(d.rms == Approx(std::sqrt(5.25 / 4.0)).epsilon(1e-15));
}

TEST_CASE("diff across grids resamples B at A's breakpoints, clamped") {
  // B = 2 alpha on [0, 2] (two points); A = alpha^2 on 0, 1, 2, 3. B at A's points,
  // clamped beyond 2: 0, 2, 4, 4; changes 0, 1, 0, -5: max 5 at alpha = 3.
  const GriddedTable a = t1({0, 1, 2, 3}, {0, 1, 4, 9});
  const GriddedTable b = t1({0, 2}, {0, 4});
  const TableDifference d = diff_tables("/x/T", a, b);
  CHECK(d.resampled);
  CHECK(d.max_abs == 5.0);
  CHECK(d.where[0].value == 3.0);
  CHECK(d.rms == Approx(std::sqrt(26.0 / 4.0)).epsilon(1e-15));
}

TEST_CASE("diff in 2-D names every coordinate of the maximum") {
  const std::vector<Axis> axes = {Axis{"alpha", "rad", {0, 1}},
                                  Axis{"elevator", "rad", {-1, 0, 1}}};
  const GriddedTable a("T", "1", "", axes, {0, 0, 0, 0, 0, 0});
  const GriddedTable b("T", "1", "", axes, {0, 0, 0, 0.1, -0.3, 0.2});  // max at (1, 0)
  const TableDifference d = diff_tables("/T", a, b);
  REQUIRE(d.where.size() == 2);
  CHECK(d.where[0].value == 1.0);
  CHECK(d.where[1].axis == "elevator");
  CHECK(d.where[1].value == 0.0);
  CHECK(d.max_abs == 0.3);
}

TEST_CASE("tables with other axes or units are incomparable") {
  const GriddedTable a = t1({0, 1}, {0, 1});
  CHECK(diff_tables("/T", a, t1({0, 1}, {0, 1}, "rad")).status == DiffStatus::incomparable);
  const GriddedTable other("T", "1", "", {Axis{"beta", "rad", {0, 1}}}, {0, 1});
  CHECK(diff_tables("/T", a, other).status == DiffStatus::incomparable);
}

}  // namespace

TEST_CASE("a point filter limits the diff to the points it accepts") {
  // Changes 0, 0.5, -2, 1 at alpha 0..3; only alpha <= 1 included: max 0.5 at alpha 1,
  // RMS sqrt(0.25 / 2); accepting nothing compares no point.
  const GriddedTable a = t1({0, 1, 2, 3}, {1, 1, 1, 1});
  const GriddedTable b = t1({0, 1, 2, 3}, {1, 1.5, -1, 2});
  const TableDifference d = diff_tables(
      "/x/T", a, b, [](std::span<const AxisCoordinate> p) { return p[0].value <= 1.0; });
  CHECK(d.points == 2);
  CHECK(d.max_abs == 0.5);
  CHECK(d.where[0].value == 1.0);
  CHECK(d.rms == Approx(std::sqrt(0.25 / 2.0)).epsilon(1e-15));
  const TableDifference none =
      diff_tables("/x/T", a, b, [](std::span<const AxisCoordinate>) { return false; });
  CHECK(none.points == 0);
  CHECK(none.rms == 0.0);
}

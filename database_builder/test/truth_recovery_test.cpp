// Truth recovery (database_builder/truth_recovery.h) on a candidate made from the reference
// database by known edits: the errors it reports are the edits, counted only inside the
// tested range.
#include "database_builder/truth_recovery.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/units.h"
#include "synthetic/reference_twin_otter.h"

namespace {

using namespace tailsim;
using namespace tailsim::database_builder;
using namespace tailsim::synthetic;

// `t` with `edit(alpha, value)` applied at every grid point (alpha the first axis).
template <class Edit>
GriddedTable edited(const GriddedTable& t, Edit edit) {
  std::vector<double> v = t.values();
  const auto shape = t.grid().shape();
  std::size_t inner = 1;
  for (std::size_t i = 1; i < shape.size(); ++i) inner *= shape[i];
  for (std::size_t k = 0; k < v.size(); ++k)
    v[k] = edit(t.grid().axes()[0].breakpoints[k / inner], v[k]);
  return GriddedTable(t.name(), t.unit(), t.description(), t.grid().axes(), std::move(v));
}

TEST_CASE("truth recovery reports the edits inside the tested range only", "[recovery]") {
  const AeroDatabase truth = reference_twin_otter();
  const double d5 = 5.0 * units::kDegree;
  // CZ_wb: +0.01 up to 5 deg alpha, +1 above (outside the tested range below); Cl_p: -0.02
  // everywhere.
  WingBodyTables wb = truth.wing_body();
  wb.cz = edited(wb.cz, [&](double a, double v) { return v + (a <= d5 + 1e-12 ? 0.01 : 1.0); });
  LateralTables lat = truth.lateral();
  lat.cl_p = edited(lat.cl_p, [](double, double v) { return v - 0.02; });
  const AeroDatabase candidate(truth.identity(), truth.wing(), truth.tail_geometry(), wb,
                               truth.tail(IceState::clean), truth.tail(IceState::iced),
                               truth.downwash(), lat);
  // Tested: flap 0, CT 0, alpha -2..5 deg.
  EstimatedTotals tested;
  TotalsConfiguration c;
  c.flap = 0.0;
  c.thrust_coefficient = 0.0;
  c.alpha_min = -2.0 * units::kDegree;
  c.alpha_max = d5;
  tested.configurations.push_back(c);

  const auto result = truth_recovery(candidate, truth, tested);
  REQUIRE(result.size() == recovered_table_paths().size());
  // Alpha breakpoints of the CZ_wb grid inside [-2, 5] deg (counted here from the grid).
  std::size_t inside = 0;
  for (const double a : truth.wing_body().cz.grid().axes()[0].breakpoints)
    if (a >= c.alpha_min - 1e-12 && a <= c.alpha_max + 1e-12) ++inside;
  REQUIRE(inside >= 2);
  for (const TableDifference& d : result) {
    INFO(d.path);
    CHECK(d.status == DiffStatus::compared);
    if (d.path == "/wing_body/CZ_wb") {
      CHECK(d.points == inside);  // one flap, one CT
      CHECK(d.max_abs == Approx(0.01).epsilon(1e-12));
      CHECK(d.rms == Approx(0.01).epsilon(1e-12));
    } else if (d.path == "/lateral/Cl_p") {
      CHECK(d.max_abs == Approx(0.02).epsilon(1e-12));
    } else {
      CHECK(d.max_abs == 0.0);
    }
  }
}

TEST_CASE("a flap setting without estimates is outside the tested range", "[recovery]") {
  const AeroDatabase truth = reference_twin_otter();
  EstimatedTotals tested;
  TotalsConfiguration c;
  c.flap = 7.0 * units::kDegree;  // not a breakpoint of the reference
  c.alpha_min = -0.1;
  c.alpha_max = 0.1;
  tested.configurations.push_back(c);
  for (const TableDifference& d : truth_recovery(truth, truth, tested)) CHECK(d.points == 0);
}

}  // namespace

// Tail stall and hinge-moment break angles (tail_limits.h) on a synthetic tail whose
// stall and break points are known by construction, and on the reference database.
#include "simulator/tail_limits.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "core/input_error.h"
#include "core/units.h"
#include "synthetic/reference_twin_otter.h"

namespace {

using namespace tailsim;
using namespace tailsim::simulator;
constexpr double kDeg = units::kDegree;

// Elevator columns and their known angles (deg): stall -10, -12, -14 at de = -0.2, 0, +0.2;
// hinge break 2 deg above the stall.
const std::vector<double> kElevators{-0.2, 0.0, 0.2};
double stall_deg(double de) { return de == -0.2 ? -10.0 : de == 0.0 ? -12.0 : -14.0; }

GriddedTable table(const char* name, const std::function<double(double, double)>& f) {
  std::vector<double> alpha;
  for (int d = -20; d <= 10; ++d) alpha.push_back(d * kDeg);
  std::vector<double> v;
  for (double a : alpha)
    for (double de : kElevators) v.push_back(f(a / kDeg, de));
  return GriddedTable(name, "1", "synthetic",
                      {Axis{"alpha_tail", "rad", alpha, OutOfRange::clamp},
                       Axis{"elevator", "rad", kElevators, OutOfRange::clamp}},
                      std::move(v));
}

TailTables synthetic_tail() {
  // CL_t: 0.07/deg down to the stall, then rising 0.03/deg (post-stall loss of download).
  const auto lift = [](double a, double de) {
    const double s = stall_deg(de);
    const double attached = 0.07 * std::max(a, s);
    return 0.5 * de + attached + (a < s ? 0.03 * (s - a) : 0.0);
  };
  // Ch_t: -0.006/deg down to the break, -0.0006/deg below it (a 90 % slope change), and a
  // 20 % change at +5 deg above the reference (must not count: only below the reference).
  const auto hinge = [](double a, double de) {
    const double b = stall_deg(de) + 2.0;
    double ch = -0.1 * de - 0.006 * std::max(a, b) - 0.0006 * std::min(a - b, 0.0);
    if (a > 5.0) ch -= 0.0012 * (a - 5.0);
    return ch;
  };
  const auto zero = [](double, double) { return 0.0; };
  return TailTables{table("CL_t", lift), table("CD_t", zero), table("Cm_t", zero),
                    table("Ch_t", hinge), table("eta_t_clean", zero)};
}

}  // namespace

TEST_CASE("tail limits: known stall and break on every elevator column", "[tail_limits]") {
  const TailTables tail = synthetic_tail();
  for (double de : kElevators) {
    INFO("de " << de);
    const TailLimits l = tail_limits(tail, de);
    REQUIRE(l.stall.found);
    REQUIRE(l.hinge_break.found);
    // Breakpoints are whole degrees built from the same integers: exact to rounding.
    CHECK(l.stall.alpha_tail == Approx(stall_deg(de) * kDeg).margin(1e-12));
    CHECK(l.hinge_break.alpha_tail == Approx((stall_deg(de) + 2.0) * kDeg).margin(1e-12));
    CHECK(l.stall_lift == Approx(0.5 * de + 0.07 * stall_deg(de)).margin(1e-12));
  }
}

TEST_CASE("tail limits: between columns, against a dense search of the interpolated table",
          "[tail_limits]") {
  const TailTables tail = synthetic_tail();
  for (double de : {-0.15, -0.05, 0.1, 0.19}) {
    INFO("de " << de);
    // Independent: the minimum over a 0.001-deg sweep of the table itself.
    double best_a = 0.0, best_cl = 1e9;
    for (int i = 0; i >= -20000; --i) {
      const double a = i * 0.001 * kDeg;
      const double cl = tail.lift(a, de);
      if (cl < best_cl - 1e-15) best_cl = cl, best_a = a;
    }
    const TailAngle s = tail_stall_angle(tail, de);
    CHECK(s.alpha_tail == Approx(best_a).margin(1e-9));
    CHECK(tail.lift(s.alpha_tail, de) == Approx(best_cl).margin(1e-12));
  }
  // de = 0.1 is the mean of the 0 and 0.2 columns (breaks -10 and -12): the segment
  // [-11, -10] has the mean slope -0.0033 (45 % change, below 50 %), [-13, -12] -0.0006.
  CHECK(hinge_break_angle(tail, 0.1).alpha_tail == Approx(-12.0 * kDeg).margin(1e-12));
  TailLimitOptions loose;
  loose.break_fraction = 0.4;  // now the 45 % segment counts: break at its upper end, -10
  CHECK(hinge_break_angle(tail, 0.1, loose).alpha_tail == Approx(-10.0 * kDeg).margin(1e-12));
}

TEST_CASE("tail limits: not found, clamping and bad options", "[tail_limits]") {
  const TailTables tail = synthetic_tail();
  TailLimitOptions strict;
  strict.break_fraction = 0.95;  // the 90 % change is not enough
  const TailAngle b = hinge_break_angle(tail, 0.0, strict);
  CHECK_FALSE(b.found);
  CHECK(b.alpha_tail == Approx(-20.0 * kDeg));
  // Elevator outside the columns: clamped to the last column.
  CHECK(tail_stall_angle(tail, 0.5).alpha_tail == Approx(-14.0 * kDeg).margin(1e-12));
  strict.break_fraction = 0.0;
  CHECK_THROWS_AS(hinge_break_angle(tail, 0.0, strict), InputError);
  // A linear lift curve has no interior minimum.
  const auto linear = [](double a, double) { return 0.07 * a; };
  TailTables flat = tail;
  flat.lift = table("CL_t", linear);
  CHECK_FALSE(tail_stall_angle(flat, 0.0).found);
}

TEST_CASE("tail limits: reference database, iced tail stalls and breaks earlier", "[tail_limits]") {
  const AeroDatabase db = synthetic::reference_twin_otter();
  for (double de_deg : {-10.0, 0.0, 10.0}) {
    const double de = de_deg * kDeg;
    const TailLimits clean = tail_limits(db.tail(IceState::clean), de);
    const TailLimits iced = tail_limits(db.tail(IceState::iced), de);
    INFO("de " << de_deg << ": clean stall " << clean.stall.alpha_tail / kDeg << " break "
               << clean.hinge_break.alpha_tail / kDeg << "; iced stall "
               << iced.stall.alpha_tail / kDeg << " break " << iced.hinge_break.alpha_tail / kDeg);
    REQUIRE(clean.stall.found);
    REQUIRE(iced.stall.found);
    REQUIRE(iced.hinge_break.found);
    // Seed §3.2 / reference-facts §3: the iced section stalls about 10 deg earlier and with
    // less download; the break comes before (above) the stall.
    CHECK(iced.stall.alpha_tail > clean.stall.alpha_tail + 5.0 * kDeg);
    CHECK(iced.stall_lift > clean.stall_lift);
    CHECK(iced.hinge_break.alpha_tail >= iced.stall.alpha_tail);
    WARN("de " << de_deg << ": clean stall " << clean.stall.alpha_tail / kDeg << " break "
               << clean.hinge_break.alpha_tail / kDeg << "; iced stall "
               << iced.stall.alpha_tail / kDeg << " break " << iced.hinge_break.alpha_tail / kDeg);
  }
}

TEST_CASE("tail limit schedule: the exact angles on the elevator breakpoints, linear between",
          "[tail_limits]") {
  const AeroDatabase db = synthetic::reference_twin_otter();
  const TailTables& iced = db.tail(IceState::iced);
  const TailLimitSchedule s = tail_limit_schedule(iced);
  REQUIRE(s.elevator.size() >= 2);
  for (std::size_t j = 0; j < s.elevator.size(); ++j) {
    CHECK(s.stall_at(s.elevator[j]) == tail_stall_angle(iced, s.elevator[j]).alpha_tail);
    CHECK(s.hinge_break_at(s.elevator[j]) == hinge_break_angle(iced, s.elevator[j]).alpha_tail);
  }
  const double mid = 0.5 * (s.elevator[0] + s.elevator[1]);
  CHECK(s.stall_at(mid) == Approx(0.5 * (s.stall_alpha[0] + s.stall_alpha[1])).margin(1e-15));
  // Seed §6.4 (Fig. 6.9, reference-facts §2): the iced 3-D tail stalls at about -11.5 deg and
  // its hinge moment breaks at about -8 deg with positive elevator; read off a figure: +-1 deg.
  CHECK(s.stall_at(10.0 * kDeg) == Approx(-11.5 * kDeg).margin(1.0 * kDeg));
  CHECK(s.hinge_break_at(10.0 * kDeg) == Approx(-8.0 * kDeg).margin(1.0 * kDeg));
}

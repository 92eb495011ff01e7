// The tail-stall-limited V-n diagram (vn_diagram.h): against a closed form of the linear
// totals, and the seed's Ch. 8 trends on the reference database.
#include "simulator/vn_diagram.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/atmosphere.h"
#include "core/units.h"
#include "simulator/linear_database.h"
#include "simulator/trim.h"
#include "aircraft/twin_otter.h"
#include "synthetic/reference_twin_otter.h"

namespace {

using namespace tailsim;
using namespace tailsim::simulator;
constexpr double kDeg = units::kDegree;
constexpr double kG = units::kStandardGravity;
constexpr double kKt = units::kKnot;

/// Independent of trim and build-up: the steady pull-up of the linear totals at gamma = 0.
/// Along the path X cos a + Z sin a = 0 (thrust free), normal to it -Z cos a + X sin a = W n,
/// so Z = -W n cos a with n = 1 + qV/g; Cm = 0 gives de(a); a solves the Z equation
/// (Newton); then alpha_t = a (1 - eps_a) - eps0 + i_t + l_t q / V (reference-facts §7).
struct ClosedForm {
  const LinearDatabaseInput& in;
  double v, rho, weight;
  double alpha_tail(double q) const {
    const LinearDerivatives& d = in.totals;
    const double qs = 0.5 * rho * v * v * in.wing.area;
    const double qhat = q * in.wing.chord / (2.0 * v);
    const double n = 1.0 + q * v / kG;
    double a = 0.1;
    for (int i = 0; i < 60; ++i) {
      const double de = -(d.cm0 + d.cm_alpha * a + d.cm_q * qhat) / d.cm_elevator;
      const double f = qs * (d.cz0 + d.cz_alpha * a + d.cz_q * qhat + d.cz_elevator * de) +
                       weight * n * std::cos(a);
      const double df =
          qs * (d.cz_alpha - d.cz_elevator * d.cm_alpha / d.cm_elevator) - weight * n * std::sin(a);
      a -= f / df;
    }
    return a * (1.0 - in.depsilon_dalpha) - in.epsilon0 + in.tail.incidence + in.tail.arm * q / v;
  }
  /// Bisection of alpha_t(q) = limit on q in [-2, 0] rad/s.
  double pitch_rate_at(double limit) const {
    double lo = -2.0, hi = 0.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
      const double m = 0.5 * (lo + hi);
      (alpha_tail(m) > limit ? hi : lo) = m;
    }
    return 0.5 * (lo + hi);
  }
};

VnOptions options(IceState ice) {
  VnOptions o;
  o.mass = aircraft::twin_otter().mass_at(10000.0);
  o.ice = ice;
  return o;
}

}  // namespace

TEST_CASE("vn: linear database against the closed-form steady pull-up", "[vn]") {
  LinearDatabaseInput in = uiuc_twin_otter_linear();
  const VnOptions o = options(IceState::clean);
  const double kcas = 100.0 * kKt;
  const VnCondition c{.flap = 0.0, .thrust_coefficient = std::nullopt, .calibrated_airspeed = kcas};
  // The 1-g trim's alpha_t, then two limits 3 and 1.5 deg below it.
  const VnPoint p0 = vn_point(
      make_linear_database(in), c, o, [](double) { return -1.0; }, [](double) { return -1.0; });
  REQUIRE(p0.trim_status == TrimStatus::converged);
  const double stall = p0.trim_alpha_tail - 3.0 * kDeg, brk = p0.trim_alpha_tail - 1.5 * kDeg;
  // The fixture equals its linear totals (value and slopes) only at its reference point:
  // rebuild it about the stall limit point until the two coincide (as trim_test does), so
  // the remaining difference is the tail's second-order terms in l_t q / V.
  VnPoint p = p0;
  for (int k = 0; k < 8; ++k) {
    in.reference_alpha = p.stall.alpha;
    in.reference_elevator = p.stall.elevator;
    p = vn_point(
        make_linear_database(in), c, o, [&](double) { return stall; }, [&](double) { return brk; });
  }
  REQUIRE(p.stall.status == VnStatus::reached);
  REQUIRE(p.hinge_break.status == VnStatus::reached);
  const ClosedForm cf{in, p.true_airspeed, standard_atmosphere(o.altitude).density_kg_m3,
                      o.mass.mass * kG};
  const double q_stall = cf.pitch_rate_at(stall);
  const double n_stall = 1.0 + q_stall * p.true_airspeed / kG;
  WARN("closed form: q " << q_stall / kDeg << " deg/s, n " << n_stall << "; vn: q "
                         << p.stall.pitch_rate / kDeg << " n " << p.stall.load_factor);
  CHECK(p.stall.alpha_tail == Approx(stall).margin(1e-9));  // the root itself
  CHECK(p.stall.load_factor == Approx(1.0 + p.stall.pitch_rate * p.true_airspeed / kG)
                                   .margin(1e-9));  // gamma 0: n = 1 + qV/g
  CHECK(p.stall.load_factor == Approx(n_stall).margin(1e-6));
  // The break limit sits 1.5 deg from the rebuilt reference point: the fixture's own
  // second-order departure from the totals (tail rotation) is then measurable.
  const double q_break = cf.pitch_rate_at(brk);
  const double n_break = 1.0 + q_break * p.true_airspeed / kG;
  WARN("break: closed form n " << n_break << ", vn " << p.hinge_break.load_factor);
  CHECK(p.hinge_break.load_factor == Approx(n_break).margin(1e-3));
  CHECK(p.hinge_break.load_factor > p.stall.load_factor);
}

namespace {
VnGrid seed_grid() {
  VnGrid g;
  for (double f : {0.0, 10.0, 20.0, 30.0, 40.0}) g.flaps.push_back(f * kDeg);
  g.thrust_coefficients = {0.0, 0.07, 0.14};
  for (int k = 0; k < 30; ++k) g.calibrated_airspeeds.push_back((63.0 + 3.0 * k) * kKt);
  return g;
}
}  // namespace

TEST_CASE("a push-over trim past the reference tail's elevator stop is an elevator limit",
          "[vn][trim]") {
  // The tail tables end at the stops (-26.6 .. +14.2 deg) and clamp there: a steady push that
  // needs more trailing-edge-down elevator cannot converge, and stalls at the stop. That is
  // the elevator limit (the V-n diagram's elevator_limit), not a failure to converge.
  const AeroDatabase db = synthetic::reference_twin_otter();
  AircraftSetup setup;
  setup.mass = aircraft::twin_otter().analysis_mass();
  TrimRequest r;
  r.airspeed = 100.0 * kKt;
  r.calibrated = true;
  r.altitude = 7000.0 * units::kFoot;
  r.pitch_rate = -25.0 * kDeg;
  const TrimResult t = trim(db, setup, r);
  INFO(t.message << "; elevator " << t.elevator / kDeg << " deg");
  CHECK(t.status == TrimStatus::elevator_limit);
  CHECK(t.message.find("elevator limit +14.2 deg reached") != std::string::npos);
}

TEST_CASE("vn: reference database, parallel equals serial and the seed's trends", "[vn]") {
  const AeroDatabase db = synthetic::reference_twin_otter();
  VnGrid g = seed_grid();
  const std::vector<VnPoint> iced = vn_diagram(db, g, options(IceState::iced), 2);
  const std::vector<VnPoint> serial = vn_diagram(db, g, options(IceState::iced), 1);
  REQUIRE(iced.size() == 5 * 3 * 30);
  for (std::size_t i = 0; i < iced.size(); ++i) {
    CHECK(iced[i].stall.nz == serial[i].stall.nz);  // bit-identical
    CHECK(iced[i].hinge_break.nz == serial[i].hinge_break.nz);
    CHECK(iced[i].trims == serial[i].trims);
  }
  // index of (flap f, CT c, speed k) in the grid order
  const auto at = [&](std::size_t f, std::size_t c, std::size_t k) -> const VnPoint& {
    return iced[(f * 3 + c) * 30 + k];
  };
  for (std::size_t c = 0; c < 3; ++c)
    for (std::size_t k = 6; k < 30; k += 3) {  // 63 kt, flaps 0: no 1-g trim
      INFO("CT " << g.thrust_coefficients[c] << " KCAS " << 63 + 3 * k);
      // Seed Ch. 8 (Fig. 8.2): more flap, less margin (the limit nz is higher). Compared
      // where both reach the stall or are past it at trim (nz <= 1 either way).
      for (std::size_t f = 0; f + 1 < 5; ++f) {
        REQUIRE(at(f, c, k).trim_status == TrimStatus::converged);
        CHECK(at(f + 1, c, k).stall.nz > at(f, c, k).stall.nz - 0.05);
        CHECK(at(f + 1, c, k).trim_alpha_tail < at(f, c, k).trim_alpha_tail);
      }
      // Seed §6.2: the 1-g trim alpha_t falls with airspeed.
      for (std::size_t f = 0; f < 5; ++f)
        CHECK(at(f, c, k).trim_alpha_tail < at(f, c, k - 3).trim_alpha_tail);
    }
  // Seed Fig. 8.1: more power, less margin (flaps 20, where every point reaches the stall).
  for (std::size_t k = 0; k < 24; ++k) {
    CHECK(at(2, 1, k).stall.nz > at(2, 0, k).stall.nz);
    CHECK(at(2, 2, k).stall.nz > at(2, 1, k).stall.nz);
  }
  // The hinge break comes before the stall: reached at a higher load factor.
  for (const VnPoint& p : iced)
    if (p.stall.status == VnStatus::reached && p.hinge_break.status == VnStatus::reached)
      CHECK(p.hinge_break.nz > p.stall.nz);
  // Iced against clean (seed §6.2): where the iced tail stalls, its limit comes at a higher
  // nz (less negative margin) than the clean tail's, which, stalling near -20 deg, is mostly
  // elevator-limited. At flaps 0 the elevator's stop (+14.2 deg) comes first for both: an
  // elevator-limited point stops near the stop.
  VnGrid some;
  some.flaps = {0.0, 20.0 * kDeg, 40.0 * kDeg};
  some.thrust_coefficients = {0.0, 0.14};
  some.calibrated_airspeeds = {75.0 * kKt, 100.0 * kKt, 125.0 * kKt};
  const std::vector<VnPoint> clean = vn_diagram(db, some, options(IceState::clean), 2);
  const std::vector<VnPoint> ice = vn_diagram(db, some, options(IceState::iced), 2);
  for (std::size_t i = 0; i < clean.size(); ++i) {
    INFO("flap " << clean[i].condition.flap / kDeg << " CT "
                 << *clean[i].condition.thrust_coefficient << " KCAS "
                 << clean[i].condition.calibrated_airspeed / kKt << ": clean "
                 << to_string(clean[i].stall.status) << " nz " << clean[i].stall.nz << ", iced "
                 << to_string(ice[i].stall.status) << " nz " << ice[i].stall.nz);
    CHECK(clean[i].stall.status != VnStatus::at_trim);
    for (const VnPoint* p : {&clean[i], &ice[i]})
      if (p->stall.status == VnStatus::elevator_limit)
        CHECK(std::abs(p->stall.elevator - 14.2 * kDeg) < 0.5 * kDeg);  // last trim before it
    if (ice[i].stall.status != VnStatus::reached) continue;  // elevator-limited or past -1.5 g
    CHECK(ice[i].stall.nz > clean[i].stall.nz);
  }
}

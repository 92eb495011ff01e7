// The pushover assessment on hand-made histories whose answers are known by construction.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/units.h"
#include "simulator/pushover_assessment.h"
#include "synthetic/reference_twin_otter.h"

namespace tailsim::simulator {
namespace {

constexpr double kDeg = units::kDegree;

// 0..12 s at 10 Hz: nz from 1 down linearly to nz_min over 2..4 s (push from 2 s, recovery
// at 4 s), back to 1 by 5 s; alpha_t = -2 deg + 10 deg (nz - 1); q = -5 deg/s (1 - nz);
// stick force Fs = fs_trim + gradient (nz - 1) until nz reaches `lighten_at`, then held.
PushoverRun hand_run(double nz_min, double gradient, double lighten_at, double final_nz = 1.0) {
  PushoverRun r;
  r.trim.status = TrimStatus::converged;
  r.events.push_start = 2.0;
  r.events.recovery_start = 4.0;
  const double fs_trim = 50.0;
  double fs_held = 0.0;
  bool held = false;
  for (int i = 0; i <= 120; ++i) {
    const double t = 0.1 * i;
    double nz = 1.0;
    if (t > 2.0 && t <= 4.0) nz = 1.0 + (nz_min - 1.0) * (t - 2.0) / 2.0;
    if (t > 4.0 && t <= 5.0) nz = nz_min + (1.0 - nz_min) * (t - 4.0);
    if (t > 10.0) nz = final_nz;
    SimulationOutputs<double> o{};
    o.nz = nz;
    o.alpha = 2.0 * kDeg;
    o.alpha_tail = -2.0 * kDeg + 10.0 * kDeg * (nz - 1.0);
    o.q = -5.0 * kDeg * (1.0 - nz);
    o.elevator = 5.0 * kDeg;
    if (t <= 4.0 && nz <= lighten_at && !held) {
      held = true;
      fs_held = fs_trim + gradient * (nz - 1.0);
    }
    o.stick_force = held && t <= 4.0 ? fs_held : fs_trim + gradient * (nz - 1.0);
    r.history.time.push_back(t);
    r.history.outputs.push_back(o);
  }
  return r;
}

TailLimitSchedule limits(double stall_deg, double break_deg) {
  return {{-10.0 * kDeg, 10.0 * kDeg},
          {stall_deg * kDeg, stall_deg * kDeg},
          {break_deg * kDeg, break_deg * kDeg}};
}

TEST_CASE("assessment: extremes, thresholds and flags on a hand-made pushover", "[assessment]") {
  const AeroDatabase db = synthetic::reference_twin_otter();
  // Push to 0 g: alpha_t min = -12 deg at t = 4 s with q = -5 deg/s.
  const PushoverAssessment a = assess_pushover(db, hand_run(0.0, 100.0, -1.0), limits(-15, -11));
  CHECK(a.trimmed);
  CHECK(a.min_alpha_tail == Approx(-12.0 * kDeg).margin(1e-12));
  CHECK(a.min_alpha_tail_time == Approx(4.0).margin(1e-12));
  CHECK(a.q_at_min_alpha_tail == Approx(-5.0 * kDeg).margin(1e-12));
  CHECK(a.min_nz == Approx(0.0).margin(1e-12));
  CHECK(a.hinge_break);       // -12 < -11
  CHECK_FALSE(a.tail_stall);  // -12 > -15
  CHECK_FALSE(a.lightening);  // constant gradient
  CHECK_FALSE(a.reversal);
  CHECK_FALSE(a.divergent);
  CHECK_FALSE(a.departure);
  CHECK(a.gradient_reference == Approx(100.0));
  CHECK(a.gradient_min == Approx(100.0));
  CHECK(assess_pushover(db, hand_run(0.0, 100.0, -1.0), limits(-11.5, -13)).tail_stall);
}

TEST_CASE("assessment: lightening by the stated fraction, reversal, divergence", "[assessment]") {
  const AeroDatabase db = synthetic::reference_twin_otter();
  // Force held from 0.7 g on: S(nz) = 30 N / (1 - nz), least at 0 g: 30 N/g, i.e. 70 %
  // lighter than S_ref = 100 N/g (the first sample <= 0.8 g, before the hold) ->
  // lightening at a 50 % fraction, not at 75 %.
  const PushoverRun held = hand_run(0.0, 100.0, 0.7);
  PushoverCriteria c;
  const PushoverAssessment a = assess_pushover(db, held, limits(-30, -30), c);
  CHECK(a.gradient_min == Approx(30.0).epsilon(1e-9));
  CHECK(a.lightening);
  c.lightening_fraction = 0.75;
  CHECK_FALSE(assess_pushover(db, held, limits(-30, -30), c).lightening);
  // A pull (negative gradient) below 1 g is a force reversal.
  CHECK(assess_pushover(db, hand_run(0.3, -20.0, -1.0), limits(-30, -30)).reversal);
  // Ending at 0.3 g: n not returning -> divergent.
  CHECK(assess_pushover(db, hand_run(0.0, 100.0, -1.0, 0.3), limits(-30, -30)).divergent);
  // Below -1 g: departure.
  CHECK(assess_pushover(db, hand_run(-1.2, 100.0, -1.0), limits(-30, -30)).departure);
}

}  // namespace
}  // namespace tailsim::simulator

// Pushovers on the reference database: the seed's qualitative findings (Ch. 6).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <span>
#include <vector>

#include "core/units.h"
#include "simulator/pilot_gain.h"
#include "simulator/pushover_assessment.h"
#include "simulator/pushover_battery.h"
#include "simulator/pushover_run.h"
#include "simulator/simulation.h"
#include "simulator/trim.h"
#include "aircraft/twin_otter.h"
#include "synthetic/reference_twin_otter.h"

namespace tailsim::simulator {
namespace {

constexpr double kDeg = units::kDegree;

const AeroDatabase& reference() {
  static const AeroDatabase db = synthetic::reference_twin_otter();
  return db;
}

PushoverAssessment fly(double flap_deg, double kcas, IceState ice, PushoverCommandMode mode,
                       PushoverProfile profile = zero_g_pushover_profile()) {
  PushoverRequest r;
  r.weight_lb = 10000.0;
  r.loadings = aircraft::twin_otter().loadings;
  r.flap = flap_deg * kDeg;
  r.ice = ice;
  r.calibrated_airspeed = kcas * units::kKnot;
  r.command = mode;
  r.profile = profile;
  const PushoverRun run = run_pushover(reference(), r);
  return assess_pushover(reference(), run, tail_limit_schedule(reference().tail(ice)));
}

PushoverRun run(double flap_deg, double kcas, IceState ice, PushoverCommandMode mode,
                PushoverProfile profile = zero_g_pushover_profile()) {
  PushoverRequest r;
  r.weight_lb = 10000.0;
  r.loadings = aircraft::twin_otter().loadings;
  r.flap = flap_deg * kDeg;
  r.ice = ice;
  r.calibrated_airspeed = kcas * units::kKnot;
  r.command = mode;
  r.profile = profile;
  return run_pushover(reference(), r);
}

TEST_CASE("the pilot-model pushover follows the profile's events", "[pushover]") {
  const PushoverRun r = run(0.0, 100.0, IceState::clean, PushoverCommandMode::pilot);
  REQUIRE(r.trim.trimmed());
  REQUIRE_FALSE(r.left_model);
  const PushoverEvents& e = r.events;
  const SimulationHistory<double>& h = r.history;
  const auto at = [&h](double t) {
    for (std::size_t i = 0; i < h.time.size(); ++i)
      if (std::abs(h.time[i] - t) < 1e-9) return i;
    FAIL("no sample at " << t);
    return std::size_t{0};
  };
  const PushoverProfile p = zero_g_pushover_profile();
  // Event 1 is the first sample with theta >= 20 deg after the pull ramp.
  REQUIRE(e.push_start > 0.0);
  const std::size_t i1 = at(e.push_start);
  CHECK(h.outputs[i1].theta >= p.pull_theta);
  CHECK(h.outputs[i1 - 1].theta < p.pull_theta);
  // Event 2 is the first sample with nz <= 0 after event 1; recovery starts there (hold 0).
  REQUIRE(e.target_reached > e.push_start);
  const std::size_t i2 = at(e.target_reached);
  CHECK(h.outputs[i2].nz <= 0.0);
  CHECK(h.outputs[i2 - 1].nz > 0.0);
  CHECK(e.recovery_start == e.target_reached);
  // The command table was extended at the events: the pull level held up to event 1, the
  // push command -0.2 g reached one ramp later, 1 g one ramp after the recovery start.
  CHECK(r.command[i1] == Approx(p.pull_nz).margin(1e-12));
  CHECK(r.command[at(e.push_start + p.ramp)] == Approx(-0.2).margin(1e-12));
  CHECK(r.command[at(e.recovery_start + p.ramp)] == Approx(1.0).margin(1e-12));
  CHECK(h.time.back() == Approx(e.recovery_start + p.ramp + p.recovery_duration).margin(1e-9));
}

TEST_CASE("replaying the clean pilot run's stick force reproduces it", "[pushover]") {
  // In pilot mode the circuit is driven by the stick force G He_clean(alpha_t, delta_e,cmd);
  // replaying that force history open loop through the same circuit on the same clean trim
  // must give the same motion, up to the linear interpolation of the 50-Hz force samples.
  const PushoverRun pilot = run(10.0, 100.0, IceState::clean, PushoverCommandMode::pilot);
  const PushoverRun stick = run(10.0, 100.0, IceState::clean, PushoverCommandMode::stick);
  REQUIRE(pilot.history.time.size() == stick.history.time.size());
  double d_alpha_tail = 0.0, d_nz = 0.0;
  for (std::size_t i = 0; i < pilot.history.time.size(); ++i) {
    d_alpha_tail = std::max(d_alpha_tail, std::abs(pilot.history.outputs[i].alpha_tail -
                                                   stick.history.outputs[i].alpha_tail));
    d_nz = std::max(d_nz, std::abs(pilot.history.outputs[i].nz - stick.history.outputs[i].nz));
  }
  CHECK(d_alpha_tail < 0.05 * kDeg);
  CHECK(d_nz < 0.01);
}

TEST_CASE("alpha_t at zero g falls with decreasing airspeed (seed 6.3)", "[pushover][finding]") {
  // The seed's Fig. 6.15: alpha_t when the pilot-model pushover reaches n = 0, clean tail,
  // over airspeed. (The run's minimum alpha_t also counts how far the pilot then undershoots
  // zero g, which depends on the speed in its own way: see the WARN.)
  for (double flap : {0.0, 10.0, 20.0}) {
    double previous = 0.0;
    for (double v : {110.0, 100.0, 90.0, 80.0}) {
      const PushoverRun r = run(flap, v, IceState::clean, PushoverCommandMode::pilot);
      REQUIRE(r.trim.trimmed());
      // The first sample at or below zero g (the run starts at 1 g).
      std::size_t i = 0;
      while (i < r.history.outputs.size() && r.history.outputs[i].nz > 0.0) ++i;
      REQUIRE(i < r.history.outputs.size());  // zero g reached
      const double at_zero_g = r.history.outputs[i].alpha_tail;
      const PushoverAssessment a =
          assess_pushover(reference(), r, tail_limit_schedule(reference().tail(IceState::clean)));
      INFO("flap " << flap << " KCAS " << v << " alpha_t at zero g " << at_zero_g / kDeg);
      WARN("flap " << flap << " KCAS " << v << ": alpha_t " << at_zero_g / kDeg
                   << " deg at zero g, run minimum " << a.min_alpha_tail / kDeg << " deg at nz "
                   << a.min_nz);
      CHECK(a.min_alpha_tail <= at_zero_g);
      if (v < 110.0) CHECK(at_zero_g < previous);
      previous = at_zero_g;
    }
  }
}

TEST_CASE("alpha_t falls with pitch rate by more than the kinematic l_t q / V",
          "[pushover][finding]") {
  // The seed's Fig. 6.13: alpha_t against q at zero g across a zero-g battery over airspeed
  // (pilot model, clean tail), one line per flap setting, values noted when n reaches 0.
  // The slope is more than the tail's kinematic term l_t/V and inside the seed's 0.2-0.4 deg
  // per deg/s (every flap). Flaps 0 and 10: at flaps 20 not every airspeed reaches the
  // profile's zero-g target here.
  // Measured slopes: see the WARN (docs/analyses.md).
  for (double flap : {0.0, 10.0}) {
    std::vector<double> q, at;
    double kinematic = 0.0;
    for (double v : {80.0, 90.0, 100.0, 110.0, 120.0}) {
      const PushoverRun r = run(flap, v, IceState::clean, PushoverCommandMode::pilot);
      REQUIRE(r.trim.trimmed());
      REQUIRE(r.events.target_reached > 0.0);
      const auto& h = r.history;
      std::size_t i = 0;
      while (h.time[i] < r.events.target_reached - 1e-9) ++i;
      q.push_back(h.outputs[i].q / kDeg);
      at.push_back(h.outputs[i].alpha_tail / kDeg);
      kinematic = std::max(kinematic, reference().tail_geometry().arm / r.trim.true_airspeed);
    }
    // Least-squares slope of alpha_t on q, deg per deg/s.
    const double n = static_cast<double>(q.size());
    double mq = 0.0, ma = 0.0;
    for (std::size_t k = 0; k < q.size(); ++k) mq += q[k] / n, ma += at[k] / n;
    double sqa = 0.0, sqq = 0.0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      sqa += (q[k] - mq) * (at[k] - ma);
      sqq += (q[k] - mq) * (q[k] - mq);
    }
    const double slope = sqa / sqq;
    WARN("flaps " << flap << ": d alpha_t / d q at zero g = " << slope << " deg per deg/s over q "
                  << q.front() << " .. " << q.back() << " deg/s, alpha_t " << at.front() << " .. "
                  << at.back() << " deg (kinematic l_t/V up to " << kinematic << ")");
    CHECK(q.front() < q.back());    // slower: more negative q at zero g
    CHECK(at.front() < at.back());  // and lower alpha_t
    CHECK(slope > kinematic);
    CHECK(slope > 0.2);  // the seed's range
    CHECK(slope < 0.4);
  }
}

TEST_CASE("flaps 20: a stick-force pushover diverges with the iced tail, not the clean",
          "[pushover][finding]") {
  const TailLimitSchedule iced_limits = tail_limit_schedule(reference().tail(IceState::iced));
  for (double v : {80.0, 90.0, 100.0, 110.0}) {
    const PushoverAssessment clean = fly(20.0, v, IceState::clean, PushoverCommandMode::stick);
    const PushoverAssessment iced = fly(20.0, v, IceState::iced, PushoverCommandMode::stick);
    INFO("KCAS " << v << ": clean nz " << clean.min_nz << ".." << clean.max_nz << " final "
                 << clean.final_nz << "; iced nz " << iced.min_nz << ".." << iced.max_nz
                 << " final " << iced.final_nz);
    REQUIRE(clean.trimmed);
    REQUIRE(iced.trimmed);
    CHECK_FALSE(clean.divergent);
    CHECK_FALSE(clean.departure);
    CHECK(iced.divergent);
  }
}

TEST_CASE("the clean aircraft shows no stick-force reversal down to 0.5 g (25.143)",
          "[pushover][finding]") {
  for (double flap : {0.0, 10.0, 20.0})
    for (double v : {80.0, 100.0})
      for (PushoverCommandMode m : {PushoverCommandMode::pilot, PushoverCommandMode::stick}) {
        const PushoverAssessment a = fly(flap, v, IceState::clean, m);
        INFO("flap " << flap << " KCAS " << v << " gradient ref " << a.gradient_reference << " min "
                     << a.gradient_min << " N/g");
        REQUIRE(a.trimmed);
        CHECK(a.min_nz < 0.5);  // the check covers the whole range down to 0.5 g
        CHECK_FALSE(a.reversal);
        CHECK(a.gradient_min > 0.0);
      }
}

}  // namespace
}  // namespace tailsim::simulator

namespace tailsim::simulator {
namespace {

TEST_CASE("a pushover battery equals the serial runs, for any thread count",
          "[pushover][battery]") {
  PushoverRequest base;
  base.weight_lb = 10000.0;
  base.loadings = aircraft::twin_otter().loadings;
  base.command = PushoverCommandMode::stick;
  const std::vector<double> flaps{0.0, 20.0 * units::kDegree};
  const std::vector<double> speeds{100.0 * units::kKnot};
  const std::vector<IceState> ices{IceState::clean, IceState::iced};
  const std::vector<PushoverRequest> requests =
      pushover_battery_requests(base, flaps, speeds, ices);
  REQUIRE(requests.size() == 4);
  CHECK(requests[1].flap == 0.0);
  CHECK(requests[1].ice == IceState::iced);
  CHECK(requests[2].flap == flaps[1]);
  std::size_t calls = 0, last = 0;
  const std::vector<PushoverAssessment> two =
      run_pushover_battery(reference(), requests, {}, 2, [&](std::size_t done, std::size_t total) {
        ++calls;
        last = std::max(last, done);
        CHECK(total == 4);
      });
  CHECK(calls == 4);
  CHECK(last == 4);
  const std::vector<PushoverAssessment> one = run_pushover_battery(reference(), requests, {}, 1);
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const PushoverRun r = run_pushover(reference(), requests[i]);
    const PushoverAssessment serial =
        assess_pushover(reference(), r, tail_limit_schedule(reference().tail(requests[i].ice)));
    for (const PushoverAssessment* a : {&one[i], &two[i]}) {
      CHECK(a->min_alpha_tail == serial.min_alpha_tail);
      CHECK(a->min_nz == serial.min_nz);
      CHECK(a->q_at_min_alpha_tail == serial.q_at_min_alpha_tail);
      CHECK(a->gradient_min == serial.gradient_min);
      CHECK(a->divergent == serial.divergent);
    }
  }
}

}  // namespace
}  // namespace tailsim::simulator

namespace tailsim::simulator {
namespace {

// A pilot-model load-factor doublet of +-dn (2 s each from t = 2 s), then n_c = 1 for the
// rest of `duration`, from a 1-g level trim; returns the nz history.
std::vector<double> doublet_nz(double flap_deg, double kcas, IceState ice, double dn,
                               double duration) {
  AircraftSetup clean;
  clean.flap = flap_deg * kDeg;
  clean.mass = aircraft::twin_otter().mass_at(10000.0);
  AircraftSetup s = clean;
  s.ice = ice;
  TrimRequest q;
  q.airspeed = kcas * units::kKnot;
  q.calibrated = true;
  q.altitude = 7000.0 * units::kFoot;
  const TrimResult ct = trim(reference(), clean, q);
  const TrimResult t = trim(reference(), s, q);
  REQUIRE(ct.trimmed());
  REQUIRE(t.trimmed());
  s.pilot_gain = pilot_gain(reference(), clean, ct.body, ct.elevator, ct.thrust_coefficient);
  const AircraftModel model(
      reference(), s,
      {PitchInputMode::load_factor,
       time_table("load_factor", "1", {0.0, 2.0, 2.5, 4.0, 5.0, 6.5, 7.0},
                  {1.0, 1.0, 1.0 + dn, 1.0 + dn, 1.0 - dn, 1.0 - dn, 1.0}),
       time_table("aileron", "rad", {0.0}, {0.0}), time_table("rudder", "rad", {0.0}, {0.0}),
       time_table("thrust_coefficient", "1", {0.0}, {t.thrust_coefficient})});
  const std::vector<double> times = regular_time_base(0.0, 0.02, std::lround(duration / 0.02));
  AircraftState<double> x0 = model.steady_state(t.body, t.elevator);
  aircraft_model::Pilot::view(x0) =
      PilotModel(s.pilot).at_rest(clean_equivalent_command(reference(), s, t), s.pilot_gain);
  const SimulationHistory<double> h = simulate(model, x0, std::span<const double>(times));
  return h.channel(OutputChannel::nz);
}

double peak_to_peak(const std::vector<double>& nz, double t0, double t1) {
  double lo = 1e9, hi = -1e9;
  for (std::size_t i = 0; i < nz.size(); ++i) {
    const double t = 0.02 * static_cast<double>(i);
    if (t < t0 || t > t1) continue;
    lo = std::min(lo, nz[i]);
    hi = std::max(hi, nz[i]);
  }
  return hi - lo;
}

TEST_CASE("flaps 40: a pilot-model doublet dies out, clean and iced", "[pushover][finding]") {
  // Seed §6.5 (Figs. 6.43/6.44): a +-0.05 g doublet at flaps 40 is stable with the clean tail;
  // with the iced tail it builds up toward a limit cycle. On the reference database at
  // 90 KCAS (trim alpha -5.2 deg, alpha_t -10 deg) both die out within 20 s: the seed's
  // iced build-up is not reproduced. Until 2026-12-21 the iced one grew into a tail stall,
  // because the builder left the aircraft neutrally stable below its tested alpha range
  // (docs/analyses.md, docs/database-build.md).
  const std::vector<double> clean = doublet_nz(40.0, 90.0, IceState::clean, 0.05, 40.0);
  const std::vector<double> iced = doublet_nz(40.0, 90.0, IceState::iced, 0.05, 40.0);
  const double clean_early = peak_to_peak(clean, 2, 10), clean_late = peak_to_peak(clean, 20, 30);
  const double iced_early = peak_to_peak(iced, 2, 10), iced_late = peak_to_peak(iced, 20, 30);
  WARN("peak-to-peak nz 2-10 s / 20-30 s: clean " << clean_early << " / " << clean_late << ", iced "
                                                  << iced_early << " / " << iced_late);
  for (const double early : {clean_early, iced_early})
    CHECK(early < 0.2);                    // the 0.1-g command's size
  CHECK(clean_late < 0.05 * clean_early);  // died out
  CHECK(iced_late < 0.05 * iced_early);
}

}  // namespace
}  // namespace tailsim::simulator

#include "simulator/replay.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/input_error.h"
#include "simulator/test/run_fixture.h"

using namespace tailsim;
using namespace tailsim::simulator;
using namespace tailsim::simulator::test;
namespace rb = tailsim::simulator::rigid_body;

namespace {

// A "flight": an elevator doublet and an aileron pulse from trim, run directly with
// tables whose breakpoints lie on the 50-Hz time base; the record holds its surfaces
// sampled at 50 Hz and its initial state.
struct Flight {
  AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  AircraftSetup setup = twin_otter_setup();
  StraightTrim trim = trim_straight(db, setup, kSpeed, kAltitude);
  std::vector<double> times = regular_time_base(1.0, 0.02, 500);  // 1 .. 11 s, off zero
  SimulationHistory<double> truth;
  ReplayRecord record;

  Flight() {
    const double de = trim.elevator;
    AircraftInputs in = inputs(PitchInputMode::elevator, {1.0, 2.0, 2.5, 3.0, 3.5},
                               {de, de, de + 0.04, de - 0.04, de}, trim.thrust_coefficient);
    in.aileron = time_table("aileron", "rad", {1.0, 5.0, 5.5, 6.0}, {0.0, 0.0, 0.03, 0.0});
    const AircraftModel model(db, setup, in);
    const AircraftState<double> x0 = model.steady_state(trim.body, de, 1.0);
    truth = simulate(model, x0, times);
    record.time = times;
    for (double t : times) {
      const AircraftEvaluation<double> e = model.evaluate(t, x0);  // surfaces only
      record.elevator.push_back(e.elevator);
      record.aileron.push_back(in.aileron(t));
      record.rudder.push_back(0.0);
    }
    record.initial = trim.body;
  }
};

}  // namespace

TEST_CASE("replaying a simulated flight reproduces it", "[replay]") {
  const Flight f;
  REQUIRE(f.trim.converged);
  for (bool measured_ct : {true, false}) {
    ReplayRecord r = f.record;
    if (measured_ct) r.thrust_coefficient.assign(r.time.size(), f.trim.thrust_coefficient);
    const ReplaySetup s = make_replay(f.db, f.setup, r);
    CHECK(s.trimmed == !measured_ct);
    const SimulationHistory<double> h = replay(f.db, f.setup, r);
    REQUIRE(h.time == f.times);
    // The replay's tables interpolate the 50-Hz samples of the original tables, whose
    // breakpoints lie on samples: the same inputs to rounding. With CT from the replay's
    // own trim (the same trim, converged to 1e-10) the runs agree to ~1e-10 relative.
    for (OutputChannel c : {OutputChannel::alpha, OutputChannel::q, OutputChannel::phi,
                            OutputChannel::airspeed, OutputChannel::nz}) {
      const std::vector<double> sim = h.channel(c), meas = f.truth.channel(c);
      const FitMetrics m = fit_metrics(h.time, meas, sim);
      INFO(output_name(c) << " measured CT " << measured_ct << " U " << m.theil_u);
      CHECK(m.theil_u < 1e-8);
      CHECK(m.correlation == Approx(1.0).epsilon(1e-9));
    }
    // and it is a real maneuver: the doublet and the aileron moved q and phi.
    double q_max = 0.0;
    for (double q : h.channel(OutputChannel::q)) q_max = std::max(q_max, std::abs(q));
    CHECK(q_max > 0.02);
  }
}

TEST_CASE("a replay of a disturbed model shows in the fit metrics", "[replay]") {
  // The same record replayed with 20 % more pitch inertia: the q history departs.
  const Flight f;
  AircraftSetup heavy = f.setup;
  heavy.mass.iyy *= 1.2;
  const SimulationHistory<double> h = replay(f.db, heavy, f.record);
  const FitMetrics m =
      fit_metrics(h.time, f.truth.channel(OutputChannel::q), h.channel(OutputChannel::q));
  INFO("U " << m.theil_u << " corr " << m.correlation);
  CHECK(m.theil_u > 0.01);
  CHECK(m.rms > 1e-4);
}

TEST_CASE("replay starts from a trim when asked, and refuses bad records", "[replay]") {
  const Flight f;
  ReplayRecord r = f.record;
  r.initial[rb::kW] += 2.0;  // a disturbed "measurement"
  r.initial[rb::kPsi] = 0.3;
  r.start_from_trim = true;
  const ReplaySetup s = make_replay(f.db, f.setup, r);
  CHECK(s.trimmed);
  // gamma of the disturbed state differs from 0, so the trim is a climb: its alpha still
  // balances, and the start holds heading from the record.
  const RigidBodyState<double> b = aircraft_model::Body::get(s.initial);
  CHECK(b[rb::kPsi] == 0.3);
  const AircraftEvaluation<double> e = s.model.evaluate(r.time[0], s.initial);
  CHECK(std::abs(e.derivative[rb::kU]) < 1e-9);
  CHECK(std::abs(e.derivative[rb::kW]) < 1e-9);
  CHECK(std::abs(e.derivative[rb::kQ]) < 1e-9);

  ReplayRecord bad = f.record;
  bad.aileron.pop_back();
  CHECK_THROWS_AS(make_replay(f.db, f.setup, bad), InputError);
  bad = f.record;
  bad.time.resize(1);
  CHECK_THROWS_AS(make_replay(f.db, f.setup, bad), InputError);
}

TEST_CASE("output channel names round-trip", "[replay]") {
  for (int i = 0; i < kOutputChannelCount; ++i) {
    const auto c = static_cast<OutputChannel>(i);
    REQUIRE(output_channel(output_name(c)).has_value());
    CHECK(*output_channel(output_name(c)) == c);
  }
  CHECK(!output_channel("az").has_value());
}

// Simulator throughput (issue 3, "Performance"): RK4 steps per second of the full build-up
// (21 states: rigid body, circuit, pilot, lagged downwash) with the prescribed elevator and
// with the stick-force circuit; a 20-s, 50-Hz replay including its set-up (tables, model,
// steady state; with and without the CT trim); a 1,000-run batch of 20-s runs on 1 and 2
// threads. Fixture: the linear UIUC Twin Otter database (simulator/linear_database.h); the
// step also on the reference database.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/units.h"
#include "simulator/aircraft_model.h"
#include "simulator/batch.h"
#include "simulator/linear_database.h"
#include "simulator/replay.h"
#include "simulator/rk4.h"
#include "simulator/simulation.h"
#include "simulator/trim.h"
#include "synthetic/reference_twin_otter.h"

namespace {

using namespace tailsim;
using namespace tailsim::simulator;

struct Fixture {
  AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  AircraftSetup setup = [] {
    AircraftSetup s;
    s.mass = MassProperties<double>{10000.0 * units::kPoundMass, 26189.0, 33459.0, 47918.0, 1490.0};
    return s;
  }();
  StraightTrim trim = trim_straight(db, setup, 55.0, 7000.0 * units::kFoot);

  AircraftInputs doublet(PitchInputMode mode, double pitch0, double amplitude) const {
    return doublet_inputs(mode, pitch0, amplitude, trim.thrust_coefficient);
  }

  // A pitch doublet at 1-2.5 s and an aileron pulse at 3-4 s, CT held.
  static AircraftInputs doublet_inputs(PitchInputMode mode, double pitch0, double amplitude,
                                       double thrust_coefficient) {
    const char* unit = mode == PitchInputMode::elevator ? "rad" : "N";
    return AircraftInputs{
        mode,
        time_table("pitch", unit, {0.0, 1.0, 1.5, 2.0, 2.5},
                   {pitch0, pitch0, pitch0 + amplitude, pitch0 - amplitude, pitch0}),
        time_table("aileron", "rad", {0.0, 3.0, 3.5, 4.0}, {0.0, 0.0, 0.02, 0.0}),
        time_table("rudder", "rad", {0.0}, {0.0}),
        time_table("thrust_coefficient", "1", {0.0}, {thrust_coefficient})};
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

// RK4 steps of `model` from x0, looping over its first 10 s (500 steps at 0.02 s).
void rk4_steps(benchmark::State& state, const AircraftModel& model,
               const AircraftState<double>& x0) {
  const double dt = model.time_step();
  const auto rate = [&model](double t, const AircraftState<double>& s) {
    return model.derivative(t, s);
  };
  AircraftState<double> x = x0;
  long k = 0;
  for (auto _ : state) {
    x = rk4_step(rate, static_cast<double>(k % 500) * dt, x, dt);
    if (++k % 500 == 0) x = x0;
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

void rk4_steps(benchmark::State& state, PitchInputMode mode) {
  const Fixture& f = fixture();
  const AircraftModel probe(f.db, f.setup, f.doublet(PitchInputMode::elevator, f.trim.elevator, 0));
  const AircraftState<double> x0 = probe.steady_state(f.trim.body, f.trim.elevator);
  const double hold = probe.evaluate(0.0, x0).stick_force;
  const AircraftModel model(f.db, f.setup,
                            mode == PitchInputMode::elevator
                                ? f.doublet(mode, f.trim.elevator, 0.03)
                                : f.doublet(mode, hold, 30.0));
  rk4_steps(state, model, x0);
}

void BM_Rk4StepPrescribedElevator(benchmark::State& state) {
  rk4_steps(state, PitchInputMode::elevator);
}
void BM_Rk4StepStickForceCircuit(benchmark::State& state) {
  rk4_steps(state, PitchInputMode::stick_force);
}
// The same doublet on the built-in reference database (database_builder/
// reference_twin_otter.h: flaps 0..40, three CT, nonlinear tail tables) at flaps 10.
void BM_Rk4StepReferenceDatabase(benchmark::State& state) {
  static const AeroDatabase reference = synthetic::reference_twin_otter();
  const Fixture& f = fixture();
  AircraftSetup setup = f.setup;
  setup.flap = 10.0 * units::kDegree;
  const StraightTrim trim = trim_straight(reference, setup, 55.0, 7000.0 * units::kFoot);
  const AircraftModel model(reference, setup,
                            Fixture::doublet_inputs(PitchInputMode::elevator, trim.elevator, 0.03,
                                                    trim.thrust_coefficient));
  rk4_steps(state, model, model.steady_state(trim.body, trim.elevator));
}
BENCHMARK(BM_Rk4StepPrescribedElevator);
BENCHMARK(BM_Rk4StepStickForceCircuit);
BENCHMARK(BM_Rk4StepReferenceDatabase);

// Making a model on the reference database (what every trim check, replay and pushover
// segment pays once).
void BM_ModelSetupReferenceDatabase(benchmark::State& state) {
  static const AeroDatabase reference = synthetic::reference_twin_otter();
  AircraftSetup setup = fixture().setup;
  setup.flap = 10.0 * units::kDegree;
  const AircraftInputs inputs = Fixture::doublet_inputs(PitchInputMode::elevator, 0.0, 0.03, 0.05);
  for (auto _ : state) {
    const AircraftModel model(reference, setup, inputs);
    benchmark::DoNotOptimize(&model);
  }
}
BENCHMARK(BM_ModelSetupReferenceDatabase)->Unit(benchmark::kMicrosecond);

// 20 s at 50 Hz (1,001 samples), surfaces from a direct run; arg 1: CT measured, 0: trimmed.
void BM_Replay20s(benchmark::State& state) {
  const Fixture& f = fixture();
  const AircraftModel model(f.db, f.setup,
                            f.doublet(PitchInputMode::elevator, f.trim.elevator, 0.03));
  ReplayRecord r;
  r.time = regular_time_base(0.0, 0.02, 1000);
  for (double t : r.time) {
    r.elevator.push_back(
        model.evaluate(t, model.steady_state(f.trim.body, f.trim.elevator)).elevator);
    r.aileron.push_back(t > 3.0 && t < 4.0 ? 0.02 * (1.0 - std::abs(t - 3.5) / 0.5) : 0.0);
    r.rudder.push_back(0.0);
  }
  if (state.range(0) == 1) r.thrust_coefficient.assign(r.time.size(), f.trim.thrust_coefficient);
  r.initial = f.trim.body;
  for (auto _ : state) {
    SimulationHistory<double> h = replay(f.db, f.setup, r);
    benchmark::DoNotOptimize(h.outputs.data());
  }
}
BENCHMARK(BM_Replay20s)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

// 1,000 runs of 20 s at 50 Hz (1,000 steps each); arg: threads.
void BM_Batch1000(benchmark::State& state) {
  const Fixture& f = fixture();
  const AircraftModel model(f.db, f.setup,
                            f.doublet(PitchInputMode::elevator, f.trim.elevator, 0.03));
  const AircraftState<double> x0 = model.steady_state(f.trim.body, f.trim.elevator);
  std::vector<BatchRun> runs(1000);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    AircraftState<double> xi = x0;
    xi[rigid_body::kQ] += 1e-4 * static_cast<double>(i);  // different initial pitch rates
    runs[i] = BatchRun{&model, xi, regular_time_base(0.0, 0.02, 1000), 0.0};
  }
  for (auto _ : state) {
    std::vector<SimulationHistory<double>> out =
        simulate_batch(runs, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * 1000 * 1000);  // RK4 steps
}
BENCHMARK(BM_Batch1000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

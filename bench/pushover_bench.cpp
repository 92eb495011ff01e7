// A 40-run zero-g pushover battery (flaps 0/10/20/30/40 x 80/90/100/110 KCAS x clean/iced,
// pilot-model command) on the reference database, all cores and one thread (goal < 1 s).
// The database is built once outside the timing.
#include <benchmark/benchmark.h>

#include <vector>

#include "aircraft/twin_otter.h"
#include "core/units.h"
#include "simulator/pushover_battery.h"
#include "synthetic/reference_twin_otter.h"

namespace {

using namespace tailsim;
using namespace tailsim::simulator;

std::vector<PushoverRequest> battery(PushoverCommandMode mode) {
  PushoverRequest base;
  base.weight_lb = 10000.0;
  base.loadings = aircraft::twin_otter().loadings;
  base.command = mode;
  std::vector<double> flaps, speeds;
  for (double f : {0.0, 10.0, 20.0, 30.0, 40.0}) flaps.push_back(f * units::kDegree);
  for (double v : {80.0, 90.0, 100.0, 110.0}) speeds.push_back(v * units::kKnot);
  const std::vector<IceState> ices{IceState::clean, IceState::iced};
  return pushover_battery_requests(base, flaps, speeds, ices);
}

void run(benchmark::State& state, PushoverCommandMode mode) {
  static const AeroDatabase db = synthetic::reference_twin_otter();
  const std::vector<PushoverRequest> requests = battery(mode);
  for (auto _ : state) {
    const auto results =
        run_pushover_battery(db, requests, {}, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["runs"] = static_cast<double>(requests.size());
}

void BM_PushoverBatteryPilot(benchmark::State& state) { run(state, PushoverCommandMode::pilot); }
void BM_PushoverBatteryStick(benchmark::State& state) { run(state, PushoverCommandMode::stick); }

// Arg: threads (0 = all cores).
BENCHMARK(BM_PushoverBatteryPilot)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PushoverBatteryStick)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

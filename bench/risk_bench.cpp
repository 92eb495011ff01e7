// Monte Carlo risk throughput: samples/s of the default 40-point battery (flaps 0..40 x
// 70..100 KCAS x clean/iced, pilot-model command) through realisations of the reference
// database, on 1 and 2 threads; and the cost of one realisation alone (draw + tables).
// MPI ranks and the MPI mode's overhead at K = 1: scripts/risk_mpi_bench.sh.
#include <benchmark/benchmark.h>

#include <vector>

#include "aircraft/twin_otter.h"
#include "core/units.h"
#include "simulator/pushover_battery.h"
#include "synthetic/reference_twin_otter.h"
#include "workflows/risk_analysis.h"

namespace {

using namespace tailsim;

workflows::RiskRequest request() {
  simulator::PushoverRequest base;
  base.weight_lb = 10000.0;
  base.loadings = aircraft::twin_otter().loadings;
  std::vector<double> flaps, speeds;
  for (double f : {0.0, 10.0, 20.0, 30.0, 40.0}) flaps.push_back(f * units::kDegree);
  for (double v : {70.0, 80.0, 90.0, 100.0}) speeds.push_back(v * units::kKnot);
  const std::vector<IceState> ices{IceState::clean, IceState::iced};
  workflows::RiskRequest r;
  r.points = simulator::pushover_battery_requests(base, flaps, speeds, ices);
  r.seed = 1;
  return r;
}

// Arg: threads. Each iteration runs 4 samples (the samples differ: a fixed set of 4).
void BM_RiskSamples(benchmark::State& state) {
  static const AeroDatabase db = synthetic::reference_twin_otter();
  const workflows::RiskRequest r = request();
  const std::size_t samples = 4;
  for (auto _ : state) {
    const auto out =
        workflows::run_risk_samples(db, r, 0, samples, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["samples/s"] = benchmark::Counter(
      static_cast<double>(samples * state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Realisation(benchmark::State& state) {
  static const AeroDatabase db = synthetic::reference_twin_otter();
  const workflows::UncertaintyModel m = workflows::default_uncertainty_model();
  const auto l = workflows::correlation_factor(m);
  std::uint64_t i = 0;
  for (auto _ : state) {
    const AeroDatabase r = workflows::realised_database(db, workflows::draw_inputs(m, l, 1, i++));
    benchmark::DoNotOptimize(&r);
  }
}

// CPU: of the whole process (every thread), so CPU per sample is the work, whatever the load.
BENCHMARK(BM_RiskSamples)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();
BENCHMARK(BM_Realisation)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

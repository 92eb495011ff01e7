// Flight-path reconstruction (`tailsim check`) on long records (issue 20 goal: 100k samples
// in under 10 s and 500 MB). The record is the analytic manoeuvring flight path of the
// reconstruction tests (tests/analytic_flight_path.h) with its injected sensor errors, 50 Hz.
// Argument: samples. The counter peak_rss_MB is the process's peak resident set
// (getrusage), so it is this case's only when the case runs alone:
// --benchmark_filter=BM_reconstruct_flight_path/100000.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstddef>

#include "estimation/data_compatibility.h"
#include "tests/analytic_flight_path.h"

namespace {

using namespace tailsim;

void BM_reconstruct_flight_path(benchmark::State& state) {
  const flight_data::Maneuver record =
      test::analytic_flight_path(1, true, static_cast<std::size_t>(state.range(0)));
  estimation::CompatibilityResult r;
  for (auto _ : state) {
    r = estimation::reconstruct_flight_path(record);
    benchmark::DoNotOptimize(r);
  }
  if (r.status != estimation::CompatibilityStatus::converged) state.SkipWithError(r.reason.c_str());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}

BENCHMARK(BM_reconstruct_flight_path)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

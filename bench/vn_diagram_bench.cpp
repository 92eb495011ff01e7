// The full tail-stall-limited V-n diagram (issue 8 "Performance": goal < 1 s): 5 flaps x 3
// thrust coefficients x 30 airspeeds (63..150 KCAS), iced tail, reference database, both
// limits, on 1 thread and on all cores; and one point. simulator/vn_diagram.h.

#include <benchmark/benchmark.h>

#include "core/units.h"
#include "aircraft/twin_otter.h"
#include "simulator/vn_diagram.h"
#include "synthetic/reference_twin_otter.h"

namespace {

using namespace tailsim;
using namespace tailsim::simulator;

const AeroDatabase& database() {
  static const AeroDatabase db = synthetic::reference_twin_otter();
  return db;
}

VnOptions options() {
  VnOptions o;
  o.mass = aircraft::twin_otter().mass_at(10000.0);
  o.ice = IceState::iced;
  return o;
}

VnGrid grid() {
  VnGrid g;
  for (double f : {0.0, 10.0, 20.0, 30.0, 40.0}) g.flaps.push_back(f * units::kDegree);
  g.thrust_coefficients = {0.0, 0.07, 0.14};
  for (int k = 0; k < 30; ++k) g.calibrated_airspeeds.push_back((63.0 + 3.0 * k) * units::kKnot);
  return g;
}

void BM_VnDiagram(benchmark::State& state) {
  const AeroDatabase& db = database();
  const VnGrid g = grid();
  const VnOptions o = options();
  std::size_t trims = 0;
  for (auto _ : state) {
    const std::vector<VnPoint> points = vn_diagram(db, g, o, static_cast<unsigned>(state.range(0)));
    trims = 0;
    for (const VnPoint& p : points) trims += static_cast<std::size_t>(p.trims);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["trims"] = static_cast<double>(trims);
}
BENCHMARK(BM_VnDiagram)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VnPoint(benchmark::State& state) {
  const AeroDatabase& db = database();
  const VnOptions o = options();
  const VnCondition c{.flap = 20.0 * units::kDegree,
                      .thrust_coefficient = 0.07,
                      .calibrated_airspeed = 100.0 * units::kKnot};
  for (auto _ : state) benchmark::DoNotOptimize(vn_point(db, c, o));
}
BENCHMARK(BM_VnPoint)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

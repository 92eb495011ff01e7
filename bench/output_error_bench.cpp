// Output error over many maneuvers (issue 5 goal: 100 maneuvers × 20 s at 50 Hz converged in
// under 60 s on 2 cores). Model: the lateral linear model with each maneuver's initial state
// estimated ("lat"): 13 shared derivatives + 100 × 9 local parameters (x0 and five biases),
// synthetic data (aileron doublet and rudder 2-1-1 at maneuver-dependent times, random
// biases and x0, white noise at SIDPAC's f1_017 residual levels). Started 30 % off the
// truth; the time includes the R relaxation and the CRB / corrected-error computation.
// Argument: maneuver count (BM_output_error) or samples of one maneuver (BM_output_error_samples,
// below). Ceres uses 2 threads, SPARSE_SCHUR (SuiteSparse) above one
// maneuver.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <random>
#include <string>

#include "core/units.h"
#include "estimation/oe_lateral_model.h"
#include "estimation/output_error.h"

namespace {

using namespace tailsim;
using namespace tailsim::estimation;

flight_data::Channel channel(const std::string& name, const std::string& unit,
                             std::vector<double> si) {
  return flight_data::Channel{name, units::parse(unit), std::move(si)};
}

struct Data {
  std::unique_ptr<OutputErrorModel> model;
  std::vector<OeRecord> records;
  Eigen::VectorXd truth;
};

// `samples` per maneuver at 50 Hz; the inputs' timing and the x0 and biases as described above.
Data make_data(int maneuvers, std::size_t n = 1001) {
  Data d;
  d.model = make_lateral_model({.hold_initial_state = false});
  d.truth.resize(13);
  d.truth << -0.86, 0.93, 0.38, -0.12, -0.59, 0.19, -0.23, 0.042, 0.086, -0.064, -0.19, -0.003,
      -0.135;
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  std::uniform_real_distribution<double> u01;
  const double noise[5] = {0.002, 0.004, 0.0022, 0.005, 0.007};
  for (int i = 0; i < maneuvers; ++i) {
    const double ta = 1.0 + 3.0 * u01(rng), tr = 8.0 + 5.0 * u01(rng);
    const double amp_a = 0.05 + 0.05 * u01(rng), amp_r = 0.03 + 0.04 * u01(rng);
    std::vector<double> t(n), a(n), r(n), zero(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
      t[k] = 0.02 * static_cast<double>(k);
      const double x = t[k] - ta, y = t[k] - tr;
      a[k] = (x >= 0 && x < 1) ? amp_a : (x >= 1 && x < 2) ? -amp_a : 0.0;
      r[k] = (y >= 0 && y < 1.2)     ? amp_r
             : (y >= 1.2 && y < 1.8) ? -amp_r
             : (y >= 1.8 && y < 2.4) ? amp_r
                                     : 0.0;
    }
    const auto c = [n](double v) { return std::vector<double>(n, v); };
    flight_data::Metadata md;
    md.source_file = "synthetic";
    md.maneuver_id = std::string("m").append(std::to_string(i));
    md.reference_geometry = flight_data::ReferenceGeometry{39.25, 19.81, 2.0};
    const flight_data::Maneuver m(
        md, {channel("t", "s", t), channel("beta", "rad", zero), channel("p", "rad/s", zero),
             channel("r", "rad/s", zero), channel("phi", "rad", zero), channel("ay", "m/s2", zero),
             channel("aileron", "rad", a), channel("rudder", "rad", r),
             channel("V", "m/s", c(74.0)), channel("qbar", "Pa", c(2700.0)),
             channel("alpha", "rad", c(0.02)), channel("theta", "rad", c(0.03)),
             channel("mass", "kg", c(4900.0)), channel("Ixx", "kg-m2", c(28000.0)),
             channel("Izz", "kg-m2", c(52000.0)), channel("Ixz", "kg-m2", c(1500.0))});
    OeRecord rec = d.model->prepare(m);
    Eigen::VectorXd local(9);
    local << 0.01 * n01(rng), 0.02 * n01(rng), 0.01 * n01(rng), 0.02 * n01(rng), 1e-3 * n01(rng),
        5e-3 * n01(rng), 5e-3 * n01(rng), 3e-3 * n01(rng), 3e-4 * n01(rng);
    rec.z = d.model->simulate(rec, d.truth, local);
    for (Eigen::Index k = 1; k < rec.z.rows(); ++k)
      for (int j = 0; j < 5; ++j) rec.z(k, j) += noise[j] * n01(rng);
    d.records.push_back(std::move(rec));
  }
  return d;
}

void BM_output_error(benchmark::State& state) {
  const Data d = make_data(static_cast<int>(state.range(0)));
  OeOptions options;
  options.threads = 2;
  const Eigen::VectorXd start = 1.3 * d.truth;
  OeResult r;
  for (auto _ : state) {
    r = output_error(*d.model, d.records, start, options);
    benchmark::DoNotOptimize(r);
  }
  if (!r.ok()) state.SkipWithError(r.message.c_str());
  // Largest |estimate − truth| / CRB over the shared derivatives (should be ~3 or less).
  double worst = 0.0;
  for (int j = 0; j < 13; ++j) {
    const auto& p = r.parameters[static_cast<std::size_t>(j)];
    worst = std::max(worst, std::abs(p.value - d.truth[j]) / p.crb);
  }
  state.counters["parameters"] = static_cast<double>(r.free_index.size());
  state.counters["iterations"] = r.iterations;
  state.counters["relaxations"] = r.relaxations;
  state.counters["max_err_over_crb"] = worst;
}

BENCHMARK(BM_output_error)
    ->Arg(1)
    ->Arg(2)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

// One maneuver of `samples` samples (issue 20 goal: 1M samples in under 1.5 GB). The
// counter peak_rss_MB is the process's peak resident set (getrusage), so it is this case's
// only when the case runs alone: --benchmark_filter=BM_output_error_samples/1000000.
// covariance_s is the wall time of the bounds (CRB and corrected errors).
void BM_output_error_samples(benchmark::State& state) {
  const Data d = make_data(1, static_cast<std::size_t>(state.range(0)));
  OeOptions options;
  options.threads = 2;
  const Eigen::VectorXd start = 1.3 * d.truth;
  OeResult r;
  for (auto _ : state) {
    r = output_error(*d.model, d.records, start, options);
    benchmark::DoNotOptimize(r);
  }
  if (!r.ok()) state.SkipWithError(r.message.c_str());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  state.counters["iterations"] = r.iterations;
  state.counters["covariance_s"] = r.timings.covariance;
}

BENCHMARK(BM_output_error_samples)
    ->Arg(100000)
    ->Arg(1000000)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

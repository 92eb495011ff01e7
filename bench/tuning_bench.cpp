// Output-error tuning through the full nonlinear simulator (app/tuning_model.h; issue 5
// goal: 100 maneuvers x 20 s at 50 Hz, 20 shared + 100 x 6 per-maneuver parameters,
// converged in under 60 s on 2 cores).
//
// Truth: the reference Twin Otter with seeded changes of the 20 shared parameters (scale
// factors 1 + 0.05 N(0,1), increments 0.01 N(0,1)); synthetic elevator doublets
// (tests/synthetic_doublets.h) at six speeds 42..76 m/s, so trim alpha runs from about 0 to
// 9 deg and the doublets sweep the breakpoints 0..10 deg; white noise of NoiseSpec's sizes.
// Started from the reference (scales 1, increments 0) and the first samples.
//
// BM_tuning/N/L: one full estimation (R relaxation, Ceres, CRB and corrected errors) on N
// maneuvers, 2 threads, L = 0 the estimator's default options, L = 1 tailsim tune's
// (app/database_tuning.h tuning_options: looser inner tolerances, below);
// TAILSIM_BENCH_PROGRESS=1 prints every iteration on stderr. Counters: status (1 = ok),
// iterations, relaxations, the worst |estimate - truth| / CRB over the shared block, the
// largest |correlation| between two shared parameters, and the wall split (Jacobians, residual-only
// evaluations, linear solves, R updates, covariance). The per-parameter table of the largest run
// goes to stderr. BM_evaluate/J: one 20-s maneuver's cost function, J = 0 residuals only (double),
// 1 with both Jacobians (one Jet<26> pass, ceres::DynamicAutoDiffCostFunction as the model builds);
// BM_evaluate_fixed_jet: the Jacobians with the Jet dimension fixed at compile time.
#include <benchmark/benchmark.h>

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>

#include "estimation/output_error.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/synthetic_doublets.h"
#include "workflows/database_tuning.h"
#include "workflows/tuning_model.h"

namespace {

using namespace tailsim;

// 20 shared: increments of CZ_wb and Cm_wb at every breakpoint the doublets reach (0..10
// deg, 12), of CX_wb at 2, 6, 10 deg (3; drag shows in V over 20 s), and scale factors on
// the damping tables and the tail's lift, moment and drag (5).
constexpr const char* kParams =
    "CZ_wb@0,CZ_wb@2,CZ_wb@4,CZ_wb@6,CZ_wb@8,CZ_wb@10,Cm_wb@0,Cm_wb@2,Cm_wb@4,Cm_wb@6,"
    "Cm_wb@8,Cm_wb@10,CX_wb@2,CX_wb@6,CX_wb@10,Cmq_wb,CZq_wb,CL_t,Cm_t,CD_t";
constexpr double kDuration = 20.0;  // s, at 50 Hz (1001 samples)

const AeroDatabase& reference() {
  static const AeroDatabase db = synthetic::reference_twin_otter();
  return db;
}

// Maneuver i: six speeds (slowest first, so every small campaign covers high alpha too),
// three altitudes, elevator doublets of 1.5..3 deg both signs and 0.8..1.2 s pulses.
std::vector<test::DoubletSpec> campaign(int count) {
  constexpr double speeds[6] = {42.0, 76.0, 48.0, 62.0, 54.0, 69.0};
  std::vector<test::DoubletSpec> out;
  for (int i = 0; i < count; ++i) {
    test::DoubletSpec d;
    d.id = fmt::format("m{:03d}", i);
    d.airspeed = speeds[i % 6];
    d.altitude = 1000.0 + 500.0 * ((i / 6) % 3);
    d.amplitude = (i % 2 == 0 ? 1.0 : -1.0) * (1.5 + 0.5 * ((i / 2) % 4)) * units::kDegree;
    d.pulse = 0.8 + 0.2 * ((i / 3) % 3);
    d.start = 1.0 + 0.5 * ((i / 5) % 4);
    d.duration = kDuration;
    out.push_back(d);
  }
  return out;
}

struct Problem {
  std::vector<workflows::TuningParameter> params;
  std::vector<double> truth;
  std::unique_ptr<workflows::TuningModel> model;
  std::vector<estimation::OeRecord> records;
};

Problem make_problem(int maneuvers) {
  Problem p;
  p.params = workflows::parse_tuning_parameters(reference(), kParams, IceState::clean);
  std::mt19937_64 truth_rng(3);
  std::normal_distribution<double> n;
  for (const auto& q : p.params)
    p.truth.push_back(q.start == 1.0 ? 1.0 + 0.05 * n(truth_rng) : 0.01 * n(truth_rng));
  const AeroDatabase truth_db =
      workflows::tuned_database(reference(), p.params, p.truth, IceState::clean);
  p.model = std::make_unique<workflows::TuningModel>(reference(), p.params);
  std::mt19937_64 noise_rng(11);
  for (const auto& d : campaign(maneuvers))
    p.records.push_back(p.model->prepare(test::synthetic_doublet(truth_db, d, {}, noise_rng)));
  return p;
}

// Default OeOptions (inner solve to function tolerance 1e-12, parameter 1e-10), or with
// range(1) = 1 looser inner tolerances scaled to the bounds: at the optimum the cost is
// about N outputs / 2 (2.5e5 for 100 maneuvers) and a cost change dJ means a parameter move
// of about sqrt(2 dJ) CRB, so a relative 1e-9 (dJ ~ 2.5e-4) leaves ~0.02 CRB.
void BM_tuning(benchmark::State& state) {
  const int maneuvers = static_cast<int>(state.range(0));
  const bool loose = state.range(1) != 0;
  const Problem p = make_problem(maneuvers);
  estimation::OeOptions o;
  o.threads = 2;
  if (loose) o = workflows::tuning_options(2);  // what tailsim tune runs with
  if (std::getenv("TAILSIM_BENCH_PROGRESS"))    // per iteration / R update on stderr
    o.progress = [maneuvers](const estimation::OeProgress& q) {
      std::fprintf(stderr, "  [%d] step %d %s %d: cost %.6g (-%.3g) |dp| %.3g rel. decrease %.3g\n",
                   maneuvers, q.relaxation, q.r_update ? "R update" : "iteration", q.iteration,
                   q.cost, q.cost_change, q.step_norm, q.relative_decrease);
    };
  estimation::OeResult r;
  for (auto _ : state) {
    r = estimation::output_error(*p.model, p.records, p.model->shared_start({}), o);
    benchmark::DoNotOptimize(r);
  }
  state.counters["status_ok"] = r.ok() ? 1 : 0;
  state.counters["iterations"] = r.iterations;
  state.counters["relaxations"] = r.relaxations;
  state.counters["parameters"] = static_cast<double>(r.free_index.size());
  if (!r.ok()) {  // one maneuver at one speed cannot reach every breakpoint: singular
    std::fprintf(stderr, "tuning %d maneuvers: %s (%s), %d iterations, %.1f s wall\n", maneuvers,
                 std::string(estimation::to_string(r.status)).c_str(), r.message.c_str(),
                 r.iterations, r.solve_seconds);
    return;
  }
  const std::size_t ns = p.truth.size();
  double worst = 0.0, max_corr = 0.0;
  for (std::size_t i = 0; i < ns; ++i) {
    worst = std::max(worst, std::abs(r.parameters[i].value - p.truth[i]) / r.parameters[i].crb);
    for (std::size_t j = 0; j < i; ++j)
      max_corr = std::max(max_corr, std::abs(r.correlation(static_cast<Eigen::Index>(i),
                                                           static_cast<Eigen::Index>(j))));
  }
  state.counters["max_err_over_crb"] = worst;
  state.counters["max_shared_corr"] = max_corr;
  const auto& t = r.timings;
  state.counters["s_jacobian"] = t.jacobian;
  state.counters["s_residual"] = t.residual;
  state.counters["s_linear"] = t.linear_solver;
  state.counters["s_r_update"] = t.r_updates;
  state.counters["s_covariance"] = t.covariance;
  std::fprintf(stderr,
               "tuning %d maneuvers%s: %s, %d iterations, %d relaxations, %.1f s wall "
               "(Jacobians %.1f, residuals %.1f, linear solves %.2f [%s], minimiser %.1f, "
               "R updates %.1f, covariance %.1f)\n",
               maneuvers, loose ? " (loose inner tolerances)" : "",
               std::string(estimation::to_string(r.status)).c_str(), r.iterations, r.relaxations,
               r.solve_seconds, t.jacobian, t.residual, t.linear_solver,
               t.linear_solver_type.c_str(), t.minimizer, t.r_updates, t.covariance);
  if (maneuvers < 30) return;
  std::fprintf(stderr, "  %-10s %10s %10s %10s %8s %8s\n", "parameter", "truth", "estimate", "crb",
               "err/crb", "corr.err");
  for (std::size_t i = 0; i < ns; ++i) {
    const auto& e = r.parameters[i];
    std::fprintf(stderr, "  %-10s %10.5f %10.5f %10.2e %8.2f %8.2e\n", e.name.c_str(), p.truth[i],
                 e.value, e.crb, (e.value - p.truth[i]) / e.crb, e.stderr_corrected);
  }
}

void BM_evaluate(benchmark::State& state) {
  const Problem p = make_problem(1);
  const auto weights = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Ones(5));
  std::unique_ptr<ceres::CostFunction> cost(
      p.model->cost_function(p.records[0], weights, estimation::Differentiation::automatic));
  const Eigen::VectorXd shared = p.model->shared_start({});
  const Eigen::VectorXd& local = p.records[0].local_start;
  const double* params[2] = {shared.data(), local.data()};
  const int nr = cost->num_residuals();
  std::vector<double> res(static_cast<std::size_t>(nr)), js(static_cast<std::size_t>(nr) * 20),
      jl(static_cast<std::size_t>(nr) * 6);
  double* jac[2] = {js.data(), jl.data()};
  for (auto _ : state) {
    if (!cost->Evaluate(params, res.data(), state.range(0) ? jac : nullptr))
      state.SkipWithError("evaluation failed");
    benchmark::DoNotOptimize(res.data());
  }
}

// The same residuals with the Jet dimension fixed at compile time (ceres::AutoDiffCostFunction
// <.., DYNAMIC, 20, 6>; app/tuning_model.cpp instantiates run for Jet<double, 26>).
struct FixedResidual {
  const workflows::TuningModel* model;
  const estimation::OeRecord* record;
  template <class T>
  bool operator()(const T* shared, const T* local, T* residuals) const {
    model->run(*record, shared, local, residuals);
    for (Eigen::Index k = 0; k < record->z.rows() * 5; ++k) residuals[k] -= record->z(k / 5, k % 5);
    return true;
  }
};

void BM_evaluate_fixed_jet(benchmark::State& state) {
  const Problem p = make_problem(1);
  const int nr = static_cast<int>(p.records[0].z.rows()) * 5;
  ceres::AutoDiffCostFunction<FixedResidual, ceres::DYNAMIC, 20, 6> cost(
      new FixedResidual{p.model.get(), &p.records[0]}, nr);
  const Eigen::VectorXd shared = p.model->shared_start({});
  const Eigen::VectorXd& local = p.records[0].local_start;
  const double* params[2] = {shared.data(), local.data()};
  std::vector<double> res(static_cast<std::size_t>(nr)), js(static_cast<std::size_t>(nr) * 20),
      jl(static_cast<std::size_t>(nr) * 6);
  double* jac[2] = {js.data(), jl.data()};
  for (auto _ : state) {
    if (!cost.Evaluate(params, res.data(), jac)) state.SkipWithError("evaluation failed");
    benchmark::DoNotOptimize(res.data());
  }
}

}  // namespace

BENCHMARK(BM_evaluate_fixed_jet)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_evaluate)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();
BENCHMARK(BM_tuning)
    ->Args({1, 0})
    ->Args({10, 0})
    ->Args({30, 0})
    ->Args({100, 0})
    ->Args({10, 1})
    ->Args({30, 1})
    ->Args({100, 1})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

BENCHMARK_MAIN();

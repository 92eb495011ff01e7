// Output-error tuning of a database with the full nonlinear simulator (app/tuning_model.h):
// the adjustments against a database with the changes written into its tables, the Jet
// Jacobian against central differences, and a synthetic truth (seeded random scale factors
// and an increment on the reference Twin Otter) recovered from noisy doublets within
// 3 Cramér–Rao bounds. The 30-seed scatter check is the hidden test [.montecarlo].
#include <ceres/cost_function.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <string>

#include "core/input_error.h"
#include "estimation/output_error.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/synthetic_doublets.h"
#include "workflows/tuning_model.h"
#include "workflows/tuning_parameters.h"

using namespace tailsim;
using workflows::TuningModel;

namespace {

const AeroDatabase& reference() {
  static const AeroDatabase db = synthetic::reference_twin_otter();
  return db;
}

const char* kParams = "Cmq_wb,CL_t,Cm_wb,CZ_wb@4";
const char* kLateralParams = "Cl_beta,Cl_p,Cn_beta,Cn_r,Cl_da";

// Seeded truth: scale factors 1 + 0.1 N(0,1), the increment 0.05 N(0,1).
std::vector<double> truth_values(const std::vector<workflows::TuningParameter>& p, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n;
  std::vector<double> v;
  for (const auto& q : p) v.push_back(q.start == 1.0 ? 1.0 + 0.1 * n(rng) : 0.05 * n(rng));
  return v;
}

// Jacobian a (autodiff) against b (central differences), row-major nr x cols, per column:
// central differences (Ceres' relative step ~1e-6) carry truncation and rounding errors
// ~1e-6 of the column's size; 1e-4 leaves margin, a wrong derivative (a missing chain-rule
// term) is off by O(1).
void check_columns(const std::vector<double>& a, const std::vector<double>& b, int nr, int cols) {
  for (int c = 0; c < cols; ++c) {
    double scale = 0.0, err = 0.0;
    for (int i = 0; i < nr; ++i) {
      scale = std::max(scale, std::abs(b[i * cols + c]));
      err = std::max(err, std::abs(a[i * cols + c] - b[i * cols + c]));
    }
    INFO("column " << c << " scale " << scale << " error " << err);
    CHECK(scale > 0.0);
    CHECK(err <= 1e-4 * scale);
  }
}

// The model's Jet Jacobian at (shared, local) against its central differences: residuals to
// 1e-12 and every column as check_columns says. The Jet's scalar part and the double run are
// the same equations; they may differ in the last bits (the library's Jet operators round
// differently; simulation_test's bit-identity check fails on main too), so agreement to
// 1e-12 of the residual scale (unit weights).
void check_jacobian(const TuningModel& model, const estimation::OeRecord& rec,
                    const std::vector<double>& shared, const std::vector<double>& local) {
  const auto outputs = static_cast<Eigen::Index>(model.output_names().size());
  auto w = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Ones(outputs));
  std::unique_ptr<ceres::CostFunction> ad(
      model.cost_function(rec, w, estimation::Differentiation::automatic));
  std::unique_ptr<ceres::CostFunction> nd(
      model.cost_function(rec, w, estimation::Differentiation::numeric_central));
  const double* p[2] = {shared.data(), local.data()};
  const int nr = ad->num_residuals();
  const int ns = static_cast<int>(shared.size()), nl = static_cast<int>(local.size());
  std::vector<double> r1(nr), r2(nr), ja(nr * ns), jb(nr * nl), na(nr * ns), nb(nr * nl);
  double* j1[2] = {ja.data(), jb.data()};
  double* j2[2] = {na.data(), nb.data()};
  REQUIRE(ad->Evaluate(p, r1.data(), j1));
  REQUIRE(nd->Evaluate(p, r2.data(), j2));
  for (int i = 0; i < nr; ++i) REQUIRE(r1[i] == Approx(r2[i]).margin(1e-12));
  check_columns(ja, na, nr, ns);
  check_columns(jb, nb, nr, nl);
}

}  // namespace

TEST_CASE("the adjusted simulation equals the simulation of the tuned database", "[tune]") {
  // The candidate written by the tuning must be the model the tuning fitted: adjustments
  // in the build-up (T) and edits of the table values (double) are two implementations.
  const auto params = workflows::parse_tuning_parameters(reference(), "Cmq_wb,CL_t,CZ_wb@4,Cm_wb@2",
                                                         IceState::clean);
  const std::vector<double> values{1.2, 0.9, 0.03, -0.01};
  const AeroDatabase tuned =
      workflows::tuned_database(reference(), params, values, IceState::clean);
  std::mt19937_64 rng(1);
  test::DoubletSpec d;
  d.duration = 6.0;
  d.airspeed = 50.0;  // alpha near 4 deg: the increments' hats are active
  const flight_data::Maneuver m = test::synthetic_doublet(tuned, d, {}, rng);
  TuningModel model(reference(), params);
  const estimation::OeRecord rec = model.prepare(m);
  TuningModel plain(tuned, workflows::parse_tuning_parameters(tuned, "Cmq_wb", IceState::clean));
  const estimation::OeRecord rec2 = plain.prepare(m);
  Eigen::VectorXd shared(4);
  shared << 1.2, 0.9, 0.03, -0.01;
  const Eigen::MatrixXd y = model.simulate(rec, shared, rec.local_start);
  const Eigen::MatrixXd y2 = plain.simulate(rec2, Eigen::VectorXd::Ones(1), rec2.local_start);
  // Same arithmetic up to the order of a product and a sum: agreement to rounding.
  CHECK((y - y2).cwiseAbs().maxCoeff() < 1e-9);
  // And the adjustments matter (the check above is not vacuous).
  const Eigen::MatrixXd y0 = model.simulate(rec, Eigen::Vector4d(1, 1, 0, 0), rec.local_start);
  CHECK((y - y0).cwiseAbs().maxCoeff() > 1e-3);
}

namespace {

// A doublet about the trim elevator near zero (reference, flaps 0, 62 m/s: -0.3 deg), so the
// elevator visits both sides of zero and both elevator terms act.
test::DoubletSpec doublet_across_zero() {
  test::DoubletSpec d;
  d.airspeed = 62.0;
  d.amplitude = 2.0 * units::kDegree;
  d.duration = 6.0;
  return d;
}

// The record's elevator has samples on both sides of zero (else the check is vacuous).
void require_both_sides(const flight_data::Maneuver& m) {
  const auto e = m.values("elevator");
  REQUIRE(std::any_of(e.begin(), e.end(), [](double x) { return x < -0.5 * units::kDegree; }));
  REQUIRE(std::any_of(e.begin(), e.end(), [](double x) { return x > 0.5 * units::kDegree; }));
}

}  // namespace

TEST_CASE("an elevator term scales the elevator increment on its side only", "[tune]") {
  // Hand check of the table edit: with CL_t@up = 0.5 every trailing-edge-up entry lies
  // halfway between its old value and its row's zero-elevator entry; the zero column and the
  // trailing-edge-down entries are untouched (and CL_t@down = 2 doubles their increments).
  const auto params =
      workflows::parse_tuning_parameters(reference(), "CL_t@up,CL_t@down", IceState::clean);
  const AeroDatabase tuned =
      workflows::tuned_database(reference(), params, {0.5, 2.0}, IceState::clean);
  const GriddedTable& before = reference().tail(IceState::clean).lift;
  const GriddedTable& after = tuned.tail(IceState::clean).lift;
  const std::vector<double>& de = before.grid().axis(1).breakpoints;
  const std::size_t ne = de.size();
  const auto zero = static_cast<std::size_t>(std::find(de.begin(), de.end(), 0.0) - de.begin());
  REQUIRE(zero < ne);
  for (std::size_t i = 0; i < before.values().size(); ++i) {
    const std::size_t row = i / ne, j = i % ne;
    const double v = before.values()[i], v0 = before.values()[row * ne + zero];
    const double expected = de[j] < 0.0   ? v0 + 0.5 * (v - v0)
                            : de[j] > 0.0 ? v0 + 2.0 * (v - v0)
                                          : v;
    CHECK(after.values()[i] == Approx(expected).margin(1e-15));
  }
  // The iced tail and the other tables are the reference's.
  CHECK(tuned.tail(IceState::iced).lift.values() == reference().tail(IceState::iced).lift.values());
  CHECK(tuned.tail(IceState::clean).drag.values() ==
        reference().tail(IceState::clean).drag.values());
  // Only the tail tables have an elevator; a table without a zero breakpoint is refused.
  CHECK_THROWS_AS(workflows::parse_tuning_parameters(reference(), "Cm_wb@up", IceState::clean),
                  InputError);
}

TEST_CASE("with elevator terms the adjusted simulation equals the tuned database's", "[tune]") {
  // As above for scale factors and increments: the build-up's elevator split (T) and the
  // table edit (double) are two implementations of one model; here with a scale factor on
  // the same table, which the build-up applies after the split.
  const auto params = workflows::parse_tuning_parameters(
      reference(), "CL_t@up,CL_t@down,CL_t,Cm_wb@2", IceState::clean);
  const std::vector<double> values{0.85, 1.2, 0.95, -0.01};
  const AeroDatabase tuned =
      workflows::tuned_database(reference(), params, values, IceState::clean);
  std::mt19937_64 rng(4);
  const flight_data::Maneuver m = test::synthetic_doublet(tuned, doublet_across_zero(), {}, rng);
  require_both_sides(m);
  TuningModel model(reference(), params);
  const estimation::OeRecord rec = model.prepare(m);
  TuningModel plain(tuned, workflows::parse_tuning_parameters(tuned, "Cmq_wb", IceState::clean));
  const estimation::OeRecord rec2 = plain.prepare(m);
  const Eigen::Vector4d shared(0.85, 1.2, 0.95, -0.01);
  const Eigen::MatrixXd y = model.simulate(rec, shared, rec.local_start);
  const Eigen::MatrixXd y2 = plain.simulate(rec2, Eigen::VectorXd::Ones(1), rec2.local_start);
  CHECK((y - y2).cwiseAbs().maxCoeff() < 1e-9);
  // Each elevator term on its own moves the outputs.
  for (int k = 0; k < 2; ++k) {
    Eigen::Vector4d one = shared;
    one[k] = 1.0;
    CHECK((y - model.simulate(rec, one, rec.local_start)).cwiseAbs().maxCoeff() > 1e-4);
  }
}

TEST_CASE("the Jet Jacobian of the tuning matches central differences", "[tune]") {
  const auto params = workflows::parse_tuning_parameters(reference(), kParams, IceState::clean);
  std::mt19937_64 rng(2);
  test::DoubletSpec d;
  d.duration = 3.0;
  d.airspeed = 50.0;
  const flight_data::Maneuver m = test::synthetic_doublet(reference(), d, {}, rng);
  TuningModel model(reference(), params);
  const estimation::OeRecord rec = model.prepare(m);
  std::vector<double> local(rec.local_start.data(), rec.local_start.data() + 6);
  local[1] += 0.002;
  check_jacobian(model, rec, {1.05, 0.95, 1.1, 0.02}, local);
}

TEST_CASE("the Jet Jacobian with elevator terms matches central differences", "[tune]") {
  const auto params =
      workflows::parse_tuning_parameters(reference(), "CL_t@up,CL_t@down,Cmq_wb", IceState::clean);
  std::mt19937_64 rng(5);
  test::DoubletSpec d = doublet_across_zero();
  d.duration = 3.0;
  const flight_data::Maneuver m = test::synthetic_doublet(reference(), d, {}, rng);
  require_both_sides(m);
  TuningModel model(reference(), params);
  const estimation::OeRecord rec = model.prepare(m);
  std::vector<double> local(rec.local_start.data(), rec.local_start.data() + 6);
  local[1] += 0.002;
  check_jacobian(model, rec, {0.9, 1.1, 1.05}, local);
}

namespace {

struct Recovery {
  estimation::OeResult result;
  std::vector<double> truth;
};

Recovery recover(const char* list, unsigned truth_seed, unsigned noise_seed,
                 const std::vector<test::DoubletSpec>& specs, const test::NoiseSpec& noise = {}) {
  const auto params = workflows::parse_tuning_parameters(reference(), list, IceState::clean);
  Recovery out;
  out.truth = truth_values(params, truth_seed);
  const AeroDatabase truth =
      workflows::tuned_database(reference(), params, out.truth, IceState::clean);
  std::mt19937_64 rng(noise_seed);
  TuningModel model(reference(), params);
  std::vector<estimation::OeRecord> records;
  for (const auto& d : specs)
    records.push_back(model.prepare(test::synthetic_doublet(truth, d, noise, rng)));
  estimation::OeOptions o;
  o.threads = 2;
  out.result = estimation::output_error(model, records, model.shared_start({}), o);
  return out;
}

Recovery recover(unsigned truth_seed, unsigned noise_seed, int maneuvers, double duration) {
  return recover(kParams, truth_seed, noise_seed, test::doublet_campaign(maneuvers, duration));
}

// The run converged and every estimate lies within 3 Cramer-Rao bounds of its truth.
void require_within_3_bounds(const Recovery& r) {
  INFO(r.result.message);
  REQUIRE(r.result.ok());
  for (std::size_t i = 0; i < r.truth.size(); ++i) {
    const auto& p = r.result.parameters[i];
    INFO(p.name << ": truth " << r.truth[i] << " estimate " << p.value << " crb " << p.crb);
    CHECK(p.crb > 0.0);
    CHECK(std::abs(p.value - r.truth[i]) < 3.0 * p.crb);
  }
}

}  // namespace

TEST_CASE("tuning recovers a seeded truth within 3 bounds", "[tune]") {
  const auto t0 = std::chrono::steady_clock::now();
  const Recovery r = recover(7, 11, 20, 6.0);
  require_within_3_bounds(r);
  // White noise of the generator's sizes: the residual standard deviations are those sizes
  // (5 % for the sample sizes here, 20 x 301 samples).
  const test::NoiseSpec n;
  const double sd[5] = {n.alpha, n.q, n.theta, n.airspeed, n.az};
  for (int j = 0; j < 5; ++j) {
    INFO(r.result.outputs[j].name);
    CHECK(r.result.outputs[j].residual_std == Approx(sd[j]).epsilon(0.05));
  }
  WARN("20 doublets x 6 s: "
       << r.result.iterations << " iterations, "
       << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s");
}

TEST_CASE("tuning recovers seeded elevator effectiveness on each side within 3 bounds", "[tune]") {
  // Truth: the reference with CL_t's elevator increment scaled by 1 + 0.1 N(0,1) on each side
  // (and Cmq_wb likewise); 8 doublets about trim elevators near zero (58..70 m/s, -1.0..+0.3
  // deg) with amplitudes 1.5..3 deg, sensor noise. Started from the reference (scales 1).
  std::vector<test::DoubletSpec> specs;
  for (int i = 0; i < 8; ++i) {
    test::DoubletSpec d;
    d.id = fmt::format("across{:02d}", i);
    d.airspeed = 58.0 + 12.0 * (i % 4) / 3.0;
    d.amplitude = (i % 2 == 0 ? 1.0 : -1.0) * (1.5 + 0.5 * (i % 4)) * units::kDegree;
    d.duration = 6.0;
    specs.push_back(d);
  }
  const Recovery r = recover("CL_t@up,CL_t@down,Cmq_wb", 3, 17, specs);
  require_within_3_bounds(r);
}

TEST_CASE("the lateral tuning's Jet Jacobian matches central differences", "[tune]") {
  const auto params =
      workflows::parse_tuning_parameters(reference(), kLateralParams, IceState::clean);
  std::mt19937_64 rng(3);
  test::DoubletSpec d = test::lateral_doublet_campaign(1, 4.0).front();
  d.pulse = 0.8;
  TuningModel model(reference(), params);
  REQUIRE(model.axes() == workflows::TuningAxes::both);
  REQUIRE(model.output_names().size() == 10);
  const estimation::OeRecord rec =
      model.prepare(test::synthetic_doublet(reference(), d, test::lateral_noise(), rng));
  std::vector<double> local(rec.local_start.data(), rec.local_start.data() + 12);
  local[1] += 0.002;  // alpha0
  local[6] += 0.002;  // beta0
  local[7] += 0.01;   // p0
  check_jacobian(model, rec, {1.05, 0.95, 1.1, 0.9, 1.08}, local);
}

TEST_CASE("lateral tuning recovers a seeded truth within 3 bounds", "[tune]") {
  // Truth: the reference with seeded scale factors on Cl_beta, Cl_p, Cn_beta, Cn_r, Cl_da
  // (1 + 0.1 N(0,1)); 12 aileron-then-rudder doublets x 8 s with sensor noise on every
  // output. Started from the reference (scales 1); all ten outputs are fitted.
  const auto t0 = std::chrono::steady_clock::now();
  const Recovery r = recover(kLateralParams, 5, 13, test::lateral_doublet_campaign(12, 8.0),
                             test::lateral_noise());
  require_within_3_bounds(r);
  const test::NoiseSpec n = test::lateral_noise();
  const double sd[10] = {n.alpha, n.q, n.theta, n.airspeed, n.az, n.beta, n.p, n.r, n.phi, n.ay};
  REQUIRE(r.result.outputs.size() == 10);
  for (int j = 0; j < 10; ++j) {
    INFO(r.result.outputs[j].name);
    CHECK(r.result.outputs[j].residual_std == Approx(sd[j]).epsilon(0.05));
  }
  double worst = 0.0;
  for (std::size_t i = 0; i < r.truth.size(); ++i)
    worst = std::max(
        worst, std::abs(r.result.parameters[i].value - r.truth[i]) / r.result.parameters[i].crb);
  WARN("12 lateral doublets x 8 s: worst |estimate - truth| "
       << worst << " CRB, " << r.result.iterations << " iterations, "
       << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s");
}

TEST_CASE("a tuning of longitudinal tables fits the longitudinal outputs only", "[tune]") {
  const TuningModel lon(reference(), workflows::parse_tuning_parameters(
                                         reference(), "Cmq_wb,CZ_wb@4", IceState::clean));
  CHECK(lon.axes() == workflows::TuningAxes::longitudinal);
  CHECK(lon.output_names() == std::vector<std::string>{"alpha", "q", "theta", "V", "az"});
  CHECK(lon.local_names().size() == 6);
  const TuningModel mixed(
      reference(), workflows::parse_tuning_parameters(reference(), "Cmq_wb,Cl_p", IceState::clean));
  CHECK(mixed.axes() == workflows::TuningAxes::both);
  CHECK(mixed.output_names().size() == 10);
  CHECK(mixed.local_names().size() == 12);
}

namespace {

// 30 noise seeds on one truth: the sample scatter of each estimate over the mean CRB must
// lie in 0.5..2 (with 30 seeds the ratio's own sampling spread is about 13 %).
void check_scatter_against_bounds(const std::function<Recovery(unsigned)>& recover_seed) {
  std::vector<std::vector<double>> est;
  std::vector<double> crb_mean;
  std::vector<double> truth;
  std::vector<std::string> names;
  const int seeds = 30;
  for (int s = 0; s < seeds; ++s) {
    const Recovery r = recover_seed(100 + static_cast<unsigned>(s));
    REQUIRE(r.result.ok());
    truth = r.truth;
    names.clear();
    for (std::size_t i = 0; i < truth.size(); ++i) names.push_back(r.result.parameters[i].name);
    est.emplace_back();
    crb_mean.resize(truth.size());
    for (std::size_t i = 0; i < truth.size(); ++i) {
      est.back().push_back(r.result.parameters[i].value);
      crb_mean[i] += r.result.parameters[i].crb / seeds;
    }
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    double mean = 0.0, var = 0.0;
    for (const auto& e : est) mean += e[i] / seeds;
    for (const auto& e : est) var += (e[i] - mean) * (e[i] - mean) / (seeds - 1);
    const double sd = std::sqrt(var);
    WARN(names[i] << ": truth " << truth[i] << " mean " << mean << " scatter " << sd << " mean crb "
                  << crb_mean[i] << " ratio " << sd / crb_mean[i]);
    CHECK(sd / crb_mean[i] < 2.0);
    CHECK(sd / crb_mean[i] > 0.5);
  }
}

}  // namespace

TEST_CASE("over 30 noise seeds the scatter agrees with the bounds", "[.montecarlo]") {
  check_scatter_against_bounds([](unsigned seed) { return recover(7, seed, 20, 8.0); });
}

TEST_CASE("lateral: over 30 noise seeds the scatter agrees with the bounds", "[.montecarlo]") {
  check_scatter_against_bounds([](unsigned seed) {
    return recover(kLateralParams, 5, seed, test::lateral_doublet_campaign(12, 8.0),
                   test::lateral_noise());
  });
}

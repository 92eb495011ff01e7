// Output error on synthetic lateral maneuvers: the model's simulation against an exact
// first-order-hold solution of the documented equations (built here independently), recovery
// of random true derivatives within 3 CRB, the scatter over 30 noise seeds against the CRBs,
// the finite-difference Jacobian reaching the same optimum, the statuses, and a long record's
// residual blocks and streamed Jacobian against the one-pass cost function.

#include "estimation/output_error.h"
#include "estimation/oe_lateral_model.h"
#include "estimation/oe_longitudinal_model.h"

#include <ceres/cost_function.h>
#include <catch2/catch.hpp>

#include <unsupported/Eigen/MatrixFunctions>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace tailsim;
using namespace tailsim::estimation;
using flight_data::Channel;
using flight_data::Maneuver;

namespace {

// A light twin near 74 m/s (Twin Otter-like), SI.
constexpr double kV = 74.0, kQbar = 2700.0, kAlpha = 0.02, kTheta = 0.03, kMass = 4900.0;
constexpr double kIxx = 28000.0, kIzz = 52000.0, kIxz = 1500.0, kS = 39.25, kB = 19.81;
constexpr double kG0 = 9.80665;

Channel channel(const std::string& name, const std::string& unit, std::vector<double> si) {
  return Channel{name, units::parse(unit), std::move(si)};
}

double aileron_at(double t) {  // doublet at 1 s, 0.08 rad, 1 s per half
  if (t >= 1.0 && t < 2.0) return 0.08;
  if (t >= 2.0 && t < 3.0) return -0.08;
  return 0.0;
}
double rudder_at(double t) {  // 2-1-1 at 5 s, 0.05 rad, 0.6 s unit
  if (t >= 5.0 && t < 6.2) return 0.05;
  if (t >= 6.2 && t < 6.8) return -0.05;
  if (t >= 6.8 && t < 7.4) return 0.05;
  return 0.0;
}

// Flight condition and inputs only; the outputs are filled in after prepare().
Maneuver lateral_maneuver(double duration, double dt, double (*da)(double) = aileron_at,
                          double (*dr)(double) = rudder_at) {
  const auto n = static_cast<std::size_t>(std::lround(duration / dt)) + 1;
  std::vector<double> t(n), a(n), r(n), zero(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    t[k] = static_cast<double>(k) * dt;
    a[k] = da(t[k]);
    r[k] = dr(t[k]);
  }
  const auto constant = [n](double v) { return std::vector<double>(n, v); };
  flight_data::Metadata md;
  md.source_file = "synthetic.csv";
  md.maneuver_id = "synthetic";
  md.reference_geometry = flight_data::ReferenceGeometry{kS, kB, 2.0};
  return Maneuver(
      md, {channel("t", "s", t), channel("beta", "rad", zero), channel("p", "rad/s", zero),
           channel("r", "rad/s", zero), channel("phi", "rad", zero), channel("ay", "m/s2", zero),
           channel("aileron", "rad", a), channel("rudder", "rad", r),
           channel("V", "m/s", constant(kV)), channel("qbar", "Pa", constant(kQbar)),
           channel("alpha", "rad", constant(kAlpha)), channel("theta", "rad", constant(kTheta)),
           channel("mass", "kg", constant(kMass)), channel("Ixx", "kg-m2", constant(kIxx)),
           channel("Izz", "kg-m2", constant(kIzz)), channel("Ixz", "kg-m2", constant(kIxz))});
}

// Twin-Otter-like derivatives (SIDPAC's f1_017 values), perturbed by ±20 % (seeded).
Eigen::VectorXd random_truth(unsigned seed) {
  Eigen::VectorXd s(13);
  s << -0.86, 0.93, 0.38, -0.12, -0.59, 0.19, -0.23, 0.042, 0.086, -0.064, -0.19, -0.003, -0.135;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> f(0.8, 1.2);
  for (Eigen::Index i = 0; i < s.size(); ++i) s[i] *= f(rng);
  return s;
}

Eigen::VectorXd biases() {
  Eigen::VectorXd l = Eigen::VectorXd::Zero(9);
  l.tail(5) << -6e-4, 5e-3, -1.5e-2, -3e-3, -3e-4;  // of the size SIDPAC found on f1_017
  return l;
}

// SIDPAC's f1_017 residual levels (β, p, r, φ rad/rad/s; ay g), white.
const Eigen::VectorXd kNoise =
    (Eigen::VectorXd(5) << 0.002, 0.004, 0.0022, 0.005, 0.007).finished();

// Noisy measurements from the truth; sample 0 stays exact, because the model's perturbation
// data are referred to the first sample (an error there is a constant output offset).
void add_noise(OeRecord& rec, const Eigen::MatrixXd& y, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n01;
  rec.z = y;
  for (Eigen::Index k = 1; k < y.rows(); ++k)
    for (Eigen::Index j = 0; j < y.cols(); ++j) rec.z(k, j) += kNoise[j] * n01(rng);
}

}  // namespace

TEST_CASE("lateral model: RK2 simulation converges to the exact first-order-hold solution") {
  // A, B of the documented equations (oe_lateral_model.h), written out here.
  const Eigen::VectorXd s = random_truth(7);
  const double qsmv = kQbar * kS / (kMass * kV), b2v = kB / (2.0 * kV), qsb = kQbar * kS * kB;
  const double gam = kIxx * kIzz - kIxz * kIxz;
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 3> bu = Eigen::Matrix<double, 4, 3>::Zero();  // δa, δr, 1
  a.row(0) << qsmv * s[0], std::sin(kAlpha), qsmv * s[1] * b2v - std::cos(kAlpha),
      kG0 * std::cos(kTheta) / kV;
  bu.row(0) << 0.0, qsmv * s[2], -6e-4;
  Eigen::Matrix<double, 2, 5> lm;  // L/qSb and N/qSb rows over β, p, r, δa, δr
  lm.row(0) << s[3], s[4] * b2v, s[5] * b2v, s[6], s[7];
  lm.row(1) << s[8], s[9] * b2v, s[10] * b2v, s[11], s[12];
  Eigen::Matrix2d inertia;
  inertia << kIzz, kIxz, kIxz, kIxx;
  const Eigen::Matrix<double, 2, 5> pr = qsb * inertia * lm / gam;
  a.block<2, 3>(1, 0) = pr.leftCols(3);
  bu.block<2, 2>(1, 0) = pr.rightCols(2);
  bu(1, 2) = 5e-3;
  bu(2, 2) = -1.5e-2;
  a.row(3) << 0.0, 1.0, std::tan(kTheta), 0.0;
  bu(3, 2) = -3e-3;
  // First-order hold, exactly: d/dt [x; u; u̇] = [[A B 0]; [0 0 I]; [0 0 0]] [x; u; u̇].
  Eigen::Matrix<double, 10, 10> aug = Eigen::Matrix<double, 10, 10>::Zero();
  aug.block<4, 4>(0, 0) = a;
  aug.block<4, 3>(0, 4) = bu;
  aug.block<3, 3>(4, 7) = Eigen::Matrix3d::Identity();
  const double h = 0.02, duration = 10.0;
  const Eigen::Matrix<double, 10, 10> phi = (aug * h).exp();
  const auto model = make_lateral_model({.hold_initial_state = false});
  Eigen::VectorXd local = biases();
  local.head(4) << 0.01, -0.02, 0.015, 0.03;

  // Smooth inputs so the order of convergence shows (the 2-1-1 edges would not be FOH).
  const auto da = [](double t) { return 0.08 * std::sin(1.3 * t); };
  const auto dr = [](double t) { return 0.05 * std::sin(2.1 * t + 0.4) - 0.05 * std::sin(0.4); };
  const Maneuver m20 = lateral_maneuver(duration, h, +da, +dr);
  const Maneuver m10 = lateral_maneuver(duration, h / 2, +da, +dr);
  const Maneuver m05 = lateral_maneuver(duration, h / 4, +da, +dr);
  const auto y20 = model->simulate(model->prepare(m20), s, local);
  const auto y10 = model->simulate(model->prepare(m10), s, local);
  const auto y05 = model->simulate(model->prepare(m05), s, local);
  // Exact FOH at h = 0.005 (its input is then within 4e-6 rad of the sine: reference).
  const auto rec05 = model->prepare(m05);
  Eigen::Matrix<double, 10, 10> phi05 = (aug * (h / 4)).exp();
  Eigen::Matrix<double, 10, 1> z;
  double e20 = 0.0, e10 = 0.0, e05 = 0.0, scale = 0.0;
  Eigen::Vector4d x = local.head(4);
  for (Eigen::Index k = 0; k < rec05.z.rows(); ++k) {
    if (k % 4 == 0) {
      const Eigen::Index i = k / 4;
      e20 = std::max(e20, (y20.row(i).head(4).transpose() - x).cwiseAbs().maxCoeff());
      e10 = std::max(e10, (y10.row(2 * i).head(4).transpose() - x).cwiseAbs().maxCoeff());
      scale = std::max(scale, x.cwiseAbs().maxCoeff());
    }
    e05 = std::max(e05, (y05.row(k).head(4).transpose() - x).cwiseAbs().maxCoeff());
    // ay from the model's own β, r: the output equation, to rounding.
    const double ay = kQbar * kS / (kMass * kG0) *
                          (s[0] * y05(k, 0) + s[1] * b2v * y05(k, 2) + s[2] * rec05.u(k, 1)) +
                      local[8];
    CHECK(std::abs(y05(k, 4) - ay) < 1e-12);
    if (k + 1 == rec05.z.rows()) break;
    z << x, rec05.u(k, 0), rec05.u(k, 1), 1.0,
        (rec05.u.row(k + 1) - rec05.u.row(k)).transpose() / (h / 4), 0.0;
    x = (phi05 * z).head(4);
  }
  (void)phi;
  std::printf("RK2 max state error vs exact FOH: h=0.02 %.3g, 0.01 %.3g, 0.005 %.3g (peak %.3g)\n",
              e20, e10, e05, scale);
  // Second order: halving h divides the error by about 4 (3 .. 5 allows the reference's own
  // FOH input error, which is O(h²) at h = 0.005 and shares the 0.005 grid).
  CHECK(e20 / e10 > 3.0);
  CHECK(e20 / e10 < 5.0);
  CHECK(e20 < 1e-3 * scale);  // and small at the data rate
}

TEST_CASE("output error recovers random true derivatives within 3 CRB, FD Jacobian agrees") {
  const auto model = make_lateral_model();  // SIDPAC setup: x0 = 0 held
  std::vector<OeRecord> records;
  const Eigen::VectorXd truth = random_truth(42);
  // Two maneuvers with their own biases: shared derivatives, local biases.
  for (unsigned i = 0; i < 2; ++i) {
    OeRecord rec = model->prepare(lateral_maneuver(15.0, 0.02));
    rec.id = std::string("m").append(std::to_string(i));
    Eigen::VectorXd local = biases() * (i == 0 ? 1.0 : -0.5);
    add_noise(rec, model->simulate(rec, truth, local), 100 + i);
    records.push_back(rec);
  }
  Eigen::VectorXd start = truth;
  start.array() *= 1.3;  // 30 % off
  const auto t0 = std::chrono::steady_clock::now();
  const auto ad = output_error(*model, records, start);
  const auto t1 = std::chrono::steady_clock::now();
  OeOptions numeric;
  numeric.differentiation = Differentiation::numeric_central;
  const auto fd = output_error(*model, records, start, numeric);
  const auto t2 = std::chrono::steady_clock::now();
  REQUIRE(ad.ok());
  REQUIRE(fd.ok());
  const double tad = std::chrono::duration<double>(t1 - t0).count();
  const double tfd = std::chrono::duration<double>(t2 - t1).count();
  std::printf(
      "Jacobian check: automatic %.3f s, central differences %.3f s, ratio %.2f "
      "(%d vs %d iterations)\n",
      tad, tfd, tfd / tad, ad.iterations, fd.iterations);
  for (int j = 0; j < 13; ++j) {
    const auto& p = ad.parameters[static_cast<std::size_t>(j)];
    INFO(p.name);
    CHECK(std::abs(p.value - truth[j]) < 3.0 * p.crb);
    // Same optimum: central-difference Jacobians are accurate to ~1e-8 relative, far below
    // what moves an estimate by 1e-3 CRB.
    CHECK(std::abs(fd.parameters[static_cast<std::size_t>(j)].value - p.value) < 1e-3 * p.crb);
  }
  for (const auto& p : ad.parameters) {
    if (p.held || p.maneuver.empty()) continue;
    INFO(p.name);
    const Eigen::VectorXd local = biases() * (p.maneuver == "m0" ? 1.0 : -0.5);
    const auto& names = model->local_names();
    const auto j = std::find(names.begin(), names.end(), p.name.substr(3)) - names.begin();
    CHECK(std::abs(p.value - local[j]) < 3.0 * p.crb);
  }
}

TEST_CASE("over 30 noise seeds the scatter of the estimates agrees with the CRBs") {
  const auto model = make_lateral_model();
  const Eigen::VectorXd truth = random_truth(3);
  const OeRecord clean = model->prepare(lateral_maneuver(10.0, 0.02));
  const Eigen::MatrixXd y = model->simulate(clean, truth, biases());
  constexpr int kSeeds = 30;
  Eigen::MatrixXd est(kSeeds, 13);
  Eigen::VectorXd crb = Eigen::VectorXd::Zero(13);
  for (int seed = 0; seed < kSeeds; ++seed) {
    OeRecord rec = clean;
    add_noise(rec, y, 1000 + static_cast<unsigned>(seed));
    const auto r = output_error(*model, {rec}, truth);
    REQUIRE(r.ok());
    for (int j = 0; j < 13; ++j) {
      est(seed, j) = r.parameters[static_cast<std::size_t>(j)].value;
      crb[j] += r.parameters[static_cast<std::size_t>(j)].crb / kSeeds;
    }
  }
  for (int j = 0; j < 13; ++j) {
    const double mean = est.col(j).mean();
    const double scatter = std::sqrt((est.col(j).array() - mean).square().sum() / (kSeeds - 1));
    INFO(model->shared_names()[static_cast<std::size_t>(j)]);
    std::printf("%-11s scatter %.3g mean CRB %.3g ratio %.2f\n",
                model->shared_names()[static_cast<std::size_t>(j)].c_str(), scatter, crb[j],
                scatter / crb[j]);
    // 30 seeds estimate a σ to ±13 % (1σ); the acceptance factor is 2.
    CHECK(scatter / crb[j] > 0.5);
    CHECK(scatter / crb[j] < 2.0);
  }
}

TEST_CASE("output error reports statuses with reasons") {
  const auto model = make_lateral_model();
  const Eigen::VectorXd truth = random_truth(5);
  OeRecord rec = model->prepare(lateral_maneuver(10.0, 0.02));
  add_noise(rec, model->simulate(rec, truth, biases()), 9);
  OeOptions one;
  one.max_relaxations = 1;
  one.r_tolerance = 1e-9;
  const auto r = output_error(*model, {rec}, truth * 1.2, one);
  CHECK(r.status == OeStatus::not_converged);
  CHECK(r.message.find("relaxation") != std::string::npos);
  // Without a rudder input the rudder derivatives are not identifiable.
  const auto no_rudder = [](double) { return 0.0; };
  OeRecord flat = model->prepare(lateral_maneuver(10.0, 0.02, aileron_at, +no_rudder));
  add_noise(flat, model->simulate(flat, truth, biases()), 10);
  const auto s = output_error(*model, {flat}, truth);
  CHECK(s.status == OeStatus::singular);
  INFO(s.message);
  // The message names the parameters a user must drop: every rudder derivative, nothing
  // else (their sensitivities are exactly zero without a rudder input).
  for (const std::string& name : model->shared_names()) {
    INFO(name);
    const bool rudder = name.find("rudder") != std::string::npos;
    CHECK((s.message.find(name + ",") != std::string::npos ||
           s.message.find(name + " ha") != std::string::npos) == rudder);
  }
  CHECK(s.message.find("zero sensitivity") != std::string::npos);
}

TEST_CASE("output error reports the relaxation steps it performed") {
  const auto model = make_lateral_model();
  const Eigen::VectorXd truth = random_truth(5);
  OeRecord rec = model->prepare(lateral_maneuver(10.0, 0.02));
  add_noise(rec, model->simulate(rec, truth, biases()), 9);
  // Each relaxation step ends in one R update, reported to the progress callback with
  // max |R_new/R - 1|: the steps the estimator really made, counted independently.
  std::vector<double> changes;
  OeOptions options;
  options.progress = [&changes](const OeProgress& p) {
    if (p.r_update) changes.push_back(p.max_r_change);
  };

  SECTION("R never settles: the max_relaxations steps, not one more") {
    options.max_relaxations = 2;
    options.r_tolerance = 1e-12;
    const auto r = output_error(*model, {rec}, truth * 1.2, options);
    CHECK(r.status == OeStatus::not_converged);
    CHECK(r.message.find("after 2 relaxation steps") != std::string::npos);
    REQUIRE(changes.size() == 2);
    for (const double c : changes) CHECK(c > options.r_tolerance);  // the tolerance was not met
    CHECK(r.relaxations == 2);
  }
  SECTION("a tolerance any R update meets: one step") {
    options.max_relaxations = 3;
    options.r_tolerance = 1e9;
    const auto r = output_error(*model, {rec}, truth * 1.2, options);
    REQUIRE(r.ok());
    CHECK(changes.size() == 1);
    CHECK(r.relaxations == 1);
  }
  SECTION("R settles within max_relaxations (5 %): the steps it took") {
    const auto r = output_error(*model, {rec}, truth * 1.2, options);
    REQUIRE(r.ok());
    REQUIRE(changes.size() >= 2);  // from 20 % off, the first R update is larger than 5 %
    CHECK(static_cast<int>(changes.size()) < options.max_relaxations);
    for (std::size_t i = 0; i + 1 < changes.size(); ++i) CHECK(changes[i] > options.r_tolerance);
    CHECK(changes.back() <= options.r_tolerance);
    CHECK(r.relaxations == static_cast<int>(changes.size()));
  }
}

TEST_CASE("longitudinal model holds an unaccelerated flight condition (independent trim)") {
  // Banked, climbing, rolling and yawing, but unaccelerated: the specific force is −g along
  // the earth's down axis, so ax = g sin θ and the Z force that keeps α̇ = 0 is
  // Z/m = −g cos θ cos φ; the pitching moment that keeps q̇ = 0 cancels the inertia coupling,
  // q̄Sc̄ Cm0 = −[(Izz − Ixx) p r + Ixz (r² − p²)]. Both are written here from mechanics,
  // not from the model, so a sign or a gravity term wrong in the model breaks the test.
  const double alpha = 0.05, theta = 0.12, phi = 0.3, p = 0.1, r = 0.05, v = 70.0;
  const double iyy = 40000.0, cbar = 2.0;
  const std::size_t n = 501;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = 0.02 * static_cast<double>(k);
  const auto c = [n](double x) { return std::vector<double>(n, x); };
  flight_data::Metadata md;
  md.source_file = "synthetic.csv";
  md.maneuver_id = "trim";
  md.reference_geometry = flight_data::ReferenceGeometry{kS, kB, cbar};
  const Maneuver m(
      md, {channel("t", "s", t), channel("alpha", "rad", c(alpha)), channel("q", "rad/s", c(0.0)),
           channel("az", "m/s2", c(0.0)), channel("elevator", "rad", c(-0.02)),
           channel("V", "m/s", c(v)), channel("beta", "rad", c(0.0)), channel("p", "rad/s", c(p)),
           channel("r", "rad/s", c(r)), channel("phi", "rad", c(phi)),
           channel("theta", "rad", c(theta)), channel("qbar", "Pa", c(kQbar)),
           channel("ax", "m/s2", c(kG0 * std::sin(theta))), channel("mass", "kg", c(kMass)),
           channel("Ixx", "kg-m2", c(kIxx)), channel("Iyy", "kg-m2", c(iyy)),
           channel("Izz", "kg-m2", c(kIzz)), channel("Ixz", "kg-m2", c(kIxz))});
  const auto model = make_longitudinal_model();
  const OeRecord rec = model->prepare(m);
  Eigen::VectorXd shared(5);
  shared << -5.5, -0.4, -1.2, -30.0, -1.6;
  const double cz0 = -kMass * kG0 * std::cos(theta) * std::cos(phi) / (kQbar * kS);
  const double cm0 = -((kIzz - kIxx) * p * r + kIxz * (r * r - p * p)) / (kQbar * kS * cbar);
  Eigen::VectorXd local(5);
  local << alpha, 0.0, cz0, cm0, 0.0;
  CHECK(rec.local_start[0] == Approx(alpha).margin(1e-12));  // smoothed end point of a constant
  const auto y = model->simulate(rec, shared, local);
  for (Eigen::Index k = 0; k < y.rows(); ++k) {
    CHECK(std::abs(y(k, 0) - alpha) < 1e-12);
    CHECK(std::abs(y(k, 1)) < 1e-12);
    CHECK(y(k, 2) == Approx(-std::cos(theta) * std::cos(phi)).epsilon(1e-12));  // az in g
  }
  // A nose-down Cm0 step must pitch the nose down (q < 0), and α must follow.
  local[3] = cm0 - 0.01;
  const auto y2 = model->simulate(rec, shared, local);
  CHECK(y2(20, 1) < 0.0);
  CHECK(y2(20, 0) < alpha);
}

TEST_CASE(
    "a long record's residual blocks and streamed Jacobian equal the one-pass cost function") {
  // 45,001 samples: the lateral model cuts them into residual blocks of 19,065 samples (2^21
  // Jacobian entries each), each continuing from the state where the previous one ended.
  const auto model = make_lateral_model({.hold_initial_state = false});
  OeRecord rec = model->prepare(lateral_maneuver(900.0, 0.02));
  Eigen::VectorXd local = biases();
  local.head(4) << 0.01, -0.02, 0.005, 0.03;
  add_noise(rec, model->simulate(rec, random_truth(5), local), 5);
  const auto weights = std::make_shared<Eigen::VectorXd>(kNoise.cwiseInverse());
  const std::unique_ptr<ceres::CostFunction> whole(
      model->cost_function(rec, weights, Differentiation::automatic));
  std::vector<std::unique_ptr<ceres::CostFunction>> blocks;
  for (ceres::CostFunction* c : model->cost_functions(rec, weights, Differentiation::automatic))
    blocks.emplace_back(c);
  REQUIRE(blocks.size() == 3);
  const int nr = whole->num_residuals();
  REQUIRE(nr == 45001 * 5);

  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  struct Evaluation {
    Eigen::VectorXd r;
    RowMajor js, jl;
  };
  const auto evaluate = [](const ceres::CostFunction& c, const Eigen::VectorXd& s,
                           const Eigen::VectorXd& l, bool jacobians) {
    Evaluation e{Eigen::VectorXd::Zero(c.num_residuals()),
                 RowMajor::Zero(c.num_residuals(), s.size()),
                 RowMajor::Zero(c.num_residuals(), l.size())};
    const double* p[2] = {s.data(), l.data()};
    double* j[2] = {e.js.data(), e.jl.data()};
    REQUIRE(c.Evaluate(p, e.r.data(), jacobians ? j : nullptr));
    return e;
  };
  // Blocks in the given order, placed at their rows; compared with the whole record exactly.
  const auto check = [&](const Eigen::VectorXd& s, const Eigen::VectorXd& l,
                         const std::vector<std::size_t>& order, bool jacobians) {
    const Evaluation expected = evaluate(*whole, s, l, jacobians);
    std::vector<int> first(blocks.size() + 1, 0);
    for (std::size_t b = 0; b < blocks.size(); ++b)
      first[b + 1] = first[b] + blocks[b]->num_residuals();
    REQUIRE(first.back() == nr);
    for (std::size_t b : order) {
      const Evaluation e = evaluate(*blocks[b], s, l, jacobians);
      const int rows = blocks[b]->num_residuals();
      CHECK((e.r.array() == expected.r.segment(first[b], rows).array()).all());
      CHECK((e.js.array() == expected.js.middleRows(first[b], rows).array()).all());
      CHECK((e.jl.array() == expected.jl.middleRows(first[b], rows).array()).all());
    }
    return expected;
  };
  const Eigen::VectorXd start = 1.3 * random_truth(5);
  const Eigen::VectorXd local_start = Eigen::VectorXd::Zero(9);
  check(start, local_start, {2, 1, 0}, true);   // the last block integrates from the start
  check(start, local_start, {0, 1, 2}, false);  // in double
  const Evaluation moved = check(1.1 * start, local, {1, 0, 2}, true);  // a new point

  // The streamed Jacobian (the bounds' input) row by row against the one pass.
  Eigen::Index samples = 0;
  bool equal = true;
  REQUIRE(model->residual_jacobian(
      rec, weights, 1.1 * start, local, [&](Eigen::Index k, const double* rows) {
        equal = equal && k == samples;
        for (Eigen::Index j = 0; j < 5; ++j)
          for (Eigen::Index c = 0; c < 22; ++c) {
            const double expected = c < 13 ? moved.js(k * 5 + j, c) : moved.jl(k * 5 + j, c - 13);
            equal = equal && rows[j * 22 + c] == expected;
          }
        ++samples;
      }));
  CHECK(samples == 45001);
  CHECK(equal);
}

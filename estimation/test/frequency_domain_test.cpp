// Frequency-domain output error (frequency_domain_estimation.h) on synthetic records: a
// longitudinal short period simulated in the time domain (fine RK4, at rest at both ends, so
// the finite transform is exact) must give back the true derivatives; lateral spectra with
// known complex noise must scatter about the truth as the Cramér–Rao bounds say.

#include "estimation/fourier_transform.h"
#include "estimation/frequency_domain_estimation.h"
#include "estimation/frequency_domain_model.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>

using namespace tailsim::estimation;

namespace {

// A raised-cosine doublet: +1 on [t0, t0 + w], −1 on [t0 + w, t0 + 2w], smooth edges.
double doublet(double t, double t0, double w) {
  const auto bump = [&](double a) {
    if (t < a || t > a + w) return 0.0;
    return 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * (t - a) / w));
  };
  return bump(t0) - bump(t0 + w);
}

}  // namespace

TEST_CASE("fdoe recovers a simulated longitudinal short period") {
  const auto model = make_frequency_domain_model("sidpac-lon");
  Eigen::VectorXd c(4);
  c << 0.2907, 6.378, 0.01341, 2.187;  // q̄S/mV, q̄Sc̄/Iyy, c̄/2V, q̄S/mg for a light twin
  Eigen::VectorXd truth(5);
  truth << -6.9, -0.35, -1.49, -34.0, -1.84;
  const StateSpace s = model->system(c, truth);
  const double dt = 0.02;
  const Eigen::Index n = 1001;
  FdRecord rec{"synthetic", dt, Eigen::MatrixXd(n, 3), Eigen::MatrixXd(n, 1), c};
  const auto input = [](double t) { return 0.02 * doublet(t, 2.0, 1.0); };
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  const int sub = 20;
  const double h = dt / sub;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    rec.u(k, 0) = input(t);
    rec.z.row(k) = (s.c * x + s.d * rec.u(k, 0)).transpose();
    for (int j = 0; j < sub; ++j) {
      const double ts = t + j * h;
      const auto f = [&](const Eigen::Vector2d& xx, double tt) -> Eigen::Vector2d {
        return s.a * xx + s.b * input(tt);
      };
      const Eigen::Vector2d k1 = f(x, ts), k2 = f(x + 0.5 * h * k1, ts + 0.5 * h),
                            k3 = f(x + 0.5 * h * k2, ts + 0.5 * h), k4 = f(x + h * k3, ts + h);
      x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  REQUIRE(rec.z.bottomRows(1).cwiseAbs().maxCoeff() < 1e-12);  // at rest at the end
  // A little white measurement noise keeps the noise spectrum well defined.
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-6);
  for (Eigen::Index k = 1; k + 1 < n; ++k)
    for (int j = 0; j < 3; ++j) rec.z(k, j) += noise(rng);
  const FdSpectra sp = transform_records({rec}, FdOptions{});
  Eigen::VectorXd start = truth * 1.2;
  const FdoeResult r = fdoe(*model, sp, start);
  INFO(r.message);
  REQUIRE(r.ok());
  for (Eigen::Index k = 0; k < truth.size(); ++k) {
    INFO(r.parameters[static_cast<std::size_t>(k)].name);
    CHECK(r.parameters[static_cast<std::size_t>(k)].value == Approx(truth[k]).epsilon(1e-4));
  }
}

TEST_CASE("fdoe on noisy lateral spectra scatters as its Cramér–Rao bounds") {
  const auto model = make_frequency_domain_model("sidpac-lat");
  // Twin Otter-like constants (see frequency_domain_model.h for the order).
  const double v = 73.8, qs = 2700.0 * 39.25, m = 4940.0, g = 9.80665, b = 19.81;
  const double ixx = 28370.0, izz = 52170.0, ixz = 1528.0, gam = ixx * izz - ixz * ixz;
  Eigen::VectorXd c(11);
  c << qs / (m * v), std::sin(0.05), std::cos(0.05), g * std::cos(0.03) / v, std::tan(0.03),
      b / (2.0 * v), qs * b, izz / gam, ixz / gam, ixx / gam, qs / (m * g);
  Eigen::VectorXd truth(13);
  truth << -0.86, 0.89, 0.34, -0.12, -0.59, 0.17, -0.23, 0.026, 0.085, -0.066, -0.19, -0.0036,
      -0.137;
  const double dt = 0.02;
  const Eigen::Index n = 1001;
  Eigen::MatrixXd u(n, 2);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    u(k, 0) = 0.05 * doublet(t, 9.0, 1.0);
    u(k, 1) = 0.05 * doublet(t, 2.0, 1.5);
  }
  FdSpectra clean;
  clean.omega = frequency_grid(0.1, 1.5, 0.02);
  clean.u = {fourier_integral(u, clean.omega, dt)};
  clean.constants = {c};
  clean.z = {Eigen::MatrixXcd::Zero(clean.omega.size(), 5)};
  const Eigen::MatrixXcd y = model_responses(*model, clean, truth).front();
  // Noise per output, about 3 % of each output's spectrum rms.
  Eigen::VectorXd sigma(5);
  for (int j = 0; j < 5; ++j) sigma[j] = 0.03 * y.col(j).norm() / std::sqrt(y.rows());
  const int seeds = 24;
  Eigen::VectorXd sum_sq = Eigen::VectorXd::Zero(13);
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937 rng(static_cast<unsigned>(seed + 1));
    std::normal_distribution<double> unit(0.0, std::sqrt(0.5));
    FdSpectra sp = clean;
    sp.z.front() = y;
    for (Eigen::Index f = 0; f < y.rows(); ++f)
      for (int j = 0; j < 5; ++j)
        sp.z.front()(f, j) += sigma[j] * std::complex(unit(rng), unit(rng));
    const FdoeResult r = fdoe(*model, sp, truth * 1.1);
    REQUIRE(r.ok());
    for (Eigen::Index k = 0; k < 13; ++k) {
      const auto& p = r.parameters[static_cast<std::size_t>(k)];
      const double z = (p.value - truth[k]) / p.crb;
      CHECK(std::abs(z) < 3.5);
      sum_sq[k] += z * z;
    }
  }
  // The rms of the normalised errors over 24 seeds × 13 parameters. SIDPAC's information
  // Re Σ ∂Yᴴ S⁻¹ ∂Y with S = E|v|² is half the Fisher information of complex Gaussian noise
  // (2 Re Σ ∂Yᴴ S⁻¹ ∂Y) independent at each frequency, so the bounds are √2 too wide
  // here and the rms is 1/√2 (±4 % for 312 samples).
  const double rms = std::sqrt(sum_sq.sum() / (13.0 * seeds));
  CHECK(rms == Approx(1.0 / std::sqrt(2.0)).epsilon(0.12));
}

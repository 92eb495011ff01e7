// The finite Fourier transform at arbitrary frequencies (fourier_transform.h) against a
// direct FFT at the DFT bins and against transforms integrated analytically.

#include "estimation/fourier_transform.h"

#include <catch2/catch.hpp>
#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

using namespace tailsim::estimation;
using Complex = std::complex<double>;

namespace {

// ∫₀ᵀ tⁿ e^{−jωt} dt by parts: Iₙ = [tⁿ e^{−jωt}/(−jω)]₀ᵀ + (n/(jω)) Iₙ₋₁.
Complex power_transform(int n, double w, double t) {
  const Complex jw(0.0, w);
  Complex i = (1.0 - std::exp(-jw * t)) / jw;  // n = 0
  for (int k = 1; k <= n; ++k)
    i = -std::pow(t, k) * std::exp(-jw * t) / jw + (static_cast<double>(k) / jw) * i;
  return i;
}

}  // namespace

TEST_CASE("the Fourier sum at the DFT bins is the FFT") {
  const Eigen::Index n = 64;
  const double dt = 0.05;
  Eigen::MatrixXd x(n, 2);
  for (Eigen::Index k = 0; k < n; ++k) {
    x(k, 0) = std::sin(0.3 * static_cast<double>(k)) + 0.1 * static_cast<double>(k % 7);
    x(k, 1) = std::exp(-0.05 * static_cast<double>(k));
  }
  Eigen::VectorXd w(5);
  for (int b = 0; b < 5; ++b)
    w[b] = 2.0 * std::numbers::pi * (3.0 * b) / (static_cast<double>(n) * dt);  // bins 0,3,..12
  const Eigen::MatrixXcd d = discrete_fourier_sum(x, w, dt);
  Eigen::FFT<double> fft;
  for (int c = 0; c < 2; ++c) {
    std::vector<double> col(x.col(c).data(), x.col(c).data() + n);
    std::vector<Complex> spec;
    fft.fwd(spec, col);
    for (int b = 0; b < 5; ++b)
      CHECK(std::abs(d(b, c) - spec[static_cast<std::size_t>(3 * b)]) < 1e-12);
  }
}

TEST_CASE(
    "the corrected Fourier integral is exact for a cubic, on both sides of the series switch") {
  const Eigen::Index n = 201;
  const double dt = 0.02, t_end = 4.0;
  Eigen::MatrixXd x(n, 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    x(k, 0) = 1.0 + 2.0 * t - 0.5 * t * t + 0.1 * t * t * t;
  }
  // θ = ωΔt: 0 (the plain integral), small, either side of 0.1, large, and π (Nyquist).
  const std::vector<double> theta = {0.0, 0.01, 0.0999, 0.1001, 0.7, 2.5, std::numbers::pi};
  Eigen::VectorXd w(static_cast<Eigen::Index>(theta.size()));
  for (std::size_t i = 0; i < theta.size(); ++i) w[static_cast<Eigen::Index>(i)] = theta[i] / dt;
  const Eigen::MatrixXcd f = fourier_integral(x, w, dt);
  for (Eigen::Index m = 0; m < w.size(); ++m) {
    Complex exact;
    if (w[m] == 0.0) {
      exact =
          t_end + t_end * t_end - 0.5 * std::pow(t_end, 3) / 3.0 + 0.1 * std::pow(t_end, 4) / 4.0;
    } else {
      exact = power_transform(0, w[m], t_end) + 2.0 * power_transform(1, w[m], t_end) -
              0.5 * power_transform(2, w[m], t_end) + 0.1 * power_transform(3, w[m], t_end);
    }
    INFO("theta " << w[m] * dt);
    CHECK(std::abs(f(m, 0) - exact) < 1e-9 * std::max(1.0, std::abs(exact)));
  }
}

TEST_CASE("the corrected Fourier integral of a damped sine converges at fourth order") {
  // x = e^{−t} sin(a t) on [0, 10 s]: X(ω) = [(e^{s₊T} − 1)/s₊ − (e^{s₋T} − 1)/s₋]/(2j),
  // s± = −1 − jω ± ja.
  const double a = 2.0 * std::numbers::pi * 0.8, t_end = 10.0;
  const Eigen::VectorXd w = frequency_grid(0.1, 1.5, 0.1);
  const auto worst_error = [&](double dt, bool corrected) {
    const auto n = static_cast<Eigen::Index>(std::lround(t_end / dt)) + 1;
    Eigen::MatrixXd x(n, 1);
    for (Eigen::Index k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) * dt;
      x(k, 0) = std::exp(-t) * std::sin(a * t);
    }
    const Eigen::MatrixXcd f = corrected ? fourier_integral(x, w, dt)
                                         : Eigen::MatrixXcd(dt * discrete_fourier_sum(x, w, dt));
    double worst = 0.0;
    for (Eigen::Index m = 0; m < w.size(); ++m) {
      const Complex sp(-1.0, -w[m] + a), sm(-1.0, -w[m] - a);
      const Complex exact =
          ((std::exp(sp * t_end) - 1.0) / sp - (std::exp(sm * t_end) - 1.0) / sm) /
          Complex(0.0, 2.0);
      worst = std::max(worst, std::abs(f(m, 0) - exact));
    }
    return worst;
  };
  const double coarse = worst_error(0.02, true), fine = worst_error(0.01, true);
  CHECK(coarse < 1e-6);
  CHECK(coarse / fine == Approx(16.0).epsilon(0.15));  // O(Δt⁴)
  CHECK(worst_error(0.02, false) > 100.0 * coarse);    // the plain sum: O(Δt)
}

TEST_CASE("end-point detrending zeroes both ends and removes a line") {
  Eigen::MatrixXd x(5, 2);
  x << 1, 3, 2, 5, 4, 7, 3, 9, 5, 11;  // column 1 is the line 3 + 2k
  const Eigen::MatrixXd d = end_point_detrend(x);
  CHECK(d(0, 0) == 0.0);
  CHECK(std::abs(d(4, 0)) < 1e-15);
  CHECK(d(1, 0) == Approx(0.0));  // 2 − (1 + 1)
  CHECK(d(2, 0) == Approx(1.0));  // 4 − (1 + 2)
  CHECK(d.col(1).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("the frequency grid is SIDPAC's 0.1:0.02:1.5 Hz, and bad input throws") {
  const Eigen::VectorXd w = frequency_grid(0.1, 1.5, 0.02);
  REQUIRE(w.size() == 71);
  CHECK(w[70] / (2.0 * std::numbers::pi) == Approx(1.5));
  CHECK_THROWS_AS(frequency_grid(1.0, 0.5, 0.02), std::invalid_argument);
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(20, 1);
  Eigen::VectorXd high(1);
  high << 4.0 * std::numbers::pi / 0.02;  // above Nyquist
  CHECK_THROWS_AS(fourier_integral(x, high, 0.02), std::invalid_argument);
  CHECK_THROWS_AS(fourier_integral(Eigen::MatrixXd::Ones(5, 1), w, 0.02), std::invalid_argument);
}

#include "estimation/smoothing.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/input_error.h"

using namespace tailsim;
using namespace tailsim::estimation;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.02;      // 50 Hz, the NASA Twin Otter rate
constexpr std::size_t kN = 1001;  // 20 s
constexpr double kSigma = 0.02;   // white measurement noise

struct Sine {
  double amplitude, hz, phase;
};
// Three lines up to 1.1 Hz plus a ramp: the band of a flight-test maneuver.
const std::vector<Sine> kLines = {{1.0, 0.25, 0.3}, {0.5, 0.6, 1.0}, {0.3, 1.1, 2.0}};
constexpr double kRamp = 0.02;  // per second

double truth(double t) {
  double v = kRamp * t;
  for (const auto& s : kLines) v += s.amplitude * std::sin(2 * kPi * s.hz * t + s.phase);
  return v;
}
double truth_slope(double t) {
  double v = kRamp;
  for (const auto& s : kLines) {
    v += s.amplitude * 2 * kPi * s.hz * std::cos(2 * kPi * s.hz * t + s.phase);
  }
  return v;
}

std::vector<double> signal(double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> x(kN);
  for (std::size_t k = 0; k < kN; ++k) x[k] = truth(kDt * static_cast<double>(k)) + noise(rng);
  return x;
}

// RMS of a - b over samples [begin, end).
template <class F>
double rms(const std::vector<double>& a, F b, std::size_t begin, std::size_t end) {
  double sum = 0.0;
  for (std::size_t k = begin; k < end; ++k) {
    const double d = a[k] - b(k);
    sum += d * d;
  }
  return std::sqrt(sum / static_cast<double>(end - begin));
}

}  // namespace

TEST_CASE("Fourier smoothing removes white noise from a sum of sines", "[smoothing]") {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const auto x = signal(kSigma, seed);
    const FourierSmoothing s = fourier_smooth(x, kDt);
    // The highest line (1.1 Hz) must be kept; its leakage tail, |b| ~ A / (pi dm), stays
    // above 2 noise floors (2 * 2 sigma^2 / M) for dm < A sqrt(M) / (2 pi sigma) ~ 75 bins,
    // 1.9 Hz, in the 17-bin mean rather less: the cut-off lies below 1.1 + 1.9 + margin.
    CHECK(s.cutoff_hz > 1.1);
    CHECK(s.cutoff_hz < 3.5);
    // The floor is a median of ~250 chi-square(1) bins: about 8 % relative standard
    // error in variance, 4 % in sigma; 15 % is beyond 3 standard errors.
    CHECK(s.noise_std == Approx(kSigma).epsilon(0.15));
    // Noise passed by a filter keeping 2 fc T of the M = 1000 coefficients is
    // sigma sqrt(2 fc T / M) <= 0.37 sigma for fc < 3.5 Hz; 0.5 sigma allows for the
    // end regions, where the trend comes from a local fit.
    const auto tv = [](std::size_t k) { return truth(kDt * static_cast<double>(k)); };
    CHECK(rms(s.signal.value, tv, 0, kN) < 0.5 * kSigma);
    // Derivative noise: each kept coefficient m contributes (pi m / T)^2 var(b_m) / 2,
    // var(b_m) = 2 sigma^2 / M, so var <= sigma^2 / M * (2 pi fc)^2 * m_c / 3 with
    // m_c = 2 fc T = 140 (fc = 3.5 Hz): 0.095 /s, an upper bound since the weights are
    // below 1. The first and last second are left out (the filtered series rings there).
    const double noise_bound =
        std::sqrt(kSigma * kSigma / 1000.0 * std::pow(2 * kPi * 3.5, 2) * 140.0 / 3.0);
    const auto ts = [](std::size_t k) { return truth_slope(kDt * static_cast<double>(k)); };
    CHECK(rms(s.signal.derivative, ts, 50, kN - 50) < noise_bound);
  }
}

TEST_CASE("Fourier smoothing of a noise-free signal is near exact", "[smoothing]") {
  const auto x = signal(0.0, 1);
  const FourierSmoothing s = fourier_smooth(x, kDt);
  const auto tv = [](std::size_t k) { return truth(kDt * static_cast<double>(k)); };
  const auto ts = [](std::size_t k) { return truth_slope(kDt * static_cast<double>(k)); };
  // The sine coefficients of the detrended record decay like 1/m^3 (the odd extension
  // has a continuous value and slope); cutting them at the roundoff floor leaves errors
  // of order 1e-6 of the unit amplitude, and 1e-5 /s on the derivative (x pi m / T).
  CHECK(rms(s.signal.value, tv, 0, kN) < 1e-5);
  CHECK(rms(s.signal.derivative, ts, 50, kN - 50) < 1e-4);
}

TEST_CASE("Savitzky-Golay derivative matches its closed-form response", "[smoothing]") {
  // Order 2 over 2h+1 samples: at interior samples the slope is sum k x_k / (dt sum k^2)
  // (the quadratic term is even and drops out), so a sine of w has the exact gain
  // H(w) = sum k sin(w k dt) / (w dt sum k^2) and the noise std sigma / (dt sqrt(sum k^2)).
  constexpr std::size_t h = 6;
  double sum_k2 = 0.0;
  for (std::size_t k = 1; k <= h; ++k) sum_k2 += 2.0 * static_cast<double>(k * k);
  const auto gain = [&](double w) {
    double s = 0.0;
    for (std::size_t k = 1; k <= h; ++k) {
      s += 2.0 * static_cast<double>(k) * std::sin(w * static_cast<double>(k) * kDt);
    }
    return s / (w * kDt * sum_k2);
  };
  const auto expected = [&](std::size_t k) {
    const double t = kDt * static_cast<double>(k);
    double v = kRamp;
    for (const auto& s : kLines) {
      const double w = 2 * kPi * s.hz;
      v += s.amplitude * w * gain(w) * std::cos(w * t + s.phase);
    }
    return v;
  };
  const auto x = signal(kSigma, 7);
  const SmoothedSignal sg = local_polynomial(x, kDt, h, 2);
  const double noise_std = kSigma / (kDt * std::sqrt(sum_k2));
  // RMS over ~990 samples of a unit-variance error: within 10 % of 1 with margin.
  CHECK(rms(sg.derivative, expected, h, kN - h) == Approx(noise_std).epsilon(0.1));

  const auto clean = signal(0.0, 7);
  const SmoothedSignal exact = local_polynomial(clean, kDt, h, 2);
  for (std::size_t k = h; k < kN - h; k += 37) {
    // Exact arithmetic up to roundoff of a 13-point least squares on O(1) values.
    CHECK(exact.derivative[k] == Approx(expected(k)).margin(1e-9));
  }
}

TEST_CASE("The Fourier and local-polynomial differentiators agree", "[smoothing]") {
  const auto x = signal(kSigma, 11);
  const FourierSmoothing f = fourier_smooth(x, kDt);
  // Quartic over 2*10+1 samples (0.4 s): the gain error on the 1.1 Hz line is of order
  // (w h dt)^4 / 100, about 0.3 %. Its noise std is sigma sqrt([(A'A)^-1]_11) / dt with
  // A the 21 x 5 Vandermonde matrix of k = -10..10: 0.0908 sigma / dt = 0.091 /s.
  const SmoothedSignal sg = local_polynomial(x, kDt, 10, 4);
  const auto fd = [&](std::size_t k) { return f.signal.derivative[k]; };
  // Triangle inequality: 0.095 (Fourier bound above) + 0.091 (local) + 0.01 (gain error
  // x 2 /s amplitude).
  CHECK(rms(sg.derivative, fd, 50, kN - 50) < 0.2);
  const auto fv = [&](std::size_t k) { return f.signal.value[k]; };
  CHECK(rms(sg.value, fv, 50, kN - 50) < kSigma);
}

TEST_CASE("Smoothing refuses short or invalid input", "[smoothing]") {
  const std::vector<double> short_record(15, 1.0);
  CHECK_THROWS_AS(fourier_smooth(short_record, kDt), InputError);
  std::vector<double> x = signal(kSigma, 1);
  CHECK_THROWS_AS(fourier_smooth(x, 0.0), InputError);
  CHECK_THROWS_AS(local_polynomial(x, kDt, 2, 3), InputError);
  CHECK_THROWS_AS(local_polynomial(short_record, kDt, 8, 2), InputError);
  x[123] = std::nan("");
  try {
    fourier_smooth(x, kDt, "alpha");
    FAIL("no error for a NaN sample");
  } catch (const InputError& e) {
    CHECK(e.where().channel == "alpha");
    CHECK(e.where().sample == 123u);
  }
}

#include "estimation/end_point_smoothing.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "core/input_error.h"

using namespace tailsim;
using namespace tailsim::estimation;

namespace {

// Impulse response of a low-pass whose gain is 1 to f and falls as a raised cosine to 0 at
// f + delta, by direct numerical integration of h(t) = 2 ∫ H(f') cos(2 pi f' t) df'
// (Simpson's rule, 4000 intervals): independent of the closed form under test.
double impulse_response(double t, double f, double delta) {
  using std::numbers::pi;
  const auto gain = [&](double x) {
    return x <= f ? 1.0 : 0.5 * (1.0 + std::cos(pi * (x - f) / delta));
  };
  const int n = 4000;
  const double top = f + delta, step = top / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double x = i * step;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * gain(x) * std::cos(2 * pi * x * t);
  }
  return 2.0 * sum * step / 3.0;
}

}  // namespace

TEST_CASE("End-point filter: the raised-cosine low-pass, folded and normalised", "[smoothing]") {
  // 401 samples at 50 Hz as totter_demo_data: M = round(200.5 - 0.1) = 200, the roll-off
  // pi / (M dt) = 0.785 Hz wide above the 2 Hz cut-off.
  const double dt = 0.02, f = 2.0;
  const std::vector<double> w = end_point_filter(401, dt, f);
  REQUIRE(w.size() == 201);
  const double delta = std::numbers::pi / (200 * dt);
  std::vector<double> expected(w.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    expected[k] = (k == 0 ? 1.0 : 2.0) * impulse_response(static_cast<double>(k) * dt, f, delta);
    sum += expected[k];
  }
  double total = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    INFO("k = " << k);
    CHECK(w[k] == Approx(expected[k] / sum).margin(1e-7));
    total += w[k];
  }
  CHECK(total == Approx(1.0).epsilon(1e-12));
  // h(0) = 2 f + delta before normalisation: the filter's area is its gain at DC.
  CHECK(w[0] * sum == Approx(2 * f + delta).epsilon(1e-6));
}

TEST_CASE("Smoothed first sample: constants, the first sample itself, noise", "[smoothing]") {
  const double dt = 0.02;
  std::vector<double> x(401, 3.25);
  CHECK(smoothed_first_sample(x, dt, 2.0) == Approx(3.25).epsilon(1e-12));
  // Sample 0 never enters: a spike there does not move the estimate.
  x[0] = 100.0;
  CHECK(smoothed_first_sample(x, dt, 2.0) == Approx(3.25).epsilon(1e-12));

  // A slow cosine starts at its crest (slope zero), where a one-sided filter's lead costs
  // nothing to first order; 0.2 Hz is a tenth of the pass band: within 1 % of the value.
  for (std::size_t k = 0; k < x.size(); ++k)
    x[k] = std::cos(2 * std::numbers::pi * 0.2 * dt * static_cast<double>(k));
  CHECK(smoothed_first_sample(x, dt, 2.0) == Approx(1.0).margin(0.003));

  // A ramp a + b t: the filtered samples 1..3 lie on the ramp shifted by b x (the weights'
  // first moment, the filter's lead; the weights are checked above), so the line through
  // them meets sample 0 at a + b x lead (0.043 s here: the value SIDPAC takes).
  const std::vector<double> w = end_point_filter(x.size(), dt, 2.0);
  double lead = 0.0;
  for (std::size_t k = 0; k < w.size(); ++k) lead += static_cast<double>(k) * dt * w[k];
  CHECK(lead == Approx(0.043).margin(0.001));
  for (std::size_t k = 0; k < x.size(); ++k) x[k] = 1.5 - 0.7 * dt * static_cast<double>(k);
  CHECK(smoothed_first_sample(x, dt, 2.0) == Approx(1.5 - 0.7 * lead).epsilon(1e-10));

  // White noise of unit variance: the raw first sample has standard deviation 1. The
  // estimate is sum_k c_k x_k with the least-squares line through samples 1, 2, 3 met at 0,
  // (4 y1 + y2 - 2 y3) / 3, of the filtered y_j = sum_k w_k x_(j+k): its standard deviation
  // is |c| = 0.48 (the one-sided filter alone 0.42). 2000 records: within 5 % (3 sigma).
  std::vector<double> c(x.size(), 0.0);
  for (const auto& [j, a] : {std::pair{1, 4.0 / 3}, std::pair{2, 1.0 / 3}, std::pair{3, -2.0 / 3}})
    for (std::size_t k = 0; k < w.size(); ++k) c[static_cast<std::size_t>(j) + k] += a * w[k];
  double gain = 0.0;
  for (const double v : c) gain += v * v;
  gain = std::sqrt(gain);
  CHECK(gain == Approx(0.48).margin(0.01));
  std::mt19937_64 rng(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  double ss = 0.0;
  const int records = 2000;
  for (int r = 0; r < records; ++r) {
    for (double& v : x) v = unit(rng);
    const double e = smoothed_first_sample(x, dt, 2.0);
    ss += e * e;
  }
  CHECK(std::sqrt(ss / records) == Approx(gain).epsilon(0.05));
}

TEST_CASE("End-point smoothing refuses short records and bad steps", "[smoothing]") {
  const std::vector<double> x(7, 1.0);
  CHECK_THROWS_AS(smoothed_first_sample(x, 0.02, 2.0, "theta"), InputError);
  const std::vector<double> y(20, 1.0);
  CHECK_THROWS_AS(smoothed_first_sample(y, 0.0, 2.0), InputError);
  CHECK_THROWS_AS(smoothed_first_sample(y, 0.02, 0.0), InputError);
  CHECK(smoothed_first_sample(std::vector<double>(8, 2.0), 0.02, 2.0) == Approx(2.0));
}

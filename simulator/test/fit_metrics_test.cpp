#include "simulator/fit_metrics.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

using tailsim::simulator::fit_metrics;
using tailsim::simulator::FitMetrics;

TEST_CASE("fit metrics of a tiny series, by hand", "[fit_metrics]") {
  // m = (1, 2, 3), s = (1, 2, 4): e = (0, 0, 1), mean e^2 = 1/3, mean s^2 = 21/3 = 7,
  // mean m^2 = 14/3; U = sqrt(1/3) / (sqrt(7) + sqrt(14/3)) = 0.120131...
  // Means 7/3 and 2: deviations (-4/3, -1/3, 5/3) and (-1, 0, 1), covariance sum 3,
  // sums of squares 42/9 and 2, so corr = 3 / sqrt(84/9) = 0.981981...
  const std::vector<double> t{0.0, 0.5, 1.0}, m{1.0, 2.0, 3.0}, s{1.0, 2.0, 4.0};
  const FitMetrics f = fit_metrics(t, m, s);
  CHECK(f.rms == Approx(std::sqrt(1.0 / 3.0)).epsilon(1e-15));
  CHECK(f.theil_u ==
        Approx(std::sqrt(1.0 / 3.0) / (std::sqrt(7.0) + std::sqrt(14.0 / 3.0))).epsilon(1e-15));
  CHECK(f.theil_u == Approx(0.1201311868831).epsilon(1e-12));
  CHECK(f.correlation == Approx(3.0 / std::sqrt(84.0 / 9.0)).epsilon(1e-15));
  CHECK(f.peak_error == 1.0);
  CHECK(f.peak_error_time == 1.0);
  CHECK(f.peak_time_shift == 0.0);  // both series peak (from their start) at t = 1
}

TEST_CASE("Theil U at its limits", "[fit_metrics]") {
  const std::vector<double> t{0.0, 1.0, 2.0, 3.0}, m{0.5, -1.0, 2.0, 0.25};
  std::vector<double> neg, twice, zero(4, 0.0);
  for (double v : m) neg.push_back(-v), twice.push_back(2.0 * v);
  CHECK(fit_metrics(t, m, m).theil_u == 0.0);
  CHECK(fit_metrics(t, m, m).correlation == Approx(1.0).epsilon(1e-15));
  CHECK(fit_metrics(t, m, neg).theil_u == Approx(1.0).epsilon(1e-15));  // s = -m: worst
  CHECK(fit_metrics(t, m, neg).correlation == Approx(-1.0).epsilon(1e-15));
  CHECK(fit_metrics(t, m, zero).theil_u == Approx(1.0).epsilon(1e-15));  // s = 0
  CHECK(std::isnan(fit_metrics(t, m, zero).correlation));                // s constant
  // s = 2m: rms(e) = rms(m), scale = 3 rms(m), so U = 1/3; correlation 1.
  CHECK(fit_metrics(t, m, twice).theil_u == Approx(1.0 / 3.0).epsilon(1e-15));
  CHECK(fit_metrics(t, m, twice).correlation == Approx(1.0).epsilon(1e-15));
  CHECK(std::isnan(fit_metrics(t, zero, zero).theil_u));  // 0/0
}

TEST_CASE("peak error and peak timing", "[fit_metrics]") {
  // Spikes 0.3 s apart: each peak's 0.2-s window holds only its own sample.
  const std::vector<double> t{0.0, 0.3, 0.6, 0.9}, m{0.0, 1.0, 0.0, 0.0}, s{0.0, 0.0, 1.0, 0.0};
  const FitMetrics f = fit_metrics(t, m, s);
  CHECK(f.peak_time_shift == Approx(0.3).epsilon(1e-15));  // the simulation peaks 0.3 s late
  CHECK(f.peak_error == 1.0);
  CHECK(f.peak_error_time == 0.3);  // first of the two equal errors
  CHECK(f.rms == Approx(std::sqrt(0.5)).epsilon(1e-15));
  CHECK_THROWS_AS(fit_metrics(t, m, std::vector<double>{0.0}), std::invalid_argument);
  CHECK_THROWS_AS(fit_metrics(std::vector<double>{}, std::vector<double>{}, std::vector<double>{}),
                  std::invalid_argument);
}

TEST_CASE("peak value and trim errors", "[fit_metrics]") {
  // 0.5-s samples over 2.5 s. Measured: trim 1, peak 4 at t = 1.5; simulated: trim 1.2,
  // peak 3.5 at t = 2. Trim window t < 1 s: samples 0 and 0.5, errors 0.2 and 0.2.
  const std::vector<double> t{0.0, 0.5, 1.0, 1.5, 2.0, 2.5};
  const std::vector<double> m{1.0, 1.0, 2.0, 4.0, 2.0, 1.0};
  const std::vector<double> s{1.2, 1.2, 1.5, 2.5, 3.5, 1.5};
  const FitMetrics f = fit_metrics(t, m, s);
  CHECK(f.trim_error == Approx(0.2).epsilon(1e-14));
  CHECK(f.peak_value_error == Approx(3.5 - 4.0).epsilon(1e-14));
  CHECK(f.peak_time_shift == Approx(0.5).epsilon(1e-14));
  // One sample: the trim window is that sample.
  CHECK(fit_metrics(std::vector<double>{0.0}, std::vector<double>{2.0}, std::vector<double>{2.5})
            .trim_error == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("a doublet's peak is matched with the simulated lobe of the same sign", "[fit_metrics]") {
  // Samples 0.2 s apart (the +-0.05 s average is each sample alone). Measured lobes +1 at
  // t = 1.0 and -1.1 at t = 2.0: its peak is the negative lobe. Simulated lobes +1.2 at
  // t = 1.0 and -1.0 at t = 2.2: the simulated peak is its negative lobe, not the larger
  // positive one, so the shift is 0.2 s (not -1 s) and the value error -1.0 - -1.1 = 0.1.
  std::vector<double> t, m, s;
  for (int i = 0; i <= 15; ++i) t.push_back(0.2 * i);
  m.assign(t.size(), 0.0);
  s.assign(t.size(), 0.0);
  m[5] = 1.0, m[10] = -1.1;
  s[5] = 1.2, s[11] = -1.0;
  const FitMetrics f = fit_metrics(t, m, s);
  CHECK(f.peak_time_shift == Approx(0.2).epsilon(1e-12));
  CHECK(f.peak_value_error == Approx(0.1).epsilon(1e-12));
}

TEST_CASE("peak times are sub-sample and robust to noise on the top", "[fit_metrics]") {
  // Gaussian pulses (sigma 0.3 s) peaking at 1.000 and 1.130 s, sampled at 50 Hz (so the
  // true shift, 0.13 s, is not a whole number of samples), with +-0.005 alternating "noise"
  // on the measured one: the parabola vertex times the peaks to a few milliseconds where
  // the largest sample could be a sample or more off.
  std::vector<double> t, m, s;
  for (int i = 0; i <= 150; ++i) {
    const double ti = 0.02 * i;
    t.push_back(ti);
    m.push_back(std::exp(-0.5 * std::pow((ti - 1.0) / 0.3, 2)) + (i % 2 ? 0.005 : -0.005));
    s.push_back(std::exp(-0.5 * std::pow((ti - 1.13) / 0.3, 2)));
  }
  CHECK(std::abs(fit_metrics(t, m, s).peak_time_shift - 0.13) < 0.005);
}

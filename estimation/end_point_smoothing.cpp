#include "estimation/end_point_smoothing.h"

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "core/input_error.h"

namespace tailsim::estimation {
namespace {

constexpr std::size_t kFitted = 3;  // filtered samples the line is fitted to

// Impulse response of the low-pass with a raised-cosine roll-off from f to f + delta, at t.
// sin a + sin b = 2 sin((a + b) / 2) cos((b - a) / 2) keeps it finite where 2 delta t = 1.
double raised_cosine_lowpass(double t, double f, double delta) {
  using std::numbers::pi;
  if (t == 0.0) return 2.0 * f + delta;
  const double s = 2.0 * delta * t;
  const double taper =
      std::abs(1.0 - s * s) < 1e-9 ? pi / 4.0 : std::cos(pi * s / 2.0) / (1.0 - s * s);
  return 2.0 * std::sin(pi * (2.0 * f + delta) * t) * taper / (2.0 * pi * t);
}

}  // namespace

std::vector<double> end_point_filter(std::size_t samples, double dt, double cutoff_hz,
                                     std::string_view channel) {
  if (!(dt > 0.0) || !(cutoff_hz > 0.0) || samples < kEndPointMinSamples) {
    throw InputError({.channel = std::string(channel)},
                     fmt::format("end-point smoothing needs dt > 0, a cut-off > 0 and at least "
                                 "{} samples (dt {} s, cut-off {} Hz, {} samples)",
                                 kEndPointMinSamples, dt, cutoff_hz, samples),
                     "use a longer record with a uniform time step");
  }
  const auto half = static_cast<std::size_t>(std::round(static_cast<double>(samples) / 2.0 - 0.1));
  const double delta = std::numbers::pi / (static_cast<double>(half) * dt);
  std::vector<double> w(half + 1);
  double sum = 0.0;
  for (std::size_t k = 0; k <= half; ++k) {
    w[k] =
        (k == 0 ? 1.0 : 2.0) * raised_cosine_lowpass(static_cast<double>(k) * dt, cutoff_hz, delta);
    sum += w[k];
  }
  for (double& v : w) v /= sum;
  return w;
}

double smoothed_first_sample(std::span<const double> x, double dt, double cutoff_hz,
                             std::string_view channel) {
  const std::vector<double> w = end_point_filter(x.size(), dt, cutoff_hz, channel);
  // Filtered samples 1..kFitted, then the least-squares line through them (abscissa the
  // sample index) evaluated at sample 0.
  double mean_i = 0.0, mean_y = 0.0;
  double y[kFitted];
  for (std::size_t j = 0; j < kFitted; ++j) {
    y[j] = 0.0;
    for (std::size_t k = 0; k < w.size(); ++k) y[j] += w[k] * x[j + 1 + k];
    mean_i += static_cast<double>(j + 1) / kFitted;
    mean_y += y[j] / kFitted;
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t j = 0; j < kFitted; ++j) {
    const double di = static_cast<double>(j + 1) - mean_i;
    sxy += di * (y[j] - mean_y);
    sxx += di * di;
  }
  return mean_y - sxy / sxx * mean_i;
}

}  // namespace tailsim::estimation

#include "estimation/smoothing.h"

#include <Eigen/Dense>
#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include <fmt/format.h>

#include "core/input_error.h"

namespace tailsim::estimation {
namespace {

void check_input(std::span<const double> x, double dt, std::size_t min_samples,
                 std::string_view channel) {
  const InputLocation where{.channel = std::string(channel)};
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw InputError(where, fmt::format("sample interval {} s is not positive", dt),
                     "pass a uniformly sampled signal with a positive time step");
  }
  if (x.size() < min_samples) {
    throw InputError(
        where, fmt::format("{} samples are too few to smooth (need {})", x.size(), min_samples),
        "use a longer record");
  }
  const auto bad = std::find_if(x.begin(), x.end(), [](double v) { return !std::isfinite(v); });
  if (bad != x.end()) {
    InputLocation at = where;
    at.sample = static_cast<std::size_t>(bad - x.begin());
    throw InputError(at, "sample is not a finite number",
                     "remove or repair the sample before smoothing");
  }
}

struct LocalFit {
  double value;
  double slope;  ///< per second
};

// Least-squares polynomial of degree `order` through x[begin, begin + count), evaluated
// at sample `at`. The abscissa is scaled to about [-1, 1] to keep the Vandermonde matrix
// well conditioned.
LocalFit fit_at(std::span<const double> x, std::size_t begin, std::size_t count, std::size_t at,
                int order, double dt) {
  const double scale = 0.5 * static_cast<double>(count - 1);
  Eigen::MatrixXd a(count, order + 1);
  Eigen::VectorXd y(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double tau = (static_cast<double>(begin + k) - static_cast<double>(at)) / scale;
    double power = 1.0;
    for (int j = 0; j <= order; ++j, power *= tau) a(k, j) = power;
    y(k) = x[begin + k];
  }
  const Eigen::VectorXd c = a.householderQr().solve(y);
  return {c(0), c(1) / (scale * dt)};
}

// Median of chi-square with one degree of freedom: the median of b^2 / E[b^2] for a
// Gaussian coefficient.
constexpr double kChiSquare1Median = 0.454936;
// The signal band ends where the 17-bin mean of b^2 first falls below 2 floors, i.e.
// where the Wiener weight 1 - floor / mean falls below 1/2 (SIDPAC's cut-off, where the
// signal and noise models are equal). Scanning upward, lines far above the band
// (vibration, or a rare cluster of large noise bins) cannot raise the cut-off. On pure
// noise the 17-bin mean is floor * chi-square(17) / 17 and stays above 2 floors with
// probability 0.01 per bin, so the band ends within a bin or two of the signal's end.
constexpr std::size_t kHalfBins = 8;
constexpr double kCutoffFactor = 2.0;

struct WienerPass {
  FourierSmoothing result;
  std::size_t cutoff_index = 0;
};

WienerPass wiener_pass(Eigen::FFT<double>& fft, std::span<const double> x, double dt, double first,
                       double last) {
  const std::size_t m = x.size() - 1;
  const double md = static_cast<double>(m);
  // Odd extension of the detrended signal over 2M samples; its end samples are zero.
  std::vector<std::complex<double>> y(2 * m, 0.0), spectrum;
  for (std::size_t k = 1; k < m; ++k) {
    const double g = x[k] - (first + (last - first) * static_cast<double>(k) / md);
    y[k] = g;
    y[2 * m - k] = -g;
  }
  fft.fwd(spectrum, y);
  // Sine coefficient b_m = i Y_m / M.
  std::vector<double> power(m, 0.0);
  for (std::size_t j = 1; j < m; ++j) power[j] = std::norm(spectrum[j]) / (md * md);

  std::vector<double> upper(power.begin() + static_cast<std::ptrdiff_t>(m / 2 + 1), power.end());
  double floor = 0.0;
  if (!upper.empty()) {
    auto mid = upper.begin() + static_cast<std::ptrdiff_t>(upper.size() / 2);
    std::nth_element(upper.begin(), mid, upper.end());
    floor = *mid / kChiSquare1Median;
  }
  std::vector<double> mean(m, 0.0);
  for (std::size_t j = 1; j < m; ++j) {
    const std::size_t lo = j > kHalfBins ? j - kHalfBins : 1;
    const std::size_t hi = std::min(m - 1, j + kHalfBins);
    double sum = 0.0;
    for (std::size_t k = lo; k <= hi; ++k) sum += power[k];
    mean[j] = sum / static_cast<double>(hi - lo + 1);
  }
  std::size_t cutoff = 1;
  while (cutoff < m && mean[cutoff] >= kCutoffFactor * floor) ++cutoff;
  --cutoff;
  std::vector<double> weight(m + 1, 0.0);
  for (std::size_t j = 1; j <= cutoff; ++j) {
    weight[j] = mean[j] > 0.0 ? std::max(0.0, 1.0 - floor / mean[j]) : 0.0;
  }

  const double omega_step = std::numbers::pi / (md * dt);
  std::vector<std::complex<double>> smooth_spectrum(2 * m), slope_spectrum(2 * m);
  for (std::size_t j = 0; j < 2 * m; ++j) {
    const double k = j <= m ? static_cast<double>(j) : static_cast<double>(j) - 2.0 * md;
    const double w = weight[j <= m ? j : 2 * m - j];
    smooth_spectrum[j] = spectrum[j] * w;
    slope_spectrum[j] = j == m ? 0.0 : spectrum[j] * w * std::complex<double>(0.0, k * omega_step);
  }
  std::vector<std::complex<double>> smooth, slope;
  fft.inv(smooth, smooth_spectrum);
  fft.inv(slope, slope_spectrum);

  WienerPass pass;
  pass.cutoff_index = cutoff;
  pass.result.cutoff_hz = static_cast<double>(cutoff) / (2.0 * md * dt);
  pass.result.noise_std = std::sqrt(floor * md / 2.0);
  const double trend_slope = (last - first) / (md * dt);
  pass.result.signal.value.resize(m + 1);
  pass.result.signal.derivative.resize(m + 1);
  for (std::size_t k = 0; k <= m; ++k) {
    pass.result.signal.value[k] =
        first + (last - first) * static_cast<double>(k) / md + smooth[k].real();
    pass.result.signal.derivative[k] = trend_slope + slope[k].real();
  }
  return pass;
}

}  // namespace

FourierSmoothing fourier_smooth(std::span<const double> x, double dt, std::string_view channel) {
  check_input(x, dt, 16, channel);
  Eigen::FFT<double> fft;
  const std::size_t n = x.size();
  const std::size_t first_cutoff = wiener_pass(fft, x, dt, x.front(), x.back()).cutoff_index;
  // Half a period of the cut-off frequency is M / m_c samples; a quadratic over it
  // follows the kept signal closely while averaging the noise on the end values.
  const std::size_t window =
      std::clamp<std::size_t>(first_cutoff == 0 ? n : (n - 1) / first_cutoff, 5, n / 2);
  const double first = fit_at(x, 0, window, 0, 2, dt).value;
  const double last = fit_at(x, n - window, window, n - 1, 2, dt).value;
  return wiener_pass(fft, x, dt, first, last).result;
}

SmoothedSignal local_polynomial(std::span<const double> x, double dt, std::size_t half_width,
                                int order, std::string_view channel) {
  if (order < 1 || order > 4 || half_width < static_cast<std::size_t>(order)) {
    throw InputError({.channel = std::string(channel)},
                     fmt::format("local polynomial of order {} over half width {} is not "
                                 "supported",
                                 order, half_width),
                     "use order 1..4 and a half width of at least the order");
  }
  const std::size_t count = 2 * half_width + 1;
  check_input(x, dt, count, channel);
  SmoothedSignal out;
  out.value.resize(x.size());
  out.derivative.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t begin = std::min(i > half_width ? i - half_width : 0, x.size() - count);
    const LocalFit fit = fit_at(x, begin, count, i, order, dt);
    out.value[i] = fit.value;
    out.derivative[i] = fit.slope;
  }
  return out;
}

}  // namespace tailsim::estimation

#include "simulator/fit_metrics.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace tailsim::simulator {
namespace {

// Index of the first largest |x[i] - x[0]|.
std::size_t peak_index(std::span<const double> x) {
  std::size_t best = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = std::abs(x[i] - x[0]);
    if (d > largest) largest = d, best = i;
  }
  return best;
}

}  // namespace

FitMetrics fit_metrics(std::span<const double> time, std::span<const double> measured,
                       std::span<const double> simulated) {
  const std::size_t n = time.size();
  if (n == 0 || measured.size() != n || simulated.size() != n)
    throw std::invalid_argument("fit_metrics: time, measured and simulated need one equal length >= 1");
  const double count = static_cast<double>(n);
  double see = 0.0, sss = 0.0, smm = 0.0, ms = 0.0, mm = 0.0;
  FitMetrics f;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = simulated[i] - measured[i];
    see += e * e;
    sss += simulated[i] * simulated[i];
    smm += measured[i] * measured[i];
    ms += simulated[i];
    mm += measured[i];
    if (std::abs(e) > f.peak_error) f.peak_error = std::abs(e), f.peak_error_time = time[i];
  }
  if (f.peak_error == 0.0) f.peak_error_time = time[0];
  f.rms = std::sqrt(see / count);
  const double scale = std::sqrt(sss / count) + std::sqrt(smm / count);
  f.theil_u = scale > 0.0 ? f.rms / scale : std::numeric_limits<double>::quiet_NaN();
  ms /= count;
  mm /= count;
  double cov = 0.0, vs = 0.0, vm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double ds = simulated[i] - ms, dm = measured[i] - mm;
    cov += ds * dm;
    vs += ds * ds;
    vm += dm * dm;
  }
  f.correlation = vs > 0.0 && vm > 0.0 ? cov / std::sqrt(vs * vm)
                                       : std::numeric_limits<double>::quiet_NaN();
  const std::size_t ps = peak_index(simulated), pm = peak_index(measured);
  f.peak_time_shift = time[ps] - time[pm];
  f.peak_value_error = simulated[ps] - measured[pm];
  double trim_sum = 0.0;
  std::size_t trim_count = 0;
  for (std::size_t i = 0; i < n && (i == 0 || time[i] < time[0] + 1.0); ++i, ++trim_count)
    trim_sum += simulated[i] - measured[i];
  f.trim_error = trim_sum / static_cast<double>(trim_count);
  return f;
}

}  // namespace tailsim::simulator

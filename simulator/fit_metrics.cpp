#include "simulator/fit_metrics.h"

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace tailsim::simulator {
namespace {

// x averaged over the samples within +-0.05 s of each one.
std::vector<double> averaged(std::span<const double> time, std::span<const double> x) {
  std::vector<double> out(x.size());
  std::size_t lo = 0, hi = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    while (hi < x.size() && time[hi] <= time[i] + 0.05 + 1e-12) sum += x[hi++];
    while (time[lo] < time[i] - 0.05 - 1e-12) sum -= x[lo++];
    out[i] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

// The time of the peak at sample k: the vertex of the least-squares parabola through the
// samples within 0.2 s of it (sub-sample, and not moved by noise on a rounded top); time[k]
// when the parabola has no vertex in that window.
double vertex_time(std::span<const double> time, std::span<const double> x, std::size_t k) {
  double s[5] = {}, r[3] = {};  // sums of dt^0..4 and x dt^0..2
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dt = time[i] - time[k];
    if (std::abs(dt) > 0.2 + 1e-12) continue;
    double p = 1.0;
    for (int j = 0; j < 5; ++j, p *= dt) {
      s[j] += p;
      if (j < 3) r[j] += p * x[i];
    }
  }
  // Normal equations of x = c0 + c1 dt + c2 dt^2, by Cramer's rule.
  const auto det3 = [](double a, double b, double c, double d, double e, double f, double g,
                       double h, double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  };
  const double d = det3(s[0], s[1], s[2], s[1], s[2], s[3], s[2], s[3], s[4]);
  if (!(std::abs(d) > 0.0)) return time[k];
  const double c1 = det3(s[0], r[0], s[2], s[1], r[1], s[3], s[2], r[2], s[4]) / d;
  const double c2 = det3(s[0], s[1], r[0], s[1], s[2], r[1], s[2], s[3], r[2]) / d;
  if (c2 == 0.0) return time[k];
  const double v = -c1 / (2.0 * c2);
  return std::abs(v) <= 0.2 ? time[k] + v : time[k];
}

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

// Index of the first largest sign * (x[i] - x[0]) with |time[i] - t0| <= 1 s.
std::size_t peak_index_near(std::span<const double> time, std::span<const double> x, double sign,
                            double t0) {
  std::size_t best = 0;
  double largest = -INFINITY;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::abs(time[i] - t0) > 1.0 + 1e-12) continue;
    const double d = sign * (x[i] - x[0]);
    if (d > largest) largest = d, best = i;
  }
  return best;
}

}  // namespace

FitMetrics fit_metrics(std::span<const double> time, std::span<const double> measured,
                       std::span<const double> simulated) {
  const std::size_t n = time.size();
  if (n == 0 || measured.size() != n || simulated.size() != n)
    throw std::invalid_argument(
        "fit_metrics: time, measured and simulated need one equal length >= 1");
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
  f.correlation =
      vs > 0.0 && vm > 0.0 ? cov / std::sqrt(vs * vm) : std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> ma = averaged(time, measured), sa = averaged(time, simulated);
  const std::size_t pm = peak_index(ma);
  const double sign = ma[pm] >= ma[0] ? 1.0 : -1.0;
  const std::size_t ps = peak_index_near(time, sa, sign, time[pm]);
  f.peak_time_shift = vertex_time(time, simulated, ps) - vertex_time(time, measured, pm);
  f.peak_value_error = simulated[ps] - measured[pm];
  double trim_sum = 0.0;
  std::size_t trim_count = 0;
  for (std::size_t i = 0; i < n && (i == 0 || time[i] < time[0] + 1.0); ++i, ++trim_count)
    trim_sum += simulated[i] - measured[i];
  f.trim_error = trim_sum / static_cast<double>(trim_count);
  return f;
}

}  // namespace tailsim::simulator

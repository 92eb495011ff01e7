#include "estimation/fourier_transform.h"

#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace tailsim::estimation {
namespace {

using Complex = std::complex<double>;

// The cubic end-point weights α₀..α₃ and the multiplicative factor W(θ) of the finite
// Fourier integral with the kernel e^{−jωt} (Press et al., Numerical Recipes, §13.9, with
// the kernel's sign reversed): the integral of the piecewise cubic through the samples.
struct EndCorrection {
  double w = 1.0;
  std::array<Complex, 4> alpha;
};

EndCorrection end_correction(double th) {
  EndCorrection e;
  const double t2 = th * th, t4 = t2 * t2, t6 = t4 * t2;
  if (th < 0.1) {  // series: the closed form cancels badly as θ → 0
    e.w = 1.0 - (11.0 / 720.0) * t4 + (23.0 / 15120.0) * t6;
    e.alpha[0] = {
        -2.0 / 3.0 + t2 / 45.0 + (103.0 / 15120.0) * t4 - (169.0 / 226800.0) * t6,
        -th * (2.0 / 45.0 + (2.0 / 105.0) * t2 - (8.0 / 2835.0) * t4 + (86.0 / 467775.0) * t6)};
    e.alpha[1] = {
        7.0 / 24.0 - (7.0 / 180.0) * t2 + (5.0 / 3456.0) * t4 - (7.0 / 259200.0) * t6,
        -th * (7.0 / 72.0 - t2 / 168.0 + (11.0 / 72576.0) * t4 - (13.0 / 5987520.0) * t6)};
    e.alpha[2] = {
        -1.0 / 6.0 + t2 / 45.0 - (5.0 / 6048.0) * t4 + t6 / 64800.0,
        -th * (-7.0 / 90.0 + t2 / 210.0 - (11.0 / 90720.0) * t4 + (13.0 / 7484400.0) * t6)};
    e.alpha[3] = {
        1.0 / 24.0 - t2 / 180.0 + (5.0 / 24192.0) * t4 - t6 / 259200.0,
        -th * (7.0 / 360.0 - t2 / 840.0 + (11.0 / 362880.0) * t4 - (13.0 / 29937600.0) * t6)};
    return e;
  }
  const double c = std::cos(th), s = std::sin(th), c2 = std::cos(2.0 * th), s2 = std::sin(2.0 * th),
               t3 = t2 * th, k = 6.0 + t2;
  e.w = (k / (3.0 * t4)) * (3.0 - 4.0 * c + c2);
  e.alpha[0] = {((-42.0 + 5.0 * t2) + k * (8.0 * c - c2)) / (6.0 * t4),
                -((-12.0 * th + 6.0 * t3) + k * s2) / (6.0 * t4)};
  e.alpha[1] = {(14.0 * (3.0 - t2) - 7.0 * k * c) / (6.0 * t4),
                -(30.0 * th - 5.0 * k * s) / (6.0 * t4)};
  e.alpha[2] = {(-4.0 * (3.0 - t2) + 2.0 * k * c) / (3.0 * t4),
                -(-12.0 * th + 2.0 * k * s) / (3.0 * t4)};
  e.alpha[3] = {(2.0 * (3.0 - t2) - k * c) / (6.0 * t4), -(6.0 * th - k * s) / (6.0 * t4)};
  return e;
}

}  // namespace

Eigen::MatrixXd end_point_detrend(const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd out = x;
  if (n < 2) return Eigen::MatrixXd::Zero(n, x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double first = x(0, c), last = x(n - 1, c);
    for (Eigen::Index k = 0; k < n; ++k)
      out(k, c) -= first + (last - first) * static_cast<double>(k) / static_cast<double>(n - 1);
  }
  return out;
}

Eigen::MatrixXcd discrete_fourier_sum(const Eigen::MatrixXd& x, const Eigen::VectorXd& omega,
                                      double dt) {
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(omega.size(), x.cols());
  for (Eigen::Index m = 0; m < omega.size(); ++m) {
    Eigen::VectorXcd kernel(x.rows());
    for (Eigen::Index k = 0; k < x.rows(); ++k)
      kernel[k] = std::polar(1.0, -omega[m] * dt * static_cast<double>(k));
    out.row(m) = (kernel.transpose() * x.cast<Complex>()).eval();
  }
  return out;
}

Eigen::MatrixXcd fourier_integral(const Eigen::MatrixXd& x, const Eigen::VectorXd& omega,
                                  double dt) {
  const Eigen::Index n = x.rows();
  if (n < 8) throw std::invalid_argument("Fourier integral: fewer than 8 samples");
  const double duration = static_cast<double>(n - 1) * dt;
  Eigen::MatrixXcd out = discrete_fourier_sum(x, omega, dt);
  for (Eigen::Index m = 0; m < omega.size(); ++m) {
    const double th = omega[m] * dt;
    if (!(th >= 0.0 && th <= std::numbers::pi))
      throw std::invalid_argument("Fourier integral: a frequency is negative or above Nyquist");
    const EndCorrection e = end_correction(th);
    const Complex far = std::polar(1.0, -omega[m] * duration);
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
      Complex ends = 0.0;
      for (int j = 0; j < 4; ++j)
        ends += e.alpha[static_cast<std::size_t>(j)] * x(j, c) +
                far * std::conj(e.alpha[static_cast<std::size_t>(j)]) * x(n - 1 - j, c);
      out(m, c) = dt * (e.w * out(m, c) + ends);
    }
  }
  return out;
}

Eigen::VectorXd frequency_grid(double lo_hz, double hi_hz, double df_hz) {
  if (!(df_hz > 0.0) || !(hi_hz >= lo_hz) || !(lo_hz >= 0.0))
    throw std::invalid_argument("frequency grid: need 0 <= lo <= hi and df > 0");
  const auto count = static_cast<Eigen::Index>(std::floor((hi_hz - lo_hz) / df_hz + 1e-3)) + 1;
  Eigen::VectorXd w(count);
  for (Eigen::Index k = 0; k < count; ++k)
    w[k] = 2.0 * std::numbers::pi * (lo_hz + df_hz * static_cast<double>(k));
  return w;
}

}  // namespace tailsim::estimation

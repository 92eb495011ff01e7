#include "estimation/coloured_residuals.h"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <complex>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tailsim::estimation {
namespace {

using Spectrum = std::vector<std::complex<double>>;

std::vector<Eigen::Index> checked_segments(const std::vector<Eigen::Index>& segments,
                                           Eigen::Index total) {
  if (segments.empty()) return {total};
  for (Eigen::Index n : segments) {
    if (n <= 0) throw std::invalid_argument("coloured residuals: empty segment");
  }
  const Eigen::Index sum = std::accumulate(segments.begin(), segments.end(), Eigen::Index{0});
  if (sum != total) {
    throw std::invalid_argument("coloured residuals: segment lengths sum to " +
                                std::to_string(sum) + ", not the " + std::to_string(total) +
                                " samples");
  }
  return segments;
}

// Smallest power of two (at least 2) that holds a linear correlation of two length-n
// sequences without wrap-around.
Eigen::Index padded_length(Eigen::Index n) {
  Eigen::Index length = 2;
  while (length < 2 * n - 1) length *= 2;
  return length;
}

// Real input: bins 0 .. L/2 (the rest are their conjugates).
Eigen::FFT<double> half_spectrum_fft() {
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  return fft;
}

Spectrum spectrum(Eigen::FFT<double>& fft, const double* data, Eigen::Index n,
                  Eigen::Index length) {
  std::vector<double> padded(static_cast<std::size_t>(length), 0.0);
  std::copy(data, data + n, padded.begin());
  Spectrum out;
  fft.fwd(out, padded);
  return out;
}

}  // namespace

Eigen::VectorXd residual_autocorrelation(const Eigen::VectorXd& residuals,
                                         const std::vector<Eigen::Index>& segments) {
  const auto parts = checked_segments(segments, residuals.size());
  const Eigen::Index longest = *std::max_element(parts.begin(), parts.end());
  Eigen::VectorXd r = Eigen::VectorXd::Zero(longest);
  auto fft = half_spectrum_fft();
  Eigen::Index start = 0;
  for (Eigen::Index n : parts) {
    const Eigen::Index length = padded_length(n);
    Spectrum power = spectrum(fft, residuals.data() + start, n, length);
    for (auto& bin : power) bin = std::norm(bin);
    std::vector<double> lags;
    fft.inv(lags, power);
    for (Eigen::Index k = 0; k < n; ++k) r[k] += lags[static_cast<std::size_t>(k)];
    start += n;
  }
  return r / static_cast<double>(residuals.size());
}

Eigen::MatrixXd coloured_information(const Eigen::MatrixXd& sensitivities,
                                     const Eigen::VectorXd& autocorrelation,
                                     const std::vector<Eigen::Index>& segments) {
  const auto parts = checked_segments(segments, sensitivities.rows());
  const Eigen::Index p = sensitivities.cols();
  if (autocorrelation.size() < *std::max_element(parts.begin(), parts.end())) {
    throw std::invalid_argument("coloured residuals: autocorrelation shorter than a segment");
  }
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(p, p);
  auto fft = half_spectrum_fft();
  Eigen::Index start = 0;
  for (Eigen::Index n : parts) {
    const Eigen::Index length = padded_length(n);
    const Eigen::Index bins = length / 2 + 1;
    // R_vv(i−j) as a circular sequence: lag k at k and at length−k. Its spectrum is real.
    std::vector<double> circular(static_cast<std::size_t>(length), 0.0);
    for (Eigen::Index k = 0; k < n; ++k) {
      circular[static_cast<std::size_t>(k)] = autocorrelation[k];
      if (k > 0) circular[static_cast<std::size_t>(length - k)] = autocorrelation[k];
    }
    const Spectrum weight = spectrum(fft, circular.data(), length, length);
    // Parseval: Σ_i Σ_j a(i) R(i−j) b(j) = (1/L) Σ_f conj(A(f)) R̂(f) B(f) over all L bins;
    // bins 1 .. L/2−1 stand for their mirror images too.
    Eigen::VectorXd w(bins);
    for (Eigen::Index f = 0; f < bins; ++f) {
      const double mirror = (f == 0 || f == bins - 1) ? 1.0 : 2.0;
      w[f] = mirror * weight[static_cast<std::size_t>(f)].real() / static_cast<double>(length);
    }
    Eigen::MatrixXcd columns(bins, p);
    for (Eigen::Index c = 0; c < p; ++c) {
      const Eigen::VectorXd column = sensitivities.col(c).segment(start, n);
      const Spectrum s = spectrum(fft, column.data(), n, length);
      columns.col(c) = Eigen::Map<const Eigen::VectorXcd>(s.data(), bins);
    }
    info += (columns.adjoint() * (w.asDiagonal() * columns)).real();
    start += n;
  }
  return info.selfadjointView<Eigen::Upper>();  // exactly symmetric
}

std::vector<Eigen::MatrixXd> residual_cross_correlation(
    const std::vector<Eigen::MatrixXd>& segment_residuals, LagNormalisation normalisation) {
  if (segment_residuals.empty()) throw std::invalid_argument("coloured residuals: no segments");
  const Eigen::Index ny = segment_residuals.front().cols();
  Eigen::Index longest = 0, total = 0;
  for (const auto& v : segment_residuals) {
    if (v.cols() != ny || v.rows() == 0)
      throw std::invalid_argument("coloured residuals: inconsistent segment residuals");
    longest = std::max(longest, v.rows());
    total += v.rows();
  }
  std::vector<Eigen::MatrixXd> r(static_cast<std::size_t>(longest), Eigen::MatrixXd::Zero(ny, ny));
  Eigen::FFT<double> fft;
  for (const auto& v : segment_residuals) {
    const Eigen::Index n = v.rows(), length = padded_length(n);
    std::vector<Spectrum> x;
    for (Eigen::Index a = 0; a < ny; ++a) {
      const Eigen::VectorXd col = v.col(a);
      x.push_back(spectrum(fft, col.data(), n, length));
    }
    for (Eigen::Index a = 0; a < ny; ++a) {
      for (Eigen::Index b = 0; b < ny; ++b) {
        // Σ_i v_a(i) v_b(i+k) = IFFT(conj(X_a) X_b)[k] (no wrap-around: L ≥ 2n − 1).
        Spectrum prod(static_cast<std::size_t>(length));
        for (std::size_t f = 0; f < prod.size(); ++f)
          prod[f] =
              std::conj(x[static_cast<std::size_t>(a)][f]) * x[static_cast<std::size_t>(b)][f];
        std::vector<double> lagged;
        fft.inv(lagged, prod);
        for (Eigen::Index k = 0; k < n; ++k)
          r[static_cast<std::size_t>(k)](a, b) += lagged[static_cast<std::size_t>(k)];
      }
    }
  }
  for (Eigen::Index k = 0; k < longest; ++k) {
    double count = static_cast<double>(total);
    if (normalisation == LagNormalisation::unbiased) {
      count = 0.0;
      for (const auto& v : segment_residuals)
        count += static_cast<double>(std::max<Eigen::Index>(v.rows() - k, 0));
    }
    r[static_cast<std::size_t>(k)] /= count;
  }
  return r;
}

Eigen::MatrixXd coloured_information(const std::vector<Eigen::MatrixXd>& sensitivities,
                                     const std::vector<Eigen::MatrixXd>& cross_correlation,
                                     LagSymmetry symmetry) {
  if (sensitivities.empty()) throw std::invalid_argument("coloured residuals: no outputs");
  const Eigen::Index n = sensitivities.front().rows(), p = sensitivities.front().cols();
  const auto ny = static_cast<Eigen::Index>(sensitivities.size());
  for (const auto& s : sensitivities)
    if (s.rows() != n || s.cols() != p)
      throw std::invalid_argument("coloured residuals: inconsistent sensitivities");
  if (static_cast<Eigen::Index>(cross_correlation.size()) < n)
    throw std::invalid_argument("coloured residuals: cross-correlation shorter than the segment");
  const Eigen::Index length = padded_length(n);
  Eigen::FFT<double> fft;
  std::vector<Eigen::MatrixXcd> columns;  // per output: L × p spectra
  for (Eigen::Index a = 0; a < ny; ++a) {
    Eigen::MatrixXcd c(length, p);
    for (Eigen::Index j = 0; j < p; ++j) {
      const Eigen::VectorXd col = sensitivities[static_cast<std::size_t>(a)].col(j);
      const Spectrum s = spectrum(fft, col.data(), n, length);
      c.col(j) = Eigen::Map<const Eigen::VectorXcd>(s.data(), length);
    }
    columns.push_back(std::move(c));
  }
  Eigen::MatrixXcd info = Eigen::MatrixXcd::Zero(p, p);
  for (Eigen::Index a = 0; a < ny; ++a) {
    for (Eigen::Index b = 0; b < ny; ++b) {
      // c[m] = E[v_a(i) v_b(i − m)]: R_ba(m) for m ≥ 0, R_ab(−m) for m < 0 (SIDPAC:
      // R_ba(−m)), circular.
      std::vector<double> c(static_cast<std::size_t>(length), 0.0);
      for (Eigen::Index m = 0; m < n; ++m) {
        const Eigen::MatrixXd& rm = cross_correlation[static_cast<std::size_t>(m)];
        c[static_cast<std::size_t>(m)] = rm(b, a);
        if (m > 0)
          c[static_cast<std::size_t>(length - m)] =
              symmetry == LagSymmetry::sidpac ? rm(b, a) : rm(a, b);
      }
      const Spectrum cf = spectrum(fft, c.data(), length, length);
      const Eigen::Map<const Eigen::VectorXcd> w(cf.data(), length);
      // Σ_i Σ_j s_a(i) c(i − j) s_b(j) = (1/L) Σ_f conj(S_a(f)) C(f) S_b(f).
      info += columns[static_cast<std::size_t>(a)].adjoint() *
              (w.asDiagonal() * columns[static_cast<std::size_t>(b)]);
    }
  }
  const Eigen::MatrixXd real = info.real() / static_cast<double>(length);
  return 0.5 * (real + real.transpose());
}

}  // namespace tailsim::estimation

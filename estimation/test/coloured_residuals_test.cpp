#include "estimation/coloured_residuals.h"

#include <catch2/catch.hpp>

#include <random>
#include <stdexcept>

using tailsim::estimation::coloured_information;
using tailsim::estimation::residual_autocorrelation;

namespace {

Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = normal(rng);
  return m;
}

// The definitions written out, O(N²): R(k) = (1/N) Σ v(i)v(i+k) inside each segment, and
// Σ_i Σ_j x(i) R(i−j) x(j)ᵀ over pairs in the same segment.
Eigen::VectorXd direct_autocorrelation(const Eigen::VectorXd& v,
                                       const std::vector<Eigen::Index>& segments) {
  Eigen::Index longest = 0;
  for (auto n : segments) longest = std::max(longest, n);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(longest);
  Eigen::Index start = 0;
  for (auto n : segments) {
    for (Eigen::Index k = 0; k < n; ++k)
      for (Eigen::Index i = 0; i + k < n; ++i) r[k] += v[start + i] * v[start + i + k];
    start += n;
  }
  return r / static_cast<double>(v.size());
}

Eigen::MatrixXd direct_information(const Eigen::MatrixXd& x, const Eigen::VectorXd& r,
                                   const std::vector<Eigen::Index>& segments) {
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(x.cols(), x.cols());
  Eigen::Index start = 0;
  for (auto n : segments) {
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j)
        info += x.row(start + i).transpose() * r[std::abs(i - j)] * x.row(start + j);
    start += n;
  }
  return info;
}

}  // namespace

TEST_CASE("residual autocorrelation equals the biased sum over every lag, per segment") {
  const Eigen::VectorXd v = random_matrix(53, 1, 1).col(0);
  for (const std::vector<Eigen::Index>& segments :
       {std::vector<Eigen::Index>{53}, std::vector<Eigen::Index>{30, 23}}) {
    const Eigen::VectorXd fft = residual_autocorrelation(v, segments);
    const Eigen::VectorXd direct = direct_autocorrelation(v, segments);
    REQUIRE(fft.size() == direct.size());
    // FFT rounding is a few eps times log2(L) of R(0); 1e-13 of R(0) leaves a margin of ~10.
    CHECK((fft - direct).cwiseAbs().maxCoeff() <= 1e-13 * direct[0]);
  }
  // One segment (no list) is the same as listing the whole record.
  CHECK((residual_autocorrelation(v) - residual_autocorrelation(v, {53})).norm() == 0.0);
}

TEST_CASE("coloured information equals the direct double sum, per segment") {
  const Eigen::MatrixXd x = random_matrix(50, 3, 2);
  const Eigen::VectorXd v = random_matrix(50, 1, 3).col(0);
  for (const std::vector<Eigen::Index>& segments :
       {std::vector<Eigen::Index>{50}, std::vector<Eigen::Index>{20, 30}}) {
    const Eigen::VectorXd r = direct_autocorrelation(v, segments);
    const Eigen::MatrixXd fft = coloured_information(x, r, segments);
    const Eigen::MatrixXd direct = direct_information(x, r, segments);
    // Rounding of the FFT sums is ~eps·log2(L) relative to the largest terms, 1e-12 leaves
    // a margin of ~100.
    CHECK((fft - direct).cwiseAbs().maxCoeff() <= 1e-12 * direct.cwiseAbs().maxCoeff());
    CHECK((fft - fft.transpose()).norm() == 0.0);
  }
}

TEST_CASE("white residuals give back R(0)·XᵀX") {
  const Eigen::MatrixXd x = random_matrix(40, 2, 4);
  Eigen::VectorXd r = Eigen::VectorXd::Zero(40);
  r[0] = 0.25;
  const Eigen::MatrixXd expected = 0.25 * x.transpose() * x;
  // As above: FFT rounding, far below 1e-12 of the entries.
  CHECK((coloured_information(x, r) - expected).cwiseAbs().maxCoeff() <=
        1e-12 * expected.cwiseAbs().maxCoeff());
}

TEST_CASE("inconsistent segments are refused") {
  const Eigen::VectorXd v = Eigen::VectorXd::Ones(10);
  CHECK_THROWS_AS(residual_autocorrelation(v, {4, 5}), std::invalid_argument);
  CHECK_THROWS_AS(residual_autocorrelation(v, {10, 0}), std::invalid_argument);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Ones(10, 2);
  CHECK_THROWS_AS(coloured_information(x, Eigen::VectorXd::Ones(5)), std::invalid_argument);
}

TEST_CASE("multi-output coloured information equals the literal double sum over outputs") {
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  const Eigen::Index n = 37, p = 3, ny = 2;
  // Two segments of residuals (lengths 37 and 20), correlated across outputs and lags.
  std::vector<Eigen::MatrixXd> v = {Eigen::MatrixXd(n, ny), Eigen::MatrixXd(20, ny)};
  for (auto& seg : v) {
    double e = 0.0;
    for (Eigen::Index i = 0; i < seg.rows(); ++i) {
      e = 0.8 * e + n01(rng);
      seg(i, 0) = e;
      seg(i, 1) = 0.5 * e + n01(rng);
    }
  }
  const auto r = tailsim::estimation::residual_cross_correlation(v);
  // Literal pooled cross-correlation.
  for (Eigen::Index k : {0, 1, 5, 19, 36}) {
    for (Eigen::Index a = 0; a < ny; ++a) {
      for (Eigen::Index b = 0; b < ny; ++b) {
        double sum = 0.0;
        for (const auto& seg : v)
          for (Eigen::Index i = 0; i + k < seg.rows(); ++i) sum += seg(i, a) * seg(i + k, b);
        CHECK(r[static_cast<std::size_t>(k)](a, b) == Approx(sum / 57.0).margin(1e-12));
      }
    }
  }
  std::vector<Eigen::MatrixXd> s = {Eigen::MatrixXd(n, p), Eigen::MatrixXd(n, p)};
  for (auto& m : s)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < p; ++j) m(i, j) = n01(rng);
  const Eigen::MatrixXd fast = tailsim::estimation::coloured_information(s, r);
  Eigen::MatrixXd slow = Eigen::MatrixXd::Zero(p, p);
  for (Eigen::Index a = 0; a < ny; ++a)
    for (Eigen::Index b = 0; b < ny; ++b)
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
          // E[v_a(i) v_b(j)] = R_ab(j − i), R_ab(−k) = R_ba(k).
          const double e = j >= i ? r[static_cast<std::size_t>(j - i)](a, b)
                                  : r[static_cast<std::size_t>(i - j)](b, a);
          slow += s[static_cast<std::size_t>(a)].row(i).transpose() * e *
                  s[static_cast<std::size_t>(b)].row(j);
        }
  CHECK((fast - slow).cwiseAbs().maxCoeff() < 1e-10 * slow.cwiseAbs().maxCoeff());
  // One output: the scalar form.
  Eigen::VectorXd one(n);
  one = v[0].col(0);
  const auto r1 = tailsim::estimation::residual_cross_correlation({v[0].leftCols(1)});
  const Eigen::VectorXd auto1 = tailsim::estimation::residual_autocorrelation(one);
  const Eigen::MatrixXd scalar = tailsim::estimation::coloured_information(s[0], auto1);
  const Eigen::MatrixXd multi = tailsim::estimation::coloured_information({s[0]}, r1);
  CHECK((scalar - multi).cwiseAbs().maxCoeff() < 1e-10 * scalar.cwiseAbs().maxCoeff());
}

TEST_CASE("SIDPAC's m_colores form: unbiased correlations, lag matrices not transposed") {
  using tailsim::estimation::LagNormalisation;
  using tailsim::estimation::LagSymmetry;
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  const Eigen::Index n = 29, p = 2, ny = 2;
  std::vector<Eigen::MatrixXd> v = {Eigen::MatrixXd(n, ny), Eigen::MatrixXd(12, ny)};
  for (auto& seg : v) {
    double e = 0.0;
    for (Eigen::Index i = 0; i < seg.rows(); ++i) {
      e = 0.7 * e + n01(rng);
      seg(i, 0) = e;
      seg(i, 1) = 0.4 * e + n01(rng);  // lagged cross-correlation: R_01(k) ≠ R_10(k)
      if (i > 0) seg(i, 1) += 0.6 * seg(i - 1, 0);
    }
  }
  const auto r = tailsim::estimation::residual_cross_correlation(v, LagNormalisation::unbiased);
  for (Eigen::Index k : {0, 1, 4, 11, 12, 28}) {
    // Pairs at lag k: (29 − k) + max(12 − k, 0).
    const double pairs = static_cast<double>(n - k + std::max<Eigen::Index>(12 - k, 0));
    for (Eigen::Index a = 0; a < ny; ++a)
      for (Eigen::Index b = 0; b < ny; ++b) {
        double sum = 0.0;
        for (const auto& seg : v)
          for (Eigen::Index i = 0; i + k < seg.rows(); ++i) sum += seg(i, a) * seg(i + k, b);
        CHECK(r[static_cast<std::size_t>(k)](a, b) == Approx(sum / pairs).margin(1e-12));
      }
  }
  std::vector<Eigen::MatrixXd> s = {Eigen::MatrixXd(n, p), Eigen::MatrixXd(n, p)};
  for (auto& m : s)
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < p; ++j) m(i, j) = n01(rng);
  const Eigen::MatrixXd fast = tailsim::estimation::coloured_information(s, r, LagSymmetry::sidpac);
  const Eigen::MatrixXd exact = tailsim::estimation::coloured_information(s, r);
  Eigen::MatrixXd slow = Eigen::MatrixXd::Zero(p, p);
  for (Eigen::Index a = 0; a < ny; ++a)
    for (Eigen::Index b = 0; b < ny; ++b)
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) {
          // m_colores: E[v_a(i) v_b(j)] = Σ v_a(t+k) v_b(t)/(N−k) = R_ba(k), k = |i − j|.
          const auto k = static_cast<std::size_t>(std::abs(i - j));
          slow += s[static_cast<std::size_t>(a)].row(i).transpose() * r[k](b, a) *
                  s[static_cast<std::size_t>(b)].row(j);
        }
  slow = 0.5 * (slow + slow.transpose()).eval();
  CHECK((fast - slow).cwiseAbs().maxCoeff() < 1e-10 * slow.cwiseAbs().maxCoeff());
  CHECK((fast - exact).cwiseAbs().maxCoeff() > 1e-3 * exact.cwiseAbs().maxCoeff());  // differ
}

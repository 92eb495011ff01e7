#include "estimation/least_squares.h"

#include <catch2/catch.hpp>

#include <Eigen/Cholesky>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace tailsim::estimation;

namespace {

// A flight-test-like regressor matrix: bias and three independent multi-step inputs
// (random levels held 25 samples, switching at different times, 0.5 s at 50 Hz, like doublets and
// 2-1-1 steps), scaled like alpha, qhat and elevator in rad.
RegressorMatrix maneuver_like(Eigen::Index n) {
  RegressorMatrix m;
  m.names = {"bias", "alpha", "qhat", "elevator"};
  m.columns.resize(n, 4);
  m.columns.col(0).setOnes();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> level(-1.0, 1.0);
  const double scale[] = {1.0, 0.05, 0.01, 0.08};
  for (int c = 1; c < 4; ++c) {
    double value = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if ((i + 7 * c) % 25 == 0 || i == 0) value = scale[c] * level(rng);
      m.columns(i, c) = value;
    }
  }
  return m;
}

const Eigen::Vector4d kTruth(-0.45, -6.6, -20.0, -0.2);

Eigen::VectorXd white(Eigen::Index n, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, sigma);
  Eigen::VectorXd e(n);
  for (auto& x : e) x = normal(rng);
  return e;
}

// Stationary AR(1): e(i) = φ e(i−1) + w(i), variance sigma².
Eigen::VectorXd ar1(Eigen::Index n, double phi, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, sigma * std::sqrt(1.0 - phi * phi));
  Eigen::VectorXd e(n);
  e[0] = std::normal_distribution<double>(0.0, sigma)(rng);
  for (Eigen::Index i = 1; i < n; ++i) e[i] = phi * e[i - 1] + normal(rng);
  return e;
}

double sample_std(const std::vector<double>& x) {
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

}  // namespace

TEST_CASE("least squares agrees with the normal equations and the definitions") {
  std::mt19937_64 rng(11);
  const auto m = maneuver_like(60);
  const Eigen::VectorXd z = m.columns * kTruth + white(60, 0.01, rng);
  const auto fit = least_squares(m, z);
  REQUIRE(fit.ok());
  REQUIRE(fit.terms.size() == 4);

  // Second method: Cholesky of XᵀX. Its rounding grows with cond(XᵀX) ≈ 1e5 here, so the
  // two agree to ~1e5·eps ≈ 1e-11 relative; 1e-9 leaves margin.
  const Eigen::MatrixXd xtx = m.columns.transpose() * m.columns;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(xtx);
  const Eigen::VectorXd theta = ldlt.solve(m.columns.transpose() * z);
  const Eigen::VectorXd v = z - m.columns * theta;
  const double s2 = v.squaredNorm() / (60 - 4);
  const Eigen::MatrixXd cov = s2 * ldlt.solve(Eigen::MatrixXd::Identity(4, 4));
  for (int j = 0; j < 4; ++j) {
    CHECK(fit.terms[j].value == Approx(theta[j]).epsilon(1e-9));
    CHECK(fit.terms[j].std_error == Approx(std::sqrt(cov(j, j))).epsilon(1e-9));
  }
  CHECK(fit.s2 == Approx(s2).epsilon(1e-9));
  CHECK(fit.r2 ==
        Approx(1.0 - v.squaredNorm() / (z.array() - z.mean()).square().sum()).epsilon(1e-9));

  // Partial F by its definition: the rise in SSE when term j alone is dropped, over s².
  for (int j = 0; j < 4; ++j) {
    RegressorMatrix reduced;
    for (int c = 0; c < 4; ++c) {
      if (c == j) continue;
      reduced.names.push_back(m.names[c]);
    }
    reduced.columns.resize(60, 3);
    for (int c = 0, k = 0; c < 4; ++c)
      if (c != j) reduced.columns.col(k++) = m.columns.col(c);
    const auto without = least_squares(reduced, z);
    REQUIRE(without.ok());
    CHECK(fit.terms[j].partial_f == Approx((without.sse - fit.sse) / fit.s2).epsilon(1e-8));
  }

  // PRESS by its definition: refit without sample i and predict it.
  double press = 0.0;
  for (Eigen::Index i = 0; i < 60; ++i) {
    RegressorMatrix loo{m.names, Eigen::MatrixXd(59, 4), {}};
    Eigen::VectorXd zloo(59);
    for (Eigen::Index r = 0, k = 0; r < 60; ++r) {
      if (r == i) continue;
      loo.columns.row(k) = m.columns.row(r);
      zloo[k++] = z[r];
    }
    const auto f = least_squares(loo, zloo, {.corrected_covariance = false});
    REQUIRE(f.ok());
    double prediction = 0.0;
    for (int c = 0; c < 4; ++c) prediction += m.columns(i, c) * f.terms[c].value;
    press += std::pow(z[i] - prediction, 2);
  }
  CHECK(fit.press == Approx(press).epsilon(1e-8));
}

TEST_CASE("least squares is exact on noise-free data with badly scaled columns") {
  RegressorMatrix m = maneuver_like(100);
  m.columns.col(1) *= 1e-7;  // e.g. a rate in rad/s next to a force in N
  m.columns.col(3) *= 1e6;
  const Eigen::Vector4d truth(2.0, 3e7, -1.0, 4e-6);
  const auto fit = least_squares(m, m.columns * truth);
  REQUIRE(fit.ok());
  // Equilibration keeps the problem as well conditioned as the unscaled one (cond ~ 1e1..1e2
  // per unit-norm column), so the truth comes back to ~1e3·eps.
  for (int j = 0; j < 4; ++j) CHECK(fit.terms[j].value == Approx(truth[j]).epsilon(1e-12));
}

TEST_CASE("white noise: estimates within 3 sigma and the scatter matches sigma") {
  const Eigen::Index n = 1000;
  const auto m = maneuver_like(n);
  const int seeds = 200;
  std::vector<std::vector<double>> estimates(4);
  std::vector<double> mean_sigma(4, 0.0), mean_corrected(4, 0.0);
  int outside = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    const auto fit = least_squares(m, m.columns * kTruth + white(n, 0.02, rng));
    REQUIRE(fit.ok());
    for (int j = 0; j < 4; ++j) {
      const auto& t = fit.terms[j];
      estimates[j].push_back(t.value);
      mean_sigma[j] += t.std_error / seeds;
      mean_corrected[j] += t.std_error_corrected / seeds;
      if (std::abs(t.value - kTruth[j]) > 3.0 * t.std_error) ++outside;
    }
  }
  // 800 trials with P(|t| > 3) = 0.27 %: 2.2 expected; 10 or more has probability ~1e-4.
  CHECK(outside < 10);
  for (int j = 0; j < 4; ++j) {
    INFO("term " << m.names[j]);
    // A standard deviation from 200 samples has a relative standard error 1/sqrt(398) = 5 %:
    // 15 % is three of those.
    CHECK(sample_std(estimates[j]) == Approx(mean_sigma[j]).epsilon(0.15));
    // White residuals: for these inputs the correction changes little (measured 2-4 % low
    // at N = 1000, 10 % at N = 400: the residuals are orthogonal to the regressors, which
    // removes some residual power in the regressors' band, ~1/(levels per input)).
    if (j > 0) CHECK(mean_corrected[j] == Approx(mean_sigma[j]).epsilon(0.10));
  }
}

TEST_CASE("the bias term's corrected variance has the closed-form expectation") {
  // Bias-only model, white noise of variance σ²: the residuals sum to zero, and the
  // estimator (1/N²) Σ_i Σ_j R̂(i−j) with R̂ biased over every lag has expectation
  // (N²−1)σ²/(3N³) (E R̂(0) = (N−1)σ²/N, E R̂(k) = −(N−k)σ²/N²), a third of the true σ²/N.
  // This is SIDPAC's estimator; docs/estimation.md says why the bias σ is not to be trusted.
  const Eigen::Index n = 200;
  const RegressorMatrix m{{"bias"}, Eigen::MatrixXd::Ones(n, 1), {}};
  const int seeds = 400;
  std::vector<double> variances;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 rng(77 + seed);
    const auto fit = least_squares(m, white(n, 1.0, rng));
    REQUIRE(fit.ok());
    variances.push_back(fit.covariance_corrected(0, 0));
  }
  double mean = 0.0;
  for (double v : variances) mean += v / seeds;
  const double expected = (double(n) * n - 1.0) / (3.0 * double(n) * n * n);
  // Three standard errors of the mean of the 400 samples.
  CHECK(std::abs(mean - expected) < 3.0 * sample_std(variances) / std::sqrt(double(seeds)));
}

TEST_CASE("AR(1) noise: the corrected sigma matches the scatter, the conventional one does not") {
  const Eigen::Index n = 1000;
  const auto m = maneuver_like(n);
  const int seeds = 400;
  std::vector<std::vector<double>> estimates(4);
  std::vector<double> mean_sigma(4, 0.0), mean_corrected(4, 0.0);
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 rng(5000 + seed);
    const auto fit = least_squares(m, m.columns * kTruth + ar1(n, 0.9, 0.02, rng));
    REQUIRE(fit.ok());
    for (int j = 0; j < 4; ++j) {
      estimates[j].push_back(fit.terms[j].value);
      mean_sigma[j] += fit.terms[j].std_error / seeds;
      mean_corrected[j] += fit.terms[j].std_error_corrected / seeds;
    }
  }
  for (int j = 0; j < 4; ++j) {
    const double scatter = sample_std(estimates[j]);
    INFO("term " << m.names[j] << ": scatter " << scatter << ", conventional " << mean_sigma[j]
                 << ", corrected " << mean_corrected[j]);
    // φ = 0.9 inflates the variance by up to (1+φ)/(1−φ) = 19 for slow regressors: the
    // conventional sigma is far below the scatter (measured 0.22-0.30 of it).
    CHECK(mean_sigma[j] < 0.5 * scatter);
    if (j == 0) continue;  // the bias: see the closed-form test
    // Scatter from 400 seeds: 3.5 % standard error, three of them 11 %; the estimator is
    // biased low by the orthogonality of residuals and regressors (measured 3-9 % for
    // these inputs): 20 %.
    CHECK(mean_corrected[j] == Approx(scatter).epsilon(0.20));
  }
}

TEST_CASE("least squares reports problems as a status, never as NaN estimates") {
  auto m = maneuver_like(50);
  std::mt19937_64 rng(3);
  const Eigen::VectorXd z = m.columns * kTruth + white(50, 0.01, rng);

  SECTION("exactly dependent columns") {
    m.columns.col(2) = 2.0 * m.columns.col(1) - 0.5 * m.columns.col(3);
    const auto fit = least_squares(m, z);
    CHECK(fit.status == FitStatus::collinear);
    CHECK_THAT(fit.message,
               Catch::Contains("alpha") && Catch::Contains("qhat") && Catch::Contains("elevator"));
    CHECK(fit.terms.empty());
  }
  SECTION("finite values so large their squares overflow (a response of 1e157)") {
    // Without the screen: sse = inf, R2 = 1 - inf/inf = NaN, sigma = inf, all printed.
    const Eigen::VectorXd huge = z * 1e157;
    const auto fit = least_squares(m, huge);
    CHECK(fit.status == FitStatus::out_of_scale);
    CHECK_THAT(fit.message, Catch::Contains("response") && Catch::Contains("1e+100"));
    CHECK(fit.terms.empty());
    auto wide = m;
    wide.columns(7, 1) = 3e120;
    const auto regressor = least_squares(wide, z);
    CHECK(regressor.status == FitStatus::out_of_scale);
    CHECK_THAT(regressor.message,
               Catch::Contains("'" + m.names[1] + "'") && Catch::Contains("sample 7"));
    // Just inside the limit the fit is still computed, and finite.
    const auto inside = least_squares(m, Eigen::VectorXd(z * 1e90));
    REQUIRE(inside.ok());
    CHECK(std::isfinite(inside.r2));
  }
  SECTION("nearly dependent columns") {
    m.columns.col(2) = m.columns.col(1) + 1e-13 * white(50, 1.0, rng);
    const auto fit = least_squares(m, z);
    CHECK(fit.status == FitStatus::collinear);
    CHECK_THAT(fit.message, Catch::Contains("alpha") && Catch::Contains("qhat"));
  }
  SECTION("a constant regressor that is not the bias") {
    m.columns.col(3).setConstant(0.1);
    const auto fit = least_squares(m, z);
    CHECK(fit.status == FitStatus::constant_regressor);
    CHECK_THAT(fit.message, Catch::Contains("elevator"));
  }
  SECTION("an all-zero bias") {
    m.columns.col(0).setZero();
    CHECK(least_squares(m, z).status == FitStatus::constant_regressor);
  }
  SECTION("too few samples") {
    RegressorMatrix few{m.names, m.columns.topRows(4), {}};
    const auto fit = least_squares(few, z.head(4));
    CHECK(fit.status == FitStatus::too_few_samples);
    CHECK(fit.terms.empty());
  }
  SECTION("a NaN sample") {
    m.columns(17, 2) = std::nan("");
    const auto fit = least_squares(m, z);
    CHECK(fit.status == FitStatus::non_finite_data);
    CHECK_THAT(fit.message, Catch::Contains("qhat") && Catch::Contains("17"));
  }
  SECTION("a constant response") {
    CHECK(least_squares(m, Eigen::VectorXd::Constant(50, 0.3)).status ==
          FitStatus::constant_response);
  }
  SECTION("calls that cannot be meant throw") {
    CHECK_THROWS_AS(least_squares(m, z.head(10)), std::invalid_argument);
    auto dup = m;
    dup.names[1] = "bias";
    CHECK_THROWS_AS(least_squares(dup, z), std::invalid_argument);
    auto seg = m;
    seg.segments = {20, 20};
    CHECK_THROWS_AS(least_squares(seg, z), std::invalid_argument);
  }
}

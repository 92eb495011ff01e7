#include "estimation/stepwise_regression.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using namespace tailsim::estimation;

namespace {

Eigen::VectorXd normal_vector(Eigen::Index n, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, sigma);
  Eigen::VectorXd e(n);
  for (auto& x : e) x = normal(rng);
  return e;
}

// Pool: bias, three true regressors a, b, c and three noise regressors d, e, f
// (independent normal columns, so the true ones are not collinear with them).
RegressorMatrix pool_with_noise_terms(Eigen::Index n, std::mt19937_64& rng) {
  RegressorMatrix pool;
  pool.names = {"bias", "alpha", "beta", "rudder", "aileron", "flap", "elevator"};
  pool.columns.resize(n, 7);
  pool.columns.col(0).setOnes();
  for (int c = 1; c < 7; ++c) pool.columns.col(c) = normal_vector(n, 1.0, rng);
  return pool;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

TEST_CASE("stepwise regression selects the true terms and rejects noise regressors") {
  // P(F > 20) for a noise regressor (F ≈ χ²₁) is 8e-6: over 3 × 20 seeds none should enter.
  for (int seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(100 + seed);
    const auto pool = pool_with_noise_terms(500, rng);
    const Eigen::VectorXd z =
        0.5 + 2.0 * pool.columns.col(1).array() - 1.0 * pool.columns.col(2).array() +
        0.3 * pool.columns.col(3).array() + normal_vector(500, 0.05, rng).array();
    const auto result = stepwise_regression(pool, z);
    INFO("seed " << seed);
    REQUIRE(result.ok());
    CHECK(result.selected == std::vector<std::string>{"bias", "alpha", "beta", "rudder"});
    REQUIRE(result.fit.terms.size() == 4);
    // Truth within 4 conventional sigma (white noise; 4σ: 6e-5 per term over 60 checks).
    const double truth[] = {0.5, 2.0, -1.0, 0.3};
    for (int j = 0; j < 4; ++j) {
      CHECK(std::abs(result.fit.terms[j].value - truth[j]) < 4.0 * result.fit.terms[j].std_error);
    }
    REQUIRE(result.left_out.size() == 3);
    for (const auto& out : result.left_out) CHECK(out.partial_f < 20.0);
  }
}

TEST_CASE("every step's F, PSE and R² follow from a direct least-squares fit") {
  std::mt19937_64 rng(7);
  const auto pool = pool_with_noise_terms(300, rng);
  const Eigen::VectorXd z = 1.0 + 3.0 * pool.columns.col(1).array() -
                            0.7 * pool.columns.col(2).array() +
                            normal_vector(300, 0.1, rng).array();
  const auto result = stepwise_regression(pool, z);
  REQUIRE(result.ok());
  const double sigma2_max = (z.array() - z.mean()).square().sum() / 299.0;
  CHECK(result.sigma2_max == Approx(sigma2_max).epsilon(1e-12));

  // The largest correlation enters first: alpha (3.0) before beta (0.7).
  REQUIRE(result.steps.size() == 3);
  CHECK(result.steps[0].action == StepAction::enter);
  CHECK(result.steps[0].term == "alpha");
  CHECK(result.steps[1].term == "beta");
  CHECK(result.steps[2].action == StepAction::stop);

  std::vector<Eigen::Index> cols{0};
  for (std::size_t s = 0; s < 2; ++s) {
    const auto& step = result.steps[s];
    const auto it = std::find(pool.names.begin(), pool.names.end(), step.term);
    cols.push_back(it - pool.names.begin());
    std::sort(cols.begin(), cols.end());
    RegressorMatrix model;
    for (auto c : cols) model.names.push_back(pool.names[c]);
    model.columns = pool.columns(Eigen::all, cols);
    const auto fit = least_squares(model, z);
    REQUIRE(fit.ok());
    const auto term = std::find_if(fit.terms.begin(), fit.terms.end(),
                                   [&](const TermEstimate& t) { return t.name == step.term; });
    // Entry F (from the projection on the old model) against the refitted partial F:
    // two algebraically equal routes, rounding ~1e-14 relative.
    CHECK(step.partial_f == Approx(term->partial_f).epsilon(1e-9));
    const double pse = fit.sse / 300.0 + sigma2_max * static_cast<double>(cols.size()) / 300.0;
    CHECK(step.pse == Approx(pse).epsilon(1e-12));
    CHECK(step.r2 == Approx(fit.r2).epsilon(1e-12));
  }
  CHECK(result.pse == Approx(result.steps[1].pse).epsilon(1e-15));
  CHECK_THAT(result.steps[2].note, Catch::Contains("F_in"));
}

TEST_CASE("a term that is significant but removes less than sigma2_max is stopped by PSE") {
  std::mt19937_64 rng(21);
  const Eigen::Index n = 1000;
  const auto pool = pool_with_noise_terms(n, rng);
  // The weak rudder term: F ≈ N·0.0036/0.0025 ≈ 1400 ≫ 20, but it removes ≈ N·0.0036 = 3.6
  // of squared error while σ²_max ≈ 4 + 0.0036 + 0.0025 ≈ 4: PSE would rise.
  const Eigen::VectorXd z = 2.0 * pool.columns.col(1).array() + 0.06 * pool.columns.col(3).array() +
                            normal_vector(n, 0.05, rng).array();
  const auto result = stepwise_regression(pool, z);
  REQUIRE(result.ok());
  CHECK(result.selected == std::vector<std::string>{"bias", "alpha"});
  const auto& stop = result.steps.back();
  CHECK(stop.action == StepAction::stop);
  CHECK(stop.term == "rudder");
  CHECK(stop.partial_f > 1000.0);
  CHECK_THAT(stop.note, Catch::Contains("PSE"));

  // With σ²_max from the whole pool the penalty is ~s² per term: F_in decides, the rudder
  // enters and the noise regressors stay out.
  StepwiseOptions cp;
  cp.sigma_max = SigmaMax::full_pool_residual;
  const auto cp_result = stepwise_regression(pool, z, cp);
  REQUIRE(cp_result.ok());
  CHECK(cp_result.selected == std::vector<std::string>{"bias", "alpha", "rudder"});
  const auto full = least_squares(pool, z);
  REQUIRE(full.ok());
  CHECK(cp_result.sigma2_max == Approx(full.s2).epsilon(1e-12));

  // With F_in above the rudder's F it is F, not PSE, that stops the search.
  StepwiseOptions strict;
  strict.f_in = strict.f_out = 1e6;
  const auto strict_result = stepwise_regression(pool, z, strict);
  CHECK_THAT(strict_result.steps.back().note, Catch::Contains("F_in"));
}

TEST_CASE("backward elimination removes a term made redundant by later entries") {
  std::mt19937_64 rng(5);
  const Eigen::Index n = 400;
  RegressorMatrix pool;
  pool.names = {"bias", "alpha", "beta", "alpha*beta"};
  pool.columns.resize(n, 4);
  pool.columns.col(0).setOnes();
  pool.columns.col(1) = normal_vector(n, 1.0, rng);
  pool.columns.col(2) = normal_vector(n, 1.0, rng);
  // The best single regressor is a noisy blend of the two true ones (correlation 0.87 with
  // z against 0.71); once both are in, it only carries its own noise and must leave.
  pool.columns.col(3) = pool.columns.col(1) + pool.columns.col(2) + normal_vector(n, 0.8, rng);
  const Eigen::VectorXd z =
      (pool.columns.col(1) + pool.columns.col(2)).array() + normal_vector(n, 0.01, rng).array();
  const auto result = stepwise_regression(pool, z);
  REQUIRE(result.ok());
  CHECK(result.steps.front().action == StepAction::enter);
  CHECK(result.steps.front().term == "alpha*beta");
  const bool left = std::any_of(result.steps.begin(), result.steps.end(), [](const auto& s) {
    return s.action == StepAction::leave && s.term == "alpha*beta";
  });
  CHECK(left);
  CHECK(result.selected == std::vector<std::string>{"bias", "alpha", "beta"});
}

TEST_CASE("constant and duplicated candidates are handled, not fatal") {
  std::mt19937_64 rng(9);
  auto pool = pool_with_noise_terms(200, rng);
  pool.columns.col(5).setConstant(0.2);             // flap fixed during the maneuver
  pool.columns.col(6) = 2.0 * pool.columns.col(1);  // elevator a copy of alpha
  const Eigen::VectorXd z =
      1.0 + 2.0 * pool.columns.col(1).array() + normal_vector(200, 0.05, rng).array();
  const auto result = stepwise_regression(pool, z);
  REQUIRE(result.ok());
  CHECK(result.steps.front().action == StepAction::exclude);
  CHECK(result.steps.front().term == "flap");
  // alpha and its copy have the same F; exactly one of them enters.
  CHECK(contains(result.selected, "alpha") != contains(result.selected, "elevator"));
  const auto copy = std::find_if(
      result.left_out.begin(), result.left_out.end(),
      [](const CandidateStat& c) { return c.name == "alpha" || c.name == "elevator"; });
  REQUIRE(copy != result.left_out.end());
  CHECK_THAT(copy->note, Catch::Contains("collinear"));
  CHECK_FALSE(contains(result.selected, "flap"));
}

TEST_CASE("stepwise options are checked and name the broken rule") {
  StepwiseOptions options;
  CHECK(options.validate().empty());
  options.f_out = 30.0;
  CHECK_THAT(options.validate(), Catch::Contains("f_out"));
  RegressorMatrix pool{{"bias"}, Eigen::MatrixXd::Ones(10, 1), {}};
  CHECK_THROWS_AS(stepwise_regression(pool, Eigen::VectorXd::LinSpaced(10, 0, 1), options),
                  std::invalid_argument);
  options = {};
  options.f_in = -1.0;
  CHECK_THAT(options.validate(), Catch::Contains("f_in"));
}

TEST_CASE("stepwise regression reports an unusable response as a status") {
  RegressorMatrix pool{{"bias", "alpha"}, Eigen::MatrixXd::Ones(10, 2), {}};
  pool.columns.col(1) = Eigen::VectorXd::LinSpaced(10, 0, 1);
  CHECK(stepwise_regression(pool, Eigen::VectorXd::Constant(10, 2.0)).status ==
        FitStatus::constant_response);
  Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(10, 0, 1);
  z[3] = std::nan("");
  CHECK(stepwise_regression(pool, z).status == FitStatus::non_finite_data);
}

TEST_CASE("the entry threshold is max(F_in, the F at which PSE stops falling)") {
  std::mt19937_64 rng(21);
  const Eigen::Index n = 1000;
  const auto pool = pool_with_noise_terms(n, rng);
  const Eigen::VectorXd z = 2.0 * pool.columns.col(1).array() + 0.06 * pool.columns.col(3).array() +
                            normal_vector(n, 0.05, rng).array();
  const auto result = stepwise_regression(pool, z);
  REQUIRE(result.ok());
  for (const auto& s : result.steps) {
    if (s.action == StepAction::enter) CHECK(s.partial_f >= s.entry_threshold);
  }
  // From direct fits: the final model (bias, alpha) and the model with rudder added.
  const auto fit_of = [&](std::vector<Eigen::Index> cols) {
    RegressorMatrix m;
    for (auto c : cols) m.names.push_back(pool.names[static_cast<std::size_t>(c)]);
    m.columns = pool.columns(Eigen::all, cols);
    return least_squares(m, z);
  };
  const auto model = fit_of({0, 1});
  const auto with_rudder = fit_of({0, 1, 3});
  const double s2max = result.sigma2_max, nd = static_cast<double>(n);
  const double expected = std::max(20.0, s2max * (nd - 3.0) / (model.sse - s2max));
  const auto& stop = result.steps.back();
  // Same quantities by a second route (refits instead of the rotated pool): ~1e-12.
  CHECK(stop.entry_threshold == Approx(expected).epsilon(1e-9));
  CHECK(stop.partial_f < stop.entry_threshold);
  // Below the threshold, entering raises PSE.
  CHECK(with_rudder.sse / nd + s2max * 3.0 / nd > model.sse / nd + s2max * 2.0 / nd);
}

// Per-α-bin estimation on synthetic records whose derivatives vary with α by known truth
// functions: each bin's estimates recover the truth at the bin's α centre.
#include "estimation/aoa_bins.h"

#include "core/units.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace tailsim;
using namespace tailsim::estimation;

namespace {

// Truth: C0(α) linear (so a bin's bias estimate is C0 at the bin's mean α exactly in
// expectation) and Cβ(α) quadratic.
double c0(double alpha) { return 0.02 + 0.3 * alpha; }
double c_beta(double alpha) { return 0.08 + 0.2 * alpha - 0.5 * alpha * alpha; }

struct Record {
  RegressorMatrix x;  // beta, rudder, bias
  Eigen::VectorXd z;
  Eigen::VectorXd alpha;
};

// Two maneuvers of 6000 samples: α ramps −3°..5° and 5°..13° with a ±0.8° oscillation (so
// each bin sees several separate runs), β a random multi-step ±2° held 10 samples, rudder a
// multi-step that is zero above α = 11° (a constant regressor in the top bin), AR(1)
// noise φ = 0.5, σ 1e-3 (coloured, so the corrected σ is the one to use).
Record synthetic() {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> step(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1e-3);
  const Eigen::Index per = 6000, n = 2 * per;
  Record r;
  r.x.names = {"beta", "rudder", "bias"};
  r.x.columns.resize(n, 3);
  r.x.segments = {per, per};
  r.z.resize(n);
  r.alpha.resize(n);
  double beta = 0.0, rudder = 0.0, v = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i % per) / static_cast<double>(per);
    const double start = i < per ? -3.0 : 5.0;
    const double a =
        units::deg_to_rad(start + 8.0 * t + 0.8 * std::sin(0.05 * static_cast<double>(i)));
    if (i % 10 == 0) {
      beta = units::deg_to_rad(2.0 * step(rng));
      rudder = units::deg_to_rad(3.0 * step(rng));
    }
    const double rud = a > units::deg_to_rad(11.0) ? 0.0 : rudder;
    v = 0.5 * v + noise(rng);
    r.alpha[i] = a;
    r.x.columns.row(i) << beta, rud, 1.0;
    r.z[i] = c0(a) + c_beta(a) * beta - 0.1 * rud + v;
  }
  return r;
}

}  // namespace

TEST_CASE("per-bin least squares recovers alpha-dependent derivatives at the bin centres") {
  const auto r = synthetic();
  AlphaBinOptions options;
  // Without rudder: the top bin's constant rudder would fail it (checked below).
  const RegressorMatrix x{
      {"beta", "bias"}, r.x.columns(Eigen::all, std::vector<int>{0, 2}), r.x.segments};
  const auto bins = estimate_alpha_bins(x, r.z, r.alpha, options);
  REQUIRE(bins.size() == 8);
  for (const auto& bin : bins) {
    INFO("bin " << bin.lower / units::kDegree << " .. " << bin.upper / units::kDegree
                << " deg: " << bin.message);
    REQUIRE(bin.ok());
    CHECK(bin.alpha_centre >= bin.lower);
    CHECK(bin.alpha_centre < bin.upper);
    REQUIRE(bin.fit.terms.size() == 2);
    const auto& b = bin.fit.terms[0];
    const auto& bias = bin.fit.terms[1];
    // Within 3 corrected σ of the truth at the centre. Cβ's curvature inside a bin
    // (|0.5 Var(α)| ≤ 0.5·(0.035 rad)²/12 ≈ 5e-5) is well below its σ (~1e-3).
    CHECK(std::abs(b.value - c_beta(bin.alpha_centre)) < 3.0 * b.std_error_corrected);
    // The bias: its corrected σ is biased low (docs/estimation.md), so the conventional σ
    // times the largest corrected/conventional ratio of β stands in for it.
    const double ratio = b.std_error_corrected / b.std_error;
    CHECK(std::abs(bias.value - c0(bin.alpha_centre)) < 3.0 * ratio * bias.std_error);
  }
  // term_series gives the same figures, in bin order.
  const auto series = term_series(bins, "beta");
  REQUIRE(series.size() == bins.size());
  CHECK(series[3].alpha == bins[3].alpha_centre);
  CHECK(series[3].value == bins[3].fit.terms[0].value);
  CHECK(series[3].sigma == bins[3].fit.terms[0].std_error_corrected);
}

TEST_CASE("bins with too few samples or a singular fit get a status, not estimates") {
  const auto r = synthetic();
  AlphaBinOptions options;
  options.edges = {units::deg_to_rad(-8.0), units::deg_to_rad(-4.0), units::deg_to_rad(1.0),
                   units::deg_to_rad(11.5), units::deg_to_rad(14.0), units::deg_to_rad(20.0)};
  const auto bins = estimate_alpha_bins(r.x, r.z, r.alpha, options);
  REQUIRE(bins.size() == 5);
  CHECK(bins[0].status == FitStatus::too_few_samples);  // below every α of the data
  CHECK(bins[0].samples == 0);
  CHECK(bins[0].alpha_centre == Approx(units::deg_to_rad(-6.0)));
  CHECK(bins[0].fit.terms.empty());
  CHECK(bins[1].ok());
  CHECK(bins[2].ok());
  // Above 11.5° the rudder is held at zero: constant regressor.
  CHECK(bins[3].status == FitStatus::constant_regressor);
  CHECK_THAT(bins[3].message, Catch::Contains("rudder"));
  CHECK(bins[3].fit.terms.empty());
  CHECK(bins[4].status == FitStatus::too_few_samples);
  CHECK(term_series(bins, "rudder").size() == 2);
  // Every sample in [-8°, 20°) is in exactly one bin.
  Eigen::Index total = 0;
  for (const auto& b : bins) total += b.samples;
  CHECK(total ==
        (r.alpha.array() >= options.edges[0] && r.alpha.array() < options.edges[5]).count());
  options.min_samples = 10000;
  CHECK(estimate_alpha_bins(r.x, r.z, r.alpha, options)[2].status == FitStatus::too_few_samples);
}

TEST_CASE("per-bin stepwise keeps beta and the log") {
  const auto r = synthetic();
  AlphaBinOptions options;
  options.method = BinMethod::stepwise;
  options.edges = {units::deg_to_rad(-3.0), units::deg_to_rad(5.0), units::deg_to_rad(11.0)};
  const auto bins = estimate_alpha_bins(r.x, r.z, r.alpha, options);
  REQUIRE(bins.size() == 2);
  for (const auto& bin : bins) {
    REQUIRE(bin.ok());
    CHECK_FALSE(bin.steps.empty());
    CHECK(term_series({bin}, "beta").size() == 1);
  }
}

TEST_CASE("alpha bin edges must increase") {
  const auto r = synthetic();
  AlphaBinOptions options;
  options.edges = {0.1, 0.1};
  CHECK_THROWS_AS(estimate_alpha_bins(r.x, r.z, r.alpha, options), std::invalid_argument);
}

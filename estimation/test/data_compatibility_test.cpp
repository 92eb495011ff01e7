#include "estimation/data_compatibility.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/units.h"
#include "tests/analytic_flight_path.h"

using namespace tailsim;
using namespace tailsim::estimation;
using namespace tailsim::test;

namespace {

// Every estimate within 3 sigma of the injected error (or the true initial state).
void check_recovered(const CompatibilityResult& r, std::size_t samples, bool input_noise = true) {
  const Truth x0 = truth(0.0, true);
  const std::map<std::string, double> initial = {{"u0", x0.u},         {"v0", x0.v},
                                                 {"w0", x0.w},         {"phi0", x0.phi},
                                                 {"theta0", x0.theta}, {"psi0", x0.psi}};
  REQUIRE(r.status == CompatibilityStatus::converged);
  REQUIRE(r.estimates.size() == 16);
  for (const auto& e : r.estimates) {
    const double expected = kInjected.count(e.name) ? kInjected.at(e.name) : initial.at(e.name);
    INFO(e.name << " = " << e.value << " +- " << e.std_error << ", injected " << expected);
    // The standard errors count the output noise only. A bias also absorbs the mean of
    // its sensor's white input noise, sigma_in / sqrt(N), which is as large as the
    // output-noise error for the rate biases; it is added in quadrature. (The integrated
    // input noise, a random walk of 3e-4 rad and 6e-3 m/s over 20 s, is small against
    // the output noise.)
    const bool rate = e.name == "p_bias" || e.name == "q_bias" || e.name == "r_bias";
    const bool accel = e.name == "ax_bias" || e.name == "ay_bias" || e.name == "az_bias";
    const double input = !input_noise ? 0.0
                         : rate       ? kSigmaRate / std::sqrt(static_cast<double>(samples))
                         : accel      ? kSigmaAccel / std::sqrt(static_cast<double>(samples))
                                      : 0.0;
    CHECK(std::abs(e.value - expected) < 3 * std::hypot(e.std_error, input));
  }
}

}  // namespace

TEST_CASE("Flight-path reconstruction recovers injected biases and scale factors",
          "[compatibility]") {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const CompatibilityResult r = reconstruct_flight_path(analytic_flight_path(seed, true));
    INFO("seed " << seed << ": " << r.reason);
    check_recovered(r, kN);
    // Residual RMS is the injected noise: ~1000 samples give a 2 % standard error of an
    // RMS; 10 % allows for the fitted parameters and the integrated input noise.
    const std::map<std::string, double> noise = {
        {"V", kSigmaV},          {"alpha", kSigmaFlow},     {"beta", kSigmaFlow},
        {"phi", kSigmaAttitude}, {"theta", kSigmaAttitude}, {"psi", kSigmaAttitude}};
    REQUIRE(r.residuals.size() == 6);
    for (const auto& fit : r.residuals) {
      INFO(fit.channel);
      CHECK(fit.rms == Approx(noise.at(fit.channel)).epsilon(0.1));
    }
    // The corrected record holds the true inputs: what remains of the injected ax bias
    // is the estimate's error, below 3 sigma (sigma of the ax bias < 0.01 m/s2).
    REQUIRE(r.corrected);
    const auto ax = r.corrected->values("ax");
    double mean_error = 0.0;
    for (std::size_t k = 0; k < kN; ++k) mean_error += ax[k] - truth(kDt * k, true).ax;
    CHECK(std::abs(mean_error / kN) < 0.03);
  }
}

TEST_CASE("Flight-path reconstruction of a record longer than one segment", "[compatibility]") {
  // 150 s: three segments of 50 s, each from its own initial state, sharing the sensor
  // errors. The first segment's initial state is the record's. Inputs without noise: over
  // 50 s the integrated input noise (a random walk, ~0.1 m/s in v through g phi) is no
  // longer small against the output noise, and the standard errors count the latter only.
  const std::size_t samples = static_cast<std::size_t>(150.0 / kDt) + 1;
  REQUIRE(150.0 > 2 * kSegmentSeconds);
  for (unsigned seed : {6u, 7u}) {
    const CompatibilityResult r =
        reconstruct_flight_path(analytic_flight_path(seed, true, samples, false));
    INFO("seed " << seed << ": " << r.reason);
    check_recovered(r, samples, false);
    // The reconstruction fits to the noise over the whole record, segment joins included.
    for (const auto& fit : r.residuals) {
      INFO(fit.channel);
      const double sigma = fit.channel == "V"                                ? kSigmaV
                           : fit.channel == "alpha" || fit.channel == "beta" ? kSigmaFlow
                                                                             : kSigmaAttitude;
      CHECK(fit.rms == Approx(sigma).epsilon(0.1));
    }
  }
}

TEST_CASE("Flight-path reconstruction without excitation is unidentifiable", "[compatibility]") {
  // Straight and level: phi stays zero, so its scale factor cannot be estimated.
  const CompatibilityResult r = reconstruct_flight_path(analytic_flight_path(1, false));
  CHECK(r.status == CompatibilityStatus::unidentifiable);
  CHECK(r.estimates.empty());
  CHECK_FALSE(r.reason.empty());
}

TEST_CASE("Flight-path reconstruction refuses bad input", "[compatibility]") {
  CHECK_THROWS_AS(reconstruct_flight_path(analytic_flight_path(1, true, 9)), InputError);
}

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

TEST_CASE("Flight-path reconstruction with SIDPAC's integrator and error bounds",
          "[compatibility]") {
  // Third-order Adams-Bashforth (two midpoint steps first) instead of RK4, and standard
  // errors as SIDPAC's Cramer-Rao bound: the same recovery of the injected errors. Its
  // truncation error at 50 Hz on this path (a few tenths of a rad/s at most) is orders
  // below the noise; a wrong coefficient would drift the states by metres per second.
  CompatibilityOptions c;
  c.integrator = CompatibilityOptions::Integrator::adams_bashforth_3;
  c.scale_errors_by_residual_variance = false;
  for (unsigned seed : {1u, 2u}) {
    const CompatibilityResult r = reconstruct_flight_path(analytic_flight_path(seed, true), c);
    INFO("seed " << seed << ": " << r.reason);
    check_recovered(r, kN);
    const std::map<std::string, double> noise = {
        {"V", kSigmaV},          {"alpha", kSigmaFlow},     {"beta", kSigmaFlow},
        {"phi", kSigmaAttitude}, {"theta", kSigmaAttitude}, {"psi", kSigmaAttitude}};
    for (const auto& fit : r.residuals) {
      INFO(fit.channel);
      CHECK(fit.rms == Approx(noise.at(fit.channel)).epsilon(0.1));
    }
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

// Issue 25: which setup recovers injected sensor errors: tailsim's (initial states
// estimated, every output fitted) or SIDPAC's dcmp (sidpac_setup: initial state held at
// the measured first sample smoothed at 2 Hz, scale factors about it; longitudinal: V alpha
// theta fitted with the ax az q biases and k_alpha k_theta; lateral: beta phi psi with the
// ay p r biases and k_beta k_phi). Eight noise seeds of the analytic path (it excites both axes); the table
// (rms of error / stderr over the seeds) is in docs/conditioning.md.
namespace {

// SIDPAC's setup with its initial state held at the raw first sample instead of the
// smoothed one (for the record whose first sample is exact).
CompatibilityOptions sidpac_raw_first_sample(bool longitudinal) {
  CompatibilityOptions c = sidpac_setup(longitudinal);
  c.initial_state_cutoff_hz = 0.0;
  return c;
}

// The analytic path with the other axis's injected sensor errors taken out again (they are
// additive biases and multiplicative scale factors), so each setup meets only errors its
// model has.
flight_data::Maneuver one_axis_errors(const flight_data::Maneuver& m, bool longitudinal) {
  std::vector<flight_data::Channel> channels = m.channels();
  const std::vector<std::string> off_biases = longitudinal
                                                  ? std::vector<std::string>{"ay", "p", "r"}
                                                  : std::vector<std::string>{"ax", "az", "q"};
  const std::vector<std::string> off_scales = longitudinal
                                                  ? std::vector<std::string>{"beta", "phi"}
                                                  : std::vector<std::string>{"alpha", "theta"};
  for (auto& ch : channels) {
    for (const auto& b : off_biases)
      if (ch.name == b)
        for (double& v : ch.si) v -= kInjected.at(b + "_bias");
    for (const auto& k : off_scales)
      if (ch.name == k)
        for (double& v : ch.si) v /= 1.0 + kInjected.at(k + "_scale");
  }
  return {m.metadata(), std::move(channels)};
}

// The record with its first sample of V alpha beta phi theta psi free of noise (the
// sensor's scale factors kept), as if SIDPAC's held initial state were exact.
flight_data::Maneuver exact_first_sample(const flight_data::Maneuver& m) {
  const Truth x = truth(0.0, true);
  const double airspeed = std::sqrt(x.u * x.u + x.v * x.v + x.w * x.w);
  const std::map<std::string, double> first = {
      {"V", airspeed},
      {"alpha", (1 + kInjected.at("alpha_scale")) * std::atan2(x.w, x.u)},
      {"beta", (1 + kInjected.at("beta_scale")) * std::asin(x.v / airspeed)},
      {"phi", (1 + kInjected.at("phi_scale")) * x.phi},
      {"theta", (1 + kInjected.at("theta_scale")) * x.theta},
      {"psi", x.psi}};
  std::vector<flight_data::Channel> channels = m.channels();
  for (auto& ch : channels)
    if (first.count(ch.name)) ch.si[0] = first.at(ch.name);
  return {m.metadata(), std::move(channels)};
}

}  // namespace

TEST_CASE("Injected sensor errors: tailsim's setup recovers them, SIDPAC's held x0 biases them",
          "[compatibility]") {
  const int seeds = 8;
  for (const bool longitudinal : {true, false}) {
    const std::vector<std::string> names =
        longitudinal
            ? std::vector<std::string>{"ax_bias", "az_bias", "q_bias", "alpha_scale", "theta_scale"}
            : std::vector<std::string>{"ay_bias", "p_bias", "r_bias", "beta_scale", "phi_scale"};
    std::map<std::string, double> sum_tailsim, sum_sidpac, sum_free, mean_sidpac;
    for (unsigned seed = 1; seed <= static_cast<unsigned>(seeds); ++seed) {
      const auto m = one_axis_errors(analytic_flight_path(seed, true), longitudinal);
      const auto t = reconstruct_flight_path(m);  // every scale factor, as the test above
      const auto s = reconstruct_flight_path(m, sidpac_setup(longitudinal));
      // SIDPAC's setup on the same record with a noise-free first sample, held as it is:
      // isolates the error of the held initial state.
      const auto f =
          reconstruct_flight_path(exact_first_sample(m), sidpac_raw_first_sample(longitudinal));
      INFO((longitudinal ? "longitudinal" : "lateral") << ", seed " << seed << ": " << s.reason);
      REQUIRE(t.status == CompatibilityStatus::converged);
      REQUIRE(s.status == CompatibilityStatus::converged);
      REQUIRE(f.status == CompatibilityStatus::converged);
      for (const auto& n : names) {
        const auto find = [&](const CompatibilityResult& r) {
          for (const auto& e : r.estimates)
            if (e.name == n) return e;
          FAIL("no estimate " << n);
          return CompatibilityEstimate{};
        };
        const auto et = find(t), es = find(s), ef = find(f);
        const double zt = (et.value - kInjected.at(n)) / et.std_error;
        const double zs = (es.value - kInjected.at(n)) / es.std_error;
        const double zf = (ef.value - kInjected.at(n)) / ef.std_error;
        sum_tailsim[n] += zt * zt / seeds;
        sum_sidpac[n] += zs * zs / seeds;
        sum_free[n] += zf * zf / seeds;
        mean_sidpac[n] += std::abs(es.value - kInjected.at(n)) / seeds;
      }
    }
    for (const auto& n : names) {
      const double rt = std::sqrt(sum_tailsim[n]), rs = std::sqrt(sum_sidpac[n]),
                   rf = std::sqrt(sum_free[n]);
      std::printf(
          "%-12s injected %8.3g  rms (error/stderr): tailsim %6.2f  sidpac %6.2f  sidpac, exact "
          "first sample %6.2f  (sidpac mean |error| %.3g)\n",
          n.c_str(), kInjected.at(n), rt, rs, rf, mean_sidpac[n]);
      CHECK(rt < 2.0);  // tailsim's setup: errors as its standard errors say
      CHECK(rs > rt);   // holding x0 at a noisy first sample biases the estimates
    }
  }
}

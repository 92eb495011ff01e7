#include "estimation/data_compatibility.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.h"
#include "core/units.h"

using namespace tailsim;
using namespace tailsim::estimation;

namespace {

constexpr double kDt = 0.02;
constexpr std::size_t kN = 1001;  // 20 s at 50 Hz
constexpr double g = units::kStandardGravity;

// An analytic flight path (states and their derivatives in closed form); the rates and
// specific forces follow from the inverse kinematics, so the measurements do not come
// from the integrator under test.
struct Truth {
  double u, v, w, phi, theta, psi;
  double ax, ay, az, p, q, r;
};
Truth truth(double t, bool manoeuvre) {
  const double a = manoeuvre ? 1.0 : 0.0;
  const double u = 65 + 3 * a * std::sin(0.3 * t), du = 0.9 * a * std::cos(0.3 * t);
  const double v = 2 * a * std::sin(0.9 * t + 0.2), dv = 1.8 * a * std::cos(0.9 * t + 0.2);
  const double w = 4 + 2 * a * std::sin(1.1 * t + 0.5), dw = 2.2 * a * std::cos(1.1 * t + 0.5);
  const double phi = a * (0.35 * std::sin(0.6 * t) + 0.1 * std::sin(1.3 * t));
  const double dphi = a * (0.21 * std::cos(0.6 * t) + 0.13 * std::cos(1.3 * t));
  const double theta = 0.06 + 0.08 * a * std::sin(0.7 * t + 0.3);
  const double dtheta = 0.056 * a * std::cos(0.7 * t + 0.3);
  const double psi = 1.0 + a * (0.05 * t + 0.15 * std::sin(0.4 * t));
  const double dpsi = a * (0.05 + 0.06 * std::cos(0.4 * t));
  const double sphi = std::sin(phi), cphi = std::cos(phi);
  const double sth = std::sin(theta), cth = std::cos(theta);
  const double p = dphi - dpsi * sth;
  const double q = dtheta * cphi + dpsi * cth * sphi;
  const double r = -dtheta * sphi + dpsi * cth * cphi;
  return {u,
          v,
          w,
          phi,
          theta,
          psi,
          du - r * v + q * w + g * sth,
          dv - p * w + r * u - g * cth * sphi,
          dw - q * u + p * v - g * cth * cphi,
          p,
          q,
          r};
}

// Injected sensor errors (SI), and white noise levels typical of flight-test sensors.
const std::map<std::string, double> kInjected = {
    {"ax_bias", 0.1},    {"ay_bias", -0.05},    {"az_bias", 0.15},     {"p_bias", 0.005},
    {"q_bias", -0.003},  {"r_bias", 0.004},     {"alpha_scale", 0.05}, {"beta_scale", -0.04},
    {"phi_scale", 0.02}, {"theta_scale", -0.03}};
constexpr double kSigmaV = 0.3, kSigmaFlow = 0.002, kSigmaAttitude = 0.003;
constexpr double kSigmaAccel = 0.01, kSigmaRate = 0.0005;

flight_data::Maneuver synthetic(unsigned seed, bool manoeuvre, std::size_t samples = kN) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::map<std::string, std::vector<double>> ch;
  for (std::size_t k = 0; k < samples; ++k) {
    const double t = kDt * static_cast<double>(k);
    const Truth x = truth(t, manoeuvre);
    const double airspeed = std::sqrt(x.u * x.u + x.v * x.v + x.w * x.w);
    ch["t"].push_back(t);
    ch["V"].push_back(airspeed + kSigmaV * unit(rng));
    ch["alpha"].push_back((1 + kInjected.at("alpha_scale")) * std::atan2(x.w, x.u) +
                          kSigmaFlow * unit(rng));
    ch["beta"].push_back((1 + kInjected.at("beta_scale")) * std::asin(x.v / airspeed) +
                         kSigmaFlow * unit(rng));
    ch["phi"].push_back((1 + kInjected.at("phi_scale")) * x.phi + kSigmaAttitude * unit(rng));
    ch["theta"].push_back((1 + kInjected.at("theta_scale")) * x.theta + kSigmaAttitude * unit(rng));
    ch["psi"].push_back(x.psi + kSigmaAttitude * unit(rng));
    ch["ax"].push_back(x.ax + kInjected.at("ax_bias") + kSigmaAccel * unit(rng));
    ch["ay"].push_back(x.ay + kInjected.at("ay_bias") + kSigmaAccel * unit(rng));
    ch["az"].push_back(x.az + kInjected.at("az_bias") + kSigmaAccel * unit(rng));
    ch["p"].push_back(x.p + kInjected.at("p_bias") + kSigmaRate * unit(rng));
    ch["q"].push_back(x.q + kInjected.at("q_bias") + kSigmaRate * unit(rng));
    ch["r"].push_back(x.r + kInjected.at("r_bias") + kSigmaRate * unit(rng));
  }
  const std::map<std::string, const char*> unit_of = {
      {"t", "s"},       {"V", "m/s"},   {"alpha", "rad"}, {"beta", "rad"}, {"phi", "rad"},
      {"theta", "rad"}, {"psi", "rad"}, {"ax", "m/s2"},   {"ay", "m/s2"},  {"az", "m/s2"},
      {"p", "rad/s"},   {"q", "rad/s"}, {"r", "rad/s"}};
  std::vector<flight_data::Channel> channels;
  for (auto& [name, values] : ch) {
    channels.push_back({name, units::parse(unit_of.at(name)), std::move(values)});
  }
  flight_data::Metadata md;
  md.source_file.assign("synthetic.csv");
  md.maneuver_id.assign("compat");
  return {md, std::move(channels)};
}

}  // namespace

TEST_CASE("Flight-path reconstruction recovers injected biases and scale factors",
          "[compatibility]") {
  const Truth x0 = truth(0.0, true);
  const std::map<std::string, double> initial = {{"u0", x0.u},         {"v0", x0.v},
                                                 {"w0", x0.w},         {"phi0", x0.phi},
                                                 {"theta0", x0.theta}, {"psi0", x0.psi}};
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const CompatibilityResult r = reconstruct_flight_path(synthetic(seed, true));
    INFO("seed " << seed << ": " << r.reason);
    REQUIRE(r.status == CompatibilityStatus::converged);
    REQUIRE(r.estimates.size() == 16);
    for (const auto& e : r.estimates) {
      const double expected = kInjected.count(e.name) ? kInjected.at(e.name) : initial.at(e.name);
      INFO(e.name << " = " << e.value << " +- " << e.std_error << ", injected " << expected);
      // The standard errors count the output noise only. A bias also absorbs the mean of
      // its sensor's white input noise, sigma_in / sqrt(N), which is as large as the
      // output-noise error for the rate biases; it is added in quadrature. (The integrated
      // input noise, a random walk of 3e-4 rad and 6e-3 m/s over the record, is small
      // against the output noise.)
      const bool rate = e.name == "p_bias" || e.name == "q_bias" || e.name == "r_bias";
      const bool accel = e.name == "ax_bias" || e.name == "ay_bias" || e.name == "az_bias";
      const double input = (rate    ? kSigmaRate
                            : accel ? kSigmaAccel
                                    : 0.0) /
                           std::sqrt(static_cast<double>(kN));
      CHECK(std::abs(e.value - expected) < 3 * std::hypot(e.std_error, input));
    }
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

TEST_CASE("Flight-path reconstruction without excitation is unidentifiable", "[compatibility]") {
  // Straight and level: phi stays zero, so its scale factor cannot be estimated.
  const CompatibilityResult r = reconstruct_flight_path(synthetic(1, false));
  CHECK(r.status == CompatibilityStatus::unidentifiable);
  CHECK(r.estimates.empty());
  CHECK_FALSE(r.reason.empty());
}

TEST_CASE("Flight-path reconstruction refuses bad input", "[compatibility]") {
  CHECK_THROWS_AS(reconstruct_flight_path(synthetic(1, true, 9)), InputError);
}

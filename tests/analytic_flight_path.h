#pragma once
// An analytic flight path for the flight-path reconstruction tests and benchmark: states and
// their derivatives in closed form, the rates and specific forces from the inverse kinematics
// (so the measurements do not come from the integrator under test), then known sensor errors
// (kInjected) and white noise typical of flight-test sensors. 50 Hz.
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/units.h"
#include "flight_data/maneuver.h"

namespace tailsim::test {

inline constexpr double kDt = 0.02;
inline constexpr std::size_t kN = 1001;  // 20 s at 50 Hz
inline constexpr double kGravity = units::kStandardGravity;

// An analytic flight path (states and their derivatives in closed form); the rates and
// specific forces follow from the inverse kinematics, so the measurements do not come
// from the integrator under test.
struct Truth {
  double u, v, w, phi, theta, psi;
  double ax, ay, az, p, q, r;
};
inline Truth truth(double t, bool manoeuvre) {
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
          du - r * v + q * w + kGravity * sth,
          dv - p * w + r * u - kGravity * cth * sphi,
          dw - q * u + p * v - kGravity * cth * cphi,
          p,
          q,
          r};
}

// Injected sensor errors (SI), and white noise levels typical of flight-test sensors.
inline const std::map<std::string, double> kInjected = {
    {"ax_bias", 0.1},    {"ay_bias", -0.05},    {"az_bias", 0.15},     {"p_bias", 0.005},
    {"q_bias", -0.003},  {"r_bias", 0.004},     {"alpha_scale", 0.05}, {"beta_scale", -0.04},
    {"phi_scale", 0.02}, {"theta_scale", -0.03}};
inline constexpr double kSigmaV = 0.3, kSigmaFlow = 0.002, kSigmaAttitude = 0.003;
inline constexpr double kSigmaAccel = 0.01, kSigmaRate = 0.0005;

// `manoeuvre` false: steady straight flight (the rates and attitude changes are zero).
// `input_noise` false: the accelerations and rates carry their biases but no noise, so the
// integrated kinematics are exact (no random walk).
inline flight_data::Maneuver analytic_flight_path(unsigned seed, bool manoeuvre,
                                                  std::size_t samples = kN,
                                                  bool input_noise = true) {
  const double accel_noise = input_noise ? kSigmaAccel : 0.0;
  const double rate_noise = input_noise ? kSigmaRate : 0.0;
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
    ch["ax"].push_back(x.ax + kInjected.at("ax_bias") + accel_noise * unit(rng));
    ch["ay"].push_back(x.ay + kInjected.at("ay_bias") + accel_noise * unit(rng));
    ch["az"].push_back(x.az + kInjected.at("az_bias") + accel_noise * unit(rng));
    ch["p"].push_back(x.p + kInjected.at("p_bias") + rate_noise * unit(rng));
    ch["q"].push_back(x.q + kInjected.at("q_bias") + rate_noise * unit(rng));
    ch["r"].push_back(x.r + kInjected.at("r_bias") + rate_noise * unit(rng));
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

}  // namespace tailsim::test

#pragma once
// Synthetic doublets for the tuning tests and benchmark: a known ("truth") database trimmed
// in straight level flight, an elevator doublet on the trim elevator and optionally an
// aileron doublet followed by a rudder doublet (sampled at the output rate, so the replay's
// linearly interpolated measured inputs are the truth's exactly), simulated by the full nonlinear
// model, with white Gaussian noise of the given standard deviations on the measured outputs. Mass,
// CT, flap and ice go into the maneuver's metadata so the replay (app/maneuver_replay.h) uses the
// truth's.
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/aero_database.h"
#include "core/units.h"
#include "flight_data/maneuver.h"
#include "simulator/aircraft_model.h"
#include "simulator/simulation.h"
#include "simulator/trim.h"

namespace tailsim::test {

struct DoubletSpec {
  std::string id = "doublet";
  double airspeed = 55.0;                   // m/s TAS
  double altitude = 2000.0;                 // m
  double amplitude = 2.0 * units::kDegree;  // rad, first pulse trailing edge down
  double start = 1.0, pulse = 1.0;          // s
  // Lateral: an aileron doublet from `start`, then a rudder doublet two pulses after it
  // ends (rad; 0 = none, the default: symmetric flight).
  double aileron_amplitude = 0.0, rudder_amplitude = 0.0;
  double duration = 10.0;  // s
  double dt = 0.02;        // s
};

// Standard deviations (SI). Defaults: typical of a research aircraft's air-data and
// inertial sensors after calibration (alpha vane 0.1 deg, rate gyro 0.1 deg/s, attitude
// 0.05 deg, airspeed 0.2 m/s, accelerometer 0.05 m/s^2).
// Lateral channels (beta, p, r, phi, ay) are noise-free unless given (lateral_noise()); a
// noise-free channel draws nothing, so adding them leaves the longitudinal draws as they were.
struct NoiseSpec {
  double alpha = 0.1 * units::kDegree, q = 0.1 * units::kDegree, theta = 0.05 * units::kDegree;
  double airspeed = 0.2, az = 0.05;
  double beta = 0.0, p = 0.0, r = 0.0, phi = 0.0, ay = 0.0;
};

// The same sensors on the lateral channels: sideslip vane 0.1 deg, rate gyros 0.1 deg/s,
// bank 0.05 deg, accelerometer 0.05 m/s^2.
inline NoiseSpec lateral_noise() {
  NoiseSpec n;
  n.beta = 0.1 * units::kDegree;
  n.p = n.r = 0.1 * units::kDegree;
  n.phi = 0.05 * units::kDegree;
  n.ay = 0.05;
  return n;
}

inline simulator::AircraftSetup doublet_setup() {
  simulator::AircraftSetup s;
  s.mass = {10000.0 * units::kPoundMass, 26189.0, 33459.0, 47918.0, 1490.0};
  return s;
}

// 20 doublets over 45..75 m/s and 1000..3000 m with alternating signs and amplitudes.
inline std::vector<DoubletSpec> doublet_campaign(int count, double duration) {
  std::vector<DoubletSpec> out;
  for (int i = 0; i < count; ++i) {
    DoubletSpec d;
    d.id = fmt::format("doublet{:03d}", i);
    d.airspeed = 45.0 + 30.0 * (i % 5) / 4.0;
    d.altitude = 1000.0 + 500.0 * (i % 3);
    d.amplitude = (i % 2 == 0 ? 1.0 : -1.0) * (1.5 + 0.5 * (i % 4)) * units::kDegree;
    d.pulse = 0.8 + 0.2 * (i % 3);
    d.duration = duration;
    out.push_back(d);
  }
  return out;
}

// Lateral-directional doublets: an aileron doublet then a rudder doublet (2-4 deg, both
// signs) at 45..75 m/s, no elevator input.
inline std::vector<DoubletSpec> lateral_doublet_campaign(int count, double duration) {
  std::vector<DoubletSpec> out = doublet_campaign(count, duration);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double sign = i % 2 == 0 ? 1.0 : -1.0;
    out[i].amplitude = 0.0;
    out[i].aileron_amplitude = sign * (3.0 + 0.5 * static_cast<double>(i % 3)) * units::kDegree;
    out[i].rudder_amplitude = -sign * (2.0 + 0.5 * static_cast<double>(i % 4)) * units::kDegree;
  }
  return out;
}

inline flight_data::Maneuver synthetic_doublet(const AeroDatabase& truth, const DoubletSpec& d,
                                               const NoiseSpec& noise, std::mt19937_64& rng) {
  namespace sim = simulator;
  const sim::AircraftSetup setup = doublet_setup();
  const sim::StraightTrim trim = sim::trim_straight(truth, setup, d.airspeed, d.altitude);
  if (!trim.converged) throw std::runtime_error("synthetic doublet: no trim: " + trim.status);
  const long n = std::lround(d.duration / d.dt) + 1;
  const std::vector<double> t = sim::regular_time_base(0.0, d.dt, n);
  // +amplitude over [start, start + pulse), -amplitude over the next pulse.
  const auto doublet = [&t, &d](double base, double amplitude, double start) {
    std::vector<double> v(t.size(), base);
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] >= start && t[k] < start + d.pulse) v[k] += amplitude;
      if (t[k] >= start + d.pulse && t[k] < start + 2 * d.pulse) v[k] -= amplitude;
    }
    return v;
  };
  const std::vector<double> de = doublet(trim.elevator, d.amplitude, d.start);
  const std::vector<double> da = doublet(0.0, d.aileron_amplitude, d.start);
  const std::vector<double> dr = doublet(0.0, d.rudder_amplitude, d.start + 4.0 * d.pulse);
  sim::AircraftInputs in{
      sim::PitchInputMode::elevator, sim::time_table("elevator", "rad", t, de),
      sim::time_table("aileron", "rad", t, da), sim::time_table("rudder", "rad", t, dr),
      sim::time_table("thrust_coefficient", "1", {0.0}, {trim.thrust_coefficient})};
  const sim::AircraftModel model(truth, setup, std::move(in));
  const sim::AircraftState<double> x0 = model.steady_state(trim.body, trim.elevator);
  const sim::SimulationHistory<double> h = sim::simulate(model, x0, std::span<const double>(t));
  std::normal_distribution<double> normal;
  const auto noisy = [&](sim::OutputChannel c, double sd, double scale = 1.0) {
    std::vector<double> v = h.channel(c);
    for (double& x : v) x = scale * x + sd * normal(rng);
    return v;
  };
  const auto ch = [](std::string name, const char* unit, std::vector<double> v) {
    return flight_data::Channel{std::move(name), units::parse(unit), std::move(v)};
  };
  flight_data::Metadata md;
  md.maneuver_id = d.id;
  md.configuration.flap_rad = 0.0;
  md.configuration.thrust_coefficient = trim.thrust_coefficient;
  md.configuration.ice = IceState::clean;
  md.mass_properties = flight_data::MassProperties{setup.mass.mass, setup.mass.ixx, setup.mass.iyy,
                                                   setup.mass.izz,  setup.mass.ixz, std::nullopt};
  std::vector<flight_data::Channel> channels;
  channels.push_back(ch("t", "s", t));
  channels.push_back(ch("V", "m/s", noisy(sim::OutputChannel::airspeed, noise.airspeed)));
  channels.push_back(ch("alpha", "rad", noisy(sim::OutputChannel::alpha, noise.alpha)));
  channels.push_back(ch("q", "rad/s", noisy(sim::OutputChannel::q, noise.q)));
  channels.push_back(ch("theta", "rad", noisy(sim::OutputChannel::theta, noise.theta)));
  channels.push_back(
      ch("az", "m/s2", noisy(sim::OutputChannel::nz, noise.az, -units::kStandardGravity)));
  channels.push_back(ch("elevator", "rad", de));
  channels.push_back(ch("alt", "m", h.channel(sim::OutputChannel::altitude)));
  // The lateral channels (noise-free unless NoiseSpec gives them) and ax.
  const double g = units::kStandardGravity;
  const auto lateral = [&](sim::OutputChannel c, double sd) {
    return sd > 0.0 ? noisy(c, sd) : h.channel(c);
  };
  channels.push_back(ch("beta", "rad", lateral(sim::OutputChannel::beta, noise.beta)));
  channels.push_back(ch("p", "rad/s", lateral(sim::OutputChannel::p, noise.p)));
  channels.push_back(ch("r", "rad/s", lateral(sim::OutputChannel::r, noise.r)));
  channels.push_back(ch("phi", "rad", lateral(sim::OutputChannel::phi, noise.phi)));
  channels.push_back(ch("ax", "m/s2", noisy(sim::OutputChannel::nx, 0.0, g)));
  channels.push_back(ch("ay", "m/s2", noisy(sim::OutputChannel::ny, noise.ay, g)));
  channels.push_back(ch("aileron", "rad", da));
  channels.push_back(ch("rudder", "rad", dr));
  return flight_data::Maneuver(std::move(md), std::move(channels));
}

// The maneuver as a flight-data CSV (SI columns, metadata lines the reader knows).
inline void write_maneuver_csv(const std::string& path, const flight_data::Maneuver& m) {
  std::ofstream f(path);
  const auto& md = m.metadata();
  f << "# maneuver: " << md.maneuver_id << "\n";
  f << fmt::format("# CT_1: {:.17g}\n# te_flap_rad: 0\n# ice: clean\n",
                   *md.configuration.thrust_coefficient);
  const auto& mp = *md.mass_properties;
  f << fmt::format(
      "# mass_kg: {:.17g}\n# Ixx_kg-m2: {:.17g}\n# Iyy_kg-m2: {:.17g}\n# Izz_kg-m2: {:.17g}\n# "
      "Ixz_kg-m2: {:.17g}\n",
      mp.mass_kg, mp.ixx_kg_m2, mp.iyy_kg_m2, mp.izz_kg_m2, mp.ixz_kg_m2);
  const auto& chs = m.channels();
  for (std::size_t i = 0; i < chs.size(); ++i)
    f << (i ? "," : "") << chs[i].name << "_" << chs[i].unit.si_text();
  f << "\n";
  for (std::size_t k = 0; k < m.samples(); ++k) {
    for (std::size_t i = 0; i < chs.size(); ++i)
      f << (i ? "," : "") << fmt::format("{:.17g}", chs[i].si[k]);
    f << "\n";
  }
}

}  // namespace tailsim::test

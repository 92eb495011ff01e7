#include "synthetic/campaign_generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <utility>

#include "aircraft/twin_otter.h"
#include "core/atmosphere.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/units.h"
#include "estimation/force_moment_coefficients.h"
#include "simulator/aircraft_model.h"
#include "simulator/batch.h"
#include "simulator/simulation.h"
#include "simulator/trim.h"
#include "synthetic/reference_trainer.h"
#include "synthetic/reference_twin_otter.h"

namespace tailsim::synthetic {
namespace {

constexpr const char* kTwinOtterLabel = "DHC-6 Twin Otter (SYNTHETIC)";

using flight_data::Channel;
using flight_data::Maneuver;
using flight_data::Metadata;

// White-noise standard deviations of the sensors, SI (docs/campaign.md).
struct SensorNoise {
  double airspeed = 0.1;                      // m/s
  double flow_angle = 0.05 * units::kDegree;  // alpha, beta
  double rate = 0.05 * units::kDegree;        // p, q, r
  double attitude = 0.05 * units::kDegree;    // phi, theta
  double heading = 0.1 * units::kDegree;      // psi
  double acceleration = 0.01;                 // m/s^2
  double surface = 0.02 * units::kDegree;     // elevator, aileron, rudder
  double altitude = 0.5;                      // m
};

// Turbulence as equivalent surface disturbances: first-order Gauss-Markov processes
// (the Dryden spectrum's first-order form) with standard deviation sigma and correlation
// time tau, driving the simulation but absent from the recorded surfaces.
// Light: 0.05 deg on the elevator (0.1 deg made the unrecorded pitch disturbance carry
// theta, the integral of q, to Theil U 0.11 on some replays through the truth itself).
struct Turbulence {
  double tau_s = 1.0;
  double elevator = 0.05 * units::kDegree;
  double aileron = 0.1 * units::kDegree;
  double rudder = 0.1 * units::kDegree;
};

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Standard normal from the engine's raw 64-bit output (Box-Muller): independent of the
// standard library's distribution algorithms.
double normal(std::mt19937_64& engine) {
  const double u1 = (static_cast<double>(engine() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
  const double u2 = static_cast<double>(engine() >> 11) * 0x1.0p-53;          // [0, 1)
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Pulse levels of a shape: widths in units of dt, alternating sign, starting positive.
std::vector<int> pulse_widths(InputShape s) {
  switch (s) {
    case InputShape::doublet: return {1, 1};
    case InputShape::two_one_one: return {2, 1, 1};
    case InputShape::three_two_one_one: return {3, 2, 1, 1};
  }
  return {};
}

const char* shape_tag(InputShape s) {
  switch (s) {
    case InputShape::doublet: return "dbl";
    case InputShape::two_one_one: return "211";
    case InputShape::three_two_one_one: return "3211";
  }
  return "";
}

// The input at time t: pulses of `shape` starting at t0, unit width dt, amplitude a (rad),
// each level reached by a linear ramp of 0.1 s (an actuator-like edge).
double input_value(InputShape shape, double t0, double dt, double a, double t) {
  constexpr double ramp = 0.1;
  // Piecewise-constant target levels with edges at t0 + k dt; the value is the ramped
  // level: the sum of ramps of each jump.
  double value = 0.0, edge = t0, level = 0.0, sign = 1.0;
  std::vector<std::pair<double, double>> jumps;  // (time, jump)
  for (const int w : pulse_widths(shape)) {
    jumps.emplace_back(edge, sign * a - level);
    level = sign * a;
    edge += w * dt;
    sign = -sign;
  }
  jumps.emplace_back(edge, -level);
  for (const auto& [te, jump] : jumps) {
    const double f = std::clamp((t - te) / ramp, 0.0, 1.0);
    value += jump * f;
  }
  return value;
}

// Unit widths (s) and amplitudes. Elevator: the 3-2-1-1's 0.5 s puts its band at the short
// period (about 0.5 Hz), the shorter shapes use wider pulses; amplitudes scale with 1/V^2
// (capped at twice the 120-kt value) so that the alpha excursion is similar at every speed.
// Aileron: amplitude with 1/V (the steady roll rate goes with V da), within 3..6 deg.
// Rudder: 4 deg at every speed (the steady sideslip per rudder does not depend on V).
double elevator_width(InputShape s) {
  return s == InputShape::three_two_one_one ? 0.5 : s == InputShape::two_one_one ? 0.6 : 0.8;
}
double elevator_amplitude(InputShape s, double kcas_kt) {
  const double scale = std::min(2.0, (120.0 / kcas_kt) * (120.0 / kcas_kt));
  const double base = s == InputShape::three_two_one_one ? 2.0
                      : s == InputShape::two_one_one     ? 2.5
                                                         : 3.0;
  return base * scale * units::kDegree;
}
double aileron_width(InputShape s) {
  return s == InputShape::three_two_one_one ? 0.7 : s == InputShape::two_one_one ? 0.9 : 1.0;
}
double aileron_amplitude(double kcas_kt) {
  return std::clamp(4.5 * 120.0 / kcas_kt, 3.0, 6.0) * units::kDegree;
}
double rudder_width(InputShape s) {
  return s == InputShape::three_two_one_one ? 0.8 : s == InputShape::two_one_one ? 1.0 : 1.2;
}
constexpr double kRudderAmplitude = 4.0 * units::kDegree;

// Gaps of the schedule (s): quiet lead-in, settling after each axis's input, tail.
constexpr double kLeadIn = 1.5;
constexpr double kAfterElevator = 3.0;
constexpr double kAfterAileron = 2.5;
constexpr double kTail = 3.0;

std::string number(double v) { return fmt::format("{:.17g}", v); }

// "f10_ct007_clean_cmb_e3211_a211_rdbl_90kt": configuration, axis, inputs, speed.
std::string maneuver_id(const ManeuverPlan& m) {
  const std::string config =
      fmt::format("f{:02.0f}_ct{:03.0f}_{}", m.flap_deg, m.thrust_coefficient * 100.0,
                  m.ice == IceState::clean ? "clean" : "iced");
  std::string inputs;
  if (m.elevator) inputs.append("_e").append(shape_tag(*m.elevator));
  if (m.aileron) inputs.append("_a").append(shape_tag(*m.aileron));
  if (m.rudder) inputs.append("_r").append(shape_tag(*m.rudder));
  const char* axis = m.axis == ManeuverAxis::longitudinal ? "lon"
                     : m.axis == ManeuverAxis::lateral    ? "lat"
                                                          : "cmb";
  return fmt::format("{}_{}{}_{:.0f}kt", config, axis, inputs, m.kcas_kt);
}

Channel make_channel(const char* name, const char* unit, std::vector<double> si) {
  return Channel{name, units::parse(unit), std::move(si)};
}

}  // namespace

const char* to_string(ManeuverAxis axis) {
  switch (axis) {
    case ManeuverAxis::longitudinal: return "longitudinal";
    case ManeuverAxis::lateral: return "lateral";
    case ManeuverAxis::combined: return "combined";
  }
  return "";
}

double InputTiming::end_s() const {
  int units_total = 0;
  for (const int w : pulse_widths(shape)) units_total += w;
  return start_s + units_total * dt_s;
}

ManeuverSchedule maneuver_schedule(const ManeuverPlan& plan) {
  ManeuverSchedule s;
  double t = kLeadIn, last = kLeadIn;
  if (plan.elevator) {
    s.elevator = InputTiming{*plan.elevator, t, elevator_width(*plan.elevator),
                             elevator_amplitude(*plan.elevator, plan.kcas_kt)};
    last = s.elevator->end_s();
    t = last + kAfterElevator;
  }
  if (plan.aileron) {
    s.aileron = InputTiming{*plan.aileron, t, aileron_width(*plan.aileron),
                            aileron_amplitude(plan.kcas_kt)};
    last = s.aileron->end_s();
    t = last + kAfterAileron;
  }
  if (plan.rudder) {
    s.rudder = InputTiming{*plan.rudder, t, rudder_width(*plan.rudder), kRudderAmplitude};
    last = s.rudder->end_s();
  }
  // Whole seconds; an elevator-only record keeps 7 s of response (short period, the
  // phugoid's start).
  s.duration_s = std::ceil(last + (plan.axis == ManeuverAxis::longitudinal ? 7.0 : kTail));
  return s;
}

const char* to_string(InputShape shape) {
  switch (shape) {
    case InputShape::doublet: return "doublet";
    case InputShape::two_one_one: return "2-1-1";
    case InputShape::three_two_one_one: return "3-2-1-1";
  }
  return "";
}

SensorBiases campaign_biases() { return {}; }

std::vector<ManeuverPlan> reference_campaign_plan() {
  constexpr std::array<InputShape, 3> shapes{InputShape::doublet, InputShape::two_one_one,
                                             InputShape::three_two_one_one};
  const auto shape = [&](std::size_t k) { return shapes[k % 3]; };
  struct FlapSpeeds {
    double flap;
    std::array<double, 5> estimation;  // KCAS, high cruise down to about 1.25-1.3 Vs
    double validation, iced;
  };
  // Vs (CLmax 1.60 / 1.95 / 2.20, 10,000 lb) = 66 / 60 / 56.5 KCAS. Each estimation speed
  // puts the trim alpha near the centre of a standard 2-deg alpha bin (about -1, 0, 2, 4,
  // 6.5 deg; docs/campaign.md), so that the lateral inputs cover five bins; the elevator
  // inputs sweep +-2..3 deg about each trim. The lowest speed (1.2-1.27 Vs) trims above
  // 6 deg so that the top bin's mean alpha passes the 6-deg breakpoint. Flaps 10 and 20
  // stay below the speeds where the clean tail's negative-alpha limit flattens the trim
  // elevator (about 118 / 97 KCAS). Validation speeds trim near 2 deg, inside every
  // configuration's fitted range with their excursions.
  const std::array<FlapSpeeds, 3> flaps{{{0.0, {160.0, 130.0, 110.0, 96.0, 84.0}, 105.0, 110.0},
                                         {10.0, {115.0, 101.0, 90.0, 82.0, 74.0}, 88.0, 92.0},
                                         {20.0, {94.0, 87.0, 80.0, 75.0, 68.0}, 78.0, 80.0}}};
  std::vector<ManeuverPlan> plan;
  std::size_t f = 0;
  for (const FlapSpeeds& fs : flaps) {
    std::size_t c = 0;
    for (const double ct : {0.0, 0.07, 0.14}) {
      ManeuverPlan base;
      base.flap_deg = fs.flap;
      base.thrust_coefficient = ct;
      const auto add = [&](ManeuverPlan m) {
        m.id = maneuver_id(m);
        plan.push_back(std::move(m));
      };
      // Clean, estimation: one combined maneuver per speed, shapes rotating so that
      // every axis sees every shape at every flap and CT.
      for (std::size_t j = 0; j < fs.estimation.size(); ++j) {
        ManeuverPlan m = base;
        m.axis = ManeuverAxis::combined;
        m.kcas_kt = fs.estimation[j];
        m.elevator = shape(j + c + 2);
        m.aileron = shape(j + c + 1);
        m.rudder = shape(j + c);
        add(m);
      }
      // Clean, held out: a longitudinal maneuver at a speed between two estimation
      // speeds, and at CT 0.07 also a lateral-directional one.
      {
        ManeuverPlan m = base;
        m.axis = ManeuverAxis::longitudinal;
        m.kcas_kt = fs.validation;
        m.elevator = shape(c + f + 2);
        m.validation = true;
        add(m);
        if (c == 1) {
          m.axis = ManeuverAxis::lateral;
          m.elevator.reset();
          m.aileron = shape(f + 1);
          m.rudder = shape(f + 2);
          add(m);
        }
      }
      // Iced tail (not used by the clean estimation): longitudinal at CT 0 and 0.14,
      // lateral-directional at CT 0.07.
      {
        ManeuverPlan m = base;
        m.ice = IceState::iced;
        m.kcas_kt = fs.iced;
        m.validation = true;
        if (c == 1) {
          m.axis = ManeuverAxis::lateral;
          m.aileron = shape(f + 2);
          m.rudder = shape(f);
        } else {
          m.axis = ManeuverAxis::longitudinal;
          m.elevator = shape(f + c / 2 + 1);
        }
        add(m);
      }
      ++c;
    }
    ++f;
  }
  return plan;
}

std::vector<ManeuverPlan> trainer_campaign_plan() {
  constexpr std::array<InputShape, 3> shapes{InputShape::doublet, InputShape::two_one_one,
                                             InputShape::three_two_one_one};
  const auto shape = [&](std::size_t k) { return shapes[k % 3]; };
  struct FlapSpeeds {
    double flap;
    std::array<double, 5> estimation;  // KCAS, cruise down to about 1.25 Vs
    double validation, iced;
  };
  // Vs (CLmax 1.45 / 1.85, 2,200 lb, 5,000 ft) = 51 / 45 KCAS. As in the Twin Otter's plan,
  // each estimation speed puts the trim alpha near the centre of a standard 2-deg alpha bin
  // (about -1, 0, 2, 4, 6.5 deg; docs/campaign.md) and the lowest trims above 6 deg;
  // validation speeds trim near 1 deg (between two estimation speeds), iced ones a little
  // faster.
  const std::array<FlapSpeeds, 2> flaps{{{0.0, {123.0, 107.0, 88.0, 76.0, 64.0}, 95.0, 100.0},
                                         {20.0, {80.0, 75.0, 68.0, 62.0, 57.0}, 70.0, 72.0}}};
  std::vector<ManeuverPlan> plan;
  const auto add = [&](ManeuverPlan m) {
    m.id = maneuver_id(m);
    plan.push_back(std::move(m));
  };
  std::size_t f = 0;
  for (const FlapSpeeds& fs : flaps) {
    std::size_t c = 0;
    for (const double ct : {0.0, 0.12}) {
      ManeuverPlan base;
      base.flap_deg = fs.flap;
      base.thrust_coefficient = ct;
      for (std::size_t j = 0; j < fs.estimation.size(); ++j) {
        ManeuverPlan m = base;
        m.axis = ManeuverAxis::combined;
        m.kcas_kt = fs.estimation[j];
        m.elevator = shape(j + c + 2);
        m.aileron = shape(j + c + 1);
        m.rudder = shape(j + c);
        add(m);
      }
      ManeuverPlan v = base;
      v.axis = ManeuverAxis::longitudinal;
      v.kcas_kt = fs.validation;
      v.elevator = shape(c + f + 2);
      v.validation = true;
      add(v);
      if (f == 0 && c == 1) {
        v.axis = ManeuverAxis::lateral;
        v.elevator.reset();
        v.aileron = shape(f + 1);
        v.rudder = shape(f + 2);
        add(v);
      }
      if (c == 0) {
        ManeuverPlan m = base;
        m.ice = IceState::iced;
        m.kcas_kt = fs.iced;
        m.validation = true;
        m.axis = ManeuverAxis::longitudinal;
        m.elevator = shape(f + 1);
        add(m);
      }
      ++c;
    }
    ++f;
  }
  return plan;
}

namespace {

namespace sim = simulator;

// The trim the maneuver starts from: at the plan's speed, configuration and CT, level.
sim::TrimResult trim_for(const AeroDatabase& truth, const sim::AircraftSetup& setup,
                         const ManeuverPlan& plan, const CampaignOptions& options) {
  sim::TrimRequest request;
  request.airspeed = plan.kcas_kt * units::kKnot;
  request.calibrated = true;
  request.altitude = options.altitude_m;
  request.thrust_coefficient = plan.thrust_coefficient;
  const sim::TrimResult trim = sim::trim(truth, setup, request);
  if (!trim.trimmed()) {
    throw InputError({.channel = plan.id},
                     "campaign maneuver " + plan.id + ": no trim: " + trim.message,
                     "change the maneuver's speed or configuration in the campaign plan");
  }
  return trim;
}

struct Surfaces {
  std::vector<double> elevator, aileron, rudder;  ///< rad
};

// Commanded surfaces (what the recorder sees, before noise): the trim plus the inputs.
Surfaces commanded_surfaces(const ManeuverSchedule& schedule, const sim::TrimResult& trim,
                            const std::vector<double>& time) {
  const std::size_t n = time.size();
  Surfaces s{std::vector<double>(n, trim.elevator), std::vector<double>(n, trim.aileron),
             std::vector<double>(n, trim.rudder)};
  const auto add_input = [&](const std::optional<InputTiming>& in, std::vector<double>& v) {
    if (!in) return;
    for (std::size_t i = 0; i < n; ++i)
      v[i] += input_value(in->shape, in->start_s, in->dt_s, in->amplitude_rad, time[i]);
  };
  add_input(schedule.elevator, s.elevator);
  add_input(schedule.aileron, s.aileron);
  add_input(schedule.rudder, s.rudder);
  return s;
}

// Driving surfaces: the commanded ones plus turbulence (first-order Gauss-Markov,
// Turbulence's time constant and strengths) when the options ask for it.
Surfaces driving_surfaces(Surfaces s, const CampaignOptions& options, double dt,
                          std::mt19937_64& engine) {
  if (!options.turbulence) return s;
  const Turbulence turb;
  const double a = std::exp(-dt / turb.tau_s), b = std::sqrt(1.0 - a * a);
  double xe = turb.elevator * normal(engine), xa = turb.aileron * normal(engine),
         xr = turb.rudder * normal(engine);
  for (std::size_t i = 0; i < s.elevator.size(); ++i) {
    s.elevator[i] += xe;
    s.aileron[i] += xa;
    s.rudder[i] += xr;
    xe = a * xe + b * turb.elevator * normal(engine);
    xa = a * xa + b * turb.aileron * normal(engine);
    xr = a * xr + b * turb.rudder * normal(engine);
  }
  return s;
}

// The truth flown from the trim's steady state; with turbulence the first driving surface
// differs slightly from the trim's, which is what a gust at t = 0 does.
sim::SimulationHistory<double> fly(const AeroDatabase& truth, const sim::AircraftSetup& setup,
                                   const sim::TrimResult& trim, const ManeuverPlan& plan,
                                   const std::vector<double>& time, const Surfaces& drive) {
  const sim::AircraftInputs inputs{
      sim::PitchInputMode::elevator, sim::time_table("pitch", "rad", time, drive.elevator),
      sim::time_table("aileron", "rad", time, drive.aileron),
      sim::time_table("rudder", "rad", time, drive.rudder),
      sim::time_table("thrust_coefficient", "1", {0.0}, {plan.thrust_coefficient})};
  const sim::AircraftModel model(truth, setup, inputs);
  const sim::AircraftState<double> x0 = model.steady_state(trim.body, trim.elevator);
  return sim::simulate(model, x0, time);
}

// The recorded channels (SI): the flown outputs with sensor biases and white noise, the
// commanded surfaces with noise, and the air data computed from measured V.
std::vector<Channel> measured_channels(const sim::SimulationHistory<double>& h,
                                       const Surfaces& commanded, double flap,
                                       const ManeuverPlan& plan, const CampaignOptions& options,
                                       std::mt19937_64& engine) {
  const double g = units::kStandardGravity;
  const std::size_t n = h.outputs.size();
  const SensorNoise noise;
  const SensorBiases bias = options.biases ? campaign_biases() : SensorBiases{0, 0, 0, 0, 0, 0};
  const double on = options.noise ? 1.0 : 0.0;
  const auto measured = [&](auto get, double b, double sigma) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = get(h.outputs[i]) + b + on * sigma * normal(engine);
    return v;
  };
  using O = sim::SimulationOutputs<double>;
  std::vector<double> V = measured([](const O& o) { return o.airspeed; }, 0.0, noise.airspeed);
  std::vector<double> alpha = measured([](const O& o) { return o.alpha; }, 0.0, noise.flow_angle);
  std::vector<double> beta = measured([](const O& o) { return o.beta; }, 0.0, noise.flow_angle);
  std::vector<double> p = measured([](const O& o) { return o.p; }, bias.p, noise.rate);
  std::vector<double> q = measured([](const O& o) { return o.q; }, bias.q, noise.rate);
  std::vector<double> r = measured([](const O& o) { return o.r; }, bias.r, noise.rate);
  std::vector<double> phi = measured([](const O& o) { return o.phi; }, 0.0, noise.attitude);
  std::vector<double> theta = measured([](const O& o) { return o.theta; }, 0.0, noise.attitude);
  std::vector<double> psi = measured([](const O& o) { return o.psi; }, 0.0, noise.heading);
  std::vector<double> ax =
      measured([g](const O& o) { return o.nx * g; }, bias.ax, noise.acceleration);
  std::vector<double> ay =
      measured([g](const O& o) { return o.ny * g; }, bias.ay, noise.acceleration);
  std::vector<double> az =
      measured([g](const O& o) { return -o.nz * g; }, bias.az, noise.acceleration);
  std::vector<double> alt = measured([](const O& o) { return o.altitude; }, 0.0, noise.altitude);
  const auto surface = [&](const std::vector<double>& s) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = s[i] + on * noise.surface * normal(engine);
    return v;
  };
  std::vector<double> de_m = surface(commanded.elevator), da_m = surface(commanded.aileron),
                      dr_m = surface(commanded.rudder);
  std::vector<double> rho(n), qbar(n);
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = standard_atmosphere(h.outputs[i].altitude).density_kg_m3;
    qbar[i] = 0.5 * rho[i] * V[i] * V[i];  // the air-data computer's, from measured V
  }

  std::vector<Channel> channels;
  channels.push_back(make_channel("t", "s", h.time));
  channels.push_back(make_channel("V", "ft/s", std::move(V)));
  channels.push_back(make_channel("alpha", "deg", std::move(alpha)));
  channels.push_back(make_channel("beta", "deg", std::move(beta)));
  channels.push_back(make_channel("p", "deg/s", std::move(p)));
  channels.push_back(make_channel("q", "deg/s", std::move(q)));
  channels.push_back(make_channel("r", "deg/s", std::move(r)));
  channels.push_back(make_channel("phi", "deg", std::move(phi)));
  channels.push_back(make_channel("theta", "deg", std::move(theta)));
  channels.push_back(make_channel("psi", "deg", std::move(psi)));
  channels.push_back(make_channel("ax", "g", std::move(ax)));
  channels.push_back(make_channel("ay", "g", std::move(ay)));
  channels.push_back(make_channel("az", "g", std::move(az)));
  channels.push_back(make_channel("elevator", "deg", std::move(de_m)));
  channels.push_back(make_channel("aileron", "deg", std::move(da_m)));
  channels.push_back(make_channel("rudder", "deg", std::move(dr_m)));
  channels.push_back(make_channel("te_flap", "deg", std::vector<double>(n, flap)));
  channels.push_back(make_channel("alt", "ft", std::move(alt)));
  channels.push_back(make_channel("qbar", "lbf/ft2", std::move(qbar)));
  channels.push_back(make_channel("rho", "slug/ft3", std::move(rho)));
  channels.push_back(make_channel("CT", "1", std::vector<double>(n, plan.thrust_coefficient)));
  return channels;
}

Metadata maneuver_metadata(const AeroDatabase& truth, const std::string& aircraft_label,
                           const ManeuverPlan& plan, const sim::AircraftSetup& setup,
                           const CampaignOptions& options) {
  Metadata md;
  md.source_file = plan.id + ".csv";
  md.aircraft = aircraft_label;
  md.maneuver_id = plan.id;
  md.test_date = "synthetic";
  std::string input_list;
  for (const auto& [shape, surface] :
       {std::pair{plan.elevator, "elevator"}, {plan.aileron, "aileron"}, {plan.rudder, "rudder"}}) {
    if (!shape) continue;
    if (!input_list.empty()) input_list.append(", then ");
    input_list.append(to_string(*shape)).append(" ").append(surface);
  }
  md.description = fmt::format(
      "synthetic {} maneuver: {} at {:.0f} KCAS, flaps {:.0f} deg, CT {:.2f}, {} tail",
      plan.axis == ManeuverAxis::longitudinal ? "longitudinal"
      : plan.axis == ManeuverAxis::lateral    ? "lateral-directional"
                                              : "combined (longitudinal, lateral-directional)",
      input_list, plan.kcas_kt, plan.flap_deg, plan.thrust_coefficient,
      plan.ice == IceState::clean ? "clean" : "iced");
  md.configuration.flap_rad = setup.flap;
  md.configuration.thrust_coefficient = plan.thrust_coefficient;
  md.configuration.ice = plan.ice;
  md.mass_properties = flight_data::MassProperties{setup.mass.mass, setup.mass.ixx, setup.mass.iyy,
                                                   setup.mass.izz,  setup.mass.ixz, std::nullopt};
  const WingGeometry& wing = truth.wing();
  md.reference_geometry = flight_data::ReferenceGeometry{wing.area, wing.span, wing.chord};
  md.other = {{"synthetic", "true"},
              {"generator", "tailsim_generate_campaign"},
              {"seed", std::to_string(options.seed)},
              {"truth_database", truth.identity().name},
              {"split", plan.validation ? "validation" : "estimation"},
              {"axis", to_string(plan.axis)},
              {"trim_kcas_kt", fmt::format("{:g}", plan.kcas_kt)},
              {"noise", options.noise ? "true" : "false"},
              {"biases", options.biases ? "true" : "false"},
              {"turbulence", options.turbulence ? "true" : "false"}};
  return md;
}

}  // namespace

Maneuver generate_maneuver(const AeroDatabase& truth, const aircraft::AircraftDefinition& aircraft,
                           const std::string& aircraft_label, const ManeuverPlan& plan,
                           std::size_t index, const CampaignOptions& options) {
  sim::AircraftSetup setup;
  setup.flap = plan.flap_deg * units::kDegree;
  setup.ice = plan.ice;
  setup.mass = aircraft.analysis_mass();
  setup.circuit = aircraft.circuit;
  setup.pilot = aircraft.pilot;
  const sim::TrimResult trim = trim_for(truth, setup, plan, options);

  const double dt = 1.0 / options.sample_rate_hz;
  const ManeuverSchedule schedule = maneuver_schedule(plan);
  const std::vector<double> time =
      sim::regular_time_base(0.0, dt, std::lround(schedule.duration_s / dt));
  // One random stream per maneuver, drawn in this order: turbulence, sensors, surfaces.
  std::mt19937_64 engine(splitmix64(options.seed ^ splitmix64(index)));
  const Surfaces commanded = commanded_surfaces(schedule, trim, time);
  const sim::SimulationHistory<double> h =
      fly(truth, setup, trim, plan, time, driving_surfaces(commanded, options, dt, engine));
  std::vector<Channel> channels =
      measured_channels(h, commanded, setup.flap, plan, options, engine);
  Metadata md = maneuver_metadata(truth, aircraft_label, plan, setup, options);

  // The coefficient columns as an analyst computes them from the measurements (the
  // SIDPAC files' CX..Cn): tailsim's own conditioning, rates differentiated after
  // smoothing; biases are not removed (tailsim check estimates them).
  const estimation::ForceMomentCoefficients c =
      estimation::force_moment_coefficients(Maneuver(md, channels));
  channels.push_back(make_channel("CX", "1", c.CX));
  channels.push_back(make_channel("CY", "1", c.CY));
  channels.push_back(make_channel("CZ", "1", c.CZ));
  channels.push_back(make_channel("Cl", "1", c.Cl));
  channels.push_back(make_channel("Cm", "1", c.Cm));
  channels.push_back(make_channel("Cn", "1", c.Cn));
  return Maneuver(std::move(md), std::move(channels));
}

Maneuver generate_maneuver(const AeroDatabase& truth, const ManeuverPlan& plan, std::size_t index,
                           const CampaignOptions& options) {
  return generate_maneuver(truth, aircraft::twin_otter(), kTwinOtterLabel, plan, index, options);
}

void write_maneuver_csv(const std::filesystem::path& path, const Maneuver& m) {
  const Metadata& md = m.metadata();
  std::string text;
  text += "# schema: tailsim flight-data CSV (docs/data-formats.md); SYNTHETIC data\n";
  text += fmt::format("# aircraft: {}\n# maneuver: {}\n# test_date: {}\n# description: {}\n",
                      md.aircraft, md.maneuver_id, md.test_date, md.description);
  text += fmt::format("# ice: {}\n", flight_data::to_string(md.configuration.ice));
  for (const auto& [key, value] : md.other) text += fmt::format("# {}: {}\n", key, value);
  if (md.mass_properties) {
    const auto& mp = *md.mass_properties;
    text += fmt::format(
        "# mass_kg: {}\n# Ixx_kg-m2: {}\n# Iyy_kg-m2: {}\n# Izz_kg-m2: {}\n"
        "# Ixz_kg-m2: {}\n",
        number(mp.mass_kg), number(mp.ixx_kg_m2), number(mp.iyy_kg_m2), number(mp.izz_kg_m2),
        number(mp.ixz_kg_m2));
  }
  if (md.reference_geometry) {
    const auto& rg = *md.reference_geometry;
    text += fmt::format("# S_m2: {}\n# b_m: {}\n# cbar_m: {}\n", number(rg.area_m2),
                        number(rg.span_m), number(rg.chord_m));
  }
  std::vector<std::vector<double>> columns;
  for (std::size_t j = 0; j < m.channels().size(); ++j) {
    const Channel& c = m.channels()[j];
    text += fmt::format("{}{}_{}", j ? "," : "", c.name, c.unit.text);
    columns.push_back(c.in_source_unit());
  }
  text += '\n';
  for (std::size_t i = 0; i < m.samples(); ++i) {
    for (std::size_t j = 0; j < columns.size(); ++j) {
      if (j) text += ',';
      text += fmt::format("{:.7g}", columns[j][i]);
    }
    text += '\n';
  }
  write_file_atomically(path, Publish::replace, [&](const std::filesystem::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
      throw InputError({.file = path.string()}, "cannot write the campaign file",
                       "check the disk space and permissions");
    }
  });
}

namespace {

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

// The bounds of the pipeline's truth recovery, in the tables' units: about twice the worst
// errors over seeds 3, 5, 7, 11 and 2026, near 10 % of each derivative's size. The pitch-rate
// derivatives are looser: equation error gives the q and alpha-dot effects together, and at
// the tested range's end breakpoints the few samples there hardly excite q (up to 13 per rad
// off on those seeds; docs/campaign.md).
constexpr const char* kRecoveryBounds =
    "\"wing_body/CX_wb\" = 0.01, \"wing_body/CZ_wb\" = 0.02, \"wing_body/Cm_wb\" = 0.03, "
    "\"wing_body/CZq_wb\" = 15.0, \"wing_body/Cmq_wb\" = 15.0, "
    "\"lateral/CY_beta\" = 0.02, \"lateral/CY_p\" = 0.05, \"lateral/CY_r\" = 0.05, "
    "\"lateral/CY_da\" = 0.02, \"lateral/CY_dr\" = 0.02, "
    "\"lateral/Cl_beta\" = 0.02, \"lateral/Cl_p\" = 0.06, \"lateral/Cl_r\" = 0.05, "
    "\"lateral/Cl_da\" = 0.02, \"lateral/Cl_dr\" = 0.01, "
    "\"lateral/Cn_beta\" = 0.01, \"lateral/Cn_p\" = 0.04, \"lateral/Cn_r\" = 0.03, "
    "\"lateral/Cn_da\" = 0.01, \"lateral/Cn_dr\" = 0.02";

// The trainer's bounds, the same rule as the Twin Otter's, scaled (docs/campaign.md): the
// force and moment tables and the lateral derivatives keep the Twin Otter's absolute bounds
// (the same sensors, noise and turbulence on coefficients of the same size); the pitch-rate
// derivatives scale with the size of the trainer's (Cmq -12.4 against -34.2: 15 x 0.36).
constexpr const char* kTrainerRecoveryBounds =
    "\"wing_body/CX_wb\" = 0.01, \"wing_body/CZ_wb\" = 0.02, \"wing_body/Cm_wb\" = 0.03, "
    "\"wing_body/CZq_wb\" = 5.5, \"wing_body/Cmq_wb\" = 5.5, "
    "\"lateral/CY_beta\" = 0.02, \"lateral/CY_p\" = 0.05, \"lateral/CY_r\" = 0.05, "
    "\"lateral/CY_da\" = 0.02, \"lateral/CY_dr\" = 0.02, "
    "\"lateral/Cl_beta\" = 0.02, \"lateral/Cl_p\" = 0.06, \"lateral/Cl_r\" = 0.05, "
    "\"lateral/Cl_da\" = 0.02, \"lateral/Cl_dr\" = 0.01, "
    "\"lateral/Cn_beta\" = 0.01, \"lateral/Cn_p\" = 0.04, \"lateral/Cn_r\" = 0.03, "
    "\"lateral/Cn_da\" = 0.01, \"lateral/Cn_dr\" = 0.02";

// The real NASA maneuvers the pipeline estimates and replays, with their output-error models.
constexpr std::array<std::pair<const char*, const char*>, 6> kNasaManeuvers{{
    {"totter_f1_017_data.csv", "sidpac-lat"},
    {"totter_f1_014_data.csv", "sidpac-lat"},
    {"totter_demo_data.csv", "sidpac-lon"},
    {"totter_pred_data.csv", "sidpac-lon"},
    {"oe_lon_demo_data.csv", "sidpac-lon"},
    {"totter_9752ed20_data.csv", "sidpac-lon"},
}};

std::string campaign_toml(const CampaignDefinition& c, const std::vector<std::string>& files,
                          const CampaignOptions& o) {
  const AeroDatabase& truth = c.truth;
  const std::vector<ManeuverPlan>& plan = c.plan;
  const SensorNoise noise;
  const Turbulence turb;
  const SensorBiases b = campaign_biases();
  std::string t;
  t += fmt::format("# {} (docs/campaign.md). Generated by\n", c.title);
  t += "# tailsim_generate_campaign from the simulator and the truth database below; do not\n";
  t += "# edit: regenerate (a test checks the files are what the generator makes).\n\n";
  t += "[campaign]\n";
  t += fmt::format("name = {}\n", toml_string(c.name));
  t += fmt::format("description = {}\n", toml_string(c.description));
  t += "synthetic = true\n";
  t += "generator = \"tailsim_generate_campaign\"\n";
  t += fmt::format("seed = {}\n", o.seed);
  t += fmt::format("sample_rate_hz = {:g}\n", o.sample_rate_hz);
  t += fmt::format("altitude_m = {:g}\n", o.altitude_m);
  t += "format = \"csv\"\n\n";
  t += "[truth]\n";
  t += fmt::format("database = {}\n", toml_string(truth.identity().name));
  t += fmt::format("kind = {}\n", toml_string(std::string(to_string(truth.identity().kind))));
  t += fmt::format("source = {}\n", toml_string(c.truth_source));
  t += fmt::format("description = {}\n\n", toml_string(truth.identity().description));
  t += "[sensors]  # white-noise standard deviations\n";
  t += fmt::format("airspeed_m_s = {:g}\nalpha_beta_deg = {:g}\nrates_deg_s = {:g}\n",
                   noise.airspeed, noise.flow_angle / units::kDegree, noise.rate / units::kDegree);
  t += fmt::format("phi_theta_deg = {:g}\npsi_deg = {:g}\naccelerations_m_s2 = {:g}\n",
                   noise.attitude / units::kDegree, noise.heading / units::kDegree,
                   noise.acceleration);
  t += fmt::format("surfaces_deg = {:g}\naltitude_m = {:g}\n\n", noise.surface / units::kDegree,
                   noise.altitude);
  t += "[biases]  # constant, added to the measurements (measured = true + bias)\n";
  t += fmt::format("ax_m_s2 = {:g}\nay_m_s2 = {:g}\naz_m_s2 = {:g}\n", b.ax, b.ay, b.az);
  t += fmt::format("p_deg_s = {:.6g}\nq_deg_s = {:.6g}\nr_deg_s = {:.6g}\n\n", b.p / units::kDegree,
                   b.q / units::kDegree, b.r / units::kDegree);
  t += "[turbulence]  # equivalent-surface first-order Gauss-Markov disturbances, not recorded\n";
  t += fmt::format(
      "correlation_time_s = {:g}\nelevator_deg = {:g}\naileron_deg = {:g}\n"
      "rudder_deg = {:g}\n\n",
      turb.tau_s, turb.elevator / units::kDegree, turb.aileron / units::kDegree,
      turb.rudder / units::kDegree);
  t += "# Replay of every validation maneuver (issue 7: Theil U <= 0.10 on alpha, q, theta, nz).\n";
  t += "# A lateral maneuver hardly moves alpha, q, theta, nz (U of a near-constant small signal "
       "is\n";
  t += "# dominated by noise and biases), so its limits are on its own axis's channels. A "
       "combined\n";
  t += "# maneuver (axis = \"combined\", estimation only in this plan) would take both.\n";
  t += "[acceptance.longitudinal]\n";
  t += "theil_u_max = { alpha = 0.10, q = 0.10, theta = 0.10, az = 0.10 }\n";
  t += "[acceptance.lateral]\n";
  t += "theil_u_max = { beta = 0.15, p = 0.15, r = 0.15, phi = 0.15 }\n";
  t += "# Hiltner 1998 sec. 6.1: trim alpha within 0.2 deg, peak alpha within 0.5 deg and 0.1 s.\n";
  t += "[acceptance.peaks]\ntrim_alpha_deg = 0.2\npeak_alpha_deg = 0.5\npeak_time_s = 0.1\n";
  t += "# Truth recovery: max |candidate - truth| over the tested range, in the tables' units.\n";
  t += "[acceptance.truth_recovery]\nmax_abs = { ";
  t += c.recovery_bounds;
  t += " }\n\n";
  t += "# The pipeline (tailsim pipeline, docs/pipeline.md): the build campaign supplying "
       "geometry,\n";
  t += "# tail section data and build options (its totals are replaced by this campaign's\n";
  if (c.nasa.empty()) {
    t += "# estimates).\n";
  } else {
    t += "# estimates), and the real NASA maneuvers (never copied here) estimated by output "
         "error\n";
    t += "# and replayed when their folder, beside the checkout, exists.\n";
  }
  t += fmt::format("[pipeline]\nbuild = {}\n", toml_string(c.build));
  if (!c.nasa_folder.empty()) t += fmt::format("nasa_folder = {}\n", toml_string(c.nasa_folder));
  for (const auto& [file, model] : c.nasa)
    t += fmt::format("[[pipeline.nasa]]\nfile = \"{}\"\nmodel = \"{}\"\n", file, model);
  t += "\n";
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const ManeuverPlan& m = plan[i];
    t += "[[maneuver]]\n";
    t += fmt::format("id = {}\nfile = {}\n", toml_string(m.id), toml_string(files[i]));
    t += fmt::format("split = \"{}\"\n", m.validation ? "validation" : "estimation");
    t += fmt::format("axis = \"{}\"\n", to_string(m.axis));
    if (m.elevator) t += fmt::format("elevator_input = \"{}\"\n", to_string(*m.elevator));
    if (m.aileron) t += fmt::format("aileron_input = \"{}\"\n", to_string(*m.aileron));
    if (m.rudder) t += fmt::format("rudder_input = \"{}\"\n", to_string(*m.rudder));
    t += fmt::format("flap_deg = {:g}\nthrust_coefficient = {:g}\nice = \"{}\"\nkcas_kt = {:g}\n\n",
                     m.flap_deg, m.thrust_coefficient, m.ice == IceState::clean ? "clean" : "iced",
                     m.kcas_kt);
  }
  return t;
}

}  // namespace

CampaignDefinition twin_otter_campaign() {
  std::vector<std::pair<std::string, std::string>> nasa;
  for (const auto& [file, model] : kNasaManeuvers) nasa.emplace_back(file, model);
  return CampaignDefinition{
      .aircraft = aircraft::twin_otter(),
      .aircraft_label = kTwinOtterLabel,
      .truth = synthetic::reference_twin_otter(),
      .plan = reference_campaign_plan(),
      .title = "The SYNTHETIC reference flight-test campaign",
      .name = "twin-otter-reference-campaign",
      .description =
          "SYNTHETIC Twin Otter flight-test campaign: flaps 0/10/20 deg, CT 0/0.07/0.14, clean "
          "and iced tail, doublet, 2-1-1 and 3-2-1-1 inputs on every axis; estimation: clean "
          "combined (elevator, aileron, rudder in one record) maneuvers at five speeds per "
          "configuration; validation: held-out clean and iced-tail maneuvers",
      // The function's name when the campaign was first generated (now
      // synthetic::reference_twin_otter()); kept so that data/campaign/ regenerates byte for
      // byte.
      .truth_source = "database_builder::reference_twin_otter() (tailsim db show reference)",
      .recovery_bounds = kRecoveryBounds,
      .build = "../campaigns/twin_otter.toml",
      .nasa_folder = "../../../shared/data/nasa-twin-otter",
      .nasa = std::move(nasa)};
}

CampaignDefinition trainer_campaign() {
  return CampaignDefinition{
      .aircraft = synthetic::reference_trainer_aircraft(),
      .aircraft_label = "synthetic-trainer (SYNTHETIC single-engine trainer, not a real aircraft)",
      .truth = synthetic::reference_trainer(),
      .plan = trainer_campaign_plan(),
      .title = "The SYNTHETIC trainer's flight-test campaign, NOT A REAL AIRCRAFT",
      .name = "trainer-reference-campaign",
      .description =
          "SYNTHETIC flight-test campaign of the SYNTHETIC single-engine trainer (not a real "
          "aircraft): flaps 0/20 deg, CT 0/0.12, clean and iced tail, doublet, 2-1-1 and "
          "3-2-1-1 inputs on every axis; estimation: clean combined (elevator, aileron, rudder "
          "in one record) maneuvers at five speeds per configuration; validation: held-out "
          "clean and iced-tail maneuvers",
      .truth_source = "synthetic::reference_trainer() (the built-in --db reference-trainer)",
      .recovery_bounds = kTrainerRecoveryBounds,
      .build = "build.toml",
      .nasa_folder = {},
      .nasa = {}};
}

CampaignSummary generate_campaign(const CampaignDefinition& campaign,
                                  const std::filesystem::path& directory,
                                  const CampaignOptions& options, unsigned threads) {
  const std::vector<ManeuverPlan>& plan = campaign.plan;
  const std::vector<Maneuver> maneuvers = simulator::parallel_map(
      plan.size(),
      [&](std::size_t i) {
        return generate_maneuver(campaign.truth, campaign.aircraft, campaign.aircraft_label,
                                 plan[i], i, options);
      },
      threads);
  std::filesystem::create_directories(directory);
  CampaignSummary summary;
  for (const Maneuver& m : maneuvers) {
    const std::string file = m.metadata().maneuver_id + ".csv";
    write_maneuver_csv(directory / file, m);
    summary.bytes += std::filesystem::file_size(directory / file);
    summary.files.push_back(file);
  }
  const std::string toml = campaign_toml(campaign, summary.files, options);
  write_file_atomically(directory / "campaign.toml", Publish::replace,
                        [&](const std::filesystem::path& temp) {
                          std::ofstream out(temp, std::ios::binary);
                          out << toml;
                          out.close();
                          if (!out) {
                            throw InputError({.file = (directory / "campaign.toml").string()},
                                             "cannot write the campaign file",
                                             "check the disk space and permissions");
                          }
                        });
  summary.bytes += std::filesystem::file_size(directory / "campaign.toml");
  return summary;
}

CampaignSummary generate_campaign(const std::filesystem::path& directory,
                                  const CampaignOptions& options, unsigned threads) {
  return generate_campaign(twin_otter_campaign(), directory, options, threads);
}

}  // namespace tailsim::synthetic

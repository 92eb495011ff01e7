#include "simulator/pushover_run.h"

#include <cmath>
#include <stdexcept>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "simulator/pilot_gain.h"
#include "simulator/rk4.h"

namespace tailsim::simulator {
namespace {

constexpr double kDepartureNz = -2.0;
constexpr double kDepartureTheta = 75.0 * units::kDegree;

AircraftSetup setup_of(const PushoverRequest& r, IceState ice) {
  AircraftSetup s;
  s.flap = r.flap;
  s.ice = ice;
  s.mass = r.loadings.at(r.weight_lb);
  s.circuit = r.circuit;
  s.pilot = r.pilot;
  return s;
}

TrimResult level_trim(const AeroDatabase& db, const AircraftSetup& setup,
                      const PushoverRequest& r) {
  TrimRequest t;
  t.airspeed = r.calibrated_airspeed;
  t.calibrated = true;
  t.altitude = r.altitude;
  t.flight_path_angle = 0.0;
  return trim(db, setup, t);
}

AircraftInputs inputs(const TrimResult& trim, PitchInputMode mode, GriddedTable pitch) {
  return {mode, std::move(pitch), time_table("aileron", "rad", {0.0}, {0.0}),
          time_table("rudder", "rad", {0.0}, {0.0}),
          time_table("thrust_coefficient", "1", {0.0}, {trim.thrust_coefficient})};
}

// Why a sample has left the model, or empty.
std::string left_model(const SimulationOutputs<double>& o) {
  if (!std::isfinite(o.nz) || o.nz < kDepartureNz) return "nz below -2 g";
  if (std::abs(o.theta) > kDepartureTheta) return "|theta| above 75 deg";
  return {};
}

// RK4 steps of at most h_max from output time a to b (simulation.h substeps). False, with
// run.left_model and its reason set, when a table's or the atmosphere's range refused a
// state on the way.
bool advance(const AircraftModel& model, double a, double b, double h_max, AircraftState<double>& x,
             PushoverRun& run) {
  const auto rate = [&model](double t, const AircraftState<double>& y) {
    return model.derivative(t, y);
  };
  const long n = substeps(a, b, h_max);
  const double step = (b - a) / static_cast<double>(n);
  try {
    for (long k = 0; k < n; ++k) x = rk4_step(rate, a + static_cast<double>(k) * step, x, step);
    run.history.steps += n;
    return true;
  } catch (const NumericalError& e) {
    run.left_model_reason = e.what();
  }
  run.left_model = true;
  return false;
}

// The pilot-model run with event-driven command (the model's pitch table grows at events).
PushoverRun fly_pilot(const AeroDatabase& db, const PushoverRequest& r, const AircraftSetup& setup,
                      TrimResult trim, double kp) {
  PushoverRun run;
  run.trim = std::move(trim);
  run.pilot_gain = kp;
  PushoverCommand command(r.profile);
  AircraftSetup s = setup;
  s.pilot_gain = kp;
  AircraftModel model(db, s,
                      inputs(run.trim, PitchInputMode::load_factor,
                             time_table("load_factor", "1", command.times(), command.values())));
  AircraftState<double> x = model.steady_state(run.trim.body, run.trim.elevator);
  if (s.ice != IceState::clean) {
    // The pilot's stick force is G He_clean(alpha_t, delta_e,cmd): start the pilot at rest
    // on the command whose clean hinge moment is the iced trim's, so the run starts in
    // equilibrium (the pilot holds the force that trims the iced aircraft).
    const double command = clean_equivalent_command(db, s, run.trim);
    aircraft_model::Pilot::view(x) = PilotModel(s.pilot).at_rest(command, kp);
  }
  const double dt = 1.0 / r.output_rate_hz;
  const double h_max = model.time_step();
  SimulationHistory<double>& h = run.history;
  for (long i = 0;; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (i > 0) {
      if (!advance(model, static_cast<double>(i - 1) * dt, t, h_max, x, run)) break;
    }
    const SimulationOutputs<double> o = simulation_outputs(model, t, x);
    h.time.push_back(t);
    h.outputs.push_back(o);
    run.command.push_back(model.inputs().pitch(t));
    h.final_state = x;
    if (const std::string why = left_model(o); !why.empty()) {
      run.left_model = true;
      run.left_model_reason = why;
      break;
    }
    if (command.on_sample(t, o.theta, o.nz))
      model.set_pitch_input(time_table("load_factor", "1", command.times(), command.values()));
    if (t >= command.planned_end() - 1e-9) break;
  }
  run.events = command.events();
  return run;
}

// Open-loop replay of a pilot run's elevator or stick-force history on another trim.
PushoverRun replay_pilot_run(const AeroDatabase& db, const PushoverRequest& r,
                             const AircraftSetup& setup, TrimResult trim,
                             const PushoverRun& pilot) {
  PushoverRun run;
  run.trim = std::move(trim);
  run.pilot_gain = pilot.pilot_gain;
  run.events = pilot.events;
  const std::vector<double>& times = pilot.history.time;
  const AircraftModel probe(db, setup,
                            inputs(run.trim, PitchInputMode::elevator,
                                   time_table("elevator", "rad", {0.0}, {run.trim.elevator})),
                            TableHolding::whole);  // one evaluation
  const AircraftState<double> x0 = probe.steady_state(run.trim.body, run.trim.elevator);
  const bool stick = r.command == PushoverCommandMode::stick;
  const OutputChannel channel = stick ? OutputChannel::stick_force : OutputChannel::elevator;
  const std::vector<double> source = pilot.history.channel(channel);
  const double offset =
      (stick ? probe.evaluate(0.0, x0).stick_force : run.trim.elevator) - source[0];
  std::vector<double> values = source;
  for (double& v : values) v += offset;
  run.command = values;
  const AircraftModel model(
      db, setup,
      inputs(run.trim, stick ? PitchInputMode::stick_force : PitchInputMode::elevator,
             time_table(stick ? "stick_force" : "elevator", stick ? "N" : "rad", times, values)));
  // Stepped sample by sample so a run that leaves the model keeps its history so far.
  SimulationHistory<double>& h = run.history;
  AircraftState<double> x = x0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (i > 0) {
      if (!advance(model, times[i - 1], times[i], model.time_step(), x, run)) break;
    }
    const SimulationOutputs<double> o = simulation_outputs(model, times[i], x);
    h.time.push_back(times[i]);
    h.outputs.push_back(o);
    h.final_state = x;
    if (const std::string why = left_model(o); !why.empty()) {
      run.left_model = true;
      run.left_model_reason = why;
      break;
    }
  }
  run.command.resize(h.time.size());
  return run;
}

}  // namespace

// (pushover_run.h) The elevator command x with eta_clean Ch_clean(alpha_t, x) = eta_iced
// Ch_iced(alpha_t, delta_e) at the trim, by bisection over the elevator's travel (Ch falls with
// delta_e); the nearer stop when no x in the travel matches.
double clean_equivalent_command(const AeroDatabase& db, const AircraftSetup& s,
                                const TrimResult& trim) {
  const TailTables& clean = db.tail(IceState::clean);
  const TailTables& own = db.tail(s.ice);
  const double ct = trim.thrust_coefficient;
  const double target = own.eta(s.flap, ct) * own.hinge_moment(trim.alpha_tail, trim.elevator);
  const auto f = [&](double de) {
    return clean.eta(s.flap, ct) * clean.hinge_moment(trim.alpha_tail, de) - target;
  };
  double lo = s.circuit.elevator_min, hi = s.circuit.elevator_max;
  if (f(lo) <= 0.0) return lo;
  if (f(hi) >= 0.0) return hi;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

PushoverRun run_pushover(const AeroDatabase& db, const PushoverRequest& r) {
  const AircraftSetup clean_setup = setup_of(r, IceState::clean);
  const AircraftSetup setup = setup_of(r, r.ice);
  const TrimResult clean_trim = level_trim(db, clean_setup, r);
  TrimResult own_trim = r.ice == IceState::clean ? clean_trim : level_trim(db, setup, r);
  if (!own_trim.trimmed() || !clean_trim.trimmed()) {
    PushoverRun run;
    run.trim = own_trim.trimmed() ? clean_trim : own_trim;
    return run;
  }
  // Kp of the clean tail at the clean trim (frozen for ice, seed §6.5).
  const double kp = pilot_gain(db, clean_setup, clean_trim.body, clean_trim.elevator,
                               clean_trim.thrust_coefficient);
  if (r.command == PushoverCommandMode::pilot)
    return fly_pilot(db, r, setup, std::move(own_trim), kp);
  const PushoverRun clean_pilot = fly_pilot(db, r, clean_setup, clean_trim, kp);
  return replay_pilot_run(db, r, setup, std::move(own_trim), clean_pilot);
}

}  // namespace tailsim::simulator

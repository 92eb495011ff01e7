#include "simulator/simulation.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/numerical_error.h"

namespace tailsim::simulator {

std::string_view output_name(OutputChannel c) {
  switch (c) {
    case OutputChannel::airspeed: return "V";
    case OutputChannel::calibrated_airspeed: return "V_cas";
    case OutputChannel::alpha: return "alpha";
    case OutputChannel::beta: return "beta";
    case OutputChannel::p: return "p";
    case OutputChannel::q: return "q";
    case OutputChannel::r: return "r";
    case OutputChannel::phi: return "phi";
    case OutputChannel::theta: return "theta";
    case OutputChannel::psi: return "psi";
    case OutputChannel::nx: return "nx";
    case OutputChannel::ny: return "ny";
    case OutputChannel::nz: return "nz";
    case OutputChannel::gamma: return "gamma";
    case OutputChannel::altitude: return "alt";
    case OutputChannel::alpha_tail: return "alpha_tail";
    case OutputChannel::epsilon: return "epsilon";
    case OutputChannel::epsilon_lagged: return "epsilon_lag";
    case OutputChannel::elevator: return "elevator";
    case OutputChannel::hinge_moment: return "hinge_moment";
    case OutputChannel::stick_force: return "stick_force";
  }
  return "?";
}

long substeps(double a, double b, double max_step) {
  const double ratio = (b - a) / max_step;
  const long n = static_cast<long>(std::ceil(ratio * (1.0 - 1e-9)));
  return n < 1 ? 1 : n;
}

std::vector<double> regular_time_base(double t0, double dt, long n) {
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) t.push_back(t0 + static_cast<double>(k) * dt);
  return t;
}

void check_time_base(std::span<const double> times) {
  if (times.empty()) throw std::invalid_argument("simulate: the time base is empty");
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]))
      throw std::invalid_argument(
          std::string("simulate: time ").append(std::to_string(i)).append(" is not finite"));
    if (i > 0 && !(times[i] > times[i - 1]))
      throw std::invalid_argument(
          std::string("simulate: the time base is not strictly increasing at sample ")
              .append(std::to_string(i)));
  }
}

void check_flight_envelope(double time, double airspeed_m_s, double speed_of_sound_m_s) {
  const double mach = airspeed_m_s / speed_of_sound_m_s;
  if (mach <= kMaxMach) return;
  throw NumericalError(
      NumericalFailure::left_table_range, "flight envelope",
      fmt::format("at t = {:.3f} s the airspeed is Mach {:.3f}, above the incompressible "
                  "aerodynamic model's limit M {}",
                  time, mach, kMaxMach),
      "the aircraft diverged or the inputs drive it out of its envelope: shorten the run or "
      "give inputs that keep it in controlled flight");
}

template SimulationOutputs<double> simulation_outputs(const AircraftEvaluation<double>&,
                                                      const AircraftState<double>&);
template SimulationHistory<double> simulate(const AircraftModel&, const AircraftState<double>&,
                                            std::span<const double>, double,
                                            const AeroAdjustments<double>&);

}  // namespace tailsim::simulator

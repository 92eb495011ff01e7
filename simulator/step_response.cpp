#include "simulator/step_response.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "simulator/linearization.h"
#include "simulator/rk4.h"
#include "simulator/simulation.h"

namespace tailsim::simulator {
namespace {

namespace rb = rigid_body;

void track(StepPeak& p, double value, double time) {
  if (std::abs(value) > std::abs(p.peak)) p = {value, time};
}

StepPeak scaled(const StepValue& v, double step) { return {v.peak * step, v.peak_time}; }

}  // namespace

StepComparison compare_step_response(const AeroDatabase& db, const AircraftSetup& setup,
                                     const TrimResult& trim, double step, double duration,
                                     double time_step) {
  if (!(duration > 0.0) || !(time_step > 0.0))
    throw std::invalid_argument("compare_step_response: duration and time step must be > 0");
  StepComparison c;
  c.step = step;
  c.duration = duration;
  const ShortPeriodAnalysis sp = short_period(short_period_derivatives(db, setup, trim));
  c.two_state = {scaled(sp.alpha, step), scaled(sp.pitch_rate, step), scaled(sp.alpha_tail, step)};

  const long steps = std::lround(duration / time_step);
  const double h = duration / static_cast<double>(steps);
  // Linearised: x' = A x + B(:, elevator) step from rest.
  const LinearModel lin = linearize(db, setup, trim);
  using Vec = Eigen::Matrix<double, kLinearStates, 1>;
  const Vec forcing = lin.b.col(0) * step;
  const auto g = [&](double, const Vec& s) -> Vec { return lin.a * s + forcing; };
  const double u0 = trim.body[rb::kU], w0 = trim.body[rb::kW], q0 = trim.body[rb::kQ];
  const double v2 = u0 * u0 + w0 * w0, v0 = std::sqrt(v2), lt = db.tail_geometry().arm;
  Vec dx = Vec::Zero();
  for (long k = 1; k <= steps; ++k) {
    dx = rk4_step(g, (k - 1) * h, dx, h);
    const double time = k * h;
    const double da = (u0 * dx[2] - w0 * dx[0]) / v2;  // d atan2(w, u)
    const double dv = (u0 * dx[0] + w0 * dx[2]) / v0;
    const double dq = dx[4];
    track(c.linearized.alpha, da, time);
    track(c.linearized.pitch_rate, dq, time);
    track(c.linearized.alpha_tail, da - dx[8] + lt * dq / v0 - lt * q0 * dv / v2, time);
  }
  // Nonlinear: the elevator stepped at t = 0 from the trim state.
  AircraftInputs inputs = trim_inputs(trim);
  inputs.pitch = time_table("pitch", "rad", {0.0}, {trim.elevator + step});
  const AircraftModel model(db, setup, inputs);
  std::vector<double> times;
  for (long k = 0; k <= steps; ++k) times.push_back(k * h);
  const SimulationHistory<double> run = simulate(
      model, model.steady_state(trim.body, trim.elevator), std::span<const double>(times), h);
  for (std::size_t k = 1; k < times.size(); ++k) {
    const SimulationOutputs<double>& o = run.outputs[k];
    track(c.nonlinear.alpha, o.alpha - trim.alpha, times[k]);
    track(c.nonlinear.pitch_rate, o.q - q0, times[k]);
    track(c.nonlinear.alpha_tail, o.alpha_tail - trim.alpha_tail, times[k]);
  }
  return c;
}

}  // namespace tailsim::simulator

#include "simulator/pilot_gain.h"

#include <ceres/jet.h>

#include <Eigen/LU>
#include <cmath>

#include "core/input_error.h"
#include "simulator/aircraft_model_jets.h"

namespace tailsim::simulator {

double pilot_gain(const AeroDatabase& db, const AircraftSetup& setup,
                  const RigidBodyState<double>& trim_body, double trim_elevator,
                  double thrust_coefficient) {
  namespace rb = rigid_body;
  using J = ceres::Jet<double, 4>;  // w, q, eps_lag, delta_e
  AircraftSetup clean = setup;
  clean.ice = IceState::clean;
  // Stick-force mode: the elevator is a state of the circuit, so the Jet can carry it.
  const AircraftModel model(
      db, clean,
      AircraftInputs{PitchInputMode::stick_force, time_table("stick_force", "N", {0.0}, {0.0}),
                     time_table("aileron", "rad", {0.0}, {0.0}),
                     time_table("rudder", "rad", {0.0}, {0.0}),
                     time_table("thrust_coefficient", "1", {0.0}, {thrust_coefficient})},
      TableHolding::whole);  // one evaluation
  const AircraftState<double> x0 = model.steady_state(trim_body, trim_elevator);
  AircraftState<J> x = x0.cast<J>();
  const int de = aircraft_model::Circuit::kBegin + elevator_circuit::kElevatorAngle;
  x[rb::kW].v[0] = 1.0;
  x[rb::kQ].v[1] = 1.0;
  x[aircraft_model::Downwash::kBegin].v[2] = 1.0;
  x[de].v[3] = 1.0;
  const AircraftState<J> dx = model.derivative(0.0, x);
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  const int rows[3] = {rb::kW, rb::kQ, aircraft_model::Downwash::kBegin};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a(i, j) = dx[rows[i]].v[j];
    b[i] = dx[rows[i]].v[3];
  }
  const double gain = (-a.partialPivLu().solve(b))[1];
  if (!std::isfinite(gain) || gain == 0.0 || !std::isfinite(1.0 / gain))
    throw InputError({}, "the steady pitch-rate-per-elevator gain is zero or not finite",
                     "check the database's elevator and pitch-damping tables at the trim point");
  return 1.0 / gain;
}

}  // namespace tailsim::simulator

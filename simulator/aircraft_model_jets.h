#pragma once
/// The ceres::Jet types the simulator library differentiates the aircraft model in
/// (AircraftModel::evaluate(), so derivative()), compiled once in aircraft_model_jets.cpp
/// (the double one: aircraft_model.cpp):
///   Jet<double, aircraft_model::kSize>  linearize(): d xdot / d x, every state
///   Jet<double, 4>                      pilot_gain(): w, q, eps_lag, delta_e
/// A file that evaluates the model in one of these includes this header and calls that
/// instance; without it, it compiles its own copy (the same code, a slower build). Other
/// Jets (the tuning's strides, the tests' sizes) are each used in one file and compiled
/// there. Apart from aircraft_model.h so that its users need no Ceres header; this one
/// needs it on the include path (tailsim_simulator links Ceres privately).

#include <ceres/jet.h>

#include "simulator/aircraft_model.h"

namespace tailsim::simulator {

extern template AircraftEvaluation<ceres::Jet<double, aircraft_model::kSize>>
AircraftModel::evaluate(const AircraftModel::InputValues&,
                        const AircraftState<ceres::Jet<double, aircraft_model::kSize>>&,
                        const AeroAdjustments<ceres::Jet<double, aircraft_model::kSize>>&) const;
extern template AircraftEvaluation<ceres::Jet<double, 4>> AircraftModel::evaluate(
    const AircraftModel::InputValues&, const AircraftState<ceres::Jet<double, 4>>&,
    const AeroAdjustments<ceres::Jet<double, 4>>&) const;

}  // namespace tailsim::simulator

#include "simulator/aircraft_model_jets.h"

namespace tailsim::simulator {

template AircraftEvaluation<ceres::Jet<double, aircraft_model::kSize>> AircraftModel::evaluate(
    const AircraftModel::InputValues&,
    const AircraftState<ceres::Jet<double, aircraft_model::kSize>>&,
    const AeroAdjustments<ceres::Jet<double, aircraft_model::kSize>>&) const;
template AircraftEvaluation<ceres::Jet<double, 4>> AircraftModel::evaluate(
    const AircraftModel::InputValues&, const AircraftState<ceres::Jet<double, 4>>&,
    const AeroAdjustments<ceres::Jet<double, 4>>&) const;

}  // namespace tailsim::simulator

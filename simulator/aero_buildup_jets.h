#pragma once
/// The ceres::Jet types the simulator library differentiates the build-up in, compiled once
/// in aero_buildup.cpp with the double one:
///   Jet<double, 4>  short_period_derivatives() (alpha, q, eps_lag, delta_e)
///   Jet<double, 6>  trim (its six unknowns)
/// A file that calls aero_buildup() in one of these includes this header and calls that
/// instance; without it, it compiles its own copy (the same code, a slower build). Apart
/// from aero_buildup.h so that its users need no Ceres header; this one needs it on the
/// include path (tailsim_simulator links Ceres privately: users link Ceres::ceres).

#include <ceres/jet.h>

#include "simulator/aero_buildup.h"

namespace tailsim::simulator {

extern template AeroBuildup<ceres::Jet<double, 4>> aero_buildup(
    const AeroDatabase&, const FlightCondition<ceres::Jet<double, 4>>&,
    const ControlSurfaces<ceres::Jet<double, 4>>&, const AeroConfiguration<ceres::Jet<double, 4>>&,
    const ceres::Jet<double, 4>&, const AeroAdjustments<ceres::Jet<double, 4>>&);
extern template AeroBuildup<ceres::Jet<double, 6>> aero_buildup(
    const AeroDatabase&, const FlightCondition<ceres::Jet<double, 6>>&,
    const ControlSurfaces<ceres::Jet<double, 6>>&, const AeroConfiguration<ceres::Jet<double, 6>>&,
    const ceres::Jet<double, 6>&, const AeroAdjustments<ceres::Jet<double, 6>>&);

}  // namespace tailsim::simulator

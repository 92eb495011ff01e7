#include "simulator/aero_buildup.h"

#include "simulator/aero_buildup_jets.h"

namespace tailsim::simulator {

// The instances aero_buildup.h and aero_buildup_jets.h declare (extern template).
template AeroBuildup<double> aero_buildup(const AeroDatabase&, const FlightCondition<double>&,
                                          const ControlSurfaces<double>&,
                                          const AeroConfiguration<double>&, const double&,
                                          const AeroAdjustments<double>&);
template AeroBuildup<ceres::Jet<double, 4>> aero_buildup(
    const AeroDatabase&, const FlightCondition<ceres::Jet<double, 4>>&,
    const ControlSurfaces<ceres::Jet<double, 4>>&, const AeroConfiguration<ceres::Jet<double, 4>>&,
    const ceres::Jet<double, 4>&, const AeroAdjustments<ceres::Jet<double, 4>>&);
template AeroBuildup<ceres::Jet<double, 6>> aero_buildup(
    const AeroDatabase&, const FlightCondition<ceres::Jet<double, 6>>&,
    const ControlSurfaces<ceres::Jet<double, 6>>&, const AeroConfiguration<ceres::Jet<double, 6>>&,
    const ceres::Jet<double, 6>&, const AeroAdjustments<ceres::Jet<double, 6>>&);

}  // namespace tailsim::simulator

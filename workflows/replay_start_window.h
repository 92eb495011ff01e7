#pragma once
/// The start of a replay as flight-test engineers set it (docs/pipeline.md "How a replay
/// starts"). A replay from the measured first sample drifts when the model is not quite in
/// equilibrium there: a few hundredths of a degree of alpha, an unmodelled asymmetry (the
/// lateral tables have no bias), a sensor offset the compatibility check left. So, over a
/// short start window only (never the whole maneuver being judged):
///   window   from the first sample to the first sample at which a surface (elevator,
///            aileron, rudder) leaves its initial value (the mean of the first min_duration)
///            by more than input_threshold, but within [min_duration, max_duration];
///   initial  each state channel (V, alpha, beta, p, q, r, phi, theta, psi, alt) by a
///            least-squares straight line over the window, taken at the first sample (the
///            noise of one sample is averaged out, a trend kept);
///   biases   constant increments of the six total coefficients so that the model, at the
///            measured states and inputs of the window, holds on average the measured forces
///            and moments: F = m a from the accelerometers (ax ay az, the specific force at
///            the c.g.), M = I w' + w x I w with w' the slope of each rate's line over the
///            window; bias = (mean measured - mean model) / (mean qbar S {1, b, cbar}).
/// This is equation error of six constants on the window's samples, the database held as
/// it is. The biases say how far the model was from the record's trim: they are reported,
/// and a large one is a finding about the database, not noise.

#include <cstddef>
#include <optional>

#include "core/aero_database.h"
#include "core/units.h"
#include "flight_data/maneuver.h"
#include "simulator/aero_buildup.h"
#include "simulator/aircraft_model.h"
#include "simulator/replay.h"

namespace tailsim::workflows {

struct StartWindowOptions {
  double max_duration = 1.0;                      ///< s
  double min_duration = 0.3;                      ///< s
  double input_threshold = 0.2 * units::kDegree;  ///< rad
};

/// How a replay starts: `window` empty, from the measured first sample; else from the start
/// window's estimates.
struct ReplayStart {
  std::optional<StartWindowOptions> window;
};

struct StartWindow {
  double duration = 0.0;  ///< s, first to last sample of the window
  std::size_t samples = 0;
  simulator::RigidBodyState<double> initial = simulator::RigidBodyState<double>::Zero();
  simulator::BuildupCorrections bias;  ///< the coefficient increments (no transfer)
};

/// The window of `m` replayed as `record` and `setup` say (the record's time base and
/// surfaces; the setup's c.g. transfer is kept in the model the biases are measured
/// against). Throws InputError naming the maneuver's file for a missing ax, ay or az, a
/// record shorter than min_duration, or a window over which the model cannot be evaluated.
StartWindow estimate_start_window(const AeroDatabase& db, const flight_data::Maneuver& m,
                                  const simulator::ReplayRecord& record,
                                  const simulator::AircraftSetup& setup,
                                  const StartWindowOptions& options);

}  // namespace tailsim::workflows

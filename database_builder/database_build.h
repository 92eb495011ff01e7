#pragma once
/// The database build (seed §3.4, reference-facts §5; docs/database-build.md): flight-test
/// totals, tail section data and geometry in, an AeroDatabase out, such that the simulator's
/// build-up (simulator/aero_buildup.h) gives back the totals at every fitted breakpoint.
/// Steps:
///   1. tail: section tables -> 3-D clean and iced tail tables (tail_3d_correction.h).
///   2. totals on the database grid: inside each configuration's fitted alpha range the
///      estimates at their breakpoints; outside, the extension (lift_extension.h: stall,
///      mirror about the zero-lift alpha), the drag polar of the lowest-CT totals of the flap
///      (drag_polar.h) at the attached-flow lift plus the thrust effect -1.086 CT CL, made
///      continuous at the range edge, and Cm continued with the edge's slope at a constant
///      elevator (the slope along the reference elevator less Cm_de d(de_ref)/dalpha; the
///      reference elevator is held at its edge value outside the range); flap settings
///      without flight data from the highest tested flap, lift shifted to their CLmax, CD plus
///      a CDmin increment, Cm extrapolated linearly in flap.
///   3. downwash: DATCOM (downwash.h) from the wing's lift = aircraft CL (lowest CT) minus
///      the fuselage and propeller normal force; the power effect at the propeller thrust
///      coefficient CT_prop = CT S V^2/(2 N n^2 D^4) (N engines, power.engines), which makes it
///      speed-independent; clamped past +-16 deg.
///   4. eta_t(flap, CT) from Cmde matching: the 1/sigma^2-weighted mean over the fitted
///      breakpoints of Cmde / (dCm_tail/dde at eta = 1, +- 5 deg about the reference
///      elevator); iced = iced_eta_factor x clean. Where the totals give Cm's elevator
///      slope per side of zero deflection (ElevatorSides), the elevator increment of the
///      clean CL_t, CD_t and Cm_t is scaled on each side (core/elevator_increment.h; the
///      hinge moment is left as tested) so that eta_t times
///      the tail's one-sided slope at zero (over 5 deg, at each fitted breakpoint's flow
///      angle) gives that side's estimate, 1/sigma^2-weighted over the breakpoints and the
///      configurations that give them (eta_t stays the Cmde match of the unscaled tail).
///   5. wing-body = totals - clean tail share at (alpha, eps, reference elevator, eta_t);
///      CZq_wb, Cmq_wb = totals - (2/cbar)(l_t + l_lag deps/dalpha) d(tail share)/d(alpha_t)
///      (+- 0.5 deg) at the lowest CT: the totals' q derivatives are taken to hold the
///      downwash-lag (alpha-dot) effect, as equation error with alpha-dot = q gives them, held at
///      the fitted range's edge values outside it; Cm0_trim_bias = -Cm_total at the reference
///      elevator (zero for trimmed totals), held outside.
/// Every axis clamps outside its breakpoints.

#include <vector>

#include "core/aero_database.h"
#include "database_builder/data_coverage.h"
#include "database_builder/downwash.h"
#include "database_builder/drag_polar.h"
#include "database_builder/estimated_totals.h"
#include "database_builder/tail_3d_correction.h"

namespace tailsim::database_builder {

/// Per flap setting of the database: CLmax (lowest CT: the AFM stall speeds) and, for a
/// setting without flight data, the CDmin increment over the highest tested flap.
struct FlapOption {
  double flap = 0.0;  ///< rad
  double cl_max = 0.0;
  double cd_min_increment = 0.0;
};

struct BuildOptions {
  std::vector<FlapOption> flaps;                ///< every tested flap and any extra (higher) ones
  double alpha_extent = 20.0 * units::kDegree;  ///< the database covers +- this
  double alpha_step = 1.0 * units::kDegree;     ///< breakpoint spacing outside the fitted range
  double drag_cl_min = 0.2;                     ///< CLmin of the standard drag polar
  double iced_eta_factor = 1.2;
  double body_normal_force_slope = 0.396 + 0.10;  ///< fuselage + propeller CN per rad
  double downwash_speed = 50.0;                   ///< m/s, where the power term is evaluated
  /// The widest stall rounding of the lift extension (lift_extension.h), rad: 8 deg, wider
  /// than the reference Twin Otter's own (5.2 deg from its 12 deg data edge), so a build
  /// from data that reach near stall keeps the seed's form.
  double stall_rounding_max = 8.0 * units::kDegree;
};

struct BuildInputs {
  DatabaseIdentity identity;
  WingGeometry wing;
  ::tailsim::TailGeometry tail;
  EstimatedTotals totals;
  SectionTables section_clean, section_iced;
  Tail3dOptions tail_clean, tail_iced;  ///< 3-D corrections of each
  DownwashGeometry downwash{};
  PowerEffect power{};
  BuildOptions options;
  DataCoverage coverage{};  ///< for the tables' envelopes (build_envelope.h)
  /// Recorded in the database as they are (nothing: not recorded).
  std::optional<AircraftMassProperties> mass_properties;
};

struct ConfigurationReport {
  double flap = 0.0, thrust_coefficient = 0.0;
  bool tested = true;
  double eta_clean = 0.0;
  double stall_alpha = 0.0, cl_max = 0.0, zero_lift_alpha = 0.0;
};

struct BuildReport {
  std::vector<ConfigurationReport> configurations;
  /// Step 4's factors of the clean tail's elevator increment, trailing edge up and down
  /// (1, 1: the totals gave no slopes per side).
  double elevator_up_factor = 1.0, elevator_down_factor = 1.0;
  std::vector<DragPolar> polars;  ///< per tested flap, in flap order
  std::vector<double> alpha;      ///< database alpha breakpoints, rad
};

struct BuildResult {
  AeroDatabase database;  ///< with every table's envelope (build_envelope.h)
  BuildReport report;
};

/// Throws InputError for invalid totals (estimated_totals.h), fewer than one engine, a flap
/// without a CLmax, an extra flap below the lowest tested one, or a failing step (naming it).
BuildResult build_database(const BuildInputs& inputs);

}  // namespace tailsim::database_builder

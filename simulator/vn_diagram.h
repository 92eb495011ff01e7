#pragma once
/// The tail-stall-limited V-n diagram (seed Ch. 8, reference-facts §7): for a flap, thrust
/// coefficient and calibrated airspeed, the load factor at which the tail's angle of attack
/// reaches its stall angle and, separately, its hinge-moment break angle (tail_limits.h),
/// found the seed's way: trim at steady pitch rate q (trim.h pull-up/push-over, Cm = 0 and
/// the force balance at q), decreasing q from the 1-g trim (q = 0) until alpha_t reaches
/// the limit.
///
/// Method, per condition: trims at q_k = -k dq (dq = `load_factor_step` g / V) until
/// g(q) = alpha_t(q) - limit(de(q)) changes sign, then the Illinois (modified regula falsi)
/// root of g in that bracket to |q| tolerance `pitch_rate_tolerance`. The limit is read at
/// the trimmed elevator. If a trim fails first (elevator stop, CLmax, no convergence), the
/// boundary between the last trim and the first failure is bisected to `boundary_tolerance`
/// and the limit is reported as that bound (status), at the last trimmed q. The scan ends
/// (not_reached) below `min_load_factor`. Both limits share the scan's trims.
/// Load factors (at the trim; exact from the rigid-body balance du/dt = dw/dt = 0, beta = 0,
/// wings level): nz = -Z/(m g) = cos(theta) + q u / g (body axis, the simulator's nz) and
/// n = cos(gamma) + q V / g normal to the path. SI and rad throughout.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "simulator/aircraft_model.h"
#include "simulator/rigid_body.h"
#include "simulator/tail_limits.h"
#include "simulator/trim.h"

namespace tailsim::simulator {

struct VnCondition {
  double flap = 0.0;                         ///< rad
  std::optional<double> thrust_coefficient;  ///< fixed CT, gamma free; unset: gamma 0, CT free
  double calibrated_airspeed = 0.0;          ///< m/s
};

struct VnOptions {
  double altitude = 2133.6;  ///< m (7,000 ft), standard day
  MassProperties<double> mass;
  ElevatorCircuitParams circuit{};  ///< the aircraft's (its stops bound the trims)
  IceState ice = IceState::iced;
  TailLimitOptions limits;
  double load_factor_step = 0.5;        ///< scan step in n, g
  double min_load_factor = -1.5;        ///< scan end, g
  double pitch_rate_tolerance = 1e-10;  ///< rad/s, the root
  double boundary_tolerance = 1e-6;     ///< rad/s, a trim bound (5e-6 g at 50 m/s)
  double ct_max = 0.28;                 ///< CT limit of the gamma-fixed trims
};

enum class VnStatus {
  reached,         ///< alpha_t reaches the limit
  at_trim,         ///< already at or past the limit in the 1-g trim
  elevator_limit,  ///< the elevator stop bounds the push-over first
  clmax_exceeded,  ///< the wing's CLmax bounds it first
  no_convergence,  ///< a trim failed otherwise
  not_reached,     ///< not reached above min_load_factor
  no_trim,         ///< no 1-g trim at this condition
};

/// "reached", "at_trim", "elevator_limit", "clmax_exceeded", "no_convergence",
/// "not_reached", "no_trim".
const char* to_string(VnStatus status);

/// The state where a limit applies (the root, or the last trim before the bound).
struct VnLimitPoint {
  VnStatus status = VnStatus::no_trim;
  double pitch_rate = 0.0;   ///< q, rad/s
  double nz = 0.0;           ///< body-axis load factor, g
  double load_factor = 0.0;  ///< normal to the path, g
  double alpha = 0.0, alpha_tail = 0.0, elevator = 0.0, flight_path_angle = 0.0;  ///< rad
  double limit_alpha_tail = 0.0;  ///< the limit angle at that elevator, rad
};

struct VnPoint {
  VnCondition condition;
  double true_airspeed = 0.0;                           ///< m/s
  TrimStatus trim_status = TrimStatus::no_convergence;  ///< of the 1-g trim
  double trim_alpha_tail = 0.0;                         ///< 1-g trim alpha_t, rad
  double trim_elevator = 0.0;                           ///< rad
  double trim_thrust_coefficient = 0.0;
  VnLimitPoint stall, hinge_break;
  int trims = 0;  ///< trims this point took
};

/// A limit angle as a function of the trimmed elevator (rad -> rad).
using AlphaTailLimit = std::function<double(double elevator)>;

/// One condition against explicit limits (e.g. a linear tail's given angles).
VnPoint vn_point(const AeroDatabase& db, const VnCondition& condition, const VnOptions& options,
                 const AlphaTailLimit& stall_limit, const AlphaTailLimit& break_limit);

/// One condition against the database's tail tables of options.ice (tail_limits.h).
VnPoint vn_point(const AeroDatabase& db, const VnCondition& condition, const VnOptions& options);

/// Every flap x CT x airspeed (that order, airspeed fastest), on `threads` threads (batch.h;
/// 0 = all cores). Bit-identical to a serial loop.
struct VnGrid {
  std::vector<double> flaps;  ///< rad
  std::vector<double> thrust_coefficients;
  std::vector<double> calibrated_airspeeds;  ///< m/s
};
std::vector<VnPoint> vn_diagram(const AeroDatabase& db, const VnGrid& grid,
                                const VnOptions& options, unsigned threads = 0);

}  // namespace tailsim::simulator

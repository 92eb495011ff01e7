#include "simulator/trim.h"

#include <fmt/format.h>

#include <ceres/jet.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/airspeed.h"
#include "core/atmosphere.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "simulator/aero_buildup.h"
#include "simulator/aero_buildup_jets.h"

namespace tailsim::simulator {
namespace {

namespace rb = rigid_body;
constexpr int kUnknowns = 6;  // alpha, delta_e, CT or gamma | beta, aileron, rudder
using Jet = ceres::Jet<double, kUnknowns>;
template <class T>
using Vector6 = Eigen::Matrix<T, kUnknowns, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

constexpr double kTolerance = 1e-10;  // SI, the bar on the residual accelerations
constexpr double kMaxBank = 80.0 * units::kDegree;

// Frame rotations (passive): vector components in the rotated frame.
template <class T>
Matrix3<T> rot_x(const T& a) {
  using std::cos;
  using std::sin;
  Matrix3<T> m;
  m << T(1.0), T(0.0), T(0.0), T(0.0), cos(a), sin(a), T(0.0), -sin(a), cos(a);
  return m;
}
template <class T>
Matrix3<T> rot_y(const T& a) {
  using std::cos;
  using std::sin;
  Matrix3<T> m;
  m << cos(a), T(0.0), -sin(a), T(0.0), T(1.0), T(0.0), sin(a), T(0.0), cos(a);
  return m;
}
template <class T>
Matrix3<T> rot_z(const T& a) {
  using std::cos;
  using std::sin;
  Matrix3<T> m;
  m << cos(a), sin(a), T(0.0), -sin(a), cos(a), T(0.0), T(0.0), T(0.0), T(1.0);
  return m;
}

struct Context {
  const AeroDatabase& db;
  const AircraftSetup& setup;
  double airspeed;  // TAS
  double altitude;
  double dynamic_pressure;
  bool ct_fixed;
  double thrust_coefficient;  // when ct_fixed
  double flight_path_angle;   // when not ct_fixed
  double bank;
  double pitch_rate;
  double turn_rate;
};

template <class T>
struct Point {
  RigidBodyState<T> body;
  T thrust_coefficient, flight_path_angle;
  AeroBuildup<T> aero;
  Vector6<T> residual;  // du, dw, dq | dv, dp, dr
};

template <class T>
Point<T> evaluate(const Context& c, const Vector6<T>& z) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::sin;
  const T& alpha = z[0];
  const T& elevator = z[1];
  const T& beta = z[3];
  Point<T> p;
  p.thrust_coefficient = c.ct_fixed ? T(c.thrust_coefficient) : z[2];
  p.flight_path_angle = c.ct_fixed ? z[2] : T(c.flight_path_angle);
  const Matrix3<T> body_from_wind = (rot_z(beta) * rot_y(T(-alpha))).transpose();
  const Matrix3<T> c_bn = body_from_wind * rot_x(T(c.bank)) * rot_y(p.flight_path_angle);
  const T v(c.airspeed);
  RigidBodyState<T>& x = p.body;
  x.setZero();
  x[rb::kU] = v * cos(alpha) * cos(beta);
  x[rb::kV] = v * sin(beta);
  x[rb::kW] = v * sin(alpha) * cos(beta);
  const Vector3<T> omega =
      T(c.turn_rate) * c_bn.col(2) + Vector3<T>(T(0.0), T(c.pitch_rate), T(0.0));
  x[rb::kP] = omega[0];
  x[rb::kQ] = omega[1];
  x[rb::kR] = omega[2];
  x[rb::kPhi] = atan2(c_bn(1, 2), c_bn(2, 2));
  x[rb::kTheta] = asin(-c_bn(0, 2));
  x[rb::kPsi] = atan2(c_bn(0, 1), c_bn(0, 0));
  x[rb::kAltitude] = T(c.altitude);

  const FlightCondition<T> f{
      v, alpha, beta, x[rb::kP], x[rb::kQ], x[rb::kR], T(c.dynamic_pressure)};
  const ControlSurfaces<T> s{elevator, z[4], z[5]};
  const AeroConfiguration<T> k{c.setup.flap, p.thrust_coefficient, c.setup.ice,
                               corrections_of(c.setup)};
  const T epsilon = aero_buildup(c.db, f, s, k, T(0.0)).epsilon;  // eps needs no eps_lag
  p.aero = aero_buildup(c.db, f, s, k, epsilon);
  const MassProperties<double>& m = c.setup.mass;
  const MassProperties<T> mass{T(m.mass), T(m.ixx), T(m.iyy), T(m.izz), T(m.ixz)};
  const RigidBodyState<T> dx = rigid_body_derivative(x, p.aero.wrench, mass);
  p.residual << dx[rb::kU], dx[rb::kW], dx[rb::kQ], dx[rb::kV], dx[rb::kP], dx[rb::kR];
  return p;
}

double max_abs(const Vector6<double>& r, int n) { return r.head(n).cwiseAbs().maxCoeff(); }

// The residual norm of a trial point; infinite where a table refuses the query (an axis
// with the error policy): the line search then shortens the step.
double trial_norm(const Context& c, const Vector6<double>& z, int n) {
  try {
    return evaluate(c, z).residual.head(n).norm();
  } catch (const NumericalError&) {
    return std::numeric_limits<double>::infinity();
  }
}

// Lift at a trial point; -infinity where a table refuses the query.
template <class F>
double lift_or_nothing(F&& f) {
  try {
    return f();
  } catch (const NumericalError&) {
    return -std::numeric_limits<double>::infinity();
  }
}

struct Solve {
  Vector6<double> z = Vector6<double>::Zero();
  double residual = std::numeric_limits<double>::infinity();
  int iterations = 0;
  bool converged = false;
};

// Newton with the Jet Jacobian and a backtracking line search on the residual norm; steps
// limited to 0.2 rad (and 0.1 in CT) so a far start cannot jump across the lift curve.
Solve newton(const Context& c, Vector6<double> z, int n, int max_iterations) {
  Solve s;
  for (s.iterations = 0; s.iterations <= max_iterations; ++s.iterations) {
    Vector6<Jet> zj;
    for (int i = 0; i < kUnknowns; ++i) zj[i] = Jet(z[i], i);
    const Vector6<Jet> rj = evaluate(c, zj).residual;
    Vector6<double> r;
    Eigen::Matrix<double, kUnknowns, kUnknowns> jac;
    for (int i = 0; i < kUnknowns; ++i) {
      r[i] = rj[i].a;
      jac.row(i) = rj[i].v.transpose();
    }
    s.z = z;
    s.residual = max_abs(r, n);
    if (!std::isfinite(s.residual)) return s;
    if (s.residual < kTolerance) {
      s.converged = true;
      return s;
    }
    if (s.iterations == max_iterations) return s;
    const Eigen::MatrixXd j = jac.topLeftCorner(n, n);
    Eigen::VectorXd step = -j.fullPivLu().solve(r.head(n));
    if (!step.allFinite()) return s;
    const double limit = std::max(step.head(2).cwiseAbs().maxCoeff() / 0.2,
                                  std::abs(step[2]) / (c.ct_fixed ? 0.2 : 0.1));
    if (limit > 1.0) step /= limit;
    const double norm = r.head(n).norm();
    double lambda = 1.0;
    bool accepted = false;
    Vector6<double> trial = z;
    for (int k = 0; k < 40 && !accepted; ++k, lambda *= 0.5) {
      trial = z;
      trial.head(n) += lambda * step;
      const double tn = trial_norm(c, trial, n);
      accepted = std::isfinite(tn) && tn < (1.0 - 1e-4 * lambda) * norm;
    }
    if (!accepted) return s;  // no descent along the Newton direction: a local minimum
    z = trial;
  }
  return s;
}

// Lift of aerodynamics and thrust, normal to the velocity in the symmetry plane, N.
template <class T>
T lift(const Point<T>& p) {
  using std::atan2;
  using std::cos;
  using std::sin;
  const T alpha = atan2(p.body[rb::kW], p.body[rb::kU]);
  return -(p.aero.wrench.force.z() * cos(alpha) - p.aero.wrench.force.x() * sin(alpha));
}

// The largest lift over the wing-body alpha breakpoints (within -20..40 deg) at the
// elevator stop that lifts most; the needed lift of the request.
struct LiftCheck {
  double available, needed;
};
LiftCheck lift_check(const Context& c, const Vector6<double>& z) {
  const std::vector<double>& alphas = c.db.wing_body().cz.grid().axes().front().breakpoints;
  double best = -std::numeric_limits<double>::infinity();
  for (double de : {c.setup.circuit.elevator_min, c.setup.circuit.elevator_max}) {
    for (double a : alphas) {
      if (a < -20.0 * units::kDegree || a > 40.0 * units::kDegree) continue;
      Vector6<double> t = z;
      t[0] = a;
      t[1] = de;
      t[3] = 0.0;
      best = std::max(best, lift_or_nothing([&] { return lift(evaluate(c, t)); }));
    }
  }
  const double g = units::kStandardGravity;
  const double n = 1.0 / std::cos(c.bank) + c.pitch_rate * c.airspeed / g;
  return {best, n * c.setup.mass.mass * g * std::cos(c.flight_path_angle)};
}

std::string degrees(double rad) { return fmt::format("{:+.1f} deg", units::rad_to_deg(rad)); }

double full_model_residual(const AeroDatabase& db, const AircraftSetup& setup,
                           const TrimResult& t) {
  const AircraftModel model(db, setup, trim_inputs(t), TableHolding::whole);  // one evaluation
  const AircraftState<double> x = model.steady_state(t.body, t.elevator);
  const AircraftState<double> dx = model.derivative(0.0, x);
  double worst = 0.0;
  for (int i : {rb::kU, rb::kV, rb::kW, rb::kP, rb::kQ, rb::kR})
    worst = std::max(worst, std::abs(dx[i]));
  return worst;
}

}  // namespace

const char* to_string(TrimStatus status) {
  switch (status) {
    case TrimStatus::converged: return "converged";
    case TrimStatus::thrust_limited: return "thrust_limited";
    case TrimStatus::elevator_limit: return "elevator_limit";
    case TrimStatus::clmax_exceeded: return "clmax_exceeded";
    case TrimStatus::no_convergence: return "no_convergence";
  }
  return "no_convergence";
}

AircraftInputs trim_inputs(const TrimResult& t) {
  return AircraftInputs{PitchInputMode::elevator, time_table("pitch", "rad", {0.0}, {t.elevator}),
                        time_table("aileron", "rad", {0.0}, {t.aileron}),
                        time_table("rudder", "rad", {0.0}, {t.rudder}),
                        time_table("thrust_coefficient", "1", {0.0}, {t.thrust_coefficient})};
}

TrimResult trim(const AeroDatabase& db, const AircraftSetup& setup, const TrimRequest& request) {
  const auto refuse = [](const char* problem, const char* fix) {
    throw InputError({}, problem, fix);
  };
  if (!(request.airspeed > 0.0) || !std::isfinite(request.airspeed))
    refuse("trim airspeed must be positive and finite", "give the airspeed in m/s (> 0)");
  if (!(std::abs(request.bank) < kMaxBank))
    refuse("trim bank angle must be below 80 deg", "give a bank angle between -80 and 80 deg");
  if (request.bank != 0.0 && request.pitch_rate != 0.0)
    refuse("trim with both a bank angle and a pitch rate is not supported",
           "trim a coordinated turn (bank) or a wings-level pull-up (pitch rate), not both");
  if (!std::isfinite(request.pitch_rate) || !std::isfinite(request.flight_path_angle) ||
      (request.thrust_coefficient && !std::isfinite(*request.thrust_coefficient)))
    refuse("trim request has a value that is not finite", "give finite values");
  if (!(request.ct_min <= request.ct_max))
    refuse("trim thrust-coefficient limits are reversed", "give ct_min <= ct_max");
  std::string why;
  if (!setup.mass.is_valid(&why))
    throw InputError({}, std::string("mass properties: ").append(why), "fix the mass and inertias");

  const AtmosphereState air = standard_atmosphere(request.altitude);
  const double v = request.calibrated ? tas_from_cas(request.airspeed, air) : request.airspeed;
  Context c{db,
            setup,
            v,
            request.altitude,
            0.5 * air.density_kg_m3 * setup.density_ratio * v * v,
            request.thrust_coefficient.has_value(),
            request.thrust_coefficient.value_or(0.0),
            request.flight_path_angle,
            request.bank,
            request.pitch_rate,
            units::kStandardGravity * std::tan(request.bank) / v};
  const int n = request.bank != 0.0 ? 6 : 3;

  // Start: alpha at the breakpoint whose lift is nearest the need, elevator 0.
  Vector6<double> z0 = Vector6<double>::Zero();
  z0[2] = c.ct_fixed ? 0.0 : std::clamp(0.05, request.ct_min, request.ct_max);
  {
    const double g = units::kStandardGravity;
    const double need = (1.0 / std::cos(c.bank) + c.pitch_rate * v / g) * setup.mass.mass * g;
    double best = std::numeric_limits<double>::infinity();
    for (double a = -10.0; a <= 20.0; a += 1.0) {
      Vector6<double> t = z0;
      t[0] = a * units::kDegree;
      const double miss = std::abs(lift_or_nothing([&] { return lift(evaluate(c, t)); }) - need);
      if (miss < best) {
        best = miss;
        z0[0] = t[0];
      }
    }
  }

  Solve s = newton(c, z0, n, request.max_iterations);
  TrimResult out;
  out.true_airspeed = v;
  out.bank = request.bank;
  out.turn_rate = c.turn_rate;
  out.status = TrimStatus::converged;
  std::string thrust_note;
  if (s.converged && !c.ct_fixed && (s.z[2] < request.ct_min || s.z[2] > request.ct_max)) {
    // Thrust limit: hold CT there and free gamma (seed §5.2).
    const double limit = s.z[2] > request.ct_max ? request.ct_max : request.ct_min;
    Context held = c;
    held.ct_fixed = true;
    held.thrust_coefficient = limit;
    Vector6<double> z = s.z;
    z[2] = request.flight_path_angle;
    s = newton(held, z, n, request.max_iterations);
    c.ct_fixed = true;
    c.thrust_coefficient = limit;
    out.status = TrimStatus::thrust_limited;
    if (s.converged)
      thrust_note = fmt::format("thrust limit: CT held at {:.3f}, gamma free ({} instead of {})",
                                limit, degrees(s.z[2]), degrees(request.flight_path_angle));
  }
  out.iterations = s.iterations;

  const Point<double> p = evaluate(c, s.z);
  out.alpha = s.z[0];
  out.elevator = s.z[1];
  out.beta = s.z[3];
  out.aileron = s.z[4];
  out.rudder = s.z[5];
  out.thrust_coefficient = p.thrust_coefficient;
  out.flight_path_angle = p.flight_path_angle;
  out.body = p.body;
  out.alpha_tail = p.aero.alpha_tail;
  out.load_factor = p.aero.wrench.force.norm() / (setup.mass.mass * units::kStandardGravity);

  // The tail tables end at the elevator stops and clamp there, so a trim that needs more
  // elevator than a stop gives cannot converge: stopped at a stop, it is an elevator limit.
  const double stop_tolerance = 0.05 * units::kDegree;
  const bool at_stop = out.elevator >= setup.circuit.elevator_max - stop_tolerance ||
                       out.elevator <= setup.circuit.elevator_min + stop_tolerance;
  if (!s.converged && at_stop) {
    const double stop =
        out.elevator > 0.0 ? setup.circuit.elevator_max : setup.circuit.elevator_min;
    out.status = TrimStatus::elevator_limit;
    out.message = fmt::format("no trim: elevator limit {} reached (no convergence at the stop)",
                              degrees(stop));
    out.max_residual = s.residual;
    return out;
  }
  if (!s.converged) {
    const LiftCheck l = lift_check(c, s.z);
    if (l.needed > l.available) {
      out.status = TrimStatus::clmax_exceeded;
      out.message = fmt::format(
          "no trim: CLmax exceeded (lift needed {:.0f} N, the tables give at most {:.0f} N)",
          l.needed, l.available);
    } else {
      out.status = TrimStatus::no_convergence;
      out.message =
          fmt::format("no trim: no convergence after {} iterations (largest residual {:.3g} SI)",
                      s.iterations, s.residual);
    }
    out.max_residual = s.residual;
    return out;
  }

  // Past the lift peak: the lift falls with alpha at the trim point.
  Vector6<Jet> zj;
  for (int i = 0; i < kUnknowns; ++i) zj[i] = Jet(s.z[i], i);
  if (!(lift(evaluate(c, zj)).v[0] > 0.0)) {
    out.status = TrimStatus::clmax_exceeded;
    out.message =
        fmt::format("no trim: CLmax exceeded (alpha {} is past the lift peak)", degrees(out.alpha));
  } else if (out.elevator > setup.circuit.elevator_max ||
             out.elevator < setup.circuit.elevator_min) {
    const double stop =
        out.elevator > 0.0 ? setup.circuit.elevator_max : setup.circuit.elevator_min;
    out.status = TrimStatus::elevator_limit;
    out.message = fmt::format("no trim: elevator limit {} reached (trim needs {})", degrees(stop),
                              degrees(out.elevator));
  } else if (out.status == TrimStatus::thrust_limited) {
    out.message = thrust_note;
  } else {
    out.message = "converged";
  }
  out.max_residual = full_model_residual(db, setup, out);
  return out;
}

StraightTrim trim_straight(const AeroDatabase& db, const AircraftSetup& setup, double airspeed,
                           double altitude, double flight_path_angle) {
  TrimRequest r;
  r.airspeed = airspeed;
  r.altitude = altitude;
  r.flight_path_angle = flight_path_angle;
  r.ct_min = -std::numeric_limits<double>::infinity();  // CT free without limits
  r.ct_max = std::numeric_limits<double>::infinity();
  const TrimResult t = trim(db, setup, r);
  StraightTrim out;
  out.converged = t.status == TrimStatus::converged;
  out.status = t.message;
  out.alpha = t.alpha;
  out.elevator = t.elevator;
  out.thrust_coefficient = t.thrust_coefficient;
  out.body = t.body;
  out.residual = t.max_residual;
  out.iterations = t.iterations;
  return out;
}

}  // namespace tailsim::simulator

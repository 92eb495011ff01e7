#pragma once
/// Rigid-body 6-DOF equations of motion in body axes over a flat, non-rotating earth
/// (seed Appendix F; the standard forms of Stevens, Lewis & Johnson, "Aircraft Control
/// and Simulation", ch. 1, and Etkin & Reid, "Dynamics of Flight", ch. 4).
///
/// Frames: NED earth axes (x north, y east, z down) taken as inertial; body axes at the
/// cg (x forward, y right wing, z down). Attitude: Euler angles psi, theta, phi, rotated
/// in the order z-y-x from NED to body. No wind: body velocity is air velocity.
///   m (dv/dt + omega x v) = F + m g_b,   g_b = g (-sin th, sin ph cos th, cos ph cos th)
///   J domega/dt + omega x (J omega) = M, J = [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz]
/// solved in closed form for pdot, rdot with Gamma = Ixx Izz - Ixz^2; Euler-angle rates
/// and NED position rates from the body rates and velocity. F and M are the external
/// non-gravitational force and moment about the cg (aerodynamics, thrust); gravity is
/// added here from g. docs/simulator.md lists every equation.
///
/// Templated on the scalar T (double, ceres::Jet); no heap allocation.

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "core/units.h"

namespace tailsim::simulator {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

namespace rigid_body {
/// Position of each state in RigidBodyState.
enum Index : int {
  kU,
  kV,
  kW,  ///< body-axis velocity of the cg, m/s
  kP,
  kQ,
  kR,  ///< body-axis angular rate, rad/s
  kPhi,
  kTheta,
  kPsi,  ///< Euler angles (roll, pitch, heading), rad
  kNorth,
  kEast,      ///< cg position north and east of the origin, m
  kAltitude,  ///< cg height above the origin (minus NED down), m
  kSize
};
}  // namespace rigid_body

template <class T>
using RigidBodyState = Eigen::Matrix<T, rigid_body::kSize, 1>;

/// Mass and inertia about the cg in body axes, SI (kg, kg m^2). ixz is the product of
/// inertia integral of x z dm, so the inertia tensor holds -ixz off the diagonal
/// (Stevens & Lewis; the seed's Table 3.1 lists it positive for the Twin Otter).
template <class T>
struct MassProperties {
  T mass;
  T ixx, iyy, izz, ixz;

  /// True when the equations can use these values: mass > 0, Ixx > 0, Iyy > 0 and
  /// Ixx Izz - Ixz^2 > 0 (a positive-definite inertia tensor). Otherwise false, with
  /// the broken rule in *why when why is not null.
  bool is_valid(std::string* why = nullptr) const {
    const auto fail = [why](const char* rule) {
      if (why != nullptr) *why = rule;
      return false;
    };
    if (!(mass > T(0.0))) return fail("mass must be positive");
    if (!(ixx > T(0.0))) return fail("Ixx must be positive");
    if (!(iyy > T(0.0))) return fail("Iyy must be positive");
    if (!(ixx * izz - ixz * ixz > T(0.0))) return fail("Ixx Izz - Ixz^2 must be positive");
    return true;
  }
};

/// External force (N) and moment about the cg (N m), body axes, without gravity.
template <class T>
struct BodyWrench {
  Vector3<T> force;
  Vector3<T> moment;
};

namespace detail {
// ned_from_body() from the sines and cosines of (phi, theta, psi), computed once.
template <class T>
Matrix3<T> ned_from_body(const T& sph, const T& cph, const T& sth, const T& cth, const T& sps,
                         const T& cps) {
  Matrix3<T> c;
  c << cth * cps, sph * sth * cps - cph * sps, cph * sth * cps + sph * sps, cth * sps,
      sph * sth * sps + cph * cps, cph * sth * sps - sph * cps, -sth, sph * cth, cph * cth;
  return c;
}
}  // namespace detail

/// The rotation taking body-axis components to NED components (transpose of the z-y-x
/// Euler rotation from NED to body).
template <class T>
Matrix3<T> ned_from_body(const RigidBodyState<T>& x) {
  using std::cos;
  using std::sin;
  using namespace rigid_body;
  return detail::ned_from_body<T>(sin(x[kPhi]), cos(x[kPhi]), sin(x[kTheta]), cos(x[kTheta]),
                                  sin(x[kPsi]), cos(x[kPsi]));
}

/// dx/dt of the rigid body under the external wrench, with uniform gravity g (m/s^2)
/// along NED down. Precondition: m.is_valid() and cos(theta) != 0.
template <class T>
RigidBodyState<T> rigid_body_derivative(const RigidBodyState<T>& x, const BodyWrench<T>& wrench,
                                        const MassProperties<T>& m,
                                        double g = units::kStandardGravity) {
  using std::cos;
  using std::sin;
  using namespace rigid_body;
  const T &u = x[kU], &v = x[kV], &w = x[kW];
  const T &p = x[kP], &q = x[kQ], &r = x[kR];
  const T sph = sin(x[kPhi]), cph = cos(x[kPhi]);
  const T sth = sin(x[kTheta]), cth = cos(x[kTheta]);
  const T sps = sin(x[kPsi]), cps = cos(x[kPsi]);

  RigidBodyState<T> dx;
  const Vector3<T>& f = wrench.force;
  const Vector3<T>& mo = wrench.moment;
  dx[kU] = r * v - q * w - g * sth + f.x() / m.mass;
  dx[kV] = p * w - r * u + g * sph * cth + f.y() / m.mass;
  dx[kW] = q * u - p * v + g * cph * cth + f.z() / m.mass;

  // Rows x and z of J domega/dt = M - omega x (J omega) couple pdot and rdot through
  // Ixz; l and n are their right-hand sides.
  const T l = mo.x() + (m.iyy - m.izz) * q * r + m.ixz * p * q;
  const T n = mo.z() + (m.ixx - m.iyy) * p * q - m.ixz * q * r;
  const T gamma = m.ixx * m.izz - m.ixz * m.ixz;
  dx[kP] = (m.izz * l + m.ixz * n) / gamma;
  dx[kQ] = (mo.y() + (m.izz - m.ixx) * p * r - m.ixz * (p * p - r * r)) / m.iyy;
  dx[kR] = (m.ixz * l + m.ixx * n) / gamma;

  const T q_sph_r_cph = q * sph + r * cph;
  dx[kPhi] = p + sth / cth * q_sph_r_cph;
  dx[kTheta] = q * cph - r * sph;
  dx[kPsi] = q_sph_r_cph / cth;

  const Vector3<T> v_ned =
      detail::ned_from_body(sph, cph, sth, cth, sps, cps) * x.template segment<3>(kU);
  dx[kNorth] = v_ned.x();
  dx[kEast] = v_ned.y();
  dx[kAltitude] = -v_ned.z();
  return dx;
}

/// Airspeed V = |(u, v, w)|, m/s (true airspeed: no wind).
template <class T>
T airspeed(const RigidBodyState<T>& x) {
  return x.template segment<3>(rigid_body::kU).norm();
}

/// Angle of attack alpha = atan2(w, u), rad.
template <class T>
T angle_of_attack(const RigidBodyState<T>& x) {
  using std::atan2;
  return atan2(x[rigid_body::kW], x[rigid_body::kU]);
}

/// Sideslip beta = asin(v / V), rad. Precondition: V > 0.
template <class T>
T sideslip(const RigidBodyState<T>& x) {
  using std::asin;
  return asin(x[rigid_body::kV] / airspeed(x));
}

/// Rate of climb dh/dt = u sin th - v sin ph cos th - w cos ph cos th, m/s.
template <class T>
T climb_rate(const RigidBodyState<T>& x) {
  const Vector3<T> v_ned = ned_from_body(x) * x.template segment<3>(rigid_body::kU);
  return -v_ned.z();
}

/// Flight-path angle gamma = asin(climb_rate / V), rad, positive climbing.
template <class T>
T flight_path_angle(const RigidBodyState<T>& x) {
  using std::asin;
  return asin(climb_rate(x) / airspeed(x));
}

/// Load factors (nx, ny, nz): the specific force F/m (non-gravitational, what an
/// accelerometer at the cg reads) in g, body axes, with the flight-test sign on z:
/// nx = Fx/(m g), ny = Fy/(m g), nz = -Fz/(m g), so nz = 1 in level flight and 0 in free
/// fall (seed Appendix F: nz = (-wdot + q u - p v + g cos th cos ph)/g).
template <class T>
Vector3<T> load_factors(const BodyWrench<T>& wrench, const T& mass,
                        double g = units::kStandardGravity) {
  const T weight = mass * g;
  const Vector3<T>& f = wrench.force;
  return Vector3<T>(f.x() / weight, f.y() / weight, -f.z() / weight);
}

}  // namespace tailsim::simulator

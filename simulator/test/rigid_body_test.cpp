#include "simulator/rigid_body.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/units.h"
#include "simulator/rk4.h"

namespace {

using namespace tailsim::simulator;
namespace u = tailsim::units;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Twin Otter, seed Table 3.1 low values (lbm ft^2) and the 10,000-lb analysis weight.
MassProperties<double> twin_otter() {
  const double lbm_ft2 = u::kPoundMass * u::kFoot * u::kFoot;
  return {10000.0 * u::kPoundMass, 621477.0 * lbm_ft2, 793990.0 * lbm_ft2, 1137120.0 * lbm_ft2,
          35357.0 * lbm_ft2};
}

Mat3 inertia_tensor(const MassProperties<double>& m) {
  Mat3 j;
  j << m.ixx, 0.0, -m.ixz, 0.0, m.iyy, 0.0, -m.ixz, 0.0, m.izz;
  return j;
}

// Body to NED from elementary rotations (independent of ned_from_body()).
Mat3 body_to_ned(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Vec3::UnitZ()) * Eigen::AngleAxisd(theta, Vec3::UnitY()) *
          Eigen::AngleAxisd(phi, Vec3::UnitX()))
      .toRotationMatrix();
}

RigidBodyState<double> state(Vec3 v, Vec3 omega, Vec3 euler, Vec3 north_east_h) {
  RigidBodyState<double> x;
  x << v, omega, euler, north_east_h;
  return x;
}

const BodyWrench<double> kNoWrench{Vec3::Zero(), Vec3::Zero()};

}  // namespace

TEST_CASE("the derivative agrees with the vector forms of the equations", "[rigid_body]") {
  const MassProperties<double> m = twin_otter();
  const Vec3 v(62.0, -3.0, 5.5), omega(0.3, -0.2, 0.45), euler(0.4, -0.25, 2.0);
  const RigidBodyState<double> x = state(v, omega, euler, Vec3(10.0, -20.0, 1500.0));
  const BodyWrench<double> w{Vec3(2000.0, -500.0, -40000.0), Vec3(3000.0, -8000.0, 1200.0)};
  const double g = u::kStandardGravity;
  const RigidBodyState<double> dx = rigid_body_derivative(x, w, m, g);
  const Mat3 c = body_to_ned(euler(0), euler(1), euler(2));

  // Newton in the rotating body frame: dv/dt = F/m + C^T (0, 0, g) - omega x v.
  const Vec3 vdot = w.force / m.mass + c.transpose() * Vec3(0.0, 0.0, g) - omega.cross(v);
  // Euler: domega/dt = J^-1 (M - omega x J omega), by LU instead of the closed form.
  const Mat3 j = inertia_tensor(m);
  const Vec3 wdot = j.partialPivLu().solve(w.moment - omega.cross(j * omega));
  // Euler-angle rates mapped back to body rates must give omega (Etkin & Reid eq. 4.4,4).
  const double ph = euler(0), th = euler(1);
  const double phd = dx[rigid_body::kPhi], thd = dx[rigid_body::kTheta], psd = dx[rigid_body::kPsi];
  const Vec3 omega_back(phd - psd * std::sin(th),
                        thd * std::cos(ph) + psd * std::sin(ph) * std::cos(th),
                        -thd * std::sin(ph) + psd * std::cos(ph) * std::cos(th));
  const Vec3 pos_dot = c * v;

  // Each side is a few flops on terms of size |omega x v|, |F/m|, g (about 10 m/s^2) or
  // |M|/I (about 1 rad/s^2); 64 eps of that scale covers rounding and the LU.
  const Vec3 vdot_sim = dx.segment<3>(rigid_body::kU);
  const Vec3 wdot_sim = dx.segment<3>(rigid_body::kP);
  CHECK((vdot_sim - vdot).norm() <= 64 * kEps * 20.0);
  CHECK((wdot_sim - wdot).norm() <= 64 * kEps * 1.0);
  CHECK((omega_back - omega).norm() <= 64 * kEps * 1.0);
  CHECK(std::abs(dx[rigid_body::kNorth] - pos_dot(0)) <= 64 * kEps * 100.0);
  CHECK(std::abs(dx[rigid_body::kEast] - pos_dot(1)) <= 64 * kEps * 100.0);
  CHECK(std::abs(dx[rigid_body::kAltitude] + pos_dot(2)) <= 64 * kEps * 100.0);
  CHECK(std::abs(climb_rate(x) + pos_dot(2)) <= 64 * kEps * 100.0);
}

TEST_CASE("no aero, no thrust: the closed-form ballistic solution", "[rigid_body]") {
  const MassProperties<double> m = twin_otter();
  const double g = u::kStandardGravity;
  const Vec3 v0(60.0, 3.0, 5.0), euler(0.1, 0.05, 1.0), p0(100.0, -50.0, 2000.0);
  const RigidBodyState<double> x0 = state(v0, Vec3::Zero(), euler, p0);
  const auto rate = [&](double, const RigidBodyState<double>& x) {
    return rigid_body_derivative(x, kNoWrench, m, g);
  };
  const long steps = 1000;  // 20 s at the default step
  const double t = steps * kDefaultTimeStep;
  const RigidBodyState<double> x = rk4_integrate(rate, 0.0, x0, kDefaultTimeStep, steps);

  // Inertial velocity grows by g t downward; the attitude stays put.
  const Mat3 c = body_to_ned(euler(0), euler(1), euler(2));
  const Vec3 v_ned0 = c * v0;
  const Vec3 v_ned = v_ned0 + Vec3(0.0, 0.0, g * t);
  const Vec3 d_ned = v_ned0 * t + Vec3(0.0, 0.0, 0.5 * g * t * t);
  const Vec3 v_body = c.transpose() * v_ned;

  // The solution is a polynomial of degree 2 in t, which RK4 integrates exactly; what is
  // left is rounding, a few ulps of the largest term (|v| ~ 250 m/s, |position| ~ 3 km)
  // per step: steps * 8 eps * scale.
  const double tol_v = steps * 8 * kEps * 250.0, tol_x = steps * 8 * kEps * 3000.0;
  CHECK((x.segment<3>(rigid_body::kU) - v_body).norm() <= tol_v);
  CHECK(x[rigid_body::kNorth] - p0(0) == Approx(d_ned(0)).margin(tol_x));
  CHECK(x[rigid_body::kEast] - p0(1) == Approx(d_ned(1)).margin(tol_x));
  CHECK(x[rigid_body::kAltitude] - p0(2) == Approx(-d_ned(2)).margin(tol_x));
  // Zero rates make every attitude derivative exactly zero.
  CHECK(x.segment<6>(rigid_body::kP) == x0.segment<6>(rigid_body::kP));
  // Free fall: an accelerometer reads nothing.
  CHECK(load_factors(kNoWrench, m.mass, g).norm() == 0.0);
}

TEST_CASE("level unaccelerated flight has nz = 1", "[rigid_body]") {
  const MassProperties<double> m = twin_otter();
  const double g = u::kStandardGravity;
  const RigidBodyState<double> x =
      state(Vec3(70.0, 0.0, 0.0), Vec3::Zero(), Vec3(0.0, 0.0, 0.7), Vec3(0.0, 0.0, 2000.0));
  // Lift equal to the weight points up, i.e. along -z body with wings and pitch level.
  const BodyWrench<double> lift{Vec3(0.0, 0.0, -m.mass * g), Vec3::Zero()};
  const RigidBodyState<double> dx = rigid_body_derivative(x, lift, m, g);
  // g - (m g)/m: two roundings of g.
  CHECK(dx.segment<6>(rigid_body::kU).norm() <= 2 * kEps * g);
  const Vec3 n = load_factors(lift, m.mass, g);
  CHECK(n(0) == 0.0);
  CHECK(n(1) == 0.0);
  CHECK(n(2) == Approx(1.0).epsilon(2 * kEps));
}

TEST_CASE("airspeed, alpha, beta and gamma from the body velocity", "[rigid_body]") {
  const double v = 75.0, alpha = 0.12, beta = -0.05, theta = 0.2;
  const Vec3 uvw(v * std::cos(alpha) * std::cos(beta), v * std::sin(beta),
                 v * std::sin(alpha) * std::cos(beta));
  const RigidBodyState<double> x = state(uvw, Vec3::Zero(), Vec3(0.0, theta, 0.3), Vec3::Zero());
  // Each is a handful of correctly rounded operations on O(1) values.
  CHECK(airspeed(x) == Approx(v).epsilon(8 * kEps));
  CHECK(angle_of_attack(x) == Approx(alpha).epsilon(8 * kEps));
  CHECK(sideslip(x) == Approx(beta).epsilon(64 * kEps));
  // Wings level, no sideslip: gamma = theta - alpha (an identity independent of asin).
  const RigidBodyState<double> x_sym = state(Vec3(v * std::cos(alpha), 0.0, v * std::sin(alpha)),
                                             Vec3::Zero(), Vec3(0.0, theta, 0.3), Vec3::Zero());
  CHECK(flight_path_angle(x_sym) == Approx(theta - alpha).epsilon(64 * kEps));
}

TEST_CASE("torque-free body with Ixz conserves energy and angular momentum", "[rigid_body]") {
  const MassProperties<double> m = twin_otter();
  const Mat3 j = inertia_tensor(m);
  // Mostly yaw rate (near the axis of largest inertia, a stable spin), with roll and pitch
  // so that every Ixz term acts; theta then nutates within about 20 deg of level.
  const RigidBodyState<double> x0 =
      state(Vec3(60.0, 0.0, 4.0), Vec3(0.1, 0.08, 0.5), Vec3(0.2, 0.1, 0.3), Vec3::Zero());
  const auto energy = [&](const RigidBodyState<double>& x) {
    const Vec3 w = x.segment<3>(rigid_body::kP);
    return 0.5 * w.dot(j * w);
  };
  const auto momentum = [&](const RigidBodyState<double>& x) {
    const Vec3 w = x.segment<3>(rigid_body::kP);
    return Vec3(body_to_ned(x[rigid_body::kPhi], x[rigid_body::kTheta], x[rigid_body::kPsi]) *
                (j * w));
  };
  const auto rate = [&](double, const RigidBodyState<double>& x) {
    return rigid_body_derivative(x, kNoWrench, m);
  };
  const double e0 = energy(x0);
  const Vec3 h0 = momentum(x0);
  const double dt = 0.01;
  RigidBodyState<double> x = x0;
  double worst_e = 0.0, worst_h = 0.0;
  for (long k = 0; k < 10000; ++k) {  // 100 s
    x = rk4_step(rate, k * dt, x, dt);
    worst_e = std::max(worst_e, std::abs(energy(x) - e0) / e0);
    worst_h = std::max(worst_h, (momentum(x) - h0).norm() / h0.norm());
  }
  INFO("worst relative drift over 100 s: energy " << worst_e << ", momentum " << worst_h);
  // The bar: 1e-9 relative over 100 s. RK4's O((w dt)^4) drift at w ~ 0.5 rad/s,
  // dt = 0.01 s stays far below it.
  CHECK(worst_e < 1e-9);
  CHECK(worst_h < 1e-9);
}

TEST_CASE("mass properties name the broken rule", "[rigid_body]") {
  std::string why;
  CHECK(twin_otter().is_valid(&why));
  MassProperties<double> m = twin_otter();
  m.ixz = std::sqrt(m.ixx * m.izz) * 1.01;
  CHECK_FALSE(m.is_valid(&why));
  CHECK(why == "Ixx Izz - Ixz^2 must be positive");
  m = twin_otter();
  m.mass = 0.0;
  CHECK_FALSE(m.is_valid(&why));
  CHECK(why == "mass must be positive");
}

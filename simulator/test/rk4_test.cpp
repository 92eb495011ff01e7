#include "simulator/rk4.h"

#include <ceres/jet.h>

#include <Eigen/Core>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/units.h"
#include "simulator/rigid_body.h"

namespace {

using namespace tailsim::simulator;
namespace u = tailsim::units;
using Vec3 = Eigen::Vector3d;
constexpr double kEps = std::numeric_limits<double>::epsilon();

template <class T>
MassProperties<T> twin_otter(const T& ixz) {
  const double lbm_ft2 = u::kPoundMass * u::kFoot * u::kFoot;
  return {T(10000.0 * u::kPoundMass), T(621477.0 * lbm_ft2), T(793990.0 * lbm_ft2),
          T(1137120.0 * lbm_ft2), ixz};
}

}  // namespace

TEST_CASE("one step on y' = lambda y is the degree-4 Taylor polynomial", "[rk4]") {
  // The defining property of the classical tableau, on a plain double state.
  const double lambda = -1.7, h = 0.3, z = lambda * h;
  const double y1 = rk4_step([lambda](double, double y) { return lambda * y; }, 0.0, 1.0, h);
  CHECK(y1 == Approx(1.0 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24).epsilon(8 * kEps));
}

TEST_CASE("global error on a smooth maneuver falls as dt^4", "[rk4]") {
  // A body rolling at p = 1 rad/s about a principal x axis (Ixz = 0) while falling freely:
  // phi = phi0 + p t, theta = psi = 0, the NED velocity grows by g t, and the body velocity
  // is that NED velocity seen from the rolling axes. Exact at every t.
  const MassProperties<double> m = twin_otter(0.0);
  const double g = u::kStandardGravity, p = 1.0, phi0 = 0.3, t_end = 10.0;
  const Vec3 v_ned0(60.0, 5.0, -3.0);
  const auto exact = [&](double t) {
    const double phi = phi0 + p * t, c = std::cos(phi), s = std::sin(phi);
    const Vec3 v_ned = v_ned0 + Vec3(0.0, 0.0, g * t);
    RigidBodyState<double> x;
    x << v_ned(0), c * v_ned(1) + s * v_ned(2), -s * v_ned(1) + c * v_ned(2),    // u v w
        p, 0.0, 0.0, phi, 0.0, 0.0,                                              // rates, angles
        v_ned0(0) * t, v_ned0(1) * t, 1000.0 - v_ned0(2) * t - 0.5 * g * t * t;  // N E h
    return x;
  };
  const BodyWrench<double> none{Vec3::Zero(), Vec3::Zero()};
  const auto rate = [&](double, const RigidBodyState<double>& x) {
    return rigid_body_derivative(x, none, m, g);
  };
  const std::array<double, 4> steps{0.2, 0.1, 0.05, 0.025};
  std::array<double, 4> log_dt{}, log_err{};
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const long n = std::lround(t_end / steps[i]);
    const RigidBodyState<double> x = rk4_integrate(rate, 0.0, exact(0.0), steps[i], n);
    log_dt[i] = std::log(steps[i]);
    log_err[i] = std::log((x - exact(t_end)).cwiseAbs().maxCoeff());
  }
  // Least-squares slope of log error against log dt.
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < 4; ++i) mx += log_dt[i] / 4, my += log_err[i] / 4;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    sxy += (log_dt[i] - mx) * (log_err[i] - my), sxx += (log_dt[i] - mx) * (log_dt[i] - mx);
  const double slope = sxy / sxx;
  INFO("log-log slope " << slope << ", errors " << std::exp(log_err[0]) << " .. "
                        << std::exp(log_err[3]));
  CHECK(slope == Approx(4.0).margin(0.2));  // the acceptance band
  // The smallest error must still be well above rounding (~1e-13 on |x| ~ 1e3), or the
  // slope would measure noise.
  CHECK(std::exp(log_err[3]) > 1e-10);
}

TEST_CASE("Jet derivatives of one RK4 step match central differences", "[rk4]") {
  // Parameters: Ixz and the body z force. A state with all rates non-zero so Ixz acts.
  using J = ceres::Jet<double, 2>;
  const double lbm_ft2 = u::kPoundMass * u::kFoot * u::kFoot;
  const double ixz0 = 35357.0 * lbm_ft2, fz0 = -40000.0, dt = kDefaultTimeStep;
  RigidBodyState<double> x0;
  x0 << 62.0, -2.0, 4.0, 0.3, -0.2, 0.4, 0.2, 0.1, 0.5, 0.0, 0.0, 2000.0;
  const auto step = [&](const auto& ixz, const auto& fz) {
    using T = std::decay_t<decltype(ixz)>;
    const MassProperties<T> m = twin_otter(ixz);
    const BodyWrench<T> w{Vector3<T>(T(1000.0), T(0.0), fz),
                          Vector3<T>(T(500.0), T(-2000.0), T(300.0))};
    const auto rate = [&](double, const RigidBodyState<T>& x) {
      return rigid_body_derivative(x, w, m);
    };
    return rk4_step(rate, 0.0, RigidBodyState<T>(x0.cast<T>()), dt);
  };
  const RigidBodyState<J> xj = step(J(ixz0, 0), J(fz0, 1));
  const RigidBodyState<double> xd = step(ixz0, fz0);

  // The Jet value parts repeat the double arithmetic except that Jet division multiplies
  // by a reciprocal (1 ulp more per division): 64 eps of each state's size.
  for (int i = 0; i < rigid_body::kSize; ++i)
    CHECK(xj[i].a == Approx(xd[i]).margin(64 * kEps * (1.0 + std::abs(xd[i]))));

  // Central differences with relative step 1e-4: truncation ~ (1e-4)^2 relative to the
  // derivative (the parameters vary on their own scale), rounding ~ 4 eps |x| / h.
  const std::array<double, 2> base{ixz0, fz0};
  for (int k = 0; k < 2; ++k) {
    const double h = 1e-4 * std::abs(base[k]);
    const RigidBodyState<double> plus = k == 0 ? step(ixz0 + h, fz0) : step(ixz0, fz0 + h);
    const RigidBodyState<double> minus = k == 0 ? step(ixz0 - h, fz0) : step(ixz0, fz0 - h);
    for (int i = 0; i < rigid_body::kSize; ++i) {
      const double fd = (plus[i] - minus[i]) / (2 * h);
      const double ad = xj[i].v[k];
      INFO("parameter " << k << " state " << i << ": jet " << ad << ", fd " << fd);
      CHECK(std::abs(ad - fd) <= 1e-6 * std::abs(ad) + 4 * kEps * (1.0 + std::abs(xd[i])) / h);
    }
  }
  // The parameters must matter, or the comparison above proves nothing.
  CHECK(std::abs(xj[rigid_body::kP].v[0]) > 0.0);
  CHECK(std::abs(xj[rigid_body::kW].v[1]) > 0.0);
}

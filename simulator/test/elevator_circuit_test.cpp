#include "simulator/elevator_circuit.h"

#include <ceres/jet.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>

#include "simulator/rk4.h"

namespace {

using namespace tailsim::simulator;
namespace ec = tailsim::simulator::elevator_circuit;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInch = 0.0254;  // m, exact

using State = ElevatorCircuitState<double>;
using Mat3 = Eigen::Matrix3d;

// The (omega_s, omega_e, Fc) block of the circuit matrix written from the seed's
// equations (reference-facts §6) with damping in the -C omega form.
Mat3 seed_matrix(const ElevatorCircuitParams& c) {
  Mat3 a;
  a << -c.stick_damping, 0.0, c.stick_cable_arm / c.stick_inertia,  //
      0.0, -c.elevator_damping, c.elevator_horn_arm / c.elevator_inertia,
      -c.cable_stiffness * c.stick_cable_arm, -c.cable_stiffness * c.elevator_horn_arm, 0.0;
  return a;
}

// The eigenvalue of largest imaginary part: the cable mode.
std::complex<double> cable_mode(const Mat3& a) {
  const Eigen::EigenSolver<Mat3> solver(a, false);
  std::complex<double> best = solver.eigenvalues()(0);
  for (int i = 1; i < 3; ++i)
    if (solver.eigenvalues()(i).imag() > best.imag()) best = solver.eigenvalues()(i);
  return best;
}

}  // namespace

TEST_CASE("the Twin Otter constants in SI", "[elevator_circuit]") {
  const ElevatorCircuitParams c;
  // Exact inch; NIST SP 811 factors, 7 digits: 1 slug ft^2 = 1.355818 kg m^2,
  // 1 lbf/in = 175.1268 N/m (so 1e-6 relative).
  CHECK(c.stick_cable_arm == Approx(0.1524).epsilon(4 * kEps));
  CHECK(c.elevator_horn_arm == Approx(0.0762).epsilon(4 * kEps));
  CHECK(c.stick_grip_arm == Approx(0.72644).epsilon(4 * kEps));
  CHECK(c.stick_inertia == Approx(0.44 * 1.355818).epsilon(1e-6));
  CHECK(c.elevator_inertia == Approx(1.08 * 1.355818).epsilon(1e-6));
  CHECK(c.cable_stiffness == Approx(5890.0 * 175.1268).epsilon(1e-6));
  CHECK(c.elevator_min == Approx(-26.6 * std::numbers::pi / 180).epsilon(4 * kEps));
  CHECK(c.elevator_max == Approx(14.2 * std::numbers::pi / 180).epsilon(4 * kEps));
  // The seed's printed ratios: delta_e/theta_s = a_s/a_e = 2.0, and the gearing
  // 6 / (3 * 28.6) = 0.06993 per inch, printed as 0.07 (half a unit of the last digit).
  CHECK(c.stick_cable_arm / c.elevator_horn_arm == Approx(2.0).epsilon(4 * kEps));
  CHECK(c.gearing() * kInch == Approx(6.0 / (3.0 * 28.6)).epsilon(8 * kEps));
  CHECK(std::abs(c.gearing() * kInch - 0.07) <= 0.005);
  std::string why;
  CHECK(c.is_valid(&why));
}

TEST_CASE("static balance: stick force = gearing x hinge moment", "[elevator_circuit]") {
  // The elevator floats against an aerodynamic spring He = H0 - k delta_e while the pilot
  // pulls with a constant Fs. Hand balance of the printed equations at rest: stick
  // a_s Fc + b_s Fs = 0, elevator a_e Fc + He = 0, so Fs = He a_s/(a_e b_s) and the
  // elevator settles at delta_e = (H0 - Fs (a_e b_s)/a_s)/k.
  const ElevatorCircuitParams c;
  const double h0 = 20.0, k = 1000.0, fs = 100.0;  // N m, N m/rad, N (22 lbf pull)
  const double gearing = (6.0 * kInch) / ((3.0 * kInch) * (28.6 * kInch));
  const double delta_expected = (h0 - fs / gearing) / k;
  const auto rate = [&](double, const State& x) {
    return elevator_circuit_derivative(x, fs, h0 - k * x[ec::kElevatorAngle], c);
  };
  const State x0 = State::Zero();  // at rest, cable slack-free, no force
  // 20 s at 1 ms: the slowest mode (the cable mode, decay rate about 2 /s) has died to
  // e^-40, and 1 ms resolves the 210 rad/s cable mode (h |lambda| = 0.2).
  const State x = rk4_integrate(rate, 0.0, x0, 1e-3, 20000);
  const double he = h0 - k * x[ec::kElevatorAngle];
  INFO("delta_e " << x[ec::kElevatorAngle] << " rad, He " << he << " N m");
  // Rounding over 2e4 steps on values of order 1: 1e-9 relative is 4e3 times that floor.
  CHECK(fs == Approx(gearing * he).epsilon(1e-9));
  CHECK(x[ec::kElevatorAngle] == Approx(delta_expected).epsilon(1e-9));
  CHECK(std::abs(x[ec::kStickRate]) < 1e-12);
  CHECK(std::abs(x[ec::kElevatorRate]) < 1e-12);
  // Signs: a pull puts the stick aft and the trailing edge up.
  CHECK(x[ec::kStickAngle] > 0.0);
  CHECK(x[ec::kElevatorAngle] < 0.0);
}

TEST_CASE("at rest the derivative vanishes under the holding stick force", "[elevator_circuit]") {
  const ElevatorCircuitParams c;
  const double delta = 0.1, he = -250.0;
  const State x = elevator_circuit_at_rest(delta, he, c);
  const State dx = elevator_circuit_derivative(x, c.gearing() * he, he, c);
  // a_e (-He/a_e) + He and a_s Fc + b_s G He cancel to a few ulps of |He|, divided by I.
  CHECK(dx.norm() <= 16 * kEps * std::abs(he) / c.stick_inertia);
  // The rigging: Fc = -Kc (a_s theta_s + a_e delta_e), to rounding of the larger term.
  const double fc =
      -c.cable_stiffness * (c.stick_cable_arm * x[ec::kStickAngle] + c.elevator_horn_arm * delta);
  CHECK(fc == Approx(x[ec::kCableForce]).margin(16 * kEps * c.cable_stiffness * 0.0762 * 0.1));
}

TEST_CASE("the linearised circuit and its cable mode", "[elevator_circuit]") {
  const ElevatorCircuitParams c;
  // Jacobian of the implementation by ceres::Jet, between the stops.
  using J = ceres::Jet<double, ec::kSize>;
  ElevatorCircuitState<J> xj;
  for (int i = 0; i < ec::kSize; ++i) xj[i] = J(0.0, i);
  const ElevatorCircuitState<J> dxj = elevator_circuit_derivative(xj, J(0.0), J(0.0), c);
  Eigen::Matrix<double, ec::kSize, ec::kSize> a;
  for (int i = 0; i < ec::kSize; ++i) a.row(i) = dxj[i].v.transpose();
  const Mat3 block = a.bottomRightCorner<3, 3>();
  // Same constants; Jet division multiplies by the reciprocal (1 ulp per entry).
  const Mat3 seed = seed_matrix(c);
  CHECK(((block - seed).cwiseAbs().array() <= 2 * kEps * seed.cwiseAbs().array()).all());
  CHECK(a(ec::kStickAngle, ec::kStickRate) == 1.0);
  CHECK(a(ec::kElevatorAngle, ec::kElevatorRate) == 1.0);

  // Undamped: eigenvalues 0 and +-i w0 with w0^2 = Kc (a_s^2/I_s + a_e^2/I_e) exactly.
  ElevatorCircuitParams undamped = c;
  undamped.stick_damping = undamped.elevator_damping = 0.0;
  const double w0 = std::sqrt(c.cable_stiffness *
                              (c.stick_cable_arm * c.stick_cable_arm / c.stick_inertia +
                               c.elevator_horn_arm * c.elevator_horn_arm / c.elevator_inertia));
  const std::complex<double> l0 = cable_mode(seed_matrix(undamped));
  INFO("undamped cable mode " << w0 / (2 * std::numbers::pi) << " Hz");
  // The matrix spans entries 1e-1 .. 1.6e5; the eigensolver's backward error eps ||A||
  // moves lambda by up to ~1e-10 of |lambda| here.
  CHECK(std::abs(l0.real()) <= 1e-9 * w0);
  CHECK(l0.imag() == Approx(w0).epsilon(1e-9));
  CHECK(w0 / (2 * std::numbers::pi) == Approx(33.48).margin(0.01));  // hand: 210.36 rad/s

  // Damped (Cs = 4, Ce = 20 /s): a lightly damped pair near w0. The eigenvalue must be a
  // root of the characteristic cubic written by hand,
  //   (l + Cs)(l + Ce) l + (l + Ce) Kc a_s^2/I_s + (l + Cs) Kc a_e^2/I_e.
  const std::complex<double> l = cable_mode(block);
  const double ks = c.cable_stiffness * c.stick_cable_arm * c.stick_cable_arm / c.stick_inertia;
  const double ke =
      c.cable_stiffness * c.elevator_horn_arm * c.elevator_horn_arm / c.elevator_inertia;
  const double cs = c.stick_damping, ce = c.elevator_damping;
  const std::complex<double> residual = (l + cs) * (l + ce) * l + (l + ce) * ks + (l + cs) * ke;
  const double scale = std::abs(l) * std::abs(l) * std::abs(l);
  const double zeta = -l.real() / std::abs(l);
  INFO("cable mode " << l.imag() / (2 * std::numbers::pi) << " Hz damped, zeta " << zeta);
  CHECK(std::abs(residual) <= 1e-9 * scale);
  // Light damping: to first order |lambda| = w0 and zeta = (Cs ks + Ce ke)/(2 w0^3) =
  // 0.013 (the energy-weighted mean of the two dampers); the next terms are of relative
  // order ((Ce - Cs)/(2 w0))^2 = 0.15 %, so 1 % bounds both.
  CHECK(std::abs(l) == Approx(w0).epsilon(0.01));
  CHECK(zeta == Approx((cs * ks + ce * ke) / (2 * w0 * w0 * w0)).epsilon(0.01));

  // The seed's "about 3 Hz" elevator oscillation is not this mode but the stick-free one:
  // stick and elevator turning together (cable nearly rigid) against an aerodynamic
  // hinge-moment spring He = -kh delta_e. With the cable rigid it is the second-order
  // system I s^2 + D s + kh, I = I_e + I_s r^2, D = Ce I_e + Cs I_s r^2, r = a_e/a_s;
  // the cable's compliance shifts it by about (w/w0)^2 ~ 1 %. kh = 573 N m/rad gives
  // 3 Hz; docs/simulator.md estimates q Se ce |Ch_delta| ~ 460 N m/rad at 100 kt.
  const double kh = 573.0, r = c.elevator_horn_arm / c.stick_cable_arm;
  Eigen::Matrix<double, ec::kSize, ec::kSize> a_free = a;
  a_free(ec::kElevatorRate, ec::kElevatorAngle) -= kh / c.elevator_inertia;
  const Eigen::EigenSolver<Eigen::Matrix<double, ec::kSize, ec::kSize>> free_solver(a_free, false);
  std::complex<double> l_free(0.0, 1e300);
  for (int i = 0; i < ec::kSize; ++i) {
    const std::complex<double> li = free_solver.eigenvalues()(i);
    if (li.imag() > 1.0 && li.imag() < l_free.imag()) l_free = li;
  }
  const double inertia = c.elevator_inertia + c.stick_inertia * r * r;
  const double damping = ce * c.elevator_inertia + cs * c.stick_inertia * r * r;
  const std::complex<double> rigid =
      (-damping + std::sqrt(std::complex<double>(damping * damping - 4 * inertia * kh))) /
      (2 * inertia);
  INFO("stick-free mode " << std::abs(l_free) / (2 * std::numbers::pi) << " Hz, zeta "
                          << -l_free.real() / std::abs(l_free));
  CHECK(std::abs(l_free - rigid) <= 0.02 * std::abs(rigid));
  CHECK(std::abs(rigid) / (2 * std::numbers::pi) == Approx(3.0).epsilon(0.01));

  // The printed signs (Cs = -4, Ce = -20 in the same -C omega form) feed energy in:
  // dE/dt = -Cs I_s w_s^2 - Ce I_e w_e^2 > 0, and the circuit diverges.
  ElevatorCircuitParams printed = c;
  printed.stick_damping = -4.0;
  printed.elevator_damping = -20.0;
  const Eigen::EigenSolver<Mat3> unstable(seed_matrix(printed), false);
  CHECK(unstable.eigenvalues().real().maxCoeff() > 0.0);
}

TEST_CASE("the cable mode bounds the RK4 step", "[elevator_circuit]") {
  // RK4 is stable for h |lambda| below about 2.83 on the imaginary axis; the cable mode
  // at |lambda| = 210 /s needs h < 0.0135 s, so the seed's 0.02 s diverges.
  const ElevatorCircuitParams c;
  const auto rate = [&](double, const State& x) {
    return elevator_circuit_derivative(x, 0.0, 0.0, c);
  };
  State x0 = State::Zero();
  x0[ec::kCableForce] = 1.0;  // a 1-N cable-force disturbance, elevator at neutral
  const State at_02 = rk4_integrate(rate, 0.0, x0, 0.02, 50);  // 1 s
  const State at_01 = rk4_integrate(rate, 0.0, x0, 0.01, 100);
  INFO("|Fc| after 1 s: " << std::abs(at_02[ec::kCableForce]) << " N at 0.02 s, "
                          << std::abs(at_01[ec::kCableForce]) << " N at 0.01 s");
  CHECK(std::abs(at_02[ec::kCableForce]) > 1e6);  // |R(4.2 i)| ~ 8 per step
  CHECK(std::abs(at_01[ec::kCableForce]) < 1.0);
}

TEST_CASE("the hard stops hold the elevator", "[elevator_circuit]") {
  const ElevatorCircuitParams c;
  const double w = c.stop_frequency, k_stop = c.elevator_inertia * w * w;
  for (const double he : {300.0, -300.0}) {  // N m, trailing edge down, then up
    const auto rate = [&](double, const State& x) {
      return elevator_circuit_derivative(x, 0.0, he, c);
    };
    // 20 s at 2 ms resolves the stop and cable modes (h |lambda| < 0.5); by then the
    // stick's cable mode against the held elevator (decay Cs/2 = 2 /s) is down e^-40.
    State x = State::Zero();
    double worst = 0.0;
    for (long i = 0; i < 10000; ++i) {
      x = rk4_step(rate, i * 2e-3, x, 2e-3);
      worst = he > 0 ? std::max(worst, x[ec::kElevatorAngle] - c.elevator_max)
                     : std::max(worst, c.elevator_min - x[ec::kElevatorAngle]);
    }
    // At rest against a stop with no stick force the cable is unloaded, so the stop
    // carries He alone: penetration He / k_stop.
    const double stop = he > 0 ? c.elevator_max : c.elevator_min;
    INFO("He " << he << " N m: rest penetration "
               << (x[ec::kElevatorAngle] - stop) * 180 / std::numbers::pi << " deg, worst "
               << worst * 180 / std::numbers::pi << " deg");
    CHECK(x[ec::kElevatorAngle] == Approx(stop + he / k_stop).epsilon(1e-9));
    CHECK(std::abs(x[ec::kCableForce]) < 1e-9 * std::abs(he) / c.elevator_horn_arm);
    // A critically damped stop halts an impact at speed v within v/(e w) beyond the
    // static He/k_stop. The impact speed is at most the terminal speed of stick and
    // elevator moving together, |He|/(Ce I_e + Cs I_s (a_e/a_s)^2), reached from rest.
    const double ratio = c.elevator_horn_arm / c.stick_cable_arm;
    const double v_max = std::abs(he) / (c.elevator_damping * c.elevator_inertia +
                                         c.stick_damping * c.stick_inertia * ratio * ratio);
    CHECK(worst <= std::abs(he) / k_stop + v_max / (std::numbers::e * w));
  }
}

TEST_CASE("circuit constants name the broken rule", "[elevator_circuit]") {
  std::string why;
  ElevatorCircuitParams c;
  c.cable_stiffness = 0.0;
  CHECK_FALSE(c.is_valid(&why));
  CHECK(why == "the cable stiffness Kc must be positive");
  c = ElevatorCircuitParams{};
  c.elevator_damping = -20.0;  // the printed sign
  CHECK_FALSE(c.is_valid(&why));
  CHECK(why == "the damping Cs, Ce and the stop damping ratio must not be negative");
}

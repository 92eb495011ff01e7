#include "simulator/linearization.h"

#include <ceres/jet.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/atmosphere.h"
#include "simulator/aero_buildup.h"
#include "simulator/aero_buildup_jets.h"
#include "simulator/aircraft_model_jets.h"

namespace tailsim::simulator {
namespace {

namespace rb = rigid_body;
namespace am = aircraft_model;

// Indices of the linear states in the AircraftModel state.
constexpr std::array<int, kLinearStates> kStates{
    rb::kU, rb::kV, rb::kW, rb::kP, rb::kQ, rb::kR, rb::kPhi, rb::kTheta, am::Downwash::kBegin};
constexpr std::array<int, 5> kLongitudinal{0, 2, 4, 7, 8};  // u w q theta eps_lag (of kStates)

AircraftState<double> model_derivative(const AeroDatabase& db, const AircraftSetup& setup,
                                       TrimResult t, int input, double delta,
                                       const AircraftState<double>& x) {
  switch (input) {
    case 0: t.elevator += delta; break;
    case 1: t.aileron += delta; break;
    case 2: t.rudder += delta; break;
    default: t.thrust_coefficient += delta; break;
  }
  return AircraftModel(db, setup, trim_inputs(t), TableHolding::whole).derivative(0.0, x);
}

bool before(const std::complex<double>& l, const std::complex<double>& r) {
  return l.real() != r.real() ? l.real() < r.real() : l.imag() < r.imag();
}

// Unit-step response of x' = A x + b, y = c x from rest, by RK4 at 0.1 ms (the 2-state model
// is linear and smooth: RK4's error at h omega ~ 3e-4 is ~1e-15 relative).
StepValue step_value(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                     double sigma) {
  const Eigen::Vector2d xss = -a.fullPivLu().solve(b);
  StepValue out{c.dot(xss), 0.0, 0.0};
  const double h = 1e-4, end = std::min(60.0, 15.0 / sigma);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  const auto f = [&](const Eigen::Vector2d& s) -> Eigen::Vector2d { return a * s + b; };
  double best = 0.0, best_t = 0.0;
  for (long k = 1; k * h <= end; ++k) {
    const Eigen::Vector2d k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                          k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const double y = c.dot(x);
    if (std::abs(y) > std::abs(best)) {
      best = y;
      best_t = k * h;
    }
  }
  if (std::abs(best) <= std::abs(out.steady_state) * (1.0 + 1e-9)) {
    out.peak = out.steady_state;  // no overshoot
    out.peak_time = 0.0;
  } else {
    out.peak = best;
    out.peak_time = best_t;
  }
  return out;
}

}  // namespace

LinearModel linearize(const AeroDatabase& db, const AircraftSetup& setup, const TrimResult& trim) {
  using J = ceres::Jet<double, am::kSize>;
  const AircraftModel model(db, setup, trim_inputs(trim));
  const AircraftState<double> x0 = model.steady_state(trim.body, trim.elevator);
  AircraftState<J> xj;
  for (int i = 0; i < am::kSize; ++i) xj[i] = J(x0[i], i);
  const AircraftState<J> dx = model.derivative(0.0, xj);
  LinearModel out;
  for (int i = 0; i < kLinearStates; ++i)
    for (int j = 0; j < kLinearStates; ++j) out.a(i, j) = dx[kStates[i]].v[kStates[j]];
  // Central differences in the inputs: truncation ~ h^2 f''' ~ 1e-12, rounding ~ 1e-16 |f|/h.
  constexpr double kStep = 1e-6;
  for (int k = 0; k < kLinearInputs; ++k) {
    const AircraftState<double> up = model_derivative(db, setup, trim, k, kStep, x0);
    const AircraftState<double> down = model_derivative(db, setup, trim, k, -kStep, x0);
    for (int i = 0; i < kLinearStates; ++i)
      out.b(i, k) = (up[kStates[i]] - down[kStates[i]]) / (2.0 * kStep);
  }
  const Eigen::EigenSolver<Eigen::Matrix<double, kLinearStates, kLinearStates>> eig(out.a, false);
  for (int i = 0; i < kLinearStates; ++i) out.eigenvalues.push_back(eig.eigenvalues()[i]);
  std::sort(out.eigenvalues.begin(), out.eigenvalues.end(), before);

  Eigen::Matrix<double, 5, 5> lon;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) lon(i, j) = out.a(kLongitudinal[i], kLongitudinal[j]);
  const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> lon_eig(lon, false);
  for (int i = 0; i < 5; ++i) {
    const std::complex<double> l = lon_eig.eigenvalues()[i];
    if (l.imag() > 0.0 && std::abs(l) > std::abs(out.short_period)) out.short_period = l;
  }
  if (out.short_period.imag() <= 0.0)
    throw std::runtime_error("linearize: the longitudinal block has no oscillatory mode");
  out.short_period_frequency = std::abs(out.short_period);
  out.short_period_damping = -out.short_period.real() / out.short_period_frequency;
  return out;
}

ShortPeriodDerivatives short_period_derivatives(const AeroDatabase& db, const AircraftSetup& setup,
                                                const TrimResult& trim) {
  using J = ceres::Jet<double, 4>;  // alpha, q, eps_lag, delta_e
  const double v = trim.true_airspeed, a0 = trim.alpha;
  const double rho = standard_atmosphere(trim.body[rb::kAltitude]).density_kg_m3;
  const FlightCondition<double> f0{
      v, a0, trim.beta, trim.body[rb::kP], trim.body[rb::kQ], trim.body[rb::kR], 0.5 * rho * v * v};
  const AeroConfiguration<double> k0{setup.flap, trim.thrust_coefficient, setup.ice,
                                     corrections_of(setup)};
  const ControlSurfaces<double> c0{trim.elevator, trim.aileron, trim.rudder};
  const AeroBuildup<double> steady = aero_buildup(db, f0, c0, k0, 0.0);

  const FlightCondition<J> f{J(v),
                             J(a0, 0),
                             J(trim.beta),
                             J(trim.body[rb::kP]),
                             J(trim.body[rb::kQ], 1),
                             J(trim.body[rb::kR]),
                             J(f0.dynamic_pressure)};
  const AeroConfiguration<J> k{setup.flap, J(trim.thrust_coefficient), setup.ice,
                               corrections_of(setup)};
  const ControlSurfaces<J> c{J(trim.elevator, 3), J(trim.aileron), J(trim.rudder)};
  const AeroBuildup<J> b = aero_buildup(db, f, c, k, J(steady.epsilon, 2));
  // Stability-axis normal force per unit mass and pitching moment per Iyy.
  const J z =
      (b.wrench.force.z() * std::cos(a0) - b.wrench.force.x() * std::sin(a0)) / setup.mass.mass;
  const J m = b.wrench.moment.y() / setup.mass.iyy;
  const double eps_a = steady.depsilon_dalpha;
  const double tau = db.tail_geometry().downwash_lag_length / v;
  ShortPeriodDerivatives d;
  d.airspeed = v;
  d.z_alpha = z.v[0] + z.v[2] * eps_a;
  d.z_q = z.v[1];
  d.z_alpha_dot = z.v[2] * (-tau * eps_a);
  d.z_elevator = z.v[3];
  d.m_alpha = m.v[0] + m.v[2] * eps_a;
  d.m_q = m.v[1];
  d.m_alpha_dot = m.v[2] * (-tau * eps_a);
  d.m_elevator = m.v[3];
  d.depsilon_dalpha = eps_a;
  d.tail_arm = db.tail_geometry().arm;
  return d;
}

ShortPeriodAnalysis short_period(const ShortPeriodDerivatives& d) {
  const double v = d.airspeed, den = v - d.z_alpha_dot;
  const double a11 = d.z_alpha / den, a12 = (v + d.z_q) / den, b1 = d.z_elevator / den;
  const double a21 = d.m_alpha + d.m_alpha_dot * a11, a22 = d.m_q + d.m_alpha_dot * a12;
  const double b2 = d.m_elevator + d.m_alpha_dot * b1;
  const double w2 = a11 * a22 - a12 * a21, two_zw = -(a11 + a22);
  if (!(w2 > 0.0) || !(two_zw > 0.0))
    throw std::runtime_error("short_period: the two-state model is not stable");
  ShortPeriodAnalysis out;
  out.frequency = std::sqrt(w2);
  out.damping = two_zw / (2.0 * out.frequency);
  Eigen::Matrix2d a;
  a << a11, a12, a21, a22;
  const Eigen::Vector2d b(b1, b2);
  const double sigma = 0.5 * two_zw;
  out.alpha = step_value(a, b, Eigen::Vector2d(1.0, 0.0), sigma);
  out.pitch_rate = step_value(a, b, Eigen::Vector2d(0.0, 1.0), sigma);
  out.alpha_tail =
      step_value(a, b, Eigen::Vector2d(1.0 - d.depsilon_dalpha, d.tail_arm / v), sigma);
  return out;
}

}  // namespace tailsim::simulator

// Linear analysis at trim (simulator/linearization.h) against a second method for each
// claim: finite differences of the full model, closed-form second-order step responses,
// hand-written derivatives of the fixture, and a fit of a simulated doublet.
#include "simulator/linearization.h"
#include "simulator/step_response.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/atmosphere.h"
#include "core/units.h"
#include "simulator/linear_database.h"
#include "simulator/rk4.h"
#include "simulator/test/short_period_reference.h"
#include "simulator/trim.h"
#include "aircraft/twin_otter.h"

using namespace tailsim;
using namespace tailsim::simulator;
namespace rb = tailsim::simulator::rigid_body;

namespace {

constexpr double kSpeed = 55.0;  // m/s TAS
constexpr double kAltitude = 7000.0 * units::kFoot;

AircraftSetup twin_otter() {
  AircraftSetup s;
  s.mass = aircraft::twin_otter().analysis_mass();
  return s;
}

TrimResult level_trim(const AeroDatabase& db, const AircraftSetup& s) {
  return simulator::test::level_trim(db, s, kSpeed, kAltitude);
}

}  // namespace

TEST_CASE("short period: a simulated small doublet against the analytic second-order model",
          "[linearization]") {
  const LinearDatabaseInput in = uiuc_twin_otter_linear();
  const AeroDatabase db = make_linear_database(in);
  const AircraftSetup setup = twin_otter();
  const TrimResult t = level_trim(db, setup);
  // A 0.25-deg doublet, 0.5 s each way, 20-ms ramps.
  const double a = 0.25 * units::kDegree, de = t.elevator;
  AircraftInputs inputs = trim_inputs(t);
  inputs.pitch = time_table("pitch", "rad", {0.0, 0.2, 0.22, 0.7, 0.72, 1.2, 1.22},
                            {de, de, de + a, de + a, de - a, de - a, de});
  const AircraftModel model(db, setup, inputs);
  AircraftState<double> x = model.steady_state(t.body, t.elevator);
  const auto f = [&model](double time, const AircraftState<double>& s) {
    return model.derivative(time, s);
  };
  // Free response after the doublet and the Pade pole (2/tau ~ 18/s) have died out.
  const double dt = 0.005, t0 = 1.6, t1 = 5.6;
  std::vector<double> tau, ys;
  for (long k = 0; (k + 1) * dt <= t1 + 1e-9; ++k) {
    x = rk4_step(f, k * dt, x, dt);
    const double time = (k + 1) * dt;
    if (time >= t0 - 1e-9) {
      tau.push_back(time - t0);
      ys.push_back(angle_of_attack<double>(aircraft_model::Body::get(x)) - t.alpha);
    }
  }
  const Eigen::VectorXd y = Eigen::Map<Eigen::VectorXd>(ys.data(), ys.size());
  const test::Fit fit = test::fit_damped_sinusoid(tau, y);
  const double omega = std::hypot(fit.sigma, fit.omega_d), zeta = -fit.sigma / omega;
  const test::Hand hand = test::hand_short_period(in, setup, kSpeed, kAltitude);
  const LinearModel lin = linearize(db, setup, t);
  INFO("fit: omega_n " << omega << " rad/s, zeta " << zeta << ", rms " << fit.rms << " rad (peak "
                       << y.cwiseAbs().maxCoeff() << ")");
  INFO("second order (hand): omega_n " << hand.omega << ", zeta " << hand.zeta);
  INFO("linearisation: omega_n " << lin.short_period_frequency << ", zeta "
                                 << lin.short_period_damping);
  CHECK(fit.rms < 1e-3 * y.cwiseAbs().maxCoeff());  // the model fits the response
  // The bar, 2 %: the two-state model leaves out speed and attitude coupling, the
  // Pade pole and the tail's rotation at the trim alpha.
  CHECK(omega == Approx(hand.omega).epsilon(0.02));
  CHECK(zeta == Approx(hand.zeta).epsilon(0.02));
  // The linearisation is the small-amplitude limit of the same model: the fit's own
  // simplifications (a line for the phugoid's alpha trace) leave 0.5 %.
  CHECK(omega == Approx(lin.short_period_frequency).epsilon(0.005));
  CHECK(zeta == Approx(lin.short_period_damping).epsilon(0.005));
}

TEST_CASE("linearization: A is the full model's Jacobian, B its input derivative",
          "[linearization]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  const TrimResult t = level_trim(db, setup);
  const LinearModel lin = linearize(db, setup, t);
  const AircraftModel model(db, setup, trim_inputs(t));
  const AircraftState<double> x0 = model.steady_state(t.body, t.elevator);
  const int idx[kLinearStates] = {rb::kU,   rb::kV,     rb::kW,
                                  rb::kP,   rb::kQ,     rb::kR,
                                  rb::kPhi, rb::kTheta, aircraft_model::Downwash::kBegin};
  // Central differences, step 1e-5 (m/s or rad): truncation ~1e-10 f''', rounding
  // ~1e-16 |f| / 1e-5; bar 1e-6 of the column scale.
  for (int j = 0; j < kLinearStates; ++j) {
    AircraftState<double> up = x0, down = x0;
    up[idx[j]] += 1e-5;
    down[idx[j]] -= 1e-5;
    const AircraftState<double> col =
        (model.derivative(0.0, up) - model.derivative(0.0, down)) / 2e-5;
    double scale = 1e-3;
    for (int i = 0; i < kLinearStates; ++i) scale = std::max(scale, std::abs(col[idx[i]]));
    for (int i = 0; i < kLinearStates; ++i) {
      INFO("A(" << i << "," << j << ")");
      CHECK(lin.a(i, j) == Approx(col[idx[i]]).margin(1e-6 * scale));
    }
  }
  // B's elevator column against the hand derivative of q': qS cbar Cm_de / Iyy.
  const LinearDatabaseInput in = uiuc_twin_otter_linear();
  const double rho = standard_atmosphere(kAltitude).density_kg_m3;
  const double qsc = 0.5 * rho * kSpeed * kSpeed * in.wing.area * in.wing.chord;
  // The build-up matches Cm_de at the reference point (alpha = de = 0); at the trim the tail
  // is rotated by a few degrees: 1 %.
  CHECK(lin.b(4, 0) == Approx(qsc * in.totals.cm_elevator / setup.mass.iyy).epsilon(0.01));
  // Thrust along x through the cg: only u' moves, by qS/m per unit CT.
  CHECK(lin.b(0, 3) == Approx(qsc / in.wing.chord / setup.mass.mass).epsilon(1e-6));
  CHECK(std::abs(lin.b(4, 3)) < 1e-6);
  // Eigenvalues: sorted, conjugate pairs, a stable short period.
  REQUIRE(lin.eigenvalues.size() == static_cast<std::size_t>(kLinearStates));
  for (std::size_t i = 1; i < lin.eigenvalues.size(); ++i)
    CHECK(lin.eigenvalues[i - 1].real() <= lin.eigenvalues[i].real());
  CHECK(lin.short_period.real() < 0.0);
}

TEST_CASE("short period analysis: derivatives, modes and step response", "[linearization]") {
  const LinearDatabaseInput in = uiuc_twin_otter_linear();
  const AeroDatabase db = make_linear_database(in);
  const AircraftSetup setup = twin_otter();
  const TrimResult t = level_trim(db, setup);
  const ShortPeriodDerivatives d = short_period_derivatives(db, setup, t);
  const test::Hand hand = test::hand_short_period(in, setup, kSpeed, kAltitude);
  // The build-up's derivatives at trim against the totals (exact at alpha = de = 0; the trim
  // is at a few degrees, where the tail's rotation moves them): 2 %; M_ad and Z_ad come from
  // the hand's small-angle tail slope: 3 %.
  CHECK(d.z_alpha == Approx(hand.za).epsilon(0.02));
  CHECK(d.m_alpha == Approx(hand.ma).epsilon(0.02));
  CHECK(d.z_q == Approx(hand.zq).epsilon(0.02));
  CHECK(d.m_q == Approx(hand.mq).epsilon(0.02));
  CHECK(d.m_alpha_dot == Approx(hand.mad).epsilon(0.03));
  CHECK(d.z_alpha_dot == Approx(hand.zad).epsilon(0.03));

  const ShortPeriodAnalysis sp = short_period(d);
  const LinearModel lin = linearize(db, setup, t);
  INFO("two-state: omega_n " << sp.frequency << ", zeta " << sp.damping << "; linearised "
                             << lin.short_period_frequency << ", " << lin.short_period_damping);
  CHECK(sp.frequency == Approx(lin.short_period_frequency).epsilon(0.02));
  CHECK(sp.damping == Approx(lin.short_period_damping).epsilon(0.02));
  CHECK(sp.frequency == Approx(hand.omega).epsilon(0.01));

  // Step response against the closed form of (n1 s + n0)/(s^2 + 2 zeta w s + w^2):
  //   y = y_ss - e^(-s t) [y_ss cos(wd t) + ((s y_ss - n1)/wd) sin(wd t)],  y_ss = n0/w^2
  const double v = d.airspeed, den = v - d.z_alpha_dot;
  const double a11 = d.z_alpha / den, a12 = (v + d.z_q) / den, b1 = d.z_elevator / den;
  const double a21 = d.m_alpha + d.m_alpha_dot * a11, a22 = d.m_q + d.m_alpha_dot * a12;
  const double b2 = d.m_elevator + d.m_alpha_dot * b1;
  const double w = sp.frequency, s = sp.damping * w,
               wd = w * std::sqrt(1 - sp.damping * sp.damping);
  REQUIRE(sp.damping < 1.0);
  const auto check = [&](const StepValue& got, double n1, double n0, const char* what) {
    const double yss = n0 / (w * w);
    const auto y = [&](double time) {
      return yss - std::exp(-s * time) *
                       (yss * std::cos(wd * time) + (s * yss - n1) / wd * std::sin(wd * time));
    };
    INFO(what << ": ss " << got.steady_state << " peak " << got.peak << " at " << got.peak_time);
    CHECK(got.steady_state == Approx(yss).epsilon(1e-12));
    // The peak: y' = 0 at tan(wd t) = n1 wd / (n1 s - (s^2 + wd^2) y_ss)... found here by a
    // 10-us scan of the closed form; the code scans its RK4 solution at 0.1 ms.
    double best = 0.0, best_t = 0.0;
    for (double time = 1e-5; time < 10.0; time += 1e-5)
      if (std::abs(y(time)) > std::abs(best)) best = y(time), best_t = time;
    if (std::abs(best) > std::abs(yss) * (1 + 1e-9)) {
      CHECK(got.peak == Approx(best).epsilon(1e-7));  // flat at the peak: (dt)^2 w^2
      CHECK(got.peak_time == Approx(best_t).margin(1.1e-4));
    } else {
      CHECK(got.peak == got.steady_state);
    }
  };
  check(sp.alpha, b1, a12 * b2 - a22 * b1, "alpha");
  check(sp.pitch_rate, b2, a21 * b1 - a11 * b2, "q");
  const double ka = 1 - d.depsilon_dalpha, kq = d.tail_arm / v;
  check(sp.alpha_tail, ka * b1 + kq * b2, ka * (a12 * b2 - a22 * b1) + kq * (a21 * b1 - a11 * b2),
        "alpha_t");
  // Signs: a trailing-edge-down step pitches the nose down.
  CHECK(sp.alpha.steady_state < 0.0);
  CHECK(sp.pitch_rate.steady_state < 0.0);
}

TEST_CASE("linear analysis against the nonlinear response to a small elevator step",
          "[linearization]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  const TrimResult t = level_trim(db, setup);
  const double a = 0.1 * units::kDegree;  // trailing edge down, from t = 0
  AircraftInputs inputs = trim_inputs(t);
  inputs.pitch = time_table("pitch", "rad", {0.0}, {t.elevator + a});
  const AircraftModel model(db, setup, inputs);
  AircraftState<double> x = model.steady_state(t.body, t.elevator);
  const auto f = [&model](double time, const AircraftState<double>& s) {
    return model.derivative(time, s);
  };
  const LinearModel lin = linearize(db, setup, t);
  using Vec = Eigen::Matrix<double, kLinearStates, 1>;
  const Vec forcing = lin.b.col(0) * a;
  const auto g = [&](double, const Vec& s) -> Vec { return lin.a * s + forcing; };
  // The two-state model's alpha step response in closed form (see the test above).
  const ShortPeriodDerivatives d = short_period_derivatives(db, setup, t);
  const ShortPeriodAnalysis sp = short_period(d);
  const double v = d.airspeed, den = v - d.z_alpha_dot;
  const double a12 = (v + d.z_q) / den, b1 = d.z_elevator / den;
  const double a22 = d.m_q + d.m_alpha_dot * a12, b2 = d.m_elevator + d.m_alpha_dot * b1;
  const double n1 = b1, n0 = a12 * b2 - a22 * b1, w = sp.frequency, s = sp.damping * w;
  const double wd = w * std::sqrt(1 - sp.damping * sp.damping), yss = n0 / (w * w);
  const auto two_state = [&](double time) {
    return a * (yss - std::exp(-s * time) *
                          (yss * std::cos(wd * time) + (s * yss - n1) / wd * std::sin(wd * time)));
  };
  Vec dx = Vec::Zero();
  const double dt = 0.005, u0 = t.body[rb::kU], w0 = t.body[rb::kW], v2 = u0 * u0 + w0 * w0;
  double worst_linear = 0.0, worst_two_state = 0.0, peak = 0.0;
  for (long k = 0; k < 800; ++k) {  // 4 s
    x = rk4_step(f, k * dt, x, dt);
    dx = rk4_step(g, k * dt, dx, dt);
    const double time = (k + 1) * dt;
    const double nonlinear = angle_of_attack<double>(aircraft_model::Body::get(x)) - t.alpha;
    const double linear = (u0 * dx[2] - w0 * dx[0]) / v2;  // d alpha = (u dw - w du)/V^2
    worst_linear = std::max(worst_linear, std::abs(nonlinear - linear));
    peak = std::max(peak, std::abs(nonlinear));
    if (time <= 1.5 + 1e-9)
      worst_two_state = std::max(worst_two_state, std::abs(nonlinear - two_state(time)));
  }
  INFO("alpha: linearised vs nonlinear worst " << worst_linear / peak << " of the largest " << peak
                                               << " rad; two-state vs nonlinear to 1.5 s worst "
                                               << worst_two_state / std::abs(a * yss)
                                               << " of its steady state");
  // Linearisation: the difference is second order in the 0.1-deg step plus the density
  // gradient A leaves out (the aircraft sinks a few cm): measured 1e-3 of the response over
  // 4 s; bar 0.5 %.
  CHECK(worst_linear < 5e-3 * peak);
  // The two-state model over the short-period transient (to 1.5 s, before the phugoid's
  // speed change moves alpha): its 1.3 % frequency error and the speed coupling it leaves
  // out; bar 3 % of its steady state.
  CHECK(worst_two_state < 0.03 * std::abs(a * yss));
}

TEST_CASE("step response comparison: two-state, linearised and nonlinear peaks",
          "[linearization]") {
  const AeroDatabase db = make_linear_database(uiuc_twin_otter_linear());
  const AircraftSetup setup = twin_otter();
  const TrimResult t = level_trim(db, setup);
  const double step = 0.1 * units::kDegree;
  const StepComparison c = compare_step_response(db, setup, t, step, 3.0);
  const auto show = [](const char* name, const StepPeaks& p) {
    return std::string(name) + ": alpha " + std::to_string(p.alpha.peak / units::kDegree) +
           " deg at " + std::to_string(p.alpha.peak_time) + " s, q " +
           std::to_string(p.pitch_rate.peak / units::kDegree) + " deg/s at " +
           std::to_string(p.pitch_rate.peak_time) + " s, alpha_t " +
           std::to_string(p.alpha_tail.peak / units::kDegree) + " deg at " +
           std::to_string(p.alpha_tail.peak_time) + " s";
  };
  INFO(show("two-state", c.two_state) << "\n"
                                      << show("linearised", c.linearized) << "\n"
                                      << show("nonlinear", c.nonlinear));
  // The pitch-rate peak is the short-period overshoot, 0.3-1 s after the step: the
  // linearisation matches the nonlinear run to second order in the 0.1-deg step (bar 0.5 %,
  // as the 4-s alpha comparison above; one 5-ms sample in time), the two-state model to its
  // 1.3 % frequency error and the speed coupling it leaves out (bar 3 %, 0.05 s).
  CHECK(c.linearized.pitch_rate.peak == Approx(c.nonlinear.pitch_rate.peak).epsilon(5e-3));
  CHECK(c.linearized.pitch_rate.peak_time ==
        Approx(c.nonlinear.pitch_rate.peak_time).margin(0.0051));
  CHECK(c.two_state.pitch_rate.peak == Approx(c.nonlinear.pitch_rate.peak).epsilon(0.03));
  CHECK(c.two_state.pitch_rate.peak_time == Approx(c.nonlinear.pitch_rate.peak_time).margin(0.05));
  // alpha and alpha_t: the nonlinear alpha keeps moving with the phugoid (no overshoot, see
  // the test above), so the largest change over 3 s is at the end: the linearisation
  // follows it (0.5 %); alpha_t too, which checks the linearised alpha_t formula.
  CHECK(c.linearized.alpha.peak == Approx(c.nonlinear.alpha.peak).epsilon(5e-3));
  CHECK(c.linearized.alpha_tail.peak == Approx(c.nonlinear.alpha_tail.peak).epsilon(5e-3));
  CHECK(c.linearized.alpha_tail.peak_time ==
        Approx(c.nonlinear.alpha_tail.peak_time).margin(0.0051));
  // Signs: a trailing-edge-down step pitches nose down.
  CHECK(c.nonlinear.pitch_rate.peak < 0.0);
  CHECK(c.nonlinear.alpha.peak < 0.0);
  CHECK(c.two_state.alpha.peak < 0.0);
}

#pragma once
// Test references for the short period: the level trim they are taken at, the analytic
// two-state model written out by hand from a linear database's input
// (simulator/linear_database.h), and a least-squares fit of a damped sinusoid to a
// simulated response (its frequency and damping).

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/atmosphere.h"
#include "simulator/aircraft_model.h"
#include "simulator/linear_database.h"
#include "simulator/trim.h"

namespace tailsim::simulator::test {

/// The level trim at true airspeed `speed` (m/s) and `altitude` (m); the test stops unless
/// it converges.
inline TrimResult level_trim(const AeroDatabase& db, const AircraftSetup& s, double speed,
                             double altitude) {
  TrimRequest r;
  r.airspeed = speed;
  r.altitude = altitude;
  const TrimResult t = trim(db, s, r);
  REQUIRE(t.status == TrimStatus::converged);
  return t;
}

// The analytic two-state short period (seed Ch. 4) from the fixture's own numbers, written
// out by hand: totals for Z_a, Z_q, M_a, M_q; the lagged downwash's alpha-dot terms through
// the tail at small angles, dCZ_t/d alpha_t ~ -k a_t, C_ad = h dCZ_t eps_a tau (per rad/s).
struct Hand {
  double za, zq, zad, ma, mq, mad, omega, zeta;
};
inline Hand hand_short_period(const LinearDatabaseInput& in, const AircraftSetup& setup,
                              double speed, double altitude) {
  const LinearDerivatives& d = in.totals;
  const double rho = standard_atmosphere(altitude).density_kg_m3;
  const double qs = 0.5 * rho * speed * speed * in.wing.area, c = in.wing.chord;
  const double m = setup.mass.mass, iyy = setup.mass.iyy, v = speed;
  const double k = in.clean.eta * in.tail.area / in.wing.area, h = in.tail.arm / c;
  const double tau = in.tail.downwash_lag_length / v;
  const double cz_ad = -k * in.clean.lift_slope * in.depsilon_dalpha * tau;
  Hand o;
  o.za = qs * d.cz_alpha / m;
  o.zq = qs * d.cz_q * c / (2 * v) / m;
  o.zad = qs * cz_ad / m;
  o.ma = qs * c * d.cm_alpha / iyy;
  o.mq = qs * c * d.cm_q * c / (2 * v) / iyy;
  o.mad = qs * c * h * cz_ad / iyy;
  const double a11 = o.za / (v - o.zad), a12 = (v + o.zq) / (v - o.zad);
  const double trace = a11 + o.mq + o.mad * a12;
  const double det = a11 * (o.mq + o.mad * a12) - a12 * (o.ma + o.mad * a11);
  o.omega = std::sqrt(det);
  o.zeta = -trace / (2 * o.omega);
  return o;
}

// Least-squares fit of y(tau) = e^(s tau)(A cos w tau + B sin w tau) + c0 + c1 tau: for each
// (s, w) the amplitudes are linear (variable projection); a coarse grid, then Gauss-Newton on
// (s, w) with central-difference derivatives of the projected residual.
struct Fit {
  double sigma, omega_d, rms;
};
inline Eigen::VectorXd projected(const std::vector<double>& tau, const Eigen::VectorXd& y, double s,
                                 double w) {
  Eigen::MatrixXd basis(y.size(), 4);
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    const double t = tau[i], e = std::exp(s * t);
    basis.row(i) << e * std::cos(w * t), e * std::sin(w * t), 1.0, t;
  }
  return y - basis * basis.colPivHouseholderQr().solve(y);
}
inline Fit fit_damped_sinusoid(const std::vector<double>& tau, const Eigen::VectorXd& y) {
  double bs = -1.0, bw = 1.0, best = INFINITY;
  for (double s = -6.0; s < 0.0; s += 0.05)
    for (double w = 0.5; w < 8.0; w += 0.05) {
      const double r = projected(tau, y, s, w).squaredNorm();
      if (r < best) best = r, bs = s, bw = w;
    }
  Eigen::Vector2d p(bs, bw);
  for (int it = 0; it < 30; ++it) {
    const Eigen::VectorXd r = projected(tau, y, p[0], p[1]);
    Eigen::MatrixXd j(y.size(), 2);
    const double h = 1e-6;
    j.col(0) = (projected(tau, y, p[0] + h, p[1]) - projected(tau, y, p[0] - h, p[1])) / (2 * h);
    j.col(1) = (projected(tau, y, p[0], p[1] + h) - projected(tau, y, p[0], p[1] - h)) / (2 * h);
    const Eigen::Vector2d step = -j.colPivHouseholderQr().solve(r);
    p += step;
    if (step.norm() < 1e-12) break;
  }
  const Eigen::VectorXd r = projected(tau, y, p[0], p[1]);
  return {p[0], p[1], std::sqrt(r.squaredNorm() / static_cast<double>(y.size()))};
}

}  // namespace tailsim::simulator::test

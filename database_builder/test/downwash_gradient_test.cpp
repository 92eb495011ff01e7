// d eps/d alpha derived from the eps table (downwash_gradient.h): exact for a quadratic,
// and consistent with the eps table through tailsim's lag (simulator/downwash_lag.h).
#include "database_builder/downwash_gradient.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "core/units.h"
#include "database_builder/downwash.h"
#include "simulator/downwash_lag.h"

namespace {

using namespace tailsim;
using namespace tailsim::database_builder;
constexpr double kDeg = units::kDegree;

// The wing of downwash_test.cpp: CL = 0.085 (alpha + 2.5) + dCL(flap) (1 + 0.01 alpha).
GriddedTable wing_lift() {
  std::vector<double> a, f = {0.0, 5 * kDeg, 10 * kDeg, 20 * kDeg}, v;
  const std::vector<double> dcl = {0.0, 0.15, 0.3, 0.55};
  for (int d = -20; d <= 20; ++d) a.push_back(d * kDeg);
  for (int d = -20; d <= 20; ++d)
    for (const double x : dcl) v.push_back(0.085 * (d + 2.5) + x * (1.0 + 0.01 * d));
  return GriddedTable("wing_CL", "1", "synthetic linear wing lift",
                      {Axis{"alpha", "rad", a}, Axis{"flap", "rad", f}}, v);
}

// The database's downwash grid: alpha every 2 deg, thrust and speed as a build has them.
DownwashTables datcom_downwash() {
  DownwashGrid grid;
  for (int d = -10; d <= 16; d += 2) grid.alpha.push_back(d * kDeg);
  grid.thrust = {0.0, 0.1};
  grid.speed = {50.0};
  return build_downwash(wing_lift(), {}, {}, grid);
}

}  // namespace

TEST_CASE("the gradient is the eps table's slope in every cell, 0 outside", "[downwash]") {
  // Uneven alpha spacing, a second axis with other values: eps at the breakpoints only.
  const std::vector<double> alpha{-0.2, -0.15, -0.05, 0.0, 0.12, 0.2, 0.31};
  const std::vector<double> flap{0.0, 0.35};
  std::vector<double> v;
  for (double a : alpha)
    for (double f : flap) v.push_back(0.01 + f + (0.4 - f) * a + (1.5 + 2 * f) * a * a * a);
  const GriddedTable eps("epsilon", "rad", "cubic at the breakpoints",
                         {Axis{"alpha", "rad", alpha, OutOfRange::clamp},
                          Axis{"flap", "rad", flap, OutOfRange::clamp}},
                         v);
  const GriddedTable g = alpha_gradient(eps, "depsilon_dalpha", "test");
  CHECK(g.name() == "depsilon_dalpha");
  CHECK(g.unit() == "1");
  CHECK(g.grid().axis(1).breakpoints == flap);
  const double d = 1e-3 * 0.05;  // 1e-3 of the narrowest cell
  for (std::size_t j = 0; j < flap.size(); ++j)
    for (std::size_t i = 0; i + 1 < alpha.size(); ++i) {
      const double slope =
          (v[(i + 1) * 2 + j] - v[i * 2 + j]) / (alpha[i + 1] - alpha[i]);  // by hand
      // Anywhere in the cell but within d of its ends: the slope, to rounding.
      for (double t : {0.001, 0.3, 0.5, 0.999}) {
        const double a = alpha[i] + 2 * d + t * (alpha[i + 1] - alpha[i] - 4 * d);
        CHECK(g(a, flap[j]) == Approx(slope).epsilon(1e-12));
      }
      // At a breakpoint between two cells: the mean of their slopes.
      if (i > 0) {
        const double before = (v[i * 2 + j] - v[(i - 1) * 2 + j]) / (alpha[i] - alpha[i - 1]);
        CHECK(g(alpha[i], flap[j]) == Approx(0.5 * (before + slope)).epsilon(1e-12));
      }
    }
  // Outside the table eps is held, so its slope is 0.
  CHECK(g(-0.3, 0.0) == 0.0);
  CHECK(g(0.5, 0.35) == 0.0);
  // A single alpha breakpoint: eps does not depend on alpha.
  const GriddedTable flat("epsilon", "rad", "flat", {Axis{"alpha", "rad", {0.0}}}, {0.02});
  CHECK(alpha_gradient(flat, "depsilon_dalpha", "").values() == std::vector<double>{0.0});
}

// The integral of a table over its first axis from lo to hi at the others' values
// `rest` (exact: the table is linear between its breakpoints).
double integral(const GriddedTable& t, double lo, double hi, double f, double ct, double v) {
  std::vector<double> knots{lo, hi};
  for (double b : t.grid().axis(0).breakpoints)
    if (b > lo && b < hi) knots.push_back(b);
  std::sort(knots.begin(), knots.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < knots.size(); ++i)
    sum += 0.5 * (knots[i + 1] - knots[i]) * (t(knots[i], f, ct, v) + t(knots[i + 1], f, ct, v));
  return sum;
}

TEST_CASE("the lag's input integrates to the eps table's change, DATCOM's did not", "[downwash]") {
  // DATCOM's downwash with power (the SEDPWR chart puts kinks in eps): from mid-cell to
  // mid-cell anywhere, the integral of the gradient is the change of eps.
  const DownwashTables t = datcom_downwash();
  const GriddedTable g = alpha_gradient(t.epsilon, "depsilon_dalpha", "");
  const std::vector<double>& a = t.epsilon.grid().axis(0).breakpoints;
  double worst = 0.0, worst_datcom = 0.0;
  for (double f : t.epsilon.grid().axis(1).breakpoints)
    for (double ct : {0.0, 0.1})
      for (std::size_t i = 0; i + 2 < a.size(); ++i) {
        const double lo = 0.5 * (a[i] + a[i + 1]), hi = 0.5 * (a[i + 1] + a[i + 2]);
        const double change = t.epsilon(hi, f, ct, 50.0) - t.epsilon(lo, f, ct, 50.0);
        worst = std::max(worst, std::abs(integral(g, lo, hi, f, ct, 50.0) - change));
        worst_datcom = std::max(worst_datcom,
                                std::abs(integral(t.gradient, lo, hi, f, ct, 50.0) / change - 1.0));
      }
  CHECK(worst < 1e-15);
  // The analytic gradient this replaces misses a cell's change by several per cent.
  INFO("DATCOM's analytic gradient misses by up to " << worst_datcom);
  CHECK(worst_datcom > 0.03);
}

TEST_CASE("through tailsim's lag, a ramp in alpha reaches the tail as the delayed eps",
          "[downwash]") {
  // alpha ramps 0.5 -> 2.5 deg over 0.5 s at flaps 20 with power, then holds (the
  // issue's case, across a breakpoint at 2 deg). The lag (simulator/downwash_lag.h) with
  // tau = l/V, RK4 at 1 ms, against the exact delay e(t) = eps_lag(t) - eps(alpha(t - tau)).
  // From the lag equation, the integral of e over the run is (tau/2)(d eps - G), G the
  // integral of the gradient along the path: 0 when the two tables agree (the Pade
  // approximation's own error integrates to 0), half the mismatch otherwise.
  const DownwashTables t = datcom_downwash();
  const GriddedTable g = alpha_gradient(t.epsilon, "depsilon_dalpha", "");
  const double flap = 20 * kDeg, ct = 0.1, v = 50.0, tau = 7.7 / v;
  const double a0 = 0.5 * kDeg, rate = 2 * kDeg / 0.5;
  const auto alpha = [&](double time) { return a0 + std::clamp(rate * time, 0.0, 2 * kDeg); };
  const auto alpha_rate = [&](double time) { return time >= 0.0 && time < 0.5 ? rate : 0.0; };
  struct Run {
    double end, worst, integral;
  };
  const auto run = [&](const GriddedTable& gradient) {
    const auto f = [&](double time, double lag) {
      const double a = alpha(time);
      return simulator::downwash_lag_derivative(lag, t.epsilon(a, flap, ct, v),
                                                gradient(a, flap, ct, v) * alpha_rate(time), tau);
    };
    Run r{t.epsilon(a0, flap, ct, v), 0.0, 0.0};
    double& lag = r.end;
    const double dt = 1e-4;  // the ramp's corners fall on steps
    for (int n = 0; n < 40000; ++n) {
      const double time = n * dt;
      const double k1 = f(time, lag), k2 = f(time + dt / 2, lag + dt / 2 * k1),
                   k3 = f(time + dt / 2, lag + dt / 2 * k2), k4 = f(time + dt, lag + dt * k3);
      lag += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      const double now = time + dt;
      const double e = lag - t.epsilon(alpha(now - tau), flap, ct, v);
      r.integral += dt * e;
      if (now > 3 * tau) r.worst = std::max(r.worst, std::abs(e));
    }
    return r;
  };
  const double change = t.epsilon(alpha(1.0), flap, ct, v) - t.epsilon(a0, flap, ct, v);
  const Run ours = run(g), datcom = run(t.gradient);
  INFO("integral of e over tau d eps: " << ours.integral / (tau * change) << " (DATCOM's "
                                        << datcom.integral / (tau * change) << "); worst e "
                                        << ours.worst / change << " of the change");
  CHECK(ours.end == Approx(t.epsilon(alpha(1.0), flap, ct, v)).epsilon(1e-12));
  // Seen: 1.6e-5 (the 1e-4-s quadrature of e), DATCOM's analytic gradient -8.7e-3 (it
  // misses the change of eps along this path by 1.7 %).
  CHECK(std::abs(ours.integral) < 1e-4 * tau * change);
  CHECK(std::abs(datcom.integral) > 2e-3 * tau * change);
  // Pointwise, the Pade approximation's transients at the ramp's corners (seen 4.2 %).
  CHECK(ours.worst < 0.06 * change);
}

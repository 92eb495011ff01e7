#include "database_builder/downwash.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "core/input_error.h"

namespace tailsim::database_builder {
namespace {

using units::kDegree;
constexpr double kPi = std::numbers::pi;
// Seed Appendix E: the method is not valid past stall, so the tables stop at +-16 deg.
constexpr double kAlphaLimit = 16.0 * kDegree;
// Simpson step for the integral of de/da; 0.05 deg keeps the quadrature error far below
// 1e-9 rad for the smooth vortex integrand (its kinks are only those of the lift table).
constexpr double kQuadratureStep = 0.05 * kDegree;
// Half-step of the central difference of the (piecewise-linear) lift table: exact on a
// linear cell up to rounding, the mean of both cells' slopes on a breakpoint.
constexpr double kSlopeStep = 1e-5;
// Half-step in e_off of the central difference of the (bilinear) SEDPWR chart: exact inside
// a cell, the mean of both cells' slopes on a breakpoint.
constexpr double kChartStep = 1e-6;

InputError downwash_error(const std::string& channel, std::string problem, std::string fix) {
  InputLocation where;
  where.channel = channel;
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

double lift(const GriddedTable& wing, double alpha, double flap) { return wing(alpha, flap); }

double lift_slope(const GriddedTable& wing, double alpha, double flap) {
  const std::vector<double>& a = wing.grid().axis(0).breakpoints;
  const double lo = std::max(a.front(), alpha - kSlopeStep);
  const double hi = std::min(a.back(), alpha + kSlopeStep);
  return (lift(wing, hi, flap) - lift(wing, lo, flap)) / (hi - lo);
}

// Zero of the clean column: linear inside the first cell whose ends change sign, which is
// exact for the multilinear lift table.
double zero_lift_alpha(const GriddedTable& wing) {
  const std::vector<double>& a = wing.grid().axis(0).breakpoints;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    const double c0 = lift(wing, a[i], 0.0), c1 = lift(wing, a[i + 1], 0.0);
    if (c0 == 0.0) return a[i];
    if ((c0 < 0.0) != (c1 < 0.0)) return a[i] - c0 * (a[i + 1] - a[i]) / (c1 - c0);
  }
  throw downwash_error(wing.name(), "the clean wing lift (flap 0) does not cross zero",
                       "give wing lift over an alpha range that includes zero lift");
}

void check_inputs(const GriddedTable& wing, const DownwashGrid& grid) {
  const auto& axes = wing.grid().axes();
  const auto has_clean_flap = [&] {
    const std::vector<double>& f = axes[1].breakpoints;
    return f.front() >= 0.0 && std::find(f.begin(), f.end(), 0.0) != f.end();
  };
  if (axes.size() != 2 || axes[0].unit != "rad" || axes[1].unit != "rad" || !has_clean_flap())
    throw downwash_error(wing.name(),
                         "wing lift needs axes (alpha, flap) in rad, flaps >= 0 "
                         "with a breakpoint at 0",
                         "give the wing CL over alpha and flap deflection in rad");
  for (const double a : grid.alpha)
    if (!(std::abs(a) <= kAlphaLimit))
      throw downwash_error("alpha",
                           fmt::format("alpha {} deg is outside +-16 deg, where the "
                                       "DATCOM vortex method holds",
                                       units::rad_to_deg(a)),
                           "keep the downwash alpha breakpoints within +-16 deg");
  for (const double v : grid.speed)
    if (!(v > 0.0))
      throw downwash_error("V", fmt::format("airspeed breakpoint {} m/s is not positive", v),
                           "give positive airspeed breakpoints");
}

// e_v(alpha): composite Simpson of de/da from the zero-lift alpha.
double vortex_downwash(const DownwashGeometry& g, const GriddedTable& wing, double alpha0,
                       double alpha) {
  const auto integrand = [&](double a) {
    return downwash_gradient_at_tail(g, a, lift(wing, a, 0.0));
  };
  const double span = alpha - alpha0;
  const std::size_t n =
      2 * std::max<std::size_t>(
              1, static_cast<std::size_t>(std::ceil(std::abs(span) / (2 * kQuadratureStep))));
  const double h = span / static_cast<double>(n);
  double sum = integrand(alpha0) + integrand(alpha);
  for (std::size_t k = 1; k < n; ++k)
    sum += (k % 2 == 1 ? 4.0 : 2.0) * integrand(alpha0 + static_cast<double>(k) * h);
  return sum * h / 3.0;
}

Axis axis(std::string name, std::string unit, std::vector<double> b, OutOfRange policy) {
  return Axis{std::move(name), std::move(unit), std::move(b), policy};
}

}  // namespace

GriddedTable sedpwr_table() {
  // DATCOM Fig. 4.6.3-15A: rows e_off = 1, 2, 3, 4, 5, 6, 8, 10 deg; columns x = 0 .. 1.4.
  const std::vector<double> e_off_deg = {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0};
  const std::vector<double> chart = {0.0, 0.28, 0.43, 0.52, 0.6,  0.61, 0.62, 0.62,  // 1 deg
                                     0.0, 0.5,  0.78, 0.92, 1.05, 1.13, 1.2,  1.25,  // 2
                                     0.0, 0.7,  1.05, 1.28, 1.48, 1.6,  1.7,  1.78,  // 3
                                     0.0, 0.9,  1.32, 1.6,  1.82, 2.0,  2.13, 2.25,  // 4
                                     0.0, 1.08, 1.6,  1.95, 2.2,  2.4,  2.54, 2.66,  // 5
                                     0.0, 1.17, 1.8,  2.2,  2.47, 2.68, 2.87, 3.01,  // 6
                                     0.0, 1.4,  2.1,  2.57, 2.87, 3.12, 3.31, 3.48,  // 8
                                     0.0, 1.5,  2.25, 2.77, 3.1,  3.37, 3.6,  3.8};  // 10
  std::vector<double> e_off;
  for (const double e : e_off_deg) e_off.push_back(e * kDegree);
  std::vector<double> s;
  for (const double c : chart) s.push_back(c / 4.0);
  return GriddedTable("sedpwr", "1",
                      "DATCOM Fig. 4.6.3-15 (several engines) / 4, as Digital DATCOM "
                      "tabulates it (PRPWEF)",
                      {axis("epsilon_power_off", "rad", std::move(e_off), OutOfRange::extrapolate),
                       axis("thrust_parameter", "1", {0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4},
                            OutOfRange::extrapolate)},
                      std::move(s));
}

double downwash_gradient_far(const DownwashGeometry& g) {
  return 2.0 * g.lift_slope / (kPi * g.aspect_ratio);
}

double downwash_gradient_vortex_plane(const DownwashGeometry& g) {
  const double A = g.aspect_ratio;
  const double far = downwash_gradient_far(g);
  const double t =
      2.0 * g.tail_distance / g.span + std::sqrt(0.5 * (std::sqrt(1.0 + 4.0 / (A * A)) - 1.0));
  return far + (1.0 - far) / (A * t * std::sqrt(1.0 + t * t));
}

VortexAtTail vortex_at_tail(const DownwashGeometry& g, double alpha, double wing_cl) {
  const double A = g.aspect_ratio, b = g.span, l = g.effective_tail_distance;
  const double height =
      g.tail_height - l * (alpha - 0.41 * wing_cl / (kPi * A)) - 0.5 * b * std::tan(g.dihedral);
  const double rolled_up_span =
      (0.78 + 0.10 * (g.taper_ratio - 0.4) + 0.003 * units::rad_to_deg(g.sweep_quarter_chord)) * b;
  // x_ru = 0.56 A/|CL| semispans; past it the sheet is rolled up and b_v = b_vr.
  const double fraction = std::min(1.0, l * std::abs(wing_cl) / (0.5 * b * 0.56 * A));
  return {height, b - (b - rolled_up_span) * std::sqrt(fraction)};
}

double downwash_gradient_at_tail(const DownwashGeometry& g, double alpha, double wing_cl) {
  const VortexAtTail v = vortex_at_tail(g, alpha, wing_cl);
  const double r = 2.0 * v.height / v.span;
  return downwash_gradient_vortex_plane(g) / (1.0 + r * r);
}

DownwashTables build_downwash(const GriddedTable& wing_lift, const DownwashGeometry& geometry,
                              const PowerEffect& power, const DownwashGrid& grid) {
  check_inputs(wing_lift, grid);
  const std::vector<double>& flaps = wing_lift.grid().axis(1).breakpoints;
  const double alpha0 = zero_lift_alpha(wing_lift);
  const double flap_factor =
      geometry.flap_chart_value * kDegree /
      (geometry.aspect_ratio * geometry.flap_half_span / (0.5 * geometry.span));
  const double n2d2 =
      power.prop_speed * power.prop_speed * power.prop_diameter * power.prop_diameter;

  const std::size_t na = grid.alpha.size(), nf = flaps.size(), nt = grid.thrust.size(),
                    nv = grid.speed.size();
  std::vector<double> eps, grad;
  eps.reserve(na * nf * nt * nv);
  grad.reserve(na * nf * nt * nv);
  for (const double a : grid.alpha) {
    const double ev = vortex_downwash(geometry, wing_lift, alpha0, a);
    const double gv = downwash_gradient_at_tail(geometry, a, lift(wing_lift, a, 0.0));
    for (const double f : flaps) {
      const double dcl = lift(wing_lift, a, f) - lift(wing_lift, a, 0.0);
      const double off = ev + flap_factor * dcl;
      const double off_gradient =
          gv + flap_factor * (lift_slope(wing_lift, a, f) - lift_slope(wing_lift, a, 0.0));
      const double down = std::min(1.0, f / power.flaps_down);
      // The power increment is gain x SEDPWR + (flaps down) offset, gain linear in flap.
      const double gain =
          power.gain_flaps_up + down * (power.gain_flaps_down - power.gain_flaps_up);
      const double offset = down * power.offset_flaps_down;
      for (const double ct : grid.thrust)
        for (const double v : grid.speed) {
          const double x = n2d2 * ct / (v * v);
          const auto sedpwr = [&](double e) { return std::clamp(power.sedpwr(e, x), 0.0, 1.0); };
          eps.push_back(off + gain * sedpwr(off) + offset);
          // d/dalpha through e_off: the mean of the chart's slopes on either side of e_off.
          const double ds_de =
              (sedpwr(off + kChartStep) - sedpwr(off - kChartStep)) / (2 * kChartStep);
          grad.push_back(off_gradient * (1.0 + gain * ds_de));
        }
    }
  }
  const std::vector<Axis> axes{axis("alpha", "rad", grid.alpha, OutOfRange::clamp),
                               axis("flap", "rad", flaps, OutOfRange::error),
                               axis("CT", "1", grid.thrust, OutOfRange::clamp),
                               axis("V", "m/s", grid.speed, OutOfRange::clamp)};
  GriddedTable epsilon(
      "epsilon", "rad",
      "downwash angle at the tail, DATCOM 4.4.1 vortex method + flap + power (Hiltner 1998 "
      "App. E, DATCOM Fig. 4.6.3-15)",
      axes, std::move(eps));
  GriddedTable gradient("depsilon_dalpha", "1",
                        "downwash gradient at the tail, with the power term's (through the "
                        "power-off downwash)",
                        axes, std::move(grad));
  return {std::move(epsilon), std::move(gradient), alpha0};
}

}  // namespace tailsim::database_builder

#include "simulator/linear_database.h"

#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/units.h"

namespace tailsim::simulator {
namespace {

using units::kDegree;
using units::kFoot;

Axis fixed(const char* name, const char* unit, double value) {
  return Axis{name, unit, {value}, OutOfRange::clamp};
}

Axis line(const char* name, const char* unit, std::vector<double> breakpoints) {
  return Axis{name, unit, std::move(breakpoints), OutOfRange::extrapolate};
}

// The wing's alpha axis: every degree over alpha_r +- 30 deg.
Axis alpha_axis(double alpha_r) {
  std::vector<double> b;
  for (int i = -30; i <= 30; ++i) b.push_back(alpha_r + i * kDegree);
  return line("alpha", "rad", std::move(b));
}

// A table of f over its first axis; the other axes have one breakpoint.
GriddedTable over_alpha(const char* name, const char* unit, std::vector<Axis> axes,
                        const std::function<double(double)>& f) {
  std::vector<double> v;
  for (double a : axes.front().breakpoints) v.push_back(f(a));
  return GriddedTable(name, unit, "linear model (simulator/linear_database.h)", std::move(axes),
                      std::move(v));
}

GriddedTable tail_table(const char* name, const std::function<double(double, double)>& f) {
  const std::vector<double> b{-0.5, 0.5};
  std::vector<double> v;
  for (double at : b)
    for (double de : b) v.push_back(f(at, de));
  return GriddedTable(name, "1", "linear tail (simulator/linear_database.h)",
                      {line("alpha_tail", "rad", b), line("elevator", "rad", b)}, std::move(v));
}

}  // namespace

AeroDatabase make_linear_database(const LinearDatabaseInput& in) {
  const LinearDerivatives& d = in.totals;
  const WingGeometry& w = in.wing;
  const TailGeometry& g = in.tail;
  const double h = g.arm / w.chord;
  const double ar = in.reference_alpha, der = in.reference_elevator;
  const double flow_r = ar - (in.epsilon0 + in.depsilon_dalpha * ar);
  const double sf = std::sin(flow_r), cf = std::cos(flow_r);
  const double k_clean = in.clean.eta * g.area / w.area;
  if (!(std::abs(k_clean * cf) > 0.0))
    throw std::invalid_argument("make_linear_database: the clean tail carries no lift");
  const double lift_de = -d.cz_elevator / (k_clean * cf);
  const double moment_de = (d.cm_elevator - h * d.cz_elevator) / (k_clean * g.chord / w.chord);

  // The clean tail's share at the reference point and its alpha_t slopes.
  const LinearTail& c = in.clean;
  const double cl_r = c.lift_slope * (flow_r + g.incidence - c.zero_lift_angle) + lift_de * der;
  const double cx_t = k_clean * (cl_r * sf - c.drag * cf);
  const double cz_t = -k_clean * (cl_r * cf + c.drag * sf);
  const double cm_t = h * cz_t + k_clean * g.chord / w.chord * moment_de * der;
  const double dcx = k_clean * (c.lift_slope * sf + cl_r * cf + c.drag * sf);
  const double dcz = k_clean * (-c.lift_slope * cf + cl_r * sf - c.drag * cf);
  const double dcm = h * dcz;
  const double wash = 1.0 - in.depsilon_dalpha;

  const Axis flap = fixed("flap", "rad", in.flap);
  const Axis thrust = fixed("thrust_coefficient", "1", in.thrust_coefficient);
  const Axis alpha = alpha_axis(ar);
  const auto config = [&](const char* name, const std::function<double(double)>& f) {
    return over_alpha(name, "1", {alpha, flap, thrust}, f);
  };
  const auto rate = [&](const char* name, double value) {
    return over_alpha(name, "1/rad", {alpha, flap}, [value](double) { return value; });
  };
  WingBodyTables wb{
      config("CX_wb",
             [&](double a) {
               return d.cx0 + d.cx_alpha * a + d.cx_alpha2 * a * a - cx_t - dcx * wash * (a - ar);
             }),
      config("CZ_wb",
             [&](double a) {
               return d.cz0 + d.cz_alpha * a + d.cz_elevator * der - cz_t - dcz * wash * (a - ar);
             }),
      config("Cm_wb",
             [&](double a) {
               return d.cm0 + d.cm_alpha * a + d.cm_elevator * der - cm_t - dcm * wash * (a - ar);
             }),
      rate("CZq_wb", d.cz_q - 2.0 * h * dcz),
      rate("Cmq_wb", d.cm_q - 2.0 * h * dcm),
      config("Cm0_trim_bias", [](double) { return 0.0; })};

  const auto tail = [&](const LinearTail& t, const char* eta_name) {
    const double a_de = lift_de * t.elevator_factor, m_de = moment_de * t.elevator_factor;
    return TailTables{tail_table("CL_t",
                                 [&](double at, double de) {
                                   return t.lift_slope * (at - t.zero_lift_angle) + a_de * de;
                                 }),
                      tail_table("CD_t", [&](double, double) { return t.drag; }),
                      tail_table("Cm_t", [&](double, double de) { return m_de * de; }),
                      tail_table("Ch_t",
                                 [&](double at, double de) {
                                   return t.hinge0 + t.hinge_alpha * at + t.hinge_elevator * de;
                                 }),
                      GriddedTable(eta_name, "1", "linear tail (simulator/linear_database.h)",
                                   {flap, thrust}, {t.eta})};
  };

  const std::vector<Axis> downwash_axes{line("alpha", "rad", {-0.5, 0.5}), flap, thrust,
                                        fixed("airspeed", "m/s", 50.0)};
  DownwashTables downwash{
      over_alpha("epsilon", "rad", downwash_axes,
                 [&](double a) { return in.epsilon0 + in.depsilon_dalpha * a; }),
      over_alpha("depsilon_dalpha", "1", downwash_axes,
                 [&](double) { return in.depsilon_dalpha; })};

  const auto lat = [&](const char* name, double value) {
    return over_alpha(name, "1/rad", {fixed("alpha", "rad", ar), flap},
                      [value](double) { return value; });
  };
  LateralTables lateral{
      lat("CY_beta", d.cy_beta),  lat("CY_p", d.cy_p),        lat("CY_r", d.cy_r),
      lat("CY_da", d.cy_aileron), lat("CY_dr", d.cy_rudder),  lat("Cl_beta", d.cl_beta),
      lat("Cl_p", d.cl_p),        lat("Cl_r", d.cl_r),        lat("Cl_da", d.cl_aileron),
      lat("Cl_dr", d.cl_rudder),  lat("Cn_beta", d.cn_beta),  lat("Cn_p", d.cn_p),
      lat("Cn_r", d.cn_r),        lat("Cn_da", d.cn_aileron), lat("Cn_dr", d.cn_rudder)};

  return AeroDatabase(in.identity, w, g, std::move(wb), tail(in.clean, "eta_t_clean"),
                      tail(in.iced, "eta_t_iced"), std::move(downwash), std::move(lateral));
}

LinearDatabaseInput uiuc_twin_otter_linear() {
  LinearDatabaseInput in;
  in.identity = DatabaseIdentity{
      "uiuc-linear-twin-otter",
      "Linear Twin Otter: UIUC clean derivatives with a separated linear tail",
      DatabaseKind::reference,
      "reference model - not flight-test truth. Totals: UIUC Smart Icing Systems "
      "aircraft.dat (reference-facts §8); wing and tail arm: Hiltner 1998 Table 3.1 and "
      "Appendix E; tail slope, hinge derivatives: seed Appendix D; assumptions in "
      "docs/aero-database.md"};
  in.wing = WingGeometry{420.0 * kFoot * kFoot, 65.0 * kFoot, 6.5 * kFoot, std::nullopt};
  const double tail_area = 97.8 * kFoot * kFoot, tail_chord = 4.8 * kFoot;
  const double arm = 20.37 * kFoot;
  in.tail = TailGeometry{.area = tail_area,
                         .span = 20.7 * kFoot,
                         .chord = tail_chord,
                         .arm = arm,
                         .incidence = 0.0,
                         .elevator_area = 0.3 * tail_area,
                         .elevator_chord = 0.3 * tail_chord,
                         .downwash_lag_length = arm};
  // clang-format off
  in.totals = LinearDerivatives{
      .cx0 = -0.0488, .cx_alpha = 0.223, .cx_alpha2 = 1.659,
      .cz0 = -0.360, .cz_alpha = -5.660, .cz_q = -19.97, .cz_elevator = -0.608,
      .cm0 = 0.040, .cm_alpha = -1.310, .cm_q = -34.2, .cm_elevator = -1.740,
      .cy_beta = -0.6, .cy_p = -0.2, .cy_r = 0.4, .cy_aileron = 0.0, .cy_rudder = 0.15,
      .cl_beta = -0.08, .cl_p = -0.5, .cl_r = 0.06, .cl_aileron = -0.15, .cl_rudder = 0.015,
      .cn_beta = 0.1, .cn_p = -0.06, .cn_r = -0.18, .cn_aileron = -0.001, .cn_rudder = -0.125};
  // clang-format on
  // Helmbold (reference-facts §3): CL_alpha = 2 pi A / (2 + sqrt((2 pi A / cl_alpha)^2 + 4)).
  const double aspect = 4.35, section_slope = 0.0797 / kDegree;
  const double two_pi_a = 2.0 * std::numbers::pi * aspect;
  const double slope = two_pi_a / (2.0 + std::sqrt(std::pow(two_pi_a / section_slope, 2) + 4.0));
  in.clean = LinearTail{.lift_slope = slope,
                        .zero_lift_angle = 0.0,
                        .drag = 0.01,
                        .hinge0 = 0.0,
                        .hinge_alpha = 0.89 * -0.00278 / kDegree,
                        .hinge_elevator = 0.93 * -0.00656 / kDegree,
                        .eta = 1.0,
                        .elevator_factor = 1.0};
  in.iced = in.clean;
  in.epsilon0 = 0.38 * 2.5 * kDegree;
  in.depsilon_dalpha = 0.38;
  return in;
}

}  // namespace tailsim::simulator

#pragma once
/// Wing downwash at the horizontal tail (Hiltner 1998 Appendix E; USAF DATCOM §4.4.1 method 1,
/// trailing-edge separation; §4.6.3 power effects). Angles in rad, lengths in m.
///   (de/da)_inf = 2 CLa / (pi A)                                   (seed: 0.31)
///   (de/da)_v   = (de/da)_inf + (1 - (de/da)_inf) / (A t sqrt(1 + t^2)),
///                 t = 2 l_2/b + sqrt((sqrt(1 + 4/A^2) - 1)/2)       (Fig. 4.4.1-67)
///   de/da       = (de/da)_v / (1 + (2a/b_v)^2)                      (Fig. 4.4.1-68B, point tail)
///   a   = h_H - l_eff (alpha - 0.41 CL/(pi A)) - (b/2) tan(Gamma)  vortex below the tail
///   b_v = b - (b - b_vr) sqrt(min(1, l_eff / ((b/2) x_ru))),  x_ru = 0.56 A / |CL|,
///   b_vr = (0.78 + 0.10 (lambda - 0.4) + 0.003 Lambda_c/4[deg]) b
/// e_v(alpha) is de/da integrated from the clean wing's zero-lift alpha (|alpha| <= 16 deg,
/// the method fails past stall). Flaps add 22.3 deg dCL / (A b_f/(b/2)) (Fig. 4.4.1-72,
/// slotted flap: 5.18 deg per unit dCL). Power adds SEDPWR(e_off, n^2 D^2 CT / V^2) x 9.9 deg
/// at flaps 0, x 8.78 deg - 0.88 deg from flaps 10 deg, linear in flap between; SEDPWR is
/// DATCOM's chart over the power-off downwash e_off and S_w T'c/(8 Rp^2) = n^2 D^2 CT / V^2
/// (Fig. 4.6.3-15; see sedpwr_table()). The gradient includes the power term's: through
/// e_off it depends on alpha, CT and V.

#include <vector>

#include "core/gridded_table.h"
#include "core/units.h"

namespace tailsim::database_builder {

/// Twin Otter wing and tail position (seed Appendix E).
struct DownwashGeometry {
  double aspect_ratio = 10.0;                             ///< A = A_eff
  double span = 65.0 * units::kFoot;                      ///< b = b_eff
  double tail_distance = 20.37 * units::kFoot;            ///< l_2: root-chord trailing edge to tail
  double effective_tail_distance = 25.30 * units::kFoot;  ///< l_eff
  double tail_height = 2.68 * units::kFoot;               ///< h_H above the root-chord plane
  double taper_ratio = 1.0;
  double sweep_quarter_chord = 0.0;
  double dihedral = 3.0 * units::kDegree;
  double lift_slope = 0.085 / units::kDegree;   ///< wing CLa, per rad
  double flap_half_span = 14.0 * units::kFoot;  ///< b_f
  double flap_chart_value = 22.3;               ///< Fig. 4.4.1-72, deg
};

/// DATCOM Fig. 4.6.3-15 (several engines), first chart, divided by 4 (the full scale of its
/// second chart): SEDPWR over the power-off downwash at the tail e_off (rad; the chart's
/// curves are at 1 .. 10 deg) and x = S_w T'c/(8 Rp^2) per engine (0 .. 1.4), values as
/// Digital DATCOM tabulates them (PRPWEF, figure 4.6.3-15A). Both axes extrapolate, as
/// DATCOM's lookup does; build_downwash() then holds the result to [0, 1], as DATCOM holds
/// the chart's output to its second chart's 0 .. 4 input. The slipstream adds downwash in
/// proportion to how much the wing already turns the flow: little when the wing carries
/// little lift (e.g. at zero g), whatever the thrust.
GriddedTable sedpwr_table();

/// Propeller power effect (seed Appendix E, DATCOM §4.6.3).
struct PowerEffect {
  int engines = 2;                            ///< N propellers of equal thrust
  double prop_speed = 30.0;                   ///< n, rev/s
  double prop_diameter = 8.5 * units::kFoot;  ///< D
  double gain_flaps_up = 9.9 * units::kDegree;
  double gain_flaps_down = 8.78 * units::kDegree;
  double offset_flaps_down = -0.88 * units::kDegree;
  double flaps_down = 10.0 * units::kDegree;  ///< where the flaps-down form applies
  GriddedTable sedpwr = sedpwr_table();  ///< over "epsilon_power_off" (rad), "thrust_parameter" (1)
};

struct DownwashGrid {
  std::vector<double> alpha;   ///< rad, inside +-16 deg
  std::vector<double> thrust;  ///< CT = T/(rho n^2 D^4) per propeller
  std::vector<double> speed;   ///< true airspeed, m/s, > 0
};

struct DownwashTables {
  GriddedTable epsilon;          ///< "epsilon" (rad) over alpha, flap, CT, V
  GriddedTable gradient;         ///< "depsilon_dalpha" (1) over alpha, flap, CT, V
  double alpha_zero_lift = 0.0;  ///< of the clean wing, rad
};

double downwash_gradient_far(const DownwashGeometry& g);           ///< (de/da)_inf
double downwash_gradient_vortex_plane(const DownwashGeometry& g);  ///< (de/da)_v

/// Height a of the tail above the vortex and vortex span b_v at the tail, m.
struct VortexAtTail {
  double height = 0.0, span = 0.0;
};
VortexAtTail vortex_at_tail(const DownwashGeometry& g, double alpha, double wing_cl);
double downwash_gradient_at_tail(const DownwashGeometry& g, double alpha, double wing_cl);

/// wing_lift: wing CL over (alpha [rad], flap [rad]) with a flap breakpoint at 0; its flap
/// axis becomes that of the outputs. Throws InputError for a lift table of another shape,
/// no zero lift inside the clean column, an alpha beyond +-16 deg, or a non-positive speed.
DownwashTables build_downwash(const GriddedTable& wing_lift, const DownwashGeometry& geometry,
                              const PowerEffect& power, const DownwashGrid& grid);

}  // namespace tailsim::database_builder

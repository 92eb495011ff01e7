#pragma once
/// 2-D tailplane section data -> 3-D horizontal-tail tables (Hiltner 1998 §3.3, Appendix D;
/// USAF DATCOM §4.1.3.2, §4.1.3.4, §6.1.6). Inputs are section tables Cl, Cd, Cm, Ch over
/// (alpha, elevator), both in rad, one column per tested deflection; outputs are CL, CD, Cm,
/// Ch of the tail over (alpha_t, elevator) on the same breakpoints. Per deflection:
///   lift   CL = (CLa/cla) Cl at the same alpha (same zero-lift alpha), Helmbold
///          CLa = 2 pi A / (2 + sqrt((2 pi A / cla)^2 + 4)) times the small-chord *cla;
///          cla is the least-squares slope over the deflection's linear alpha range.
///   stall  for each stall present in the data (an interior extreme of Cl):
///          CLmax = 0.9 *CLmax Clmax, alpha_CLmax = CLmax/CLa + alpha_0L + dalpha
///          (DATCOM 4.1.3.4; dalpha = -0.6 deg for the negative stall, mirrored for a
///          positive one); CL is faired linearly from the Appendix D fairing alpha to
///          (alpha_CLmax, CLmax); past it the 2-D post-stall shape is moved to the new
///          stall point (shifted in alpha, scaled by CLmax/Clmax).
///   hinge  Ch = Ch0 + Cha a + Chd d. The alpha effect about alpha = 0 is rotated by
///          k_a = 0.89 max(0.35, Cha3D/cha), Cha3D = A/(A+2) cha + dCha; the step between
///          successive deflections at alpha = 0 is scaled by k_d = 0.93 max(0.55,
///          Chd3D/chd), Chd3D = chd + ad cha 2/(A+2) + dChd, accumulated outward from the
///          deflection nearest zero. cha and chd (and cld for ad = -cld/cla) come from the
///          data at alpha = 0 and 4 deg as in the seed.
///   drag   CD = cd(alpha_t - CL/(pi A)) + CL^2/(pi e A), e = 0.9.
///   moment Cm = Cm2D A/(A+2).
/// Every correction has a switch; with all of them off the outputs equal the inputs
/// exactly. See docs/tail-3d-and-downwash.md for the reconstructed forms and their sources.

#include <optional>
#include <vector>

#include "core/gridded_table.h"
#include "core/units.h"

namespace tailsim::database_builder {

/// Twin Otter horizontal tail (seed Table 3.1). Only the aspect ratio enters the
/// corrections; the rest travels with the tables for the build-up.
struct TailGeometry {
  double area = 97.95 * units::kFoot * units::kFoot;  ///< m^2
  double span = 20.67 * units::kFoot;                 ///< m
  double mean_chord = 4.75 * units::kFoot;            ///< m
  double aspect_ratio = 4.35;
};

/// Lift constants of one tested deflection (seed Appendix D). Angles in rad.
struct DeflectionConstants {
  double elevator = 0.0;
  double alpha_linear_min = 0.0;  ///< least-squares range for cla
  double alpha_linear_max = 0.0;
  double alpha_fairing_min = 0.0;  ///< below it, CL is faired to the negative stall
  double alpha_fairing_max = 0.0;  ///< above it, CL is faired to a positive stall
  double cl_alpha_factor = 1.0;    ///< small-chord elevator *cla
  double cl_max_factor = 1.0;      ///< small-chord elevator *CLmax
};

/// Appendix D constants, deflections -26.6, -20, -10, 0, 10, 14.2 deg.
std::vector<DeflectionConstants> appendix_d_baseline();
std::vector<DeflectionConstants> appendix_d_lewice();

struct Tail3dOptions {
  TailGeometry geometry{};
  std::vector<DeflectionConstants> deflections{};  ///< one per elevator breakpoint
  bool lift_slope = true;                          ///< Helmbold slope ratio
  bool small_chord = true;                         ///< *cla and *CLmax
  bool stall = true;                               ///< CLmax, alpha at CLmax and fairing
  bool hinge_moment = true;                        ///< DATCOM 6.1.6 scale factors with their floors
  bool horn = true;                                ///< 0.89 and 0.93 area factors
  bool induced_drag = true;
  bool pitching_moment = true;
  double cl_max_ratio = 0.9;                          ///< DATCOM Fig. 4.1.3.4-21A
  double delta_alpha_cl_max = -0.6 * units::kDegree;  ///< for the negative stall
  double oswald_efficiency = 0.9;
  double delta_ch_alpha = 0.01 * 1.16;    ///< per rad: Appendix D 0.01 x B2 (1.16) x K (1.0)
  double delta_ch_delta = 0.0145 * 1.16;  ///< per rad: Appendix D 0.0145 x B2 x K
  double ch_alpha_floor = 0.35;
  double ch_delta_floor = 0.55;
  double horn_ch_alpha = 0.89;
  double horn_ch_delta = 0.93;
};

/// Section coefficients over axes (alpha [rad], elevator [rad]), all on one grid.
struct SectionTables {
  GriddedTable cl, cd, cm, ch;
};

/// A stall point of one deflection, 2-D and 3-D (rad, 1).
struct StallPoint {
  double alpha_2d = 0.0, cl_max_2d = 0.0;
  double alpha_3d = 0.0, cl_max_3d = 0.0;
};

/// What the corrections used and produced for one deflection (per rad, rad, 1).
struct DeflectionSummary {
  double elevator = 0.0;
  double cl_alpha_2d = 0.0;
  double cl_alpha_3d = 0.0;
  double alpha_zero_lift = 0.0;
  std::optional<StallPoint> negative_stall, positive_stall;
  double ch_alpha_2d = 0.0, ch_delta_2d = 0.0, cl_delta_2d = 0.0;
  double ch_alpha_factor = 1.0;  ///< k_a, floors and horn included
  double ch_delta_factor = 1.0;  ///< k_d
};

struct TailTables {
  GriddedTable cl, cd, cm, ch;  ///< "tail_CL" ... over (alpha_t, elevator)
  std::vector<DeflectionSummary> deflections;
};

/// DATCOM 4.1.3.2 (Helmbold, M = 0, unswept) wing lift-curve slope, per rad.
double helmbold_lift_slope(double aspect_ratio, double section_slope_per_rad);

/// Throws InputError for tables off one (alpha, elevator) grid in rad, deflection
/// constants that do not match the elevator breakpoints, a linear range with fewer than
/// two points, or a 3-D stall alpha that does not lie beyond its fairing alpha.
TailTables correct_to_3d(const SectionTables& section, const Tail3dOptions& options);

}  // namespace tailsim::database_builder

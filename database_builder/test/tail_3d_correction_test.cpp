#include "database_builder/tail_3d_correction.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <vector>

#include "core/input_error.h"
#include "core/units.h"

namespace {

using namespace tailsim;
using namespace tailsim::database_builder;
constexpr double kDeg = units::kDegree;

// A synthetic section set built from the Appendix D Baseline delta_e = 0 row:
// cl_alpha = 0.0797/deg, ch_alpha = -0.00278/deg, ch_delta = -0.00656/deg, with
// cl_delta = 0.05/deg (the third hinge column's meaning was lost in the scan, so cl_delta is
// chosen here). alpha -24..8 deg in 2 deg steps; delta_e -10, 0, 10 deg.
// Cl = 0.0797 alpha + 0.05 delta (deg), except that delta_e = 0 stalls at alpha = -18 deg
// (Clmax = -1.4346) and falls to -1.30, -1.20, -1.10 at -20, -22, -24 deg.
// Cd = 0.01 + 0.001 |alpha| (deg), Cm = -0.05 + 0.002 alpha, Ch = 0.01 - 0.00278 alpha
// - 0.00656 delta.
std::vector<double> alphas_deg() {
  std::vector<double> a;
  for (int d = -24; d <= 8; d += 2) a.push_back(d);
  return a;
}
const std::vector<double> kDeltasDeg = {-10.0, 0.0, 10.0};

double cl_2d(double a, double d) {
  if (d == 0.0 && a < -18.0) return a == -20.0 ? -1.30 : a == -22.0 ? -1.20 : -1.10;
  return 0.0797 * a + 0.05 * d;
}
double cd_2d(double a, double) { return 0.01 + 0.001 * std::abs(a); }
double cm_2d(double a, double) { return -0.05 + 0.002 * a; }
double ch_2d(double a, double d) { return 0.01 - 0.00278 * a - 0.00656 * d; }

GriddedTable section_table(const char* name, const std::function<double(double, double)>& f) {
  std::vector<double> a_rad, d_rad, v;
  for (const double a : alphas_deg()) a_rad.push_back(a * kDeg);
  for (const double d : kDeltasDeg) d_rad.push_back(d * kDeg);
  for (const double a : alphas_deg())
    for (const double d : kDeltasDeg) v.push_back(f(a, d));
  return GriddedTable(name, "1", "synthetic test section data",
                      {Axis{"alpha", "rad", a_rad}, Axis{"elevator", "rad", d_rad}}, v);
}

SectionTables section() {
  return {section_table("Cl", cl_2d), section_table("Cd", cd_2d), section_table("Cm", cm_2d),
          section_table("Ch", ch_2d)};
}

Tail3dOptions baseline_options() {
  Tail3dOptions o;
  o.deflections = appendix_d_baseline();
  return o;
}

std::size_t index(double alpha_deg, double delta_deg) {
  const std::size_t i = static_cast<std::size_t>((alpha_deg + 24.0) / 2.0);
  const std::size_t j = delta_deg < 0 ? 0 : delta_deg == 0 ? 1 : 2;
  return i * kDeltasDeg.size() + j;
}

// Hand-computed values below keep 6-7 significant digits; 1e-6 relative covers that.
constexpr double kTyped = 1e-6;

}  // namespace

TEST_CASE("Helmbold slope ratio for the Appendix D Baseline delta_e = 0 row", "[tail3d]") {
  // cla = 0.0797/deg = 4.566474/rad; 2 pi A = 27.33186 (A = 4.35);
  // 2 pi A/cla = 5.985331, sqrt(5.985331^2 + 4) = 6.310641, CLa = 27.33186/8.310641
  // = 3.288778/rad: ratio 0.720201; with *cla = 1.04: 3.420330/rad, ratio 0.749009.
  CHECK(helmbold_lift_slope(4.35, 0.0797 / kDeg) == Approx(3.288778).epsilon(kTyped));
  const TailTables t = correct_to_3d(section(), baseline_options());
  const DeflectionSummary& s = t.deflections[1];
  CHECK(s.cl_alpha_2d == Approx(4.566474).epsilon(kTyped));
  CHECK(s.cl_alpha_3d == Approx(3.420330).epsilon(kTyped));
  CHECK(s.alpha_zero_lift == Approx(0.0).margin(1e-12));  // the data pass through 0
  // Linear part: CL(-8 deg) = 0.749009 x (0.0797 x -8) = -0.477568.
  CHECK(t.cl.values()[index(-8, 0)] == Approx(-0.477568).epsilon(kTyped));
  // delta_e = +10 deg (*cla = 0.99): ratio 0.712999, CL(4 deg) = 0.712999 x 0.8188.
  CHECK(t.deflections[2].cl_alpha_3d / t.deflections[2].cl_alpha_2d ==
        Approx(0.712999).epsilon(kTyped));
  CHECK(t.cl.values()[index(4, 10)] == Approx(0.712999 * 0.8188).epsilon(kTyped));
}

TEST_CASE("CLmax, alpha at CLmax and the fairing for the delta_e = 0 stall", "[tail3d]") {
  // CLmax,3D = 0.9 x *CLmax 1.03 x -1.4346 = -1.329874.
  // alpha_CLmax = CLmax/CLa + alpha_0L + dalpha = -1.329874/(3.420330 x pi/180) + 0 - 0.6
  //             = -22.27744 - 0.6 = -22.87744 deg.
  // Fairing from alpha = -8 deg (CL = -0.477568) linearly to the stall point:
  //   CL(-10) = -0.477568 + (-2/-14.87744)(-1.329874 + 0.477568) = -0.592145,
  //   CL(-20) = -1.165030, CL(-22) = -1.279607.
  // Past the stall: alpha -24 maps to the 2-D -24 + 4.87744 = -19.12256 deg, where the
  //   section gives -1.30 + 0.43872 x (-0.1346) = -1.359052; x 1.329874/1.4346: -1.259841.
  const TailTables t = correct_to_3d(section(), baseline_options());
  const DeflectionSummary& s = t.deflections[1];
  REQUIRE(s.negative_stall.has_value());
  CHECK_FALSE(s.positive_stall.has_value());  // the data end before a positive stall
  CHECK(s.negative_stall->cl_max_2d == Approx(-1.4346).epsilon(kTyped));
  CHECK(s.negative_stall->alpha_2d == Approx(-18.0 * kDeg).epsilon(kTyped));
  CHECK(s.negative_stall->cl_max_3d == Approx(-1.329874).epsilon(kTyped));
  CHECK(s.negative_stall->alpha_3d == Approx(-22.87744 * kDeg).epsilon(kTyped));
  CHECK(t.cl.values()[index(-10, 0)] == Approx(-0.592145).epsilon(kTyped));
  CHECK(t.cl.values()[index(-20, 0)] == Approx(-1.165030).epsilon(kTyped));
  CHECK(t.cl.values()[index(-22, 0)] == Approx(-1.279607).epsilon(kTyped));
  CHECK(t.cl.values()[index(-24, 0)] == Approx(-1.259841).epsilon(kTyped));
  // Linear columns have their extremes at the ends of the data: no stall to move.
  CHECK_FALSE(t.deflections[0].negative_stall.has_value());
  CHECK_FALSE(t.deflections[2].negative_stall.has_value());
}

TEST_CASE("hinge-moment rotation and shift with floors and horn factors", "[tail3d]") {
  // Section: cha = -0.00278/deg, chd = -0.00656/deg, cld = 0.05/deg, cla = 0.0797/deg.
  // Cha3D = A/(A+2) cha + dCha = 0.685039 x -0.00278 + 0.0116/57.29578
  //       = -0.00190441 + 0.00020246 = -0.00170195; ratio 0.612213 (> 0.35);
  //       k_a = 0.89 x 0.612213 = 0.544869.
  // alpha_d = -cld/cla = -0.627353; Chd3D = chd + alpha_d cha 2/(A+2) + dChd
  //       = -0.00656 + 0.00054931 + 0.0168200/57.29578 = -0.00571713; ratio 0.871514;
  //       k_d = 0.93 x 0.871514 = 0.810508.
  // Ch3D(alpha, delta) = Ch(0, 0) + k_d (Ch(0, delta) - Ch(0, 0)) + k_a (Ch - Ch(0, delta)):
  //   (4, +10) = 0.01 + 0.810508 x -0.0656 + 0.544869 x -0.01112 = -0.0492283,
  //   (4, -10) = 0.01 + 0.810508 x  0.0656 + 0.544869 x -0.01112 =  0.0571104.
  const TailTables t = correct_to_3d(section(), baseline_options());
  const DeflectionSummary& s = t.deflections[1];
  CHECK(s.ch_alpha_2d == Approx(-0.00278 / kDeg).epsilon(kTyped));
  CHECK(s.ch_delta_2d == Approx(-0.00656 / kDeg).epsilon(kTyped));
  CHECK(s.ch_alpha_factor == Approx(0.544869).epsilon(kTyped));
  CHECK(s.ch_delta_factor == Approx(0.810508).epsilon(kTyped));
  CHECK(t.ch.values()[index(4, 10)] == Approx(-0.0492283).epsilon(kTyped));
  CHECK(t.ch.values()[index(4, -10)] == Approx(0.0571104).epsilon(kTyped));
  CHECK(t.ch.values()[index(0, 0)] == 0.01);  // the reference point does not move

  SECTION("a weak hinge moment is floored at 0.35 and 0.55 before the horn factors") {
    Tail3dOptions o = baseline_options();
    o.delta_ch_alpha = 1.0;  // ratio 0.685 + 1/(-0.159) < 0.35
    o.delta_ch_delta = 1.0;  // ratio well below 0.55
    const TailTables f = correct_to_3d(section(), o);
    CHECK(f.deflections[1].ch_alpha_factor == Approx(0.89 * 0.35).epsilon(1e-15));
    CHECK(f.deflections[1].ch_delta_factor == Approx(0.93 * 0.55).epsilon(1e-15));
  }
}

TEST_CASE("induced drag and pitching moment by hand", "[tail3d]") {
  // alpha_t = -10 deg, delta_e = 10 deg: Cl = -0.797 + 0.5 = -0.297, CL = 0.712999 x -0.297
  // = -0.211761; alpha_i = CL/(pi 4.35) = -0.0154955 rad; section alpha -9.112172 deg;
  // cd = 0.01 + 0.009112172 = 0.0191122; + CL^2/(pi 0.9 4.35) = 0.00364594: CD = 0.0227581.
  const TailTables t = correct_to_3d(section(), baseline_options());
  CHECK(t.cd.values()[index(-10, 10)] == Approx(0.0227581).epsilon(kTyped));
  // Cm = Cm2D A/(A+2) = (-0.05 + 0.002 x 6) x 0.6850394 = -0.0260315.
  CHECK(t.cm.values()[index(6, 0)] == Approx(-0.0260315).epsilon(kTyped));
}

TEST_CASE("with every correction off the 3-D tables are the 2-D data", "[tail3d]") {
  Tail3dOptions o = baseline_options();
  o.lift_slope = o.small_chord = o.stall = o.hinge_moment = o.horn = o.induced_drag =
      o.pitching_moment = false;
  const SectionTables s = section();
  const TailTables t = correct_to_3d(s, o);
  CHECK(t.cl.values() == s.cl.values());
  CHECK(t.cd.values() == s.cd.values());
  CHECK(t.cm.values() == s.cm.values());
  CHECK(t.ch.values() == s.ch.values());
  CHECK(t.cl.grid().axis(0).name == "alpha_t");
}

TEST_CASE("as A grows the aspect-ratio corrections vanish", "[tail3d]") {
  // Only the A-dependent corrections on (slope ratio, induced drag, A/(A+2), hinge 3-D
  // terms without the dCh constants). They differ from 1 by O(1/A): with A = 1e9 every
  // table agrees with the data to 1e-8 (cla/(pi A) ~ 1.5e-9, times values of order 1).
  Tail3dOptions o = baseline_options();
  o.geometry.aspect_ratio = 1e9;
  o.small_chord = o.stall = o.horn = false;
  o.delta_ch_alpha = o.delta_ch_delta = 0.0;
  const SectionTables s = section();
  const TailTables t = correct_to_3d(s, o);
  for (std::size_t n = 0; n < s.cl.values().size(); ++n) {
    CHECK(t.cl.values()[n] == Approx(s.cl.values()[n]).margin(1e-8));
    CHECK(t.cd.values()[n] == Approx(s.cd.values()[n]).margin(1e-8));
    CHECK(t.cm.values()[n] == Approx(s.cm.values()[n]).margin(1e-8));
    CHECK(t.ch.values()[n] == Approx(s.ch.values()[n]).margin(1e-8));
  }
}

TEST_CASE("physical sanity over the Appendix D constants", "[tail3d]") {
  // Every Appendix D section slope: the 3-D slope with the largest small-chord factor
  // (1.10) stays below the 2-D slope, and |CLmax| shrinks by 0.9 *CLmax.
  for (const double cla_deg : {0.0527, 0.0547, 0.0621, 0.0797, 0.0960, 0.0917, 0.0618, 0.0673,
                               0.0767, 0.0831, 0.0916, 0.0877}) {
    const double cla = cla_deg / kDeg;
    CHECK(1.10 * helmbold_lift_slope(4.35, cla) < cla);
  }
  const TailTables t = correct_to_3d(section(), baseline_options());
  const StallPoint& p = *t.deflections[1].negative_stall;
  CHECK(std::abs(p.cl_max_3d) == Approx(0.9 * 1.03 * std::abs(p.cl_max_2d)).epsilon(1e-15));
  CHECK(p.alpha_3d < p.alpha_2d);  // the weaker 3-D slope stalls at a larger |alpha|
  for (const DeflectionSummary& s : t.deflections) CHECK(s.cl_alpha_3d < s.cl_alpha_2d);
}

TEST_CASE("bad inputs are refused with the deflection named", "[tail3d]") {
  Tail3dOptions o = baseline_options();
  o.deflections.erase(o.deflections.begin() + 3);  // drop delta_e = 0
  CHECK_THROWS_AS(correct_to_3d(section(), o), InputError);
  Tail3dOptions narrow = baseline_options();
  narrow.deflections[3].alpha_linear_min = 0.5 * kDeg;  // only alpha = 2 deg inside
  narrow.deflections[3].alpha_linear_max = 2.5 * kDeg;
  CHECK_THROWS_AS(correct_to_3d(section(), narrow), InputError);
}

#include "database_builder/downwash.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "core/input_error.h"
#include "core/units.h"

namespace {

using namespace tailsim;
using namespace tailsim::database_builder;
constexpr double kDeg = units::kDegree;
constexpr double kFt = units::kFoot;
// Hand-computed values below keep 7 significant digits; 1e-6 relative covers that.
constexpr double kTyped = 1e-6;

// Wing lift: CL = 0.085 (alpha + 2.5) + dCL(flap) (1 + 0.01 alpha), alpha in deg, with
// dCL = 0, 0.15, 0.3, 0.55 at flaps 0, 5, 10, 20 deg: linear in alpha for every flap, zero
// lift at -2.5 deg clean, and a flap increment that changes with alpha.
GriddedTable wing_lift() {
  std::vector<double> a, f = {0.0, 5 * kDeg, 10 * kDeg, 20 * kDeg}, v;
  const std::vector<double> dcl = {0.0, 0.15, 0.3, 0.55};
  for (int d = -20; d <= 20; ++d) a.push_back(d * kDeg);
  for (int d = -20; d <= 20; ++d)
    for (const double x : dcl) v.push_back(0.085 * (d + 2.5) + x * (1.0 + 0.01 * d));
  return GriddedTable("wing_CL", "1", "synthetic linear wing lift",
                      {Axis{"alpha", "rad", a}, Axis{"flap", "rad", f}}, v);
}

double eps(const DownwashTables& t, double alpha, double flap, double ct, double v) {
  return t.epsilon(alpha, flap, ct, v);
}

}  // namespace

TEST_CASE("(de/da) far behind the wing is the seed's 0.31", "[downwash]") {
  // 2 CLa/(pi A) = 2 x 0.085 x 57.29578 / (pi x 10) = 0.3100428; the seed prints 0.31.
  const DownwashGeometry g;
  CHECK(downwash_gradient_far(g) == Approx(0.31).margin(0.005));
  CHECK(downwash_gradient_far(g) == Approx(0.3100428).epsilon(kTyped));
}

TEST_CASE("(de/da) in the vortex plane at the tail (Fig. 4.4.1-67)", "[downwash]") {
  // t = 2 x 20.37/65 + sqrt((sqrt(1.04) - 1)/2) = 0.6267692 + 0.0995086 = 0.7262778;
  // A t sqrt(1 + t^2) = 8.976157; (de/da)_v = 0.3100428 + 0.6899572/8.976157 = 0.3869084.
  // The seed prints 0.38: within 0.01 (two printed digits, possibly truncated).
  DownwashGeometry g;
  CHECK(downwash_gradient_vortex_plane(g) == Approx(0.3869084).epsilon(kTyped));
  CHECK(std::abs(downwash_gradient_vortex_plane(g) - 0.38) < 0.01);
  // Far downstream the figure's value goes to (de/da)_inf (its l_2 -> infinity limit);
  // the near-field term falls as 1/t^2: at l_2 = 1e4 b it is below 1e-9.
  g.tail_distance = 1e4 * g.span;
  CHECK(downwash_gradient_vortex_plane(g) == Approx(downwash_gradient_far(g)).margin(1e-9));
}

TEST_CASE("vortex height, span and de/da at the tail by hand", "[downwash]") {
  // alpha = 4 deg, CL = 0.085 x 6.5 = 0.5525 (feet):
  //   a = 2.68 - 25.30 (0.0698132 - 0.41 x 0.5525/(10 pi)) - 32.5 tan 3 deg
  //     = 2.68 - 1.583848 - 1.703253 = -0.6071000 ft;
  //   b_vr = (0.78 + 0.10 x 0.6) 65 = 54.6 ft; l_eff/((b/2) x_ru) = 25.30 x 0.5525/(32.5 x 5.6)
  //     = 0.07680357, b_v = 65 - 10.4 sqrt(0.07680357) = 62.11780 ft;
  //   2a/b_v = -0.01954673, de/da = 0.3869084/(1 + 0.000382075) = 0.3867606.
  const DownwashGeometry g;
  const VortexAtTail v = vortex_at_tail(g, 4 * kDeg, 0.5525);
  CHECK(v.height == Approx(-0.6071000 * kFt).epsilon(kTyped));
  CHECK(v.span == Approx(62.11780 * kFt).epsilon(kTyped));
  CHECK(downwash_gradient_at_tail(g, 4 * kDeg, 0.5525) == Approx(0.3867606).epsilon(kTyped));
}

TEST_CASE("the point-tail factor matches DATCOM Fig. 4.4.1-68B", "[downwash]") {
  // Digital DATCOM's digitisation of Fig. 4.4.1-68B at its smallest tail span (b_H/b_v =
  // 0.2) gives e/e_v = 1.0, 0.96, 0.74, 0.50 at 2a/b_v = 0, 0.2, 0.6, 1.0. With CL = 0 the
  // vortex span is b, and with alpha = 0 and no dihedral a = h_H, so h_H = r b/2 sets
  // 2a/b_v = r. Margin 0.005: the figure is read to two digits.
  DownwashGeometry g;
  g.dihedral = 0.0;
  const double ev = downwash_gradient_vortex_plane(g);
  for (const auto& [r, figure] :
       std::vector<std::pair<double, double>>{{0.0, 1.0}, {0.2, 0.96}, {0.6, 0.74}, {1.0, 0.50}}) {
    g.tail_height = r * g.span / 2;
    CHECK(downwash_gradient_at_tail(g, 0.0, 0.0) / ev == Approx(figure).margin(0.005));
  }
}

TEST_CASE("epsilon tables: zero at zero lift, de/da against finite differences", "[downwash]") {
  // Triples alpha - h, alpha, alpha + h with h = 0.01 deg: the central difference of
  // epsilon has truncation error h^2/6 e''' < 1e-9 and rounding ~1e-13, far inside 1e-7.
  const double h = 0.01 * kDeg;
  DownwashGrid grid;
  for (const double a : {-12.0, -2.5, 6.0, 14.0})
    for (const double s : {-1.0, 0.0, 1.0}) grid.alpha.push_back(a * kDeg + s * h);
  grid.thrust = {0.0, 0.14};
  grid.speed = {100 * units::kKnot};
  const DownwashTables t = build_downwash(wing_lift(), {}, {}, grid);
  CHECK(t.alpha_zero_lift == Approx(-2.5 * kDeg).margin(1e-15));
  const double v = grid.speed[0];
  CHECK(eps(t, -2.5 * kDeg, 0.0, 0.0, v) == Approx(0.0).margin(1e-15));
  for (const double a : {-12.0, -2.5, 6.0, 14.0})
    for (const double f : {0.0, 5.0, 10.0, 20.0}) {
      const double fd =
          (eps(t, a * kDeg + h, f * kDeg, 0.0, v) - eps(t, a * kDeg - h, f * kDeg, 0.0, v)) /
          (2 * h);
      CHECK(t.gradient(a * kDeg, f * kDeg, 0.0, v) == Approx(fd).margin(1e-7));
      // With power the slipstream term grows with the power-off downwash, so with alpha.
      const double fd_power =
          (eps(t, a * kDeg + h, f * kDeg, 0.14, v) - eps(t, a * kDeg - h, f * kDeg, 0.14, v)) /
          (2 * h);
      CHECK(t.gradient(a * kDeg, f * kDeg, 0.14, v) == Approx(fd_power).margin(1e-6));
    }
  // The power term's share of the gradient is real (above at 6 deg, clean: +20 % or more).
  CHECK(t.gradient(6 * kDeg, 0.0, 0.14, v) > 1.2 * t.gradient(6 * kDeg, 0.0, 0.0, v));
  // The seed's figure at the tail, 0.38, holds over the whole range to +-0.02.
  for (const double a : grid.alpha) CHECK(std::abs(t.gradient(a, 0.0, 0.0, v) - 0.38) < 0.02);
}

// DATCOM Fig. 4.6.3-15A as printed in Digital DATCOM (PRPWEF): rows e_off = 1, 2, 3, 4, 5,
// 6, 8, 10 deg, columns x = 0, 0.2, ..., 1.4; typed here again as the tests' reference.
constexpr double kChartE[8] = {1, 2, 3, 4, 5, 6, 8, 10};
constexpr double kChart[8][8] = {
    {0.0, 0.28, 0.43, 0.52, 0.6, 0.61, 0.62, 0.62}, {0.0, 0.5, 0.78, 0.92, 1.05, 1.13, 1.2, 1.25},
    {0.0, 0.7, 1.05, 1.28, 1.48, 1.6, 1.7, 1.78},   {0.0, 0.9, 1.32, 1.6, 1.82, 2.0, 2.13, 2.25},
    {0.0, 1.08, 1.6, 1.95, 2.2, 2.4, 2.54, 2.66},   {0.0, 1.17, 1.8, 2.2, 2.47, 2.68, 2.87, 3.01},
    {0.0, 1.4, 2.1, 2.57, 2.87, 3.12, 3.31, 3.48},  {0.0, 1.5, 2.25, 2.77, 3.1, 3.37, 3.6, 3.8}};

// The chart's value by hand inside it: the bilinear blend of the four points around
// (e_deg, x).
double chart_by_hand(double e_deg, double x) {
  int i = 0, j = static_cast<int>(x / 0.2);
  while (i < 6 && kChartE[i + 1] <= e_deg) ++i;
  j = std::min(j, 6);
  const double u = (e_deg - kChartE[i]) / (kChartE[i + 1] - kChartE[i]);
  const double w = (x - 0.2 * j) / 0.2;
  return (1 - u) * ((1 - w) * kChart[i][j] + w * kChart[i][j + 1]) +
         u * ((1 - w) * kChart[i + 1][j] + w * kChart[i + 1][j + 1]);
}

TEST_CASE("flap and power increments by hand", "[downwash]") {
  // Flap: 22.3/(10 x 14/32.5) = 5.176786 deg per unit dCL; at alpha = 0 dCL(10 deg) = 0.3:
  //   1.553036 deg; with CT = 0 the flaps-down power form adds -0.88 deg: 0.673036 deg.
  DownwashGrid grid{{-4 * kDeg, 0.0, 4 * kDeg, 8 * kDeg}, {0.0, 0.14}, {100 * units::kKnot}};
  const DownwashTables t = build_downwash(wing_lift(), {}, {}, grid);
  const double v = grid.speed[0];
  CHECK(eps(t, 0.0, 10 * kDeg, 0.0, v) - eps(t, 0.0, 0.0, 0.0, v) ==
        Approx(0.673036 * kDeg).epsilon(kTyped));
  // Power, CT = 0.14, V = 100 kt = 168.7810 ft/s: x = 65025 x 0.14/168.7810^2 = 0.3195666.
  // At CT = 0 the chart gives 0, so the CT = 0 table is the power-off downwash (plus the
  // flaps-down offset). The increment over it is SEDPWR(e_off, x) = chart/4 times 9.9 deg
  // clean, 8.78 deg from flaps 10 deg.
  const double v_ft = v / kFt;
  const double x = 65025.0 * 0.14 / (v_ft * v_ft);  // the seed's n^2 D^2 CT / V^2, ft/s
  CHECK(x == Approx(0.3195666).epsilon(kTyped));
  for (const double a : {4.0, 8.0}) {
    const double clean_off = eps(t, a * kDeg, 0.0, 0.0, v) / kDeg;
    const double flaps_off = eps(t, a * kDeg, 10 * kDeg, 0.0, v) / kDeg + 0.88;
    INFO("alpha " << a << " deg: e_off clean " << clean_off << ", flaps 10 " << flaps_off);
    REQUIRE(clean_off > 1.0);  // inside the chart's rows: no extrapolation
    REQUIRE(flaps_off < 10.0);
    CHECK(eps(t, a * kDeg, 0.0, 0.14, v) - eps(t, a * kDeg, 0.0, 0.0, v) ==
          Approx(9.9 * chart_by_hand(clean_off, x) / 4.0 * kDeg).epsilon(1e-9));
    CHECK(eps(t, a * kDeg, 10 * kDeg, 0.14, v) - eps(t, a * kDeg, 10 * kDeg, 0.0, v) ==
          Approx(8.78 * chart_by_hand(flaps_off, x) / 4.0 * kDeg).epsilon(1e-9));
    // flaps 5 deg: gain and offset halfway, 9.34 deg and -0.44 deg.
    const double half_off = eps(t, a * kDeg, 5 * kDeg, 0.0, v) / kDeg + 0.44;
    CHECK(eps(t, a * kDeg, 5 * kDeg, 0.14, v) - eps(t, a * kDeg, 5 * kDeg, 0.0, v) ==
          Approx(9.34 * chart_by_hand(half_off, x) / 4.0 * kDeg).epsilon(1e-9));
  }
}

TEST_CASE("the slipstream adds downwash only where the wing turns the flow", "[downwash]") {
  // At the zero-lift alpha (-2.5 deg) the power-off downwash is 0, below the chart's 1-deg
  // curve: extrapolated linearly (as DATCOM's lookup does), 2 x row(1 deg) - row(2 deg). At
  // CT 0.28, x = 0.6391332 (0.195666 of the 0.6..0.8 column): rows 0.5356533 and 0.9454366,
  // 0.1258700, times 9.9/4: 0.31 deg however hard the thrust. At 8 deg, where e_off is about
  // 4 deg, the same thrust adds over 3 deg.
  DownwashGrid grid{{-2.5 * kDeg, 8 * kDeg}, {0.0, 0.28}, {100 * units::kKnot}};
  const DownwashTables t = build_downwash(wing_lift(), {}, {}, grid);
  const double v = grid.speed[0];
  const double at_zero_lift = eps(t, -2.5 * kDeg, 0.0, 0.28, v) - eps(t, -2.5 * kDeg, 0.0, 0.0, v);
  CHECK(at_zero_lift == Approx((2 * 0.5356533 - 0.9454366) * 9.9 / 4.0 * kDeg).epsilon(kTyped));
  CHECK(at_zero_lift < 0.35 * kDeg);
  CHECK(eps(t, 8 * kDeg, 0.0, 0.28, v) - eps(t, 8 * kDeg, 0.0, 0.0, v) > 3.0 * kDeg);
}

TEST_CASE("the SEDPWR table is DATCOM's chart over 4: 0 without thrust, rising with both",
          "[downwash]") {
  const GriddedTable s = sedpwr_table();
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      INFO("e_off " << kChartE[i] << " deg, x " << 0.2 * j);
      CHECK(s(kChartE[i] * kDeg, 0.2 * j) == Approx(kChart[i][j] / 4.0).epsilon(1e-15));
      if (j > 0) CHECK(s(kChartE[i] * kDeg, 0.2 * j) >= s(kChartE[i] * kDeg, 0.2 * (j - 1)));
      if (i > 0) CHECK(s(kChartE[i] * kDeg, 0.2 * j) >= s(kChartE[i - 1] * kDeg, 0.2 * j));
    }
  CHECK(s(3.5 * kDeg, 0.5) == Approx(chart_by_hand(3.5, 0.5) / 4.0).epsilon(1e-12));
}

TEST_CASE("downwash refuses alpha past 16 deg and non-positive speeds", "[downwash]") {
  CHECK_THROWS_AS(build_downwash(wing_lift(), {}, {}, {{17 * kDeg}, {0.0}, {50.0}}), InputError);
  CHECK_THROWS_AS(build_downwash(wing_lift(), {}, {}, {{0.0}, {0.0}, {0.0}}), InputError);
}

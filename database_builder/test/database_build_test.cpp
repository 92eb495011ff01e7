// The database build against the simulator's build-up (simulator/aero_buildup.h evaluates
// the built tables; the builder's own code is not used to check itself), the reference
// database against trim and its built-in stall, and the extension and polar by hand.
#include "database_builder/database_build.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/drag_polar.h"
#include "database_builder/lift_extension.h"
#include "simulator/aero_buildup.h"
#include "simulator/linear_database.h"
#include "simulator/trim.h"
#include "synthetic/reference_trainer.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/temp_dir.h"

using namespace tailsim;
using namespace tailsim::database_builder;
using namespace tailsim::synthetic;
using units::kDegree;

namespace {

constexpr double kSpeed = 60.0;  // m/s; the coefficients do not depend on it
constexpr double kDensity = 1.0;

struct Coefficients {
  double cx, cz, cm;
  double tail_scale;  // magnitude of the tail's share, the size of the terms summed
};

// Total coefficients from the build-up's forces in steady flight (eps_lag = eps).
Coefficients buildup(const AeroDatabase& db, double alpha, double de, double flap, double ct,
                     double q = 0.0, IceState ice = IceState::clean, double lag_offset = 0.0) {
  const double qbar = 0.5 * kDensity * kSpeed * kSpeed;
  const simulator::FlightCondition<double> f{kSpeed, alpha, 0.0, 0.0, q, 0.0, qbar};
  const simulator::ControlSurfaces<double> c{de, 0.0, 0.0};
  const simulator::AeroConfiguration<double> k{flap, ct, ice};
  const double eps = db.downwash().epsilon(alpha, flap, ct, kSpeed) + lag_offset;
  const auto out = simulator::aero_buildup(db, f, c, k, eps);
  const double qs = qbar * db.wing().area;
  const double wb_cx = db.wing_body().cx(alpha, flap, ct),
               wb_cz = db.wing_body().cz(alpha, flap, ct);
  const double wb_cm = db.wing_body().cm(alpha, flap, ct);
  const double cx = (out.wrench.force.x() - out.thrust) / qs;
  const double cz = out.wrench.force.z() / qs;
  const double cm = out.wrench.moment.y() / (qs * db.wing().chord);
  const double scale = std::max({std::abs(cx - wb_cx), std::abs(cz - wb_cz), std::abs(cm - wb_cm)});
  return {cx, cz, cm, scale};
}

simulator::AircraftSetup twin_otter(double flap = 0.0) {
  simulator::AircraftSetup s;
  s.flap = flap;
  s.mass = simulator::MassProperties<double>{10000.0 * units::kPoundMass, 26189.0, 33459.0, 47918.0,
                                             1490.0};
  return s;
}

// The reference totals with a Cm offset (untrimmed data) and standard errors, so that the
// trim bias and the weighting are exercised.
BuildInputs perturbed_inputs() {
  BuildInputs in = reference_twin_otter_inputs();
  int n = 0;
  for (auto& c : in.totals.configurations)
    for (auto& p : c.points) {
      p.cm.value += 0.01 * std::sin(++n);
      p.cm_elevator = {-1.74 + 0.05 * std::cos(n), 0.02 + 0.01 * (n % 3)};
    }
  return in;
}

}  // namespace

TEST_CASE("wing-body + tail gives back the totals at every fitted breakpoint", "[build]") {
  for (const bool perturbed : {false, true}) {
    const BuildInputs in = perturbed ? perturbed_inputs() : reference_twin_otter_inputs();
    const AeroDatabase db = build_database(in).database;
    double worst = 0.0;
    int points = 0;
    for (const auto& c : in.totals.configurations)
      for (const auto& p : c.points) {
        if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
        const Coefficients b = buildup(db, p.alpha, p.elevator, c.flap, c.thrust_coefficient);
        // Relative to the larger of the total and the tail's share (the totals' Cm is zero
        // at trim; the sum's rounding scales with its terms). 1e-9: the bar.
        for (const auto& [got, want] :
             {std::pair{b.cx, p.cx.value}, {b.cz, p.cz.value}, {b.cm, p.cm.value}}) {
          const double rel = std::abs(got - want) / std::max(std::abs(want), b.tail_scale);
          worst = std::max(worst, rel);
          CHECK(rel < 1e-9);
        }
        ++points;
        // Trim bias: build-up + bias vanishes at the reference elevator.
        CHECK(std::abs(b.cm + db.wing_body().cm0_trim_bias(p.alpha, c.flap, c.thrust_coefficient)) <
              1e-12);
      }
    CHECK(points == 48);
    std::printf("invariant (%s totals): max relative error %.3g over %d breakpoints\n",
                perturbed ? "perturbed" : "reference", worst, points);
  }
}

TEST_CASE("eta_t matches Cmde on average and iced eta is 1.2 x clean", "[build]") {
  const BuildInputs in = perturbed_inputs();
  const AeroDatabase db = build_database(in).database;
  const double h = 5.0 * kDegree;  // the seed's +-5 deg
  for (const auto& c : in.totals.configurations) {
    double sum = 0.0, weights = 0.0;
    for (const auto& p : c.points) {
      if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
      const double up = buildup(db, p.alpha, p.elevator + h, c.flap, c.thrust_coefficient).cm;
      const double down = buildup(db, p.alpha, p.elevator - h, c.flap, c.thrust_coefficient).cm;
      const double w = 1.0 / (p.cm_elevator.std_error * p.cm_elevator.std_error);
      sum += w * p.cm_elevator.value / ((up - down) / (2 * h));
      weights += w;
    }
    // The build-up's elevator power, divided into the estimates and averaged, is 1.
    CHECK(sum / weights == Approx(1.0).epsilon(1e-12));
    const double clean = db.tail(IceState::clean).eta(c.flap, c.thrust_coefficient);
    CHECK(db.tail(IceState::iced).eta(c.flap, c.thrust_coefficient) ==
          Approx(1.2 * clean).epsilon(1e-15));
    CHECK(clean > 0.7);
    CHECK(clean < 1.3);
  }
}

TEST_CASE("Cm's elevator slope per side is matched by the clean tail, through the build-up",
          "[build]") {
  // The reference totals with Cm's elevator slope per side of zero deflection, trailing edge
  // up -1.9 and down -1.5 /rad. The simulator's build-up's one-sided slopes at zero
  // (over 5 deg), divided into the estimates and averaged over every fitted breakpoint of
  // every configuration, are 1 on each side, as for eta_t; without the sides the built tail
  // is about 30 % stronger trailing edge up than down, so the check is not vacuous. The
  // totals are still given back exactly, and the iced tail is the unscaled one.
  const double h = 5.0 * kDegree;
  const auto one_sided = [&](const AeroDatabase& db, const TotalsConfiguration& c, double a) {
    const double zero = buildup(db, a, 0.0, c.flap, c.thrust_coefficient).cm;
    return std::pair{(zero - buildup(db, a, -h, c.flap, c.thrust_coefficient).cm) / h,
                     (buildup(db, a, h, c.flap, c.thrust_coefficient).cm - zero) / h};
  };
  const BuildInputs plain = reference_twin_otter_inputs();
  BuildInputs in = plain;
  for (auto& c : in.totals.configurations)
    for (auto& p : c.points) p.elevator_sides = ElevatorSides{{-1.9, 0.02}, {-1.5, 0.03}};
  const BuildResult built = build_database(in);
  const BuildResult unscaled = build_database(plain);
  CHECK(built.report.elevator_up_factor != built.report.elevator_down_factor);
  CHECK(unscaled.report.elevator_up_factor == 1.0);
  double up = 0.0, down = 0.0, w_up = 0.0, w_down = 0.0, asymmetry = 0.0;
  int points = 0;
  for (const auto& c : in.totals.configurations)
    for (const auto& p : c.points) {
      if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
      const auto [s_up, s_down] = one_sided(built.database, c, p.alpha);
      up += p.elevator_sides->cm_up.value / s_up / (0.02 * 0.02);
      w_up += 1.0 / (0.02 * 0.02);
      down += p.elevator_sides->cm_down.value / s_down / (0.03 * 0.03);
      w_down += 1.0 / (0.03 * 0.03);
      const auto [u_up, u_down] = one_sided(unscaled.database, c, p.alpha);
      asymmetry = std::max(asymmetry, u_up / u_down);
      const Coefficients b =
          buildup(built.database, p.alpha, p.elevator, c.flap, c.thrust_coefficient);
      CHECK(std::abs(b.cm - p.cm.value) < 1e-9 * std::max(std::abs(p.cm.value), b.tail_scale));
      ++points;
    }
  REQUIRE(points == 48);
  CHECK(up / w_up == Approx(1.0).epsilon(1e-12));
  CHECK(down / w_down == Approx(1.0).epsilon(1e-12));
  CHECK(asymmetry > 1.2);
  CHECK(built.database.tail(IceState::iced).lift.values() ==
        unscaled.database.tail(IceState::iced).lift.values());
  // The elevator's eta_t is the seed's Cmde match of the unscaled tail.
  CHECK(built.database.tail(IceState::clean).eta.values() ==
        unscaled.database.tail(IceState::clean).eta.values());
}

TEST_CASE("rate derivatives: wing-body + tail q and lag effects give back CZq and Cmq", "[build]") {
  const BuildInputs in = reference_twin_otter_inputs();
  const AeroDatabase db = build_database(in).database;
  const auto& c = in.totals.configurations.front();  // lowest CT: the rate tables' source
  const double dq = 1e-4;                            // rad/s, inside one tail-table cell
  const double qhat_per_q = db.wing().chord / (2 * kSpeed);
  const double lag_time = db.tail_geometry().downwash_lag_length / kSpeed;
  for (const auto& p : c.points) {
    // A pitch rate q with alpha-dot = q: the lagged downwash trails the current one by
    // deps/dalpha alpha-dot tau (tau = l_lag / V, simulator/downwash_lag.h).
    const double deps =
        db.downwash().depsilon_dalpha(p.alpha, c.flap, c.thrust_coefficient, kSpeed) * dq *
        lag_time;
    const auto up =
        buildup(db, p.alpha, p.elevator, c.flap, c.thrust_coefficient, dq, IceState::clean, -deps);
    const auto down =
        buildup(db, p.alpha, p.elevator, c.flap, c.thrust_coefficient, -dq, IceState::clean, deps);
    const double czq = (up.cz - down.cz) / (2 * dq * qhat_per_q);
    const double cmq = (up.cm - down.cm) / (2 * dq * qhat_per_q);
    // The builder removes the tail's slope over +-0.5 deg (seed); the build-up adds the
    // local one: equal where the 3-D tail table is linear, a few per cent apart elsewhere.
    CHECK(czq == Approx(p.cz_q.value).epsilon(0.05));
    CHECK(cmq == Approx(p.cm_q.value).epsilon(0.05));
  }
}

TEST_CASE("the reference database trims with plausible alpha and elevator", "[reference]") {
  const AeroDatabase db = reference_twin_otter();
  CHECK(db.identity().kind == DatabaseKind::reference);
  CHECK(db.identity().source_notes.find("NOT FLIGHT-TEST TRUTH") != std::string::npos);
  const AeroDatabase linear = simulator::make_linear_database(simulator::uiuc_twin_otter_linear());
  const double altitude = 7000 * units::kFoot;
  for (const double ktas : {80.0, 100.0, 140.0}) {
    const auto t = simulator::trim_straight(db, twin_otter(), ktas * units::kKnot, altitude);
    const auto l = simulator::trim_straight(linear, twin_otter(), ktas * units::kKnot, altitude);
    REQUIRE(t.converged);
    REQUIRE(l.converged);
    std::printf(
        "reference trim %g KTAS 7000 ft flaps 0: alpha %.3f deg, elevator %.3f deg, CT %.4f "
        "(UIUC linear: %.3f, %.3f, %.4f)\n",
        ktas, t.alpha / kDegree, t.elevator / kDegree, t.thrust_coefficient, l.alpha / kDegree,
        l.elevator / kDegree, l.thrust_coefficient);
    CHECK(t.residual < 1e-10);
    // Same totals as the UIUC linear model inside the flight-test range: the trims agree to
    // what the separated nonlinear tail (CZde from the tail, not the estimate) changes.
    CHECK(std::abs(t.alpha - l.alpha) < 0.5 * kDegree);
    CHECK(std::abs(t.elevator - l.elevator) < 1.0 * kDegree);
    CHECK(t.thrust_coefficient > 0.0);
    CHECK(t.thrust_coefficient < 0.3);  // past the CT axis (0.14) the power effects clamp
  }
}

TEST_CASE("outside the tested alpha, Cm keeps the static stability at the edge's elevator",
          "[reference][extension]") {
  // The reference totals are trimmed (Cm = 0 along their reference elevator, the trim line
  // de = -(Cm0 + Cm_alpha alpha)/Cm_de), so their slope along that line is 0. Held at the
  // edge's elevator past the tested -2 .. 12 deg, the built Cm must fall with the UIUC
  // Cm_alpha, -1.310 per rad (reference-facts §8), not stay flat (it did until 2026-12-21:
  // the aircraft was neutrally stable there, e.g. in every zero-g pushover).
  const AeroDatabase db = reference_twin_otter();
  const double cma = -1.310, cm0 = 0.040, cmde = -1.740;
  for (const double edge : {-2.0 * kDegree, 12.0 * kDegree}) {
    const double de = -(cm0 + cma * edge) / cmde;  // the reference elevator at the edge
    const double beyond = edge + (edge < 0.0 ? -6.0 : 4.0) * kDegree;
    const Coefficients at_edge = buildup(db, edge, de, 0.0, 0.0);
    const Coefficients past = buildup(db, beyond, de, 0.0, 0.0);
    INFO("edge " << edge / kDegree << " deg: Cm " << at_edge.cm << ", at " << beyond / kDegree
                 << " deg " << past.cm);
    CHECK(at_edge.cm == Approx(0.0).margin(1e-9));  // the trimmed totals
    // The wing-body table takes the tail share at the same elevator out: exact.
    CHECK((past.cm - at_edge.cm) / (beyond - edge) == Approx(cma).epsilon(1e-9));
  }
}

TEST_CASE("the reference lift stalls at the CLmax built in, for every flap", "[reference]") {
  const BuildInputs in = reference_twin_otter_inputs();
  const BuildResult r = build_database(in);
  const AeroDatabase& db = r.database;
  for (const auto& c : r.report.configurations) {
    if (c.thrust_coefficient != 0.0) continue;
    // Lift of the build-up along alpha at the reference elevator of the fitted range's upper
    // edge (the builder holds it past the edge; higher flaps take the highest tested flap's).
    const auto* tested = find_configuration(in.totals, std::min(c.flap, 10 * kDegree), 0.0);
    REQUIRE(tested != nullptr);
    const double de = tested->points.back().elevator;
    double best = -1e9, best_alpha = 0.0;
    for (double a = 0.0; a <= 20.0 * kDegree; a += 0.05 * kDegree) {
      const auto b = buildup(db, a, de, c.flap, 0.0);
      const double cl = -b.cz * std::cos(a) + b.cx * std::sin(a);
      if (cl > best) best = cl, best_alpha = a;
    }
    std::printf("flap %g deg: CLmax %.4f at %.2f deg (built in %.3f at %.2f deg)\n",
                c.flap / kDegree, best, best_alpha / kDegree, c.cl_max, c.stall_alpha / kDegree);
    // 1-deg breakpoints clip the parabolic top by at most a_e/(2D) (0.5 deg)^2 < 0.01; the
    // elevator here differs from the reference one by a few degrees (CZde ~ 0.6/rad).
    CHECK(best == Approx(c.cl_max).margin(0.01));
    CHECK(std::abs(best_alpha - c.stall_alpha) < 1.0 * kDegree);
    const auto past = buildup(db, c.stall_alpha + 4 * kDegree, de, c.flap, 0.0);
    const double a = c.stall_alpha + 4 * kDegree;
    CHECK(-past.cz * std::cos(a) + past.cx * std::sin(a) < best - 0.05);
  }
}

TEST_CASE("the iced reference tail stalls at a smaller |alpha_t| than the clean one",
          "[reference]") {
  const AeroDatabase db = reference_twin_otter();
  const auto stall = [&](IceState ice) {
    double lowest = 1e9, at = 0.0;
    for (double a = -24.0 * kDegree; a <= 0.0; a += 0.05 * kDegree) {
      const double cl = db.tail(ice).lift(a, 0.0);
      if (cl < lowest) lowest = cl, at = a;
    }
    return std::pair{at, lowest};
  };
  const auto [clean_alpha, clean_cl] = stall(IceState::clean);
  const auto [iced_alpha, iced_cl] = stall(IceState::iced);
  std::printf("tail stall at de = 0: clean %.2f deg CL %.3f, iced %.2f deg CL %.3f\n",
              clean_alpha / kDegree, clean_cl, iced_alpha / kDegree, iced_cl);
  CHECK(std::abs(iced_alpha) < std::abs(clean_alpha) - 4 * kDegree);
  CHECK(std::abs(iced_cl) < std::abs(clean_cl));
}

TEST_CASE("the reference build is deterministic", "[reference]") {
  const AeroDatabase a = reference_twin_otter(), b = reference_twin_otter();
  CHECK(a.wing_body().cx.values() == b.wing_body().cx.values());
  CHECK(a.wing_body().cm.values() == b.wing_body().cm.values());
  CHECK(a.tail(IceState::iced).hinge_moment.values() ==
        b.tail(IceState::iced).hinge_moment.values());
  CHECK(a.downwash().epsilon.values() == b.downwash().epsilon.values());
}

TEST_CASE("lift extension by hand: stall parabola, post-stall line, mirror", "[extension]") {
  // CL = 5 (alpha + 2 deg) on -2 .. 12 deg, CLmax 1.5:
  //   CL_e = 5 x 14 deg = 1.221730, D = 2 (1.5 - 1.221730)/5 = 0.111308 rad = 6.377 deg,
  //   alpha_s = 18.377 deg; alpha_0 = -2 deg.
  std::vector<double> a, cl;
  for (int d = -2; d <= 12; d += 2) {
    a.push_back(d * kDegree);
    cl.push_back(5.0 * (d + 2) * kDegree);
  }
  const ExtendedLift lift(a, cl, 1.5);
  const double d = 2 * (1.5 - 5.0 * 14 * kDegree) / 5.0;
  CHECK(lift.stall_alpha() == Approx(12 * kDegree + d).epsilon(1e-14));
  CHECK(lift.zero_lift_alpha() == Approx(-2 * kDegree).epsilon(1e-14));
  CHECK(lift(lift.stall_alpha()) == Approx(1.5).epsilon(1e-14));
  CHECK(lift(6 * kDegree) == Approx(5.0 * 8 * kDegree).epsilon(1e-14));
  // Halfway up the parabola: CLmax - 5 (D/2)^2 / (2D) = 1.5 - 5 D / 8.
  CHECK(lift(12 * kDegree + d / 2) == Approx(1.5 - 5 * d / 8).epsilon(1e-13));
  // Past the knee (alpha_s + D/2) a line of slope -2.5, floored at 0.7 CLmax.
  const double knee = lift.stall_alpha() + d / 2;
  CHECK(lift(knee + 0.01) == Approx(1.5 - 5 * d / 8 - 2.5 * 0.01).epsilon(1e-13));
  CHECK(lift(knee + 1.0) == Approx(0.7 * 1.5).epsilon(1e-14));
  // Mirror about -2 deg: CL(-2 - x) = -CL(-2 + x).
  for (const double x : {1.0, 5.0, 15.0, 20.0})
    CHECK(lift(-2 * kDegree - x * kDegree) ==
          Approx(-lift(-2 * kDegree + x * kDegree)).epsilon(1e-13));
  CHECK(lift.shifted(0.3)(20 * kDegree) == Approx(lift(20 * kDegree) + 0.3).epsilon(1e-14));
  CHECK_THROWS_AS(ExtendedLift(a, cl, 1.0), InputError);
}

// Data ending far below stall: CL = 5 (alpha + 2 deg) on -2 .. 2 deg, CLmax 1.5. The seed's
// form would round over D = 2 (1.5 - 0.349)/5 = 0.4604 rad = 26.4 deg; capped at 8 deg the
// lift stays linear to the rounding's start, by hand:
//   alpha_s = 2 deg + (1.5 - 5 x 4 deg)/5 + 4 deg,  start = alpha_s - 8 deg.
TEST_CASE("lift extension keeps an attached-flow line when the data end far below stall",
          "[extension]") {
  std::vector<double> a, cl;
  for (int d = -2; d <= 2; d += 2) {
    a.push_back(d * kDegree);
    cl.push_back(5.0 * (d + 2) * kDegree);
  }
  const double width = 8.0 * kDegree;
  const ExtendedLift lift(a, cl, 1.5, width);
  const double cl_e = 5.0 * 4 * kDegree;
  const double stall = 2 * kDegree + (1.5 - cl_e) / 5.0 + width / 2;
  CHECK(lift.stall_alpha() == Approx(stall).epsilon(1e-14));
  CHECK(lift(stall) == Approx(1.5).epsilon(1e-14));
  const double start = stall - width;
  CHECK(start > 10 * kDegree);  // linear well past the data
  for (const double x : {4.0, 8.0, 10.0})
    CHECK(lift(x * kDegree) == Approx(5.0 * (x + 2) * kDegree).epsilon(1e-14));
  // C1 at the rounding's start: the parabola's value and slope equal the line's (h = 1e-6
  // past it the parabola is below the line by a_e h^2 / (2 D) = 1.8e-11).
  const double h = 1e-6;
  CHECK(lift(start + h) == Approx(cl_e + 5.0 * (start + h - 2 * kDegree)).margin(3e-11));
  CHECK((lift(start + h) - lift(start - h)) / (2 * h) == Approx(5.0).epsilon(1e-5));
  // Halfway up the rounding: CLmax - 5 (D/2)^2 / (2D) = 1.5 - 5 D / 8.
  CHECK(lift(start + width / 2) == Approx(1.5 - 5 * width / 8).epsilon(1e-13));
  // Without the cap the seed's form: slope falling from the data's edge.
  const ExtendedLift seed(a, cl, 1.5);
  CHECK(seed.stall_alpha() == Approx(2 * kDegree + 2 * (1.5 - cl_e) / 5.0).epsilon(1e-14));
  CHECK(seed(8 * kDegree) < lift(8 * kDegree));
  // Data that reach near stall (the rounding narrower than the cap) are not changed.
  std::vector<double> a2, cl2;
  for (int d = -2; d <= 12; d += 2) {
    a2.push_back(d * kDegree);
    cl2.push_back(5.0 * (d + 2) * kDegree);
  }
  const ExtendedLift near(a2, cl2, 1.5, width), seed_near(a2, cl2, 1.5);
  for (const double x : {12.0, 14.0, 16.0, 19.0})
    CHECK(near(x * kDegree) == seed_near(x * kDegree));
  CHECK_THROWS_AS(ExtendedLift(a, cl, 1.5, 0.0), InputError);
}

TEST_CASE("drag polar: standard-form constants recovered, thrust effect by hand", "[polar]") {
  // CD = 0.03 + 0.04 CL^2 + 0.02 (CL - 0.2)^2 = 0.0308 - 0.008 CL + 0.06 CL^2.
  std::vector<double> cl, cd;
  for (int i = -5; i <= 15; ++i) {
    const double c = 0.1 * i;
    cl.push_back(c);
    cd.push_back(0.03 + 0.04 * c * c + 0.02 * (c - 0.2) * (c - 0.2));
  }
  const DragPolar p = fit_drag_polar(cl, cd, 0.2);
  CHECK(p.cd0 == Approx(0.0308).epsilon(1e-12));
  CHECK(p.k1 == Approx(-0.008).epsilon(1e-10));
  CHECK(p.cd_min == Approx(0.03).epsilon(1e-12));
  CHECK(p.k_prime == Approx(0.04).epsilon(1e-10));
  CHECK(p.k_double_prime == Approx(0.02).epsilon(1e-10));
  CHECK(thrust_drag_increment(0.14, 0.8) == Approx(-1.086 * 0.14 * 0.8).epsilon(1e-15));
}

TEST_CASE("bad totals are refused with the configuration named", "[build]") {
  BuildInputs in = reference_twin_otter_inputs();
  in.totals.configurations.pop_back();
  CHECK_THROWS_AS(build_database(in), InputError);
  BuildInputs in2 = reference_twin_otter_inputs();
  in2.options.flaps.erase(in2.options.flaps.begin());  // no CLmax for flaps 0
  CHECK_THROWS_AS(build_database(in2), InputError);
}

TEST_CASE("the reference database survives the HDF5 round trip", "[reference]") {
  const test::TempDir dir;
  const AeroDatabase db = reference_twin_otter();
  const auto path = dir.path() / "reference.h5";
  write_aero_database(path, db, Publish::no_clobber, {{"note", "test"}});
  const AeroDatabase back = read_aero_database(path);
  CHECK(back.identity().kind == DatabaseKind::reference);
  CHECK(back.wing_body().cx.values() == db.wing_body().cx.values());
  CHECK(back.tail(IceState::iced).lift.values() == db.tail(IceState::iced).lift.values());
  CHECK(back.downwash().depsilon_dalpha.values() == db.downwash().depsilon_dalpha.values());
}

TEST_CASE("the reference trims iced and with full flap", "[reference]") {
  const AeroDatabase db = reference_twin_otter();
  const double altitude = 7000 * units::kFoot;
  simulator::AircraftSetup iced = twin_otter();
  iced.ice = IceState::iced;
  const auto c = simulator::trim_straight(db, twin_otter(), 100 * units::kKnot, altitude);
  const auto i = simulator::trim_straight(db, iced, 100 * units::kKnot, altitude);
  REQUIRE(c.converged);
  REQUIRE(i.converged);
  // The iced tail (eta 1.2 x, LEWICE section) needs a different elevator for the same
  // balance, but the wing carries the same weight: alpha within 0.3 deg.
  CHECK(std::abs(i.alpha - c.alpha) < 0.3 * kDegree);
  CHECK(i.elevator != c.elevator);
  const auto f =
      simulator::trim_straight(db, twin_otter(40 * kDegree), 80 * units::kKnot, altitude);
  REQUIRE(f.converged);
  std::printf(
      "reference trim 100 KTAS iced: alpha %.3f deg, elevator %.3f deg; 80 KTAS flaps 40: "
      "alpha %.3f deg, elevator %.3f deg, CT %.4f\n",
      i.alpha / kDegree, i.elevator / kDegree, f.alpha / kDegree, f.elevator / kDegree,
      f.thrust_coefficient);
  // Flaps 40 adds about 1.0 of CL at the same alpha: 80 KTAS trims well below the clean
  // trim's 10.3 deg.
  CHECK(f.alpha < 5.0 * kDegree);
}

// The SYNTHETIC trainer (synthetic/reference_trainer.h, not a real aircraft): a second
// aircraft through the same build, checked against the simulator's build-up as the Twin
// Otter is.
TEST_CASE("the trainer: wing-body + tail gives back its totals at every fitted breakpoint",
          "[build][trainer]") {
  const BuildInputs in = reference_trainer_inputs();
  CHECK(in.power.engines == 1);
  const AeroDatabase db = build_database(in).database;
  CHECK(db.identity().name == "reference-trainer");
  CHECK(db.identity().source_notes.find("NOT A REAL AIRCRAFT") != std::string::npos);
  int points = 0;
  for (const auto& c : in.totals.configurations)
    for (const auto& p : c.points) {
      const Coefficients b = buildup(db, p.alpha, p.elevator, c.flap, c.thrust_coefficient);
      for (const auto& [got, want] :
           {std::pair{b.cx, p.cx.value}, {b.cz, p.cz.value}, {b.cm, p.cm.value}})
        CHECK(std::abs(got - want) / std::max(std::abs(want), b.tail_scale) < 1e-9);
      ++points;
    }
  CHECK(points == 4 * 8);  // flaps 0, 20 x CT 0, 0.12 x alpha -2 .. 12 every 2 deg
  // Its own tail and wing, not the Twin Otter's: S 174 ft^2, S_t 21.5 ft^2 at 15.1 ft.
  const double ft = units::kFoot;
  CHECK(db.wing().area == Approx(174.0 * ft * ft).epsilon(1e-12));
  CHECK(db.tail_geometry().area == Approx(21.5 * ft * ft).epsilon(1e-12));
  CHECK(db.tail_geometry().arm == Approx(15.1 * ft).epsilon(1e-12));
  // Cmde matching gives a plausible tail efficiency for its tail and elevator.
  for (const auto& c : in.totals.configurations) {
    const double eta = db.tail(IceState::clean).eta(c.flap, c.thrust_coefficient);
    CHECK(eta > 0.7);
    CHECK(eta < 1.3);
  }
}

// The slipstream term takes the thrust coefficient per propeller, CT S V^2/(2 N n^2 D^4)
// (database_build.h; N = PowerEffect::engines), in DATCOM's parameter n^2 D^2 CT_prop / V^2 = CT S
// / (2 N D^2) (downwash.h): one propeller of diameter D loads its slipstream as two of diameter D /
// sqrt(2) do, so the two builds' downwash tables agree, and two of diameter D (half the thrust
// each) give less power-on downwash than one.
TEST_CASE("the slipstream's thrust coefficient is per propeller", "[build]") {
  BuildInputs one = reference_trainer_inputs();
  one.power.engines = 1;
  BuildInputs two_small = one;
  two_small.power.engines = 2;
  two_small.power.prop_diameter = one.power.prop_diameter / std::sqrt(2.0);
  BuildInputs two = one;
  two.power.engines = 2;
  const AeroDatabase a = build_database(one).database;
  const AeroDatabase b = build_database(two_small).database;
  const AeroDatabase c = build_database(two).database;
  const double ct = 0.12;
  for (const double alpha_deg : {0.0, 4.0, 8.0})
    for (const double flap_deg : {0.0, 20.0}) {
      INFO("alpha " << alpha_deg << " flap " << flap_deg);
      const double alpha = alpha_deg * kDegree, flap = flap_deg * kDegree;
      const double ea = a.downwash().epsilon(alpha, flap, ct, kSpeed);
      CHECK(b.downwash().epsilon(alpha, flap, ct, kSpeed) == Approx(ea).epsilon(1e-9));
      CHECK(c.downwash().epsilon(alpha, flap, ct, kSpeed) < ea);
      // Power off, the propellers do not matter.
      CHECK(c.downwash().epsilon(alpha, flap, 0.0, kSpeed) ==
            Approx(a.downwash().epsilon(alpha, flap, 0.0, kSpeed)).epsilon(1e-12));
    }
  one.power.engines = 0;
  CHECK_THROWS_AS(build_database(one), InputError);
}

// configured_database (simulator/configured_database.h) against the whole database: the
// build-up at the held flap (and CT) must give every output bit for bit, values and Jet
// derivatives, on the reference Twin Otter (flaps 0..40 deg, CT 0, 0.07, 0.14), at flaps
// on and between breakpoints, with CT held and moving; and the tables must really have
// lost their flap axis where the slice is exact (else the test would pass vacuously).

#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <random>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "simulator/aero_buildup.h"
#include "simulator/configured_database.h"
#include "synthetic/reference_twin_otter.h"

using namespace tailsim;
using namespace tailsim::simulator;

namespace {

using J = ceres::Jet<double, 3>;

template <class T>
void require_equal(const AeroBuildup<T>& a, const AeroBuildup<T>& b) {
  const auto same = [](const T& x, const T& y) {
    if constexpr (std::is_same_v<T, double>) {
      REQUIRE(x == y);
    } else {
      REQUIRE(x.a == y.a);
      for (int i = 0; i < 3; ++i) REQUIRE(x.v[i] == y.v[i]);
    }
  };
  for (int i = 0; i < 3; ++i) {
    same(a.wrench.force[i], b.wrench.force[i]);
    same(a.wrench.moment[i], b.wrench.moment[i]);
  }
  same(a.alpha_tail, b.alpha_tail);
  same(a.epsilon, b.epsilon);
  same(a.depsilon_dalpha, b.depsilon_dalpha);
  same(a.eta_t, b.eta_t);
  same(a.hinge_moment, b.hinge_moment);
}

// Random conditions over the tested and post-stall range; Jets in alpha, q, elevator.
void compare(const AeroDatabase& whole, const AeroDatabase& held, double flap, double ct,
             IceState ice) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> alpha(-0.25, 0.45), q(-0.3, 0.3), v(35.0, 80.0),
      de(-0.45, 0.25), small(-0.1, 0.1), eps(-0.05, 0.15);
  for (int i = 0; i < 300; ++i) {
    const FlightCondition<double> f{v(rng), alpha(rng), small(rng),           small(rng),
                                    q(rng), small(rng), 0.6 * v(rng) * v(rng)};
    const ControlSurfaces<double> c{de(rng), small(rng), small(rng)};
    const AeroConfiguration<double> k{flap, ct, ice};
    const double e = eps(rng);
    require_equal(aero_buildup(held, f, c, k, e), aero_buildup(whole, f, c, k, e));
    const FlightCondition<J> fj{J(f.airspeed), J(f.alpha, 0),        J(f.beta), J(f.p), J(f.q, 1),
                                J(f.r),        J(f.dynamic_pressure)};
    const ControlSurfaces<J> cj{J(c.elevator, 2), J(c.aileron), J(c.rudder)};
    const AeroConfiguration<J> kj{flap, J(ct), ice};
    require_equal(aero_buildup(held, fj, cj, kj, J(e)), aero_buildup(whole, fj, cj, kj, J(e)));
  }
}

}  // namespace

TEST_CASE("configured database: the build-up at the held flap and CT is the whole database's") {
  const AeroDatabase whole = synthetic::reference_twin_otter();
  for (const double flap_deg : {0.0, 10.0, 15.0, 40.0}) {
    const double flap = flap_deg * units::kDegree;
    for (const double ct : {0.0, 0.05}) {
      const AeroDatabase held = configured_database(whole, flap, ct);
      // Every flap and CT axis is down to one breakpoint.
      REQUIRE(held.wing_body().cx.grid().axis(1).breakpoints.size() == 1);
      REQUIRE(held.wing_body().cx.grid().axis(2).breakpoints.size() == 1);
      REQUIRE(held.downwash().epsilon.grid().axis(1).breakpoints.size() == 1);
      REQUIRE(held.lateral().cn_r.grid().axis(1).breakpoints.size() == 1);
      REQUIRE(held.tail(IceState::iced).eta.grid().size() == 1);
      // So the build-up takes its short cut: eta_t read, not looked up.
      const SharedGrids& s = held.shared_grids();
      REQUIRE(s.eta_held_clean);
      REQUIRE(s.eta_held_iced);
      REQUIRE_FALSE(whole.shared_grids().eta_held_clean);
      compare(whole, held, flap, ct, IceState::clean);
      compare(whole, held, flap, ct, IceState::iced);
    }
  }
}

TEST_CASE("configured database: with CT moving, the flap is held only where that is exact") {
  const AeroDatabase whole = synthetic::reference_twin_otter();
  const AeroDatabase on = configured_database(whole, 10.0 * units::kDegree, std::nullopt);
  REQUIRE(on.wing_body().cx.grid().axis(1).breakpoints.size() == 1);
  REQUIRE(on.wing_body().cx.grid().axis(2).breakpoints.size() == 3);
  const AeroDatabase between = configured_database(whole, 15.0 * units::kDegree, std::nullopt);
  REQUIRE(between.wing_body().cx.grid().axis(1).breakpoints.size() == 5);    // kept whole
  REQUIRE(between.wing_body().cz_q.grid().axis(1).breakpoints.size() == 1);  // flap innermost
  // CT moves: eta_t keeps its lookup.
  REQUIRE_FALSE(on.shared_grids().eta_held_iced);
  for (const double ct : {0.0, 0.03, 0.1, 0.14}) {
    compare(whole, on, 10.0 * units::kDegree, ct, IceState::iced);
    compare(whole, between, 15.0 * units::kDegree, ct, IceState::clean);
  }
}

TEST_CASE("configured database: a build-up at another flap or CT still throws") {
  // The short cut reads held eta_t without its own checks; the wing-body lookup, made
  // first on the same coordinates, must still refuse a configuration the tables do not hold.
  const AeroDatabase whole = synthetic::reference_twin_otter();
  const AeroDatabase held = configured_database(whole, 10.0 * units::kDegree, 0.05);
  const FlightCondition<double> f{50.0, 0.05, 0.0, 0.0, 0.0, 0.0, 1500.0};
  const ControlSurfaces<double> c{-0.02, 0.0, 0.0};
  CHECK_NOTHROW(aero_buildup(held, f, c, {10.0 * units::kDegree, 0.05, IceState::iced}, 0.0));
  CHECK_THROWS_AS(aero_buildup(held, f, c, {20.0 * units::kDegree, 0.05, IceState::iced}, 0.0),
                  NumericalError);
  CHECK_THROWS_AS(aero_buildup(held, f, c, {10.0 * units::kDegree, 0.06, IceState::clean}, 0.0),
                  NumericalError);
}

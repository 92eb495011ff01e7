// exact_slice (core/table_slice.h): a table held at one value of one axis. References: the
// table's own lookup (the slice must equal it bit for bit wherever it is offered, values
// and Jet derivatives) and a table linear in every axis, whose slice is known in closed
// form.

#include <ceres/jet.h>
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/table_slice.h"

using namespace tailsim;

namespace {

using J = ceres::Jet<double, 2>;

// Over (alpha, flap, thrust_coefficient); values not round in binary.
GriddedTable wing_like(OutOfRange flap_policy = OutOfRange::clamp) {
  const std::vector<Axis> axes{
      Axis{"alpha", "rad", {-0.2, -0.05, 0.0, 0.1, 0.3}, OutOfRange::extrapolate},
      Axis{"flap", "rad", {0.0, 0.17, 0.35}, flap_policy},
      Axis{"thrust_coefficient", "1", {0.0, 0.07, 0.14}, OutOfRange::clamp}};
  std::vector<double> v(5 * 3 * 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.3 * std::sin(1.7 + 0.91 * double(i));
  return GriddedTable("CZ_wb", "1", "test", axes, v);
}

// Equal lookups (doubles and Jets in alpha) at random alpha and the other axes' values.
void require_same_lookups(const GriddedTable& whole, const GriddedTable& slice, double flap,
                          double ct) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> alpha(-0.3, 0.4);
  for (int i = 0; i < 200; ++i) {
    const double a = alpha(rng);
    REQUIRE(slice(a, flap, ct) == whole(a, flap, ct));
    const J aj(a, 0), fj(flap), cj(ct);
    const J s = slice(aj, fj, cj), w = whole(aj, fj, cj);
    REQUIRE(s.a == w.a);
    REQUIRE(s.v[0] == w.v[0]);
    REQUIRE(s.v[1] == w.v[1]);
  }
}

}  // namespace

TEST_CASE("table_slice: the innermost axis is held exactly at any value") {
  const GriddedTable t = wing_like();
  for (const double ct : {0.0, 0.0313, 0.07, 0.1234, 0.14, 0.2}) {
    const std::optional<GriddedTable> s = exact_slice(t, "thrust_coefficient", ct);
    REQUIRE(s);
    REQUIRE(s->grid().axis(2).breakpoints == std::vector<double>{ct});
    REQUIRE(s->values().size() == 15);
    for (const double flap : {0.0, 0.05, 0.17, 0.3, 0.35}) require_same_lookups(t, *s, flap, ct);
  }
}

TEST_CASE("table_slice: a middle axis is held exactly on a breakpoint or once the inner axes are") {
  const GriddedTable t = wing_like();
  SECTION("on a breakpoint, and clamped beyond the last") {
    for (const double flap : {0.0, 0.17, 0.35, 0.5}) {
      const std::optional<GriddedTable> s = exact_slice(t, "flap", flap);
      REQUIRE(s);
      for (const double ct : {0.0, 0.05, 0.14}) require_same_lookups(t, *s, flap, ct);
    }
  }
  SECTION("between breakpoints with CT still moving: refused (the blend order would change)") {
    REQUIRE_FALSE(exact_slice(t, "flap", 0.1));
  }
  SECTION("between breakpoints after CT is held") {
    const std::optional<GriddedTable> by_ct = exact_slice(t, "thrust_coefficient", 0.0417);
    REQUIRE(by_ct);
    const std::optional<GriddedTable> s = exact_slice(*by_ct, "flap", 0.1);
    REQUIRE(s);
    REQUIRE(s->values().size() == 5);
    require_same_lookups(t, *s, 0.1, 0.0417);
  }
}

TEST_CASE("table_slice: the slice of a table linear in every axis is the closed-form line") {
  const std::vector<double> alphas{-0.2, 0.0, 0.25};
  std::vector<double> v;
  for (double a : alphas)
    for (double f : {0.0, 0.2, 0.4})
      for (double c : {0.0, 0.1}) v.push_back(2.0 * a + 3.0 * f - c);
  const GriddedTable t("CX_wb", "1", "test",
                       {Axis{"alpha", "rad", alphas, OutOfRange::clamp},
                        Axis{"flap", "rad", {0.0, 0.2, 0.4}, OutOfRange::clamp},
                        Axis{"thrust_coefficient", "1", {0.0, 0.1}, OutOfRange::clamp}},
                       v);
  const GriddedTable s = *exact_slice(*exact_slice(t, "thrust_coefficient", 0.03), "flap", 0.29);
  for (std::size_t i = 0; i < alphas.size(); ++i)
    REQUIRE(s.values()[i] == Approx(2.0 * alphas[i] + 0.87 - 0.03).margin(1e-15));
}

TEST_CASE("table_slice: the slice answers only at its value, and bad values are refused") {
  const GriddedTable t = wing_like(OutOfRange::error);
  const GriddedTable s = *exact_slice(t, "flap", 0.17);
  REQUIRE(s(0.0, 0.17, 0.0) == t(0.0, 0.17, 0.0));
  REQUIRE_THROWS_AS(s(0.0, 0.18, 0.0), NumericalError);
  REQUIRE_THROWS_AS(exact_slice(t, "flap", 0.4), NumericalError);  // outside an error axis
  REQUIRE_THROWS_AS(exact_slice(t, "flap", std::nan("")), NumericalError);
  REQUIRE_FALSE(exact_slice(t, "airspeed", 50.0));  // no such axis
}

#include "core/gridded_table.h"
#include "core/numerical_error.h"

#include <ceres/jet.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/input_error.h"

using Catch::Matchers::Contains;
using tailsim::Axis;
using tailsim::GriddedTable;
using tailsim::InputError;
using tailsim::NumericalError;
using tailsim::OutOfRange;
using tailsim::TableGrid;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Breakpoints with random spacing in [0.1, 2.1), so no grid in these tests is uniform.
std::vector<double> random_breakpoints(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> start(-3.0, 1.0), step(0.1, 2.1);
  std::vector<double> b{start(rng)};
  while (b.size() < n) b.push_back(b.back() + step(rng));
  return b;
}

std::vector<Axis> random_axes(std::mt19937_64& rng, const std::vector<std::size_t>& shape,
                              OutOfRange policy = OutOfRange::error) {
  std::vector<Axis> axes;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    std::string name = "x";  // appended, not "x" + ...: g++ 12 -O2 false -Wrestrict
    name += std::to_string(d);
    axes.push_back({name, "1", random_breakpoints(rng, shape[d]), policy});
  }
  return axes;
}

// Row-major multi-index of flat index k.
std::vector<std::size_t> unflatten(const TableGrid& g, std::size_t k) {
  std::vector<std::size_t> index(g.rank());
  for (std::size_t d = 0; d < g.rank(); ++d) index[d] = (k / g.stride(d)) % g.shape()[d];
  return index;
}

// f(x) = sum over subsets S of the axes of c_S * prod_{d in S} x_d: multilinear, so the
// multilinear interpolant of its grid values is f itself, inside and outside the grid.
struct Multilinear {
  std::vector<double> c;  // c[S], S a bit mask over axes
  template <class T>
  T operator()(const std::vector<T>& x) const {
    T sum(0.0);
    for (std::size_t s = 0; s < c.size(); ++s) {
      T term(c[s]);
      for (std::size_t d = 0; d < x.size(); ++d)
        if (s >> d & 1u) term = term * x[d];
      sum = sum + term;
    }
    return sum;
  }
  // Upper bound of |terms| on the box |x_d| <= r_d: the scale of the rounding errors.
  double scale(const std::vector<double>& r) const {
    double sum = 0.0;
    for (std::size_t s = 0; s < c.size(); ++s) {
      double term = std::abs(c[s]);
      for (std::size_t d = 0; d < r.size(); ++d)
        if (s >> d & 1u) term *= r[d];
      sum += term;
    }
    return sum;
  }
};

GriddedTable tabulate(const std::string& name, std::vector<Axis> axes, const Multilinear& f) {
  const TableGrid grid(axes);
  std::vector<double> values;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const std::vector<std::size_t> index = unflatten(grid, k);
    std::vector<double> x;
    for (std::size_t d = 0; d < grid.rank(); ++d) x.push_back(grid.axis(d).breakpoints[index[d]]);
    values.push_back(f(x));
  }
  return GriddedTable(name, "1", "test table", std::move(axes), std::move(values));
}

double lookup(const GriddedTable& table, const std::vector<double>& x) {
  return table(std::span<const double>(x));
}

const std::vector<std::vector<std::size_t>> kShapes = {
    {7}, {5, 4}, {4, 3, 5}, {3, 4, 2, 3}, {2, 3, 2, 2, 3, 2}};

}  // namespace

TEST_CASE("gridded_table: every grid value is reproduced bit for bit", "[gridded_table]") {
  // At a breakpoint t is exactly 0 or 1, so (1-t)a + tb is exactly a or b (b, a finite),
  // for double and Jet queries alike.
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> value(0.5, 2.0);
  for (const auto& shape : kShapes) {
    const TableGrid grid(random_axes(rng, shape));
    std::vector<double> values(grid.size());
    for (double& v : values) v = value(rng) * (rng() % 2 ? 1e-300 : -1e300);
    const GriddedTable table("T", "1", "", grid.axes(), values);
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const std::vector<std::size_t> index = unflatten(grid, k);
      std::vector<double> x;
      for (std::size_t d = 0; d < grid.rank(); ++d) x.push_back(grid.axis(d).breakpoints[index[d]]);
      CHECK(std::bit_cast<std::uint64_t>(lookup(table, x)) ==
            std::bit_cast<std::uint64_t>(values[k]));
      std::vector<ceres::Jet<double, 6>> xj;
      for (std::size_t d = 0; d < x.size(); ++d) xj.emplace_back(x[d], static_cast<int>(d));
      CHECK(std::bit_cast<std::uint64_t>(table(std::span<const ceres::Jet<double, 6>>(xj)).a) ==
            std::bit_cast<std::uint64_t>(values[k]));
    }
  }
}

TEST_CASE("gridded_table: multilinear functions are reproduced on non-uniform grids",
          "[gridded_table]") {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> coefficient(-2.0, 2.0);
  for (const auto& shape : kShapes) {
    const std::size_t n = shape.size();
    Multilinear f{std::vector<double>(std::size_t{1} << n)};
    for (double& c : f.c) c = coefficient(rng);
    const GriddedTable table = tabulate("f", random_axes(rng, shape, OutOfRange::extrapolate), f);
    std::vector<double> radius;
    for (const Axis& a : table.grid().axes())
      radius.push_back(std::max(std::abs(a.breakpoints.front()), std::abs(a.breakpoints.back())) +
                       0.05);
    // Grid values and the reference f(x) each carry <= (n + 2^n) eps * scale from
    // evaluating f; each of the n blend levels adds <= 5 eps (t, 1-t, two products, a sum).
    // Queries reach 0.05 beyond the ends, under half the narrowest cell (0.1), so |t| <= 1.5
    // and each level amplifies its inputs' errors by at most |1-t| + |t| <= 2.
    const double pow2n = static_cast<double>(std::size_t{1} << n);
    const double tol = pow2n * 8.0 * (static_cast<double>(n) + pow2n) * kEps * f.scale(radius);
    for (int trial = 0; trial < 200; ++trial) {
      std::vector<double> x;
      for (const Axis& a : table.grid().axes()) {
        // Slightly outside each end too: extrapolation continues the same f.
        std::uniform_real_distribution<double> u(a.breakpoints.front() - 0.05,
                                                 a.breakpoints.back() + 0.05);
        x.push_back(u(rng));
      }
      CHECK(std::abs(lookup(table, x) - f(x)) <= tol);
    }
  }
}

namespace {
// The cell locate() must return, by a linear scan: the largest i <= n-2 with b_i <= x, or 0.
std::size_t scanned_cell(const std::vector<double>& b, double x) {
  std::size_t cell = 0;
  for (std::size_t i = 0; i + 2 < b.size(); ++i)
    if (b[i + 1] <= x) cell = i + 1;
  return cell;
}
}  // namespace

TEST_CASE("gridded_table: locate agrees with a linear scan", "[gridded_table]") {
  std::mt19937_64 rng(3);
  const TableGrid grid(random_axes(rng, {41}));
  const std::vector<double>& b = grid.axis(0).breakpoints;
  std::vector<double> queries = b;
  queries.push_back(b.front() - 1.0);
  queries.push_back(b.back() + 1.0);
  std::uniform_real_distribution<double> u(b.front() - 0.5, b.back() + 0.5);
  for (int i = 0; i < 500; ++i) queries.push_back(u(rng));
  for (const double x : queries) {
    CHECK(grid.locate(0, x) == scanned_cell(b, x));
  }
}

TEST_CASE("gridded_table: locate's buckets agree with a linear scan on any spacing",
          "[gridded_table]") {
  // The bucket guess must end on the scan's cell for every query, including breakpoints
  // and their neighbouring doubles: on even axes (some even only to rounding), on uneven
  // ones like the tail's refined alpha axis, and on axes whose narrowest cell is far below
  // the bucket cap (crowded buckets, searched within).
  std::vector<std::vector<double>> axes;
  std::vector<double> time, degrees, nearly, two_points{0.0, 1.0}, three{-1.0, 0.5, 2.0};
  for (int i = 0; i <= 1000; ++i) time.push_back(0.02 * i);  // 0.02 is not a binary fraction
  for (int i = -30; i <= 30; ++i) degrees.push_back(0.0523 + i * 0.017453292519943295);
  for (int i = 0; i < 50; ++i) nearly.push_back(i + 1e-7 * std::sin(i));
  std::vector<double> refined;  // 1 deg steps with extra points near stall, in radians
  for (int i = -24; i <= 12; ++i) refined.push_back(i * 0.017453292519943295);
  for (const double d : {-21.35, -20.54, -18.6, -16.66, -14.72, -13.44})
    refined.push_back(d * 0.017453292519943295);
  std::sort(refined.begin(), refined.end());
  std::vector<double> crowded;  // 100 points within 1e-7, then one far away
  for (int i = 0; i < 100; ++i) crowded.push_back(1e-9 * i);
  crowded.push_back(1000.0);
  std::vector<double> geometric;  // six decades
  for (int i = 0; i <= 60; ++i) geometric.push_back(std::pow(10.0, 0.1 * i - 3.0));
  axes = {time, degrees, nearly, two_points, three, refined, crowded, geometric};
  std::mt19937_64 rng(5);
  for (const std::vector<double>& b : axes) {
    const TableGrid grid({Axis{"x", "1", b, OutOfRange::extrapolate}});
    std::vector<double> queries{b.front() - 7.0, b.back() + 7.0, -INFINITY, INFINITY, NAN};
    for (const double x : b) {
      queries.push_back(x);
      queries.push_back(std::nextafter(x, -INFINITY));
      queries.push_back(std::nextafter(x, INFINITY));
    }
    std::uniform_real_distribution<double> u(b.front() - 1.0, b.back() + 1.0);
    for (int i = 0; i < 2000; ++i) queries.push_back(u(rng));
    std::uniform_real_distribution<double> first_cells(b.front(),
                                                       b[std::min<std::size_t>(b.size() - 1, 10)]);
    for (int i = 0; i < 500; ++i) queries.push_back(first_cells(rng));
    for (const double x : queries) {
      CHECK(grid.locate(0, x) == scanned_cell(b, x));
    }
  }
}

TEST_CASE("gridded_table: Jet derivative w.r.t. the query matches finite differences",
          "[gridded_table]") {
  using J = ceres::Jet<double, 4>;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> value(-1.0, 1.0), fraction(0.1, 0.9);
  for (const auto& shape :
       std::vector<std::vector<std::size_t>>{{6}, {5, 4}, {4, 3, 5}, {3, 4, 2, 3}}) {
    const TableGrid grid(random_axes(rng, shape));
    std::vector<double> values(grid.size());
    for (double& v : values) v = value(rng);
    const GriddedTable table("T", "1", "", grid.axes(), values);
    for (int trial = 0; trial < 50; ++trial) {
      // A point well inside a random cell, with h = 1e-5 of the cell width so x +- h stays
      // in the cell, where the table is linear along each axis: central differences have
      // no truncation error, only the rounding of the two lookups, each <= 4 eps per
      // level (n levels) times max|value| = 1, so |error| <= 2 * 4n eps / (2h).
      std::vector<double> x;
      std::vector<double> h;
      for (const Axis& a : grid.axes()) {
        const std::size_t i = rng() % (a.breakpoints.size() - 1);
        const double width = a.breakpoints[i + 1] - a.breakpoints[i];
        x.push_back(a.breakpoints[i] + fraction(rng) * width);
        h.push_back(1e-5 * width);
      }
      std::vector<J> xj;
      for (std::size_t d = 0; d < x.size(); ++d) xj.emplace_back(x[d], static_cast<int>(d));
      const J result = table(std::span<const J>(xj));
      CHECK(result.a == lookup(table, x));
      for (std::size_t d = 0; d < x.size(); ++d) {
        std::vector<double> up = x, down = x;
        up[d] += h[d];
        down[d] -= h[d];
        const double fd = (lookup(table, up) - lookup(table, down)) / (2.0 * h[d]);
        CHECK(std::abs(result.v[static_cast<int>(d)] - fd) <=
              4.0 * static_cast<double>(x.size()) * kEps / h[d]);
      }
    }
  }
}

TEST_CASE("gridded_table: derivative of a multilinear table equals the closed form",
          "[gridded_table]") {
  using J = ceres::Jet<double, 3>;
  // f = 1 + 2x - y + 0.5z + 3xy - xz + 0.25yz + 0.75xyz (bit mask order: 1, x, y, xy, ...)
  const Multilinear f{{1.0, 2.0, -1.0, 3.0, 0.5, -1.0, 0.25, 0.75}};
  std::vector<Axis> axes{{"x", "1", {-1.0, -0.2, 0.9, 2.0}, OutOfRange::error},
                         {"y", "1", {-1.5, -0.1, 1.7}, OutOfRange::error},
                         {"z", "1", {-2.0, 0.0, 0.5, 1.5, 3.0}, OutOfRange::error}};
  const GriddedTable table = tabulate("f", axes, f);
  const double x = 0.3, y = -0.7, z = 1.1;
  const J result = table(J(x, 0), J(y, 1), J(z, 2));
  // The derivative is a blend of value differences over cell widths (>= 0.5 here): each
  // carries <= 8 eps * scale of rounding per level over 3 levels, divided by the width.
  const double tol = 3.0 * 8.0 * kEps * f.scale({2.0, 1.7, 3.0}) / 0.5;
  CHECK(std::abs(result.v[0] - (2.0 + 3.0 * y - z + 0.75 * y * z)) <= tol);
  CHECK(std::abs(result.v[1] - (-1.0 + 3.0 * x + 0.25 * z + 0.75 * x * z)) <= tol);
  CHECK(std::abs(result.v[2] - (0.5 - x + 0.25 * y + 0.75 * x * y)) <= tol);
}

TEST_CASE("gridded_table: Jet derivative w.r.t. the table values matches finite differences",
          "[gridded_table]") {
  // 4 x 3 table: each of the 12 values is one Jet slot, the query is a plain double.
  using J = ceres::Jet<double, 12>;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  const TableGrid grid(random_axes(rng, {4, 3}, OutOfRange::extrapolate));
  std::vector<double> values(grid.size());
  for (double& v : values) v = value(rng);
  std::vector<J> jets;
  for (std::size_t k = 0; k < values.size(); ++k) jets.emplace_back(values[k], static_cast<int>(k));
  const auto& b0 = grid.axis(0).breakpoints;
  const auto& b1 = grid.axis(1).breakpoints;
  for (const std::vector<double>& x : std::vector<std::vector<double>>{
           {0.4 * b0[1] + 0.6 * b0[2], 0.3 * b1[0] + 0.7 * b1[1]},  // inside
           {b0.back() + 0.5, b1.front() - 0.25}}) {                 // extrapolated
    const J result =
        tailsim::interpolate(grid, std::span<const J>(jets), std::span<const double>(x));
    CHECK(result.a ==
          tailsim::interpolate(grid, std::span<const double>(values), std::span<const double>(x)));
    // The result is linear in the values, so central differences carry only rounding:
    // each lookup rounds by <= 8 eps * S, S = sum of |corner weights| (max|value| = 1;
    // S > 1 when extrapolating), so |error| <= 2 * 8 eps S / (2h) with h = 1e-3.
    const double h = 1e-3;
    double weights = 0.0;
    for (int k = 0; k < 12; ++k) weights += std::abs(result.v[k]);
    double sum = 0.0;
    for (std::size_t k = 0; k < values.size(); ++k) {
      std::vector<double> up = values, down = values;
      up[k] += h;
      down[k] -= h;
      const double fd =
          (tailsim::interpolate(grid, std::span<const double>(up), std::span<const double>(x)) -
           tailsim::interpolate(grid, std::span<const double>(down), std::span<const double>(x))) /
          (2.0 * h);
      CHECK(std::abs(result.v[static_cast<int>(k)] - fd) <= 8.0 * kEps * weights / h);
      sum += result.v[static_cast<int>(k)];
    }
    // The corner weights sum to one (a constant table stays constant), also outside;
    // 12 additions and the weights' own rounding stay within 16 eps * S.
    CHECK(std::abs(sum - 1.0) <= 16.0 * kEps * weights);
  }
}

TEST_CASE("gridded_table: Jets in both values and query", "[gridded_table]") {
  // Slots 0..2: the three values, slot 3: the query. Table: (0, 1), (1, 3), (3, -1).
  using J = ceres::Jet<double, 4>;
  const TableGrid grid({{"x", "m", {0.0, 1.0, 3.0}, OutOfRange::error}});
  const std::vector<J> values{J(1.0, 0), J(3.0, 1), J(-1.0, 2)};
  const std::vector<J> query{J(2.0, 3)};  // halfway along [1, 3]
  const J r = tailsim::interpolate(grid, std::span<const J>(values), std::span<const J>(query));
  // By hand: (3 + -1)/2 = 1; d/dv = (0, 0.5, 0.5); d/dx = (-1 - 3)/2 = -2. All exact in
  // binary (t = 0.5), so equality is required.
  CHECK(r.a == 1.0);
  CHECK(r.v[0] == 0.0);
  CHECK(r.v[1] == 0.5);
  CHECK(r.v[2] == 0.5);
  CHECK(r.v[3] == -2.0);
}

TEST_CASE("gridded_table: out-of-range policies on each side", "[gridded_table]") {
  using J = ceres::Jet<double, 1>;
  // Values 1, 3, -1 at 0, 1, 3: end slopes are +2 (left) and -2 (right). All numbers
  // below are exact in binary, so results must be equal, not close.
  const auto table = [](OutOfRange p) {
    return GriddedTable("CL", "1", "", {{"alpha", "rad", {0.0, 1.0, 3.0}, p}}, {1.0, 3.0, -1.0});
  };
  SECTION("clamp holds the end values with zero slope") {
    const GriddedTable t = table(OutOfRange::clamp);
    const J below = t(J(-2.0, 0)), above = t(J(5.0, 0));
    CHECK(below.a == 1.0);
    CHECK(below.v[0] == 0.0);
    CHECK(above.a == -1.0);
    CHECK(above.v[0] == 0.0);
  }
  SECTION("extrapolate continues the end cells") {
    const GriddedTable t = table(OutOfRange::extrapolate);
    const J below = t(J(-2.0, 0)), above = t(J(5.0, 0));
    CHECK(below.a == -3.0);  // 1 + 2 * (-2)
    CHECK(below.v[0] == 2.0);
    CHECK(above.a == -5.0);  // -1 - 2 * 2
    CHECK(above.v[0] == -2.0);
  }
  SECTION("error refuses both sides and names table, axis, value and range") {
    const GriddedTable t = table(OutOfRange::error);
    CHECK(t(0.0) == 1.0);  // the ends are inside
    CHECK(t(3.0) == -1.0);
    CHECK_THROWS_WITH(
        t(-0.5), Contains("CL") && Contains("alpha") && Contains("-0.5") && Contains("[0, 3] rad"));
    CHECK_THROWS_WITH(
        t(3.25), Contains("CL") && Contains("alpha") && Contains("3.25") && Contains("[0, 3] rad"));
    CHECK_THROWS_AS(t(J(3.25, 0)), NumericalError);
  }
  SECTION("policies are per axis") {
    const GriddedTable t("Cm", "1", "",
                         {{"a", "rad", {0.0, 1.0}, OutOfRange::clamp},
                          {"b", "rad", {0.0, 1.0}, OutOfRange::extrapolate}},
                         {0.0, 1.0, 2.0, 3.0});  // = 2a + b on the grid
    CHECK(t(2.0, 2.0) == 4.0);                   // a clamped to 1, b extrapolated to 2
    CHECK(t(-1.0, -1.0) == -1.0);                // a clamped to 0, b extrapolated to -1
  }
}

TEST_CASE("gridded_table: an axis of one breakpoint is constant along it", "[gridded_table]") {
  const std::vector<double> values{1.0, 3.0, -1.0};
  for (const OutOfRange p : {OutOfRange::clamp, OutOfRange::extrapolate}) {
    const GriddedTable t("T", "1", "",
                         {{"x", "m", {0.0, 1.0, 3.0}, OutOfRange::error}, {"m", "kg", {2.0}, p}},
                         values);
    CHECK(t(0.5, 2.0) == 2.0);
    CHECK(t(0.5, -7.0) == 2.0);
    CHECK(t(2.0, 1e6) == 1.0);
  }
  const GriddedTable t("T", "1", "", {{"m", "kg", {2.0}, OutOfRange::error}}, {4.0});
  CHECK(t(2.0) == 4.0);
  CHECK_THROWS_WITH(t(2.5), Contains("'m'") && Contains("2.5"));
}

TEST_CASE("gridded_table: non-finite queries are refused under every policy", "[gridded_table]") {
  for (const OutOfRange p : {OutOfRange::clamp, OutOfRange::extrapolate, OutOfRange::error}) {
    const GriddedTable t("T", "1", "", {{"x", "m", {0.0, 1.0}, p}}, {0.0, 1.0});
    CHECK_THROWS_AS(t(std::nan("")), NumericalError);
    CHECK_THROWS_AS(t(std::numeric_limits<double>::infinity()), NumericalError);
    CHECK_THROWS_WITH(t(std::nan("")), Contains("nan"));
  }
}

TEST_CASE("gridded_table: invalid grids and values are refused with a reason", "[gridded_table]") {
  const auto axis = [](std::string name, std::vector<double> b) {
    return Axis{std::move(name), "1", std::move(b), OutOfRange::error};
  };
  CHECK_THROWS_WITH(TableGrid({}), Contains("1 to 6 axes"));
  CHECK_THROWS_WITH(TableGrid(std::vector<Axis>(7, axis("a", {0.0}))), Contains("got 7"));
  CHECK_THROWS_WITH(TableGrid({axis("a", {})}), Contains("no breakpoints"));
  CHECK_THROWS_WITH(TableGrid({axis("", {0.0})}), Contains("no name"));
  CHECK_THROWS_WITH(TableGrid({axis("a", {0.0}), axis("a", {1.0})}), Contains("repeats"));
  CHECK_THROWS_WITH(TableGrid({axis("a", {0.0, 1.0, 1.0})}),
                    Contains("increase strictly") && Contains("breakpoint 2"));
  CHECK_THROWS_WITH(TableGrid({axis("a", {0.0, 2.0, 1.0})}), Contains("increase strictly"));
  CHECK_THROWS_WITH(TableGrid({axis("a", {0.0, std::nan("")})}), Contains("nan"));
  CHECK_THROWS_WITH(GriddedTable("CD", "1", "", {axis("a", {0.0, 1.0})}, {1.0}),
                    Contains("CD") && Contains("2 values but 1"));
  CHECK_THROWS_WITH(GriddedTable("CD", "1", "", {axis("a", {0.0, 1.0})}, {1.0, INFINITY}),
                    Contains("CD") && Contains("value 1"));
  CHECK_THROWS_WITH(GriddedTable("CD", "1", "", {axis("a", {1.0, 0.0})}, {1.0, 2.0}),
                    Contains("CD") && Contains("'a'"));
}

TEST_CASE("gridded_table: policy names round-trip", "[gridded_table]") {
  for (const OutOfRange p : {OutOfRange::clamp, OutOfRange::extrapolate, OutOfRange::error})
    CHECK(tailsim::parse_out_of_range(tailsim::to_string(p)) == p);
  CHECK(tailsim::to_string(OutOfRange::extrapolate) == "extrapolate");
  CHECK_FALSE(tailsim::parse_out_of_range("Clamp").has_value());
}

// GridPoint (core/gridded_table.h): a query located once and blended for every table on
// an equal grid. Reference: the per-table interpolation as it was before GridPoint
// (legacy_interpolate below, copied from core/gridded_table.h at that commit); results
// must be equal bit for bit, values and Jet derivatives, for every policy, inside and
// outside the grids, on axes of one breakpoint too.

#include <ceres/jet.h>
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/gridded_table.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/shared_grid_query.h"

using namespace tailsim;

namespace {

template <class R, class V, class T>
struct LegacyBlend {
  std::span<const V> values;
  const TableGrid& grid;
  const std::array<std::size_t, TableGrid::max_rank>& lower;
  const std::array<T, TableGrid::max_rank>& t;
  template <std::size_t D>
  R level(std::size_t offset) const {
    if constexpr (D == TableGrid::max_rank) {
      return R(values[offset]);
    } else {
      if (D == grid.rank()) return R(values[offset]);
      const std::size_t base = offset + lower[D] * grid.stride(D);
      if (grid.axes()[D].breakpoints.size() == 1) return level<D + 1>(base);
      return (T(1.0) - t[D]) * level<D + 1>(base) + t[D] * level<D + 1>(base + grid.stride(D));
    }
  }
};

template <class T>
T legacy_interpolate(const GriddedTable& table, std::span<const T> query) {
  const TableGrid& grid = table.grid();
  std::array<std::size_t, TableGrid::max_rank> lower{};
  std::array<T, TableGrid::max_rank> t{};
  for (std::size_t d = 0; d < grid.rank(); ++d) {
    const double x = scalar_part(query[d]);
    const Axis& axis = grid.axes()[d];
    const std::vector<double>& b = axis.breakpoints;
    const bool below = x < b.front();
    const bool above = x > b.back();
    if (b.size() == 1) continue;
    lower[d] = grid.locate(d, x);
    if ((below || above) && axis.out_of_range == OutOfRange::clamp) {
      t[d] = T(below ? 0.0 : 1.0);
    } else {
      const double width = b[lower[d] + 1] - b[lower[d]];
      t[d] = (query[d] - b[lower[d]]) / width;
      set_scalar_part(t[d], (x - b[lower[d]]) / width);
    }
  }
  return LegacyBlend<T, double, T>{std::span<const double>(table.values()), grid, lower, t}
      .template level<0>(0);
}

using J = ceres::Jet<double, 3>;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const J& a, const J& b) {
  return same_bits(a.a, b.a) && same_bits(a.v[0], b.v[0]) && same_bits(a.v[1], b.v[1]) &&
         same_bits(a.v[2], b.v[2]);
}

// Random non-uniform axes of the given sizes (1 = a single breakpoint) and policies.
std::vector<Axis> axes_of(std::mt19937_64& rng, const std::vector<std::size_t>& shape,
                          OutOfRange policy) {
  std::uniform_real_distribution<double> start(-2.0, 0.0), step(0.1, 1.5);
  std::vector<Axis> axes;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    std::vector<double> b{start(rng)};
    while (b.size() < shape[d]) b.push_back(b.back() + step(rng));
    std::string name = "x";
    name += std::to_string(d);
    axes.push_back({name, "1", b, policy});
  }
  return axes;
}

GriddedTable random_table(std::mt19937_64& rng, std::vector<Axis> axes, const char* name) {
  std::size_t n = 1;
  for (const Axis& a : axes) n *= a.breakpoints.size();
  std::uniform_real_distribution<double> value(-3.0, 3.0);
  std::vector<double> v(n);
  for (double& x : v) x = value(rng);
  return GriddedTable(name, "1", "test", std::move(axes), std::move(v));
}

}  // namespace

TEST_CASE("grid point: every table on a shared grid equals the legacy lookup bit for bit",
          "[gridded_table]") {
  const std::vector<std::vector<std::size_t>> shapes = {
      {7}, {1}, {5, 4}, {61, 1}, {1, 3}, {4, 1, 5}, {2, 3, 1, 2}, {2, 1, 2, 2, 3, 2}};
  std::mt19937_64 rng(2024);
  for (const OutOfRange policy : {OutOfRange::clamp, OutOfRange::extrapolate}) {
    for (const auto& shape : shapes) {
      const std::vector<Axis> axes = axes_of(rng, shape, policy);
      const GriddedTable a = random_table(rng, axes, "a"), b = random_table(rng, axes, "b");
      for (int i = 0; i < 300; ++i) {
        std::vector<double> x(shape.size());
        std::vector<J> xj(shape.size());
        for (std::size_t d = 0; d < shape.size(); ++d) {
          const std::vector<double>& bp = axes[d].breakpoints;
          // Mostly inside, some beyond either end, some exactly on breakpoints.
          std::uniform_real_distribution<double> u(bp.front() - 0.7, bp.back() + 0.7);
          x[d] = i % 5 == 0 ? bp[static_cast<std::size_t>(i) % bp.size()] : u(rng);
          xj[d] = J(x[d], static_cast<int>(d % 3));
          if (i % 7 == 0 && axes[d].breakpoints.size() == 1 && policy == OutOfRange::clamp)
            x[d] = bp.front() + 1.0;  // a single-breakpoint axis is constant along it
        }
        const GridPoint<double> p = a.locate(std::span<const double>(x));
        const GridPoint<J> pj = a.locate(std::span<const J>(xj));
        for (const GriddedTable* t : {&a, &b}) {
          INFO("policy " << to_string(policy) << " rank " << shape.size() << " query " << i);
          const double ref = legacy_interpolate(*t, std::span<const double>(x));
          REQUIRE(same_bits(t->at(p), ref));
          REQUIRE(same_bits((*t)(std::span<const double>(x)), ref));
          const J refj = legacy_interpolate(*t, std::span<const J>(xj));
          REQUIRE(same_bits(t->at(pj), refj));
          REQUIRE(same_bits((*t)(std::span<const J>(xj)), refj));
        }
      }
    }
  }
}

TEST_CASE("grid point: grid equality and misuse", "[gridded_table]") {
  std::mt19937_64 rng(5);
  const std::vector<Axis> axes = axes_of(rng, {4, 3}, OutOfRange::extrapolate);
  const GriddedTable a = random_table(rng, axes, "a"), b = random_table(rng, axes, "b");
  CHECK(a.grid() == b.grid());
  std::vector<Axis> moved = axes;
  moved[1].breakpoints[1] += 1e-12;
  CHECK_FALSE(a.grid() == TableGrid(moved));
  std::vector<Axis> policy = axes;
  policy[0].out_of_range = OutOfRange::clamp;
  CHECK_FALSE(a.grid() == TableGrid(policy));
  std::vector<Axis> renamed = axes;
  renamed[0].name.back() = 'y';  // not = "y": g++ 12 -O3 false -Wrestrict (PR105329)
  CHECK_FALSE(a.grid() == TableGrid(renamed));

  // A point from a grid of another size is refused (a caller bug, not bad input).
  const GriddedTable other = random_table(rng, axes_of(rng, {5, 3}, OutOfRange::clamp), "c");
  const std::array<double, 2> q{0.1, 0.2};
  CHECK_THROWS_AS(other.at(a.locate(std::span<const double>(q))), std::invalid_argument);
  const std::array<double, 1> short_query{0.1};
  CHECK_THROWS_AS(a.locate(std::span<const double>(short_query)), std::invalid_argument);
}

TEST_CASE("shared grid query: errors name the first table, fallback looks up each",
          "[gridded_table]") {
  std::mt19937_64 rng(9);
  const std::vector<Axis> axes = axes_of(rng, {4, 3}, OutOfRange::error);
  const GriddedTable a = random_table(rng, axes, "first"), b = random_table(rng, axes, "second");
  const std::array<double, 2> outside{axes[0].breakpoints.back() + 1.0, axes[1].breakpoints[0]};
  try {
    const SharedGridQuery<double, 2> query(a, outside, true);
    FAIL("an out-of-range query was accepted");
  } catch (const NumericalError& e) {
    CHECK(e.subject() == "table 'first'");
    CHECK(e.failure() == NumericalFailure::left_table_range);
  }
  // Not shared: nothing is located up front, and each table reports itself.
  const SharedGridQuery<double, 2> per_table(a, outside, false);
  try {
    (void)per_table(b);
    FAIL("an out-of-range query was accepted");
  } catch (const NumericalError& e) {
    CHECK(e.subject() == "table 'second'");
  }
  const std::array<double, 2> inside{axes[0].breakpoints[1] + 0.01, axes[1].breakpoints[1]};
  const SharedGridQuery<double, 2> shared(a, inside, true), single(a, inside, false);
  CHECK(same_bits(shared(b), b(inside[0], inside[1])));
  CHECK(same_bits(single(b), b(inside[0], inside[1])));
}

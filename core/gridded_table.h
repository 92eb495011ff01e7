#pragma once
/// Gridded tables: values on an N-D (1..6) rectilinear grid of strictly increasing
/// breakpoints, looked up by multilinear interpolation (the usual form of aerodynamic
/// databases, e.g. the Twin Otter coefficient tables after Hiltner 1998).
///
/// Interpolation: along each axis the query x falls in cell [x_i, x_i+1] (TableGrid::locate),
/// t = (x - x_i) / (x_i+1 - x_i), and the 2^N corner values are blended axis by axis as
/// (1 - t) a + t b. At a breakpoint t is exactly 0 (or 1 at the last one), so every grid
/// value is reproduced exactly. On a breakpoint the derivative w.r.t. x is that of the
/// cell above it (below it at the last breakpoint).
///
/// Scalar types: interpolate() is templated on both the table values (V) and the query
/// (T), so ceres::Jet flows through either (derivatives w.r.t. the query or w.r.t. the
/// tuned table entries); the result type is that of V * T. Core headers never include
/// Ceres: branching uses scalar_part(), which reads `.a` of non-arithmetic types.
/// A lookup does no heap allocation.
///
/// Out of range, per axis (Axis::out_of_range):
///   clamp       - the end value is held; derivative w.r.t. x is zero outside.
///   extrapolate - the end cell's line is continued.
///   error       - NumericalError naming table, axis, value and range (ends are inside).
/// An axis of one breakpoint makes the table constant along it (error still refuses a
/// query that differs from the breakpoint). A non-finite query is always a NumericalError
/// (core/numerical_error.h: a computation left the table, not bad input).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ranges>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace tailsim {

enum class OutOfRange { clamp, extrapolate, error };

/// "clamp", "extrapolate", "error": the spelling used in files.
std::string_view to_string(OutOfRange policy);
std::optional<OutOfRange> parse_out_of_range(std::string_view text);

struct Axis {
  std::string name;                 ///< e.g. "alpha"; unique within a table
  std::string unit;                 ///< unit of the breakpoints, SI ("rad", "m/s", "1")
  std::vector<double> breakpoints;  ///< finite, strictly increasing, at least one
  OutOfRange out_of_range = OutOfRange::error;

  bool operator==(const Axis&) const = default;
};

/// The value of the real part of a number: x itself for arithmetic types, x.a (recursively)
/// for automatic-differentiation types such as ceres::Jet.
template <class T>
double scalar_part(const T& x) {
  if constexpr (std::is_arithmetic_v<T>)
    return static_cast<double>(x);
  else
    return scalar_part(x.a);
}

/// Sets the real part of x (x itself, or x.a recursively), leaving derivatives alone.
template <class T>
void set_scalar_part(T& x, double value) {
  if constexpr (std::is_arithmetic_v<T>)
    x = static_cast<T>(value);
  else
    set_scalar_part(x.a, value);
}

/// Validated axes of a grid and the row-major strides of its values (last axis fastest).
class TableGrid {
 public:
  static constexpr std::size_t max_rank = 6;

  /// Throws InputError for: no axes or more than max_rank, an empty, duplicate or unnamed
  /// axis, a non-finite or non-increasing breakpoint.
  explicit TableGrid(std::vector<Axis> axes);

  std::size_t rank() const noexcept { return axes_.size(); }
  const std::vector<Axis>& axes() const noexcept { return axes_; }
  const Axis& axis(std::size_t i) const { return axes_.at(i); }
  std::vector<std::size_t> shape() const;              ///< breakpoints per axis
  std::size_t size() const noexcept { return size_; }  ///< number of grid values
  std::size_t stride(std::size_t i) const noexcept { return strides_[i]; }

  /// Lower index i of the cell for x: the largest i <= n-2 with x_i <= x, or 0 below the
  /// first breakpoint (0 for an axis of one or two breakpoints). The axis's range is cut
  /// into equal buckets, about as narrow as its narrowest cell (at most 4 per cell), each
  /// knowing the cells at its edges: the bucket of x leaves a cell or two to choose from
  /// (O(1); a branch-free binary search where breakpoints crowd into one bucket), and
  /// comparisons with the breakpoints then step to the right cell, so the index is the
  /// binary search's whatever the bucket's rounding.
  std::size_t locate(std::size_t axis, double x) const {
    const std::vector<double>& b = axes_[axis].breakpoints;
    const CellGuide& g = guides_[axis];
    if (g.buckets == 0) return 0;
    const std::size_t last = b.size() - 2;
    const double bucket = (x - b.front()) * g.per_bucket;  // NaN and below: bucket 0
    const std::size_t k = !(bucket > 0.0) ? 0
                          : bucket >= static_cast<double>(g.buckets - 1)
                              ? g.buckets - 1
                              : static_cast<std::size_t>(bucket);
    const std::size_t lo = guide_cells_[g.first + k];
    const std::size_t hi = guide_cells_[g.first + k + 1];
    // The comparison becomes a conditional move: no branch mispredictions.
    const double* cell = b.data() + lo;
    for (std::size_t len = hi - lo + 1; len > 1;) {
      const std::size_t half = len / 2;
      cell = cell[half] <= x ? cell + half : cell;
      len -= half;
    }
    std::size_t i = static_cast<std::size_t>(cell - b.data());
    while (i > 0 && b[i] > x) --i;
    while (i < last && b[i + 1] <= x) ++i;
    return i;
  }

  /// Equal axes (names, units, breakpoints, policies): a GridPoint serves both.
  friend bool operator==(const TableGrid& a, const TableGrid& b) { return a.axes_ == b.axes_; }

 private:
  /// The buckets of one axis (see locate()): none for fewer than 3 breakpoints.
  struct CellGuide {
    double per_bucket = 0.0;  ///< buckets per unit of the axis
    std::size_t first = 0;    ///< the axis's first entry in guide_cells_ (buckets + 1 of them)
    std::size_t buckets = 0;
  };
  std::vector<Axis> axes_;
  std::array<std::size_t, max_rank> strides_{};
  std::array<CellGuide, max_rank> guides_{};
  /// Per axis, the cell of each bucket's lower edge, then n-2 for the upper end.
  std::vector<std::uint32_t> guide_cells_;
  std::size_t size_ = 0;
};

namespace detail {
/// Throws the NumericalError for a query outside an axis with the error policy or non-finite.
[[noreturn]] void throw_bad_query(const TableGrid& grid, std::size_t axis, double x,
                                  std::string_view table);
}  // namespace detail

/// Where a query falls on a grid, ready to blend any table on that grid: the row-major
/// offset of the cell's lower corner and, for each axis of more than one breakpoint (in
/// axis order), its stride, the weight t of the upper corner and 1 - t. locate_point()
/// makes one and interpolate(grid, values, point) blends with it, so tables on equal grids
/// (TableGrid ==) locate a query once for all. The blend is the per-table lookup's
/// arithmetic in the same order, so results are the same bit for bit. N bounds the rank
/// (the query length when known at compile time: a small point is cheap to make).
template <class T, std::size_t N = TableGrid::max_rank>
struct GridPoint {
  static_assert(N >= 1 && N <= TableGrid::max_rank);
  std::size_t grid_size = 0;  ///< values on the grid it was located on (a misuse check)
  std::size_t offset = 0;
  std::size_t active = 0;  ///< axes with more than one breakpoint
  // Not value-initialised here: locate_point() writes every entry (zeros past `active`)
  // with plain stores; zeroing them first compiled to a `rep stos` costing more than the
  // location itself.
  std::array<std::size_t, N> stride;
  std::array<T, N> t;
  std::array<T, N> one_minus_t;
};

/// Locates `query` (one coordinate per axis) on `grid`. `table` names the table in error
/// messages. std::invalid_argument if the query does not match the grid's rank;
/// NumericalError for a query outside the grid (see the top of this file).
template <std::size_t N = TableGrid::max_rank, class T>
GridPoint<T, N> locate_point(const TableGrid& grid, std::span<const T> query,
                             std::string_view table = {}) {
  if (query.size() != grid.rank() || query.size() > N)
    throw std::invalid_argument("locate_point: the query does not match the table grid");
  GridPoint<T, N> p;
  p.grid_size = grid.size();
  for (std::size_t d = 0; d < grid.rank(); ++d) {
    const double x = scalar_part(query[d]);
    const Axis& axis = grid.axes()[d];
    const std::vector<double>& b = axis.breakpoints;
    if (!std::isfinite(x)) detail::throw_bad_query(grid, d, x, table);
    const bool below = x < b.front();
    const bool above = x > b.back();
    if ((below || above) && axis.out_of_range == OutOfRange::error)
      detail::throw_bad_query(grid, d, x, table);
    if (b.size() == 1) continue;
    const std::size_t lower = grid.locate(d, x);
    T t;
    if ((below || above) && axis.out_of_range == OutOfRange::clamp) {
      t = T(below ? 0.0 : 1.0);  // a constant: zero derivative outside
    } else {
      const double width = b[lower + 1] - b[lower];
      t = (query[d] - b[lower]) / width;
      // Jet division multiplies by 1/width; the value part is redone as a true division so
      // a Jet lookup's value equals the double lookup bit for bit (and is exact at the
      // last breakpoint, where t must be exactly 1).
      set_scalar_part(t, (x - b[lower]) / width);
    }
    p.offset += lower * grid.stride(d);
    p.stride[p.active] = grid.stride(d);
    p.one_minus_t[p.active] = T(1.0) - t;
    p.t[p.active] = t;
    ++p.active;
  }
  for (std::size_t d = p.active; d < N; ++d) {
    p.stride[d] = 0;
    p.one_minus_t[d] = T(0.0);
    p.t[d] = T(0.0);
  }
  return p;
}

namespace detail {
// Active axis by axis: (1 - t) a + t b, depth a template parameter so the levels unroll.
template <class R, std::size_t D, class V, class T, std::size_t N>
R blend(const V* values, const GridPoint<T, N>& p, std::size_t offset) {
  if constexpr (D == N) {
    return R(values[offset]);
  } else {
    if (D == p.active) return R(values[offset]);
    return p.one_minus_t[D] * blend<R, D + 1>(values, p, offset) +
           p.t[D] * blend<R, D + 1>(values, p, offset + p.stride[D]);
  }
}
}  // namespace detail

/// Multilinear interpolation of `values` (row-major on `grid`) at a point located on
/// `grid` or on a grid equal to it (precondition). std::invalid_argument if the values do
/// not match the grid or the point was located on a grid of another size (a caller bug).
template <class V, class T, std::size_t N>
auto interpolate(const TableGrid& grid, std::span<const V> values, const GridPoint<T, N>& point) {
  using R = decltype(std::declval<const V&>() * std::declval<const T&>());
  if (values.size() != grid.size() || point.grid_size != grid.size())
    throw std::invalid_argument("interpolate: values or point do not match the table grid");
  return detail::blend<R, 0>(values.data(), point, point.offset);
}

/// Multilinear interpolation of `values` (row-major on `grid`) at `query` (one coordinate
/// per axis). `table` names the table in error messages. std::invalid_argument if the
/// spans do not match the grid (a caller bug); NumericalError for a query outside (above).
template <class V, class T>
auto interpolate(const TableGrid& grid, std::span<const V> values, std::span<const T> query,
                 std::string_view table = {}) {
  if (values.size() != grid.size() || query.size() != grid.rank())
    throw std::invalid_argument("interpolate: values or query do not match the table grid");
  // A point sized for the rank: clearing one for max_rank axes costs as much as a blend.
  const auto at = [&]<std::size_t N>(std::integral_constant<std::size_t, N>) {
    return interpolate(grid, values, locate_point<N>(grid, query, table));
  };
  switch (grid.rank()) {
    case 1: return at(std::integral_constant<std::size_t, 1>{});
    case 2: return at(std::integral_constant<std::size_t, 2>{});
    case 3: return at(std::integral_constant<std::size_t, 3>{});
    case 4: return at(std::integral_constant<std::size_t, 4>{});
    case 5: return at(std::integral_constant<std::size_t, 5>{});
    default: return at(std::integral_constant<std::size_t, TableGrid::max_rank>{});
  }
}

/// A named table of double values in SI units on a TableGrid.
class GriddedTable {
 public:
  /// Throws InputError (channel = table name) for an invalid grid, a value count that
  /// differs from the grid size, or a non-finite value.
  GriddedTable(std::string name, std::string unit, std::string description, std::vector<Axis> axes,
               std::vector<double> values);

  const std::string& name() const noexcept { return name_; }
  const std::string& unit() const noexcept { return unit_; }  ///< unit of the values
  const std::string& description() const noexcept { return description_; }
  const TableGrid& grid() const noexcept { return grid_; }
  const std::vector<double>& values() const noexcept { return values_; }

  template <class T>
  T operator()(std::span<const T> query) const {
    return interpolate(grid_, std::span<const double>(values_), query, name_);
  }

  /// Where `query` falls on this table's grid (errors name this table).
  template <std::size_t N = TableGrid::max_rank, class T>
  GridPoint<T, N> locate(std::span<const T> query) const {
    return locate_point<N>(grid_, query, name_);
  }

  /// The value at a point located on this table's grid or an equal one (precondition),
  /// bit for bit the value of (*this)(query).
  template <class T, std::size_t N>
  T at(const GridPoint<T, N>& point) const {
    return interpolate(grid_, std::span<const double>(values_), point);
  }

  /// table(alpha), table(alpha, beta), ...: one coordinate per axis, all of one type.
  template <class T, class... Rest>
  requires(!std::ranges::range<T> && sizeof...(Rest) < TableGrid::max_rank &&
           (std::is_same_v<T, Rest> && ...)) T
  operator()(const T& x, const Rest&... rest) const {
    constexpr std::size_t n = 1 + sizeof...(Rest);
    const std::array<T, n> query{x, rest...};
    return at(locate<n>(std::span<const T>(query)));
  }

 private:
  std::string name_;
  std::string unit_;
  std::string description_;
  TableGrid grid_;
  std::vector<double> values_;
};

}  // namespace tailsim

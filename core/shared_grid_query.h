#pragma once
/// One query for several tables that may share a grid: when `shared` (the tables' grids
/// are all equal to the first's, e.g. AeroDatabase::shared_grids()) the query is located
/// once, at construction, and every table is blended at that GridPoint; otherwise each
/// table is looked up on its own. Either way a table's value is bit for bit that of
/// table(query) (core/gridded_table.h); the shared form skips the repeated cell search
/// and weights, most of the cost of a lookup. Errors of a shared query name `first`.

#include <array>
#include <cstddef>
#include <span>

#include "core/gridded_table.h"

namespace tailsim {

template <class T, std::size_t N>
class SharedGridQuery {
 public:
  // The point is made in place: assigning a returned one copies it with wide loads of
  // values just stored narrow, a store-forwarding stall per query.
  SharedGridQuery(const GriddedTable& first, const std::array<T, N>& query, bool shared)
      : query_(query),
        shared_(shared),
        point_(shared ? first.template locate<N>(std::span<const T>(query_)) : GridPoint<T, N>{}) {}

  /// Precondition when shared: table's grid equals first's.
  T operator()(const GriddedTable& table) const {
    return shared_ ? table.at(point_) : table(std::span<const T>(query_));
  }

 private:
  std::array<T, N> query_;
  bool shared_;
  GridPoint<T, N> point_;
};

}  // namespace tailsim

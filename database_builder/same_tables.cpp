#include "database_builder/same_tables.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace tailsim::database_builder {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_table(const GriddedTable& a, const GriddedTable& b) {
  if (a.unit() != b.unit() || a.grid().rank() != b.grid().rank()) return false;
  for (std::size_t i = 0; i < a.grid().rank(); ++i) {
    const Axis &x = a.grid().axis(i), &y = b.grid().axis(i);
    if (x.name != y.name || x.unit != y.unit || x.out_of_range != y.out_of_range ||
        !same_bits(x.breakpoints, y.breakpoints))
      return false;
  }
  return same_bits(a.values(), b.values());
}

}  // namespace

bool same_tables(std::span<const StoredTable> a, std::span<const StoredTable> b) {
  // read_stored_tables sorts by path, so equal sets of paths line up.
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](const StoredTable& x, const StoredTable& y) {
           return x.path == y.path && same_table(x.table, y.table);
         });
}

bool same_tables(const std::filesystem::path& a, const std::filesystem::path& b) {
  return same_tables(read_stored_tables(a), read_stored_tables(b));
}

}  // namespace tailsim::database_builder

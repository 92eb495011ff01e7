#include "database_builder/table_digest.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "core/gridded_table.h"
#include "core/hdf5_file.h"
#include "core/table_hdf5.h"
#include "database_builder/sha256.h"

namespace tailsim::database_builder {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the digest's byte order is little-endian");

void put_count(std::string& out, std::uint64_t n) {
  char bytes[sizeof n];
  std::memcpy(bytes, &n, sizeof n);
  out.append(bytes, sizeof n);
}

void put_text(std::string& out, std::string_view text) {
  put_count(out, text.size());
  out.append(text);
}

void put_numbers(std::string& out, const std::vector<double>& values) {
  put_count(out, values.size());
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
}

void collect(const hdf5::Group& group, std::vector<std::string>& out) {
  for (const std::string& name : group.children()) {
    if (group.is_group(name))
      collect(group.open_group(name), out);
    else if (group.open_dataset(name).has_attribute("tailsim_table_schema"))
      out.push_back(group.path() == "/" ? "/" + name : group.path() + "/" + name);
  }
}

}  // namespace

std::string table_digest(const hdf5::Group& root) {
  std::vector<std::string> paths;
  collect(root, paths);
  std::sort(paths.begin(), paths.end());
  std::string canonical;
  put_text(canonical, "tailsim-table-digest 1");
  for (const std::string& path : paths) {
    const std::size_t slash = path.rfind('/');
    const std::string parent = path.substr(1, slash == 0 ? 0 : slash - 1);
    const std::string name = path.substr(slash + 1);
    const GriddedTable t =
        parent.empty() ? read_table(root, name) : read_table(root.open_group(parent), name);
    put_text(canonical, path);
    put_text(canonical, t.unit());
    put_count(canonical, t.grid().rank());
    for (std::size_t i = 0; i < t.grid().rank(); ++i) {
      const Axis& a = t.grid().axis(i);
      put_text(canonical, a.name);
      put_text(canonical, a.unit);
      put_text(canonical, to_string(a.out_of_range));
      put_numbers(canonical, a.breakpoints);
    }
    put_numbers(canonical, t.values());
  }
  return sha256_hex(canonical);
}

std::string table_digest(const std::filesystem::path& file) {
  return table_digest(hdf5::File::open(file).root());
}

}  // namespace tailsim::database_builder

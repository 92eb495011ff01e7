#include "core/table_hdf5.h"
#include "tests/temp_dir.h"

#include <unistd.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "core/hdf5_file.h"
#include "core/input_error.h"

namespace fs = std::filesystem;
namespace h5 = tailsim::hdf5;
using Catch::Matchers::Contains;
using tailsim::Axis;
using tailsim::GriddedTable;
using tailsim::InputError;
using tailsim::OutOfRange;
using tailsim::Publish;

namespace {

using tailsim::test::TempDir;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Doubles that a text or float32 detour would change: denormals, -0.0, 1/3, extremes.
const std::vector<double> kAwkward{
    5e-324,  -0.0, 1.0 / 3.0,  1.7976931348623157e308, -2.2250738585072014e-308 / 3,
    -1e-300, 0.1,  -7.0 / 3.0, 6.02214076e23,          1.0 - 1e-16};

GriddedTable awkward_table(const std::string& name, const std::vector<std::size_t>& shape) {
  const OutOfRange policies[] = {OutOfRange::clamp, OutOfRange::extrapolate, OutOfRange::error};
  std::vector<Axis> axes;
  std::size_t count = 1;
  for (std::size_t d = 0; d < shape.size(); ++d) {
    // Strictly increasing and awkward: -1e300, -0.0, then thirds, denormal-sized steps.
    std::vector<double> b{-1e300, -0.0};
    while (b.size() < shape[d]) b.push_back(b.back() + (b.size() == 2 ? 5e-324 : 1.0 / 3.0));
    b.resize(shape[d]);
    std::string name = "axis";  // appended, not "axis" + ...: g++ 12 -O2 false -Wrestrict
    name += std::to_string(d);
    axes.push_back({name, d % 2 ? "rad" : "m/s", b, policies[d % 3]});
    count *= shape[d];
  }
  std::vector<double> values(count);
  for (std::size_t k = 0; k < count; ++k)
    values[k] = kAwkward[k % kAwkward.size()] * (k / kAwkward.size() % 2 ? -1.0 : 1.0);
  return GriddedTable(name, "N*m", "pitching moment \xe2\x80\x94 test", std::move(axes), values);
}

void check_same(const GriddedTable& got, const GriddedTable& want) {
  CHECK(got.name() == want.name());
  CHECK(got.unit() == want.unit());
  CHECK(got.description() == want.description());
  REQUIRE(got.grid().rank() == want.grid().rank());
  for (std::size_t d = 0; d < want.grid().rank(); ++d) {
    const Axis& g = got.grid().axis(d);
    const Axis& w = want.grid().axis(d);
    CHECK(g.name == w.name);
    CHECK(g.unit == w.unit);
    CHECK(g.out_of_range == w.out_of_range);
    CHECK(same_bits(g.breakpoints, w.breakpoints));
  }
  CHECK(same_bits(got.values(), want.values()));
}

std::string shell(const std::string& command, bool& ok) {
  std::string out;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  ok = pipe != nullptr;
  if (!ok) return out;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  ok = ::pclose(pipe) == 0;
  return out;
}

// Writes a 2 x 3 table dataset "T" attribute by attribute, then lets `spoil` change it.
template <class Spoil>
fs::path write_spoiled(const fs::path& dir, const std::string& tag, Spoil spoil) {
  const fs::path file = dir / (tag + ".h5");
  h5::write_file(file, Publish::replace, [&](const h5::Group& root) {
    const std::size_t dims[] = {2, 3};
    const h5::Dataset ds = root.write_dataset("T", dims, std::vector<double>{1, 2, 3, 4, 5, 6});
    spoil(ds);
  });
  return file;
}

void full_attributes(const h5::Dataset& ds, bool skip_units = false) {
  ds.write_int_attribute("tailsim_table_schema", 1);
  ds.write_string_attribute("unit", "1");
  ds.write_string_attribute("description", "");
  ds.write_strings_attribute("axis_names", std::vector<std::string>{"a", "b"});
  if (!skip_units) ds.write_strings_attribute("axis_units", std::vector<std::string>{"1", "1"});
  ds.write_doubles_attribute("breakpoints_0", std::vector<double>{0, 1});
  ds.write_doubles_attribute("breakpoints_1", std::vector<double>{0, 1, 2});
}

}  // namespace

TEST_CASE("table_hdf5: 1-D to 4-D tables round-trip bit for bit", "[table_hdf5]") {
  const TempDir dir;
  const fs::path file = dir.path() / "tables.h5";
  const std::vector<GriddedTable> tables{
      awkward_table("Cm_4d", {4, 3, 2, 3}), awkward_table("CL_1d", {5}),
      awkward_table("CD_2d", {4, 3}), awkward_table("Cn_3d", {3, 1, 4})};
  tailsim::write_tables(file, tables, Publish::no_clobber);
  const std::vector<GriddedTable> back = tailsim::read_tables(file);
  // read_tables returns the tables sorted by name.
  REQUIRE(back.size() == 4);
  check_same(back[0], tables[2]);
  check_same(back[1], tables[1]);
  check_same(back[2], tables[0]);
  check_same(back[3], tables[3]);
  check_same(tailsim::read_table(h5::File::open(file).root(), "Cn_3d"), tables[3]);
}

TEST_CASE("table_hdf5: h5dump shows the layout and attributes", "[table_hdf5]") {
  const TempDir dir;
  const fs::path file = dir.path() / "tables.h5";
  const std::vector<GriddedTable> tables{awkward_table("CD", {4, 3})};
  tailsim::write_tables(file, tables, Publish::replace);
  bool ok = false;
  const std::string header = shell("h5dump -H '" + file.string() + "'", ok);
  if (!ok) {
    WARN("h5dump not available, skipping: " << header);
    return;
  }
  CHECK_THAT(
      header,
      Contains("DATASET \"CD\"") && Contains("H5T_IEEE_F64LE") &&
          Contains("SIMPLE { ( 4, 3 ) / ( 4, 3 ) }") &&
          Contains("ATTRIBUTE \"tailsim_table_schema\"") && Contains("ATTRIBUTE \"unit\"") &&
          Contains("ATTRIBUTE \"description\"") && Contains("ATTRIBUTE \"axis_names\"") &&
          Contains("ATTRIBUTE \"axis_units\"") && Contains("ATTRIBUTE \"axis_out_of_range\"") &&
          Contains("ATTRIBUTE \"breakpoints_0\"") && Contains("ATTRIBUTE \"breakpoints_1\""));
  const std::string attributes = shell("h5dump -A '" + file.string() + "'", ok);
  CHECK_THAT(attributes, Contains("\"axis0\", \"axis1\"") && Contains("\"m/s\", \"rad\"") &&
                             Contains("\"clamp\", \"extrapolate\"") && Contains("\"N*m\""));
}

TEST_CASE("table_hdf5: malformed table datasets are InputErrors naming file and dataset",
          "[table_hdf5]") {
  const TempDir dir;
  // The message of the InputError that reading `file` raises.
  const auto error_of = [](const fs::path& file) -> std::string {
    try {
      tailsim::read_tables(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no InputError";
  };

  CHECK_THAT(error_of(write_spoiled(dir.path(), "no_schema", [](const h5::Dataset&) {})),
             Contains("no_schema.h5") && Contains("/T") && Contains("not a tailsim table"));
  CHECK_THAT(error_of(write_spoiled(dir.path(), "no_units",
                                    [](const h5::Dataset& ds) {
                                      full_attributes(ds, true);
                                      ds.write_strings_attribute(
                                          "axis_out_of_range",
                                          std::vector<std::string>{"clamp", "clamp"});
                                    })),
             Contains("no_units.h5") && Contains("/T") && Contains("axis_units"));
  CHECK_THAT(error_of(write_spoiled(dir.path(), "bad_policy",
                                    [](const h5::Dataset& ds) {
                                      full_attributes(ds);
                                      ds.write_strings_attribute(
                                          "axis_out_of_range",
                                          std::vector<std::string>{"clamp", "wrap"});
                                    })),
             Contains("bad_policy.h5") && Contains("/T") && Contains("'wrap'") && Contains("'b'"));
  CHECK_THAT(error_of(write_spoiled(dir.path(), "short_list",
                                    [](const h5::Dataset& ds) {
                                      full_attributes(ds);
                                      ds.write_strings_attribute("axis_out_of_range",
                                                                 std::vector<std::string>{"clamp"});
                                    })),
             Contains("short_list.h5") && Contains("/T") && Contains("1 entries for 2 axes"));
  CHECK_THAT(error_of(write_spoiled(
                 dir.path(), "schema_2",
                 [](const h5::Dataset& ds) { ds.write_int_attribute("tailsim_table_schema", 2); })),
             Contains("schema_2.h5") && Contains("/T") && Contains("version 2"));

  // Breakpoints that disagree with the dataset shape, or do not increase.
  const auto with_breakpoints = [](std::vector<double> b1) {
    return [b1](const h5::Dataset& ds) {
      ds.write_int_attribute("tailsim_table_schema", 1);
      ds.write_string_attribute("unit", "1");
      ds.write_string_attribute("description", "");
      ds.write_strings_attribute("axis_names", std::vector<std::string>{"a", "b"});
      ds.write_strings_attribute("axis_units", std::vector<std::string>{"1", "1"});
      ds.write_strings_attribute("axis_out_of_range", std::vector<std::string>{"clamp", "error"});
      ds.write_doubles_attribute("breakpoints_0", std::vector<double>{0, 1});
      ds.write_doubles_attribute("breakpoints_1", b1);
    };
  };
  CHECK_THAT(error_of(write_spoiled(dir.path(), "short_axis", with_breakpoints({0, 1}))),
             Contains("short_axis.h5") && Contains("/T") && Contains("2 breakpoints") &&
                 Contains("3 points"));
  CHECK_THAT(error_of(write_spoiled(dir.path(), "unsorted", with_breakpoints({0, 2, 1}))),
             Contains("unsorted.h5") && Contains("/T") && Contains("increase strictly"));
  CHECK_NOTHROW(
      tailsim::read_tables(write_spoiled(dir.path(), "good", with_breakpoints({0, 1, 2}))));

  // A dataset of rank 0 cannot be a table.
  const fs::path scalar = dir.path() / "scalar.h5";
  h5::write_file(scalar, Publish::replace, [&](const h5::Group& root) {
    const h5::Dataset ds = root.write_dataset("T", {}, std::vector<double>{1.0});
    ds.write_int_attribute("tailsim_table_schema", 1);
  });
  CHECK_THAT(error_of(scalar),
             Contains("scalar.h5") && Contains("/T") && Contains("1 to 6 dimensions"));
}

TEST_CASE("table_hdf5: a truncated file is an InputError", "[table_hdf5]") {
  const TempDir dir;
  const fs::path file = dir.path() / "tables.h5";
  const std::vector<GriddedTable> tables{awkward_table("CD", {40, 30})};
  tailsim::write_tables(file, tables, Publish::replace);
  fs::resize_file(file, fs::file_size(file) / 2);
  CHECK_THROWS_WITH(tailsim::read_tables(file), Contains("tables.h5"));
  CHECK_THROWS_AS(tailsim::read_tables(file), InputError);
}

TEST_CASE("table_hdf5: tables that cannot be stored leave no file", "[table_hdf5]") {
  const TempDir dir;
  const fs::path file = dir.path() / "tables.h5";
  const std::vector<GriddedTable> twins{awkward_table("CL", {3}), awkward_table("CL", {4})};
  CHECK_THROWS_WITH(tailsim::write_tables(file, twins, Publish::replace),
                    Contains("tables.h5") && Contains("'CL' is already"));
  const std::vector<GriddedTable> slash{awkward_table("a/b", {3})};
  CHECK_THROWS_WITH(tailsim::write_tables(file, slash, Publish::replace),
                    Contains("'a/b' cannot name"));
  CHECK(fs::is_empty(dir.path()));
}

// db export --csv and --mat (database_builder/csv_export.h, mat_export.h): every table, its
// axes and units, every other attribute, and values that read back bit for bit. The CSV is
// parsed here by hand and the MAT-file read back with matio; both are compared with the
// tables read from the HDF5 file by read_aero_database.
#include <matio.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/units.h"
#include "database_builder/csv_export.h"
#include "database_builder/database_tables.h"
#include "database_builder/mat_export.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/candidate_database.h"
#include "tests/edit_hdf5.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace tailsim;
using namespace tailsim::database_builder;
using tailsim::test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Splits one CSV row (RFC 4180 quotes).
std::vector<std::string> fields_of(const std::string& row) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < row.size(); ++i) {
    const char c = row[i];
    if (quoted && c == '"' && i + 1 < row.size() && row[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

double parse(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  REQUIRE(end == text.c_str() + text.size());
  return v;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The reference Twin Otter (CX_wb: 34 x 5 x 3, so the order of the axes shows), with an
// envelope-like per-breakpoint attribute on CX_wb's flap axis and a few others.
const std::vector<std::string> kFlapStatus = {"estimated", "estimated", "interpolated",
                                              "extrapolated, linear", "say \"hi\""};
fs::path annotated_database(const TempDir& dir) {
  const fs::path file = dir.path() / "reference.h5";
  write_aero_database(file, synthetic::reference_twin_otter(), Publish::replace);
  tailsim::test::edit_hdf5(file, [](const hdf5::Group& root) {
    const hdf5::Dataset ds = root.open_dataset("wing_body/CX_wb");
    ds.write_strings_attribute("breakpoint_status_1", kFlapStatus);
    const double covered[] = {-0.1, 0.2};
    ds.write_doubles_attribute("covered_range_0", covered);
    ds.write_string_attribute("note", "multi\nline");
    ds.write_int_attribute("count", 7);
  });
  return file;
}

TEST_CASE("a table's CSV: header with units and attributes, one row per grid point") {
  const TempDir dir;
  const fs::path file = annotated_database(dir);
  const AeroDatabase db = read_aero_database(file);
  const GriddedTable& cx = db.wing_body().cx;
  REQUIRE(cx.grid().shape() == std::vector<std::size_t>{34, 5, 3});
  const std::vector<StoredTable> tables = read_stored_tables(file);
  const auto it = std::find_if(tables.begin(), tables.end(),
                               [](const StoredTable& t) { return t.path == "/wing_body/CX_wb"; });
  REQUIRE(it != tables.end());
  const std::vector<std::string> lines = lines_of(table_csv(*it, {"1.2.3", std::string(64, 'f')}));
  std::size_t k = 0;
  std::vector<std::string> header;
  while (lines[k].starts_with("# ")) header.push_back(lines[k++]);
  const auto has = [&](const std::string& line) {
    return std::find(header.begin(), header.end(), line) != header.end();
  };
  CHECK(has("# tailsim table /wing_body/CX_wb (docs/publishing.md \"Export to CSV\")"));
  CHECK(has("# source: 1.2.3 (sha256 " + std::string(64, 'f') + ")"));
  CHECK(has("# unit: 1"));
  CHECK(has("# axis 0: alpha [rad], 34 breakpoints, out of range: clamp"));
  CHECK(has("# axis 1: flap [rad], 5 breakpoints, out of range: clamp"));
  CHECK(has("# axis 2: thrust_coefficient [1], 3 breakpoints, out of range: clamp"));
  CHECK(has("# attribute covered_range_0: [-0.1,0.2]"));  // a range: never a column
  CHECK(has("# attribute note: [\"multi\\nline\"]"));     // one line, JSON-escaped
  CHECK(has("# attribute count: [7.0]"));
  CHECK(has("# column breakpoint_status_1: one entry per breakpoint of axis 1 (flap)"));
  // The reference database's envelope: a status per breakpoint of every axis, so a column
  // per axis (core/table_envelope.h).
  const TableEnvelope* envelope = find_envelope(db.envelope(), "/wing_body/CX_wb");
  REQUIRE(envelope != nullptr);
  REQUIRE(envelope->status.size() == 3);
  CHECK(has("# column envelope_status_0: one entry per breakpoint of axis 0 (alpha)"));
  CHECK(fields_of(lines[k++]) ==
        std::vector<std::string>{"alpha_rad", "flap_rad", "thrust_coefficient_1", "CX_wb_1",
                                 "breakpoint_status_1", "envelope_status_0", "envelope_status_1",
                                 "envelope_status_2"});
  REQUIRE(lines.size() - k == 34 * 5 * 3);
  for (std::size_t i = 0; i < 34; ++i)
    for (std::size_t j = 0; j < 5; ++j)
      for (std::size_t l = 0; l < 3; ++l, ++k) {
        const std::vector<std::string> f = fields_of(lines[k]);
        REQUIRE(f.size() == 8);
        CHECK(same_bits(parse(f[0]), cx.grid().axis(0).breakpoints[i]));
        CHECK(same_bits(parse(f[1]), cx.grid().axis(1).breakpoints[j]));
        CHECK(same_bits(parse(f[2]), cx.grid().axis(2).breakpoints[l]));
        const double at[] = {parse(f[0]), parse(f[1]), parse(f[2])};
        CHECK(same_bits(parse(f[3]), cx(std::span<const double>(at))));  // a grid point
        CHECK(f[4] == kFlapStatus[j]);
        CHECK(f[5] == envelope->status[0][i]);
        CHECK(f[6] == envelope->status[1][j]);
        CHECK(f[7] == envelope->status[2][l]);
      }
}

TEST_CASE("a two-breakpoint axis: a range stays in the header, a <name>_<i> pair is a column") {
  const GriddedTable t("T", "1", "", {Axis{"x", "m", {0.0, 1.0}, OutOfRange::clamp}}, {5.0, 6.0});
  const StoredTable s{"/g/T",
                      t,
                      {{"valid_range_0", std::vector<double>{0.0, 1.0}},
                       {"weight_0", std::vector<double>{0.25, -0.0}},
                       {"weight_1", std::vector<double>{1.0, 2.0}}}};  // no axis 1: header
  const std::string csv = table_csv(s, {"t.h5", ""});
  CHECK(csv.find("# attribute valid_range_0: [0.0,1.0]\n") != std::string::npos);
  CHECK(csv.find("# attribute weight_1: [1.0,2.0]\n") != std::string::npos);
  CHECK(csv.find("x_m,T_1,weight_0\n0,5,0.25\n1,6,-0\n") != std::string::npos);
  CHECK(csv_file_name("/tail/clean/CL_t") == "tail__clean__CL_t.csv");
}

TEST_CASE("write_tables_csv: one file per table, atomic, never over an existing folder") {
  const TempDir dir;
  const fs::path file = tailsim::test::write_candidate(dir.path() / "c.h5");
  const fs::path out = dir.path() / "csv";
  write_tables_csv(out, file, {"c.h5", "x"});
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  REQUIRE(names.size() == 33);
  CHECK(names.front() == "downwash__depsilon_dalpha.csv");
  CHECK(names.back() == "wing_body__Cmq_wb.csv");
  // The linear database's trim bias is 0 at every one of its 61 alpha points.
  const std::vector<std::string> bias = lines_of(slurp(out / "wing_body__Cm0_trim_bias.csv"));
  std::size_t rows = 0;
  for (const std::string& line : bias)
    if (!line.starts_with("#") && !line.starts_with("alpha")) {
      CHECK(fields_of(line).at(3) == "0");
      ++rows;
    }
  CHECK(rows == 61);

  const std::string before = slurp(out / "wing_body__CX_wb.csv");
  CHECK_THROWS_WITH(write_tables_csv(out, file, {"c.h5", "y"}), Catch::Contains("not empty"));
  CHECK(slurp(out / "wing_body__CX_wb.csv") == before);
  CHECK_THROWS_WITH(write_tables_csv(dir.path() / "no" / "csv", file, {"c.h5", ""}),
                    Catch::Contains("does not exist"));
  CHECK_THROWS_AS(write_tables_csv(dir.path() / "bad", dir.write("junk.h5", "junk"), {"", ""}),
                  InputError);
  CHECK_FALSE(fs::exists(dir.path() / "bad"));
  fs::create_directory(dir.path() / "empty");  // an empty folder may be filled
  write_tables_csv(dir.path() / "empty", file, {"c.h5", "x"});
  CHECK(slurp(dir.path() / "empty" / "wing_body__CX_wb.csv") == before);
  for (const auto& e : fs::directory_iterator(dir.path()))  // no temporary left
    CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
}

// ---- MAT-file, read back with matio ----

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};

std::string text_of(matvar_t* v) {
  REQUIRE(v != nullptr);
  REQUIRE(v->class_type == MAT_C_CHAR);
  std::string s;
  const std::size_t n = v->dims[0] * v->dims[1];
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint16_t c = static_cast<const std::uint16_t*>(v->data)[k];
    REQUIRE(c < 0x80);  // the tables' texts are ASCII
    s += static_cast<char>(c);
  }
  return s;
}

std::vector<std::string> texts_of(matvar_t* cell) {
  REQUIRE(cell != nullptr);
  REQUIRE(cell->class_type == MAT_C_CELL);
  std::vector<std::string> out;
  for (std::size_t k = 0; k < cell->dims[0] * cell->dims[1]; ++k)
    out.push_back(text_of(Mat_VarGetCell(cell, static_cast<int>(k))));
  return out;
}

TEST_CASE("the MAT-file holds one struct per table, values in MATLAB's order, bit for bit") {
  const TempDir dir;
  const fs::path file = annotated_database(dir);
  const fs::path mat_file = dir.path() / "tables.mat";
  write_tables_mat(mat_file, file, {"1.2.3", std::string(64, 'e')});
  const AeroDatabase db = read_aero_database(file);
  const std::unique_ptr<mat_t, MatCloser> mat(Mat_Open(mat_file.c_str(), MAT_ACC_RDONLY));
  REQUIRE(mat);
  CHECK(Mat_GetVersion(mat.get()) == MAT_FT_MAT5);

  const std::unique_ptr<matvar_t, VarFreer> index(Mat_VarRead(mat.get(), "tailsim_export"));
  REQUIRE(index);
  CHECK(text_of(Mat_VarGetStructFieldByName(index.get(), "source", 0)) == "1.2.3");
  CHECK(text_of(Mat_VarGetStructFieldByName(index.get(), "sha256", 0)) == std::string(64, 'e'));
  const std::vector<std::string> names =
      texts_of(Mat_VarGetStructFieldByName(index.get(), "tables", 0));
  CHECK(names.size() == 33);
  CHECK(std::find(names.begin(), names.end(), "tail__iced__Ch_t") != names.end());

  for (const auto& [name, table] : {std::pair{"wing_body__CX_wb", &db.wing_body().cx},
                                    {"tail__iced__CL_t", &db.tail(IceState::iced).lift},
                                    {"downwash__epsilon", &db.downwash().epsilon}}) {
    INFO(name);
    const std::unique_ptr<matvar_t, VarFreer> v(Mat_VarRead(mat.get(), name));
    REQUIRE(v);
    REQUIRE(v->class_type == MAT_C_STRUCT);
    const TableGrid& g = table->grid();
    CHECK(text_of(Mat_VarGetStructFieldByName(v.get(), "name", 0)) == table->name());
    CHECK(text_of(Mat_VarGetStructFieldByName(v.get(), "unit", 0)) == table->unit());
    std::vector<std::string> axis_names, axis_units;
    for (const Axis& a : g.axes()) {
      axis_names.push_back(a.name);
      axis_units.push_back(a.unit);
    }
    CHECK(texts_of(Mat_VarGetStructFieldByName(v.get(), "axis_names", 0)) == axis_names);
    CHECK(texts_of(Mat_VarGetStructFieldByName(v.get(), "axis_units", 0)) == axis_units);
    matvar_t* breakpoints = Mat_VarGetStructFieldByName(v.get(), "breakpoints", 0);
    REQUIRE(breakpoints != nullptr);
    for (std::size_t i = 0; i < g.rank(); ++i) {
      matvar_t* b = Mat_VarGetCell(breakpoints, static_cast<int>(i));
      REQUIRE(b->dims[0] == g.axis(i).breakpoints.size());
      const auto* data = static_cast<const double*>(b->data);
      CHECK(std::vector<double>(data, data + b->dims[0]) == g.axis(i).breakpoints);
    }
    matvar_t* values = Mat_VarGetStructFieldByName(v.get(), "values", 0);
    REQUIRE(values->class_type == MAT_C_DOUBLE);
    REQUIRE(static_cast<std::size_t>(values->rank) == g.rank());
    for (std::size_t i = 0; i < g.rank(); ++i) CHECK(values->dims[i] == g.shape()[i]);
    // values(i1, ..., in) (column-major, first index fastest) against a lookup at that
    // grid point of the table read from HDF5.
    const auto* data = static_cast<const double*>(values->data);
    const std::vector<std::size_t> shape = g.shape();
    std::vector<std::size_t> index(g.rank(), 0);
    std::vector<double> at(g.rank());
    for (std::size_t m = 0; m < table->values().size(); ++m) {
      std::size_t rest = m;
      for (std::size_t i = 0; i < g.rank(); ++i) {
        index[i] = rest % shape[i];
        rest /= shape[i];
        at[i] = g.axis(i).breakpoints[index[i]];
      }
      if (!same_bits(data[m], (*table)(std::span<const double>(at)))) {
        FAIL_CHECK("values differ at column-major element " << m);
        break;
      }
    }
  }
  const std::unique_ptr<matvar_t, VarFreer> cx(Mat_VarRead(mat.get(), "wing_body__CX_wb"));
  matvar_t* attributes = Mat_VarGetStructFieldByName(cx.get(), "attributes", 0);
  REQUIRE(attributes != nullptr);
  CHECK(texts_of(Mat_VarGetStructFieldByName(attributes, "breakpoint_status_1", 0)) == kFlapStatus);
  matvar_t* covered = Mat_VarGetStructFieldByName(attributes, "covered_range_0", 0);
  REQUIRE(covered != nullptr);
  CHECK(static_cast<const double*>(covered->data)[1] == 0.2);
  CHECK(mat_variable_name("/tail/clean/CL_t") == "tail__clean__CL_t");

  const std::string before = slurp(mat_file);
  CHECK_THROWS_WITH(write_tables_mat(mat_file, file, {"x", "y"}), Catch::Contains("exists"));
  CHECK(slurp(mat_file) == before);
}

}  // namespace

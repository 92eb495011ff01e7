#include "flight_data/sidpac_mat_reader.h"

#include <matio.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;
using test::TempDir;

using FieldValue = std::variant<std::string, double>;

// Writes MATLAB level-5 files the way SIDPAC saves them, through matio.
class MatFile {
 public:
  explicit MatFile(const std::filesystem::path& path)
      : mat_(Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5)) {
    if (mat_ == nullptr) throw std::runtime_error("cannot create " + path.string());
  }
  ~MatFile() { Mat_Close(mat_); }
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  /// `column_major` holds rows x cols doubles, MATLAB order.
  void doubles(const char* name, std::size_t rows, std::size_t cols,
               std::vector<double> column_major) {
    write(make_doubles(name, rows, cols, column_major));
  }

  void fds(const std::vector<std::pair<const char*, FieldValue>>& fields) {
    std::vector<const char*> names;
    for (const auto& f : fields) names.push_back(f.first);
    std::size_t dims[2] = {1, 1};
    matvar_t* s =
        Mat_VarCreateStruct("fds", 2, dims, names.data(), static_cast<unsigned>(names.size()));
    for (const auto& [name, value] : fields) {
      matvar_t* field = nullptr;
      if (const auto* text = std::get_if<std::string>(&value)) {
        std::size_t char_dims[2] = {1, text->size()};
        field = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, char_dims,
                              const_cast<char*>(text->data()), 0);
      } else {
        std::vector<double> x{std::get<double>(value)};
        field = make_doubles(nullptr, 1, 1, x);
      }
      Mat_VarSetStructFieldByName(s, name, 0, field);
    }
    write(s);
  }

 private:
  static matvar_t* make_doubles(const char* name, std::size_t rows, std::size_t cols,
                                std::vector<double>& data) {
    std::size_t dims[2] = {rows, cols};
    return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
  }
  void write(matvar_t* v) {
    Mat_VarWrite(mat_, v, MAT_COMPRESSION_NONE);
    Mat_VarFree(v);
  }
  mat_t* mat_;
};

// A 4-sample SIDPAC fdata with `cols` columns: time, the 15 required channels and mass
// non-zero, te_flap (17) zero, and the unused column 20 non-zero.
std::vector<double> fdata(std::size_t cols) {
  constexpr std::size_t rows = 4;
  std::vector<double> x(rows * cols, 0.0);
  const auto at = [&](std::size_t col, std::size_t row) -> double& {
    return x[(col - 1) * rows + row];
  };
  for (std::size_t i = 0; i < rows; ++i) {
    at(1, i) = 54813.06 + 0.02 * static_cast<double>(i);
    for (std::size_t col = 2; col <= 16; ++col) at(col, i) = static_cast<double>(col);
    if (cols >= 20) at(20, i) = 7.0;
    if (cols >= 48) at(48, i) = 339.0;
  }
  return x;
}

const std::vector<double> kTime{0.0, 0.02, 0.04, 0.06};

TEST_CASE("read_sidpac_mat names the non-zero SIDPAC columns as the CSV export does", "[mat]") {
  const TempDir dir;
  const auto path = dir.path() / "totter_x.mat";
  {
    MatFile mat(path);
    mat.doubles("t", 4, 1, kTime);
    mat.doubles("fdata", 4, 90, fdata(90));
    mat.fds({{"aircraft", std::string("Twin Otter")},
             {"maneuver", 17.0},
             {"test_date", std::string("14Feb02")},
             {"description", std::string("0 alpha, rdr 2-1-1, ail dblet")},
             {"pilot", std::string(" ")},
             {"created", std::string("25-Apr-2004 20:03:14")}});
  }
  const Maneuver m = read_sidpac_mat(path);
  std::vector<std::string> names;
  for (const Channel& c : m.channels()) names.push_back(c.name);
  CHECK(names == std::vector<std::string>{"t", "time", "V", "beta", "alpha", "p", "q", "r", "phi",
                                          "theta", "psi", "ax", "ay", "az", "elevator", "aileron",
                                          "rudder", "fdata20", "mass"});
  CHECK(m.samples() == 4);
  CHECK(m.time()[3] == 0.06);
  CHECK(m.channel("V").unit.text == "ft/s");
  CHECK(m.values("V")[0] == Approx(2 * 0.3048).epsilon(2.3e-16));                // column 2
  CHECK(m.values("q")[0] == Approx(6 * 0.017453292519943295).epsilon(2.3e-16));  // column 6
  CHECK(m.values("ax")[0] == Approx(11 * 9.80665).epsilon(2.3e-16));             // column 11
  CHECK(m.channel("fdata20").unit.dimension == units::dim::kNone);
  CHECK(m.values("fdata20")[2] == 7.0);

  const Metadata& md = m.metadata();
  CHECK(md.aircraft == "Twin Otter");
  CHECK(md.maneuver_id == "17");  // a double maneuver number in its shortest form
  CHECK(md.test_date == "14Feb02");
  CHECK(md.description == "0 alpha, rdr 2-1-1, ail dblet");
  CHECK(md.other == std::vector<std::pair<std::string, std::string>>{
                        {"created", "25-Apr-2004 20:03:14"}});  // blank pilot dropped
  CHECK(!md.mass_properties);                                   // mass alone, no inertias
}

TEST_CASE("read_sidpac_mat takes fewer than 90 columns and files without fds", "[mat]") {
  const TempDir dir;
  const auto path = dir.path() / "oe_demo.mat";
  {
    MatFile mat(path);
    mat.doubles("fdata", 4, 79, fdata(79));
    mat.doubles("t", 4, 1, kTime);
  }
  const Maneuver m = read_sidpac_mat(path);
  CHECK(m.metadata().maneuver_id == "oe_demo");
  CHECK(m.metadata().aircraft.empty());
  CHECK(m.channels().size() == 19);
}

TEST_CASE("read_sidpac_mat refuses files that are not SIDPAC data", "[mat]") {
  const TempDir dir;
  const auto text = dir.write("text.mat", "t_s,alpha_deg\n0,1\n");
  const InputError not_mat = input_error_from([&] { read_sidpac_mat(text); });
  CHECK(not_mat.where().file == text.string());
  CHECK(not_mat.problem() == "not a MATLAB .mat file");

  const auto no_fdata = dir.path() / "no_fdata.mat";
  MatFile(no_fdata).doubles("t", 4, 1, kTime);
  const InputError e1 = input_error_from([&] { read_sidpac_mat(no_fdata); });
  CHECK(e1.where().channel == "fdata");
  CHECK(e1.problem() == "no variable 'fdata'");

  const auto wide = dir.path() / "wide.mat";
  {
    MatFile mat(wide);
    mat.doubles("t", 4, 1, kTime);
    mat.doubles("fdata", 4, 91, fdata(91));
  }
  CHECK(input_error_from([&] { read_sidpac_mat(wide); }).problem() ==
        "fdata has 91 columns; the SIDPAC layout has 90");

  const auto no_t = dir.path() / "no_t.mat";
  MatFile(no_t).doubles("fdata", 4, 90, fdata(90));
  const InputError e2 = input_error_from([&] { read_sidpac_mat(no_t); });
  CHECK(e2.where().channel == "t");
  CHECK(e2.problem() == "no variable 't'");

  const auto short_t = dir.path() / "short_t.mat";
  {
    MatFile mat(short_t);
    mat.doubles("t", 3, 1, {0, 0.02, 0.04});
    mat.doubles("fdata", 4, 90, fdata(90));
  }
  CHECK(input_error_from([&] { read_sidpac_mat(short_t); }).problem() ==
        "t is not a real vector of 4 doubles (one per fdata row)");
}

TEST_CASE("read_sidpac_mat checks name the channel and the sample", "[mat]") {
  const TempDir dir;
  const auto nan_file = dir.path() / "nan.mat";
  {
    std::vector<double> x = fdata(90);
    x[(4 - 1) * 4 + 2] = std::nan("");  // alpha (column 4), sample 2
    MatFile mat(nan_file);
    mat.doubles("t", 4, 1, kTime);
    mat.doubles("fdata", 4, 90, x);
  }
  const InputError e = input_error_from([&] { read_sidpac_mat(nan_file); });
  CHECK(e.where().file == nan_file.string());
  CHECK(e.where().channel == "alpha");
  CHECK(e.where().sample == 2u);
  CHECK(e.problem() == "value is NaN");

  // An all-zero column is dropped, as in the CSV export, so a zero beta is missing.
  const auto zero_beta = dir.path() / "zero_beta.mat";
  {
    std::vector<double> x = fdata(90);
    for (std::size_t i = 0; i < 4; ++i) x[(3 - 1) * 4 + i] = 0.0;
    MatFile mat(zero_beta);
    mat.doubles("t", 4, 1, kTime);
    mat.doubles("fdata", 4, 90, x);
  }
  CHECK(input_error_from([&] { read_sidpac_mat(zero_beta); }).where().channel == "beta");
}

}  // namespace
}  // namespace tailsim::flight_data

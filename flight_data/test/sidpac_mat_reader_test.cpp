#include "flight_data/sidpac_mat_reader.h"

#include <matio.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <variant>
#include <vector>

#include "flight_data/mat_v5_structure.h"
#include "flight_data/test/mat_v5_bytes.h"
#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;
using test::TempDir;

using FieldValue = std::variant<std::string, double>;

// Writes MATLAB level-5 files the way SIDPAC saves them, through matio.
class MatFile {
 public:
  explicit MatFile(const std::filesystem::path& path,
                   matio_compression compression = MAT_COMPRESSION_NONE)
      : mat_(Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5)), compression_(compression) {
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
        // Compressed, as MATLAB does (UTF-16): matio 1.5 missizes compressed miUTF8 text
        // and then misreads the struct (see "... matio's compressed text").
        std::size_t char_dims[2] = {1, text->size()};
        std::vector<std::uint16_t> wide(text->begin(), text->end());
        field =
            compression_ == MAT_COMPRESSION_NONE
                ? Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, char_dims,
                                const_cast<char*>(text->data()), 0)
                : Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, char_dims, wide.data(), 0);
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
    Mat_VarWrite(mat_, v, compression_);
    Mat_VarFree(v);
  }
  mat_t* mat_;
  matio_compression compression_;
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

// A SIDPAC file as SIDPAC saves one (t, fdata, fds), written by matio.
void write_sidpac(const std::filesystem::path& path, matio_compression compression) {
  MatFile mat(path, compression);
  mat.doubles("t", 4, 1, kTime);
  mat.doubles("fdata", 4, 90, fdata(90));
  mat.fds({{"aircraft", std::string("Twin Otter")},
           {"maneuver", 17.0},
           {"description", std::string("0 alpha, rdr 2-1-1, ail dblet")}});
}

// Same names, units and values, channel by channel.
bool same_channels(const Maneuver& a, const Maneuver& b) {
  if (a.channels().size() != b.channels().size()) return false;
  for (std::size_t i = 0; i < a.channels().size(); ++i) {
    const Channel& x = a.channels()[i];
    const Channel& y = b.channels()[i];
    if (x.name != y.name || x.unit.text != y.unit.text || x.si != y.si) return false;
  }
  return true;
}

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_CASE("read_sidpac_mat reads a compressed file as the uncompressed one", "[mat]") {
  const TempDir dir;
  write_sidpac(dir.path() / "plain.mat", MAT_COMPRESSION_NONE);
  write_sidpac(dir.path() / "zlib.mat", MAT_COMPRESSION_ZLIB);
  const Maneuver plain = read_sidpac_mat(dir.path() / "plain.mat");
  const Maneuver zlib = read_sidpac_mat(dir.path() / "zlib.mat");
  CHECK(same_channels(plain, zlib));
  CHECK(zlib.metadata().aircraft == "Twin Otter");
  CHECK(zlib.metadata().maneuver_id == "17");
}

TEST_CASE("read_sidpac_mat refuses a file cut at any byte", "[mat]") {
  const TempDir dir;
  for (const matio_compression compression : {MAT_COMPRESSION_NONE, MAT_COMPRESSION_ZLIB}) {
    INFO((compression == MAT_COMPRESSION_ZLIB ? "compressed" : "uncompressed"));
    const auto whole = dir.path() / "whole.mat";
    write_sidpac(whole, compression);
    const Maneuver complete = read_sidpac_mat(whole);
    const std::string bytes = bytes_of(whole);
    // Cut where fds (the last variable) begins, the file is a complete one without the
    // optional fds: the same channels, no metadata. Any other cut is an error.
    const MatV5Structure structure = check_mat_v5_structure(whole);
    REQUIRE(structure.variables.size() == 3);
    REQUIRE(structure.variables[2].name == "fds");
    const std::size_t without_fds = structure.variables[2].offset;
    const auto cut = dir.path() / "cut.mat";
    std::size_t refused = 0;
    for (std::size_t size = 0; size < bytes.size(); ++size) {
      dir.write("cut.mat", std::string_view(bytes).substr(0, size));
      try {
        const Maneuver m = read_sidpac_mat(cut);
        if (size != without_fds) {
          FAIL_CHECK("cut at " << size << " of " << bytes.size() << " bytes read without error");
        }
        CHECK(same_channels(m, complete));
        CHECK(m.metadata().aircraft.empty());
      } catch (const InputError& e) {
        if (e.where().file != cut.string()) FAIL_CHECK("cut at " << size << ": " << e.what());
        ++refused;
      }
    }
    CHECK(refused == bytes.size() - 1);
  }
}

TEST_CASE("read_sidpac_mat refuses a flipped bit in an element tag", "[mat]") {
  const TempDir dir;
  const auto whole = dir.path() / "whole.mat";
  write_sidpac(whole, MAT_COMPRESSION_NONE);
  const std::string bytes = bytes_of(whole);
  // The tags of the three variables (t, fdata, fds, in the order written), and the byte
  // count of fdata's real part: 4 x 90 doubles, 2880 bytes.
  std::vector<std::size_t> tags;
  for (std::size_t at = 128; at < bytes.size();) {
    tags.push_back(at);
    std::uint32_t n = 0;
    std::memcpy(&n, bytes.data() + at + 4, 4);  // matio writes the host's order
    at += 8 + n;
  }
  REQUIRE(tags.size() == 3);
  const std::string real_tag = test::MatBytes().tag(9, 2880);
  const std::size_t real = bytes.find(real_tag);
  REQUIRE(real != std::string::npos);
  std::vector<std::size_t> bits;
  for (const std::size_t tag : tags) {
    for (std::size_t bit = 0; bit < 64; ++bit) bits.push_back(8 * tag + bit);
  }
  for (std::size_t bit = 32; bit < 64; ++bit) bits.push_back(8 * real + bit);
  const auto flipped = dir.path() / "flipped.mat";
  for (const std::size_t bit : bits) {
    std::string damaged = bytes;
    damaged[bit / 8] = static_cast<char>(damaged[bit / 8] ^ (1 << (bit % 8)));
    dir.write("flipped.mat", damaged);
    try {
      read_sidpac_mat(flipped);
      FAIL_CHECK("bit " << bit % 64 << " of the tag at byte " << bit / 64 * 8 << " read");
    } catch (const InputError& e) {
      if (e.where().file != flipped.string()) FAIL_CHECK(e.what());
    }
  }
}

TEST_CASE("read_sidpac_mat refuses a corrupt zlib stream", "[mat]") {
  const TempDir dir;
  const auto whole = dir.path() / "zlib.mat";
  write_sidpac(whole, MAT_COMPRESSION_ZLIB);
  const Maneuver complete = read_sidpac_mat(whole);
  const std::string bytes = bytes_of(whole);
  // Every byte of fdata's compressed stream (the second variable) flipped in turn: a
  // corrupt stream (Adler-32 catches what inflating does not) or a damaged array, or else
  // the very same data (fdata is mostly zeros: a flipped copy distance may copy the same
  // zeros; 2 of 143 flips measured).
  std::uint32_t first = 0, second = 0;
  std::memcpy(&first, bytes.data() + 128 + 4, 4);  // matio writes the host's order
  const std::size_t stream = 128 + 8 + first + 8;
  std::memcpy(&second, bytes.data() + stream - 4, 4);
  const auto damaged_path = dir.path() / "damaged.mat";
  std::size_t refused = 0;
  for (std::size_t at = stream; at < stream + second; ++at) {
    std::string damaged = bytes;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x10);
    dir.write("damaged.mat", damaged);
    try {
      const Maneuver m = read_sidpac_mat(damaged_path);
      CHECK(same_channels(m, complete));
    } catch (const InputError& e) {
      CHECK(e.where().file == damaged_path.string());
      ++refused;
    }
  }
  CHECK(refused * 10 >= second * 9);
  std::string corrupt = bytes;
  corrupt[stream + second / 2] = static_cast<char>(corrupt[stream + second / 2] ^ 0xFF);
  dir.write("damaged.mat", corrupt);
  CHECK_THAT(input_error_from([&] { read_sidpac_mat(damaged_path); }).what(),
             Catch::Contains("the compressed variable at byte " + std::to_string(stream - 8)));
}

TEST_CASE("read_sidpac_mat refuses matio's compressed text", "[mat]") {
  // matio 1.5 declares compressed miUTF8 text at 2 bytes per character, then reads the
  // fields after it as missing: maneuver 17 would silently become the file name.
  const TempDir dir;
  const auto path = dir.path() / "utf8.mat";
  {
    mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
    REQUIRE(mat != nullptr);
    std::vector<double> t = kTime, x = fdata(90);
    std::size_t t_dims[2] = {4, 1}, x_dims[2] = {4, 90}, one[2] = {1, 1};
    matvar_t* v = Mat_VarCreate("t", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, t_dims, t.data(), 0);
    Mat_VarWrite(mat, v, MAT_COMPRESSION_ZLIB);
    Mat_VarFree(v);
    v = Mat_VarCreate("fdata", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, x_dims, x.data(), 0);
    Mat_VarWrite(mat, v, MAT_COMPRESSION_ZLIB);
    Mat_VarFree(v);
    const char* names[2] = {"aircraft", "maneuver"};
    v = Mat_VarCreateStruct("fds", 2, one, names, 2);
    char text[] = "Twin Otter";
    std::size_t text_dims[2] = {1, 10};
    double number = 17.0;
    Mat_VarSetStructFieldByName(
        v, "aircraft", 0, Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, text_dims, text, 0));
    Mat_VarSetStructFieldByName(
        v, "maneuver", 0, Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, one, &number, 0));
    Mat_VarWrite(mat, v, MAT_COMPRESSION_ZLIB);
    Mat_VarFree(v);
    Mat_Close(mat);
  }
  const InputError e = input_error_from([&] { read_sidpac_mat(path); });
  CHECK(e.where().channel == "fds");
  CHECK_THAT(e.problem(), Catch::Contains("field 'aircraft': the char array at "
                                          "byte 88 of the data inflated from byte "));
  CHECK_THAT(e.problem(), Catch::Contains("declares 72 bytes but its parts fill 64: matio 1.5 "
                                          "writes compressed miUTF8 text so"));
  CHECK(e.fix() ==
        "save the file without compression (matio: MAT_COMPRESSION_NONE), or from MATLAB");
}

TEST_CASE("read_sidpac_mat refuses v7.3 files in one line", "[mat]") {
  const TempDir dir;
  // MATLAB's v7.3 layout: the MAT header in a 512-byte HDF5 user block, then HDF5.
  std::string v73 = test::MatBytes().header(
      "MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Jan  6 10:00:00 2025 HDF5 "
      "schema 1.00 .",
      0x0200);
  v73.resize(512, '\0');
  v73 += "\x89HDF\r\n\x1a\n";
  v73.resize(4096, '\0');
  const auto path = dir.write("v73.mat", v73);
  const InputError e = input_error_from([&] { read_sidpac_mat(path); });
  CHECK(e.where().file == path.string());
  CHECK(e.problem() == "a MATLAB v7.3 MAT-file (HDF5-based); tailsim reads level-5 MAT-files");
  CHECK(e.fix() == "save it from MATLAB with -v7 or -v6");
  CHECK(std::string(e.what()).find('\n') == std::string::npos);
}

}  // namespace
}  // namespace tailsim::flight_data

#include "flight_data/mat_v5_structure.h"

#include <matio.h>
#include <zlib.h>

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include "flight_data/test/mat_v5_bytes.h"
#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;
using test::MatBytes;
using test::TempDir;

using namespace std::string_literals;

constexpr std::uint32_t kMiInt8 = 1, kMiUint8 = 2, kMiUint16 = 4, kMiInt32 = 5, kMiDouble = 9,
                        kMiMatrix = 14, kMiCompressed = 15;
constexpr std::uint8_t kCell = 1, kStruct = 2, kChar = 4, kDouble = 6;

// A small file of each kind of array SIDPAC writes: doubles (one stored as miUINT8, as
// MATLAB saves small integers), a char array as miUINT16, a struct with a cell field.
std::string sidpac_like(const MatBytes& b) {
  const std::string t = b.double_matrix("t", 3, 1, {0.0, 0.02, 0.04});
  const std::string fdata =
      b.double_matrix("fdata", 3, 2, {54813.06, 54813.08, 54813.1, 241.8, 241.7, 241.6});
  const std::string flag = b.matrix(kDouble, {1, 3}, "flag", b.element(kMiUint8, "\x01\x02\x03"));
  const std::string text =
      b.matrix(kChar, {1, 2}, "", b.element(kMiUint16, b.word('T', 2) + b.word('O', 2)));
  const std::string labels = b.matrix(kCell, {1, 2}, "", text + text);
  const std::string fields =
      b.small(kMiInt32, b.u32(8)) + b.element(kMiInt8, "id\0\0\0\0\0\0varlab\0\0"s);
  const std::string fds =
      b.element(kMiMatrix, b.array_head(kStruct, {1, 1}, "fds") + fields + text + labels);
  return b.header() + t + fdata + flag + fds;
}

std::string error_of(const std::filesystem::path& path, const MatV5Limits& limits = {}) {
  return input_error_from([&] { check_mat_v5_structure(path, limits); }).what();
}

TEST_CASE("a consistent level-5 file passes in either byte order", "[mat_v5]") {
  const TempDir dir;
  for (const bool big : {false, true}) {
    INFO((big ? "big-endian" : "little-endian"));
    const auto path = dir.write(big ? "be.mat" : "le.mat", sidpac_like(MatBytes(big)));
    const MatV5Structure s = check_mat_v5_structure(path);
    CHECK(s.big_endian == big);
    REQUIRE(s.variables.size() == 4);
    CHECK(s.variables[0].name == "t");
    CHECK(s.variables[0].offset == 128);
    CHECK(s.variables[1].name == "fdata");
    CHECK(s.variables[1].array_class == kDouble);
    CHECK(s.variables[1].dims == std::vector<std::uint64_t>{3, 2});
    CHECK(s.variables[2].name == "flag");
    CHECK(s.variables[3].name == "fds");
    CHECK(s.variables[3].array_class == kStruct);
    CHECK_FALSE(s.variables[3].compressed);

    // matio reads the same bytes to the same values: the byte order is the file's.
    const std::unique_ptr<mat_t, int (*)(mat_t*)> mat(Mat_Open(path.c_str(), MAT_ACC_RDONLY),
                                                      Mat_Close);
    REQUIRE(mat);
    const std::unique_ptr<matvar_t, void (*)(matvar_t*)> fdata(Mat_VarRead(mat.get(), "fdata"),
                                                               Mat_VarFree);
    REQUIRE(fdata);
    CHECK(static_cast<const double*>(fdata->data)[4] == 241.7);
    const std::unique_ptr<matvar_t, void (*)(matvar_t*)> flag(Mat_VarRead(mat.get(), "flag"),
                                                              Mat_VarFree);
    REQUIRE(flag);
    REQUIRE(flag->class_type == MAT_C_DOUBLE);
    CHECK(static_cast<const double*>(flag->data)[2] == 3.0);
  }
}

TEST_CASE("a numeric part must hold exactly its values", "[mat_v5]") {
  const TempDir dir;
  const MatBytes b;
  // 2 x 3 doubles need 48 bytes; 40 are given.
  const auto short_part = dir.write(
      "short.mat",
      b.header() + b.matrix(kDouble, {2, 3}, "x", b.element(kMiDouble, std::string(40, '\0'))));
  const InputError e = input_error_from([&] { check_mat_v5_structure(short_part); });
  CHECK(e.where().file == short_part.string());
  CHECK(e.where().channel == "x");
  CHECK(e.problem() ==
        "the real part at byte 184 holds 40 bytes, but 6 double values stored "
        "as miDOUBLE (8 bytes each) need 48");
  // Stored as miUINT8 the same 6 values need 6 bytes.
  const auto as_uint8 = dir.write(
      "uint8.mat",
      b.header() + b.matrix(kDouble, {2, 3}, "x", b.element(kMiUint8, std::string(7, '\1'))));
  CHECK_THAT(error_of(as_uint8), Catch::Contains("holds 7 bytes, but 6 double values stored as "
                                                 "miUINT8 (1 byte each) need 6"));
  // A complex array needs its imaginary part too.
  const auto no_imag = dir.write(
      "complex.mat", b.header() + b.element(kMiMatrix, b.array_head(kDouble, {1, 1}, "z", 0x0800) +
                                                           b.element(kMiDouble, b.doubles({1.0}))));
  CHECK_THAT(error_of(no_imag), Catch::Contains("the imaginary part at byte 200 needs an 8-byte "
                                                "tag, but its array ends 0 bytes later"));
}

TEST_CASE("every element must fit its parent and the file", "[mat_v5]") {
  const TempDir dir;
  const MatBytes b;
  const std::string x = b.double_matrix("x", 1, 2, {1.0, 2.0});
  // The real part claims 24 bytes inside an array element that has room for 16.
  std::string overrun = b.header() + x;
  overrun.replace(184 + 4, 4, b.u32(24));  // the real part's tag is at byte 184
  CHECK_THAT(error_of(dir.write("overrun.mat", overrun)),
             Catch::Contains("channel 'x': the real part at byte 184 declares 24 "
                             "bytes, but its array has 16 bytes after its tag"));
  // The array element claims 8 bytes more than its parts fill.
  std::string slack = b.header() + x + b.double_matrix("y", 1, 1, {3.0});
  slack.replace(128 + 4, 4, b.u32(72 + 8));
  CHECK_THAT(
      error_of(dir.write("slack.mat", slack)),
      Catch::Contains("the array element at byte 128 declares 80 bytes but its parts fill 72"));
  // A byte count that is not a multiple of 8.
  std::string odd = b.header() + x;
  odd.replace(128 + 4, 4, b.u32(63));
  CHECK_THAT(error_of(dir.write("odd.mat", odd + "x")),
             Catch::Contains("holds 63 bytes, not a multiple of 8"));
  // Bytes after the last element, fewer than a tag or a whole element of another type.
  CHECK_THAT(error_of(dir.write("tail.mat", b.header() + x + "\0\0\0"s)),
             Catch::Contains("the file ends 3 bytes into the tag of the element at byte 208: "
                             "it is truncated"));
  CHECK_THAT(
      error_of(dir.write("stray.mat", b.header() + x + b.element(kMiDouble, b.doubles({1})))),
      Catch::Contains("the element at byte 208 is miDOUBLE, where a variable (miMATRIX "
                      "or miCOMPRESSED) belongs"));
  // A small element cannot hold more than 4 bytes.
  std::string big_small =
      b.header() + b.matrix(kDouble, {1, 1}, "", b.element(kMiDouble, b.doubles({1})));
  big_small.replace(128 + 40, 4, b.u32((5u << 16) | kMiInt8));
  CHECK_THAT(error_of(dir.write("small.mat", big_small)),
             Catch::Contains("the name at byte 168 is a small element of 5 bytes (at most 4 fit)"));
}

TEST_CASE("struct field names and cells are checked", "[mat_v5]") {
  const TempDir dir;
  const MatBytes b;
  const std::string one = b.double_matrix("", 1, 1, {1.0});
  // Field names of 8 bytes each; 12 bytes are not a whole number of names.
  const std::string bad_names =
      b.element(kMiMatrix, b.array_head(kStruct, {1, 1}, "s") + b.small(kMiInt32, b.u32(8)) +
                               b.element(kMiInt8, "a\0\0\0\0\0\0\0b\0\0\0"s) + one);
  CHECK_THAT(error_of(dir.write("names.mat", b.header() + bad_names)),
             Catch::Contains("the field names at byte 192 hold 12 bytes, not a whole number of "
                             "8-byte names"));
  // A 1 x 3 cell with two cells.
  const std::string short_cell = b.matrix(kCell, {1, 3}, "c", one + one);
  CHECK_THAT(error_of(dir.write("cell.mat", b.header() + short_cell)),
             Catch::Contains("channel 'c': cell 3 of 3 at byte 312 needs an 8-byte tag"));
  // The path names the field and the cell.
  std::string deep_data = b.matrix(kDouble, {1, 2}, "", b.element(kMiDouble, b.doubles({1})));
  const std::string deep = b.element(
      kMiMatrix, b.array_head(kStruct, {1, 1}, "fds") + b.small(kMiInt32, b.u32(8)) +
                     b.element(kMiInt8, "varlab\0\0"s) + b.matrix(kCell, {1, 1}, "", deep_data));
  CHECK_THAT(error_of(dir.write("deep.mat", b.header() + deep)),
             Catch::Contains("channel 'fds': field 'varlab', cell 1 of 1: the real part at byte "));
  // Nesting beyond the stated depth.
  MatV5Limits shallow;
  shallow.max_depth = 1;
  CHECK_THAT(
      error_of(dir.write("nest.mat", b.header() + b.matrix(kCell, {1, 1}, "c",
                                                           b.matrix(kCell, {1, 1}, "", one))),
               shallow),
      Catch::Contains("cells and structs nest deeper than 1 levels"));
}

TEST_CASE("names in messages are printable", "[mat_v5]") {
  const TempDir dir;
  const MatBytes b;
  const auto path = dir.write("binary_name.mat", b.header() + b.matrix(kDouble, {1, 1},
                                                                       "x\x01\xff"
                                                                       "y",
                                                                       b.element(kMiDouble, "")));
  const InputError e = input_error_from([&] { check_mat_v5_structure(path); });
  CHECK(e.where().channel == "x\\x01\\xffy");
  CHECK_THAT(e.what(), Catch::Contains("channel 'x\\x01\\xffy': the real part"));
}

TEST_CASE("the header: v7.3 and level 4 are refused with how to save", "[mat_v5]") {
  const TempDir dir;
  const MatBytes b;
  // MATLAB's v7.3 file: the MAT header in an HDF5 user block.
  std::string v73 = b.header(
      "MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: Mon Jan  6 10:00:00 2025 "
      "HDF5 schema 1.00 .",
      0x0200);
  v73.resize(512, '\0');
  v73 += "\x89HDF\r\n\x1a\n";
  v73.resize(2048, '\0');
  const auto v73_path = dir.write("v73.mat", v73);
  const InputError e73 = input_error_from([&] { check_mat_v5_structure(v73_path); });
  CHECK(std::string(e73.what()) ==
        v73_path.string() +
            ": a MATLAB v7.3 MAT-file (HDF5-based); tailsim reads level-5 MAT-files (fix: save "
            "it from MATLAB with -v7 or -v6)");
  // Version 0x0200 alone is enough.
  CHECK_THAT(error_of(dir.write("v2.mat", b.header("MATLAB 5.0 MAT-file", 0x0200))),
             Catch::Contains("v7.3"));

  // Level 4: a 1 x 1 double named x, little-endian (MOPT 0000).
  const std::string level4 =
      b.u32(0) + b.u32(1) + b.u32(1) + b.u32(0) + b.u32(2) + "x\0"s + b.doubles({1.5});
  CHECK_THAT(error_of(dir.write("v4.mat", level4)),
             Catch::Contains("a MATLAB level-4 MAT-file; tailsim reads level-5 MAT-files"));
  // Big-endian level 4 (MOPT 1000).
  const MatBytes be(true);
  const std::string level4_be =
      be.u32(1000) + be.u32(1) + be.u32(1) + be.u32(0) + be.u32(2) + "x\0"s + be.doubles({1.5});
  CHECK_THAT(error_of(dir.write("v4be.mat", level4_be)), Catch::Contains("level-4"));

  CHECK(input_error_from([&] {
          check_mat_v5_structure(dir.write("t.mat", "t_s\n0\n"));
        }).problem() == "not a MATLAB .mat file");
  CHECK(input_error_from([&] { check_mat_v5_structure(dir.write("empty.mat", "")); }).problem() ==
        "not a MATLAB .mat file");
  CHECK_THAT(
      error_of(dir.write("v1.mat", b.header("MATLAB 5.0 MAT-file", 0x0101))),
      Catch::Contains("the MAT-file header gives version 0x0101; level-5 files have 0x0100"));
  // A header alone is a file without variables, which is consistent.
  CHECK(check_mat_v5_structure(dir.write("header.mat", b.header())).variables.empty());
}

// An miCOMPRESSED element around `inflated`, compressed with zlib.
std::string compressed(const MatBytes& b, const std::string& inflated) {
  uLongf n = compressBound(inflated.size());
  std::string z(n, '\0');
  REQUIRE(compress(reinterpret_cast<Bytef*>(z.data()), &n,
                   reinterpret_cast<const Bytef*>(inflated.data()), inflated.size()) == Z_OK);
  z.resize(n);
  return b.tag(kMiCompressed, static_cast<std::uint32_t>(z.size())) + z;
}

TEST_CASE("compressed elements are inflated and checked", "[mat_v5]") {
  const TempDir dir;
  const MatBytes b;
  const std::string x = b.double_matrix("x", 1, 3, {1.0, 2.0, 3.0});
  const auto good =
      dir.write("z.mat", b.header() + compressed(b, x) + b.double_matrix("y", 1, 1, {4}));
  const MatV5Structure s = check_mat_v5_structure(good);
  REQUIRE(s.variables.size() == 2);
  CHECK(s.variables[0].name == "x");
  CHECK(s.variables[0].compressed);
  CHECK(s.variables[0].dims == std::vector<std::uint64_t>{1, 3});
  CHECK(s.variables[1].name == "y");

  // The inflated array is checked like any other; offsets are in the inflated data.
  std::string lying = x;
  lying.replace(56 + 4, 4, b.u32(16));  // the real part: 16 of 24 bytes
  CHECK_THAT(error_of(dir.write("lying.mat", b.header() + compressed(b, lying))),
             Catch::Contains("the real part at byte 56 of the data inflated from byte 128 "
                             "holds 16 bytes"));
  // A stream that inflates to more than the array it holds, or to less.
  std::string more = x;
  more.replace(4, 4, b.u32(56 - 8));
  CHECK_THAT(error_of(dir.write("more.mat", b.header() + compressed(b, more + x))),
             Catch::Contains("inflates to more than the 56 bytes its array declares"));
  CHECK_THAT(error_of(dir.write("less.mat", b.header() + compressed(b, x.substr(0, 56)))),
             Catch::Contains("the real part at byte 56 of the data inflated from byte 128 runs "
                             "past the end of the inflated data"));
  // A stream cut short inside its element, and a corrupt one.
  std::string cut = compressed(b, x);
  cut.resize(cut.size() - 6);
  cut.replace(4, 4, b.u32(static_cast<std::uint32_t>(cut.size() - 8)));
  CHECK_THAT(error_of(dir.write("cut.mat", b.header() + cut)),
             Catch::Contains("its zlib stream does not end inside its"));
  std::string corrupt = compressed(b, x);
  corrupt.back() = static_cast<char>(corrupt.back() ^ 0x01);  // the Adler-32 check value
  CHECK_THAT(error_of(dir.write("corrupt.mat", b.header() + corrupt)),
             Catch::Contains("its zlib stream is corrupt (incorrect data check)"));
  CHECK_THAT(error_of(dir.write("junk.mat", b.header() + b.tag(kMiCompressed, 8) + "notzlib!")),
             Catch::Contains("its zlib stream is corrupt"));
  // Bytes after the stream inside the element.
  std::string trailing = compressed(b, x) + "trailing";
  trailing.replace(4, 4, b.u32(static_cast<std::uint32_t>(trailing.size() - 8)));
  CHECK_THAT(error_of(dir.write("trailing.mat", b.header() + trailing)),
             Catch::Contains("holds 8 bytes after the end of its zlib stream"));
  // The cap on what one variable may inflate to.
  MatV5Limits tight;
  tight.max_inflated_bytes = 64;
  CHECK_THAT(error_of(good, tight),
             Catch::Contains("declares an array of 80 bytes, more than the 64 bytes one "
                             "variable may inflate to"));
  // The inflated element must be a matrix.
  CHECK_THAT(error_of(dir.write("notmatrix.mat",
                                b.header() + compressed(b, b.element(kMiDouble, b.doubles({1}))))),
             Catch::Contains("inflates to miDOUBLE, expected one miMATRIX"));
}

TEST_CASE("matio's own files pass, compressed or not", "[mat_v5]") {
  const TempDir dir;
  for (const matio_compression compression : {MAT_COMPRESSION_NONE, MAT_COMPRESSION_ZLIB}) {
    INFO(compression);
    const auto path = dir.path() / "matio.mat";
    {
      mat_t* mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
      REQUIRE(mat != nullptr);
      std::vector<double> x(7 * 5);
      for (std::size_t k = 0; k < x.size(); ++k) x[k] = 0.5 * static_cast<double>(k);
      std::size_t dims[2] = {7, 5};
      matvar_t* v = Mat_VarCreate("fdata", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, x.data(), 0);
      Mat_VarWrite(mat, v, compression);
      Mat_VarFree(v);
      std::size_t empty_dims[2] = {0, 0};
      v = Mat_VarCreate("empty", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, empty_dims, nullptr, 0);
      Mat_VarWrite(mat, v, compression);
      Mat_VarFree(v);
      const char* names[2] = {"aircraft", "none"};
      std::size_t one[2] = {1, 1};
      v = Mat_VarCreateStruct("fds", 2, one, names, 2);
      // Text as MATLAB writes it, UTF-16 (matio's compressed miUTF8 is refused: see
      // sidpac_mat_reader_test).
      std::size_t text_dims[2] = {1, 10};
      std::vector<std::uint16_t> text{'T', 'w', 'i', 'n', ' ', 'O', 't', 't', 'e', 'r'};
      Mat_VarSetStructFieldByName(
          v, "aircraft", 0,
          Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, text_dims, text.data(), 0));
      Mat_VarWrite(mat, v, compression);
      Mat_VarFree(v);
      Mat_Close(mat);
    }
    const MatV5Structure s = check_mat_v5_structure(path);
    REQUIRE(s.variables.size() == 3);
    CHECK(s.variables[0].compressed == (compression == MAT_COMPRESSION_ZLIB));
    CHECK(s.variables[1].dims == std::vector<std::uint64_t>{0, 0});
    CHECK(s.variables[2].name == "fds");
  }
}

}  // namespace
}  // namespace tailsim::flight_data

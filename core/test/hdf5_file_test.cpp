#include "core/hdf5_file.h"
#include "core/hdf5_seal.h"
#include "tests/temp_dir.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
namespace h5 = tailsim::hdf5;
using Catch::Matchers::Contains;
using tailsim::InputError;
using tailsim::Publish;

namespace {

using tailsim::test::TempDir;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Output of a shell command, or nullopt-like empty string with ok=false if it cannot run.
struct Shell {
  bool ok = false;
  std::string out;
};
Shell run(const std::string& command) {
  Shell r;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.out.append(buffer, n);
  r.ok = ::pclose(pipe) == 0;
  return r;
}

// Everything written to stderr (fd 2) while `f` runs.
template <class F>
std::string stderr_of(const fs::path& scratch, F&& f) {
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int fd = ::open(scratch.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(fd, 2);
  ::close(fd);
  try {
    f();
  } catch (...) {}
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  return slurp(scratch);
}

const std::vector<double> kMatrix{1.0, 2.0, 3.0, 4.0, 5.0, 6.0};  // 2 x 3

void write_sample(const fs::path& file) {
  h5::write_file(file, Publish::replace, [](const h5::Group& root) {
    const h5::Group g = root.create_group("flight/maneuver_01");
    g.write_string_attribute("note", "\xce\xb1 = 5\xc2\xb0");  // "α = 5°" in UTF-8
    g.write_strings_attribute("channels", std::vector<std::string>{"alpha", "", "q"});
    g.write_double_attribute("rate", 1.0 / 3.0);
    g.write_doubles_attribute("limits", std::vector<double>{-0.0, 5e-324, 1e308});
    g.write_int_attribute("count", -9007199254740993);  // 2^53 + 1: not a double
    const std::size_t dims[] = {2, 3};
    const h5::Dataset m = g.write_dataset("matrix", dims, kMatrix);
    m.write_string_attribute("unit", "rad");
    g.write_array("time", std::vector<double>{0.0, 0.05, 0.1});
    root.create_group("b_second");
  });
}

}  // namespace

TEST_CASE("hdf5_file: groups, datasets and attributes round-trip", "[hdf5_file]") {
  const TempDir dir;
  const fs::path file = dir.path() / "sample.h5";
  write_sample(file);
  const h5::File f = h5::File::open(file);
  const h5::Group root = f.root();
  CHECK(root.children() == std::vector<std::string>{"b_second", "flight"});
  CHECK(root.exists("flight/maneuver_01/matrix"));
  CHECK_FALSE(root.exists("flight/nothing/matrix"));  // missing intermediate: false, not error
  CHECK_FALSE(root.exists(""));
  CHECK(root.is_group("flight/maneuver_01"));
  CHECK_FALSE(root.is_group("flight/maneuver_01/matrix"));
  const h5::Group g = root.open_group("flight/maneuver_01");
  CHECK(g.path() == "/flight/maneuver_01");
  CHECK(g.children() == std::vector<std::string>{"matrix", "time"});
  CHECK(g.read_string_attribute("note") == "\xce\xb1 = 5\xc2\xb0");
  CHECK(g.read_strings_attribute("channels") == std::vector<std::string>{"alpha", "", "q"});
  // IEEE doubles are stored as they are: equality, including -0.0's sign and a denormal.
  CHECK(g.read_double_attribute("rate") == 1.0 / 3.0);
  const std::vector<double> limits = g.read_doubles_attribute("limits");
  REQUIRE(limits.size() == 3);
  CHECK(std::signbit(limits[0]));
  CHECK(limits[1] == 5e-324);
  CHECK(limits[2] == 1e308);
  CHECK(g.read_int_attribute("count") == -9007199254740993);
  const h5::Dataset m = g.open_dataset("matrix");
  CHECK(m.dims() == std::vector<std::size_t>{2, 3});
  CHECK(m.read() == kMatrix);
  CHECK(m.read_string_attribute("unit") == "rad");
  CHECK(g.read_array("time") == std::vector<double>{0.0, 0.05, 0.1});
}

TEST_CASE("hdf5_file: attributes are listed, and edited in memory by updated_image",
          "[hdf5_file]") {
  const TempDir dir;
  const fs::path file = dir.path() / "sample.h5";
  write_sample(file);
  {
    const h5::File f = h5::File::open(file);
    const h5::Group g = f.root().open_group("flight/maneuver_01");
    CHECK(g.attribute_names() ==
          std::vector<std::string>{"channels", "count", "limits", "note", "rate"});
    CHECK(f.root().attribute_names().empty());
    CHECK_THROWS_AS(g.remove_attribute("note"), InputError);  // read-only file
  }
  const std::string before = slurp(file);
  const std::string after = h5::updated_image(file.string(), before, [](const h5::Group& root) {
    const h5::Group g = root.open_group("flight/maneuver_01");
    g.remove_attribute("note");
    g.write_string_attribute("note", "replaced");
    root.write_int_attribute("added", 7);
    CHECK_THROWS_WITH(g.remove_attribute("absent"), Contains("missing attribute 'absent'"));
  });
  CHECK(slurp(file) == before);  // the image was changed in memory only
  const fs::path edited = dir.path() / "edited.h5";
  std::ofstream(edited, std::ios::binary) << after;
  const h5::File f = h5::File::open(edited);  // sealed anew: the seal check passes
  CHECK(f.root().read_int_attribute("added") == 7);
  const h5::Group g = f.root().open_group("flight/maneuver_01");
  CHECK(g.read_string_attribute("note") == "replaced");
  CHECK(g.read_double_attribute("rate") == 1.0 / 3.0);  // the rest untouched
  CHECK(g.open_dataset("matrix").read() == kMatrix);
  CHECK_THROWS_WITH(h5::updated_image("x.h5", "not hdf5 at all", [](const h5::Group&) {}),
                    Contains("not an HDF5 file"));
}

TEST_CASE("hdf5_file: a sealed file that changed is refused before HDF5 reads it", "[hdf5_file]") {
  const TempDir dir;
  const fs::path file = dir.path() / "sample.h5";
  write_sample(file);
  const std::string bytes = slurp(file);
  REQUIRE(bytes.compare(0, 19, "tailsim-hdf5-seal 1") == 0);
  CHECK(tailsim::hdf5::check_seal(file) == tailsim::hdf5::Seal::intact);
  // Every truncation and a flipped bit anywhere after the block: an InputError naming the
  // file, never garbage values.
  const fs::path damaged = dir.path() / "damaged.h5";
  for (const std::size_t size : {std::size_t{0}, std::size_t{100}, std::size_t{512},
                                 std::size_t{600}, bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(damaged, std::ios::binary | std::ios::trunc) << bytes.substr(0, size);
    INFO("truncated to " << size);
    if (size < 19) {
      CHECK_THROWS_AS(h5::File::open(damaged), InputError);  // not sealed, not HDF5
    } else {
      CHECK_THROWS_WITH(h5::File::open(damaged), Contains("damaged.h5") && Contains("seal"));
    }
  }
  for (const std::size_t at : {std::size_t{520}, bytes.size() / 3, bytes.size() - 8}) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    std::ofstream(damaged, std::ios::binary | std::ios::trunc) << flipped;
    INFO("bit flipped at " << at);
    CHECK_THROWS_WITH(h5::File::open(damaged), Contains("does not match its tailsim seal"));
  }
  // Not a regular file: refused without reading (a FIFO would block a reader forever).
  CHECK_THROWS_WITH(h5::File::open(dir.path()), Contains("not a regular file"));
}

TEST_CASE("hdf5_file: a dataset declaring more values than the file holds is not allocated",
          "[hdf5_file]") {
  // Written by the C API (unsealed, as another tool would): contiguous datasets whose
  // storage is never allocated, so the file is a few KiB whatever the declared shape.
  const TempDir dir;
  const fs::path file = dir.path() / "huge.h5";
  {
    const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    for (const auto& [name, count] : {std::pair<const char*, hsize_t>{"big", hsize_t{1} << 27},
                                      std::pair<const char*, hsize_t>{"huge", 2147483708}}) {
      const hid_t space = H5Screate_simple(1, &count, nullptr);
      const hid_t d =
          H5Dcreate2(f, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      H5Dclose(d);
      H5Sclose(space);
    }
    const hsize_t three = 3;
    const hid_t space = H5Screate_simple(1, &three, nullptr);
    const hid_t d =
        H5Dcreate2(f, "small", H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double v[] = {1.0, 2.0, 3.0};
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v);
    H5Dclose(d);
    H5Sclose(space);
    H5Fclose(f);
  }
  REQUIRE(fs::file_size(file) < 100000);
  const h5::Group root = h5::File::open(file).root();  // unsealed: trial read in a child
  CHECK(root.read_array("small") == std::vector<double>{1.0, 2.0, 3.0});
  CHECK_THROWS_WITH(root.read_array("big"), Contains("/big") && Contains("the file's"));
  CHECK_THROWS_WITH(root.read_array("huge"),
                    Contains("2147483708") && Contains("more than the 268435456"));
}

TEST_CASE("hdf5_file: failures are InputErrors naming file and object", "[hdf5_file]") {
  const TempDir dir;
  const fs::path file = dir.path() / "sample.h5";
  write_sample(file);
  const h5::Group g = h5::File::open(file).root().open_group("flight/maneuver_01");
  CHECK_THROWS_WITH(g.open_dataset("beta"),
                    Contains("sample.h5") && Contains("/flight/maneuver_01/beta"));
  CHECK_THROWS_WITH(g.open_group("matrix"), Contains("not a group"));
  CHECK_THROWS_WITH(g.read_array("matrix"), Contains("1-D") && Contains("rank 2"));
  CHECK_THROWS_WITH(g.read_double_attribute("missing"),
                    Contains("sample.h5") && Contains("maneuver_01") && Contains("missing"));
  CHECK_THROWS_WITH(g.read_double_attribute("note"), Contains("'note' is not floating"));
  CHECK_THROWS_WITH(g.read_int_attribute("rate"), Contains("not an integer"));
  CHECK_THROWS_WITH(g.read_string_attribute("rate"), Contains("not a string"));
  CHECK_THROWS_WITH(g.read_string_attribute("channels"), Contains("3 strings"));
  CHECK_THROWS_WITH(g.read_double_attribute("limits"), Contains("wrong shape"));

  CHECK_THROWS_WITH(h5::File::open(dir.path() / "absent.h5"),
                    Contains("absent.h5") && Contains("not found"));
  const fs::path text = dir.path() / "text.h5";
  std::ofstream(text) << "not hdf5\n";
  CHECK_THROWS_WITH(h5::File::open(text), Contains("text.h5") && Contains("not an HDF5 file"));
}

TEST_CASE("hdf5_file: HDF5 prints nothing and its error handler is restored", "[hdf5_file]") {
  const TempDir dir;
  const fs::path file = dir.path() / "sample.h5";
  write_sample(file);
  H5E_auto2_t before = nullptr;
  void* before_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &before, &before_data);
  REQUIRE(before != nullptr);  // HDF5's default prints the error stack
  const std::string printed = stderr_of(dir.path() / "stderr.txt", [&] {
    const h5::Group g = h5::File::open(file).root();
    g.create_group("flight");  // exists: fails inside HDF5's link layer
  });
  CHECK(printed.empty());
  H5E_auto2_t after = nullptr;
  void* after_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &after, &after_data);
  CHECK(after == before);
  CHECK(after_data == before_data);
}

TEST_CASE("hdf5_file: a failed write leaves no file", "[hdf5_file]") {
  const TempDir dir;
  const fs::path file = dir.path() / "out.h5";
  CHECK_THROWS_AS(h5::write_file(file, Publish::replace,
                                 [](const h5::Group& root) {
                                   root.create_group("a");
                                   root.create_group("a");  // already exists
                                 }),
                  InputError);
  CHECK(fs::is_empty(dir.path()));
  write_sample(file);
  CHECK_THROWS_WITH(h5::write_file(file, Publish::no_clobber, [](const h5::Group&) {}),
                    Contains("already exists"));
  CHECK(h5::File::open(file).root().exists("flight/maneuver_01/matrix"));
}

TEST_CASE("hdf5_file: fixed-length strings written by other tools are read", "[hdf5_file]") {
  // h5py writes numpy bytes (fixed-length, null-padded) attributes; build one with the C API.
  const TempDir dir;
  const fs::path file = dir.path() / "fixed.h5";
  {
    const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 6);
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    const hsize_t n = 2;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t a = H5Acreate2(f, "names", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char data[] = "alpha\0beta\0\0";
    H5Awrite(a, type, data);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(f);
  }
  CHECK(h5::File::open(file).root().read_strings_attribute("names") ==
        std::vector<std::string>{"alpha", "beta"});
}

TEST_CASE("hdf5_file: h5dump shows strings as plain UTF-8 text", "[hdf5_file]") {
  const TempDir dir;
  const fs::path file = dir.path() / "sample.h5";
  write_sample(file);
  const Shell dump = run("h5dump -A '" + file.string() + "'");
  if (!dump.ok) {
    WARN("h5dump not available, skipping: " << dump.out);
    return;
  }
  CHECK_THAT(dump.out, Contains("STRSIZE H5T_VARIABLE") && Contains("CSET H5T_CSET_UTF8") &&
                           Contains("\"alpha\", \"\", \"q\"") && Contains("\"rad\"") &&
                           Contains("H5T_IEEE_F64LE") && Contains("H5T_STD_I64LE"));
}

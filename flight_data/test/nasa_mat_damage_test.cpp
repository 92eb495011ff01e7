// The real NASA Twin Otter .mat files (TAILSIM_NASA_DATA_DIR) damaged the ways a copy goes
// wrong: cut short at many offsets, a bit flipped in an element tag. Each must be an
// InputError naming the file, never a maneuver with shortened or garbage channels; the
// untouched files pass the structural check with the variables SIDPAC saved.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "flight_data/mat_v5_structure.h"
#include "flight_data/sidpac_mat_reader.h"
#include "tests/temp_dir.h"

namespace tailsim::flight_data {
namespace {

using tailsim::test::TempDir;

const std::filesystem::path kData = TAILSIM_NASA_DATA_DIR;

const char* const kStems[] = {
    "oe_lon_demo_data",   "totter_9752ed20_data",    "totter_demo_data", "totter_f1_014_data",
    "totter_f1_017_data", "totter_lon_020213f1_017", "totter_pred_data"};

std::string bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool same_channels(const Maneuver& a, const Maneuver& b) {
  if (a.channels().size() != b.channels().size()) return false;
  for (std::size_t i = 0; i < a.channels().size(); ++i) {
    const Channel& x = a.channels()[i];
    const Channel& y = b.channels()[i];
    if (x.name != y.name || x.unit.text != y.unit.text || x.si != y.si) return false;
  }
  return true;
}

const MatV5Variable& variable(const MatV5Structure& s, const std::string& name) {
  for (const MatV5Variable& v : s.variables)
    if (v.name == name) return v;
  throw std::runtime_error("no variable " + name);
}

// Where each variable ends: the next one's offset, or the file's end.
std::uint64_t end_of(const MatV5Structure& s, const MatV5Variable& v, std::uint64_t size) {
  for (const MatV5Variable& w : s.variables)
    if (w.offset > v.offset) return w.offset;
  return size;
}

TEST_CASE("the NASA .mat files pass the structural check as SIDPAC saved them", "[nasa]") {
  for (const char* stem : kStems) {
    INFO(stem);
    const MatV5Structure s = check_mat_v5_structure(kData / (std::string(stem) + ".mat"));
    CHECK_FALSE(s.big_endian);
    const MatV5Variable& t = variable(s, "t");
    const MatV5Variable& fdata = variable(s, "fdata");
    CHECK(t.array_class == 6);  // double
    CHECK(fdata.array_class == 6);
    REQUIRE(fdata.dims.size() == 2);
    CHECK(t.dims == std::vector<std::uint64_t>{fdata.dims[0], 1});
    CHECK(fdata.dims[1] >= 79);
    for (const MatV5Variable& v : s.variables) CHECK_FALSE(v.compressed);
  }
  const MatV5Structure f1 = check_mat_v5_structure(kData / "totter_f1_017_data.mat");
  CHECK(variable(f1, "fdata").dims == std::vector<std::uint64_t>{1001, 90});
  CHECK(variable(f1, "fds").array_class == 2);  // struct
}

// Cuts `stem` at each of `sizes`: an InputError naming the file, except a cut at a
// variable boundary after t and fdata, which is a complete file with fewer variables and
// must read the same channels.
void check_cuts(const std::string& stem, std::set<std::uint64_t> sizes) {
  INFO(stem);
  const auto whole = kData / (stem + ".mat");
  const std::string bytes = bytes_of(whole);
  const MatV5Structure s = check_mat_v5_structure(whole);
  const Maneuver complete = read_sidpac_mat(whole);
  const std::uint64_t needed = std::max(end_of(s, variable(s, "t"), bytes.size()),
                                        end_of(s, variable(s, "fdata"), bytes.size()));
  std::set<std::uint64_t> boundaries;
  for (const MatV5Variable& v : s.variables) boundaries.insert(v.offset);

  const TempDir dir;
  const auto cut = dir.path() / (stem + ".mat");
  std::size_t refused = 0, complete_reads = 0;
  for (const std::uint64_t size : sizes) {
    if (size >= bytes.size()) continue;
    dir.write(cut.filename().string(), std::string_view(bytes).substr(0, size));
    const bool readable = boundaries.count(size) != 0 && size >= needed;
    try {
      const Maneuver m = read_sidpac_mat(cut);
      if (!readable) FAIL_CHECK("cut at " << size << " of " << bytes.size() << " read");
      CHECK(same_channels(m, complete));
      ++complete_reads;
    } catch (const InputError& e) {
      if (readable) FAIL_CHECK("cut at variable boundary " << size << ": " << e.what());
      if (e.where().file != cut.string()) FAIL_CHECK("cut at " << size << ": " << e.what());
      ++refused;
    }
  }
  CHECK(refused + complete_reads == sizes.size() - (sizes.count(bytes.size()) ? 1 : 0));
}

TEST_CASE("a NASA .mat file cut short is refused", "[nasa]") {
  // The hostile-input campaign's case: 48 of 55 channels, qhat 5.25e-304 from sample 254.
  const auto f1 = kData / "totter_f1_017_data.mat";
  const TempDir dir;
  const auto cut = dir.path() / "t.mat";
  dir.write("t.mat", bytes_of(f1).substr(0, 1354000));
  try {
    read_sidpac_mat(cut);
    FAIL("the cut file read");
  } catch (const InputError& e) {
    CHECK(e.where().file == cut.string());
    CHECK(e.where().channel == "fdata");
    CHECK_THAT(e.problem(), Catch::Contains("the file ends inside the element at byte 783296: "
                                            "it declares 720776 bytes, the file holds 570696 bytes "
                                            "after its tag (the file is truncated)"));
  }

  for (const char* stem : kStems) {
    const std::uint64_t size = std::filesystem::file_size(kData / (std::string(stem) + ".mat"));
    const MatV5Structure s = check_mat_v5_structure(kData / (std::string(stem) + ".mat"));
    // Every variable boundary and the bytes around it, the header, and offsets spread
    // over the file (150 for the campaign's file, 30 for the others).
    std::set<std::uint64_t> sizes{0, 1, 64, 116, 127, 128, 129, 135, 136};
    for (const MatV5Variable& v : s.variables) {
      for (const std::uint64_t at : {v.offset - 8, v.offset - 1, v.offset, v.offset + 1,
                                     v.offset + 4, v.offset + 8, v.offset + 40}) {
        sizes.insert(at);
      }
    }
    const std::uint64_t spread = std::string(stem) == "totter_f1_017_data" ? 150 : 30;
    for (std::uint64_t k = 1; k < spread; ++k) sizes.insert(size * k / spread + k % 7);
    sizes.insert(size - 1);
    check_cuts(stem, sizes);
  }
}

TEST_CASE("a flipped bit in a NASA .mat element tag is refused", "[nasa]") {
  const auto f1 = kData / "totter_f1_017_data.mat";
  const std::string bytes = bytes_of(f1);
  const MatV5Structure s = check_mat_v5_structure(f1);
  // The tags of t and fdata, and the byte count of fdata's real part (1001 x 90 doubles:
  // 720720 bytes, after flags, dimensions and the 5-byte name).
  std::vector<std::uint64_t> bits;
  for (const char* name : {"t", "fdata"}) {
    for (std::uint64_t bit = 0; bit < 64; ++bit) bits.push_back(8 * variable(s, name).offset + bit);
  }
  const std::uint64_t real = variable(s, "fdata").offset + 8 + 16 + 16 + 16;
  std::uint32_t real_bytes = 0;
  std::memcpy(&real_bytes, bytes.data() + real + 4, 4);  // the file and this host: little-endian
  REQUIRE(real_bytes == 720720);
  for (std::uint64_t bit = 32; bit < 64; ++bit) bits.push_back(8 * real + bit);

  const TempDir dir;
  const auto flipped = dir.path() / "flipped.mat";
  for (const std::uint64_t bit : bits) {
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

}  // namespace
}  // namespace tailsim::flight_data

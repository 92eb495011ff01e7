#include "core/sha256.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "core/input_error.h"
#include "tests/temp_dir.h"

namespace {

using namespace tailsim;

// FIPS 180-2 Appendix B (B.1 "abc", B.2 the 448-bit message, B.3 one million 'a') and the
// well-known digest of the empty message (NIST CSRC SHA-256 examples).
constexpr const char* kAbc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
constexpr const char* k448 = "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1";
constexpr const char* kMillionA =
    "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0";
constexpr const char* kEmpty = "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855";
constexpr const char* k448Message = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";

TEST_CASE("SHA-256 of the FIPS 180 test messages") {
  CHECK(sha256_hex(std::string_view("abc")) == kAbc);
  CHECK(sha256_hex(std::string_view(k448Message)) == k448);
  CHECK(sha256_hex(std::string_view("")) == kEmpty);
  CHECK(sha256_hex(std::string(1000000, 'a')) == kMillionA);
}

TEST_CASE("SHA-256 of a file equals that of its bytes, across the 1 MiB block size") {
  const tailsim::test::TempDir dir;
  // One million 'a' spans no full block; 3 MiB + 5 spans several and a partial one.
  CHECK(sha256_file(dir.write("a.txt", std::string(1000000, 'a'))) == kMillionA);
  CHECK(sha256_file(dir.write("empty", "")) == kEmpty);
  std::string big((3 << 20) + 5, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>((i * 131) % 251);
  CHECK(sha256_file(dir.write("big", big)) == sha256_hex(big));
  CHECK_THROWS_AS(sha256_file(dir.path() / "absent"), tailsim::InputError);
}

TEST_CASE("is_sha256_hex accepts exactly 64 lower-case hex digits") {
  CHECK(is_sha256_hex(kAbc));
  CHECK_FALSE(is_sha256_hex(std::string(kAbc).substr(1)));
  std::string upper(kAbc);
  upper[0] = 'B';
  CHECK_FALSE(is_sha256_hex(upper));
}

}  // namespace

#include "core/quoted_text.h"

#include <catch2/catch.hpp>

#include <string>

namespace tailsim {
namespace {

using namespace std::string_literals;

TEST_CASE("printable text is quoted as it is", "[quoted_text]") {
  CHECK(quoted_text("alpha_deg") == "'alpha_deg'");
  CHECK(quoted_text("") == "''");
  CHECK(quoted_text("C:\\data\\f1.csv") == "'C:\\data\\f1.csv'");  // backslash kept
  // Well-formed UTF-8 stays: degree sign, Greek, CJK, an emoji (4 bytes).
  CHECK(quoted_text("\xC2\xB0 \xCE\xB1 \xE9\xA3\x9B \xF0\x9F\x9B\xA9") ==
        "'\xC2\xB0 \xCE\xB1 \xE9\xA3\x9B \xF0\x9F\x9B\xA9'");
  CHECK(is_printable_text("qbar_lbf/ft2"));
  CHECK(is_printable_text("\xCE\xB1_deg"));
}

TEST_CASE("binary bytes are escaped as hexadecimal", "[quoted_text]") {
  CHECK(quoted_text("a\0b"s) == "'a\\x00b'");
  CHECK(quoted_text("tab\there\r\n") == "'tab\\x09here\\x0d\\x0a'");
  CHECK(quoted_text("\x1b[31mred") == "'\\x1b[31mred'");  // no terminal escape gets through
  CHECK(quoted_text("\x7f") == "'\\x7f'");
  // Malformed UTF-8: a lone continuation byte, a truncated sequence, an overlong '/',
  // a surrogate (U+D800), a code point above U+10FFFF, bytes never used in UTF-8.
  CHECK(quoted_text("\x80") == "'\\x80'");
  CHECK(quoted_text("\xE2\x82") == "'\\xe2\\x82'");
  CHECK(quoted_text("\xC0\xAF") == "'\\xc0\\xaf'");
  CHECK(quoted_text("\xED\xA0\x80") == "'\\xed\\xa0\\x80'");
  CHECK(quoted_text("\xF4\x90\x80\x80") == "'\\xf4\\x90\\x80\\x80'");
  CHECK(quoted_text("\xFF\xFE") == "'\\xff\\xfe'");
  // Well formed but not for display: a C1 control, right-to-left override, BOM.
  CHECK(quoted_text("\xC2\x85") == "'\\xc2\\x85'");
  CHECK(quoted_text("ab\xE2\x80\xAE"
                    "cd") == "'ab\\xe2\\x80\\xaecd'");
  CHECK(quoted_text("\xEF\xBB\xBFt_s") == "'\\xef\\xbb\\xbft_s'");
  CHECK_FALSE(is_printable_text("a\0b"s));
  CHECK_FALSE(is_printable_text("\xE2\x82"));
  CHECK_FALSE(is_printable_text("x\n"));
}

TEST_CASE("quoted text is cut at about 60 characters", "[quoted_text]") {
  const std::string sixty(60, 'x');
  CHECK(quoted_text(sixty) == "'" + sixty + "'");
  CHECK(quoted_text(sixty + "y") == "'" + sixty + "...'");
  CHECK(quoted_text(std::string(100000, 'z')).size() == 60 + 3 + 2);
  // An escape counts four characters, so a binary blob is cut after 15 bytes.
  const std::string zeros(1000, '\0');
  std::string fifteen;
  for (int k = 0; k < 15; ++k) fifteen += "\\x00";
  CHECK(printable_text(zeros) == fifteen + "...");
  // Multi-byte characters count one each and are never split.
  std::string alphas;
  for (int k = 0; k < 61; ++k) alphas += "\xCE\xB1";
  CHECK(printable_text(alphas) == alphas.substr(0, 120) + "...");
  CHECK(printable_text("abcdef", 3) == "abc...");
}

}  // namespace
}  // namespace tailsim

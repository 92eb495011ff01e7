#include "core/byte_order_mark.h"

#include <catch2/catch.hpp>

#include <string>

namespace tailsim {
namespace {

using namespace std::string_literals;

TEST_CASE("a leading UTF-8 byte-order mark is dropped, nothing else", "[byte_order_mark]") {
  CHECK(without_utf8_bom("\xEF\xBB\xBFt_s,V_ft/s") == "t_s,V_ft/s");
  CHECK(without_utf8_bom("t_s,V_ft/s") == "t_s,V_ft/s");
  CHECK(without_utf8_bom("") == "");
  CHECK(without_utf8_bom("\xEF\xBB") == "\xEF\xBB");  // a part of a mark is text
  CHECK(without_utf8_bom("\xEF\xBB\xBF\xEF\xBB\xBFx") == "\xEF\xBB\xBFx");  // only one
  CHECK(without_utf8_bom("x\xEF\xBB\xBF") == "x\xEF\xBB\xBF");              // only at the start
}

TEST_CASE("UTF-16 and UTF-32 byte-order marks are recognised", "[byte_order_mark]") {
  CHECK(wide_encoding_by_bom("\xFF\xFEt\0"s) == "UTF-16");
  CHECK(wide_encoding_by_bom("\xFE\xFF\0t"s) == "UTF-16");
  CHECK(wide_encoding_by_bom("\xFF\xFE\0\0t\0\0\0"s) == "UTF-32");
  CHECK(wide_encoding_by_bom("\0\0\xFE\xFF\0\0\0t"s) == "UTF-32");
  CHECK(wide_encoding_by_bom("\xEF\xBB\xBFt").empty());
  CHECK(wide_encoding_by_bom("t_s").empty());
  CHECK(wide_encoding_by_bom("").empty());
}

}  // namespace
}  // namespace tailsim

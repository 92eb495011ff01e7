#include "database_builder/semantic_version.h"

#include <catch2/catch.hpp>

#include "core/input_error.h"

namespace {

using namespace tailsim::database_builder;

TEST_CASE("semantic versions X.Y.Z parse and order numerically") {
  const auto v = parse_semantic_version("1.10.0");
  REQUIRE(v);
  CHECK(v->major == 1);
  CHECK(v->minor == 10);
  CHECK(v->patch == 0);
  CHECK(v->to_string() == "1.10.0");
  CHECK(*parse_semantic_version("1.9.9") < *v);
  CHECK(*parse_semantic_version("0.0.0") < *parse_semantic_version("0.0.1"));
}

TEST_CASE("anything but X.Y.Z is refused") {
  for (const char* bad :
       {"", "1", "1.2", "1.2.3.4", "01.2.3", "1.02.3", "1.2.03", "v1.2.3", "1.2.3-rc1", "1.2.3 ",
        " 1.2.3", "1..3", "1.2.x", "99999999999.0.0", "../1.2.3", "1.2.3/x"}) {
    INFO(bad);
    CHECK_FALSE(parse_semantic_version(bad));
  }
  CHECK_THROWS_AS(require_semantic_version("1.2"), tailsim::InputError);
  CHECK(require_semantic_version("0.1.0").to_string() == "0.1.0");
}

}  // namespace

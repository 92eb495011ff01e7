// TomlReader's numbers: every one in its allowed range, nan and the infinities (valid
// TOML) never, booleans and strings not numbers, large integers read exactly enough to
// be refused by their range; each error naming the file, line, key and range.
#include <catch2/catch.hpp>

#include <limits>
#include <string>

#include "tests/temp_dir.h"
#include "workflows/range.h"
#include "workflows/test/config_error.h"
#include "workflows/toml_reader.h"

namespace {

using tailsim::test::TempDir;
using tailsim::workflows::Range;
using tailsim::workflows::TomlReader;
using tailsim::workflows::test::check_names;
using tailsim::workflows::test::check_range_error;
using tailsim::workflows::test::config_error;

constexpr Range kSpeed{10.0, 400.0, "kt"};

}  // namespace

TEST_CASE("a range states itself with its unit and holds no nan", "[toml]") {
  CHECK(kSpeed.text() == "10..400 kt");
  CHECK(Range{0.001, 1.0, ""}.text() == "0.001..1");
  CHECK(kSpeed.contains(10.0));
  CHECK(kSpeed.contains(400.0));
  CHECK_FALSE(kSpeed.contains(400.001));
  CHECK_FALSE(kSpeed.contains(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(Range{-1e308, 1e308, ""}.contains(std::numeric_limits<double>::infinity()));
}

TEST_CASE("number_in reads integers and floats inside the range", "[toml]") {
  const TempDir dir;
  const TomlReader r(dir.write("ok.toml", "a = 100\nb = 250.5\n"), "docs/x.md");
  const toml::table t = r.parse();
  CHECK(r.need_in(t, "a", kSpeed) == 100.0);
  CHECK(r.number_in(t, "b", kSpeed) == 250.5);
  CHECK_FALSE(r.number_in(t, "c", kSpeed).has_value());
}

TEST_CASE("number_in refuses what is not a number in the range, naming file, line and key",
          "[toml]") {
  const TempDir dir;
  const auto file = dir.write("bad.toml",
                              "low = 9.99\nhigh = 1e9\nneg = -100\nnan_ = nan\ninf_ = inf\n"
                              "minf = -inf\nhuge = 9223372036854775807\nflag = true\n"
                              "word = \"100\"\n[t]\n");
  const TomlReader r(file, "docs/x.md");
  const toml::table t = r.parse();
  for (const char* key : {"low", "high", "neg", "nan_", "inf_", "minf", "huge"}) {
    const auto e = config_error([&] { r.number_in(t, key, kSpeed); });
    check_range_error(e, file, key, "10..400 kt");
    CHECK(e.fix().find("docs/x.md") != std::string::npos);
  }
  CHECK(config_error([&] { r.number_in(t, "nan_", kSpeed); }).problem() ==
        "nan_ = nan is outside the allowed range 10..400 kt");
  for (const char* key : {"flag", "word", "t"}) {
    const auto e = config_error([&] { r.number_in(t, key, kSpeed); });
    check_names(e, file, key);
    CHECK(e.problem() == std::string(key) + " is not a number");
  }
  const auto missing = config_error([&] { r.need_in(t, "absent", kSpeed); });
  check_names(missing, file, "absent");
  CHECK(missing.fix().find("10..400 kt") != std::string::npos);
}

TEST_CASE("value_in checks array elements and inline-table values by the key it is given",
          "[toml]") {
  const TempDir dir;
  const auto file = dir.write("list.toml", "v = [100, -inf]\nm = { x = 0.5 }\n");
  const TomlReader r(file, "docs/x.md");
  const toml::table t = r.parse();
  const toml::array& v = *t["v"].as_array();
  CHECK(r.value_in(*v.get(0), "v", kSpeed) == 100.0);
  check_range_error(config_error([&] { r.value_in(*v.get(1), "v", kSpeed); }), file, "v",
                    "10..400 kt");
  const auto x = config_error([&] { r.value_in(*t["m"]["x"].node(), "x", kSpeed); });
  check_range_error(x, file, "x", "10..400 kt");
  CHECK(x.where().line == 2u);
}

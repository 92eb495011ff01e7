// Sim case files: the hostile values that once ran away (duration_s = 1e9: gigabytes, then
// a bare std::bad_alloc), failed naming no file or key (kcas = 1e9) or ran (an elevator of
// -1e9 deg) are InputErrors naming the file, line and key; so are nan and inf, in TOML
// and in JSON (no line there). The example case of docs/simulator.md reads.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/units.h"
#include "tests/temp_dir.h"
#include "workflows/sim_case.h"
#include "workflows/test/config_error.h"

namespace {

namespace fs = std::filesystem;
using tailsim::test::TempDir;
using tailsim::workflows::read_sim_case;
using tailsim::workflows::test::check_names;
using tailsim::workflows::test::check_range_error;
using tailsim::workflows::test::config_error;

const char* kCase = R"(duration_s = 6.0
[trim]
kcas = 100.0
alt_ft = 7000.0
[inputs]
elevator_deg = [[0.0, 0.0], [1.0, 0.0], [1.5, -2.0], [2.0, 2.0], [2.5, 0.0]]
)";

// kCase with `from` replaced by `to`, written to `name` in `dir`.
fs::path case_with(const TempDir& dir, const std::string& from, const std::string& to,
                   const std::string& name = "case.toml") {
  std::string text = kCase;
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return dir.write(name, text);
}

// The first ```toml block after `heading` in a docs page.
std::string docs_example(const fs::path& page, const std::string& heading) {
  std::ifstream in(page);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const auto section = text.find(heading);
  REQUIRE(section != std::string::npos);
  const auto begin = text.find("```toml\n", section);
  REQUIRE(begin != std::string::npos);
  const auto end = text.find("```", begin + 8);
  return text.substr(begin + 8, end - begin - 8);
}

}  // namespace

TEST_CASE("the docs' example case reads", "[sim_case]") {
  const TempDir dir;
  const auto f = dir.write(
      "docs.toml",
      docs_example(fs::path(TAILSIM_SOURCE_DIR) / "docs" / "simulator.md", "## Case files"));
  const auto c = read_sim_case(f.string());
  CHECK(c.duration == 6.0);
  CHECK(c.output_rate_hz == 50.0);
  CHECK(c.pitch.times.size() == 5);
}

TEST_CASE("a runaway run length is an error naming the key, before any memory goes", "[sim_case]") {
  const TempDir dir;
  SECTION("duration_s = 1e9") {
    const auto f = case_with(dir, "duration_s = 6.0", "duration_s = 1e9");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "duration_s",
                      "0.01..3600 s");
  }
  SECTION("each in range, together too many samples") {
    const auto f = case_with(dir, "duration_s = 6.0", "duration_s = 3600\noutput_rate_hz = 1000");
    const auto e = config_error([&] { read_sim_case(f.string()); });
    check_names(e, f, "duration_s");
    CHECK(e.problem() ==
          "duration_s 3600 at output_rate_hz 1000 makes 3600001 output samples, more than the "
          "360001 allowed");
  }
  SECTION("an hour at 100 Hz is allowed") {
    const auto f = case_with(dir, "duration_s = 6.0", "duration_s = 3600\noutput_rate_hz = 100");
    CHECK(read_sim_case(f.string()).duration == 3600.0);
  }
  SECTION("duration_s = nan") {
    const auto f = case_with(dir, "duration_s = 6.0", "duration_s = nan");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "duration_s",
                      "0.01..3600 s");
  }
}

TEST_CASE("trim and input values outside their ranges name the key", "[sim_case]") {
  const TempDir dir;
  SECTION("kcas = 1e9 (once an error without file or key)") {
    const auto f = case_with(dir, "kcas = 100.0", "kcas = 1e9");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "kcas", "10..400 kt");
  }
  SECTION("ktas = -inf") {
    const auto f = case_with(dir, "kcas = 100.0", "ktas = -inf");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "ktas", "10..400 kt");
  }
  SECTION("alt_ft = 1e6") {
    const auto f = case_with(dir, "alt_ft = 7000.0", "alt_ft = 1e6");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "alt_ft",
                      "-5000..49000 ft");
  }
  SECTION("weight_lb = 0") {
    const auto f = case_with(dir, "alt_ft = 7000.0", "alt_ft = 7000.0\nweight_lb = 0");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "weight_lb",
                      "1..330000 lb");
  }
  SECTION("an elevator of -1e9 deg (once run)") {
    const auto f = case_with(dir, "[1.5, -2.0]", "[1.5, -1e9]");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "elevator_deg",
                      "-60..60 deg");
  }
  SECTION("a table time of nan") {
    const auto f = case_with(dir, "[2.5, 0.0]", "[nan, 0.0]");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "elevator_deg time",
                      "0..3600 s");
  }
  SECTION("a stick force of inf") {
    const auto f = case_with(dir, "elevator_deg = [[0.0, 0.0], [1.0, 0.0], [1.5, -2.0]",
                             "stick_force_lbf = [[0.0, 0.0], [1.0, 0.0], [1.5, inf]");
    check_range_error(config_error([&] { read_sim_case(f.string()); }), f, "stick_force_lbf",
                      "-300..300 lbf");
  }
  SECTION("a boolean airspeed") {
    const auto f = case_with(dir, "kcas = 100.0", "kcas = true");
    const auto e = config_error([&] { read_sim_case(f.string()); });
    check_names(e, f, "kcas");
    CHECK(e.problem() == "kcas is not a number");
  }
  SECTION("an unknown ice state") {
    const auto f = case_with(dir, "alt_ft = 7000.0", "alt_ft = 7000.0\nice = \"slush\"");
    check_names(config_error([&] { read_sim_case(f.string()); }), f, "ice");
  }
}

TEST_CASE("JSON case files get the same ranges", "[sim_case]") {
  const TempDir dir;
  const auto f =
      dir.write("case.json", R"({"duration_s": 1e9, "trim": {"kcas": 100, "alt_ft": 7000}})");
  const auto e = config_error([&] { read_sim_case(f.string()); });
  check_names(e, f, "duration_s", false);
  CHECK(std::string(e.what()).find("allowed range 0.01..3600 s") != std::string::npos);
  const auto g = dir.write("elevator.json",
                           R"({"duration_s": 1, "trim": {"kcas": 100, "alt_ft": 7000},
          "inputs": {"elevator_deg": [[0, 0], [1, -1e9]]}})");
  check_names(config_error([&] { read_sim_case(g.string()); }), g, "elevator_deg", false);
}

// Model files (tailsim estimate --model SPEC): the stepwise thresholds and knots in their
// allowed ranges (nan and inf never), each error naming the file, line and key; the
// example of docs/estimation.md reads.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/temp_dir.h"
#include "workflows/equation_error_model.h"
#include "workflows/test/config_error.h"

namespace {

namespace fs = std::filesystem;
using tailsim::test::TempDir;
using tailsim::workflows::read_model_file;
using tailsim::workflows::test::check_names;
using tailsim::workflows::test::check_range_error;
using tailsim::workflows::test::config_error;

const char* kEquation = "[equations.Cn]\nterms = [\"beta\", \"bias\"]\n";

}  // namespace

TEST_CASE("the docs' example model file reads", "[model_file]") {
  std::ifstream in(fs::path(TAILSIM_SOURCE_DIR) / "docs" / "estimation.md");
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const auto begin = text.find("```toml\n[swr]");
  REQUIRE(begin != std::string::npos);
  const auto end = text.find("```", begin + 8);
  const TempDir dir;
  const auto m =
      read_model_file(dir.write("spec.toml", text.substr(begin + 8, end - begin - 8)).string());
  CHECK(m.swr.f_in == 20.0);
  CHECK(m.knots_deg == std::vector<double>{0.3, 1.0});
  CHECK(m.equations.size() == 1);
}

TEST_CASE("model-file numbers outside their ranges name the key", "[model_file]") {
  const TempDir dir;
  const auto spec = [&](const std::string& swr) {
    return dir.write("spec.toml", "[swr]\n" + swr + "\n" + kEquation);
  };
  const auto f = spec("f_in = nan");
  check_range_error(config_error([&] { read_model_file(f.string()); }), f, "f_in", "0.1..1000");
  const auto g = spec("f_out = -inf");
  check_range_error(config_error([&] { read_model_file(g.string()); }), g, "f_out", "0.1..1000");
  const auto k = spec("knots_deg = [0.0, 1e9]");
  check_range_error(config_error([&] { read_model_file(k.string()); }), k, "knots_deg",
                    "-30..90 deg");
  const auto twice = spec("knots_deg = [2.0, 2.0]");
  check_names(config_error([&] { read_model_file(twice.string()); }), twice, "knots_deg");
  const auto order = spec("f_in = 4\nf_out = 10");
  check_names(config_error([&] { read_model_file(order.string()); }), order, "swr");
}

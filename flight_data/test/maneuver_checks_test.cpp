#include "flight_data/maneuver_checks.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "flight_data/csv_reader.h"
#include "flight_data/test/test_support.h"

namespace tailsim::flight_data {
namespace {

using test::input_error_from;
using test::kRequiredHeader;
using test::required_rows;
using test::TempDir;

// Rows of the required channels, one per time in `times`.
std::string rows_at(std::initializer_list<const char*> times) {
  std::string rows;
  for (const char* t : times) {
    rows += std::string(t) + ",100,2,1,0.5,-0.5,0.25,10,3,0.01,0.02,-1,-1.5,0.75,0.1\n";
  }
  return rows;
}

Maneuver in_memory(std::vector<double> t, std::vector<double> alpha) {
  const units::Unit s = units::parse("s"), deg = units::parse("deg");
  Metadata md;
  md.source_file = "memory.mat";
  md.maneuver_id = "memory";
  return Maneuver(md, {{"t", s, std::move(t)}, {"alpha", deg, std::move(alpha)}});
}

TEST_CASE("the default required channels are the states and controls of both axes", "[checks]") {
  CHECK(default_required_channels() ==
        std::vector<std::string>{"t", "V", "alpha", "beta", "p", "q", "r", "phi", "theta", "ax",
                                 "ay", "az", "elevator", "aileron", "rudder"});
}

TEST_CASE("a missing required channel names the channel and what the file has", "[checks]") {
  const TempDir dir;
  const auto path = dir.write("lon.csv", "t_s,V_ft/s,alpha_deg\n0,100,1\n0.02,100,1\n");
  const InputError e = input_error_from([&] { read_csv(path); });
  CHECK(e.where().file == path.string());
  CHECK(e.where().channel == "beta");
  CHECK(e.problem() ==
        "required channel 'beta' (sideslip angle) is missing; the file has: t, V, alpha");

  CheckOptions lon;
  lon.required_channels = {"t", "V", "alpha"};
  CHECK(read_csv(path, lon).samples() == 2);
  lon.required_channels.push_back("q");
  CHECK(input_error_from([&] { read_csv(path, lon); }).where().channel == "q");
}

TEST_CASE("NaN and Inf are located by line and column in text, by sample in binary", "[checks]") {
  const TempDir dir;
  const auto path = dir.write("nan.csv", std::string(kRequiredHeader) + required_rows(3) +
                                             "0.06,100,2,1,0.5,inf,0.25,10,3,0.01,0.02,-1,"
                                             "-1.5,0.75,0.1\n");
  const InputError e = input_error_from([&] { read_csv(path); });
  CHECK(e.where().file == path.string());
  CHECK(e.where().line == 5u);
  CHECK(e.where().column == 6u);
  CHECK(e.where().channel == "q");
  CHECK(e.problem() == "value is infinite");

  const Maneuver m = in_memory({0, 1, 2}, {0, std::nan(""), 0});
  const InputError b = input_error_from([&] { check_maneuver(m, {{}, 0.01}, {"memory.mat", {}}); });
  CHECK(b.where().file == "memory.mat");
  CHECK(b.where().channel == "alpha");
  CHECK(b.where().sample == 1u);
  CHECK(!b.where().line);
  CHECK(b.problem() == "value is NaN");
}

TEST_CASE("time must increase strictly", "[checks]") {
  const TempDir dir;
  const auto repeated =
      dir.write("rep.csv", std::string(kRequiredHeader) + rows_at({"0", "0.02", "0.02"}));
  const InputError e = input_error_from([&] { read_csv(repeated); });
  CHECK(e.where().line == 4u);
  CHECK(e.where().channel == "t");
  CHECK(e.problem() == "time 0.02 s does not increase (previous sample 0.02 s)");

  const auto backwards =
      dir.write("back.csv", std::string(kRequiredHeader) + rows_at({"0", "0.04", "0.02"}));
  CHECK(input_error_from([&] { read_csv(backwards); }).where().line == 4u);
}

TEST_CASE("irregular sampling beyond the tolerance names the line and the interval", "[checks]") {
  const TempDir dir;
  // A dropped sample: one step of 0.04 s among steps of 0.02 s.
  const auto gap = dir.write(
      "gap.csv", std::string(kRequiredHeader) + rows_at({"0", "0.02", "0.04", "0.08", "0.1"}));
  const InputError e = input_error_from([&] { read_csv(gap); });
  CHECK(e.where().file == gap.string());
  CHECK(e.where().line == 5u);
  CHECK(e.where().channel == "t");
  CHECK_THAT(e.problem(), Catch::Matchers::Contains("interval 0.04 s"));
  CHECK_THAT(e.problem(), Catch::Matchers::Contains("median 0.02 s"));

  // 1.5 % jitter on one step fails the default 1 % and passes a 2 % tolerance.
  const auto jitter = dir.write(
      "jit.csv", std::string(kRequiredHeader) + rows_at({"0", "0.02", "0.0403", "0.06", "0.08"}));
  CHECK(input_error_from([&] { read_csv(jitter); }).where().line == 4u);
  CheckOptions loose;
  loose.sampling_tolerance = 0.02;
  CHECK(read_csv(jitter, loose).samples() == 5);
}

TEST_CASE("a clean maneuver passes every check", "[checks]") {
  const Maneuver m = in_memory({0, 0.5, 1.0}, {0, 0.1, 0.2});
  CheckOptions options;
  options.required_channels = {"t", "alpha"};
  CHECK_NOTHROW(check_maneuver(m, options, {"memory.mat", {}}));
}

}  // namespace
}  // namespace tailsim::flight_data

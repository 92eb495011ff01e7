// `tailsim vn` on the reference database: the contract's JSON keys, the edge units (KCAS, deg)
// against the library called in SI, the plot, and bad usage / bad input exit codes.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/units.h"
#include "aircraft/twin_otter.h"
#include "simulator/vn_diagram.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

using namespace tailsim;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;
using Json = nlohmann::json;

TEST_CASE("tailsim vn --json: contract keys, values equal the library's", "[cli_vn]") {
  const TempDir dir;
  const auto svg = dir.path() / "vn.svg";
  const auto r = run_tailsim(std::string("vn --db reference --flap-deg 20 --ct 0.07 --ice iced "
                                         "--kcas-min 70 --kcas-max 130 --kcas-count 3 --json "
                                         "--plot '")
                                 .append(svg.string())
                                 .append("'"));
  INFO(r.err << r.out);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j["points"].size() == 3);
  CHECK(std::filesystem::file_size(svg) > 1000);
  simulator::VnOptions o;
  o.mass = aircraft::twin_otter().mass_at(10000.0);
  o.ice = IceState::iced;
  o.altitude = 7000.0 * units::kFoot;
  const AeroDatabase db = synthetic::reference_twin_otter();
  for (int k = 0; k < 3; ++k) {
    const Json& p = j["points"][k];
    for (const char* key : {"kcas", "nz_tail_stall", "nz_hinge_break"}) CHECK(p.contains(key));
    CHECK(p["kcas"].get<double>() == Approx(70.0 + 30.0 * k).epsilon(1e-12));
    const simulator::VnPoint lib =
        simulator::vn_point(db,
                            {.flap = 20.0 * units::kDegree,
                             .thrust_coefficient = 0.07,
                             .calibrated_airspeed = (70.0 + 30.0 * k) * units::kKnot},
                            o);
    // Same computation, printed with 17 digits: equal to rounding of the unit conversions.
    CHECK(p["nz_tail_stall"].get<double>() == Approx(lib.stall.nz).epsilon(1e-12));
    CHECK(p["nz_hinge_break"].get<double>() == Approx(lib.hinge_break.nz).epsilon(1e-12));
    CHECK(p["tail_stall"]["status"] == simulator::to_string(lib.stall.status));
    CHECK(p["tail_stall"]["pitch_rate_deg_s"].get<double>() ==
          Approx(lib.stall.pitch_rate / units::kDegree).epsilon(1e-12));
  }
}

TEST_CASE("tailsim vn: table, bad usage and bad input", "[cli_vn]") {
  const auto table = run_tailsim("vn --db reference --flap-deg 0 --ct 0 --kcas-count 2");
  INFO(table.err << table.out);
  CHECK(table.exit_code == 0);
  CHECK(table.out.find("tail stall") != std::string::npos);
  CHECK(run_tailsim("vn --db reference --ct 0").exit_code == 2);  // --flap-deg missing
  CHECK(run_tailsim("vn --db reference --flap-deg 0 --ct 0 --ice wet").exit_code == 2);
  CHECK(run_tailsim("vn --db reference --flap-deg 0 --ct 0 --kcas-min -5").exit_code == 1);
  CHECK(run_tailsim("vn --db /nonexistent.h5 --flap-deg 0 --ct 0").exit_code == 1);
}

// `tailsim trim` and `tailsim linear` on a database file made from the linear fixture
// (simulator/linear_database.h): the JSON keys of cli-contract.md, the edge units (KCAS,
// ft, deg, lbf) against the library called in SI, no-trim exit codes and bad usage.
#include <algorithm>
#include <vector>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "core/aero_database.h"
#include "core/units.h"
#include "simulator/linear_database.h"
#include "simulator/linearization.h"
#include "simulator/trim.h"
#include "aircraft/twin_otter.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

using namespace tailsim;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;
using Json = nlohmann::json;

namespace {

// The fixture database as a file; returns the --db argument (quoted path).
std::string database_file(const TempDir& dir, AeroDatabase* db = nullptr) {
  const AeroDatabase d = simulator::make_linear_database(simulator::uiuc_twin_otter_linear());
  const auto path = dir.path() / "linear.h5";
  write_aero_database(path, d, Publish::replace);
  if (db != nullptr) *db = d;
  return std::string("--db '").append(path.string()).append("'");
}

simulator::TrimResult library_trim(const AeroDatabase& db, double kcas, double alt_ft,
                                   double bank_deg = 0.0) {
  simulator::AircraftSetup s;
  s.mass = aircraft::twin_otter().mass_at(10000.0);
  simulator::TrimRequest r;
  r.airspeed = kcas * units::kKnot;
  r.calibrated = true;
  r.altitude = alt_ft * units::kFoot;
  r.bank = bank_deg * units::kDegree;
  return simulator::trim(db, s, r);
}

}  // namespace

TEST_CASE("tailsim trim --json: contract keys and edge units", "[cli_trim]") {
  const TempDir dir;
  AeroDatabase db = simulator::make_linear_database(simulator::uiuc_twin_otter_linear());
  const std::string arg = database_file(dir, &db);
  const auto r = run_tailsim("trim " + arg + " --kcas 100 --alt-ft 7000 --flap-deg 0 --json");
  INFO(r.err << r.out);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  for (const char* key : {"converged", "alpha_deg", "elevator_deg", "theta_deg", "gamma_deg", "ct",
                          "alpha_tail_deg", "max_residual", "status"})
    CHECK(j.contains(key));
  CHECK(j["converged"] == true);
  CHECK(j["status"] == "converged");
  CHECK(j["max_residual"].get<double>() < 1e-10);
  CHECK(j["gamma_deg"].get<double>() == 0.0);
  // The same trim through the library in SI: the CLI only converts units (the file holds
  // the tables bit for bit, so the numbers agree to rounding of the deg conversion).
  const simulator::TrimResult t = library_trim(db, 100.0, 7000.0);
  CHECK(j["alpha_deg"].get<double>() == Approx(units::rad_to_deg(t.alpha)).epsilon(1e-12));
  CHECK(j["elevator_deg"].get<double>() == Approx(units::rad_to_deg(t.elevator)).epsilon(1e-12));
  CHECK(j["ct"].get<double>() == Approx(t.thrust_coefficient).epsilon(1e-12));
  CHECK(j["theta_deg"].get<double>() == Approx(j["alpha_deg"].get<double>()).epsilon(1e-12));
  CHECK(j["alpha_tail_deg"].get<double>() ==
        Approx(units::rad_to_deg(t.alpha_tail)).epsilon(1e-12));

  // CT fixed, gamma free: the CT of the level trim gives gamma = 0 back.
  const auto c = run_tailsim("trim " + arg + " --kcas 100 --alt-ft 7000 --flap-deg 0 --ct " +
                             std::to_string(t.thrust_coefficient) + " --json");
  REQUIRE(c.exit_code == 0);
  // std::to_string keeps 6 decimals of CT: gamma moves by dCT qS / W ~ 5e-7 x 1.1 rad.
  CHECK(std::abs(Json::parse(c.out)["gamma_deg"].get<double>()) < 1e-3);

  // A coordinated turn: n = 1/cos(bank).
  const auto b =
      run_tailsim("trim " + arg + " --kcas 100 --alt-ft 7000 --flap-deg 0 --bank-deg 30 --json");
  REQUIRE(b.exit_code == 0);
  CHECK(Json::parse(b.out)["load_factor"].get<double>() ==
        Approx(1.0 / std::cos(30.0 * units::kDegree)).epsilon(1e-9));

  // Text output.
  const auto text = run_tailsim("trim " + arg + " --kcas 100 --alt-ft 7000 --flap-deg 0");
  CHECK(text.exit_code == 0);
  INFO(text.out);
  CHECK(text.out.find("trim: converged") != std::string::npos);
}

TEST_CASE("tailsim trim: no trim exits 1 with the reason", "[cli_trim]") {
  const TempDir dir;
  const std::string arg = database_file(dir);
  // 40 KCAS needs more nose-up elevator than the -26.6-deg stop gives (trim_test).
  const auto r = run_tailsim("trim " + arg + " --kcas 40 --alt-ft 7000 --flap-deg 0 --json");
  CHECK(r.exit_code == 1);
  const Json j = Json::parse(r.out);
  CHECK(j["converged"] == false);
  CHECK(j["status"] == "elevator_limit");
  CHECK(j["alpha_deg"].is_null());  // no numbers for a point that is not a trim
  CHECK(r.err.find("elevator limit -26.6 deg reached") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  // Without --json the reason is said once, on stderr, not also on stdout.
  const auto text = run_tailsim("trim " + arg + " --kcas 40 --alt-ft 7000 --flap-deg 0");
  CHECK(text.exit_code == 1);
  CHECK(text.out.find("elevator limit") == std::string::npos);
  CHECK(text.err.find("elevator limit -26.6 deg reached") != std::string::npos);
}

TEST_CASE("tailsim trim and linear: bad usage and bad input", "[cli_trim]") {
  const TempDir dir;
  const std::string arg = database_file(dir);
  const std::string point = " --kcas 100 --alt-ft 7000 --flap-deg 0";
  CHECK(run_tailsim("trim " + arg + point + " --ct 0.1 --gamma-deg 2").exit_code == 2);
  CHECK(run_tailsim("trim " + arg + point + " --bank-deg 10 --pitch-rate-deg-s 3").exit_code == 2);
  CHECK(run_tailsim("trim --kcas 100 --alt-ft 7000 --flap-deg 0").exit_code == 2);
  CHECK(run_tailsim("trim " + arg + point + " --ice frosty").exit_code == 2);
  CHECK(run_tailsim("linear " + arg + point).exit_code == 2);  // --ct is required
  const auto missing = run_tailsim("trim --db '" + (dir.path() / "none.h5").string() + "'" + point);
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("no such database file") != std::string::npos);
  CHECK(run_tailsim("trim " + arg + point + " --weight-lb -5").exit_code == 1);
  CHECK(run_tailsim("trim " + arg + " --kcas -3 --alt-ft 7000 --flap-deg 0").exit_code == 1);
}

TEST_CASE("tailsim linear --json: short period and eigenvalues", "[cli_trim]") {
  const TempDir dir;
  AeroDatabase db = simulator::make_linear_database(simulator::uiuc_twin_otter_linear());
  const std::string arg = database_file(dir, &db);
  const auto r =
      run_tailsim("linear " + arg + " --kcas 100 --alt-ft 7000 --flap-deg 0 --ct 0.05 --json");
  INFO(r.err << r.out);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j.contains("short_period"));
  const double wn = j["short_period"]["wn_rad_s"].get<double>();
  const double zeta = j["short_period"]["zeta"].get<double>();
  REQUIRE(j["eigenvalues"].is_array());
  CHECK(j["eigenvalues"].size() == 9u);
  for (const Json& e : j["eigenvalues"]) CHECK(e.size() == 2u);
  // The two-state model against the linearised simulator's short-period pair: 2 % (the
  // bar of linearization_test; measured 1.3 % at 107 KTAS).
  const double wn_lin = j["short_period_linearized"]["wn_rad_s"].get<double>();
  CHECK(wn == Approx(wn_lin).epsilon(0.02));
  CHECK(zeta == Approx(j["short_period_linearized"]["zeta"].get<double>()).epsilon(0.02));
  // An eigenvalue of the list is the short-period pair (|lambda| = wn_lin).
  bool found = false;
  for (const Json& e : j["eigenvalues"])
    found = found ||
            std::abs(std::hypot(e[0].get<double>(), e[1].get<double>()) - wn_lin) < 1e-9 * wn_lin;
  CHECK(found);
  // The modes are named (simulator/flight_modes_test.cpp pins the naming); the short period
  // among them is the linearised pair, and a real root has no period.
  std::vector<std::string> names;
  for (const Json& m : j["modes"]) {
    names.push_back(m["name"].get<std::string>());
    if (m["name"] == "short period")
      CHECK(m["wn_rad_s"].get<double>() == Approx(wn_lin).epsilon(1e-12));
    if (m["name"] == "roll") CHECK(m["period_s"].is_null());
  }
  for (const char* name : {"short period", "phugoid", "Dutch roll", "roll", "spiral"})
    CHECK(std::count(names.begin(), names.end(), name) == 1);
  // A trailing-edge-down step pitches the nose down.
  CHECK(j["short_period"]["step_elevator_1deg"]["alpha_ss_deg"].get<double>() < 0.0);
  // The step comparison block: the library's compare_step_response at the same trim (same
  // computation; 17-digit JSON), and the two-state peak equals the short_period block's.
  const Json& step = j["step_response"];
  for (const char* model : {"two_state", "linearized", "nonlinear"})
    for (const char* key : {"alpha_peak_deg", "alpha_peak_time_s", "q_peak_deg_s", "q_peak_time_s",
                            "alpha_tail_peak_deg", "alpha_tail_peak_time_s"})
      CHECK(step[model].contains(key));
  CHECK(
      step["two_state"]["q_peak_deg_s"].get<double>() ==
      Approx(j["short_period"]["step_elevator_1deg"]["q_peak_deg_s"].get<double>()).epsilon(1e-12));
  // Linearised vs nonlinear q peak of the 1-deg step: second order in the step (bar 3 %).
  CHECK(step["linearized"]["q_peak_deg_s"].get<double>() ==
        Approx(step["nonlinear"]["q_peak_deg_s"].get<double>()).epsilon(0.03));
  CHECK(step["nonlinear"]["q_peak_deg_s"].get<double>() < 0.0);
  const auto text =
      run_tailsim("linear " + arg + " --kcas 100 --alt-ft 7000 --flap-deg 0 --ct 0.05");
  CHECK(text.exit_code == 0);
  INFO(text.out);
  CHECK(text.out.find("short period") != std::string::npos);
  CHECK(text.out.find("nonlinear") != std::string::npos);
}

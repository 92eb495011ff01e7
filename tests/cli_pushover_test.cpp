// `tailsim pushover`: the contract's JSON keys, the values against the library called in SI,
// the battery, the CSV histories and the exit codes.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "aircraft/twin_otter.h"
#include "core/units.h"
#include "simulator/pushover_assessment.h"
#include "simulator/pushover_run.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

using namespace tailsim;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;
using Json = nlohmann::json;

TEST_CASE("tailsim pushover --json has the contract's keys and the library's values", "[cli]") {
  const auto r = run_tailsim(
      "pushover --db reference --flap-deg 20 --kcas 100 --ice iced --command stick --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  for (const char* k : {"min_alpha_tail_deg", "min_nz", "q_at_min_alpha_tail_deg_s", "flags"})
    CHECK(j.contains(k));
  for (const char* k : {"hinge_break", "tail_stall", "lightening", "divergent", "departure"})
    CHECK(j["flags"][k].is_boolean());
  simulator::PushoverRequest q;
  q.weight_lb = 10000.0;
  q.loadings = aircraft::twin_otter().loadings;
  q.flap = 20.0 * units::kDegree;
  q.ice = IceState::iced;
  q.calibrated_airspeed = 100.0 * units::kKnot;
  q.command = simulator::PushoverCommandMode::stick;
  const AeroDatabase db = synthetic::reference_twin_otter();
  const simulator::PushoverAssessment a = simulator::assess_pushover(
      db, simulator::run_pushover(db, q), simulator::tail_limit_schedule(db.tail(IceState::iced)));
  // JSON numbers are printed with 17 significant digits: equal to rounding.
  CHECK(j["min_alpha_tail_deg"].get<double>() ==
        Approx(units::rad_to_deg(a.min_alpha_tail)).epsilon(1e-12));
  CHECK(j["min_nz"].get<double>() == Approx(a.min_nz).epsilon(1e-12));
  CHECK(j["q_at_min_alpha_tail_deg_s"].get<double>() ==
        Approx(units::rad_to_deg(a.q_at_min_alpha_tail)).epsilon(1e-12));
  CHECK(j["flags"]["divergent"].get<bool>() == a.divergent);
}

TEST_CASE("tailsim pushover --battery prints one run per combination, progress on stderr",
          "[cli]") {
  const auto r = run_tailsim(
      "pushover --db reference --battery --flaps 0,20 --kcas-list 100 --command pilot --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const Json j = Json::parse(r.out);
  REQUIRE(j["runs"].size() == 4);
  CHECK(j["runs"][1]["ice"] == "iced");
  CHECK(j["runs"][2]["flap_deg"].get<double>() == Approx(20.0));
  CHECK(r.err.find("pushover battery: 4/4 runs") != std::string::npos);
}

TEST_CASE("tailsim pushover --out writes the histories, bad input and usage fail", "[cli]") {
  const TempDir dir;
  const auto csv = dir.path() / "po.csv";
  const auto r = run_tailsim(
      std::string("pushover --db reference --kcas 100 --out '").append(csv.string()).append("'"));
  REQUIRE(r.exit_code == 0);
  const std::string text = tailsim::test::slurp(csv);
  CHECK(text.find("t_s,V_cas_kt,nz_g,q_deg/s,theta_deg,alpha_deg,alpha_tail_deg") !=
        std::string::npos);
  // 10 KCAS cannot be trimmed: exit 1 with the reason.
  const auto slow = run_tailsim("pushover --db reference --kcas 10 --json");
  CHECK(slow.exit_code == 1);
  CHECK(run_tailsim("pushover --db reference --kcas 100 --command rudder").exit_code == 2);
  CHECK(run_tailsim("pushover --db reference").exit_code == 2);
}

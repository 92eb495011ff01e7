// `tailsim risk`: the contract's JSON keys, the physics the figures must show on the
// reference database (iced above clean; rising as the speed falls at flaps 20; no
// uncertainty gives the nominal pushover's flags as 0/1), bit-identical output for any
// thread count, and bad input. Few samples: the suite stays fast.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/units.h"
#include "simulator/pushover_assessment.h"
#include "simulator/pushover_run.h"
#include "aircraft/twin_otter.h"
#include "simulator/vn_diagram.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"
#include "workflows/derived_database.h"

using namespace tailsim;
using tailsim::test::run_tailsim;
using Json = nlohmann::json;

namespace {

Json risk(const std::string& args, const std::string& db = "--db reference") {
  const auto r = run_tailsim("risk " + db + " --json " + args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return Json::parse(r.out);
}

// 'path' for the shell (appended piecewise: GCC 12 warns falsely on "'" + s + "'").
std::string quoted(const std::filesystem::path& p) {
  std::string s;
  s += '\'';
  s += p.string();
  s += '\'';
  return s;
}

}  // namespace

TEST_CASE("tailsim risk --json has the contract's keys", "[cli]") {
  const Json j = risk("--samples 3 --seed 5 --flaps 20 --kcas-list 80 --ice iced --threads 1");
  CHECK(j["samples"] == 3);
  CHECK(j["seed"] == 5);
  REQUIRE(j["points"].size() == 1);
  const Json& p = j["points"][0];
  CHECK(p["flap_deg"].get<double>() == Approx(20.0));
  CHECK(p["kcas"].get<double>() == Approx(80.0));
  CHECK(p["ice"] == "iced");
  CHECK(p["command"] == "pilot");
  for (const char* k : {"p_tail_stall", "p_hinge_break", "p_lightening", "p_divergence"}) {
    CHECK(p[k].get<double>() >= 0.0);
    CHECK(p[k].get<double>() <= 1.0);
  }
  REQUIRE(p["p_tail_stall_ci"].size() == 2);
  CHECK(p["p_tail_stall_ci"][0].get<double>() <= p["p_tail_stall"].get<double>());
  CHECK(p["p_tail_stall_ci"][1].get<double>() >= p["p_tail_stall"].get<double>());
  REQUIRE(p["drivers"].size() == 11);
  CHECK(p["drivers"][0].contains("input"));
  CHECK(p["drivers"][0].contains("rank_correlation"));
}

TEST_CASE("tailsim risk: iced above clean, and rising as the speed falls at flaps 20", "[cli]") {
  // The held stick force of the clean-tail pilot run (the seed's icing scenario): the
  // nominal iced tail stalls at 70 KCAS and not at 80 (tests/cli_pushover_test.cpp's runs).
  const Json j = risk("--samples 16 --seed 2 --flaps 20 --kcas-list 70,80,100 --command stick");
  REQUIRE(j["points"].size() == 6);  // (70 clean, 70 iced, 80 clean, ...)
  const auto p = [&](std::size_t k) { return j["points"][k]["p_tail_stall"].get<double>(); };
  for (std::size_t k = 0; k < 6; k += 2) {
    INFO(j["points"][k]["kcas"]);
    CHECK(j["points"][k]["ice"] == "clean");
    CHECK(p(k + 1) > p(k));
  }
  CHECK(p(1) >= p(3));
  CHECK(p(3) >= p(5));
  CHECK(p(1) > p(5));
}

TEST_CASE("tailsim risk --uncertainty-scale 0 gives the nominal pushover's flags", "[cli]") {
  const Json j = risk(
      "--samples 2 --seed 9 --uncertainty-scale 0 --flaps 20 --kcas-list 70,80 --command stick");
  const AeroDatabase db = synthetic::reference_twin_otter();
  REQUIRE(j["points"].size() == 4);
  std::size_t k = 0;
  for (const double kcas : {70.0, 80.0})
    for (const IceState ice : {IceState::clean, IceState::iced}) {
      simulator::PushoverRequest q;
      q.weight_lb = 10000.0;
      q.loadings = aircraft::twin_otter().loadings;
      q.flap = 20.0 * units::kDegree;
      q.ice = ice;
      q.calibrated_airspeed = kcas * units::kKnot;
      q.command = simulator::PushoverCommandMode::stick;
      const simulator::PushoverAssessment a = simulator::assess_pushover(
          db, simulator::run_pushover(db, q), simulator::tail_limit_schedule(db.tail(ice)));
      const Json& p = j["points"][k++];
      INFO(kcas << " kt " << p["ice"]);
      CHECK(p["p_tail_stall"].get<double>() == (a.tail_stall ? 1.0 : 0.0));
      CHECK(p["p_hinge_break"].get<double>() == (a.hinge_break ? 1.0 : 0.0));
      CHECK(p["p_lightening"].get<double>() == (a.lightening ? 1.0 : 0.0));
      CHECK(p["p_divergence"].get<double>() == (a.divergent ? 1.0 : 0.0));
      CHECK(p["drivers"][0]["rank_correlation"].is_null());  // nothing varies
      // The V-n of the nominal database: level flight, CT free, the default 10,000 lb.
      simulator::VnOptions vo;
      vo.altitude = 7000.0 * units::kFoot;
      vo.mass = aircraft::twin_otter().mass_at(10000.0);
      vo.ice = ice;
      simulator::VnCondition vc;
      vc.flap = q.flap;
      vc.calibrated_airspeed = q.calibrated_airspeed;
      const simulator::VnPoint v = simulator::vn_point(db, vc, vo);
      const bool vn_stall = (v.stall.status == simulator::VnStatus::reached ||
                             v.stall.status == simulator::VnStatus::at_trim) &&
                            v.stall.nz >= 0.0;
      CHECK(p["p_vn_tail_stall"].get<double>() == (vn_stall ? 1.0 : 0.0));
    }
}

TEST_CASE("tailsim risk: the same JSON for 1 and 2 threads", "[cli]") {
  const std::string args =
      "risk --db reference --json --samples 5 --seed 4 --flaps 20 "
      "--kcas-list 75 --command stick --threads ";
  const auto one = run_tailsim(args + "1"), two = run_tailsim(args + "2");
  REQUIRE(one.exit_code == 0);
  CHECK(one.out == two.out);
}

TEST_CASE("tailsim risk --plot writes the P(tail stall) figure", "[cli]") {
  const tailsim::test::TempDir dir;
  const auto svg = dir.path() / "risk.svg";
  const auto r = run_tailsim(
      "risk --db reference --samples 2 --flaps 20 --kcas-list 80,90 "
      "--ice iced --plot " +
      quoted(svg));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string text = tailsim::test::slurp(svg);
  CHECK(text.find("<svg") != std::string::npos);
  CHECK(text.find("flap 20, iced") != std::string::npos);
}

TEST_CASE("tailsim risk: bad input exits 1 naming the option", "[cli]") {
  const auto zero = run_tailsim("risk --db reference --samples 0 --flaps 20 --kcas-list 80");
  CHECK(zero.exit_code == 1);
  CHECK(zero.err.find("--samples") != std::string::npos);
  const auto speed = run_tailsim("risk --db reference --samples 2 --kcas-list -5");
  CHECK(speed.exit_code == 1);
  const auto usage = run_tailsim("risk --db reference");
  CHECK(usage.exit_code == 2);
}

TEST_CASE("tailsim db uncertainty records a model that db publish releases and risk uses",
          "[cli]") {
  const tailsim::test::TempDir dir;
  const auto candidate = dir.path() / "candidate.h5";
  DatabaseIdentity id = synthetic::reference_twin_otter().identity();
  id.kind = DatabaseKind::candidate;
  write_aero_database(candidate,
                      workflows::with_identity(synthetic::reference_twin_otter(), std::move(id)),
                      Publish::replace);
  {
    std::ofstream m(dir.path() / "model.toml");
    m << "[inputs]\ntail_stall_shift_iced = { distribution = \"normal\", spread = 0.02 }\n"
         "cg_shift = { distribution = \"uniform\", spread = 0.04 }\n"
         "[[correlation]]\ninputs = [\"cg_shift\", \"tail_stall_shift_iced\"]\nvalue = 0.2\n";
  }
  const std::string c = quoted(candidate);
  const auto rec = run_tailsim("db uncertainty " + c + " --model " +
                               quoted(dir.path() / "model.toml") + " --json");
  INFO(rec.err);
  REQUIRE(rec.exit_code == 0);
  CHECK(Json::parse(rec.out)["correlations"][0]["value"].get<double>() == 0.2);
  // A second model into the same candidate is refused; so is a bad key.
  CHECK(run_tailsim("db uncertainty " + c + " --default").exit_code == 1);
  {
    std::ofstream m(dir.path() / "bad.toml");
    m << "[inputs]\ncg_shift = { distribution = \"normal\", sigma = 0.1 }\n";
  }
  const auto bad = run_tailsim("risk --db reference --samples 1 --uncertainty " +
                               quoted(dir.path() / "bad.toml"));
  CHECK(bad.exit_code == 1);
  CHECK(bad.err.find("sigma") != std::string::npos);

  const std::string reg = quoted(dir.path() / "tables");
  REQUIRE(run_tailsim("db publish " + c + " --version 1.0.0 --unaccepted --registry " + reg)
              .exit_code == 0);
  const Json j = risk("--samples 6 --seed 3 --flaps 20 --kcas-list 80 --ice iced --command stick",
                      "--db 1.0.0 --registry " + reg);
  CHECK(j["uncertainty_model"].get<std::string>().find(":/uncertainty") != std::string::npos);
  // Only the two recorded inputs vary: every other driver is undefined.
  const Json& d = j["points"][0]["drivers"];
  std::size_t defined = 0;
  for (const Json& e : d) {
    if (e["rank_correlation"].is_null()) continue;
    ++defined;
    CHECK((e["input"] == "tail_stall_shift_iced" || e["input"] == "cg_shift"));
  }
  CHECK(defined == 2);
}

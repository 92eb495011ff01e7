// `tailsim pipeline` on the SYNTHETIC trainer's campaign (data/campaigns/trainer/, not a real
// aircraft): the second aircraft goes through check, estimate, build (its build campaign names
// data/aircraft/trainer.toml), validation and truth recovery and passes its own acceptance;
// the limits are checked here again from the JSON, not taken from its verdict. The built
// candidate is the trainer's (its geometry and mass, hand-computed here) and `tailsim
// pushover` and `tailsim vn` fly it as the trainer with --aircraft.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;

namespace {

const fs::path kSource = TAILSIM_SOURCE_DIR;
const fs::path kCampaign = kSource / "data" / "campaigns" / "trainer" / "campaign.toml";
const fs::path kAircraft = kSource / "data" / "aircraft" / "trainer.toml";

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

}  // namespace

TEST_CASE("the trainer's campaign passes its acceptance, and its candidate flies as the trainer",
          "[pipeline][trainer]") {
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const auto r = run_tailsim(std::string("pipeline ")
                                 .append(quoted(kCampaign))
                                 .append(" --out ")
                                 .append(quoted(out))
                                 .append(" --registry ")
                                 .append(quoted(dir.path() / "tables"))
                                 .append(" --threads 2 --json"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const json j = json::parse(r.out);
  CHECK(j["passed"] == true);
  CHECK(j["failures"].empty());

  // Theil U <= 0.10 on alpha, q, theta, az of every longitudinal validation maneuver (the
  // iced ones too), 0.15 on beta, p, r, phi of the lateral one.
  std::size_t longitudinal = 0, lateral = 0;
  for (const auto& v : j["validation"]) {
    INFO(v["maneuver"].get<std::string>());
    CHECK(v["data"] == "synthetic");
    const bool lat = v["axis"] == "lateral";
    ++(lat ? lateral : longitudinal);
    const std::vector<std::string> channels =
        lat ? std::vector<std::string>{"beta", "p", "r", "phi"}
            : std::vector<std::string>{"alpha", "q", "theta", "az"};
    for (const std::string& c : channels) {
      INFO(c);
      REQUIRE(v["channels"].contains(c));
      CHECK(v["channels"][c]["theil_u"].get<double>() <= (lat ? 0.15 : 0.10));
    }
  }
  CHECK(longitudinal == 6);
  CHECK(lateral == 1);

  // Truth recovery against the trainer's own truth, every table within its bound.
  REQUIRE(j["truth_recovery"].is_object());
  CHECK(j["truth_recovery"]["passed"] == true);
  CHECK(j["truth_recovery"]["tables"].size() == 20);
  for (const auto& [path, t] : j["truth_recovery"]["tables"].items()) {
    INFO(path);
    CHECK(t["points"].get<int>() > 0);
    CHECK(t["max_abs"].get<double>() <= t["bound"].get<double>());
  }
  CHECK(j["nasa"].empty());

  // The candidate is the trainer's: S = 174 ft^2, cbar = 4.9 ft, mass 2,200 lb.
  const fs::path candidate = out / "candidate.h5";
  const auto show =
      run_tailsim(std::string("db show ").append(quoted(candidate)).append(" --json"));
  INFO(show.err);
  REQUIRE(show.exit_code == 0);
  const json shown = json::parse(show.out);
  // Judged against the trainer's own truth, as its acceptance record says.
  CHECK(shown["acceptance"]["truth_recovery"]["truth"] == "reference-trainer");
  CHECK(shown["acceptance"]["passed"] == true);
  const json mp = shown["mass_properties"];
  CHECK(mp["mass_kg"].get<double>() == Approx(2200.0 * 0.45359237).epsilon(1e-9));
  // Between the 1,900 and 2,450 lb loadings, 300/550 of the way.
  CHECK(mp["ixx_kg_m2"].get<double>() == Approx(1150.0 + 270.0 * 300.0 / 550.0).epsilon(1e-9));
  CHECK(mp["iyy_kg_m2"].get<double>() == Approx(1600.0 + 350.0 * 300.0 / 550.0).epsilon(1e-9));

  // It flies as the trainer: a pushover and a V-n diagram with the trainer's aircraft file.
  const std::string aircraft = std::string(" --aircraft ").append(quoted(kAircraft));
  const auto pushover =
      run_tailsim(std::string("pushover --db ")
                      .append(quoted(candidate))
                      .append(" --kcas 95 --alt-ft 5000 --flap-deg 0 --weight-lb 2200")
                      .append(aircraft)
                      .append(" --json"));
  INFO(pushover.err);
  REQUIRE(pushover.exit_code == 0);
  const json p = json::parse(pushover.out);
  CHECK(p["trimmed"] == true);
  CHECK(p["left_model"] == false);
  CHECK(p["min_nz"].get<double>() < 0.3);                    // the pilot pushed towards zero g
  CHECK(p["max_elevator_deg"].get<double>() <= 20.0 + 0.5);  // the trainer's stop, +20 deg
  const auto vn = run_tailsim(std::string("vn --db ")
                                  .append(quoted(candidate))
                                  .append(" --alt-ft 5000 --flap-deg 0 20 --ct 0 --weight-lb 2200 "
                                          "--kcas-min 55 --kcas-max 120 --kcas-count 8")
                                  .append(aircraft)
                                  .append(" --json"));
  INFO(vn.err);
  CHECK(vn.exit_code == 0);
}

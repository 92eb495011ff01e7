// --aircraft FILE under the commands that fly the aircraft: swapping the file changes what
// the physics says it must (docs/aircraft.md). Doubling Iyy halves the pitch acceleration:
// after an elevator step from trim, q over the first RK4 step is M_de de h / Iyy to first
// order (the q and alpha feedback terms add O(h |Mq|/Iyy) ~ 1 %), so the doubled-Iyy run's
// first q is half the other's. The trim itself (a steady state) does not depend on Iyy.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/aero_database.h"
#include "core/atomic_file.h"
#include "simulator/linear_database.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;

namespace {

const fs::path kTwinOtter =
    fs::path(TAILSIM_SOURCE_DIR) / "data" / "aircraft" / "dhc6_twin_otter.toml";

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

const char* kStepCase = R"(# a 2-deg trailing-edge-up elevator step at t = 0 from a level trim
duration_s = 0.2
[trim]
kcas = 100.0
alt_ft = 7000.0
flap_deg = 0.0
ice = "clean"
gamma_deg = 0.0
[inputs]
elevator_deg = [[0.0, -2.0], [1.0, -2.0]]
)";

// The q column (deg/s) of a sim CSV, from its header.
std::vector<double> q_column(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  while (std::getline(in, line) && line.starts_with("#")) {}
  std::stringstream header(line);
  int index = 0, q = -1;
  for (std::string c; std::getline(header, c, ','); ++index)
    if (c == "q_deg/s") q = index;
  REQUIRE(q >= 0);
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string c;
    for (int i = 0; i <= q; ++i) std::getline(s, c, ',');
    out.push_back(std::stod(c));
  }
  return out;
}

}  // namespace

TEST_CASE("doubling Iyy in the aircraft file halves the pitch acceleration of the first step",
          "[cli][aircraft]") {
  const TempDir dir;
  const fs::path db = dir.path() / "linear.h5";
  tailsim::write_aero_database(
      db, tailsim::simulator::make_linear_database(tailsim::simulator::uiuc_twin_otter_linear()),
      tailsim::Publish::replace);
  std::string heavy = read_text(kTwinOtter);
  heavy = replaced(heavy, "iyy_kg_m2 = 33459.0", "iyy_kg_m2 = 66918.0");
  heavy = replaced(heavy, "iyy_kg_m2 = 34649.0", "iyy_kg_m2 = 69298.0");
  const fs::path heavy_file = dir.write("heavy_iyy.toml", heavy);
  const fs::path case_file = dir.write("step.toml", kStepCase);
  const auto run = [&](const fs::path& aircraft, const char* out) {
    const fs::path csv = dir.path() / out;
    const auto r = run_tailsim(std::string("sim --db ")
                                   .append(quoted(db))
                                   .append(" --case ")
                                   .append(quoted(case_file))
                                   .append(" --aircraft ")
                                   .append(quoted(aircraft))
                                   .append(" --out ")
                                   .append(quoted(csv)));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return q_column(csv);
  };
  const std::vector<double> base = run(kTwinOtter, "base.csv");
  const std::vector<double> doubled = run(heavy_file, "doubled.csv");
  REQUIRE(base.size() > 2);
  REQUIRE(doubled.size() == base.size());
  CHECK(base[0] == Approx(0.0).margin(1e-9));     // from trim
  CHECK(doubled[0] == Approx(0.0).margin(1e-9));  // the trim does not see Iyy
  REQUIRE(base[1] > 0.01);                        // nose up, deg/s
  CHECK(doubled[1] / base[1] == Approx(0.5).epsilon(0.02));
  // Without --aircraft the command flies the built-in Twin Otter, the same as the file.
  const fs::path csv = dir.path() / "builtin.csv";
  REQUIRE(run_tailsim(std::string("sim --db ")
                          .append(quoted(db))
                          .append(" --case ")
                          .append(quoted(case_file))
                          .append(" --out ")
                          .append(quoted(csv)))
              .exit_code == 0);
  CHECK(q_column(csv) == base);
}

TEST_CASE("an aircraft option naming a bad file names it and the key", "[cli][aircraft]") {
  const TempDir dir;
  const auto missing = run_tailsim(std::string("trim --db reference --kcas 100 --alt-ft 5000 "
                                               "--flap-deg 0 --aircraft ")
                                       .append(quoted(dir.path() / "nope.toml")));
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("nope.toml") != std::string::npos);
  const fs::path bad =
      dir.write("bad.toml", replaced(read_text(kTwinOtter), "engines = 2", "engines = 0"));
  const auto r = run_tailsim(std::string("vn --db reference --kcas-min 80 --kcas-max 80 "
                                         "--kcas-count 1 --flap-deg 0 --ct 0 --aircraft ")
                                 .append(quoted(bad)));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("bad.toml") != std::string::npos);
  CHECK(r.err.find("engines") != std::string::npos);
}

// A heavier loading: the trim's lift coefficient rises with the weight (CL = W/(qbar S)).
TEST_CASE("the weight option looks up the aircraft file loadings", "[cli][aircraft]") {
  const auto trim = [](const char* weight) {
    const auto r = run_tailsim(std::string("trim --db reference --kcas 120 --alt-ft 5000 "
                                           "--flap-deg 0 --json --aircraft ")
                                   .append(quoted(kTwinOtter))
                                   .append(weight));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.out);
  };
  const auto light = trim(" --weight-lb 9000");
  const auto heavy = trim(" --weight-lb 11000");
  CHECK(heavy["alpha_deg"].get<double>() > light["alpha_deg"].get<double>());
  CHECK(trim("")["alpha_deg"].get<double>() ==
        trim(" --weight-lb 10000")["alpha_deg"].get<double>());
}

// A database built for another aircraft, flown without --aircraft: said on stderr, not
// silent; flown as its own aircraft: no warning.
TEST_CASE("flying a database as another aircraft than its own is warned about", "[cli][aircraft]") {
  const TempDir dir;
  const fs::path source(TAILSIM_SOURCE_DIR);
  std::string light = read_text(kTwinOtter);
  light = replaced(light, "analysis_weight_lb = 10000.0", "analysis_weight_lb = 5000.0");
  light = replaced(light, "weight_lb = 9943.0", "weight_lb = 4900.0");
  light = replaced(light, "weight_lb = 10957.0", "weight_lb = 5400.0");
  const fs::path light_file = dir.write("light.toml", light);
  std::string campaign = read_text(source / "data/campaigns/twin_otter.toml");
  campaign = replaced(campaign, "\"../aircraft/dhc6_twin_otter.toml\"",
                      std::string("\"").append(light_file.string()).append("\""));
  campaign = replaced(campaign, "\"reference_totals.csv\"",
                      std::string("\"")
                          .append((source / "data/campaigns/reference_totals.csv").string())
                          .append("\""));
  campaign = replaced(campaign, "\"../windtunnel/",
                      std::string("\"").append((source / "data/windtunnel/").string()));
  const fs::path db = dir.path() / "light.h5";
  const auto built = run_tailsim(std::string("build ")
                                     .append(quoted(dir.write("light_campaign.toml", campaign)))
                                     .append(" --out ")
                                     .append(quoted(db)));
  INFO(built.err);
  REQUIRE(built.exit_code == 0);
  const std::string trim =
      std::string("trim --db ").append(quoted(db)).append(" --kcas 120 --alt-ft 5000 --flap-deg 0");
  const auto as_twin_otter = run_tailsim(trim);
  CHECK(as_twin_otter.exit_code == 0);
  CHECK(as_twin_otter.err.find("warning: database") != std::string::npos);
  CHECK(as_twin_otter.err.find("--aircraft") != std::string::npos);
  const auto as_own =
      run_tailsim(std::string(trim).append(" --aircraft ").append(quoted(light_file)));
  CHECK(as_own.exit_code == 0);
  CHECK(as_own.err.find("warning") == std::string::npos);
}

// The built-in trainer is flown as the trainer without --aircraft: the same trim as with
// its file, and no warning.
TEST_CASE("a built-in reference database flies as its own aircraft", "[cli][aircraft]") {
  const std::string trim =
      "trim --db reference-trainer --kcas 90 --alt-ft 5000 --flap-deg 0 --json";
  const auto own = run_tailsim(trim);
  INFO(own.err);
  REQUIRE(own.exit_code == 0);
  CHECK(own.err.find("warning") == std::string::npos);
  const auto with_file = run_tailsim(
      std::string(trim)
          .append(" --aircraft ")
          .append(quoted(fs::path(TAILSIM_SOURCE_DIR) / "data" / "aircraft" / "trainer.toml")));
  REQUIRE(with_file.exit_code == 0);
  CHECK(nlohmann::json::parse(own.out)["alpha_deg"] ==
        nlohmann::json::parse(with_file.out)["alpha_deg"]);
}

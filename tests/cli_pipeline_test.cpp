// `tailsim pipeline` on the shipped SYNTHETIC campaign: it passes its acceptance (the Theil U
// limits are checked here again from the JSON, not taken from its verdict), publishes 1.0.0,
// reruns to bit-identical tables without publishing again, and a campaign whose limits
// cannot be met fails with exit 1 and publishes nothing. Bad campaigns leave nothing behind.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "database_builder/table_diff.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;
using tailsim::test::run_tailsim;
using tailsim::test::slurp;
using tailsim::test::TempDir;

namespace {

const fs::path kSource = TAILSIM_SOURCE_DIR;
const fs::path kCampaign = kSource / "data" / "campaign" / "campaign.toml";

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

std::string pipeline(const fs::path& campaign, const fs::path& out, const fs::path& registry) {
  return std::string("pipeline ")
      .append(quoted(campaign))
      .append(" --out ")
      .append(quoted(out))
      .append(" --registry ")
      .append(quoted(registry))
      .append(" --json");
}

// The shipped campaign with its relative paths made absolute (the NASA files stay relative
// to their folder) and the first `from` after `after` replaced by `to`.
fs::path campaign_copy(const fs::path& dir, const std::string& from, const std::string& to,
                       const std::string& after = "") {
  std::string text = slurp(kCampaign);
  const std::string base = (kSource / "data" / "campaign").string().append("/");
  text = std::regex_replace(text, std::regex("(build|nasa_folder) = \""),
                            std::string("$1 = \"").append(base));
  text = std::regex_replace(text, std::regex("\nfile = \"(?!totter|oe_)"),
                            std::string("\nfile = \"").append(base));
  if (!from.empty()) {
    const auto at = text.find(from, after.empty() ? 0 : text.find(after));
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  const fs::path p = dir / "campaign.toml";
  std::ofstream(p) << text;
  return p;
}

TEST_CASE("the shipped campaign passes, publishes, and reruns bit for bit", "[pipeline]") {
  const TempDir dir;
  const auto first = run_tailsim(pipeline(kCampaign, dir.path() / "a", dir.path() / "tables"));
  INFO(first.err);
  REQUIRE(first.exit_code == 0);
  const json j = json::parse(first.out);
  CHECK(j["passed"] == true);
  CHECK(j["published_version"] == "1.0.0");
  CHECK(j["new_version"] == true);

  // Issue 7's limit, checked from the figures: Theil U <= 0.10 on alpha, q, theta and nz
  // (az) of every longitudinal validation maneuver.
  REQUIRE(j["validation"].size() >= 6);
  std::size_t longitudinal = 0;
  for (const auto& v : j["validation"]) {
    INFO(v["maneuver"].get<std::string>());
    if (v["axis"] == "lateral") continue;
    ++longitudinal;
    for (const char* c : {"alpha", "q", "theta", "az"}) {
      INFO(c);
      REQUIRE(v["channels"].contains(c));
      CHECK(v["channels"][c]["theil_u"].get<double>() <= 0.10);
    }
  }
  CHECK(longitudinal >= 3);

  // Every validation replay is judged against the same replay with the built-in reference
  // database (here the synthetic campaign's truth: its U is the noise floor), and says what
  // its data are.
  for (const auto& v : j["validation"]) {
    INFO(v["maneuver"].get<std::string>());
    CHECK(v["data"] == "synthetic");
    for (const auto& [name, c] : v["channels"].items()) CHECK(c.contains("theil_u_reference"));
    REQUIRE(v["mean_theil_u"].contains(v["axis"] == "lateral" ? "lateral" : "longitudinal"));
  }

  // Truth recovery: every recovered table reported, over a non-empty tested range.
  REQUIRE(j["truth_recovery"].is_object());
  CHECK(j["truth_recovery"]["tables"].size() == 20);
  for (const auto& [path, t] : j["truth_recovery"]["tables"].items()) {
    INFO(path);
    CHECK(t["points"].get<int>() > 0);
    CHECK(std::isfinite(t["max_abs"].get<double>()));
  }

  // The real NASA maneuvers when ../shared is there: each replayed with its own
  // output-error model; an output-error fit of real data matches its outputs closely.
  if (fs::is_directory(kSource / ".." / "shared" / "data" / "nasa-twin-otter")) {
    REQUIRE(j["nasa"].size() == 6);
    for (const auto& n : j["nasa"])
      for (const auto& [name, o] : n["outputs"].items()) {
        INFO(n["file"].get<std::string>() << " " << name);
        CHECK(o["theil_u"].get<double>() < 0.15);
      }
  } else {
    WARN("../shared/data/nasa-twin-otter absent: the NASA part is not checked");
    CHECK(j["nasa"].empty());
  }

  // The report's folder opens offline: the HTML and its figures beside it, every figure
  // referenced there, no scripts, nothing fetched (report_browser_test renders it).
  const std::string html = slurp(j["report"].get<std::string>());
  CHECK(html.find("<script") == std::string::npos);
  CHECK(html.find("src=\"http") == std::string::npos);
  CHECK(html.find("href=\"http") == std::string::npos);
  CHECK(fs::is_directory(dir.path() / "a" / "figures"));
  const std::regex image("<img src=\"([^\"]+)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), image);
       it != std::sregex_iterator(); ++it, ++images) {
    INFO((*it)[1].str());
    CHECK((*it)[1].str().rfind("figures/", 0) == 0);
    CHECK(fs::is_regular_file(dir.path() / "a" / (*it)[1].str()));
  }
  CHECK(images > 50);
  CHECK(html.find("id=\"verdict\" class=\"banner pass\"") != std::string::npos);

  // A rerun: the same tables bit for bit, so nothing new is published.
  const auto second = run_tailsim(pipeline(kCampaign, dir.path() / "b", dir.path() / "tables"));
  INFO(second.err);
  REQUIRE(second.exit_code == 0);
  const json k = json::parse(second.out);
  CHECK(k["published_version"] == "1.0.0");
  CHECK(k["new_version"] == false);
  for (const auto& d : tailsim::database_builder::diff_database_files(
           dir.path() / "a" / "candidate.h5", dir.path() / "b" / "candidate.h5")) {
    INFO(d.path);
    CHECK(d.status == tailsim::database_builder::DiffStatus::compared);
    CHECK(d.max_abs == 0.0);
  }
  CHECK(run_tailsim(std::string("db verify --registry ").append(quoted(dir.path() / "tables")))
            .exit_code == 0);
}

TEST_CASE("a campaign whose limits fail exits 1 and publishes nothing", "[pipeline]") {
  const TempDir dir;
  // A Theil U limit no replay can meet (the strictest allowed).
  const fs::path campaign =
      campaign_copy(dir.path(), "theil_u_max = { alpha = 0.10,", "theil_u_max = { alpha = 0.001,");
  const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
  INFO(r.err);
  CHECK(r.exit_code == 1);
  const json j = json::parse(r.out);
  CHECK(j["passed"] == false);
  CHECK(j["published_version"].is_null());
  REQUIRE_FALSE(j["failures"].empty());
  CHECK(j["failures"][0].get<std::string>().find("alpha: Theil U") != std::string::npos);
  CHECK_FALSE(fs::exists(dir.path() / "tables" / "index.json"));
  CHECK(fs::exists(dir.path() / "out" / "report.html"));  // the report says why
}

TEST_CASE("a bad pipeline campaign is an error naming file, line and key", "[pipeline]") {
  const TempDir dir;
  SECTION("unknown key") {
    const fs::path campaign = campaign_copy(dir.path(), "[pipeline]\n", "[pipeline]\nbuidl = 1\n");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("campaign.toml:") != std::string::npos);
    CHECK(r.err.find("unknown key 'buidl' in [pipeline] (did you mean 'build'?)") !=
          std::string::npos);
  }
  SECTION("a campaign file that does not exist") {
    const auto r = run_tailsim(
        pipeline(dir.path() / "nofile.toml", dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("nofile.toml: the file does not exist") != std::string::npos);
    CHECK(r.err.find("TOML syntax") == std::string::npos);
  }
  SECTION("missing maneuver file") {
    const fs::path campaign = campaign_copy(dir.path(), ".csv\"", ".csv.missing\"", "[[maneuver]]");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("does not exist") != std::string::npos);
  }
  SECTION("a limit on a channel no replay compares") {
    const fs::path campaign = campaign_copy(dir.path(), "theil_u_max = { alpha = 0.10,",
                                            "theil_u_max = { zeta = 0.10, alpha = 0.10,");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("channel 'zeta', which no replay compares") != std::string::npos);
    CHECK(r.err.find("use a channel of the longitudinal axis: V alpha q theta alt ax az") !=
          std::string::npos);
  }
  SECTION("a limit on the other axis's channel") {
    const fs::path campaign = campaign_copy(dir.path(), "theil_u_max = { beta = 0.15,",
                                            "theil_u_max = { q = 0.15, beta = 0.15,");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("channel 'q': [acceptance.lateral] names channel 'q', which is not a "
                     "channel of the lateral axis") != std::string::npos);
  }
  SECTION("an unknown ice state") {
    const fs::path campaign =
        campaign_copy(dir.path(), "ice = \"clean\"", "ice = \"slush\"", "[[maneuver]]");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("channel 'ice': unknown ice state 'slush'") != std::string::npos);
  }
  SECTION("a negative kcas_kt") {
    const fs::path campaign = campaign_copy(dir.path(), "kcas_kt = 160", "kcas_kt = -160");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("channel 'kcas_kt': kcas_kt = -160 is outside the allowed range 10..400 kt") !=
          std::string::npos);
  }
  SECTION("a negative peak_time_s") {
    const fs::path campaign = campaign_copy(dir.path(), "peak_time_s = 0.1", "peak_time_s = -0.1");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("channel 'peak_time_s'") != std::string::npos);
    CHECK(r.err.find("allowed range 0.001..10 s") != std::string::npos);
  }
  SECTION("an unknown key in [campaign]") {
    const fs::path campaign =
        campaign_copy(dir.path(), "synthetic = true", "synthetic = true\nsynthtic = false");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("unknown key 'synthtic' in [campaign]") != std::string::npos);
  }
  SECTION("a Theil U limit of nan") {
    const fs::path campaign =
        campaign_copy(dir.path(), "theil_u_max = { alpha = 0.10,", "theil_u_max = { alpha = nan,");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("alpha = nan is outside the allowed range 0.001..1") != std::string::npos);
  }
  SECTION("a maneuver id given twice") {
    const fs::path campaign =
        campaign_copy(dir.path(), "\nid = \"f00_ct000_clean_cmb_e3211_a211_rdbl_96kt\"",
                      "\nid = \"f00_ct000_clean_cmb_e3211_a211_rdbl_160kt\"");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("campaign.toml:") != std::string::npos);
    CHECK(r.err.find("channel 'id': maneuver id") != std::string::npos);
    CHECK(r.err.find("is listed twice") != std::string::npos);
  }
  SECTION("an unknown replay start") {
    const fs::path campaign =
        campaign_copy(dir.path(), "[pipeline]\n", "[pipeline]\nreplay_start = \"trim\"\n");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("unknown replay start 'trim'") != std::string::npos);
  }
  SECTION("a flap setting the record contradicts") {
    const fs::path campaign =
        campaign_copy(dir.path(), "flap_deg = 0\n", "flap_deg = 20\n", "[[maneuver]]");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("the record says flap 0.00 deg, the campaign 20 deg") != std::string::npos);
  }
  SECTION("a record held out and estimated from") {
    // The first validation maneuver's file replaced by the first estimation maneuver's.
    const std::string estimation = "f00_ct000_clean_cmb_e3211_a211_rdbl_160kt.csv";
    const fs::path campaign =
        campaign_copy(dir.path(), "f00_ct000_clean_lon_e3211_105kt.csv\"", estimation + "\"");
    const auto r = run_tailsim(pipeline(campaign, dir.path() / "out", dir.path() / "tables"));
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("holds the same samples as estimation maneuver") != std::string::npos);
    CHECK(r.err.find("it is not held out") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(dir.path() / "out"));
  CHECK_FALSE(fs::exists(dir.path() / "tables"));
  CHECK(run_tailsim("pipeline --no-such-option").exit_code == 2);
}

}  // namespace

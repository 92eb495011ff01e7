// Pipeline campaigns: what the hostile-input campaign found accepted or unnamed (a Theil U
// limit on a channel the axis does not have, which switched the limit off; duplicate
// maneuver ids; ice = "slush"; a negative kcas_kt or peak_time_s; unknown [campaign] keys;
// nan and inf) is an InputError naming the file, line and key. Both shipped campaigns read.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

#include "tests/temp_dir.h"
#include "workflows/pipeline_campaign.h"
#include "workflows/test/config_error.h"

namespace {

namespace fs = std::filesystem;
using tailsim::test::TempDir;
using tailsim::workflows::read_pipeline_campaign;
using tailsim::workflows::test::check_names;
using tailsim::workflows::test::check_range_error;
using tailsim::workflows::test::config_error;

const fs::path kSource = TAILSIM_SOURCE_DIR;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The shipped synthetic campaign in `dir`, its paths absolute, the first `from` after
// `after` replaced by `to`.
fs::path campaign_with(const TempDir& dir, const std::string& from, const std::string& to,
                       const std::string& after = "") {
  const std::string base = (kSource / "data" / "campaign" / "").string();
  std::string text = read_text(kSource / "data" / "campaign" / "campaign.toml");
  text = std::regex_replace(text, std::regex("(build|nasa_folder) = \""),
                            std::string("$1 = \"").append(base));
  text = std::regex_replace(text, std::regex("\nfile = \"(?!totter|oe_)"),
                            std::string("\nfile = \"").append(base));
  if (!from.empty()) {
    const auto at = text.find(from, after.empty() ? 0 : text.find(after));
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  return dir.write("campaign.toml", text);
}

}  // namespace

TEST_CASE("the shipped pipeline campaigns read", "[pipeline_campaign]") {
  const TempDir dir;
  const auto synthetic = read_pipeline_campaign(campaign_with(dir, "", ""));
  CHECK(synthetic.synthetic);
  CHECK(synthetic.maneuvers.size() == 66);
  CHECK(synthetic.theil_u_max.at("lateral").at("phi") == 0.15);
  CHECK(synthetic.peaks.has_value());
  // The NASA campaign's records sit beside the checkout, maybe not here: its maneuver files
  // are pointed at empty stand-ins (reading the campaign only checks that they exist).
  std::string nasa = read_text(kSource / "data" / "campaigns" / "nasa_twin_otter.toml");
  nasa = std::regex_replace(
      nasa, std::regex("build = \""),
      std::string("build = \"").append((kSource / "data" / "campaigns" / "").string()));
  nasa = std::regex_replace(nasa, std::regex("\nfile = \"[./]*shared/data/nasa-twin-otter/"),
                            std::string("\nfile = \"").append((dir.path() / "").string()));
  for (const char* f : {"totter_f1_017_data.mat", "totter_demo_data.mat", "totter_f1_014_data.mat",
                        "totter_pred_data.mat", "totter_9752ed20_data.mat", "oe_lon_demo_data.mat"})
    dir.write(f, "");
  const auto real = read_pipeline_campaign(dir.write("nasa.toml", nasa));
  CHECK_FALSE(real.synthetic);
  CHECK(real.mean_theil_u.at("lateral").max == 0.12);
  CHECK(real.replay_start.window.has_value());
}

TEST_CASE("a Theil U limit must name a channel of its axis", "[pipeline_campaign]") {
  const TempDir dir;
  SECTION("a channel no replay has (once silently no limit)") {
    const auto f = campaign_with(dir, "theil_u_max = { alpha = 0.10,",
                                 "theil_u_max = { zeta = 0.10, alpha = 0.10,");
    const auto e = config_error([&] { read_pipeline_campaign(f); });
    check_names(e, f, "zeta");
    CHECK(e.problem() ==
          "[acceptance.longitudinal] names channel 'zeta', which no replay compares");
    CHECK(e.fix() == "use a channel of the longitudinal axis: V alpha q theta alt ax az");
  }
  SECTION("a channel of the other axis") {
    const auto f = campaign_with(dir, "theil_u_max = { beta = 0.15,",
                                 "theil_u_max = { alpha = 0.15, beta = 0.15,");
    const auto e = config_error([&] { read_pipeline_campaign(f); });
    check_names(e, f, "alpha");
    CHECK(e.fix() == "use a channel of the lateral axis: beta p r phi psi ay");
  }
  SECTION("a limit of nan, of 0 and of 2") {
    for (const char* v : {"nan", "0", "2", "-inf"}) {
      const auto f = campaign_with(dir, "theil_u_max = { alpha = 0.10,",
                                   std::string("theil_u_max = { alpha = ") + v + ",");
      check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "alpha", "0.001..1");
    }
  }
  SECTION("a primary channel listed twice") {
    const auto f = campaign_with(dir, "[acceptance.longitudinal]\n",
                                 "[acceptance.longitudinal]\nprimary_channels = [\"q\", \"q\"]\n");
    check_names(config_error([&] { read_pipeline_campaign(f); }), f, "primary_channels");
  }
}

TEST_CASE("maneuver entries are checked", "[pipeline_campaign]") {
  const TempDir dir;
  SECTION("a maneuver id given twice") {
    const auto f = campaign_with(dir, "\nid = \"f00_ct000_clean_cmb_e3211_a211_rdbl_96kt\"",
                                 "\nid = \"f00_ct000_clean_cmb_e3211_a211_rdbl_160kt\"");
    const auto e = config_error([&] { read_pipeline_campaign(f); });
    check_names(e, f, "id");
    CHECK(e.problem().find("is listed twice") != std::string::npos);
  }
  SECTION("ice = \"slush\"") {
    const auto f = campaign_with(dir, "ice = \"clean\"", "ice = \"slush\"", "[[maneuver]]");
    const auto e = config_error([&] { read_pipeline_campaign(f); });
    check_names(e, f, "ice");
    CHECK(e.problem() == "unknown ice state 'slush'");
  }
  SECTION("a negative kcas_kt") {
    const auto f = campaign_with(dir, "kcas_kt = 160", "kcas_kt = -160");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "kcas_kt", "10..400 kt");
  }
  SECTION("a flap of inf") {
    const auto f = campaign_with(dir, "flap_deg = 0", "flap_deg = inf", "[[maneuver]]");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "flap_deg",
                      "-15..60 deg");
  }
  SECTION("a CT of 1e9") {
    const auto f =
        campaign_with(dir, "thrust_coefficient = 0", "thrust_coefficient = 1e9", "[[maneuver]]");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "thrust_coefficient",
                      "-1..2");
  }
}

TEST_CASE("every other section's keys and numbers are checked", "[pipeline_campaign]") {
  const TempDir dir;
  SECTION("an unknown key in [campaign]") {
    const auto f = campaign_with(dir, "synthetic = true", "synthetic = true\nsynthtic = true");
    const auto e = config_error([&] { read_pipeline_campaign(f); });
    check_names(e, f, "synthtic");
    CHECK(e.problem() == "unknown key 'synthtic' in [campaign] (did you mean 'synthetic'?)");
  }
  SECTION("a negative peak_time_s") {
    const auto f = campaign_with(dir, "peak_time_s = 0.1", "peak_time_s = -0.1");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "peak_time_s",
                      "0.001..10 s");
  }
  SECTION("a truth-recovery bound of inf") {
    const auto f = campaign_with(dir, "\"wing_body/CX_wb\" = 0.01", "\"wing_body/CX_wb\" = inf");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "wing_body/CX_wb",
                      "1e-06..1000 (the table's unit)");
  }
  SECTION("a sensor noise of -1") {
    const auto f = campaign_with(dir, "rates_deg_s = 0.05", "rates_deg_s = -1");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "rates_deg_s",
                      "0..10 deg/s");
  }
  SECTION("an unknown key in [turbulence]") {
    const auto f = campaign_with(dir, "correlation_time_s = 1", "corelation_time_s = 1");
    check_names(config_error([&] { read_pipeline_campaign(f); }), f, "corelation_time_s");
  }
  SECTION("a campaign altitude of nan") {
    const auto f = campaign_with(dir, "altitude_m = 1524", "altitude_m = nan");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "altitude_m",
                      "-1500..15000 m");
  }
  SECTION("a start window of 100 s") {
    const auto f = campaign_with(
        dir, "[pipeline]\n", "[pipeline]\nreplay_start = \"window\"\nstart_window_max_s = 100\n");
    check_range_error(config_error([&] { read_pipeline_campaign(f); }), f, "start_window_max_s",
                      "0.3..60 s");
  }
  SECTION("an unknown output-error model") {
    const auto f = campaign_with(dir, "model = \"sidpac-lat\"", "model = \"sidpac-lateral\"");
    check_names(config_error([&] { read_pipeline_campaign(f); }), f, "model");
  }
}

TEST_CASE("[truth] kind = \"reference\" names a built-in database", "[pipeline_campaign]") {
  const TempDir dir;
  SECTION("the Twin Otter's, by its database name") {
    CHECK(read_pipeline_campaign(campaign_with(dir, "", "")).truth == "reference");
  }
  SECTION("the SYNTHETIC trainer's: its own shipped campaign") {
    const auto trainer =
        read_pipeline_campaign(kSource / "data" / "campaigns" / "trainer" / "campaign.toml");
    CHECK(trainer.truth == "reference-trainer");
    CHECK(trainer.synthetic);
    CHECK(trainer.maneuvers.size() == 27);
    CHECK(trainer.nasa.empty());
  }
  SECTION("one tailsim does not have") {
    const auto f = campaign_with(dir, "database = \"reference-twin-otter\"",
                                 "database = \"reference-concorde\"");
    const auto e = config_error([&] { read_pipeline_campaign(f); });
    check_names(e, f, "database");
    CHECK(e.problem() == "no built-in reference database 'reference-concorde'");
  }
}

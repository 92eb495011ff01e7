// The build campaign's numbers: each of the hostile values that once ran away (gigabytes,
// then a bare std::bad_alloc) or was accepted or failed far downstream naming nothing is an
// InputError naming the campaign file, the line and the key; the shipped campaign reads.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/units.h"
#include "tests/temp_dir.h"
#include "workflows/build_campaign.h"
#include "workflows/test/config_error.h"

namespace {

namespace fs = std::filesystem;
using tailsim::test::TempDir;
using tailsim::workflows::read_campaign;
using tailsim::workflows::test::check_names;
using tailsim::workflows::test::check_range_error;
using tailsim::workflows::test::config_error;

const fs::path kCampaigns = fs::path(TAILSIM_SOURCE_DIR) / "data" / "campaigns";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string shipped() { return read_text(kCampaigns / "twin_otter.toml"); }

// The shipped campaign in `dir` (its inputs by absolute path) with `from` replaced by `to`.
fs::path campaign_with(const TempDir& dir, const std::string& from, const std::string& to) {
  std::string text = shipped();
  const auto replace = [&](const std::string& a, const std::string& b) {
    const auto at = text.find(a);
    REQUIRE(at != std::string::npos);
    text.replace(at, a.size(), b);
  };
  // std::string::append: GCC 12 warns falsely (-Wrestrict, PR 105329) on "literal" + string.
  replace("\"reference_totals.csv\"",
          std::string("\"").append((kCampaigns / "reference_totals.csv").string()).append("\""));
  replace("\"../windtunnel/", std::string("\"").append((kCampaigns / "../windtunnel/").string()));
  replace("\"../aircraft/", std::string("\"").append((kCampaigns / "../aircraft/").string()));
  if (!from.empty()) replace(from, to);
  return dir.write("campaign.toml", text);
}

// A campaign of the older form: its own [geometry] and [mass_properties] (the Twin Otter's,
// as the shipped campaign carried them before it named its aircraft file), no aircraft;
// inputs by absolute path.
fs::path legacy_campaign_with(const TempDir& dir, const std::string& from, const std::string& to) {
  std::string text = read_text(campaign_with(dir, "", ""));
  const auto line = text.find("aircraft = ");
  REQUIRE(line != std::string::npos);
  text.erase(line, text.find('\n', line) - line + 1);
  text.insert(text.find("[tail]"), R"([geometry]
wing_area_ft2 = 420.0
wing_span_ft = 65.0
wing_chord_ft = 6.5
tail_area_ft2 = 97.95
tail_span_ft = 20.67
tail_chord_ft = 4.75
tail_arm_ft = 20.37
tail_incidence_deg = 0.0
elevator_area_ft2 = 29.385
elevator_chord_ft = 1.425
downwash_lag_length_ft = 20.37

[mass_properties]
weight_lb = 10000.0
ixx_kg_m2 = 26215.420
iyy_kg_m2 = 33525.893
izz_kg_m2 = 48127.675
ixz_kg_m2 = 1493.935
source = "seed Table 3.1 at 10,000 lb, written to 3 decimals"

)");
  if (!from.empty()) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  return dir.write("legacy.toml", text);
}

}  // namespace

TEST_CASE("the shipped build campaign reads", "[build_campaign]") {
  const auto c = read_campaign(kCampaigns / "twin_otter.toml");
  CHECK(c.inputs.options.flaps.size() == 5);
  CHECK(c.inputs.wing.area == Approx(420.0 * tailsim::units::kFoot * tailsim::units::kFoot));
  const TempDir dir;
  CHECK(read_campaign(campaign_with(dir, "", "")).inputs.options.alpha_step ==
        Approx(tailsim::units::kDegree));
}

TEST_CASE("the shipped campaign's mass properties: seed Table 3.1 at 10,000 lb",
          "[build_campaign]") {
  const auto m = read_campaign(kCampaigns / "twin_otter.toml").inputs.mass_properties;
  REQUIRE(m);
  CHECK(m->mass == Approx(10000.0 * 0.45359237).epsilon(1e-15));  // lb -> kg, exactly
  // The aircraft file's loadings: linear in weight between 9,943 lb (26,189 ...) and
  // 10,957 lb (26,659 ...) kg m^2, s = 57/1014.
  CHECK(m->ixx == Approx(26189.0 + 470.0 * 57.0 / 1014.0).epsilon(1e-14));
  CHECK(m->iyy == Approx(33459.0 + 1190.0 * 57.0 / 1014.0).epsilon(1e-14));
  CHECK(m->izz == Approx(47918.0 + 3730.0 * 57.0 / 1014.0).epsilon(1e-14));
  CHECK(m->ixz == Approx(1490.0 + 70.0 * 57.0 / 1014.0).epsilon(1e-14));
  CHECK_FALSE(m->cg);
  CHECK(m->source.find("seed Table 3.1") != std::string::npos);
}

TEST_CASE("[mass_properties]: ranges, both c.g. coordinates or neither, optional",
          "[build_campaign]") {
  const TempDir dir;
  const fs::path heavy = legacy_campaign_with(dir, "weight_lb = 10000.0", "weight_lb = 1e7");
  check_range_error(config_error([&] { read_campaign(heavy); }), heavy, "weight_lb",
                    "1..300000 lb");
  const fs::path half =
      legacy_campaign_with(dir, "weight_lb = 10000.0", "weight_lb = 10000.0\ncg_station_ft = 20.0");
  check_names(config_error([&] { read_campaign(half); }), half, "cg_waterline_ft");
  const fs::path both = legacy_campaign_with(dir, "weight_lb = 10000.0",
                                             "weight_lb = 10000.0\ncg_station_ft = 20.0\n"
                                             "cg_waterline_ft = -1.0");
  const auto cg = read_campaign(both).inputs.mass_properties->cg;
  REQUIRE(cg);
  CHECK(cg->station == Approx(20.0 * 0.3048));
  CHECK(cg->waterline == Approx(-0.3048));
  // Without the table the database records none.
  const std::string text = read_text(legacy_campaign_with(dir, "", ""));
  const std::size_t from = text.find("[mass_properties]"), to = text.find("[tail]");
  REQUIRE(from < to);
  const auto c = read_campaign(legacy_campaign_with(dir, text.substr(from, to - from), ""));
  CHECK_FALSE(c.inputs.mass_properties);
}

TEST_CASE("a runaway alpha grid is an error naming the key, before any memory goes",
          "[build_campaign]") {
  const TempDir dir;
  SECTION("alpha_extent_deg = 1e9") {
    const auto f = campaign_with(dir, "alpha_extent_deg = 20.0", "alpha_extent_deg = 1e9");
    check_range_error(config_error([&] { read_campaign(f); }), f, "alpha_extent_deg", "1..90 deg");
  }
  SECTION("alpha_step_deg = 1e-9") {
    const auto f = campaign_with(dir, "alpha_step_deg = 1.0", "alpha_step_deg = 1e-9");
    check_range_error(config_error([&] { read_campaign(f); }), f, "alpha_step_deg", "0.05..10 deg");
  }
  SECTION("each in range, together too many breakpoints") {
    const auto f = campaign_with(dir, "alpha_extent_deg = 20.0\nalpha_step_deg = 1.0",
                                 "alpha_extent_deg = 90.0\nalpha_step_deg = 0.05");
    const auto e = config_error([&] { read_campaign(f); });
    check_names(e, f, "alpha_step_deg");
    CHECK(e.problem() ==
          "alpha_extent_deg 90 at alpha_step_deg 0.05 makes 3601 alpha breakpoints, more than "
          "the 1801 allowed");
  }
  SECTION("nan and inf") {
    const auto f = campaign_with(dir, "alpha_step_deg = 1.0", "alpha_step_deg = nan");
    check_range_error(config_error([&] { read_campaign(f); }), f, "alpha_step_deg", "0.05..10 deg");
    const auto g = campaign_with(dir, "drag_cl_min = 0.2", "drag_cl_min = -inf");
    check_range_error(config_error([&] { read_campaign(g); }), g, "drag_cl_min", "-0.5..1.5");
  }
}

TEST_CASE("implausible geometry is an error naming the key", "[build_campaign]") {
  const TempDir dir;
  SECTION("a negative wing area (once an unrelated downwash error naming no file)") {
    const auto f = legacy_campaign_with(dir, "wing_area_ft2 = 420.0", "wing_area_ft2 = -420.0");
    check_range_error(config_error([&] { read_campaign(f); }), f, "wing_area_ft2", "5..21500 ft^2");
  }
  SECTION("1e9 ft^2 (once accepted)") {
    const auto f = legacy_campaign_with(dir, "wing_area_ft2 = 420.0", "wing_area_ft2 = 1e9");
    check_range_error(config_error([&] { read_campaign(f); }), f, "wing_area_ft2", "5..21500 ft^2");
  }
  SECTION("a wing of aspect ratio 0.1") {
    const auto f = legacy_campaign_with(dir, "wing_span_ft = 65.0", "wing_span_ft = 6.5");
    const auto e = config_error([&] { read_campaign(f); });
    check_names(e, f, "wing_span_ft");
    CHECK(e.problem().find("wing aspect ratio") != std::string::npos);
  }
  SECTION("an elevator larger than its tail") {
    const auto f =
        legacy_campaign_with(dir, "elevator_area_ft2 = 29.385", "elevator_area_ft2 = 129.0");
    check_names(config_error([&] { read_campaign(f); }), f, "elevator_area_ft2");
  }
  SECTION("a tail incidence of inf") {
    const auto f =
        legacy_campaign_with(dir, "tail_incidence_deg = 0.0", "tail_incidence_deg = inf");
    check_range_error(config_error([&] { read_campaign(f); }), f, "tail_incidence_deg",
                      "-15..15 deg");
  }
}

TEST_CASE("a campaign naming its aircraft gives no geometry, mass or tail constants itself",
          "[build_campaign]") {
  const TempDir dir;
  for (const auto& [extra, key] :
       {std::pair<std::string, std::string>{"[geometry]\nwing_area_ft2 = 420.0\n", "geometry"},
        {"[mass_properties]\nweight_lb = 10000.0\n", "mass_properties"}}) {
    const auto f = campaign_with(dir, "[tail]\n", extra + "\n[tail]\n");
    const auto e = config_error([&] { read_campaign(f); });
    check_names(e, f, key);
    CHECK(e.problem().find("aircraft file") != std::string::npos);
  }
  const auto f = campaign_with(dir, "iced_ice = \"LEWICE\"",
                               "iced_ice = \"LEWICE\"\nclean_constants = \"appendix_d_baseline\"");
  check_names(config_error([&] { read_campaign(f); }), f, "clean_constants");
  const auto missing = campaign_with(dir, "dhc6_twin_otter.toml", "no_such_aircraft.toml");
  const auto e = config_error([&] { read_campaign(missing); });
  INFO(e.what());
  CHECK(e.where().file.find("no_such_aircraft.toml") != std::string::npos);
}

// The older form (inline geometry and mass, Appendix D constants by name) builds the same
// inputs as the aircraft file where they overlap.
TEST_CASE("the inline form and the aircraft file give the same build inputs", "[build_campaign]") {
  const TempDir dir;
  const auto a = read_campaign(campaign_with(dir, "", "")).inputs;
  const auto b = read_campaign(legacy_campaign_with(dir, "", "")).inputs;
  CHECK(a.wing.area == b.wing.area);
  CHECK(a.tail.arm == b.tail.arm);
  CHECK(a.tail.elevator_area == b.tail.elevator_area);
  CHECK(a.tail_clean.geometry.aspect_ratio == b.tail_clean.geometry.aspect_ratio);
  REQUIRE(a.tail_clean.deflections.size() == b.tail_clean.deflections.size());
  for (std::size_t i = 0; i < a.tail_clean.deflections.size(); ++i)
    CHECK(a.tail_clean.deflections[i].alpha_fairing_max ==
          b.tail_clean.deflections[i].alpha_fairing_max);  // the override applies to both
  CHECK(a.power.engines == b.power.engines);
  CHECK(a.options.body_normal_force_slope == b.options.body_normal_force_slope);
}

TEST_CASE("[[flaps]] and [tail] numbers are checked", "[build_campaign]") {
  const TempDir dir;
  SECTION("a flap setting listed twice (once accepted)") {
    const auto f =
        campaign_with(dir, "flap_deg = 10\ncl_max = 1.95", "flap_deg = 0\ncl_max = 1.95");
    const auto e = config_error([&] { read_campaign(f); });
    check_names(e, f, "flap_deg");
    CHECK(e.problem() == "flap 0 deg is listed twice in [[flaps]]");
  }
  SECTION("a CLmax of 1e9") {
    const auto f = campaign_with(dir, "cl_max = 2.20", "cl_max = 1e9");
    check_range_error(config_error([&] { read_campaign(f); }), f, "cl_max", "0.5..6");
  }
  SECTION("a section speed of -100 kt") {
    const auto f = campaign_with(dir, "section_speed_kt = 100", "section_speed_kt = -100");
    check_range_error(config_error([&] { read_campaign(f); }), f, "section_speed_kt", "10..400 kt");
  }
  SECTION("a fairing angle of nan") {
    const auto f = campaign_with(dir, "alpha_fairing_max_deg = 4.0", "alpha_fairing_max_deg = nan");
    check_range_error(config_error([&] { read_campaign(f); }), f, "alpha_fairing_max_deg",
                      "-40..40 deg");
  }
  SECTION("a fairing that ends before it starts") {
    const auto f = campaign_with(dir, "alpha_fairing_max_deg = 4.0", "alpha_fairing_max_deg = 2.0");
    check_names(config_error([&] { read_campaign(f); }), f, "alpha_fairing_max_deg");
  }
}

// `tailsim build`: the shipped campaign from the repository root, the candidate file's
// provenance (SHA-256 checked against coreutils' sha256sum, an independent implementation),
// strict campaign keys, and no output on failure.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "core/aero_database.h"
#include "core/hdf5_file.h"
#include "database_builder/estimated_totals_csv.h"
#include "simulator/aero_buildup.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;
using tailsim::test::TempDir;

namespace {

const fs::path kSource = TAILSIM_SOURCE_DIR;

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

std::string sha256sum(const fs::path& p) {
  const std::string cmd = std::string("sha256sum ").append(quoted(p));
  FILE* f = popen(cmd.c_str(), "r");
  REQUIRE(f != nullptr);
  char buf[65] = {};
  REQUIRE(std::fread(buf, 1, 64, f) == 64);
  pclose(f);
  return std::string(buf, 64);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

TEST_CASE("tailsim build with no campaign builds the shipped one from the repo root",
          "[cli][build]") {
  const TempDir dir;
  const fs::path out = dir.path() / "candidate.h5";
  // run_tailsim runs in the test's working directory; the default campaign is relative to
  // the repository root, so run it there.
  const std::string cmd = std::string("cd ")
                              .append(quoted(kSource))
                              .append(" && '")
                              .append(TAILSIM_EXE)
                              .append("' build --out ")
                              .append(quoted(out))
                              .append(" --json > ")
                              .append(quoted(dir.path() / "out.json"));
  REQUIRE(std::system(cmd.c_str()) == 0);
  const auto j = nlohmann::json::parse(read_text(dir.path() / "out.json"));
  CHECK(j["kind"] == "candidate");
  CHECK(j["configurations"].size() == 15);  // flaps 0..40 x CT 0, 0.07, 0.14
  const tailsim::AeroDatabase db = tailsim::read_aero_database(out);
  CHECK(db.identity().kind == tailsim::DatabaseKind::candidate);
  // The aircraft file's loadings at 10,000 lb: seed Table 3.1's inertias interpolated.
  REQUIRE(db.mass_properties());
  CHECK(db.mass_properties()->mass == Approx(10000.0 * 0.45359237));
  CHECK(db.mass_properties()->iyy == Approx(33459.0 + 1190.0 * 57.0 / 1014.0).margin(5e-4));
  CHECK(db.mass_properties()->source.find("seed Table 3.1") != std::string::npos);

  const auto file = tailsim::hdf5::File::open(out);
  const auto prov = file.root().open_group("provenance");
  const fs::path campaigns = kSource / "data/campaigns";
  CHECK(prov.read_string_attribute("campaign_sha256") == sha256sum(campaigns / "twin_otter.toml"));
  CHECK(prov.read_string_attribute("input_totals_sha256") ==
        sha256sum(campaigns / "reference_totals.csv"));
  CHECK(prov.read_string_attribute("input_section_data_sha256") ==
        sha256sum(kSource / "data/windtunnel/osu_twin_otter_synthetic.csv"));
  const auto options = nlohmann::json::parse(prov.read_string_attribute("build_options_json"));
  CHECK(options["options"]["iced_eta_factor"] == 1.2);
  CHECK(prov.read_string_attribute("tailsim_version").find('(') != std::string::npos);
}

TEST_CASE("tailsim build refuses an unknown campaign key, naming it, and writes nothing",
          "[cli][build]") {
  const TempDir dir;
  std::string campaign = read_text(kSource / "data/campaigns/twin_otter.toml");
  campaign.replace(campaign.find("drag_cl_min"), 11, "drag_cl_mni");
  // Inputs are relative to the campaign: point them at the shipped files.
  campaign.replace(campaign.find("\"../aircraft/"), 13,
                   std::string("\"").append((kSource / "data/aircraft/").string()));
  campaign.replace(campaign.find("\"reference_totals.csv\""), 22,
                   std::string("\"")
                       .append((kSource / "data/campaigns/reference_totals.csv").string())
                       .append("\""));
  const fs::path file = dir.write("bad.toml", campaign);
  const fs::path out = dir.path() / "c.h5";
  const auto r =
      run_tailsim(std::string("build ").append(quoted(file)).append(" --out ").append(quoted(out)));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("drag_cl_mni") != std::string::npos);
  CHECK(r.err.find("bad.toml") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("tailsim build refuses numbers outside their allowed ranges, naming file and key",
          "[cli][build]") {
  const TempDir dir;
  std::string shipped = read_text(kSource / "data/campaigns/twin_otter.toml");
  shipped.replace(shipped.find("\"reference_totals.csv\""), 22,
                  std::string("\"")
                      .append((kSource / "data/campaigns/reference_totals.csv").string())
                      .append("\""));
  shipped.replace(shipped.find("\"../windtunnel/"), 15,
                  std::string("\"").append((kSource / "data/windtunnel/").string()));
  shipped.replace(shipped.find("\"../aircraft/"), 13,
                  std::string("\"").append((kSource / "data/aircraft/").string()));
  const auto run = [&](const std::string& from, const std::string& to) {
    std::string campaign = shipped;
    REQUIRE(campaign.find(from) != std::string::npos);
    campaign.replace(campaign.find(from), from.size(), to);
    const fs::path out = dir.path() / "c.h5";
    const auto r = run_tailsim(std::string("build ")
                                   .append(quoted(dir.write("hostile.toml", campaign)))
                                   .append(" --out ")
                                   .append(quoted(out)));
    INFO(r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.err.find("hostile.toml:") != std::string::npos);
    CHECK_FALSE(fs::exists(out));
    return r.err;
  };
  // Once gigabytes, then a bare std::bad_alloc naming nothing.
  CHECK(run("alpha_extent_deg = 20.0", "alpha_extent_deg = 1e9")
            .find("channel 'alpha_extent_deg': alpha_extent_deg = 1e+09 is outside the allowed "
                  "range 1..90 deg") != std::string::npos);
  CHECK(run("alpha_step_deg = 1.0", "alpha_step_deg = 1e-9").find("'alpha_step_deg'") !=
        std::string::npos);
  // The aircraft file the campaign names, with a hostile wing: once an unrelated downwash
  // error naming no file; and 1e9 ft^2 once accepted.
  const auto hostile_aircraft = [&](const std::string& area) {
    std::string aircraft = read_text(kSource / "data/aircraft/dhc6_twin_otter.toml");
    aircraft.replace(aircraft.find("wing_area_ft2 = 420.0"), 21, "wing_area_ft2 = " + area);
    const fs::path f = dir.write("aircraft-hostile.toml", aircraft);
    const std::string err =
        run((kSource / "data/aircraft/dhc6_twin_otter.toml").string(), f.string());
    CHECK(err.find("aircraft-hostile.toml") != std::string::npos);
    return err;
  };
  CHECK(hostile_aircraft("-420.0").find("allowed range 5..21500 ft^2") != std::string::npos);
  CHECK(hostile_aircraft("1e9").find("'wing_area_ft2'") != std::string::npos);
  // Once accepted.
  CHECK(run("flap_deg = 10\n", "flap_deg = 0\n").find("flap 0 deg is listed twice") !=
        std::string::npos);
  CHECK(run("drag_cl_min = 0.2", "drag_cl_min = nan").find("'drag_cl_min'") != std::string::npos);
}

TEST_CASE("tailsim build: a missing campaign is bad input, a stray option bad usage",
          "[cli][build]") {
  const TempDir dir;
  CHECK(run_tailsim(std::string("build ").append(quoted(dir.path() / "none.toml"))).exit_code == 1);
  CHECK(run_tailsim("build --no-such-option").exit_code == 2);
}

TEST_CASE("the shipped campaign's candidate gives back its totals through the build-up",
          "[cli][build]") {
  const TempDir dir;
  const fs::path out = dir.path() / "c.h5";
  const std::string cmd = std::string("cd ")
                              .append(quoted(kSource))
                              .append(" && '")
                              .append(TAILSIM_EXE)
                              .append("' build --out ")
                              .append(quoted(out))
                              .append(" > /dev/null");
  REQUIRE(std::system(cmd.c_str()) == 0);
  const tailsim::AeroDatabase db = tailsim::read_aero_database(out);
  const auto totals = tailsim::database_builder::read_estimated_totals_csv(
      kSource / "data/campaigns/reference_totals.csv");
  const double v = 60.0, qbar = 0.5 * v * v, qs = qbar * db.wing().area;
  double worst = 0.0;
  for (const auto& c : totals.configurations)
    for (const auto& p : c.points) {
      if (p.alpha < c.alpha_min || p.alpha > c.alpha_max) continue;
      const double eps = db.downwash().epsilon(p.alpha, c.flap, c.thrust_coefficient, v);
      const auto b = tailsim::simulator::aero_buildup(
          db, tailsim::simulator::FlightCondition<double>{v, p.alpha, 0, 0, 0, 0, qbar},
          tailsim::simulator::ControlSurfaces<double>{p.elevator, 0, 0},
          tailsim::simulator::AeroConfiguration<double>{c.flap, c.thrust_coefficient,
                                                        tailsim::IceState::clean},
          eps);
      const double cx = (b.wrench.force.x() - b.thrust) / qs, cz = b.wrench.force.z() / qs;
      const double cm = b.wrench.moment.y() / (qs * db.wing().chord);
      // Relative to the total, or to 0.01 where the total is ~0 (Cm at trim).
      for (const auto& [got, want] :
           {std::pair{cx, p.cx.value}, {cz, p.cz.value}, {cm, p.cm.value}})
        worst = std::max(worst, std::abs(got - want) / std::max(std::abs(want), 0.01));
    }
  CHECK(worst < 1e-9);
}

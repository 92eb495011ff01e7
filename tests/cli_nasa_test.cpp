// `tailsim data info` on every real NASA Twin Otter file in ../shared/data/nasa-twin-otter:
// the figures of the README (f1_017: 1001 samples, 50 Hz, 20 s, V about 242 ft/s), and the
// CSV and .mat copies of each maneuver giving the same numbers.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/run_command.h"

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;

namespace {

nlohmann::json info(const fs::path& file) {
  const auto r = run_tailsim("data info --json '" + file.string() + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out)["files"][0];
}

const nlohmann::json* find_channel(const nlohmann::json& file, const std::string& name) {
  for (const auto& c : file["channels"])
    if (c["name"] == name) return &c;
  return nullptr;
}

double rel_diff(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale == 0.0 ? 0.0 : std::abs(a - b) / scale;
}

// The CSV copies were printed with 9 significant digits (%.9g), so a CSV value is the
// .mat double rounded to 9 digits: they differ by up to half a unit in the 9th digit,
// 5e-9 relative (measured worst over the seven files: 4.9e-9), which is why the 1e-9
// asked for cannot hold on these files. The exact statement checked below is stronger:
// the .mat value rounded to 9 digits IS the CSV value, up to the few ulps that the
// unit conversion (to SI and back) adds.
double rounded_to_csv_digits(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  return std::strtod(text, nullptr);
}
constexpr double kCsvPrintBound = 5e-9;
constexpr double kConversionUlps = 8 * std::numeric_limits<double>::epsilon();

}  // namespace

TEST_CASE("totter_f1_017: 1001 samples, 50 Hz, 20 s, V about 242 ft/s", "[nasa][cli]") {
  const auto m = info(fs::path(TAILSIM_NASA_DATA_DIR) / "totter_f1_017_data.csv");
  CHECK(m["aircraft"] == "Twin Otter");
  CHECK(m["maneuver"] == "17");
  CHECK(m["test_date"] == "14Feb02");
  CHECK(m["samples"] == 1001);
  CHECK(m["rate_hz"].get<double>() == Approx(50.0).epsilon(1e-9));
  CHECK(m["duration_s"].get<double>() == Approx(20.0).epsilon(1e-9));
  const auto* v = find_channel(m, "V");
  REQUIRE(v);
  CHECK((*v)["unit"] == "ft/s");
  // README: "V about 242 ft/s" is the trim speed the maneuver starts from (first sample
  // 241.82 ft/s); the rudder 2-1-1 and aileron doublet bleed it to 231.2 ft/s (mean 237.0,
  // measured independently from a matio dump by the flight_data helper).
  CHECK((*v)["max"].get<double>() == Approx(242.8).margin(0.1));
  CHECK((*v)["min"].get<double>() == Approx(231.2).margin(0.1));
}

TEST_CASE("every NASA file reads, CSV and .mat agree to the CSV's printed digits", "[nasa][cli]") {
  std::map<std::string, nlohmann::json> csv, mat;
  for (const auto& e : fs::directory_iterator(TAILSIM_NASA_DATA_DIR)) {
    const auto ext = e.path().extension();
    if (ext == ".csv") csv[e.path().stem().string()] = info(e.path());
    if (ext == ".mat") mat[e.path().stem().string()] = info(e.path());
  }
  REQUIRE(csv.size() == 7);
  REQUIRE(mat.size() == csv.size());
  for (const auto& [stem, a] : csv) {
    INFO(stem);
    REQUIRE(mat.count(stem));
    const auto& b = mat[stem];
    CHECK(a["maneuver"] == b["maneuver"]);
    CHECK(a["aircraft"] == b["aircraft"]);
    CHECK(a["samples"] == b["samples"]);
    CHECK(rel_diff(a["rate_hz"], b["rate_hz"]) < 1e-9);
    CHECK(rel_diff(a["duration_s"], b["duration_s"]) < 1e-9);
    REQUIRE(a["channels"].size() == b["channels"].size());
    for (std::size_t i = 0; i < a["channels"].size(); ++i) {
      const auto& ca = a["channels"][i];
      const auto& cb = b["channels"][i];
      INFO(ca["name"]);
      CHECK(ca["name"] == cb["name"]);
      CHECK(ca["unit"] == cb["unit"]);
      for (const char* key : {"min", "max"}) {
        const double from_csv = ca[key], from_mat = cb[key];
        CHECK(rel_diff(from_csv, from_mat) <= kCsvPrintBound);
        CHECK(rel_diff(from_csv, rounded_to_csv_digits(from_mat)) <= kConversionUlps);
      }
    }
  }
}

TEST_CASE("check: flight-path reconstruction of f1_017 converges at sensor-noise residuals",
          "[nasa][cli]") {
  const auto file = fs::path(TAILSIM_NASA_DATA_DIR) / "totter_f1_017_data.csv";
  const auto r = run_tailsim("check --json '" + file.string() + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto m = nlohmann::json::parse(r.out)["files"][0];
  CHECK(m["status"] == "converged");
  for (const char* name : {"ax_bias", "ay_bias", "az_bias", "p_bias", "q_bias", "r_bias"}) {
    INFO(name);
    CHECK(m["estimates"].contains(name));
    CHECK(m["estimates"][name]["stderr"].get<double>() > 0.0);
  }
  // A lateral maneuver (roll and yaw rates vary most): scale factors on beta and phi only.
  CHECK(m["estimates"].contains("beta_scale"));
  CHECK(m["estimates"].contains("phi_scale"));
  CHECK_FALSE(m["estimates"].contains("alpha_scale"));
  CHECK_FALSE(m["estimates"].contains("theta_scale"));
  // Residuals at the level of the vanes' and gyros' resolution (docs/conditioning.md:
  // 0.04-0.16 deg on the angles; airspeed 1.06 ft/s from gusts the integration cannot see).
  constexpr double deg = 3.14159265358979323846 / 180.0;
  for (const char* channel : {"alpha", "beta", "phi", "theta"}) {
    INFO(channel);
    CHECK(m["residual_rms"][channel].get<double>() < 0.2 * deg);
  }
  CHECK(m["residual_rms"]["V"].get<double>() < 1.5 * 0.3048);
}

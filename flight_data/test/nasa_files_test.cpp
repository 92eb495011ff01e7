// The real NASA Twin Otter maneuvers (README.md in TAILSIM_NASA_DATA_DIR): every CSV and
// SIDPAC .mat reads with the default checks, the two copies of each maneuver agree, and
// SI conversions match published conversion factors.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "flight_data/csv_reader.h"
#include "flight_data/read_maneuver.h"
#include "flight_data/sidpac_mat_reader.h"

namespace tailsim::flight_data {
namespace {

const std::filesystem::path kData = TAILSIM_NASA_DATA_DIR;

const char* const kStems[] = {
    "oe_lon_demo_data",   "totter_9752ed20_data",    "totter_demo_data", "totter_f1_014_data",
    "totter_f1_017_data", "totter_lon_020213f1_017", "totter_pred_data"};

// The CSV export printed 9 significant digits (%.9g; measured over all 7 files: largest
// relative difference to the .mat 4.94e-9). Rounding to 9 digits moves a value by at most
// half a unit in the 9th digit, 5e-9 relative; both sides then take one rounding in the
// SI conversion (2 eps).
constexpr double kPrintedDigits = 5e-9 + 2 * std::numeric_limits<double>::epsilon();

// Published factors, 7 digits (NIST SP 811, Appendix B.8).
constexpr double kPsfToPa = 47.88026;
constexpr double kSlugToKg = 14.59390;
constexpr double kSlugPerFt3ToKgPerM3 = 515.3788;
constexpr double kSevenDigits = 1e-6;

double mean(std::span<const double> x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

TEST_CASE("every NASA CSV and .mat file reads, and both copies agree", "[nasa]") {
  for (const char* stem : kStems) {
    INFO(stem);
    const Maneuver csv = read_csv(kData / (std::string(stem) + ".csv"));
    const Maneuver mat = read_sidpac_mat(kData / (std::string(stem) + ".mat"));

    REQUIRE(csv.channels().size() == mat.channels().size());
    REQUIRE(csv.samples() == mat.samples());
    double worst = 0.0;
    for (std::size_t i = 0; i < csv.channels().size(); ++i) {
      const Channel& a = csv.channels()[i];
      const Channel& b = mat.channels()[i];
      INFO(a.name);
      REQUIRE(a.name == b.name);
      CHECK(a.unit.text == b.unit.text);
      for (std::size_t s = 0; s < a.si.size(); ++s) {
        if (b.si[s] != 0.0) worst = std::max(worst, std::abs(a.si[s] / b.si[s] - 1.0));
        if (std::abs(a.si[s] - b.si[s]) > kPrintedDigits * std::abs(b.si[s])) {
          FAIL_CHECK("sample " << s << ": csv " << a.si[s] << ", mat " << b.si[s]);
        }
      }
    }
    CHECK(worst <= kPrintedDigits);
    CHECK(worst > 0.0);  // the CSV really is the rounded copy

    const Metadata& c = csv.metadata();
    const Metadata& m = mat.metadata();
    CHECK(c.maneuver_id == m.maneuver_id);
    CHECK(c.aircraft == m.aircraft);
    CHECK(c.test_date == m.test_date);
    CHECK(c.description == m.description);
    CHECK(c.configuration.ice == m.configuration.ice);
    CHECK(c.configuration.flap_rad.has_value() == m.configuration.flap_rad.has_value());
    REQUIRE(c.configuration.thrust_coefficient.has_value() ==
            m.configuration.thrust_coefficient.has_value());
    if (c.configuration.thrust_coefficient) {
      CHECK(*c.configuration.thrust_coefficient ==
            Approx(*m.configuration.thrust_coefficient).epsilon(kPrintedDigits));
    }
    REQUIRE(c.reference_geometry);
    REQUIRE(m.reference_geometry);
    CHECK(c.reference_geometry->area_m2 ==
          Approx(m.reference_geometry->area_m2).epsilon(kPrintedDigits));
    REQUIRE(c.mass_properties);
    REQUIRE(m.mass_properties);
    // A mean of N rounded values: the rounding errors average but are bounded alike.
    CHECK(c.mass_properties->mass_kg == Approx(m.mass_properties->mass_kg).epsilon(kPrintedDigits));
  }
}

TEST_CASE("totter_f1_017: 1001 samples at 50 Hz over 20 s", "[nasa]") {
  const std::vector<Maneuver> read = read_maneuvers(kData / "totter_f1_017_data.csv");
  REQUIRE(read.size() == 1);
  const Maneuver& m = read.front();
  CHECK(m.metadata().maneuver_id == "17");
  CHECK(m.metadata().aircraft == "Twin Otter");
  CHECK(m.metadata().description == "0 alpha, rdr 2-1-1, ail dblet");
  CHECK(m.samples() == 1001);
  // t is printed with 9 digits (0.02 k), so steps are 0.02 within ~1e-13 s.
  CHECK(m.sample_interval_s() == Approx(0.02).epsilon(1e-10));
  CHECK(m.rate_hz() == Approx(50.0).epsilon(1e-10));
  CHECK(m.duration_s() == Approx(20.0).epsilon(1e-12));

  const Channel& v = m.channel("V");
  CHECK(v.unit.text == "ft/s");
  // README: "V ≈ 242 ft/s" is the trim speed at the start (printed 241.822831); over the
  // maneuver V falls to 231 ft/s. Mean 237.020014 ft/s computed from the .mat by a
  // separate script (matio dump, Python sum), 9 digits.
  CHECK(v.si[0] == 241.822831 * 0.3048);  // ft = 0.3048 m exactly, the same one rounding
  CHECK(v.in_source_unit()[0] == Approx(242.0).margin(0.5));
  CHECK(mean(v.in_source_unit()) == Approx(237.020014).epsilon(1e-8));
}

TEST_CASE("NASA values convert to SI by published factors", "[nasa]") {
  const Maneuver m = read_csv(kData / "totter_f1_017_data.csv");
  // First row of the file: alpha 0.091725 deg, qbar 58.6944 lbf/ft2, rho 0.002007
  // slug/ft3, mass 339.3391 slug, S 422.483473 ft2, az -1.019556 g.
  // pi to 15 digits, independent of units::kDegree: 1e-15 relative.
  CHECK(m.values("alpha")[0] == Approx(0.091725 * 3.14159265358979 / 180).epsilon(1e-14));
  CHECK(m.values("qbar")[0] == Approx(58.6944 * kPsfToPa).epsilon(kSevenDigits));
  CHECK(m.values("rho")[0] == Approx(0.002007 * kSlugPerFt3ToKgPerM3).epsilon(kSevenDigits));
  CHECK(m.values("mass")[0] == Approx(339.3391 * kSlugToKg).epsilon(kSevenDigits));
  CHECK(m.values("az")[0] == Approx(-1.019556 * 9.80665).epsilon(1e-15));
  REQUIRE(m.metadata().reference_geometry);
  CHECK(m.metadata().reference_geometry->area_m2 ==
        Approx(422.483473 * 0.3048 * 0.3048).epsilon(1e-15));
  CHECK(m.metadata().reference_geometry->span_m == Approx(64.993436 * 0.3048).epsilon(1e-15));
}

TEST_CASE("NASA metadata: empty '[]' ids fall back to the stem, flaps where recorded", "[nasa]") {
  for (const char* ext : {".csv", ".mat"}) {
    INFO(ext);
    const Maneuver m = read_maneuvers(kData / (std::string("totter_9752ed20_data") + ext))[0];
    CHECK(m.metadata().maneuver_id == "totter_9752ed20_data");
    CHECK(m.metadata().test_date.empty());
    CHECK(!m.has("psi"));
    REQUIRE(m.metadata().configuration.flap_rad);
    // Mean te_flap 0.520810852 deg, computed from the .mat by a separate script (matio
    // dump, Python sum); the CSV's 9 printed digits keep that to 5e-9.
    CHECK(*m.metadata().configuration.flap_rad ==
          Approx(0.520810852 * 3.14159265358979 / 180).epsilon(1e-8));
    CHECK(m.sample_interval_s() == Approx(0.01).epsilon(1e-10));
  }
  const Maneuver demo = read_sidpac_mat(kData / "totter_demo_data.mat");
  CHECK(demo.metadata().maneuver_id == "lon_020213f1_018");
  CHECK(demo.samples() == 401);
  const Maneuver oe = read_sidpac_mat(kData / "oe_lon_demo_data.mat");
  CHECK(oe.metadata().maneuver_id == "oe_lon_demo_data");
  CHECK(oe.samples() == 376);
  CHECK(!oe.has("CYw"));  // all zero in the 79-column file
}

}  // namespace
}  // namespace tailsim::flight_data

// The shipped SYNTHETIC trainer tailplane data (data/windtunnel/trainer_tail_synthetic.csv,
// not a real aircraft) against the published-like features it is made to have
// (synthetic/section_data.h): every feature is read off the data (min Cl, least-squares
// lines), never from the generator's constants.

#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "core/units.h"
#include "flight_data/test/test_support.h"
#include "synthetic/section_data.h"
#include "windtunnel_data/section_csv.h"
#include "windtunnel_data/section_features.h"

namespace tailsim::synthetic {
using namespace windtunnel_data;

namespace {

using units::deg_to_rad;
using units::rad_to_deg;

const std::filesystem::path kShipped =
    std::filesystem::path(TAILSIM_SOURCE_DIR) / "data/windtunnel/trainer_tail_synthetic.csv";

const SectionDataSet& shipped() {
  static const SectionDataSet data = read_section_csv(kShipped);
  return data;
}

const SectionRun& find(const std::string& ice, double knots, double elevator_deg) {
  for (const SectionRun& r : shipped().runs)
    if (r.ice == ice && std::abs(r.speed / units::kKnot - knots) < 0.5 &&
        std::abs(rad_to_deg(r.elevator) - elevator_deg) < 0.01)
      return r;
  throw std::runtime_error(fmt::format("no run {} {} kt {} deg", ice, knots, elevator_deg));
}

double value_at(const SectionRun& r, const std::vector<double>& y, double alpha_deg) {
  for (std::size_t k = 0; k < r.alpha.size(); ++k)
    if (std::abs(rad_to_deg(r.alpha[k]) - alpha_deg) < 1e-4) return y[k];
  throw std::runtime_error(fmt::format("run {} has no point at {} deg", r.id, alpha_deg));
}

}  // namespace

TEST_CASE("the trainer's data set is what the generator makes, byte for byte", "[synthetic]") {
  const flight_data::test::TempDir dir;
  const auto out = dir.path() / "trainer_tail_synthetic.csv";
  const std::string command =
      fmt::format("'{}' --aircraft trainer '{}'", TAILSIM_GENERATOR_EXE, out.string());
  REQUIRE(std::system(command.c_str()) == 0);
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(bytes(out) == bytes(kShipped));
}

TEST_CASE("the trainer's data set is labelled synthetic, not a real aircraft, and complete",
          "[synthetic]") {
  const SectionDataSet& data = shipped();
  CHECK(data.title.find("SYNTHETIC") != std::string::npos);
  CHECK(data.title.find("not a real aircraft") != std::string::npos);
  CHECK(data.runs.size() == 2 * 2 * 6);  // 2 speeds x 2 ice shapes x 6 deflections
  for (const SectionRun& r : data.runs) {
    CHECK(r.provenance.synthetic);
    CHECK(r.provenance.source.find("not a real aircraft") != std::string::npos);
  }
  for (const double de : {-25.0, -15.0, -5.0, 0.0, 10.0, 20.0})
    for (const char* ice : {"clean", "glaze"}) CHECK_NOTHROW(find(ice, 90, de));
  CHECK(synthetic_trainer_tail() == synthetic_trainer_tail());
}

TEST_CASE("trainer: stalls and the symmetric section at de = 0, 90 kt", "[synthetic]") {
  // Clean: Clmax -1.15 at -14 deg; glaze: -0.48 at -6 deg; glaze at de = -15: -1.00 at -3.5.
  struct Feature {
    const char* ice;
    double de, cl, alpha_deg;
  };
  for (const Feature f : {Feature{"clean", 0, -1.15, -14.0}, Feature{"glaze", 0, -0.48, -6.0},
                          Feature{"glaze", -15, -1.00, -3.5}}) {
    INFO(f.ice << " " << f.de);
    const StallPoint s = download_stall(find(f.ice, 90, f.de));
    CHECK(s.cl == Approx(f.cl).margin(0.005));
    CHECK(rad_to_deg(s.alpha) == Approx(f.alpha_deg).margin(0.05));
  }
  // Symmetric: no lift and no moment at zero alpha and deflection (noise sigma 2e-4).
  const SectionRun& r = find("clean", 90, 0);
  CHECK(std::abs(value_at(r, r.cl, 0.0)) < 1e-3);
  CHECK(std::abs(value_at(r, r.cm, 0.0)) < 1e-3);
  // Cl,alpha 0.095 /deg over the linear range.
  const LineFit lift = fit_line(r.alpha, r.cl, deg_to_rad(-11), deg_to_rad(6));
  CHECK(lift.slope * units::kDegree == Approx(0.095).margin(0.001));
}

TEST_CASE("trainer: the low speed stalls 1.5 deg higher, clean", "[synthetic]") {
  const double fast = rad_to_deg(download_stall(find("clean", 90, 0)).alpha);
  const double slow = rad_to_deg(download_stall(find("clean", 55, 0)).alpha);
  CHECK(slow - fast == Approx(1.5).margin(0.05));
}

TEST_CASE("trainer: hinge moments restore at every deflection, clean and iced", "[synthetic]") {
  // Ch at alpha = 0 falls as de rises, and Ch,alpha < 0 over the linear range.
  for (const char* ice : {"clean", "glaze"}) {
    double previous = INFINITY;
    for (const double de : {-25.0, -15.0, -5.0, 0.0, 10.0, 20.0}) {
      INFO(ice << " " << de);
      const SectionRun& r = find(ice, 90, de);
      const double ch0 = value_at(r, r.ch, 0.0);
      CHECK(ch0 < previous);
      previous = ch0;
      CHECK(fit_line(r.alpha, r.ch, deg_to_rad(-1), deg_to_rad(2)).slope < 0.0);
    }
  }
}

TEST_CASE("trainer: glaze ice raises Ch over clean by 0.06 at alpha -15, de +20", "[synthetic]") {
  const SectionRun& clean = find("clean", 90, 20);
  const SectionRun& glaze = find("glaze", 90, 20);
  const double excess = value_at(glaze, glaze.ch, -15.0) - value_at(clean, clean.ch, -15.0);
  CHECK(excess == Approx(0.06).margin(0.001));
}

}  // namespace tailsim::synthetic

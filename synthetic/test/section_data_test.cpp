// The shipped SYNTHETIC data set against the published features of the OSU Twin Otter
// tailplane tests (Hiltner 1998 §3.2.1, Appendix D; reference-facts §2-3). Every feature
// is read off the data (min Cl, least-squares lines), never from the generator's constants.

#include "synthetic/section_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/units.h"
#include "flight_data/test/test_support.h"
#include "windtunnel_data/section_csv.h"
#include "windtunnel_data/section_features.h"
#include "windtunnel_data/section_hdf5.h"

namespace tailsim::synthetic {
using namespace windtunnel_data;

namespace {

using units::deg_to_rad;
using units::rad_to_deg;

const std::filesystem::path kShipped =
    std::filesystem::path(TAILSIM_SOURCE_DIR) / "data/windtunnel/osu_twin_otter_synthetic.csv";

const SectionDataSet& shipped() {
  static const SectionDataSet data = read_section_csv(kShipped);
  return data;
}

const SectionRun& find(const std::string& ice, double knots, double elevator_deg) {
  for (const SectionRun& r : shipped().runs) {
    if (r.ice == ice && std::abs(r.speed / units::kKnot - knots) < 0.5 &&
        std::abs(rad_to_deg(r.elevator) - elevator_deg) < 0.01) {
      return r;
    }
  }
  throw std::runtime_error(fmt::format("no run {} {} kt {} deg", ice, knots, elevator_deg));
}

double value_at(const SectionRun& r, const std::vector<double>& y, double alpha_deg) {
  for (std::size_t k = 0; k < r.alpha.size(); ++k) {
    // Alpha is printed to 6 significant digits in the CSV.
    if (std::abs(rad_to_deg(r.alpha[k]) - alpha_deg) < 1e-4) return y[k];
  }
  throw std::runtime_error(fmt::format("run {} has no point at {} deg", r.id, alpha_deg));
}

// Appendix D linear ranges (deg) per deflection -26.6, -20, -10, 0, 10, 14.2.
struct LinearRange {
  double elevator, lo, hi, cl_alpha, ch_alpha, ch_at_zero;
};
constexpr LinearRange kBaselineD[] = {
    {-26.6, -12, 4, 0.0527, -0.00352, 0.0531}, {-20.0, -12, 8, 0.0547, -0.00280, 0.0449},
    {-10.0, -15, 4, 0.0621, -0.00334, 0.0529}, {0.0, -15, 4, 0.0797, -0.00278, 0.0097},
    {10.0, -12, 4, 0.0960, -0.00232, 0.0613},  {14.2, -12, 4, 0.0917, -0.00162, 0.0659}};
constexpr LinearRange kLewiceD[] = {
    {-26.6, -2, 4, 0.0618, -0.00211, 0.0473}, {-20.0, -2, 8, 0.0673, -0.00535, 0.0427},
    {-10.0, -4, 4, 0.0767, -0.01200, 0.0517}, {0.0, -6, 4, 0.0831, -0.00936, 0.0161},
    {10.0, -8, 0, 0.0916, -0.00230, 0.0518},  {14.2, -8, 0, 0.0877, -0.00378, 0.0643}};

const LinearRange& appendix_d(const std::string& ice, double elevator_deg) {
  const auto& table = ice == "baseline" ? kBaselineD : kLewiceD;
  for (const LinearRange& row : table) {
    if (row.elevator == elevator_deg) return row;
  }
  throw std::runtime_error("no Appendix D row");
}

// Ch minus its straight line over the Appendix D linear range: the hinge-moment break.
std::vector<double> hinge_excess(const SectionRun& r) {
  const LinearRange& d = appendix_d(r.ice, std::round(rad_to_deg(r.elevator) * 10) / 10);
  const LineFit line = fit_line(r.alpha, r.ch, deg_to_rad(d.lo), deg_to_rad(d.hi));
  std::vector<double> excess;
  for (std::size_t k = 0; k < r.alpha.size(); ++k) {
    excess.push_back(r.ch[k] - line.intercept - line.slope * r.alpha[k]);
  }
  return excess;
}

struct HingeRise {
  double size;       // largest excess within 4 deg past stall
  double width_deg;  // from the last point below 10 % of it to the first at 90 %
};

HingeRise hinge_rise(const SectionRun& r) {
  const std::vector<double> excess = hinge_excess(r);
  const double stall = download_stall(r).alpha;
  HingeRise rise{0.0, 0.0};
  for (std::size_t k = 0; k < r.alpha.size(); ++k) {
    if (r.alpha[k] >= stall - deg_to_rad(4.0) && r.alpha[k] <= stall) {
      rise.size = std::max(rise.size, excess[k]);
    }
  }
  double below = 0.0, reached = 0.0;
  // Walk down in alpha from the linear range: the last point under 10 %, first over 90 %.
  for (std::size_t k = r.alpha.size(); k-- > 0;) {
    if (r.alpha[k] > stall + deg_to_rad(4.0)) continue;
    if (excess[k] < 0.1 * rise.size && reached == 0.0) below = r.alpha[k];
    if (excess[k] >= 0.9 * rise.size && reached == 0.0) reached = r.alpha[k];
  }
  rise.width_deg = rad_to_deg(below - reached);
  return rise;
}

TEST_CASE("the shipped data set is what the generator makes, byte for byte", "[synthetic]") {
  const flight_data::test::TempDir dir;
  const auto out = dir.path() / "osu_twin_otter_synthetic.csv";
  const std::string command = fmt::format("'{}' '{}'", TAILSIM_GENERATOR_EXE, out.string());
  REQUIRE(std::system(command.c_str()) == 0);
  const auto bytes = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string regenerated = bytes(out);
  CHECK(regenerated.size() > 100000);
  CHECK(regenerated == bytes(kShipped));
}

TEST_CASE("the data set is labelled synthetic and complete", "[synthetic]") {
  const SectionDataSet& data = shipped();
  CHECK(data.title.find("SYNTHETIC") != std::string::npos);
  CHECK(data.runs.size() == 2 * 3 * 6);  // 2 speeds x 3 ice shapes x 6 deflections
  for (const SectionRun& r : data.runs) {
    CHECK(r.provenance.synthetic);
    CHECK(r.provenance.seed == 1998u);
    CHECK(r.provenance.source.find("SYNTHETIC") != std::string::npos);
    CHECK(rad_to_deg(r.alpha.front()) == Approx(-24));
    CHECK(rad_to_deg(r.alpha.back()) == Approx(12));
  }
  // The same options give the same data (the generator is deterministic in memory too).
  CHECK(synthetic_osu_twin_otter() == synthetic_osu_twin_otter());
  CHECK_FALSE(synthetic_osu_twin_otter({7, true}) == synthetic_osu_twin_otter({8, true}));
}

TEST_CASE("the data set's HDF5 form reads back bit-exactly", "[synthetic]") {
  const flight_data::test::TempDir dir;
  const SectionDataSet data = synthetic_osu_twin_otter();
  write_section_hdf5(dir.path() / "osu.h5", data);
  SectionDataSet back = read_section_hdf5(dir.path() / "osu.h5");
  // The reader sorts runs by id.
  SectionDataSet sorted = data;
  std::sort(sorted.runs.begin(), sorted.runs.end(),
            [](const SectionRun& a, const SectionRun& b) { return a.id < b.id; });
  CHECK(back == sorted);
}

TEST_CASE("Clmax and stall alpha per ice shape at de = 0, 100 kt", "[synthetic]") {
  // Published: Baseline -1.30 at -18.6 deg; S&C -0.64, LEWICE -0.60 at about -8.2 deg.
  // Tolerance: half the last printed digit (0.005 in Cl, 0.05 deg); the data's noise
  // (sigma 2e-4 in Cl) is far inside it.
  struct Feature {
    const char* ice;
    double cl_max, alpha_deg;
  };
  for (const Feature f : {Feature{"baseline", -1.30, -18.6}, Feature{"S&C", -0.64, -8.2},
                          Feature{"LEWICE", -0.60, -8.2}}) {
    INFO(f.ice);
    const StallPoint s = download_stall(find(f.ice, 100, 0));
    CHECK(s.cl == Approx(f.cl_max).margin(0.005));
    CHECK(rad_to_deg(s.alpha) == Approx(f.alpha_deg).margin(0.05));
  }
}

TEST_CASE("LEWICE at de = -20: Cl = -1.21 at alpha = -4.32 deg", "[synthetic]") {
  const StallPoint s = download_stall(find("LEWICE", 100, -20));
  CHECK(s.cl == Approx(-1.21).margin(0.005));                 // printed to 0.01
  CHECK(rad_to_deg(s.alpha) == Approx(-4.32).margin(0.005));  // printed to 0.01 deg
}

TEST_CASE("at 60 kt the Baseline stalls about 2 deg higher than at 100 kt", "[synthetic]") {
  // Seed: "a 2 deg increase in alpha_stall at 60 kt" (algebraic, as the seed uses
  // "increased" for -18.6 -> -8.2), less download lift at the lower speed, and little
  // speed effect for LEWICE. Tolerance: "2 deg" printed to one digit, so +-0.5 deg.
  const StallPoint fast = download_stall(find("baseline", 100, 0));
  const StallPoint slow = download_stall(find("baseline", 60, 0));
  CHECK(rad_to_deg(slow.alpha - fast.alpha) == Approx(2.0).margin(0.5));
  CHECK(slow.cl > fast.cl);
  const StallPoint iced_fast = download_stall(find("LEWICE", 100, 0));
  const StallPoint iced_slow = download_stall(find("LEWICE", 60, 0));
  CHECK(std::abs(rad_to_deg(iced_slow.alpha - iced_fast.alpha)) < 0.5);
  CHECK(find("baseline", 60, 0).reynolds == Approx(2.7e6).epsilon(1e-6));
  CHECK(find("baseline", 100, 0).reynolds == Approx(4.8e6).epsilon(1e-6));
}

TEST_CASE("lift-curve slopes and hinge constants match Appendix D at 100 kt", "[synthetic]") {
  // Least-squares lines over Appendix D's linear ranges. Tolerance: half the last printed
  // digit plus four standard errors of the fit (the noise).
  for (const char* ice : {"baseline", "LEWICE"}) {
    for (const LinearRange& d : std::string(ice) == "baseline" ? kBaselineD : kLewiceD) {
      INFO(ice << " de = " << d.elevator);
      const SectionRun& r = find(ice, 100, d.elevator);
      const double lo = deg_to_rad(d.lo), hi = deg_to_rad(d.hi);
      const LineFit lift = fit_line(r.alpha, r.cl, lo, hi);
      CHECK(lift.slope * units::kDegree ==
            Approx(d.cl_alpha).margin(0.00005 + 4 * lift.slope_error * units::kDegree));
      const LineFit ch = fit_line(r.alpha, r.ch, lo, hi);
      CHECK(ch.slope * units::kDegree ==
            Approx(d.ch_alpha).margin(0.000005 + 4 * ch.slope_error * units::kDegree));
      CHECK(ch.intercept == Approx(d.ch_at_zero).margin(0.00005 + 4 * ch.intercept_error));
    }
  }
}

TEST_CASE("elevator trends: lift rises with de, less per degree at large de", "[synthetic]") {
  for (const char* ice : {"baseline", "S&C", "LEWICE"}) {
    INFO(ice);
    const auto cl0 = [&](double de) {
      const SectionRun& r = find(ice, 100, de);
      return value_at(r, r.cl, 0.0);
    };
    const auto stall = [&](double de) { return download_stall(find(ice, 100, de)).alpha; };
    CHECK(cl0(-26.6) < cl0(-20));
    CHECK(cl0(-20) < cl0(-10));
    CHECK(cl0(-10) < cl0(0));
    CHECK(cl0(0) < cl0(10));
    CHECK(cl0(10) < cl0(14.2));
    // Effectiveness per degree: smaller at the ends than about neutral.
    const double middle = (cl0(10) - cl0(-10)) / 20.0;
    CHECK((cl0(-20) - cl0(-26.6)) / 6.6 < middle);
    CHECK((cl0(14.2) - cl0(10)) / 4.2 < middle);
    // Seed: stall alpha rises for negative de, falls for positive de.
    CHECK(stall(-20) > stall(0));
    CHECK(stall(14.2) < stall(0));
  }
}

TEST_CASE("ice raises the hinge moment about 0.02 at stall: S&C abrupt, LEWICE gradual",
          "[synthetic]") {
  // Seed Fig. 3.8: "approximate dCh = 0.02 increase at stall"; one printed digit, so the
  // size within +-0.005. Abrupt: complete within 1 deg; gradual: over more than 2.5 deg.
  const HingeRise sc = hinge_rise(find("S&C", 100, 0));
  const HingeRise lewice = hinge_rise(find("LEWICE", 100, 0));
  CHECK(sc.size == Approx(0.02).margin(0.005));
  CHECK(lewice.size == Approx(0.02).margin(0.005));
  CHECK(sc.width_deg <= 1.0);
  CHECK(lewice.width_deg >= 2.5);
  // The clean section has no such rise (its Ch flattens past stall: below its line).
  CHECK(hinge_rise(find("baseline", 100, 0)).size < 0.002);
}

TEST_CASE("LEWICE at de = -20: the +0.02 hinge rise begins at alpha = -2.3 deg", "[synthetic]") {
  const SectionRun& r = find("LEWICE", 100, -20);
  const std::vector<double> excess = hinge_excess(r);
  // Before the rise the excess is noise (sigma 1e-4): under 1e-3 (10 sigma); one degree
  // later it has begun (above 1e-3).
  CHECK(std::abs(value_at(r, excess, -2.3)) < 1e-3);
  CHECK(value_at(r, excess, -3.0) > 1e-3);
  CHECK(hinge_rise(r).size == Approx(0.02).margin(0.005));
}

TEST_CASE("LEWICE at de = +14.2: peak hinge excess over clean 0.05 at alpha = -14 deg",
          "[synthetic]") {
  const SectionRun& iced = find("LEWICE", 100, 14.2);
  const SectionRun& clean = find("baseline", 100, 14.2);
  double peak = -1.0, peak_alpha = 0.0;
  for (std::size_t k = 0; k < iced.alpha.size(); ++k) {
    const double a = rad_to_deg(iced.alpha[k]);
    if (std::abs(a - std::round(a)) > 1e-4) continue;  // points both runs have
    double clean_ch = 0.0;
    try {
      clean_ch = value_at(clean, clean.ch, a);
    } catch (const std::runtime_error&) {
      continue;
    }
    if (iced.ch[k] - clean_ch > peak) {
      peak = iced.ch[k] - clean_ch;
      peak_alpha = a;
    }
  }
  CHECK(peak == Approx(0.05).margin(0.005));        // one printed digit
  CHECK(peak_alpha == Approx(-14.0).margin(0.05));  // printed to 0.1 deg
}

TEST_CASE("post-stall lift recovers smoothly and drag rises", "[synthetic]") {
  for (const SectionRun& r : shipped().runs) {
    INFO(r.id);
    const StallPoint s = download_stall(r);
    CHECK(r.cl.front() > s.cl + 0.01);  // alpha = -24: past stall, less download
    for (std::size_t k = 1; k < r.cl.size(); ++k) {
      // No jumps: at most the steepest linear slope (0.096/deg) times the 1-deg step,
      // with margin for the rounding near stall.
      CHECK(std::abs(r.cl[k] - r.cl[k - 1]) < 0.12);
    }
    CHECK(r.cd.front() > value_at(r, r.cd, 0.0) + 0.03);  // separated-flow drag at -24
  }
}

}  // namespace
}  // namespace tailsim::synthetic

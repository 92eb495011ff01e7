// Output error on the real NASA Twin Otter data against SIDPAC's published results
// (../shared/data/nasa-twin-otter/README.md; setup ../shared/docs/sidpac-oe-setup.md).
// The figures are printed so a run documents them (docs/output-error.md quotes them).

#include "estimation/oe_lateral_model.h"
#include "estimation/oe_longitudinal_model.h"
#include "estimation/output_error.h"
#include "flight_data/read_maneuver.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace tailsim;
using namespace tailsim::estimation;

namespace {

std::vector<flight_data::Maneuver> load(const std::string& stem) {
  return flight_data::read_maneuvers(std::string(TAILSIM_NASA_DATA_DIR) + "/" + stem + ".csv");
}

struct Published {
  const char* name;
  double value;
  double sigma;  ///< CRB (lateral) or corrected error (longitudinal)
};

OeResult run(const OutputErrorModel& model, const std::vector<flight_data::Maneuver>& ms) {
  std::vector<OeRecord> records;
  for (const auto& m : ms) records.push_back(model.prepare(m));
  return output_error(model, records, model.shared_start(ms));
}

}  // namespace

TEST_CASE("output error, lateral totter_f1_017 reproduces SIDPAC example 6.1") {
  const auto model = make_lateral_model();
  const auto result = run(*model, load("totter_f1_017_data"));
  INFO(result.message);
  REQUIRE(result.ok());
  // README "Lateral, f1_017, time-domain output error", with Cramér–Rao bounds.
  const std::vector<Published> sidpac = {
      {"CY.beta", -0.86457, 0.00283},   {"CY.rhat", 0.93313, 0.0167},
      {"CY.rudder", 0.37999, 0.00807},  {"Cl.beta", -0.11959, 6.1e-4},
      {"Cl.phat", -0.58590, 2.6e-3},    {"Cl.rhat", 0.18888, 1.8e-3},
      {"Cl.aileron", -0.22818, 9.2e-4}, {"Cl.rudder", 0.042212, 7.5e-4},
      {"Cn.beta", 0.086376, 2.1e-4},    {"Cn.phat", -0.064414, 9.8e-4},
      {"Cn.rhat", -0.19059, 6.2e-4},    {"Cn.aileron", -0.0029796, 3.6e-4},
      {"Cn.rudder", -0.13548, 2.7e-4}};
  std::printf("f1_017 OE: %d relaxations, %d iterations, %.3f s\n", result.relaxations,
              result.iterations, result.solve_seconds);
  std::printf("%-11s %12s %10s %10s %12s %10s %8s %8s\n", "term", "value", "crb", "corr", "sidpac",
              "sidpac crb", "d/crb", "crb rat");
  for (const auto& s : sidpac) {
    const auto& p = result.parameter(s.name);
    const double d = (p.value - s.value) / s.sigma;
    std::printf("%-11s %12.6g %10.3g %10.3g %12.6g %10.3g %8.2f %8.3f\n", s.name, p.value, p.crb,
                p.stderr_corrected, s.value, s.sigma, d, p.crb / s.sigma);
    CHECK(std::abs(d) < 2.0);                       // acceptance: within two CRBs
    CHECK(std::abs(p.crb / s.sigma - 1.0) < 0.10);  // acceptance: bounds within 10 %
  }
  // Biases under SIDPAC's definitions (setup doc: CRBs 7.2e-5, 9.6e-4, 2.2e-4, 1.25e-4,
  // 2.5e-4) and the residual standard deviations.
  const std::vector<std::pair<std::string, double>> bias_crb = {{"b_betadot", 7.2e-5},
                                                                {"b_pdot", 9.6e-4},
                                                                {"b_rdot", 2.2e-4},
                                                                {"b_phidot", 1.25e-4},
                                                                {"b_ay", 2.5e-4}};
  for (const auto& [name, crb] : bias_crb) {
    const auto& p = result.parameter("17:" + name);
    std::printf("%-11s %12.4g %10.3g %10.3g  (sidpac crb %.3g, ratio %.3f)\n", name.c_str(),
                p.value, p.crb, p.stderr_corrected, crb, p.crb / crb);
    CHECK(std::abs(p.crb / crb - 1.0) < 0.10);
  }
  const std::vector<double> sidpac_std = {0.00201, 0.00396, 0.00221, 0.00494, 0.00686};
  for (std::size_t j = 0; j < result.outputs.size(); ++j) {
    std::printf("residual std %-4s %.5f (sidpac %.5f) r2 %.4f\n", result.outputs[j].name.c_str(),
                result.outputs[j].residual_std, sidpac_std[j], result.outputs[j].r2);
    // Measured: within 1.8 % (p); the R relaxation stops at SIDPAC's 5 % rule from our own
    // start (equation error), which leaves a path-dependent difference of this size. 3 %.
    CHECK(result.outputs[j].residual_std == Approx(sidpac_std[j]).epsilon(0.03));
  }
}

TEST_CASE("output error, longitudinal totter_demo_data reproduces SIDPAC's totter_demo") {
  const auto model = make_longitudinal_model();
  const auto result = run(*model, load("totter_demo_data"));
  INFO(result.message);
  REQUIRE(result.ok());
  // README "Longitudinal ... output error": ± are coloured-residual-corrected errors; the
  // setup note gives the raw CRBs.
  struct Lon {
    const char* name;
    double value, corrected, crb;
  };
  const std::vector<Lon> sidpac = {{"CZ.alpha", -6.760, 0.080, 0.0216},
                                   {"CZ.elevator", -0.40889, 0.044, 0.0113},
                                   {"Cm.alpha", -1.5428, 0.018, 0.0036},
                                   {"Cm.qhat", -33.251, 0.91, 0.178},
                                   {"Cm.elevator", -1.8353, 0.027, 0.0050}};
  std::printf("demo OE: %d relaxations, %d iterations, %.3f s\n", result.relaxations,
              result.iterations, result.solve_seconds);
  for (const auto& s : sidpac) {
    const auto& p = result.parameter(s.name);
    const double d = (p.value - s.value) / s.corrected;
    std::printf(
        "%-12s %10.5g crb %8.3g (sidpac %8.3g) corr %8.3g (sidpac %8.3g) "
        "sidpac %10.5g d/corr %6.2f\n",
        s.name, p.value, p.crb, s.crb, p.stderr_corrected, s.corrected, s.value, d);
    CHECK(std::abs(d) < 2.0);  // acceptance: within two of SIDPAC's corrected errors
  }
  for (const auto& o : result.outputs)
    std::printf("residual std %-5s %.5g r2 %.4f\n", o.name.c_str(), o.residual_std, o.r2);
  for (const char* n : {"CZ.bias", "Cm.bias", "b_az"}) {
    const auto& p = result.parameter(std::string("lon_020213f1_018:") + n);
    std::printf("%-8s %10.5g crb %8.3g corr %8.3g\n", n, p.value, p.crb, p.stderr_corrected);
  }
}

// Issue 25: SIDPAC's m_colores corrected errors (unbiased auto- and cross-correlations of all
// outputs), as SIDPAC V2.0 printed them under GNU Octave for these two runs. Within 5 %.
TEST_CASE("output error, SIDPAC-form corrected errors match m_colores") {
  struct Corrected {
    const char* name;
    double sigma;
  };
  const auto check = [](const OeResult& result, const std::vector<Corrected>& sidpac) {
    for (const auto& s : sidpac) {
      const auto& p = result.parameter(s.name);
      std::printf("%-12s sidpac-form %9.4g  m_colores %9.4g  ratio %.3f  (tailsim form %9.4g)\n",
                  s.name, p.stderr_corrected_sidpac, s.sigma, p.stderr_corrected_sidpac / s.sigma,
                  p.stderr_corrected);
      CHECK(p.stderr_corrected_sidpac == Approx(s.sigma).epsilon(0.05));
    }
  };
  const auto lat = run(*make_lateral_model(), load("totter_f1_017_data"));
  REQUIRE(lat.ok());
  check(lat, {{"CY.beta", 0.00896},
              {"CY.rhat", 0.0601},
              {"CY.rudder", 0.0315},
              {"Cl.beta", 0.00226},
              {"Cl.phat", 0.00982},
              {"Cl.rhat", 0.0107},
              {"Cl.aileron", 0.00363},
              {"Cl.rudder", 0.00726},
              {"Cn.beta", 0.00155},
              {"Cn.phat", 0.00652},
              {"Cn.rhat", 0.00419},
              {"Cn.aileron", 0.00225},
              {"Cn.rudder", 0.00196}});
  const auto lon = run(*make_longitudinal_model(), load("totter_demo_data"));
  REQUIRE(lon.ok());
  check(lon, {{"CZ.alpha", 0.0801},
              {"CZ.elevator", 0.0444},
              {"Cm.alpha", 0.0177},
              {"Cm.qhat", 0.909},
              {"Cm.elevator", 0.0268}});
}

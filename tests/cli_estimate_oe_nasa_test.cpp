// `tailsim estimate --method oe` on the real NASA Twin Otter data (issue 5 acceptance through
// the CLI): sidpac-lat on totter_f1_017 against SIDPAC's output-error estimates and CRBs,
// sidpac-lon on totter_demo_data against SIDPAC's corrected errors, progress on stderr, and
// the errors for models output error does not offer.
#include <catch2/catch.hpp>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/run_command.h"

using tailsim::test::run_tailsim;

namespace {

std::string data(const std::string& stem) {
  return std::string("'").append(TAILSIM_NASA_DATA_DIR).append("/").append(stem).append(".csv'");
}

struct Published {
  const char* equation;
  const char* term;
  double value, sigma;
};

}  // namespace

TEST_CASE("tailsim estimate --method oe --model sidpac-lat reproduces SIDPAC on f1_017") {
  const auto r = run_tailsim("estimate " + data("totter_f1_017_data") +
                             " --method oe --model sidpac-lat --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("oe: R update") != std::string::npos);  // progress per iteration
  CHECK(r.err.find("iteration") != std::string::npos);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["method"] == "oe");
  CHECK(j["status"] == "ok");
  // README, output error with Cramér–Rao bounds.
  const Published sidpac[] = {
      {"CY", "beta", -0.86457, 0.00283},   {"CY", "rhat", 0.93313, 0.0167},
      {"CY", "rudder", 0.37999, 0.00807},  {"Cl", "beta", -0.11959, 6.1e-4},
      {"Cl", "phat", -0.58590, 2.6e-3},    {"Cl", "rhat", 0.18888, 1.8e-3},
      {"Cl", "aileron", -0.22818, 9.2e-4}, {"Cl", "rudder", 0.042212, 7.5e-4},
      {"Cn", "beta", 0.086376, 2.1e-4},    {"Cn", "phat", -0.064414, 9.8e-4},
      {"Cn", "rhat", -0.19059, 6.2e-4},    {"Cn", "aileron", -0.0029796, 3.6e-4},
      {"Cn", "rudder", -0.13548, 2.7e-4}};
  for (const auto& s : sidpac) {
    INFO(s.equation << " " << s.term);
    const auto& t = j["equations"][s.equation]["terms"][s.term];
    const double value = t["value"], crb = t["crb"], corrected = t["stderr_corrected"];
    CHECK(std::abs(value - s.value) < 2.0 * s.sigma);
    CHECK(std::abs(crb / s.sigma - 1.0) < 0.10);
    CHECK(corrected > crb);  // coloured residuals: the corrected error is the larger
    CHECK(t["stderr_corrected_sidpac"].get<double>() > crb);
  }
  CHECK(j["maneuvers"]["17"]["parameters"]["b_ay"]["crb"].get<double>() > 0.0);
  CHECK(j["maneuvers"]["17"]["parameters"]["beta0"]["held"] == true);
  CHECK(j["outputs"]["ay"]["residual_std"].get<double>() == Approx(0.00686).epsilon(0.03));
  CHECK(j["correlation"]["names"].size() == 18);
}

TEST_CASE("tailsim estimate --method oe --model sidpac-lon reproduces SIDPAC's totter_demo") {
  const auto r = run_tailsim("estimate " + data("totter_demo_data") +
                             " --method oe --model sidpac-lon --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  // README output-error row; ± are coloured-residual-corrected errors.
  const Published sidpac[] = {{"CZ", "alpha", -6.760, 0.080},
                              {"CZ", "elevator", -0.40889, 0.044},
                              {"Cm", "alpha", -1.5428, 0.018},
                              {"Cm", "qhat", -33.251, 0.91},
                              {"Cm", "elevator", -1.8353, 0.027}};
  for (const auto& s : sidpac) {
    INFO(s.equation << " " << s.term);
    const auto& t = j["equations"][s.equation]["terms"][s.term];
    CHECK(std::abs(t["value"].get<double>() - s.value) < 2.0 * s.sigma);
    CHECK(t.contains("crb"));
    CHECK(t.contains("stderr_corrected"));
  }
}

TEST_CASE("tailsim estimate --method oe refuses models it does not offer") {
  const auto spec =
      run_tailsim("estimate " + data("totter_demo_data") + " --method oe --model nonexistent.toml");
  CHECK(spec.exit_code == 1);
  CHECK(spec.err.find("sidpac-lat") != std::string::npos);
  const auto ls =
      run_tailsim("estimate " + data("totter_demo_data") + " --method ls --model sidpac-lon");
  CHECK(ls.exit_code == 1);
  CHECK(ls.err.find("--method oe") != std::string::npos);
}

TEST_CASE("tailsim estimate --method oe fits two maneuvers with shared derivatives") {
  const auto r = run_tailsim("estimate " + data("totter_f1_017_data") + " " +
                             data("totter_f1_014_data") + " --method oe --model sidpac-lat --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["maneuvers"].size() == 2);
  CHECK(j["maneuvers"].contains("14"));
  // 13 shared + 2 × 5 biases free.
  CHECK(j["correlation"]["names"].size() == 23);
  // Two maneuvers: smaller bounds than f1_017 alone (0.0167 for CYr).
  CHECK(j["equations"]["CY"]["terms"]["rhat"]["crb"].get<double>() < 0.0167);
}

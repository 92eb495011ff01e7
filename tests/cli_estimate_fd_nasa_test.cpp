// `tailsim estimate --method fdoe|fdls` on the real NASA Twin Otter data (issue 25 through
// the CLI): fdoe with sidpac-lat on totter_f1_017 and sidpac-lon on totter_demo_data against
// SIDPAC's fdoe estimates and Cramér–Rao bounds, in the JSON shape of --method oe; fdls;
// the band option and its errors; `tailsim check --setup sidpac` (SIDPAC's dcmp setup) in
// the shape of check --json.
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
  double value, crb;
};

void check_terms(const nlohmann::json& j, const std::vector<Published>& sidpac) {
  for (const auto& s : sidpac) {
    INFO(s.equation << " " << s.term);
    const auto& t = j["equations"][s.equation]["terms"][s.term];
    const double value = t["value"], crb = t["crb"];
    CHECK(std::abs(value - s.value) <= s.crb);
    CHECK(std::abs(crb / s.crb - 1.0) <= 0.10);
    CHECK(t["stderr"] == t["crb"]);
  }
}

}  // namespace

TEST_CASE("tailsim estimate --method fdoe --model sidpac-lat reproduces SIDPAC fdoe on f1_017") {
  const auto r = run_tailsim("estimate " + data("totter_f1_017_data") +
                             " --method fdoe --model sidpac-lat --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["method"] == "fdoe");
  CHECK(j["status"] == "ok");
  CHECK(j["frequencies"] == 71);
  CHECK(j["band_hz"][0] == 0.1);
  check_terms(j, {{"CY", "beta", -0.86083, 0.00713},
                  {"CY", "rhat", 0.88883, 0.0438},
                  {"CY", "rudder", 0.3417, 0.0217},
                  {"Cl", "beta", -0.11979, 9.19e-4},
                  {"Cl", "phat", -0.59285, 4.03e-3},
                  {"Cl", "rhat", 0.17381, 2.93e-3},
                  {"Cl", "aileron", -0.23304, 1.46e-3},
                  {"Cl", "rudder", 0.02606, 1.36e-3},
                  {"Cn", "beta", 0.085469, 5.54e-4},
                  {"Cn", "phat", -0.066103, 2.53e-3},
                  {"Cn", "rhat", -0.19329, 1.69e-3},
                  {"Cn", "aileron", -0.0036351, 9.41e-4},
                  {"Cn", "rudder", -0.13737, 7.73e-4}});
  CHECK(j["correlation"]["names"].size() == 13);
}

TEST_CASE("tailsim estimate --method fdoe --model sidpac-lon reproduces SIDPAC fdoe on demo") {
  const auto r = run_tailsim("estimate " + data("totter_demo_data") +
                             " --method fdoe --model sidpac-lon --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  check_terms(j, {{"CZ", "alpha", -6.949, 0.027},
                  {"CZ", "elevator", -0.3466, 0.015},
                  {"Cm", "alpha", -1.487, 0.0067},
                  {"Cm", "qhat", -34.16, 0.32},
                  {"Cm", "elevator", -1.838, 0.0097}});
}

TEST_CASE("tailsim estimate --method fdls gives complex least squares with a bias per equation") {
  const auto r = run_tailsim("estimate " + data("totter_f1_017_data") +
                             " --method fdls --model sidpac-lat --band-hz 0.1 1.5 --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["method"] == "fdls");
  for (const char* eq : {"CY", "Cl", "Cn"}) {
    CHECK(j["equations"][eq]["terms"].contains("bias"));
    CHECK(j["equations"][eq]["r2"].get<double>() > 0.99);
  }
  // Equation error in the frequency domain lands near the time-domain estimates (README:
  // Cn.beta 0.085437, Cl.aileron −0.21168), a few of their bounds away.
  CHECK(j["equations"]["Cn"]["terms"]["beta"]["value"].get<double>() ==
        Approx(0.0854).epsilon(0.02));
  CHECK(j["equations"]["Cl"]["terms"]["aileron"]["value"].get<double>() ==
        Approx(-0.22).epsilon(0.06));
}

TEST_CASE("tailsim estimate --band-hz is checked") {
  const auto above = run_tailsim("estimate " + data("totter_f1_017_data") +
                                 " --method fdoe --model sidpac-lat --band-hz 0.1 30");
  CHECK(above.exit_code == 1);
  CHECK(above.err.find("Nyquist") != std::string::npos);
  const auto wrong_method = run_tailsim("estimate " + data("totter_f1_017_data") +
                                        " --method ls --model lat --band-hz 0.1 1.5");
  CHECK(wrong_method.exit_code == 1);
  CHECK(wrong_method.err.find("--band-hz") != std::string::npos);
  const auto wrong_model =
      run_tailsim("estimate " + data("totter_f1_017_data") + " --method fdoe --model lat");
  CHECK(wrong_model.exit_code == 1);
  CHECK(wrong_model.err.find("sidpac-lat") != std::string::npos);
}

TEST_CASE("tailsim check --setup sidpac has the check --json shape, without initial states") {
  const auto r = run_tailsim("check " + data("totter_demo_data") + " --setup sidpac --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& f = j["files"][0];
  CHECK(f["status"] == "converged");
  for (const char* name : {"ax_bias", "az_bias", "q_bias", "alpha_scale", "theta_scale"}) {
    INFO(name);
    CHECK(f["estimates"][name]["stderr"].get<double>() > 0.0);
  }
  CHECK_FALSE(f["estimates"].contains("u0"));
  CHECK(f["residual_rms"].size() == 3);  // V, alpha, theta
  const auto own = run_tailsim("check " + data("totter_demo_data") + " --setup tailsim --json");
  REQUIRE(own.exit_code == 0);
  CHECK(nlohmann::json::parse(own.out)["files"][0]["estimates"].contains("u0"));
  CHECK(run_tailsim("check " + data("totter_demo_data") + " --setup other").exit_code != 0);
}

// Issue 25: SIDPAC's dcmp on totter_demo_data, run under Octave (tailsim's sign convention,
// true = measured − bias): az bias +0.0005 (±0.0017) m/s², k_theta −0.0002 (±0.0048),
// q bias −1.6e-6 rad/s, k_alpha −0.0006. `check --setup sidpac --json` agrees within 1σ:
// SIDPAC's σ where it was given, else tailsim's stderr.
TEST_CASE("tailsim check --setup sidpac reproduces SIDPAC's dcmp on totter_demo_data") {
  const auto r = run_tailsim("check " + data("totter_demo_data") + " --setup sidpac --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const auto& estimates = j["files"][0]["estimates"];
  struct Dcmp {
    const char* name;
    double value, sigma;  // sigma 0: SIDPAC's not given
  };
  for (const Dcmp d : {Dcmp{"az_bias", 0.0005, 0.0017}, Dcmp{"theta_scale", -0.0002, 0.0048},
                       Dcmp{"q_bias", -1.6e-6, 0.0}, Dcmp{"alpha_scale", -0.0006, 0.0}}) {
    INFO(d.name);
    REQUIRE(estimates.contains(d.name));
    const double value = estimates[d.name]["value"], stderr_ = estimates[d.name]["stderr"];
    INFO("tailsim " << value << " (" << stderr_ << "), SIDPAC " << d.value);
    CHECK(std::abs(value - d.value) < (d.sigma > 0.0 ? d.sigma : stderr_));
  }
}

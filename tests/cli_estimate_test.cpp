// `tailsim estimate` on a synthetic maneuver the test writes with known derivatives: the
// JSON layout of cli-contract.md, --range, SPEC files (strict keys), missing coefficient
// columns, and bad usage.
#include <catch2/catch.hpp>
#include "tests/temp_dir.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/run_command.h"

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;

namespace {

using tailsim::test::TempDir;

// Writes a file into `dir` and returns its path quoted for the shell command line. Built
// with append: GCC 12 -O3 gives a false -Wrestrict on "lit" + string (PR 105329).
std::string write_quoted(const TempDir& dir, const std::string& name, const std::string& text) {
  return std::string("'").append(dir.write(name, text).string()).append("'");
}

// Truth of the synthetic lateral coefficients (per rad).
constexpr double kCnBeta = 0.09, kCnR = -0.2, kCnRudder = -0.13, kCn0 = 4e-4;

// 400 samples at 50 Hz: β, r̂, δr from incommensurate sines (not collinear), p̂ and δa too;
// the coefficients are the truth plus a deterministic ±1e-5 pseudo-noise (so the fit is not
// exact and every F is finite). No CZ column: the longitudinal model must say so.
std::string maneuver_csv() {
  std::string s =
      "# aircraft: Test Otter\n# maneuver: synth\n"
      "t_s,V_ft/s,alpha_deg,beta_deg,p_deg/s,q_deg/s,r_deg/s,phi_deg,theta_deg,ax_g,ay_g,az_g,"
      "elevator_deg,aileron_deg,rudder_deg,phat_1,qhat_1,rhat_1,CY_1,Cl_1,Cn_1\n";
  unsigned lcg = 12345;
  for (int i = 0; i < 400; ++i) {
    const double t = 0.02 * i;
    const double beta = 3.0 * std::sin(1.3 * t), rud = 4.0 * std::sin(2.9 * t + 0.5);
    const double ail = 5.0 * std::sin(3.7 * t + 1.0), phat = 0.02 * std::sin(4.3 * t + 2.0);
    const double rhat = 0.01 * std::sin(1.9 * t + 0.3);
    const double d = M_PI / 180.0;
    lcg = lcg * 1103515245u + 12345u;
    const double noise = 1e-5 * (static_cast<double>(lcg >> 8) / 16777216.0 - 0.5) * 2.0;
    const double cn = kCn0 + kCnBeta * beta * d + kCnR * rhat + kCnRudder * rud * d + noise;
    const double cy = -0.8 * beta * d + 0.3 * rud * d + noise;
    const double cl = -0.1 * beta * d - 0.5 * phat - 0.2 * ail * d + noise;
    s += std::to_string(t) + ",240,2," + std::to_string(beta) + ",0,0,0,0,2,0,0,-1,0," +
         std::to_string(ail) + "," + std::to_string(rud) + "," + std::to_string(phat) + ",0," +
         std::to_string(rhat) + "," + std::to_string(cy) + "," + std::to_string(cl) + "," +
         std::to_string(cn) + "\n";
  }
  return s;
}

bool single_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

// JSON null stands for +inf (docs/estimation.md): PSE cannot fall any more.
double threshold(const nlohmann::json& j) { return j.is_null() ? INFINITY : j.get<double>(); }

}  // namespace

TEST_CASE("estimate --json has the contract's layout and recovers the derivatives", "[cli]") {
  const TempDir dir;
  const auto f = write_quoted(dir, "synth.csv", maneuver_csv());
  const auto r = run_tailsim("estimate " + f + " --model lat --method ls --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);  // stdout holds one JSON document only
  CHECK(j["method"] == "ls");
  for (const char* eq : {"CY", "Cl", "Cn"}) {
    INFO(eq);
    const auto& e = j["equations"][eq];
    REQUIRE(e.is_object());
    CHECK(e["r2"].is_number());
    CHECK(e["pse"].is_number());
    CHECK(e["steps"].is_array());
    for (const auto& [name, t] : e["terms"].items()) {
      INFO(name);
      for (const char* key : {"value", "stderr", "stderr_corrected", "partial_f"}) {
        CHECK(t[key].is_number());
      }
    }
  }
  const auto& cn = j["equations"]["Cn"]["terms"];
  CHECK(cn.size() == 6);
  // The file prints 6 decimals (β to 1e-6 deg, the coefficients to 1e-6): the estimates
  // carry that rounding, ~1e-6/(3°·d) relative, so 1e-3 of each value is ample, while a
  // wrong term or unit (deg for rad) would be off by far more.
  CHECK(cn["beta"]["value"].get<double>() == Approx(kCnBeta).epsilon(1e-3));
  CHECK(cn["rhat"]["value"].get<double>() == Approx(kCnR).epsilon(1e-3));
  CHECK(cn["rudder"]["value"].get<double>() == Approx(kCnRudder).epsilon(1e-3));
  CHECK(cn["bias"]["value"].get<double>() == Approx(kCn0).margin(2e-6));
  CHECK(std::abs(cn["phat"]["value"].get<double>()) < 1e-3);
  CHECK(j["equations"]["Cn"]["samples"] == 400);
}

TEST_CASE("estimate --method swr logs steps with the entry threshold", "[cli]") {
  const TempDir dir;
  const auto f = write_quoted(dir, "synth.csv", maneuver_csv());
  const auto r = run_tailsim("estimate " + f + " --model lat --method swr --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["method"] == "swr");
  const auto& cn = j["equations"]["Cn"];
  // The true terms are selected; p̂ and δa (absent from Cn) are not.
  for (const char* t : {"beta", "rhat", "rudder", "bias"}) CHECK(cn["terms"].contains(t));
  CHECK_FALSE(cn["terms"].contains("aileron"));
  CHECK(threshold(cn["entry_threshold"]) >= 20.0);
  for (const auto& s : cn["steps"]) {
    CHECK(s["action"].is_string());
    CHECK(s["term"].is_string());
    if (s["action"] == "enter")
      CHECK(s["partial_f"].get<double>() >= threshold(s["entry_threshold"]));
  }
  CHECK(cn["steps"].back()["action"] == "stop");
  // The terminal table carries the same figures.
  const auto t = run_tailsim("estimate " + f + " --model lat --method swr");
  REQUIRE(t.exit_code == 0);
  CHECK(t.out.find("corr.sigma") != std::string::npos);
  CHECK(t.out.find("threshold") != std::string::npos);
}

TEST_CASE("estimate --range selects samples, a bad range is bad usage or bad input", "[cli]") {
  const TempDir dir;
  const auto f = write_quoted(dir, "synth.csv", maneuver_csv());
  const auto r = run_tailsim("estimate " + f + " --model lat --range 100:300 --json");
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["equations"]["Cn"]["samples"] == 200);
  for (const char* bad : {"100", "300:100", "a:b", ":5"}) {
    INFO(bad);
    const auto u = run_tailsim("estimate " + f + " --model lat --range " + bad);
    CHECK(u.exit_code == 2);
    CHECK(single_line(u.err));
  }
  const auto beyond = run_tailsim("estimate " + f + " --model lat --range 0:401");
  CHECK(beyond.exit_code == 1);
  CHECK(single_line(beyond.err));
}

TEST_CASE("a SPEC file names other terms, unknown keys are errors naming key and file", "[cli]") {
  const TempDir dir;
  const auto f = write_quoted(dir, "synth.csv", maneuver_csv());
  const auto spec = write_quoted(dir, "model.toml",
                                 "[swr]\nf_in = 30.0\nf_out = 25\n\n"
                                 "[equations.Cn]\nterms = [\"beta\", \"rudder\", \"bias\"]\n"
                                 "candidates = [\"rhat\", \"beta^2\"]\n");
  const auto r = run_tailsim("estimate " + f + " --model " + spec + " --method swr --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["equations"].size() == 1);
  CHECK(j["equations"]["Cn"]["terms"].contains("rhat"));
  CHECK(threshold(j["equations"]["Cn"]["entry_threshold"]) >= 30.0);

  for (const auto& [text, key] :
       {std::pair{"[equations.Cn]\nterms = [\"beta\"]\nterm = [\"rhat\"]\n", "term"},
        std::pair{"[swr]\nf_inn = 3.0\n[equations.Cn]\nterms = [\"beta\"]\n", "f_inn"},
        std::pair{"model = 1\n[equations.Cn]\nterms = [\"beta\"]\n", "model"}}) {
    const auto bad = write_quoted(dir, "bad.toml", text);
    const auto e = run_tailsim("estimate " + f + " --model " + bad);
    INFO(e.err);
    CHECK(e.exit_code == 1);
    CHECK(single_line(e.err));
    CHECK(e.err.find(std::string("'") + key + "'") != std::string::npos);
    CHECK(e.err.find("bad.toml") != std::string::npos);
  }
  // A regressor that does not vary (q̂ is zero in this file): the fit's status, exit 1.
  const auto flat =
      write_quoted(dir, "flat.toml", "[equations.Cn]\nterms = [\"qhat\", \"bias\"]\n");
  const auto c = run_tailsim("estimate " + f + " --model " + flat);
  CHECK(c.exit_code == 1);
  CHECK(single_line(c.err));
  CHECK(c.err.find("constant regressor") != std::string::npos);
  CHECK(c.err.find("qhat") != std::string::npos);
  const auto term = write_quoted(dir, "term.toml", "[equations.Cn]\nterms = [\"betta\"]\n");
  const auto e = run_tailsim("estimate " + f + " --model " + term);
  CHECK(e.exit_code == 1);
  CHECK(e.err.find("betta") != std::string::npos);
  CHECK(e.err.find("term.toml:2") != std::string::npos);
}

TEST_CASE("a missing coefficient column names the channel, unknown methods are bad usage",
          "[cli]") {
  const TempDir dir;
  const auto f = write_quoted(dir, "synth.csv", maneuver_csv());
  const auto r = run_tailsim("estimate " + f + " --model lon");
  CHECK(r.exit_code == 1);
  CHECK(single_line(r.err));
  CHECK(r.err.find("'CZ'") != std::string::npos);
  CHECK(r.err.find("synth.csv") != std::string::npos);
  const auto help = run_tailsim("estimate --help");
  CHECK(help.exit_code == 0);
  CHECK(help.out.find("--model") != std::string::npos);
  // (--method oe is offered since issue 5: cli_estimate_oe_nasa_test.)
  for (const char* args : {" --model lat --method magic", ""}) {
    INFO(args);
    const auto u = run_tailsim("estimate " + f + args);
    CHECK(u.exit_code == 2);
    CHECK(single_line(u.err));
  }
}

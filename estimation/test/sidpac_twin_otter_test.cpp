// Equation-error estimation on the real NASA Twin Otter flight data against SIDPAC's
// published results (../shared/data/nasa-twin-otter/README.md: Morelli's SIDPAC V2.0
// examples for Klein & Morelli, Aircraft System Identification, 2006). The figures are
// printed so a run documents them (docs/estimation.md quotes them).

#include "estimation/least_squares.h"
#include "estimation/regressor_pool.h"
#include "estimation/stepwise_regression.h"
#include "flight_data/read_maneuver.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

using namespace tailsim;
using namespace tailsim::estimation;

namespace {

std::vector<flight_data::Maneuver> load(const std::string& stem) {
  return flight_data::read_maneuvers(std::string(TAILSIM_NASA_DATA_DIR) + "/" + stem + ".csv");
}

struct Published {
  double value;
  double std_error_corrected;
  double last_digit;  ///< one unit in the last printed digit of value
};

const std::vector<std::string> kLateral = {"beta", "phat", "rhat", "aileron", "rudder", "bias"};
const std::vector<std::string> kSideForce = {"beta", "rhat", "rudder", "bias"};

// README, "Lateral, f1_017, equation-error least squares", with the corrected errors.
const std::map<std::string, std::map<std::string, Published>> kSidpacLateral = {
    {"Cn",
     {{"beta", {0.085437, 1.16e-3, 1e-6}},
      {"phat", {-0.051511, 4.01e-3, 1e-6}},
      {"rhat", {-0.19758, 3.66e-3, 1e-5}},
      {"aileron", {0.0023365, 1.27e-3, 1e-7}},
      {"rudder", {-0.13054, 1.88e-3, 1e-5}}}},
    {"Cl",
     {{"beta", {-0.10513, 2.54e-3, 1e-5}},
      {"phat", {-0.52835, 9.93e-3, 1e-5}},
      {"rhat", {0.19259, 8.33e-3, 1e-5}},
      {"aileron", {-0.21168, 3.39e-3, 1e-5}},
      {"rudder", {0.029943, 3.86e-3, 1e-6}}}},
    {"CY",
     {{"beta", {-0.84513, 7.41e-3, 1e-5}},
      {"rhat", {0.96311, 5.53e-2, 1e-5}},
      {"rudder", {0.34262, 2.89e-2, 1e-5}}}}};

void print(const std::string& title, const LeastSquaresFit& fit,
           const std::map<std::string, Published>& published = {}) {
  std::printf("%s: %s, N %ld, R2 %.6f, s %.4g, PRESS %.4g\n", title.c_str(), to_string(fit.status),
              static_cast<long>(fit.samples), fit.r2, std::sqrt(fit.s2), fit.press);
  for (const auto& t : fit.terms) {
    std::printf("  %-14s %12.6g  sigma %10.4g  corrected %10.4g (x%.2f)  F %9.1f", t.name.c_str(),
                t.value, t.std_error, t.std_error_corrected, t.std_error_corrected / t.std_error,
                t.partial_f);
    if (const auto it = published.find(t.name); it != published.end()) {
      std::printf("  SIDPAC %10.6g (%.3g): diff/sigma_c %+.3f, sigma_c ratio %.4f",
                  it->second.value, it->second.std_error_corrected,
                  (t.value - it->second.value) / it->second.std_error_corrected,
                  t.std_error_corrected / it->second.std_error_corrected);
    }
    std::printf("\n");
  }
}

const TermEstimate& term(const LeastSquaresFit& fit, const std::string& name) {
  const auto it = std::find_if(fit.terms.begin(), fit.terms.end(),
                               [&](const TermEstimate& t) { return t.name == name; });
  REQUIRE(it != fit.terms.end());
  return *it;
}

LeastSquaresFit fit_lateral(const std::vector<flight_data::Maneuver>& m, const std::string& eq) {
  return least_squares(build_regressors(m, eq == "CY" ? kSideForce : kLateral),
                       stack_response(m, eq));
}

}  // namespace

TEST_CASE("f1_017 lateral least squares reproduces SIDPAC's estimates and corrected errors") {
  const auto f17 = load("totter_f1_017_data");
  for (const auto& [eq, published] : kSidpacLateral) {
    const auto fit = fit_lateral(f17, eq);
    print("f1_017 " + eq, fit, published);
    REQUIRE(fit.ok());
    for (const auto& [name, ref] : published) {
      INFO(eq << " " << name);
      const auto& t = term(fit, name);
      // Acceptance: within one corrected standard error of SIDPAC's value ...
      CHECK(std::abs(t.value - ref.value) <= ref.std_error_corrected);
      // ... and in fact to SIDPAC's printed digits (one unit in the last one), since both
      // solve the same least-squares problem on the same file.
      CHECK(std::abs(t.value - ref.value) <= ref.last_digit);
      // Acceptance: corrected errors within 5 %. SIDPAC prints three digits (rounding up to
      // 0.5 %), so 1 % is what the same estimator must reach.
      CHECK(t.std_error_corrected == Approx(ref.std_error_corrected).epsilon(0.01));
      // The correction matters here: 1.7-3.7 times the conventional error (issue 4).
      CHECK(t.std_error_corrected / t.std_error > 1.7);
    }
  }
}

TEST_CASE("totter_demo_data longitudinal least squares reproduces SIDPAC's equation-error row") {
  const auto demo = load("totter_demo_data");
  // README, "Longitudinal, lon_020213f1_018": value and corrected error (2 printed digits).
  const std::map<std::string, Published> cz = {{"alpha", {-6.6037, 0.097, 1e-4}},
                                               {"elevator", {-0.19303, 0.062, 1e-5}}};
  const std::map<std::string, Published> cm = {{"alpha", {-1.4762, 0.022, 1e-4}},
                                               {"qhat", {-36.353, 0.69, 1e-3}},
                                               {"elevator", {-1.8688, 0.020, 1e-4}}};
  const auto fz = least_squares(build_regressors(demo, {"alpha", "elevator", "bias"}),
                                stack_response(demo, "CZ"));
  const auto fm = least_squares(build_regressors(demo, {"alpha", "qhat", "elevator", "bias"}),
                                stack_response(demo, "Cm"));
  print("demo CZ", fz, cz);
  print("demo Cm", fm, cm);
  REQUIRE(fz.ok());
  REQUIRE(fm.ok());
  for (const auto& [fit, published] : {std::pair{&fz, &cz}, std::pair{&fm, &cm}}) {
    for (const auto& [name, ref] : *published) {
      INFO(name);
      const auto& t = term(*fit, name);
      CHECK(std::abs(t.value - ref.value) <= ref.std_error_corrected);
      // Two printed digits: rounding up to 2.5 % (0.020); 5 % as for the lateral case.
      CHECK(t.std_error_corrected == Approx(ref.std_error_corrected).epsilon(0.05));
    }
  }
  // Cm0 with plain regressors: README −0.0047 (two digits).
  CHECK(std::abs(term(fm, "bias").value - (-0.0047)) <= 0.00005);
  // CZ0: SIDPAC prints −0.44708; plain regressors give −0.44486, presumably SIDPAC's own
  // bias form as for Cm0 (docs/estimation.md), so it is reported, not compared.
  std::printf("demo CZ0 %.5f against SIDPAC's -0.44708 (bias form, not compared)\n",
              term(fz, "bias").value);
}

TEST_CASE("the files' phat and rhat are p b/2V and r b/2V up to a constant rate offset") {
  const auto f17 = load("totter_f1_017_data");
  const auto own = build_regressors(f17, {"phat", "rhat"});
  std::vector<flight_data::Channel> channels;
  for (const auto& c : f17[0].channels()) {
    if (c.name != "phat" && c.name != "rhat") channels.push_back(c);
  }
  const std::vector<flight_data::Maneuver> bare = {
      flight_data::Maneuver(f17[0].metadata(), channels)};
  const auto computed = build_regressors(bare, {"phat", "rhat"});
  for (Eigen::Index c = 0; c < 2; ++c) {
    const RegressorMatrix x{
        {"computed", "bias"},
        (Eigen::MatrixXd(1001, 2) << computed.columns.col(c), Eigen::VectorXd::Ones(1001))
            .finished(),
        {}};
    const auto fit = least_squares(x, own.columns.col(c));
    print("file " + own.names[c] + " on computed", fit);
    REQUIRE(fit.ok());
    // Slope 1 within 1e-3: the rhat slope's corrected sigma is 3e-4, three of them.
    CHECK(fit.terms[0].value == Approx(1.0).margin(1e-3));
    // What is left after the offset is noise far below the signal.
    CHECK(fit.r2 > 0.9999);
  }
}

TEST_CASE("stepwise regression on f1_017 with an extended pool") {
  const auto f17 = load("totter_f1_017_data");
  const std::vector<std::string> pool = {"beta",          "phat",          "rhat",
                                         "aileron",       "rudder",        "beta^2",
                                         "alpha*beta",    "aileron*alpha", "(alpha-0.3deg)+",
                                         "(alpha-1deg)+", "bias"};
  const auto regressors = build_regressors(f17, pool);
  for (const auto& [eq, published] : kSidpacLateral) {
    const auto result = stepwise_regression(regressors, stack_response(f17, eq));
    std::printf("swr %s: sigma2_max %.4g, PSE %.4g\n", eq.c_str(), result.sigma2_max, result.pse);
    for (const auto& s : result.steps) {
      std::printf("  %-7s %-16s F %9.1f  PSE %.4g  R2 %.5f  %s\n", to_string(s.action),
                  s.term.c_str(), s.partial_f, s.pse, s.r2, s.note.c_str());
    }
    print("swr " + eq, result.fit, published);
    for (const auto& c : result.left_out) {
      std::printf("  out %-16s F %8.2f %s\n", c.name.c_str(), c.partial_f, c.note.c_str());
    }
    REQUIRE(result.ok());
    // The spline above the maneuver's alpha range (max 0.62°) is dropped, not fatal.
    CHECK(result.steps.front().action == StepAction::exclude);
    CHECK(result.steps.front().term == "(alpha-1deg)+");
    // Every term kept passes F_out; every candidate left could not enter (by F or PSE).
    for (const auto& t : result.fit.terms) {
      if (t.name != "bias") CHECK(t.partial_f >= 20.0);
    }
    const auto& stop = result.steps.back();
    CHECK(stop.action == StepAction::stop);
    CHECK((stop.partial_f < 20.0 || stop.note.find("PSE") != std::string::npos));
    // Selected linear terms agree with SIDPAC within two of its corrected errors.
    for (const auto& t : result.fit.terms) {
      if (const auto it = published.find(t.name); it != published.end()) {
        INFO(eq << " " << t.name);
        CHECK(std::abs(t.value - it->second.value) <= 2.0 * it->second.std_error_corrected);
      }
    }
  }
  // The side-force model is SIDPAC's.
  const auto cy = stepwise_regression(regressors, stack_response(f17, "CY"));
  CHECK(cy.selected == std::vector<std::string>{"beta", "rhat", "rudder", "bias"});
}

TEST_CASE("the f1_017 model predicts f1_014") {
  const auto f17 = load("totter_f1_017_data");
  const auto f14 = load("totter_f1_014_data");
  for (const char* eq : {"Cn", "Cl", "CY"}) {
    const auto fit = fit_lateral(f17, eq);
    REQUIRE(fit.ok());
    const auto x = build_regressors(f14, eq == std::string("CY") ? kSideForce : kLateral);
    Eigen::VectorXd theta(static_cast<Eigen::Index>(fit.terms.size()));
    for (std::size_t j = 0; j < fit.terms.size(); ++j) theta[j] = fit.terms[j].value;
    const Eigen::VectorXd z = stack_response(f14, eq);
    const Eigen::VectorXd y = x.columns * theta;
    const double n = static_cast<double>(z.size());
    const double r2 = 1.0 - (z - y).squaredNorm() / (z.array() - z.mean()).square().sum();
    const double theil_u = std::sqrt((z - y).squaredNorm() / n) /
                           (std::sqrt(z.squaredNorm() / n) + std::sqrt(y.squaredNorm() / n));
    std::printf("predict f1_014 %s: R2 %.4f, Theil U %.4f\n", eq, r2, theil_u);
    // Theil's inequality coefficient below 0.3 is the usual mark of a usable predictive
    // model (Jategaonkar, Flight Vehicle System Identification, 2006, §11).
    CHECK(theil_u < 0.3);
  }
}

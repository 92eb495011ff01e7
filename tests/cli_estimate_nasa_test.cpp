// `tailsim estimate` on the real NASA Twin Otter data against SIDPAC's published values
// (../shared/data/nasa-twin-otter/README.md), the acceptance of issue 4: least squares with
// SIDPAC's regressor sets, stepwise selection with the extended pool judged by its own
// entry threshold, the longitudinal demo row, and prediction of f1_014 by the f1_017 model.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "flight_data/read_maneuver.h"
#include "tests/run_command.h"

using tailsim::test::run_tailsim;

namespace {

std::string data(const std::string& stem) {
  // Built with append: GCC 12 -O3 gives a false -Wrestrict on "lit" + string (PR 105329).
  return std::string("'").append(TAILSIM_NASA_DATA_DIR).append("/").append(stem).append(".csv'");
}

nlohmann::json estimate(const std::string& args) {
  const auto r = run_tailsim("estimate " + args + " --json");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return nlohmann::json::parse(r.out);
}

struct Published {
  double value, std_error_corrected;
};

// README, "Lateral, f1_017, equation-error least squares" (corrected errors).
const std::map<std::string, std::map<std::string, Published>> kLateral = {
    {"Cn",
     {{"beta", {0.085437, 1.16e-3}},
      {"phat", {-0.051511, 4.01e-3}},
      {"rhat", {-0.19758, 3.66e-3}},
      {"aileron", {0.0023365, 1.27e-3}},
      {"rudder", {-0.13054, 1.88e-3}}}},
    {"Cl",
     {{"beta", {-0.10513, 2.54e-3}},
      {"phat", {-0.52835, 9.93e-3}},
      {"rhat", {0.19259, 8.33e-3}},
      {"aileron", {-0.21168, 3.39e-3}},
      {"rudder", {0.029943, 3.86e-3}}}},
    {"CY",
     {{"beta", {-0.84513, 7.41e-3}},
      {"rhat", {0.96311, 5.53e-2}},
      {"rudder", {0.34262, 2.89e-2}}}}};

}  // namespace

TEST_CASE("estimate --method ls on f1_017 reproduces SIDPAC within one corrected sigma",
          "[nasa][cli]") {
  const auto j = estimate(data("totter_f1_017_data") + " --model lat --method ls");
  for (const auto& [eq, published] : kLateral) {
    const auto& terms = j["equations"][eq]["terms"];
    CHECK(terms.size() == published.size() + 1);  // + bias
    for (const auto& [name, ref] : published) {
      INFO(eq << " " << name);
      const auto& t = terms[name];
      const double value = t["value"], corrected = t["stderr_corrected"];
      std::printf("ls %s %-8s %11.6g  corr. sigma %9.4g  SIDPAC %11.6g (%.3g)\n", eq.c_str(),
                  name.c_str(), value, corrected, ref.value, ref.std_error_corrected);
      CHECK(std::abs(value - ref.value) <= ref.std_error_corrected);
      CHECK(corrected == Approx(ref.std_error_corrected).epsilon(0.05));  // acceptance: 5 %
    }
  }
}

TEST_CASE("estimate --method swr on f1_017: selection explained by the entry threshold",
          "[nasa][cli]") {
  const auto ls = estimate(data("totter_f1_017_data") + " --model lat --method ls");
  const auto swr = estimate(data("totter_f1_017_data") + " --model lat --method swr");
  for (const auto& [eq, published] : kLateral) {
    INFO(eq);
    const auto& e = swr["equations"][eq];
    const double threshold = e["entry_threshold"];
    std::printf("swr %s: entry threshold %.1f, selected", eq.c_str(), threshold);
    for (const auto& [name, t] : e["terms"].items()) std::printf(" %s", name.c_str());
    std::printf("\n");
    // Every linear term whose least-squares partial F exceeds the threshold is selected.
    for (const auto& [name, t] : ls["equations"][eq]["terms"].items()) {
      INFO(name << " LS partial F " << t["partial_f"]);
      if (t["partial_f"].get<double>() > threshold) CHECK(e["terms"].contains(name));
    }
    // Terms enter only with partial F at or above the threshold of their step.
    for (const auto& s : e["steps"]) {
      if (s["action"] == "enter") CHECK(s["partial_f"] >= s["entry_threshold"]);
    }
    // Selected linear estimates within two corrected sigma of SIDPAC.
    for (const auto& [name, ref] : published) {
      if (!e["terms"].contains(name)) continue;
      INFO(name);
      CHECK(std::abs(e["terms"][name]["value"].get<double>() - ref.value) <=
            2.0 * ref.std_error_corrected);
    }
  }
  // Cn's aileron: LS partial F 21.9 > F_in 20 but below the PSE-implied threshold, so out.
  const auto& cn = swr["equations"]["Cn"];
  CHECK_FALSE(cn["terms"].contains("aileron"));
  CHECK(ls["equations"]["Cn"]["terms"]["aileron"]["partial_f"].get<double>() > 20.0);
  CHECK(cn["left_out"]["aileron"]["partial_f"].get<double>() < cn["entry_threshold"].get<double>());
}

TEST_CASE("estimate --model lon on totter_demo_data reproduces SIDPAC's equation-error row",
          "[nasa][cli]") {
  const auto j = estimate(data("totter_demo_data") + " --model lon --method ls");
  // README, "Longitudinal, lon_020213f1_018": value and corrected error (2 printed digits).
  const std::map<std::string, std::map<std::string, Published>> lon = {
      {"CZ", {{"alpha", {-6.6037, 0.097}}, {"elevator", {-0.19303, 0.062}}}},
      {"Cm",
       {{"alpha", {-1.4762, 0.022}}, {"qhat", {-36.353, 0.69}}, {"elevator", {-1.8688, 0.020}}}}};
  for (const auto& [eq, published] : lon) {
    for (const auto& [name, ref] : published) {
      INFO(eq << " " << name);
      CHECK(std::abs(j["equations"][eq]["terms"][name]["value"].get<double>() - ref.value) <=
            ref.std_error_corrected);
    }
  }
}

TEST_CASE("estimate --predict: the f1_017 model predicts f1_014", "[nasa][cli]") {
  const auto j = estimate(data("totter_f1_017_data") + " --model lat --method ls --predict " +
                          data("totter_f1_014_data"));
  // Second route: the JSON estimates applied to f1_014's own columns here.
  const auto f14 = tailsim::flight_data::read_maneuvers(std::string(TAILSIM_NASA_DATA_DIR) +
                                                        "/totter_f1_014_data.csv")[0];
  for (const char* eq : {"Cn", "Cl", "CY"}) {
    INFO(eq);
    const auto& terms = j["equations"][eq]["terms"];
    const auto z = f14.values(eq);
    double sse = 0.0, sz = 0.0, sy = 0.0, mean = 0.0;
    for (double v : z) mean += v / static_cast<double>(z.size());
    double sst = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i) {
      double y = 0.0;
      for (const auto& [name, t] : terms.items()) {
        y += t["value"].get<double>() * (name == "bias" ? 1.0 : f14.values(name)[i]);
      }
      sse += (z[i] - y) * (z[i] - y);
      sst += (z[i] - mean) * (z[i] - mean);
      sz += z[i] * z[i];
      sy += y * y;
    }
    const double n = static_cast<double>(z.size());
    const double r2 = 1.0 - sse / sst;
    const double u = std::sqrt(sse / n) / (std::sqrt(sz / n) + std::sqrt(sy / n));
    const auto& p = j["prediction"]["equations"][eq];
    std::printf("predict f1_014 %s: R2 %.4f, Theil U %.4f\n", eq, p["r2"].get<double>(),
                p["theil_u"].get<double>());
    // Same sums in another order: rounding ~1e-13 relative.
    CHECK(p["r2"].get<double>() == Approx(r2).epsilon(1e-9));
    CHECK(p["theil_u"].get<double>() == Approx(u).epsilon(1e-9));
    // Theil U below 0.3: the usual mark of a usable predictive model (Jategaonkar 2006, §11).
    CHECK(u < 0.3);
  }
}

// Frequency-domain output error on the real NASA Twin Otter data against SIDPAC's fdoe
// (issue 25: fnlatss on totter_f1_017, fnlonss on totter_demo_data, 0.1–1.5 Hz). Done when
// every derivative is within 1 CRB of SIDPAC's and every bound within 10 %. The measured
// table is printed (docs/output-error.md quotes it).

#include "estimation/frequency_domain_estimation.h"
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
  double value, crb;
};

void compare(const FdoeResult& r, const std::vector<Published>& sidpac) {
  for (const auto& s : sidpac) {
    const FdTerm* p = nullptr;
    for (const auto& t : r.parameters)
      if (t.name == s.name) p = &t;
    REQUIRE(p != nullptr);
    const double d = (p->value - s.value) / s.crb;
    std::printf("%-12s %11.5g (%9.3g)  SIDPAC %11.5g (%9.3g)  diff %+5.2f CRB  bound ratio %.3f\n",
                s.name, p->value, p->crb, s.value, s.crb, d, p->crb / s.crb);
    CHECK(std::abs(d) <= 1.0);
    CHECK(std::abs(p->crb / s.crb - 1.0) <= 0.10);
  }
}

}  // namespace

TEST_CASE("fdoe, lateral totter_f1_017 reproduces SIDPAC fdoe/fnlatss") {
  const auto model = make_frequency_domain_model("sidpac-lat");
  const FdoeResult r = fdoe(*model, load("totter_f1_017_data"));
  INFO(r.message);
  REQUIRE(r.ok());
  std::printf("lateral fdoe: %d iterations, %ld frequencies\n", r.iterations,
              static_cast<long>(r.frequencies));
  compare(r, {{"CY.beta", -0.86083, 0.00713},
              {"CY.rhat", 0.88883, 0.0438},
              {"CY.rudder", 0.3417, 0.0217},
              {"Cl.beta", -0.11979, 9.19e-4},
              {"Cl.phat", -0.59285, 4.03e-3},
              {"Cl.rhat", 0.17381, 2.93e-3},
              {"Cl.aileron", -0.23304, 1.46e-3},
              {"Cl.rudder", 0.02606, 1.36e-3},
              {"Cn.beta", 0.085469, 5.54e-4},
              {"Cn.phat", -0.066103, 2.53e-3},
              {"Cn.rhat", -0.19329, 1.69e-3},
              {"Cn.aileron", -0.0036351, 9.41e-4},
              {"Cn.rudder", -0.13737, 7.73e-4}});
}

TEST_CASE("fdoe, longitudinal totter_demo_data reproduces SIDPAC fdoe/fnlonss") {
  const auto model = make_frequency_domain_model("sidpac-lon");
  const FdoeResult r = fdoe(*model, load("totter_demo_data"));
  INFO(r.message);
  REQUIRE(r.ok());
  std::printf("longitudinal fdoe: %d iterations, %ld frequencies\n", r.iterations,
              static_cast<long>(r.frequencies));
  compare(r, {{"CZ.alpha", -6.949, 0.027},
              {"CZ.elevator", -0.3466, 0.015},
              {"Cm.alpha", -1.487, 0.0067},
              {"Cm.qhat", -34.16, 0.32},
              {"Cm.elevator", -1.838, 0.0097}});
}

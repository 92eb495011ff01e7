// The SYNTHETIC trainer's campaign (synthetic/campaign_generator.h trainer_campaign(),
// data/campaigns/trainer/; not a real aircraft): the shipped files are what the generator
// makes, byte for byte; the plan is the one docs/campaign.md describes; the records carry
// the trainer's mass at its analysis weight (hand-interpolated here) and its geometry; the
// per-alpha-bin estimation of its estimation maneuvers covers five alpha bins in every
// configuration and recovers the truth's own totals (synthetic::reference_trainer_totals()).

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>

#include "core/units.h"
#include "flight_data/read_maneuver.h"
#include "synthetic/campaign_generator.h"
#include "synthetic/reference_trainer.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"
#include "workflows/campaign_estimation.h"

namespace {

using tailsim::synthetic::CampaignOptions;
using tailsim::synthetic::ManeuverAxis;
using tailsim::synthetic::trainer_campaign_plan;

const std::filesystem::path kShipped =
    std::filesystem::path(TAILSIM_SOURCE_DIR) / "data/campaigns/trainer";

tailsim::flight_data::Maneuver read_one(const std::filesystem::path& p) {
  auto m = tailsim::flight_data::read_maneuvers(p);
  REQUIRE(m.size() == 1);
  return m.front();
}

}  // namespace

TEST_CASE("the shipped trainer campaign is what the generator makes, byte for byte",
          "[campaign][trainer]") {
  tailsim::test::TempDir dir;
  const auto summary = tailsim::synthetic::generate_campaign(tailsim::synthetic::trainer_campaign(),
                                                             dir.path(), CampaignOptions{}, 2);
  REQUIRE(summary.files.size() == trainer_campaign_plan().size());
  std::set<std::string> made;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    made.insert(e.path().filename().string());
  // The shipped folder also holds the build campaign and the truth totals it reads.
  std::set<std::string> shipped;
  for (const auto& e : std::filesystem::directory_iterator(kShipped))
    if (e.path().filename() != "build.toml" && e.path().filename() != "reference_totals.csv")
      shipped.insert(e.path().filename().string());
  CHECK(made == shipped);
  for (const std::string& f : made) {
    INFO(f);
    CHECK(tailsim::test::slurp(dir.path() / f) == tailsim::test::slurp(kShipped / f));
  }
}

TEST_CASE("the trainer's plan: 2 flaps x 2 CT, five speeds each, held-out and iced maneuvers",
          "[campaign][trainer]") {
  const auto plan = trainer_campaign_plan();
  CHECK(plan.size() == 27);
  std::set<std::tuple<double, double>> configurations;
  int validation = 0, iced = 0, lateral = 0;
  for (const auto& m : plan) {
    INFO(m.id);
    configurations.insert({m.flap_deg, m.thrust_coefficient});
    if (m.ice == tailsim::IceState::iced) {
      ++iced;
      CHECK(m.validation);
    }
    if (m.validation) ++validation;
    if (m.validation && m.axis == ManeuverAxis::lateral) ++lateral;
    if (!m.validation) CHECK(m.axis == ManeuverAxis::combined);
    // 1.25 Vs and above: Vs 51 KCAS clean, 45 KCAS at flaps 20 (CLmax 1.45, 1.85 at 2,200 lb).
    CHECK(m.kcas_kt >= 1.25 * (m.flap_deg > 0 ? 45.0 : 51.0));
  }
  CHECK(configurations.size() == 4);
  CHECK(validation == 7);
  CHECK(iced == 2);
  CHECK(lateral == 1);
}

TEST_CASE("the trainer's records say what they are and carry its mass and geometry",
          "[campaign][trainer]") {
  const auto m = read_one(kShipped / "f00_ct000_clean_lon_e3211_95kt.csv");
  const auto& md = m.metadata();
  CHECK(md.aircraft.find("not a real aircraft") != std::string::npos);
  REQUIRE(md.mass_properties);
  // 2,200 lb between the 1,900 and 2,450 lb loadings: 300/550 of the way.
  CHECK(md.mass_properties->mass_kg == Approx(2200.0 * 0.45359237).epsilon(1e-12));
  CHECK(md.mass_properties->ixx_kg_m2 == Approx(1150.0 + 270.0 * 300.0 / 550.0).epsilon(1e-12));
  CHECK(md.mass_properties->iyy_kg_m2 == Approx(1600.0 + 350.0 * 300.0 / 550.0).epsilon(1e-12));
  CHECK(md.mass_properties->izz_kg_m2 == Approx(2450.0 + 500.0 * 300.0 / 550.0).epsilon(1e-12));
  CHECK(md.mass_properties->ixz_kg_m2 == 0.0);
  REQUIRE(md.reference_geometry);
  CHECK(md.reference_geometry->area_m2 == Approx(174.0 * 0.3048 * 0.3048).epsilon(1e-12));
  CHECK(md.reference_geometry->span_m == Approx(36.0 * 0.3048).epsilon(1e-12));
  CHECK(md.reference_geometry->chord_m == Approx(4.9 * 0.3048).epsilon(1e-12));
}

// As the Twin Otter's (campaign_generator_test): CZ and Cm within 0.01 at the estimate's
// reference elevator, CX after removing the thrust, the primary lateral derivatives within
// 10 % (or 3 standard errors at the fitted range's ends).
TEST_CASE("the trainer's estimation maneuvers cover five alpha bins and recover its totals",
          "[campaign][trainer]") {
  std::vector<tailsim::flight_data::Maneuver> maneuvers;
  for (const auto& m : trainer_campaign_plan())
    if (!m.validation) maneuvers.push_back(read_one(kShipped / (m.id + ".csv")));
  const auto e = tailsim::workflows::estimate_campaign_totals(maneuvers);
  REQUIRE(e.configurations.size() == 4);
  for (const auto& c : e.configurations) {
    INFO("flap " << c.flap / tailsim::units::kDegree << " CT " << c.thrust_coefficient);
    CHECK(c.maneuvers.size() == 5);
    CHECK_FALSE(c.local_model);
    for (const auto& eq : c.equations) {
      INFO(eq.channel);
      long ok = 0;
      for (const auto& b : eq.bins) ok += b.ok() ? 1 : 0;
      CHECK(ok >= 5);
    }
  }
  const auto truth = tailsim::synthetic::reference_trainer_totals();
  int compared = 0;
  for (const auto& c : e.totals.configurations) {
    const tailsim::database_builder::TotalsConfiguration* t = nullptr;
    for (const auto& tc : truth.configurations)
      if (std::abs(tc.flap - c.flap) < 1e-9 &&
          std::abs(tc.thrust_coefficient - c.thrust_coefficient) < 1e-9)
        t = &tc;
    REQUIRE(t);
    for (const auto& p : c.points) {
      if (p.alpha < c.alpha_min - 1e-9 || p.alpha > c.alpha_max + 1e-9) continue;
      const tailsim::database_builder::TotalsAtAlpha* q = nullptr;
      for (const auto& tp : t->points)
        if (std::abs(tp.alpha - p.alpha) < 1e-9) q = &tp;
      if (!q) continue;  // the truth lists -2 .. 12 deg
      INFO("flap " << c.flap / tailsim::units::kDegree << " CT " << c.thrust_coefficient
                   << " alpha " << p.alpha / tailsim::units::kDegree);
      const double dde = p.elevator - q->elevator;
      CHECK(std::abs(p.cz.value - (q->cz.value + q->cz_elevator.value * dde)) < 0.01);
      CHECK(std::abs(p.cm.value - (q->cm.value + q->cm_elevator.value * dde)) < 0.01);
      CHECK(std::abs(p.cx.value - c.thrust_coefficient - q->cx.value) < 0.01);
      const auto& l = p.lateral;
      const auto& lt = q->lateral;
      for (const auto& [name, est, tru] : {std::tuple{"CYbeta", l.cy_beta, lt.cy_beta.value},
                                           {"CYdr", l.cy_rudder, lt.cy_rudder.value},
                                           {"Clbeta", l.cl_beta, lt.cl_beta.value},
                                           {"Clp", l.cl_p, lt.cl_p.value},
                                           {"Clda", l.cl_aileron, lt.cl_aileron.value},
                                           {"Cnbeta", l.cn_beta, lt.cn_beta.value},
                                           {"Cnr", l.cn_r, lt.cn_r.value},
                                           {"Cndr", l.cn_rudder, lt.cn_rudder.value}}) {
        INFO(name << " " << est.value << " +- " << est.std_error << " truth " << tru);
        CHECK(std::abs(est.value - tru) <= std::max(0.10 * std::abs(tru), 3.0 * est.std_error));
      }
      ++compared;
    }
  }
  CHECK(compared >= 16);  // 4 configurations x 4 or more breakpoints inside the fitted range
}

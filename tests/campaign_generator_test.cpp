// The SYNTHETIC reference campaign (synthetic/campaign_generator.h, data/campaign/): the shipped
// files are what the generator makes, byte for byte; every file reads and passes the
// checks on read; data compatibility recovers the injected sensor biases (an independent
// check of the synthetic kinematics: flight-path reconstruction knows nothing of the
// simulator); `tailsim data info` reads them; a noise-free maneuver replayed against the
// truth database reproduces itself; the per-alpha-bin estimation of the shipped estimation
// maneuvers covers at least five alpha bins in every configuration and column and recovers
// the truth totals (synthetic::reference_twin_otter_totals(), independent numbers).

#include <catch2/catch.hpp>

#include <toml++/toml.h>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <tuple>

#include "estimation/data_compatibility.h"
#include "flight_data/csv_reader.h"
#include "flight_data/read_maneuver.h"
#include "simulator/replay.h"
#include "synthetic/campaign_generator.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"
#include "workflows/campaign_estimation.h"
#include "workflows/maneuver_replay.h"

namespace {

using tailsim::synthetic::CampaignOptions;
using tailsim::synthetic::ManeuverAxis;
using tailsim::synthetic::ManeuverPlan;
using tailsim::synthetic::reference_campaign_plan;

const std::filesystem::path kShipped = std::filesystem::path(TAILSIM_SOURCE_DIR) / "data/campaign";

std::string bytes(const std::filesystem::path& p) { return tailsim::test::slurp(p); }

const tailsim::flight_data::Maneuver read_one(const std::filesystem::path& p) {
  auto m = tailsim::flight_data::read_maneuvers(p);
  REQUIRE(m.size() == 1);
  return m.front();
}

double estimate(const tailsim::estimation::CompatibilityResult& r, const std::string& name,
                double& se) {
  for (const auto& e : r.estimates)
    if (e.name == name) {
      se = e.std_error;
      return e.value;
    }
  FAIL("no estimate " << name);
  return 0.0;
}

// Index of the first maneuver of the plan that `pred` accepts.
template <class Pred>
std::size_t first_index(const std::vector<ManeuverPlan>& plan, Pred pred) {
  for (std::size_t i = 0; i < plan.size(); ++i)
    if (pred(plan[i])) return i;
  FAIL("no such maneuver in the plan");
  return 0;
}

}  // namespace

TEST_CASE("the shipped campaign is what the generator makes, byte for byte", "[campaign]") {
  tailsim::test::TempDir dir;
  // Two threads: parallel_map must not change a bit.
  const auto summary = tailsim::synthetic::generate_campaign(dir.path(), CampaignOptions{}, 2);
  REQUIRE(summary.files.size() == reference_campaign_plan().size());
  std::set<std::string> shipped;
  for (const auto& e : std::filesystem::directory_iterator(kShipped))
    shipped.insert(e.path().filename().string());
  std::set<std::string> made;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    made.insert(e.path().filename().string());
  CHECK(made == shipped);
  for (const std::string& f : made) {
    INFO(f);
    CHECK(bytes(dir.path() / f) == bytes(kShipped / f));
  }
  CHECK(summary.bytes < 20u * 1000u * 1000u);  // issue 7: under 20 MB
}

TEST_CASE("the plan covers every configuration, input shape and both splits", "[campaign]") {
  const auto plan = reference_campaign_plan();
  std::set<std::string> configs, shapes_ele, shapes_ail, shapes_rud;
  std::map<std::string, std::set<double>> estimation_speeds;  // per clean configuration
  std::set<std::string> validation_lon_per_flap, validation_lat_per_flap;
  int validation = 0;
  for (const auto& m : plan) {
    const std::string config =
        std::to_string(m.flap_deg) + "/" + std::to_string(m.thrust_coefficient);
    configs.insert(config + (m.ice == tailsim::IceState::iced ? "i" : "c"));
    // The surfaces with an input are exactly those of the axis.
    CHECK(m.elevator.has_value() == (m.axis != ManeuverAxis::lateral));
    CHECK(m.aileron.has_value() == (m.axis != ManeuverAxis::longitudinal));
    CHECK(m.rudder.has_value() == m.aileron.has_value());
    if (m.elevator) shapes_ele.insert(to_string(*m.elevator));
    if (m.aileron) shapes_ail.insert(to_string(*m.aileron));
    if (m.rudder) shapes_rud.insert(to_string(*m.rudder));
    // Iced maneuvers are validation only: the clean estimation skips them.
    if (m.ice == tailsim::IceState::iced) CHECK(m.validation);
    if (!m.validation) estimation_speeds[config].insert(m.kcas_kt);
    if (m.validation && m.axis == ManeuverAxis::longitudinal)
      validation_lon_per_flap.insert(std::to_string(m.flap_deg));
    if (m.validation && m.axis == ManeuverAxis::lateral)
      validation_lat_per_flap.insert(std::to_string(m.flap_deg));
    validation += m.validation ? 1 : 0;
  }
  CHECK(configs.size() == 18);  // 3 flaps x 3 CT x 2 ice states
  CHECK(shapes_ele.size() == 3);
  CHECK(shapes_ail.size() == 3);
  CHECK(shapes_rud.size() == 3);
  REQUIRE(estimation_speeds.size() == 9);
  for (const auto& [config, speeds] : estimation_speeds) {
    INFO(config);
    CHECK(speeds.size() >= 5);
  }
  CHECK(validation_lon_per_flap.size() == 3);
  CHECK(validation_lat_per_flap.size() == 3);
  CHECK(validation > 0);
  CHECK(validation < static_cast<int>(plan.size()) / 2);
}

TEST_CASE("the inputs of a maneuver come one axis after the other, inside the record",
          "[campaign]") {
  for (const auto& m : reference_campaign_plan()) {
    INFO(m.id);
    const auto s = tailsim::synthetic::maneuver_schedule(m);
    CHECK(s.elevator.has_value() == m.elevator.has_value());
    CHECK(s.aileron.has_value() == m.aileron.has_value());
    CHECK(s.rudder.has_value() == m.rudder.has_value());
    double t = 0.0;
    for (const auto& in : {s.elevator, s.aileron, s.rudder}) {
      if (!in) continue;
      CHECK(in->start_s > t);  // after the previous axis's last edge (and its 0.1-s ramp)
      CHECK(in->amplitude_rad > 0.0);
      CHECK(in->amplitude_rad <= 6.0 * M_PI / 180.0 + 1e-12);
      t = in->end_s() + 0.1;
    }
    CHECK(s.duration_s >= t + 2.0);  // the response to the last pulse is recorded
    CHECK(s.duration_s <= 25.0);     // the size budget (issue 7: whole folder < 20 MB)
  }
}

TEST_CASE("campaign.toml lists every maneuver with its split, file and configuration",
          "[campaign]") {
  const toml::table t = toml::parse_file((kShipped / "campaign.toml").string());
  CHECK(t["campaign"]["seed"].value<std::int64_t>() == CampaignOptions{}.seed);
  CHECK(t["campaign"]["synthetic"].value<bool>() == true);
  CHECK(t["truth"]["database"].value<std::string>() ==
        tailsim::synthetic::reference_twin_otter().identity().name);
  const auto b = tailsim::synthetic::campaign_biases();
  CHECK(t["biases"]["q_deg_s"].value<double>().value_or(0.0) == Approx(b.q * 180.0 / M_PI));
  const toml::array* list = t["maneuver"].as_array();
  const auto plan = reference_campaign_plan();
  REQUIRE(list);
  REQUIRE(list->size() == plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const toml::table& m = *(*list)[i].as_table();
    INFO(plan[i].id);
    CHECK(m["id"].value<std::string>() == plan[i].id);
    CHECK(std::filesystem::exists(kShipped / m["file"].value<std::string>().value_or("")));
    CHECK(m["split"].value<std::string>() ==
          std::string(plan[i].validation ? "validation" : "estimation"));
    CHECK(m["flap_deg"].value<double>() == plan[i].flap_deg);
    CHECK(m["kcas_kt"].value<double>() == plan[i].kcas_kt);
  }
}

TEST_CASE("every shipped file reads, passes the checks on read and carries its split",
          "[campaign]") {
  for (const auto& m : reference_campaign_plan()) {
    INFO(m.id);
    const auto r = read_one(kShipped / (m.id + ".csv"));
    CHECK(r.metadata().maneuver_id == m.id);
    CHECK(r.rate_hz() == Approx(50.0).epsilon(1e-9));
    CHECK(r.metadata().mass_properties.has_value());
    CHECK(r.metadata().reference_geometry.has_value());
    REQUIRE(r.metadata().configuration.flap_rad.has_value());
    CHECK(*r.metadata().configuration.flap_rad == Approx(m.flap_deg * M_PI / 180.0).margin(1e-12));
    CHECK(r.metadata().configuration.ice == m.ice);
    bool split_found = false;
    for (const auto& [k, v] : r.metadata().other)
      if (k == "split") {
        split_found = true;
        CHECK(v == (m.validation ? "validation" : "estimation"));
      }
    CHECK(split_found);
    for (const char* c : {"CX", "CY", "CZ", "Cl", "Cm", "Cn", "qbar", "alt", "CT", "psi"})
      CHECK(r.has(c));
  }
}

// The rate-gyro noise integrates into the reconstructed attitude as a random walk, which
// reconstruct_flight_path's output-error weighting does not model (its standard errors
// are then optimistic, data_compatibility.h). The rate bias is in effect the slope of a
// line (with intercept, theta0) fitted to that walk: for a walk of diffusion
// sigma^2 dt over a record of length T the slope's standard deviation is
// sigma sqrt(dt) sqrt(6 / (5 T)) (OLS slope of a Brownian motion). The test allows 3 times
// the root-sum-square of that and the estimator's standard error.
double walk_sigma(double rate_noise, double dt, double duration) {
  return rate_noise * std::sqrt(dt) * std::sqrt(6.0 / (5.0 * duration));
}

tailsim::estimation::CompatibilityResult compatibility(const tailsim::flight_data::Maneuver& m,
                                                       bool lon) {
  tailsim::estimation::CompatibilityOptions o;  // scale factors as `tailsim check` auto picks
  o.alpha_scale = o.theta_scale = lon;
  o.beta_scale = o.phi_scale = !lon;
  return tailsim::estimation::reconstruct_flight_path(m, o);
}

TEST_CASE("data compatibility recovers the injected biases within 3 sigma", "[campaign]") {
  const auto b = tailsim::synthetic::campaign_biases();
  const double rate_noise = 0.05 * M_PI / 180.0;  // campaign_generator.h
  for (const char* id : {"f00_ct007_clean_lon_edbl_105kt", "f10_ct007_iced_lat_adbl_r211_92kt"}) {
    INFO(id);
    const auto m = read_one(kShipped / (std::string(id) + ".csv"));
    const auto r = compatibility(m, std::string(id).find("_lon_") != std::string::npos);
    REQUIRE(r.status == tailsim::estimation::CompatibilityStatus::converged);
    const double walk = walk_sigma(rate_noise, 0.02, m.duration_s());
    for (const auto& [name, truth] : {std::pair{"ax_bias", b.ax},
                                      {"ay_bias", b.ay},
                                      {"az_bias", b.az},
                                      {"p_bias", b.p},
                                      {"q_bias", b.q},
                                      {"r_bias", b.r}}) {
      double se = 0.0;
      const double value = estimate(r, name, se);
      const bool rate = name[0] == 'p' || name[0] == 'q' || name[0] == 'r';
      const double sigma = std::hypot(se, rate ? walk : 0.0);
      INFO(name << " = " << value << " +- " << se << " (walk " << walk << "), injected " << truth);
      CHECK(se > 0.0);
      CHECK(std::abs(value - truth) <= 3.0 * sigma);
    }
  }
}

TEST_CASE("without noise, data compatibility recovers the biases almost exactly", "[campaign]") {
  // Biases and turbulence on, white noise off: only the kinematics' consistency (and the
  // reconstruction's linear-between-samples inputs) limits the estimates. Bounds: 1 % of
  // each injected bias, far below the differences a wrong sign or frame would make.
  const auto truth = tailsim::synthetic::reference_twin_otter();
  CampaignOptions o;
  o.noise = false;
  const auto plan = reference_campaign_plan();
  const auto b = tailsim::synthetic::campaign_biases();
  const std::size_t lon = first_index(plan, [](const ManeuverPlan& m) {
    return m.axis == ManeuverAxis::longitudinal && m.ice == tailsim::IceState::iced;
  });
  const std::size_t lat = first_index(plan, [](const ManeuverPlan& m) {
    return m.axis == ManeuverAxis::lateral && m.flap_deg == 10.0;
  });
  for (const std::size_t i : {lon, lat}) {
    INFO(plan[i].id);
    const auto m = tailsim::synthetic::generate_maneuver(truth, plan[i], i, o);
    const auto r = compatibility(m, plan[i].axis == ManeuverAxis::longitudinal);
    for (const auto& [name, injected] : {std::pair{"ax_bias", b.ax},
                                         {"ay_bias", b.ay},
                                         {"az_bias", b.az},
                                         {"p_bias", b.p},
                                         {"q_bias", b.q},
                                         {"r_bias", b.r}}) {
      double se = 0.0;
      const double value = estimate(r, name, se);
      INFO(name << " = " << value << ", injected " << injected);
      CHECK(std::abs(value - injected) <= 0.01 * std::abs(injected));
    }
  }
}

TEST_CASE("tailsim data info reads the campaign files", "[campaign]") {
  const auto plan = reference_campaign_plan();
  const std::string a = (kShipped / (plan.front().id + ".csv")).string();
  const std::string c = (kShipped / (plan.back().id + ".csv")).string();
  const auto r = tailsim::test::run_tailsim("data info --json " + a + " " + c);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["files"].size() == 2);
  CHECK(j["files"][0]["maneuver"] == plan.front().id);
  CHECK(j["files"][1]["maneuver"] == plan.back().id);
  CHECK(j["files"][0]["rate_hz"].get<double>() == Approx(50.0));
}

TEST_CASE("a noise-free maneuver replays against the truth with Theil U below 1e-5", "[campaign]") {
  const auto truth = tailsim::synthetic::reference_twin_otter();
  CampaignOptions clean;
  clean.noise = clean.biases = clean.turbulence = false;
  const auto plan = reference_campaign_plan();
  tailsim::test::TempDir dir;
  // A longitudinal iced, powered maneuver, a lateral one and a combined one (flaps 20, the
  // lowest speed), through the CSV format.
  const std::size_t lon = first_index(plan, [](const ManeuverPlan& m) {
    return m.axis == ManeuverAxis::longitudinal && m.ice == tailsim::IceState::iced &&
           m.thrust_coefficient > 0.0;
  });
  const std::size_t lat = first_index(plan, [](const ManeuverPlan& m) {
    return m.axis == ManeuverAxis::lateral && m.flap_deg == 20.0;
  });
  const std::size_t combined = first_index(plan, [](const ManeuverPlan& m) {
    return m.axis == ManeuverAxis::combined && m.flap_deg == 20.0 && m.kcas_kt < 70.0;
  });
  for (const std::size_t i : {lon, lat, combined}) {
    INFO(plan[i].id);
    const auto made = tailsim::synthetic::generate_maneuver(truth, plan[i], i, clean);
    const auto path = dir.path() / (plan[i].id + ".csv");
    tailsim::synthetic::write_maneuver_csv(path, made);
    const auto m = read_one(path);
    const auto r = tailsim::workflows::replay_record(m, truth);
    const auto h = tailsim::simulator::replay(truth, r.setup, r.record);
    // The channels the maneuver excites (acceptance.longitudinal / .lateral); the files keep
    // 7 significant digits, so the replayed surfaces and initial state carry rounding of
    // 5e-8 relative, which the integration over up to 25 s grows to a few 1e-6 at most:
    // 1e-5 is that, and still three decades below the noisy files' U (>= 0.01).
    const bool lon_axis = plan[i].axis != ManeuverAxis::lateral;
    const bool lat_axis = plan[i].axis != ManeuverAxis::longitudinal;
    int checked = 0;
    for (const auto& f : tailsim::workflows::replay_fit(m, h)) {
      INFO(f.channel << " U = " << f.fit.theil_u);
      const bool lon_channel =
          f.channel == "alpha" || f.channel == "q" || f.channel == "theta" || f.channel == "az";
      const bool lat_channel =
          f.channel == "beta" || f.channel == "p" || f.channel == "r" || f.channel == "phi";
      if ((lon_axis && lon_channel) || (lat_axis && lat_channel)) {
        CHECK(f.fit.theil_u < 1e-5);
        ++checked;
      }
    }
    CHECK(checked == (lon_axis ? 4 : 0) + (lat_axis ? 4 : 0));
  }
}

// The shipped estimation maneuvers (clean, split = estimation) through the per-alpha-bin
// estimation: every configuration gets at least five fitted bins in every equation (issue
// 7's coverage; the old two-speed plan gave two), and the totals are compared with the
// truth's own totals (synthetic::reference_twin_otter_totals(): UIUC numbers, flaps 0
// and 10) over each configuration's fitted alpha range. Tolerances: CZ and Cm carry the
// uncorrected sensor biases (az +0.05 m/s^2 is 0.002..0.005 in CZ at these speeds; the q
// bias moves Cm by Cmq q c/2V, about 0.002), so 0.01 in CZ and Cm; the primary lateral
// derivatives within 10 % (measured 2..8 %; a lost axis, sign or factor 2 fails).
// CX includes the thrust (T/(qbar S) along x, cx_includes_thrust) and the reference's does
// not: compared after subtracting CT. The elevator and pitch-damping derivatives are not
// compared: the truth's tail tables and downwash lag make its effective CZde, Cmde, Cmq
// differ from the UIUC numbers the reference totals list (docs/campaign.md).
TEST_CASE("the shipped estimation maneuvers cover five alpha bins and recover the truth totals",
          "[campaign]") {
  std::vector<tailsim::flight_data::Maneuver> maneuvers;
  for (const auto& m : reference_campaign_plan())
    if (!m.validation) maneuvers.push_back(read_one(kShipped / (m.id + ".csv")));
  const auto e = tailsim::workflows::estimate_campaign_totals(maneuvers);
  REQUIRE(e.configurations.size() == 9);
  for (const auto& c : e.configurations) {
    INFO("flap " << c.flap * 180.0 / M_PI << " CT " << c.thrust_coefficient);
    CHECK(c.maneuvers.size() == 5);
    for (const auto& eq : c.equations) {
      INFO(eq.channel);
      long ok = 0;
      for (const auto& b : eq.bins) ok += b.ok() ? 1 : 0;
      CHECK(ok >= 5);
    }
  }
  const auto truth = tailsim::synthetic::reference_twin_otter_totals();
  int compared = 0;
  for (const auto& c : e.totals.configurations) {
    const tailsim::database_builder::TotalsConfiguration* t = nullptr;
    for (const auto& tc : truth.configurations)
      if (std::abs(tc.flap - c.flap) < 1e-9 &&
          std::abs(tc.thrust_coefficient - c.thrust_coefficient) < 1e-9)
        t = &tc;
    if (!t) continue;  // the truth's totals list flaps 0 and 10 only
    for (const auto& p : c.points) {
      if (p.alpha < c.alpha_min - 1e-9 || p.alpha > c.alpha_max + 1e-9) continue;
      const tailsim::database_builder::TotalsAtAlpha* q = nullptr;
      for (const auto& tp : t->points)
        if (std::abs(tp.alpha - p.alpha) < 1e-9) q = &tp;
      REQUIRE(q);
      INFO("flap " << c.flap * 180.0 / M_PI << " CT " << c.thrust_coefficient << " alpha "
                   << p.alpha * 180.0 / M_PI);
      // The truth's totals are at its own reference elevator: move them to the estimate's
      // with the truth's elevator derivatives (a fraction of a degree apart).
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
        // 10 %, or 3 standard errors where the curve fit is least sure (the fitted range's
        // end breakpoints, past the outermost bin's mean alpha).
        CHECK(std::abs(est.value - tru) <= std::max(0.10 * std::abs(tru), 3.0 * est.std_error));
      }
      ++compared;
    }
  }
  CHECK(compared >= 20);  // 6 configurations x 4 or 5 breakpoints inside the fitted range
}

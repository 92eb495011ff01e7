// `tailsim pipeline data/campaigns/nasa_twin_otter.toml`: REAL flight data through the whole
// chain (check, estimate, build, nonlinear replay of the held-out maneuvers, tuning), judged
// against independent figures: SIDPAC's published equation-error estimates of the same
// maneuvers (../shared/data/nasa-twin-otter/README.md) for what the candidate holds, SIDPAC's
// published output-error estimates for where tuning moves it, the absolute Theil U
// limit and the built-in reference database's replay of the same maneuvers. Skipped (exit 77)
// when ../shared/data/nasa-twin-otter is absent.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace fs = std::filesystem;
using nlohmann::json;
using tailsim::test::run_tailsim;

namespace {

const fs::path kCampaign =
    fs::path(TAILSIM_SOURCE_DIR) / "data" / "campaigns" / "nasa_twin_otter.toml";

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

// A column of the totals CSV (database_builder/estimated_totals_csv.h) at alpha 0.
std::map<std::string, double> totals_at_zero(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, header;
  while (std::getline(in, line))
    if (!line.empty() && line[0] != '#') {
      header = line;
      break;
    }
  const auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::stringstream ss(s);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  const std::vector<std::string> names = split(header);
  std::map<std::string, double> out;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    if (cells.size() != names.size() || std::stod(cells[2]) != 0.0) continue;  // alpha_deg
    for (std::size_t i = 0; i < names.size(); ++i) out[names[i]] = std::stod(cells[i]);
  }
  return out;
}

}  // namespace

TEST_CASE("the NASA Twin Otter campaign: rebuilt from real data, replayed, tuned",
          "[nasa][pipeline]") {
  const tailsim::test::TempDir dir;
  const auto r = run_tailsim(std::string("pipeline ")
                                 .append(quoted(kCampaign))
                                 .append(" --out ")
                                 .append(quoted(dir.path() / "out"))
                                 .append(" --registry ")
                                 .append(quoted(dir.path() / "tables"))
                                 .append(" --json"));
  INFO(r.err);
  const json j = json::parse(r.out);
  // The campaign passes its acceptance (exit 0) and publishes.
  INFO(j["failures"].dump());
  CHECK(j["passed"].get<bool>());
  CHECK(r.exit_code == 0);

  // Held out, replayed through the nonlinear simulator with the record's mass, inertia,
  // c.g. and air: real data, each within the mean-U limit 0.12 on its axis's primary
  // channels and below the reference database's mean on the same replay, totter_9752ed20
  // (185 ft/s, trim alpha 3.5 deg, another flight) included; the tuned database no worse
  // than the candidate on any of them.
  const std::map<std::string, std::string> held_out = {{"totter_f1_014", "lateral"},
                                                       {"totter_pred_data", "longitudinal"},
                                                       {"totter_9752ed20", "longitudinal"},
                                                       {"oe_lon_demo_data", "longitudinal"}};
  REQUIRE(j["validation"].size() == held_out.size());
  for (const auto& v : j["validation"]) {
    const std::string id = v["maneuver"];
    INFO(id);
    REQUIRE(held_out.contains(id));
    CHECK(v["data"] == "real");
    CHECK(v["axis"] == held_out.at(id));
    CHECK(v.contains("start_window"));
    const json& mean = v["mean_theil_u"][held_out.at(id)];
    const double u = mean["theil_u"], u_reference = mean["theil_u_reference"],
                 u_tuned = mean["theil_u_tuned"];
    WARN(id << ": mean U " << u << " (reference " << u_reference << ", tuned " << u_tuned << ")");
    CHECK(u <= 0.12);
    CHECK(u < u_reference);
    CHECK(u_tuned <= u);
    for (const auto& [name, c] : v["channels"].items()) CHECK(c.contains("theil_u_reference"));
  }

  // The candidate holds SIDPAC's equation-error estimates of the estimation maneuvers
  // (f1_017 lateral, totter_demo_data longitudinal), within one published corrected standard
  // error: the same data, the same equations, another implementation.
  const std::map<std::string, double> t = totals_at_zero(dir.path() / "out" / "totals.csv");
  struct Published {
    const char* column;
    double value, sigma;
  };
  for (const Published& p : {Published{"Cnbeta_per_rad", 0.085437, 1.16e-3},
                             {"Cnp_per_rad", -0.051511, 4.01e-3},
                             {"Cnr_per_rad", -0.19758, 3.66e-3},
                             {"Cnda_per_rad", 0.0023365, 1.27e-3},
                             {"Cndr_per_rad", -0.13054, 1.88e-3},
                             {"Clbeta_per_rad", -0.10513, 2.54e-3},
                             {"Clp_per_rad", -0.52835, 9.93e-3},
                             {"Clr_per_rad", 0.19259, 8.33e-3},
                             {"Clda_per_rad", -0.21168, 3.39e-3},
                             {"Cldr_per_rad", 0.029943, 3.86e-3},
                             {"Cmq_per_rad", -36.353, 0.69},
                             {"Cmde_per_rad", -1.8688, 0.020}}) {
    INFO(p.column);
    REQUIRE(t.contains(p.column));
    CHECK(std::abs(t.at(p.column) - p.value) < p.sigma);
  }
  // Cm_alpha through the local model's trim line: d(de_ref)/d(alpha) = -Cm_alpha / Cm_de.
  {
    std::ifstream in(dir.path() / "out" / "totals.csv");
    std::map<double, double> elevator;  // alpha_deg -> elevator_deg
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '#' || line[0] == 'f') continue;
      std::stringstream ss(line);
      std::vector<double> v;
      for (std::string c; std::getline(ss, c, ',');) v.push_back(std::stod(c));
      elevator[v[2]] = v[5];
    }
    const double slope = (elevator.at(2.0) - elevator.at(-2.0)) / 4.0;
    const double cma = -slope * t.at("Cmde_per_rad");
    INFO("Cm_alpha from the trim line " << cma);
    CHECK(std::abs(cma - -1.4762) < 0.022);
  }

  // Tuning through the nonlinear simulator moves the lateral derivatives from the equation-
  // error values toward SIDPAC's output-error ones (f1_017, published): in Cramer-Rao bounds
  // of the latter, the tuned set is less than half as far from them as the candidate's.
  REQUIRE(j["tune"]["stages"].size() == 2);
  const json& lateral = j["tune"]["stages"][1];
  CHECK(lateral["axis"] == "lateral");
  CHECK(lateral["status"] == "ok");
  struct Oe {
    const char* table;
    const char* column;
    double value, crb;
  };
  double before = 0.0, after = 0.0;
  for (const Oe& o : {Oe{"Cl_beta", "Clbeta_per_rad", -0.11959, 6.1e-4},
                      {"Cl_p", "Clp_per_rad", -0.58590, 2.6e-3},
                      {"Cl_r", "Clr_per_rad", 0.18888, 1.8e-3},
                      {"Cl_da", "Clda_per_rad", -0.22818, 9.2e-4},
                      {"Cl_dr", "Cldr_per_rad", 0.042212, 7.5e-4},
                      {"Cn_beta", "Cnbeta_per_rad", 0.086376, 2.1e-4},
                      {"Cn_p", "Cnp_per_rad", -0.064414, 9.8e-4},
                      {"Cn_r", "Cnr_per_rad", -0.19059, 6.2e-4},
                      {"Cn_da", "Cnda_per_rad", -0.0029796, 3.6e-4},
                      {"Cn_dr", "Cndr_per_rad", -0.13548, 2.7e-4}}) {
    const double ee = t.at(o.column);
    const double tuned = ee * lateral["params"][o.table]["value"].get<double>();
    WARN(o.table << ": equation error " << ee << " (" << (ee - o.value) / o.crb << " CRB), tuned "
                 << tuned << " (" << (tuned - o.value) / o.crb << " CRB) from SIDPAC OE "
                 << o.value);
    before += std::pow((ee - o.value) / o.crb, 2);
    after += std::pow((tuned - o.value) / o.crb, 2);
  }
  CHECK(std::sqrt(after) < 0.5 * std::sqrt(before));

  // What the pipeline decided about the records: their reference geometry and c.g., and
  // the elevator matched per side of zero deflection.
  const std::string notes = j["notes"].dump();
  CHECK(notes.find("reference geometry from the estimation records") != std::string::npos);
  CHECK(notes.find("moment reference point") != std::string::npos);
  CHECK(notes.find("elevator effectiveness matched per side") != std::string::npos);

  // The demo's elevator data lie on both sides of zero and show one effectiveness (the
  // delevator_other candidate stays out: both sides are SIDPAC's Cm_de, as above), so the
  // candidate's tail is matched to it on both sides. Output error through the nonlinear
  // simulator on the same record (another method), tuning the elevator increment per side
  // from the candidate, then leaves it within 6 %; from the section data's own tail (not
  // matched per side) it asks for about -10 % trailing edge up and +13 % down.
  CHECK(t.at("Cmde_up_per_rad") == t.at("Cmde_per_rad"));
  CHECK(t.at("Cmde_down_per_rad") == t.at("Cmde_per_rad"));
  const auto tuned = run_tailsim(
      std::string("tune --db ")
          .append(quoted(dir.path() / "out" / "candidate.h5"))
          .append(" --maneuvers ")
          .append(quoted(fs::path(kCampaign).parent_path() / "../../../shared/data/nasa-twin-otter/"
                                                             "totter_demo_data.mat"))
          .append(" --params CL_t@up,CL_t@down --start-window 1 --json --out ")
          .append(quoted(dir.path() / "sides.h5")));
  INFO(tuned.err);
  REQUIRE(tuned.exit_code == 0);
  const json k = json::parse(tuned.out);
  for (const char* side : {"CL_t@up", "CL_t@down"}) {
    const double f = k["params"][side]["value"];
    WARN(side << ": output error from the candidate " << f << " +- "
              << k["params"][side]["stderr_corrected"].get<double>());
    CHECK(std::abs(f - 1.0) < 0.06);
  }
}

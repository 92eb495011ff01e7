// `tailsim tune` on CSV doublets simulated from a known database (the reference Twin Otter
// with Cmq_wb x 1.3 and CL_t x 0.92): the contract's JSON, the estimates within 3 CRB of
// the truth, the candidate file equal to the starting database with the estimated changes
// (workflows::tuned_database), its /provenance (parameters, bounds, maneuver SHA-256s checked
// against coreutils' sha256sum) and bad usage (unknown table, not a breakpoint).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>

#include "core/hdf5_file.h"
#include "synthetic/reference_twin_otter.h"
#include "tests/run_command.h"
#include "tests/synthetic_doublets.h"
#include "tests/temp_dir.h"
#include "workflows/tuning_parameters.h"

namespace fs = std::filesystem;
using namespace tailsim;
using test::run_tailsim;

namespace {

std::string quoted(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

std::string sha256sum(const fs::path& p) {
  FILE* f = popen(std::string("sha256sum ").append(quoted(p)).c_str(), "r");
  REQUIRE(f != nullptr);
  char buf[65] = {};
  REQUIRE(std::fread(buf, 1, 64, f) == 64);
  pclose(f);
  return std::string(buf, 64);
}

}  // namespace

TEST_CASE("tailsim tune recovers scale factors and writes a candidate with provenance",
          "[cli][tune]") {
  const test::TempDir dir;
  const AeroDatabase ref = synthetic::reference_twin_otter();
  const auto params = workflows::parse_tuning_parameters(ref, "Cmq_wb,CL_t", IceState::clean);
  const std::vector<double> truth{1.3, 0.92};
  const AeroDatabase truth_db = workflows::tuned_database(ref, params, truth, IceState::clean);
  std::mt19937_64 rng(5);
  std::vector<fs::path> files;
  std::string args = "tune --db reference --params Cmq_wb,CL_t --json --out ";
  const fs::path out = dir.path() / "tuned.h5", plots = dir.path() / "plots";
  args.append(quoted(out)).append(" --plot ").append(quoted(plots)).append(" --maneuvers");
  for (const auto& d : test::doublet_campaign(4, 5.0)) {
    files.push_back(dir.path() / (d.id + ".csv"));
    test::write_maneuver_csv(files.back().string(), test::synthetic_doublet(truth_db, d, {}, rng));
    args.append(" ").append(quoted(files.back()));
  }
  const auto r = run_tailsim(args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"params", "cost_initial", "cost_final", "iterations", "db_out"})
    CHECK(j.contains(key));
  CHECK(j["db_out"] == out.string());
  CHECK(j["cost_final"].get<double>() < j["cost_initial"].get<double>());
  std::vector<double> values;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = j["params"][params[i].name];
    INFO(params[i].name << " " << p.dump());
    CHECK(p["initial"] == 1.0);
    CHECK(std::abs(p["value"].get<double>() - truth[i]) < 3.0 * p["crb"].get<double>());
    values.push_back(p["value"].get<double>());
  }
  // Before/after: 4 maneuvers x 5 longitudinal outputs, each replayed with the reference
  // (30 % off in Cmq_wb, 8 % in CL_t) and with the tuned database. The records were flown
  // on the truth with noise, so the tuned fit must be better on the pitch channels, and
  // close to the noise floor (Theil U well under the 0.10 the campaigns accept).
  REQUIRE(j["fits"].size() == 4u * 5u);
  for (const auto& f : j["fits"]) {
    INFO(f.dump());
    REQUIRE(f["before"].is_object());
    REQUIRE(f["after"].is_object());
    const std::string c = f["channel"].get<std::string>();
    if (c == "q" || c == "alpha")
      CHECK(f["after"]["rms"].get<double>() < f["before"]["rms"].get<double>());
    CHECK(f["after"]["theil_u"].get<double>() < 0.10);
    // --plot: the overlay of this maneuver and output, with the three histories.
    const fs::path svg =
        plots / (f["maneuver"].get<std::string>() + "_" + f["channel"].get<std::string>() + ".svg");
    REQUIRE(fs::is_regular_file(svg));
    const std::string text = test::slurp(svg);
    CHECK(text.find("measured") != std::string::npos);
    CHECK(text.find("before (Theil U") != std::string::npos);
    CHECK(text.find("after (Theil U") != std::string::npos);
  }
  // The candidate is the starting database with the estimated changes, nothing else.
  const AeroDatabase tuned = read_aero_database(out);
  const AeroDatabase expect = workflows::tuned_database(ref, params, values, IceState::clean);
  CHECK(tuned.identity().kind == DatabaseKind::candidate);
  CHECK(tuned.wing_body().cm_q.values() == expect.wing_body().cm_q.values());
  CHECK(tuned.tail(IceState::clean).lift.values() == expect.tail(IceState::clean).lift.values());
  CHECK(tuned.tail(IceState::iced).lift.values() == ref.tail(IceState::iced).lift.values());
  CHECK(tuned.wing_body().cz.values() == ref.wing_body().cz.values());

  const auto prov = hdf5::File::open(out).root().open_group("provenance");
  const auto pp = nlohmann::json::parse(prov.read_string_attribute("tune_parameters"));
  REQUIRE(pp.size() == 2);
  CHECK(pp[0]["table"] == "Cmq_wb");
  CHECK(pp[0]["kind"] == "scale");
  CHECK(pp[0]["value"] == j["params"]["Cmq_wb"]["value"]);
  CHECK(pp[0]["crb"] == j["params"]["Cmq_wb"]["crb"]);
  const auto pm = nlohmann::json::parse(prov.read_string_attribute("tune_maneuvers"));
  REQUIRE(pm.size() == files.size());
  for (std::size_t i = 0; i < files.size(); ++i) {
    CHECK(pm[i]["path"] == files[i].string());
    CHECK(pm[i]["sha256"] == sha256sum(files[i]));
  }
  CHECK(prov.read_string_attribute("tune_source_database") == "reference");
  CHECK(prov.read_string_attribute("tune_status") == "ok");
}

TEST_CASE("tailsim tune tunes lateral-directional tables against lateral doublets", "[cli][tune]") {
  const test::TempDir dir;
  const AeroDatabase ref = synthetic::reference_twin_otter();
  const auto params = workflows::parse_tuning_parameters(ref, "Cl_p,Cn_r", IceState::clean);
  const std::vector<double> truth{0.85, 1.2};
  const AeroDatabase truth_db = workflows::tuned_database(ref, params, truth, IceState::clean);
  std::mt19937_64 rng(8);
  const fs::path out = dir.path() / "tuned.h5";
  std::string args = std::string("tune --db reference --params Cl_p,Cn_r --json --out ")
                         .append(quoted(out))
                         .append(" --maneuvers");
  for (const auto& d : test::lateral_doublet_campaign(4, 6.0)) {
    const fs::path f = dir.path() / (d.id + ".csv");
    test::write_maneuver_csv(f.string(),
                             test::synthetic_doublet(truth_db, d, test::lateral_noise(), rng));
    args.append(" ").append(quoted(f));
  }
  const auto r = run_tailsim(args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  std::vector<double> values;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = j["params"][params[i].name];
    INFO(params[i].name << " " << p.dump());
    CHECK(std::abs(p["value"].get<double>() - truth[i]) < 3.0 * p["crb"].get<double>());
    values.push_back(p["value"].get<double>());
  }
  const AeroDatabase tuned = read_aero_database(out);
  const AeroDatabase expect = workflows::tuned_database(ref, params, values, IceState::clean);
  CHECK(tuned.lateral().cl_p.values() == expect.lateral().cl_p.values());
  CHECK(tuned.lateral().cn_r.values() == expect.lateral().cn_r.values());
  CHECK(tuned.lateral().cn_beta.values() == ref.lateral().cn_beta.values());
  CHECK(tuned.wing_body().cm_q.values() == ref.wing_body().cm_q.values());
}

TEST_CASE("tailsim tune names a bad parameter and writes nothing", "[cli][tune]") {
  const test::TempDir dir;
  std::mt19937_64 rng(1);
  test::DoubletSpec d;
  d.duration = 2.0;
  const fs::path csv = dir.path() / "m.csv";
  test::write_maneuver_csv(csv.string(),
                           test::synthetic_doublet(synthetic::reference_twin_otter(), d, {}, rng));
  const fs::path out = dir.path() / "t.h5";
  const std::string base = std::string("tune --db reference --maneuvers ")
                               .append(quoted(csv))
                               .append(" --out ")
                               .append(quoted(out));
  const auto unknown = run_tailsim(base + " --params Cmq_xx");
  CHECK(unknown.exit_code == 1);
  CHECK(unknown.err.find("Cmq_xx") != std::string::npos);
  const auto breakpoint = run_tailsim(base + " --params CZ_wb@3.3");
  CHECK(breakpoint.exit_code == 1);
  CHECK(breakpoint.err.find("not a breakpoint") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  const auto usage = run_tailsim("tune --db reference --params Cmq_wb");
  CHECK(usage.exit_code == 2);
}

TEST_CASE("tailsim tune starts from the built-in trainer reference", "[cli][tune]") {
  // `--db reference-trainer` names the SYNTHETIC trainer's built-in truth; tuning it against
  // one of its own campaign's maneuvers (flown on it) leaves the scale near 1 and records
  // the built-in parent in the lineage.
  const test::TempDir dir;
  const fs::path maneuver = fs::path(TAILSIM_SOURCE_DIR) / "data" / "campaigns" / "trainer" /
                            "f00_ct000_clean_lon_e3211_95kt.csv";
  const fs::path out = dir.path() / "trainer.h5";
  const auto r = run_tailsim(std::string("tune --db reference-trainer --params Cmq_wb --json ")
                                 .append("--start-window 1 --maneuvers ")
                                 .append(quoted(maneuver))
                                 .append(" --out ")
                                 .append(quoted(out)));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  const double value = j["params"]["Cmq_wb"]["value"];
  const double sigma = j["params"]["Cmq_wb"]["stderr_corrected"];
  CHECK(std::abs(value - 1.0) < 3.0 * sigma);
  const auto log = run_tailsim(std::string("db log ").append(quoted(out)));
  CHECK(log.exit_code == 0);
  CHECK(log.out.find("reference-trainer (built-in)") != std::string::npos);
}

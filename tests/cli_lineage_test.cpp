// Lineage, provenance and the acceptance record through the CLI (issue 21): the shipped
// pipeline publishes an accepted candidate; `tune --db 1.0.0` keeps the candidate's whole
// provenance, adds its own and names its parent's version and SHA-256 (checked against
// coreutils' sha256sum, not the code's hash); `db publish` refuses it until `tailsim accept`
// passes it; `db log` walks pipeline -> publish -> tune -> publish. A candidate with one
// table deliberately corrupted (Cm_wb x 3) fails acceptance (exit 1, record written, verdict
// failed); publish refuses failed records, records of other tables, and takes --unaccepted,
// which db show and db list report.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/aero_database.h"
#include "core/hdf5_file.h"
#include "database_builder/acceptance_record.h"
#include "tests/edit_hdf5.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"
#include "workflows/tuning_parameters.h"

namespace fs = std::filesystem;
using namespace tailsim;
using nlohmann::json;
using test::run_tailsim;

namespace {

const fs::path kSource = TAILSIM_SOURCE_DIR;
const fs::path kCampaign = kSource / "data" / "campaign" / "campaign.toml";
const fs::path kManeuver =
    kSource / "data" / "campaign" / "f00_ct000_clean_cmb_e3211_a211_rdbl_160kt.csv";

std::string q(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

std::string sha256sum(const fs::path& p) {
  FILE* f = popen(std::string("sha256sum ").append(q(p)).c_str(), "r");
  REQUIRE(f != nullptr);
  char buf[65] = {};
  REQUIRE(std::fread(buf, 1, 64, f) == 64);
  pclose(f);
  return std::string(buf, 64);
}

std::string attribute(const fs::path& file, const std::string& group, const std::string& name) {
  const hdf5::File h = hdf5::File::open(file);
  return group.empty() ? h.root().read_string_attribute(name)
                       : h.root().open_group(group).read_string_attribute(name);
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST_CASE("pipeline -> tune -> accept -> publish: provenance kept, lineage walked by db log",
          "[cli][lineage]") {
  const test::TempDir dir;
  const fs::path reg = dir.path() / "tables", out = dir.path() / "p";
  const auto pipeline = run_tailsim("pipeline " + q(kCampaign) + " --out " + q(out) +
                                    " --registry " + q(reg) + " --threads 2 --json");
  INFO(pipeline.err);
  REQUIRE(pipeline.exit_code == 0);  // the pipeline accepts its own candidate, then publishes
  REQUIRE(json::parse(pipeline.out)["published_version"] == "1.0.0");
  const fs::path v1 = reg / "v1.0.0.h5", candidate = out / "candidate.h5";
  CHECK(attribute(candidate, "acceptance", "verdict") == "passed");
  CHECK(attribute(v1, "", "release_accepted").rfind("yes (campaign ", 0) == 0);

  // tune from the published version: the candidate's provenance kept, its own added.
  const fs::path tuned = dir.path() / "tuned.h5";
  const auto tune = run_tailsim("tune --db 1.0.0 --registry " + q(reg) + " --maneuvers " +
                                q(kManeuver) + " --params Cmq_wb --out " + q(tuned));
  INFO(tune.err);
  REQUIRE(tune.exit_code == 0);
  {
    const hdf5::File parent = hdf5::File::open(v1), child = hdf5::File::open(tuned);
    const hdf5::Group pp = parent.root().open_group("provenance");
    const hdf5::Group cp = child.root().open_group("provenance");
    REQUIRE(pp.attribute_names().size() > 50);  // the pipeline's ~99
    for (const std::string& name : pp.attribute_names()) {
      INFO(name);
      REQUIRE(cp.has_attribute(name));
      CHECK(cp.read_string_attribute(name) == pp.read_string_attribute(name));
    }
    for (const char* name : {"tune_parameters", "tune_maneuvers", "tune_source_sha256"})
      CHECK(cp.has_attribute(name));
    CHECK(cp.read_string_attribute("tune_source_sha256") == sha256sum(v1));
    const hdf5::Group lineage = child.root().open_group("lineage");
    CHECK(lineage.read_string_attribute("operation") == "tune");
    CHECK(lineage.read_string_attribute("derived_from_version") == "1.0.0");
    CHECK(lineage.read_string_attribute("derived_from_sha256") == sha256sum(v1));
    CHECK(lineage.read_string_attribute("derived_from_file") == "v1.0.0.h5");
    const std::string description = child.root().read_string_attribute("description");
    CHECK(description.find("reference totals") == std::string::npos);
    CHECK(description.find("tuned by output error") != std::string::npos);
    CHECK(child.root().read_string_attribute("source_notes").find("tailsim tune") !=
          std::string::npos);
    CHECK_FALSE(child.root().exists("acceptance"));  // new tables: no record yet
    // What tuning does not change stays the parent's: the envelopes (the data behind the
    // tables is the same) and the mass properties.
    const AeroDatabase parent_db = read_aero_database(v1), tuned_db = read_aero_database(tuned);
    REQUIRE_FALSE(parent_db.envelope().empty());
    CHECK(tuned_db.envelope() == parent_db.envelope());
    REQUIRE(parent_db.mass_properties());
    CHECK(tuned_db.mass_properties() == parent_db.mass_properties());
  }

  // Never accepted: refused, naming the file and both fixes; nothing published.
  const auto refused =
      run_tailsim("db publish " + q(tuned) + " --version 1.1.0 --registry " + q(reg));
  CHECK(refused.exit_code == 1);
  CHECK(refused.err.find(tuned.string()) != std::string::npos);
  CHECK(refused.err.find("no acceptance record") != std::string::npos);
  CHECK(refused.err.find("tailsim accept CAMPAIGN.toml " + tuned.string()) != std::string::npos);
  CHECK(refused.err.find("--unaccepted") != std::string::npos);
  CHECK_FALSE(fs::exists(reg / "v1.1.0.h5"));

  const auto accept =
      run_tailsim("accept " + q(kCampaign) + " " + q(tuned) + " --threads 2 --json");
  INFO(accept.err);
  REQUIRE(accept.exit_code == 0);
  const json record = json::parse(accept.out);
  CHECK(record["verdict"] == "passed");
  CHECK(record["campaign"]["sha256"] == sha256sum(kCampaign));
  CHECK(record["maneuvers"].size() == 21);  // the campaign's validation split
  for (const json& m : record["maneuvers"])
    for (const auto& [name, c] : m["channels"].items())
      if (!c["theil_u_max"].is_null())
        CHECK(c["theil_u"].get<double>() <= c["theil_u_max"].get<double>());
  CHECK(record["truth_recovery"]["tables"].size() == 20);

  REQUIRE(
      run_tailsim("db publish " + q(tuned) + " --version 1.1.0 --registry " + q(reg)).exit_code ==
      0);

  // db log: newest first, each step's result hash the next newer step's parent hash.
  const auto log = run_tailsim("db log 1.1.0 --registry " + q(reg) + " --json");
  INFO(log.err);
  REQUIRE(log.exit_code == 0);
  const json steps = json::parse(log.out)["steps"];
  REQUIRE(steps.size() == 4);
  CHECK(steps[0]["operation"] == "publish");
  CHECK(steps[1]["operation"] == "tune");
  CHECK(steps[2]["operation"] == "publish");
  CHECK(steps[3]["operation"] == "pipeline");
  CHECK(steps[0]["sha256"] == sha256sum(reg / "v1.1.0.h5"));
  CHECK(steps[0]["derived_from"]["sha256"] == sha256sum(tuned));
  CHECK(steps[1]["sha256"] == sha256sum(tuned));
  CHECK(steps[1]["derived_from"]["version"] == "1.0.0");
  CHECK(steps[1]["derived_from"]["sha256"] == sha256sum(v1));
  CHECK(steps[2]["sha256"] == sha256sum(v1));
  CHECK(steps[2]["derived_from"]["sha256"] == steps[3]["sha256"]);
  CHECK(steps[3]["derived_from"].is_null());  // made from raw data
  CHECK(steps[3]["parameters"]["campaign_sha256"] == sha256sum(kCampaign));
  CHECK(steps[3]["provenance"].size() > 50);
  CHECK(steps[3]["acceptance"].get<std::string>().rfind("passed", 0) == 0);
  CHECK_FALSE(steps[0]["created_utc"].is_null());

  // The chain survives its parents' files: the pipeline's output folder removed (the
  // published 1.1.0 carries every older step nested).
  fs::remove_all(out);
  const auto again = run_tailsim("db log " + q(reg / "v1.1.0.h5") + " --json");
  INFO(again.err);
  REQUIRE(again.exit_code == 0);
  CHECK(json::parse(again.out)["steps"] == steps);

  // db show: the contract's keys.
  const auto show = run_tailsim("db show 1.1.0 --registry " + q(reg) + " --json");
  REQUIRE(show.exit_code == 0);
  const json s = json::parse(show.out);
  CHECK(s["provenance"]["tune_parameters"].is_string());
  CHECK(s["provenance"]["built_by"] == "tailsim pipeline");
  CHECK(s["derived_from"]["sha256"] == sha256sum(tuned));
  CHECK(s["derived_from"]["operation"] == "publish");
  CHECK(s["lineage"].size() == 4);
  CHECK(s["acceptance"]["verdict"] == "passed");
  CHECK(s["acceptance"]["tables_match"] == true);
  const auto text = run_tailsim("db show 1.1.0 --registry " + q(reg));
  CHECK(text.out.find("provenance (/provenance):") != std::string::npos);
  CHECK(text.out.find("derived from: tuned.h5 sha256 " + sha256sum(tuned)) != std::string::npos);
  CHECK(text.out.find("acceptance record: passed") != std::string::npos);

  // tune on a path: derived from that file, by its bytes' hash.
  const fs::path v1_copy = dir.path() / "copy.h5";
  fs::copy_file(v1, v1_copy);
  const fs::path tuned2 = dir.path() / "tuned2.h5";
  REQUIRE(run_tailsim("tune --db " + q(v1_copy) + " --maneuvers " + q(kManeuver) +
                      " --params Cmq_wb --out " + q(tuned2))
              .exit_code == 0);
  CHECK(attribute(tuned2, "lineage", "derived_from_file") == "copy.h5");
  CHECK(attribute(tuned2, "lineage", "derived_from_sha256") == sha256sum(v1_copy));
  CHECK(attribute(tuned2, "lineage", "derived_from_version") == "1.0.0");  // the file says so
}

TEST_CASE("accept judges any candidate, publish refuses failed and stale records",
          "[cli][lineage]") {
  const test::TempDir dir;
  const fs::path reg = dir.path() / "tables", good = dir.path() / "good.h5";
  // The shipped build: the reference model's totals, which the campaign was flown on.
  REQUIRE(run_tailsim("build " + q(kSource / "data" / "campaigns" / "twin_otter.toml") + " --out " +
                      q(good))
              .exit_code == 0);
  CHECK(attribute(good, "lineage", "operation") == "build");
  const auto ok = run_tailsim("accept " + q(kCampaign) + " " + q(good) + " --threads 2");
  INFO(ok.err);
  CHECK(ok.exit_code == 0);
  CHECK(ok.out.find("ACCEPTED") != std::string::npos);

  // Cm_wb x 3: far off the truth the maneuvers were flown on.
  const fs::path bad = dir.path() / "bad.h5";
  {
    const AeroDatabase db = read_aero_database(good);
    const auto params = workflows::parse_tuning_parameters(db, "Cm_wb", IceState::clean);
    write_aero_database(bad, workflows::tuned_database(db, params, {3.0}, IceState::clean),
                        Publish::replace);
  }
  const auto failed = run_tailsim("accept " + q(kCampaign) + " " + q(bad) + " --threads 2 --json");
  CHECK(failed.exit_code == 1);
  const json r = json::parse(failed.out);
  CHECK(r["verdict"] == "failed");
  REQUIRE_FALSE(r["failures"].empty());
  bool cm_failed = false;
  for (const json& f : r["failures"])
    cm_failed = cm_failed || f.get<std::string>().find("/wing_body/Cm_wb") != std::string::npos;
  CHECK(cm_failed);  // truth recovery names the table
  CHECK(attribute(bad, "acceptance", "verdict") == "failed");

  const auto refuse_failed =
      run_tailsim("db publish " + q(bad) + " --version 1.0.0 --registry " + q(reg));
  CHECK(refuse_failed.exit_code == 1);
  CHECK(refuse_failed.err.find("says it failed") != std::string::npos);
  CHECK_FALSE(fs::exists(reg / "v1.0.0.h5"));

  // A passing record moved onto other tables: refused, the digest differs.
  const fs::path stale = dir.path() / "stale.h5";
  fs::copy_file(bad, stale);
  {
    const auto passing = database_builder::read_acceptance_record(hdf5::File::open(good).root());
    REQUIRE(passing);
    test::edit_hdf5(stale, [&](const hdf5::Group& root) {
      database_builder::write_acceptance_record(root, *passing);
    });
  }
  const auto refuse_stale =
      run_tailsim("db publish " + q(stale) + " --version 1.0.0 --registry " + q(reg));
  CHECK(refuse_stale.exit_code == 1);
  CHECK(refuse_stale.err.find("tables changed after acceptance") != std::string::npos);

  // --unaccepted: published, and said so for good.
  REQUIRE(run_tailsim("db publish " + q(bad) + " --unaccepted --version 1.0.0 --registry " + q(reg))
              .exit_code == 0);
  const json s = json::parse(run_tailsim("db show 1.0.0 --registry " + q(reg) + " --json").out);
  CHECK(s["attributes"]["release_accepted"].get<std::string>().rfind(
            "no (published with --unaccepted", 0) == 0);
  CHECK(s["acceptance"]["release_accepted"] == s["attributes"]["release_accepted"]);
  CHECK(s["acceptance"]["verdict"] == "failed");
  const json list = json::parse(run_tailsim("db list --registry " + q(reg) + " --json").out);
  CHECK(list["versions"][0]["accepted"] == s["attributes"]["release_accepted"]);

  // accept never changes a published file, nor a candidate on bad input.
  const std::string published = bytes_of(reg / "v1.0.0.h5");
  const auto in_registry = run_tailsim("accept " + q(kCampaign) + " " + q(reg / "v1.0.0.h5"));
  CHECK(in_registry.exit_code == 1);
  CHECK(in_registry.err.find("inside the registry") != std::string::npos);
  CHECK(bytes_of(reg / "v1.0.0.h5") == published);
  const std::string before = bytes_of(good);
  CHECK(run_tailsim("accept " + q(dir.path() / "missing.toml") + " " + q(good)).exit_code == 1);
  CHECK(bytes_of(good) == before);
}

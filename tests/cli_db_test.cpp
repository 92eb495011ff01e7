// `tailsim db ...` through the executable (../shared/docs/cli-contract.md "Database"):
// exit codes, JSON shapes, refusal of an existing version, corruption detection, no partial
// files. Candidate files come from the simulator's linear database.
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "tests/candidate_database.h"
#include "tests/run_command.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;
using tailsim::test::slurp;
using tailsim::test::TempDir;
using tailsim::test::write_candidate;

std::string q(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

bool single_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

TEST_CASE("db publish twice with one version: exit 1, file and index unchanged") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  const fs::path c2 = write_candidate(dir.path() / "c2.h5", 1.2);
  const fs::path reg = dir.path() / "tables";
  const auto first = run_tailsim("db publish " + q(c) + " --version 1.0.0 --notes 'first one'" +
                                 " --registry " + q(reg));
  REQUIRE(first.exit_code == 0);
  const std::string file = slurp(reg / "v1.0.0.h5"), index = slurp(reg / "index.json");
  const auto again = run_tailsim("db publish " + q(c2) + " --version 1.0.0 --registry " + q(reg));
  CHECK(again.exit_code == 1);
  CHECK(single_line(again.err));
  CHECK(again.err.find("already published") != std::string::npos);
  CHECK(slurp(reg / "v1.0.0.h5") == file);
  CHECK(slurp(reg / "index.json") == index);
}

TEST_CASE("db publish with a bad version or candidate leaves no file") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  const fs::path reg = dir.path() / "tables";
  for (const char* bad : {"1.0", "1.0.0-rc1", "01.0.0", "x"}) {
    INFO(bad);
    const auto r =
        run_tailsim("db publish " + q(c) + " --version '" + bad + "' --registry " + q(reg));
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
  }
  CHECK_FALSE(fs::exists(reg));
  const fs::path junk = dir.write("junk.h5", "garbage");
  CHECK(run_tailsim("db publish " + q(junk) + " --version 1.0.0 --registry " + q(reg)).exit_code ==
        1);
  CHECK(fs::is_empty(reg));
  CHECK(run_tailsim("db publish " + q(c) + " --registry " + q(reg)).exit_code == 2);  // usage
}

TEST_CASE("db list --json has the contract shape, and the default registry is ./tables") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  // Run from inside the temporary folder so the default ./tables is used.
  const auto r = std::system(("cd " + q(dir.path()) + " && '" + TAILSIM_EXE + "' db publish " +
                              q(c) + " --version 0.1.0 >/dev/null 2>&1")
                                 .c_str());
  REQUIRE(r == 0);
  REQUIRE(fs::exists(dir.path() / "tables" / "v0.1.0.h5"));
  const fs::path reg = dir.path() / "tables";
  REQUIRE(run_tailsim("db publish " + q(c) + " --version 0.10.0 --registry " + q(reg)).exit_code ==
          0);
  const auto list = run_tailsim("db list --json --registry " + q(reg));
  REQUIRE(list.exit_code == 0);
  const auto doc = nlohmann::json::parse(list.out);
  REQUIRE(doc.size() == 1);
  REQUIRE(doc["versions"].size() == 2);
  CHECK(doc["versions"][0]["version"] == "0.1.0");
  CHECK(doc["versions"][1]["version"] == "0.10.0");
  for (const auto& v : doc["versions"]) {
    CHECK(v.size() == 3);
    CHECK(std::regex_match(v["sha256"].get<std::string>(), std::regex("[0-9a-f]{64}")));
    CHECK(std::regex_match(v["created"].get<std::string>(),
                           std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  }
}

TEST_CASE("db verify passes a clean registry and fails on one corrupted byte") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  const fs::path reg = dir.path() / "tables";
  REQUIRE(run_tailsim("db publish " + q(c) + " --version 1.0.0 --registry " + q(reg)).exit_code ==
          0);
  REQUIRE(run_tailsim("db publish " + q(c) + " --version 1.1.0 --registry " + q(reg)).exit_code ==
          0);
  const auto ok = run_tailsim("db verify --json --registry " + q(reg));
  CHECK(ok.exit_code == 0);
  CHECK(nlohmann::json::parse(ok.out)["ok"] == true);
  {  // flip one byte near the end (table data region)
    const fs::path f = reg / "v1.1.0.h5";
    std::fstream s(f, std::ios::in | std::ios::out | std::ios::binary);
    const auto at = static_cast<std::streamoff>(fs::file_size(f) - 100);
    s.seekg(at);
    char b = 0;
    s.read(&b, 1);
    b = static_cast<char>(b ^ 0x80);
    s.seekp(at);
    s.write(&b, 1);
  }
  const auto bad = run_tailsim("db verify --json --registry " + q(reg));
  CHECK(bad.exit_code == 1);
  const auto doc = nlohmann::json::parse(bad.out);
  CHECK(doc["ok"] == false);
  CHECK(doc["versions"][0]["status"] == "ok");
  CHECK(doc["versions"][1]["status"] == "sha256 mismatch");
  // A damaged version is refused by the other commands too.
  CHECK(run_tailsim("db show 1.1.0 --registry " + q(reg)).exit_code == 1);
}

TEST_CASE("db diff reports per-table max and RMS change and where") {
  const TempDir dir;
  const fs::path reg = dir.path() / "tables";
  const fs::path c1 = write_candidate(dir.path() / "c1.h5");
  const fs::path c2 = write_candidate(dir.path() / "c2.h5", 1.25);  // Cm_alpha x 1.25
  REQUIRE(run_tailsim("db publish " + q(c1) + " --version 1.0.0 --registry " + q(reg)).exit_code ==
          0);
  REQUIRE(run_tailsim("db publish " + q(c2) + " --version 1.1.0 --registry " + q(reg)).exit_code ==
          0);
  const auto r = run_tailsim("db diff 1.0.0 1.1.0 --json --registry " + q(reg));
  REQUIRE(r.exit_code == 0);
  const auto doc = nlohmann::json::parse(r.out);
  REQUIRE(doc["tables"].size() == 33);
  for (const auto& t : doc["tables"]) {
    INFO(t.dump());
    CHECK(t["status"] == "compared");
    CHECK(t["resampled"] == false);
    if (t["path"] == "/wing_body/Cm_wb") {
      // Cm_wb = Cm_total - tail share; only Cm_alpha changed, so the change is
      // 0.25 Cm_alpha (alpha - 0): linear in alpha, largest at the end of the table farthest
      // from alpha = 0 (alpha_r +- 30 deg with alpha_r = 0: a tie, first point wins: -30 deg).
      CHECK(t["max_abs"].get<double>() > 0.0);
      CHECK(t["where"][0]["axis"] == "alpha");
      CHECK(t["where"][0]["value"].get<double>() == Approx(-30.0 * 3.14159265358979 / 180.0));
    } else if (t["path"] == "/lateral/Cl_p" || t["path"] == "/tail/clean/CL_t") {
      CHECK(t["max_abs"] == 0.0);
      CHECK(t["rms"] == 0.0);
    }
  }
  const auto self =
      run_tailsim("db diff 1.0.0 " + q(reg / "v1.0.0.h5") + " --json --registry " + q(reg));
  REQUIRE(self.exit_code == 0);
  const auto self_doc = nlohmann::json::parse(self.out);  // named: the loop must not outlive it
  for (const auto& t : self_doc["tables"]) CHECK(t["max_abs"] == 0.0);
  CHECK(run_tailsim("db diff 1.0.0 9.9.9 --registry " + q(reg)).exit_code == 1);
}

TEST_CASE("db show prints release metadata and per-table ranges") {
  const TempDir dir;
  const fs::path reg = dir.path() / "tables";
  const fs::path c = write_candidate(dir.path() / "c.h5");
  REQUIRE(
      run_tailsim("db publish " + q(c) + " --version 2.0.0 --notes 'hello' --registry " + q(reg))
          .exit_code == 0);
  const auto r = run_tailsim("db show 2.0.0 --json --registry " + q(reg));
  REQUIRE(r.exit_code == 0);
  const auto doc = nlohmann::json::parse(r.out);
  CHECK(doc["attributes"]["kind"] == "published");
  CHECK(doc["attributes"]["release_version"] == "2.0.0");
  CHECK(doc["attributes"]["release_notes"] == "hello");
  CHECK(doc["attributes"]["schema"] == "tailsim-aero-database");
  CHECK(doc["tables"].size() == 33);
  CHECK(doc["tables"][0]["axes"][0].contains("valid_range"));
}

TEST_CASE("db export --jsbsim writes well-formed JSBSim aerodynamics XML") {
  const TempDir dir;
  const fs::path reg = dir.path() / "tables";
  const fs::path c = write_candidate(dir.path() / "c.h5");
  REQUIRE(run_tailsim("db publish " + q(c) + " --version 1.0.0 --registry " + q(reg)).exit_code ==
          0);
  const fs::path out = dir.path() / "aero.xml";
  const auto r = run_tailsim("db export --jsbsim 1.0.0 --out " + q(out) + " --registry " + q(reg));
  REQUIRE(r.exit_code == 0);
  const std::string xml = slurp(out);
  xmlDoc* doc =
      xmlReadMemory(xml.data(), static_cast<int>(xml.size()), "aero.xml", nullptr, XML_PARSE_NONET);
  REQUIRE(doc != nullptr);
  const xmlNode* root = xmlDocGetRootElement(doc);
  CHECK(std::string(reinterpret_cast<const char*>(root->name)) == "aerodynamics");
  int axes = 0;
  for (const xmlNode* n = root->children; n != nullptr; n = n->next)
    axes += n->type == XML_ELEMENT_NODE &&
            std::string(reinterpret_cast<const char*>(n->name)) == "axis";
  CHECK(axes == 6);
  xmlFreeDoc(doc);
  // The release's SHA-256 is named in the header comment.
  const auto list = nlohmann::json::parse(run_tailsim("db list --json --registry " + q(reg)).out);
  CHECK(xml.find(list["versions"][0]["sha256"].get<std::string>()) != std::string::npos);
  // A version not in the registry: exit 1, no file.
  const fs::path none = dir.path() / "none.xml";
  CHECK(run_tailsim("db export --jsbsim 4.0.0 --out " + q(none) + " --registry " + q(reg))
            .exit_code == 1);
  CHECK_FALSE(fs::exists(none));
}

}  // namespace

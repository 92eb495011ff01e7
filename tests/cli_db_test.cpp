// `tailsim db ...` through the executable (../shared/docs/cli-contract.md "Database"):
// exit codes, JSON shapes, refusal of an existing version, corruption detection, no partial
// files; and the same with a registry in hostile hands (tampered, mistyped or duplicated
// index entries, FIFOs and devices in place of files, stale temporaries and db gc).
// Candidate files come from the simulator's linear database.
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "core/aero_database.h"
#include "simulator/linear_database.h"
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

// "db publish --unaccepted 'CANDIDATE'": every publication in this file starts with it. The
// candidates here are hand-made tables without an acceptance record; what acceptance
// requires is tested in cli_lineage_test.cpp.
std::string publish_args(const fs::path& candidate) {
  return "db publish --unaccepted " + q(candidate);
}

TEST_CASE("db publish twice with one version: exit 1, file and index unchanged") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  const fs::path c2 = write_candidate(dir.path() / "c2.h5", 1.2);
  const fs::path reg = dir.path() / "tables";
  const auto first = run_tailsim(publish_args(c) + " --version 1.0.0 --notes 'first one'" +
                                 " --registry " + q(reg));
  REQUIRE(first.exit_code == 0);
  const std::string file = slurp(reg / "v1.0.0.h5"), index = slurp(reg / "index.json");
  const auto again = run_tailsim(publish_args(c2) + " --version 1.0.0 --registry " + q(reg));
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
    const auto r = run_tailsim(publish_args(c) + " --version '" + bad + "' --registry " + q(reg));
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
  }
  CHECK_FALSE(fs::exists(reg));
  const fs::path junk = dir.write("junk.h5", "garbage");
  CHECK(run_tailsim(publish_args(junk) + " --version 1.0.0 --registry " + q(reg)).exit_code == 1);
  for (const auto& e : fs::directory_iterator(reg))  // only the empty lock file
    CHECK(e.path().filename() == ".index.lock");
  CHECK(run_tailsim(publish_args(c) + " --registry " + q(reg)).exit_code == 2);  // usage
}

TEST_CASE("db list --json has the contract shape, and the default registry is ./tables") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  // Run from inside the temporary folder so the default ./tables is used.
  const auto r = std::system(("cd " + q(dir.path()) + " && '" + TAILSIM_EXE + "' " +
                              publish_args(c) + " --version 0.1.0 >/dev/null 2>&1")
                                 .c_str());
  REQUIRE(r == 0);
  REQUIRE(fs::exists(dir.path() / "tables" / "v0.1.0.h5"));
  const fs::path reg = dir.path() / "tables";
  const fs::path c2 = write_candidate(dir.path() / "c2.h5", 1.1);  // new tables
  REQUIRE(run_tailsim(publish_args(c2) + " --version 0.10.0 --registry " + q(reg)).exit_code == 0);
  const auto list = run_tailsim("db list --json --registry " + q(reg));
  REQUIRE(list.exit_code == 0);
  const auto doc = nlohmann::json::parse(list.out);
  REQUIRE(doc.size() == 1);
  REQUIRE(doc["versions"].size() == 2);
  CHECK(doc["versions"][0]["version"] == "0.1.0");
  CHECK(doc["versions"][1]["version"] == "0.10.0");
  for (const auto& v : doc["versions"]) {
    CHECK(v.size() == 4);  // the contract's three and "accepted" (published --unaccepted here)
    CHECK(v["accepted"].get<std::string>().rfind("no (published with --unaccepted", 0) == 0);
    CHECK(std::regex_match(v["sha256"].get<std::string>(), std::regex("[0-9a-f]{64}")));
    CHECK(std::regex_match(v["created"].get<std::string>(),
                           std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));
  }
}

TEST_CASE("db verify passes a clean registry and fails on one corrupted byte") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  const fs::path c2 = write_candidate(dir.path() / "c2.h5", 1.1);
  const fs::path reg = dir.path() / "tables";
  REQUIRE(run_tailsim(publish_args(c) + " --version 1.0.0 --registry " + q(reg)).exit_code == 0);
  REQUIRE(run_tailsim(publish_args(c2) + " --version 1.1.0 --registry " + q(reg)).exit_code == 0);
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
  REQUIRE(run_tailsim(publish_args(c1) + " --version 1.0.0 --registry " + q(reg)).exit_code == 0);
  REQUIRE(run_tailsim(publish_args(c2) + " --version 1.1.0 --registry " + q(reg)).exit_code == 0);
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
  REQUIRE(run_tailsim(publish_args(c) + " --version 2.0.0 --notes 'hello' --registry " + q(reg))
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
  REQUIRE(run_tailsim(publish_args(c) + " --version 1.0.0 --registry " + q(reg)).exit_code == 0);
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

// ---- A registry in hostile hands: every failure exits non-zero with one line naming the
// file, leaves no partial file and never changes a published version. ----

namespace {

// Like run_tailsim, but killed after `seconds` (exit code 124 or 137 then): what used to
// hang (a FIFO or /dev/zero where a file should be) must fail fast instead.
tailsim::test::CommandResult run_within(const std::string& args, int seconds = 30) {
  const TempDir io;
  const fs::path out = io.path() / "stdout", err = io.path() / "stderr";
  const std::string cmd = "timeout -s KILL " + std::to_string(seconds) + " '" + TAILSIM_EXE + "' " +
                          args + " >" + q(out) + " 2>" + q(err) + " </dev/null";
  const int status = std::system(cmd.c_str());
  tailsim::test::CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A registry with versions 1.0.0 (c.h5) and 1.1.0 (c2.h5, other tables).
fs::path published_registry(const TempDir& dir) {
  const fs::path reg = dir.path() / "tables";
  const std::pair<const char*, double> versions[] = {{"1.0.0", 1.0}, {"1.1.0", 1.1}};
  for (const auto& [v, scale] : versions) {
    const fs::path c = write_candidate(dir.path() / (scale == 1.0 ? "c.h5" : "c2.h5"), scale);
    REQUIRE(run_tailsim(publish_args(c) + " --version " + v + " --registry " + q(reg)).exit_code ==
            0);
  }
  return reg;
}

void flip_byte_near_end(const fs::path& f) {
  std::fstream s(f, std::ios::in | std::ios::out | std::ios::binary);
  const auto at = static_cast<std::streamoff>(fs::file_size(f) - 100);
  s.seekg(at);
  char b = 0;
  s.read(&b, 1);
  b = static_cast<char>(b ^ 0x80);
  s.seekp(at);
  s.write(&b, 1);
}

std::string sha256_in_index(const fs::path& reg, const std::string& version) {
  const auto doc = nlohmann::json::parse(slurp(reg / "index.json"));
  for (const auto& v : doc["versions"])
    if (v["version"] == version) return v["sha256"].get<std::string>();
  return "";
}

const std::string kTrimPoint = " --kcas 100 --alt-ft 7000 --flap-deg 0 --json";

}  // namespace

TEST_CASE("a tampered published file is refused when given by path, by version or by --db") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const fs::path file = reg / "v1.1.0.h5";
  // Whole: usable every way, by path, by version with --registry, by a relative path.
  CHECK(run_tailsim("db show " + q(file) + " --json").exit_code == 0);
  CHECK(run_tailsim("trim --db " + q(file) + kTrimPoint).exit_code == 0);
  CHECK(run_tailsim("trim --db 1.1.0 --registry " + q(reg) + kTrimPoint).exit_code == 0);
  CHECK(std::system(("cd " + q(dir.path()) + " && '" + TAILSIM_EXE +
                     "' trim --db 1.1.0 --kcas 100 --alt-ft 7000 --flap-deg 0 >/dev/null 2>&1")
                        .c_str()) == 0);  // default registry ./tables
  const std::string expected = sha256_in_index(reg, "1.1.0");
  flip_byte_near_end(file);
  const std::string found = nlohmann::json::parse(
      run_tailsim("db verify --json --registry " + q(reg)).out)["versions"][1]["actual_sha256"];
  for (const std::string& args :
       {"db show " + q(file), "db diff 1.0.0 " + q(file) + " --registry " + q(reg),
        "trim --db " + q(file) + kTrimPoint, "trim --db 1.1.0 --registry " + q(reg) + kTrimPoint,
        "linear --db " + q(file) + " --kcas 100 --alt-ft 7000 --flap-deg 0 --ct 0.05",
        "trim --db " + q(dir.path() / "tables" / ".." / "tables" / "v1.1.0.h5") + kTrimPoint}) {
    INFO(args);
    const auto r = run_tailsim(args);
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, "v1.1.0.h5"));
    CHECK(contains(r.err, "expected " + expected));
    CHECK(contains(r.err, "found " + found));
  }
  // A symbolic link from elsewhere into the registry is checked like the file itself.
  fs::create_symlink(file, dir.path() / "link.h5");
  CHECK(run_tailsim("trim --db " + q(dir.path() / "link.h5") + kTrimPoint).exit_code == 1);
  // The untouched version is still fine.
  CHECK(run_tailsim("trim --db " + q(reg / "v1.0.0.h5") + kTrimPoint).exit_code == 0);
}

TEST_CASE("a file inside a registry that its index does not list is refused by path") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  fs::copy_file(dir.path() / "c.h5", reg / "c.h5");  // a candidate dropped into the folder
  fs::create_directories(reg / "old");
  fs::copy_file(reg / "v1.0.0.h5", reg / "old" / "v1.0.0.h5");
  for (const fs::path& f : {reg / "c.h5", reg / "old" / "v1.0.0.h5"}) {
    INFO(f);
    const auto r = run_tailsim("trim --db " + q(f) + kTrimPoint);
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, "not a version its index lists"));
    CHECK(run_tailsim("db show " + q(f)).exit_code == 1);
  }
  // Outside any registry a candidate is used as it is.
  CHECK(run_tailsim("trim --db " + q(dir.path() / "c.h5") + kTrimPoint).exit_code == 0);
}

TEST_CASE("an index listing a version twice is refused, naming the index and the version") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  auto doc = nlohmann::json::parse(slurp(reg / "index.json"));
  doc["versions"].push_back(doc["versions"][0]);
  std::ofstream(reg / "index.json") << doc.dump(2);
  for (const char* args : {"db list", "db verify", "db show 1.1.0"}) {
    INFO(args);
    const auto r = run_tailsim(std::string(args) + " --registry " + q(reg));
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, (reg / "index.json").string()));
    CHECK(contains(r.err, "version 1.0.0 more than once"));
  }
}

TEST_CASE("an index.json that is a directory, a FIFO, truncated or mistyped: one clear line") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const fs::path index = reg / "index.json";
  const std::string good = slurp(index);
  const auto refused = [&](const std::string& why) {
    INFO(why);
    const auto r = run_within("db list --registry " + q(reg), 20);
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, index.string()));
    CHECK_FALSE(contains(r.err, "underflow"));
    CHECK_FALSE(contains(r.err, "internal error"));
    return r.err;
  };
  fs::remove(index);
  fs::create_directory(index);
  CHECK(contains(refused("directory"), "is a directory, not a regular file"));
  fs::remove(index);
  REQUIRE(::mkfifo(index.c_str(), 0644) == 0);
  CHECK(contains(refused("fifo"), "FIFO"));
  fs::remove(index);
  std::ofstream(index) << good.substr(0, good.size() / 2);
  CHECK(contains(refused("truncated"), "not valid JSON"));
  const auto with = [&](const std::string& key, const nlohmann::json& value) {
    auto doc = nlohmann::json::parse(good);
    doc[key] = value;
    std::ofstream(index, std::ios::trunc) << doc.dump();
  };
  with("schema", 5);
  refused("schema a number");
  with("schema_version", "1");
  refused("schema_version a string");
  with("versions", nlohmann::json::object());
  refused("versions an object");
  with("versions", nlohmann::json::array({5}));
  CHECK(contains(refused("entry a number"), "entry 1 is not an object"));
  auto doc = nlohmann::json::parse(good);
  doc["versions"][0]["sha256"] = 12;
  std::ofstream(index, std::ios::trunc) << doc.dump();
  refused("sha256 a number");
  doc = nlohmann::json::parse(good);
  doc["versions"][0]["size"] = "big";
  std::ofstream(index, std::ios::trunc) << doc.dump();
  refused("size a string");
  doc = nlohmann::json::parse(good);
  doc["versions"][0]["created"] = "2026-01-01T00:00:00Z\x1b[2J";  // terminal escape
  std::ofstream(index, std::ios::trunc) << doc.dump();
  refused("created with control characters");
  // Path separators and '..' cannot lead an entry out of the folder.
  for (const auto& [version, file] :
       std::vector<std::pair<std::string, std::string>>{{"../1.0.0", "v../1.0.0.h5"},
                                                        {"1.0.0", "../v1.0.0.h5"},
                                                        {"1.0.0", "sub/v1.0.0.h5"},
                                                        {"1.0.0/../2.0.0", "v1.0.0/../2.0.0.h5"}}) {
    doc = nlohmann::json::parse(good);
    doc["versions"][0]["version"] = version;
    doc["versions"][0]["file"] = file;
    std::ofstream(index, std::ios::trunc) << doc.dump();
    refused(version + " " + file);
  }
  // Nothing was changed by any of it.
  std::ofstream(index, std::ios::trunc) << good;
  CHECK(run_tailsim("db verify --registry " + q(reg)).exit_code == 0);
}

TEST_CASE("an index.json starting with a UTF-8 byte order mark is read") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const std::string text = slurp(reg / "index.json");
  std::ofstream(reg / "index.json", std::ios::binary | std::ios::trunc) << "\xEF\xBB\xBF" << text;
  const auto r = run_tailsim("db list --json --registry " + q(reg));
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["versions"].size() == 2);
  CHECK(run_tailsim("db verify --registry " + q(reg)).exit_code == 0);
}

TEST_CASE("db verify refuses a FIFO or a link to /dev/zero in place of a published file") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  fs::remove(reg / "v1.0.0.h5");
  REQUIRE(::mkfifo((reg / "v1.0.0.h5").c_str(), 0644) == 0);
  fs::remove(reg / "v1.1.0.h5");
  fs::create_symlink("/dev/zero", reg / "v1.1.0.h5");
  const auto r = run_within("db verify --json --registry " + q(reg), 20);
  CHECK(r.exit_code == 1);
  const auto doc = nlohmann::json::parse(r.out);
  CHECK(doc["ok"] == false);
  CHECK(doc["versions"][0]["status"] == "unreadable");
  CHECK(contains(doc["versions"][0]["detail"].get<std::string>(), "FIFO"));
  CHECK(doc["versions"][1]["status"] == "unreadable");
  CHECK(contains(doc["versions"][1]["detail"].get<std::string>(), "character device"));
  for (const std::string& args :
       {"db show 1.0.0 --registry " + q(reg), "trim --db 1.1.0 --registry " + q(reg) + kTrimPoint,
        "trim --db " + q(reg / "v1.0.0.h5") + kTrimPoint}) {
    INFO(args);
    const auto s = run_within(args, 20);
    CHECK(s.exit_code == 1);
    CHECK(single_line(s.err));
    CHECK(contains(s.err, "not a regular file"));
  }
}

TEST_CASE("db verify bounds its hashing by the size the index states") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const auto size = nlohmann::json::parse(slurp(reg / "index.json"))["versions"][0]["size"];
  REQUIRE(size.is_number_unsigned());
  CHECK(size.get<std::uintmax_t>() == fs::file_size(reg / "v1.0.0.h5"));
  std::ofstream(reg / "v1.0.0.h5", std::ios::binary | std::ios::app) << std::string(4096, 'x');
  const auto r = run_tailsim("db verify --json --registry " + q(reg));
  CHECK(r.exit_code == 1);
  const auto doc = nlohmann::json::parse(r.out);
  CHECK(doc["versions"][0]["status"] == "sha256 mismatch");
  CHECK(contains(doc["versions"][0]["detail"].get<std::string>(), "longer than the"));
}

TEST_CASE("db verify on a registry folder that does not exist, or is a file, fails") {
  const TempDir dir;
  const auto missing = run_tailsim("db verify --registry " + q(dir.path() / "typo"));
  CHECK(missing.exit_code == 1);
  CHECK(single_line(missing.err));
  const fs::path file = dir.write("not_a_folder", "x");
  for (const char* cmd : {"db verify", "db list"}) {
    const auto r = run_tailsim(std::string(cmd) + " --registry " + q(file));
    CHECK(r.exit_code == 1);
    CHECK(contains(r.err, "not a folder"));
  }
}

TEST_CASE("a deleted published file is reported missing and refused") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  fs::remove(reg / "v1.0.0.h5");
  const auto v = run_tailsim("db verify --json --registry " + q(reg));
  CHECK(v.exit_code == 1);
  CHECK(nlohmann::json::parse(v.out)["versions"][0]["status"] == "missing");
  for (const std::string& args :
       {"db show 1.0.0 --registry " + q(reg), "trim --db 1.0.0 --registry " + q(reg) + kTrimPoint,
        "trim --db " + q(reg / "v1.0.0.h5") + kTrimPoint}) {
    INFO(args);
    const auto r = run_tailsim(args);
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, "v1.0.0.h5"));
  }
}

TEST_CASE("a lock file that is a directory stops a publish before any file is written") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  const fs::path reg = dir.path() / "tables";
  fs::create_directories(reg / ".index.lock");
  const auto r = run_tailsim(publish_args(c) + " --version 1.0.0 --registry " + q(reg));
  CHECK(r.exit_code == 1);
  CHECK(single_line(r.err));
  CHECK(contains(r.err, (reg / ".index.lock").string()));
  CHECK(contains(r.err, "directory"));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(reg)) names.push_back(e.path().filename());
  CHECK(names == std::vector<std::string>{".index.lock"});
}

TEST_CASE("db publish refuses a FIFO as candidate without blocking, leaving nothing") {
  const TempDir dir;
  const fs::path reg = dir.path() / "tables";
  const fs::path fifo = dir.path() / "c.h5";
  REQUIRE(::mkfifo(fifo.c_str(), 0644) == 0);
  const auto r = run_within(publish_args(fifo) + " --version 1.0.0 --registry " + q(reg), 20);
  CHECK(r.exit_code == 1);
  CHECK(single_line(r.err));
  CHECK(contains(r.err, "FIFO"));
  CHECK_FALSE(fs::exists(reg / "v1.0.0.h5"));
  CHECK_FALSE(fs::exists(reg / "index.json"));
}

TEST_CASE("db export, build, tune and sim refuse to write inside a registry") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const std::string index = slurp(reg / "index.json"), file = slurp(reg / "v1.0.0.h5");
  for (const fs::path& out : {reg / "index.json", reg / "v1.0.0.h5", reg / "aero.xml"}) {
    INFO(out);
    const auto r =
        run_tailsim("db export --jsbsim 1.1.0 --out " + q(out) + " --registry " + q(reg));
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, "inside the registry"));
  }
  // Checked before any input is read, so the inputs here need not exist.
  for (const std::string& args : {"build --out " + q(reg / "v1.0.0.h5"),
                                  "tune --db reference --maneuvers " + q(dir.path() / "m.csv") +
                                      " --params CX_wb --out " + q(reg / "v1.0.0.h5"),
                                  "sim --db reference --case " + q(dir.path() / "case.toml") +
                                      " --out " + q(reg / "v1.0.0.h5")}) {
    INFO(args);
    const auto r = run_tailsim(args);
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, "inside the registry"));
  }
  CHECK(slurp(reg / "index.json") == index);
  CHECK(slurp(reg / "v1.0.0.h5") == file);
  CHECK_FALSE(fs::exists(reg / "aero.xml"));
}

TEST_CASE("db gc removes stale publisher temporaries and nothing else") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const std::string index = slurp(reg / "index.json"), file = slurp(reg / "v1.0.0.h5");
  // What killed publishers leave, and look-alikes that are not theirs.
  fs::copy_file(reg / "v1.0.0.h5", reg / ".v1.2.0.h5.tmp.4242.99");
  std::ofstream(reg / ".index.json.tmp.4242.7") << "{";
  std::ofstream(reg / ".v1.2.0.h5.tmp.x.1") << "not ours";
  std::ofstream(reg / "notes.txt") << "keep";
  fs::create_directory(reg / ".v1.3.0.h5.tmp.1.2");
  const auto before =
      nlohmann::json::parse(run_tailsim("db verify --json --registry " + q(reg)).out);
  CHECK(before["stale_temporaries"].size() == 3);
  const auto r = run_tailsim("db gc --registry " + q(reg));
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out, "removed " + (reg / ".v1.2.0.h5.tmp.4242.99").string()));
  CHECK(contains(r.out, "removed " + (reg / ".index.json.tmp.4242.7").string()));
  CHECK(contains(r.out, "kept " + (reg / ".v1.3.0.h5.tmp.1.2").string()));
  CHECK_FALSE(fs::exists(reg / ".v1.2.0.h5.tmp.4242.99"));
  CHECK_FALSE(fs::exists(reg / ".index.json.tmp.4242.7"));
  CHECK(fs::exists(reg / ".v1.2.0.h5.tmp.x.1"));
  CHECK(fs::exists(reg / "notes.txt"));
  CHECK(fs::is_directory(reg / ".v1.3.0.h5.tmp.1.2"));
  CHECK(slurp(reg / "index.json") == index);
  CHECK(slurp(reg / "v1.0.0.h5") == file);
  CHECK(run_tailsim("db verify --registry " + q(reg)).exit_code == 0);
  const auto again = run_tailsim("db gc --json --registry " + q(reg));
  REQUIRE(again.exit_code == 0);
  CHECK(nlohmann::json::parse(again.out)["removed"].empty());
  const auto nowhere = run_tailsim("db gc --registry " + q(dir.path() / "typo"));
  CHECK(nowhere.exit_code == 1);
  CHECK(single_line(nowhere.err));
}

// ---- One set of tables per version, registries that must exist, --db VERSION everywhere,
// mass properties, CSV and MATLAB exports (issue 21 "Registry" and "Contents"). ----

namespace {

std::vector<std::string> names_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("db publish of tables bit-identical to a listed version: exit 1 naming it") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);  // 1.0.0 = c.h5, 1.1.0 = c2.h5
  const std::string index = slurp(reg / "index.json");
  // The same file as another version, and a candidate rebuilt with the same tables.
  const fs::path rebuilt = write_candidate(dir.path() / "rebuilt.h5");
  for (const auto& [candidate, holder] :
       {std::pair{dir.path() / "c2.h5", "1.1.0"}, {rebuilt, "1.0.0"}}) {
    INFO(candidate);
    const auto r = run_tailsim(publish_args(candidate) + " --version 1.2.0 --registry " + q(reg));
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, std::string("bit for bit those of version ") + holder));
    CHECK(contains(r.err, (reg / (std::string("v") + holder + ".h5")).string()));
    CHECK_FALSE(fs::exists(reg / "v1.2.0.h5"));
    CHECK(slurp(reg / "index.json") == index);
    CHECK(names_in(reg) ==
          std::vector<std::string>{".index.lock", "index.json", "v1.0.0.h5", "v1.1.0.h5"});
  }
  const fs::path changed = write_candidate(dir.path() / "c3.h5", 1.2);
  CHECK(run_tailsim(publish_args(changed) + " --version 1.2.0 --registry " + q(reg)).exit_code ==
        0);
}

TEST_CASE("list, show, verify and --db on a registry that does not exist: exit 1 naming it") {
  const TempDir dir;
  const fs::path typo = dir.path() / "typo";
  for (const std::string& args : std::vector<std::string>{
           "db list", "db list --json", "db verify", "db verify --json", "db show 1.0.0",
           "db show 1.0.0 --json", "db diff 1.0.0 1.1.0",
           "db export 1.0.0 --csv " + q(dir.path() / "out"), "trim --db 1.0.0" + kTrimPoint}) {
    INFO(args);
    const auto r = run_tailsim(args + " --registry " + q(typo));
    CHECK(r.exit_code == 1);
    CHECK(single_line(r.err));
    CHECK(contains(r.err, typo.string()));
    CHECK(contains(r.err, "no registry folder"));
    if (contains(args, "--json")) {  // the error document, never "ok": true
      const auto doc = nlohmann::json::parse(r.out);
      CHECK(doc.contains("error"));
      CHECK_FALSE(doc.contains("ok"));
    }
  }
  CHECK_FALSE(fs::exists(typo));
  CHECK_FALSE(fs::exists(dir.path() / "out"));
}

TEST_CASE("db publish creates a registry folder only inside an existing one, and says so") {
  const TempDir dir;
  const fs::path c = write_candidate(dir.path() / "c.h5");
  const auto deep =
      run_tailsim(publish_args(c) + " --version 1.0.0 --registry " + q(dir.path() / "a/b/c"));
  CHECK(deep.exit_code == 1);
  CHECK(single_line(deep.err));
  CHECK(contains(deep.err, "does not exist"));
  CHECK(contains(deep.err, (dir.path() / "a/b").string()));
  CHECK_FALSE(fs::exists(dir.path() / "a"));
  const fs::path fresh = dir.path() / "new";
  const auto made = run_tailsim(publish_args(c) + " --version 1.0.0 --registry " + q(fresh));
  CHECK(made.exit_code == 0);
  CHECK(contains(made.err, "created the registry folder " + fresh.string()));
  const fs::path c2 = write_candidate(dir.path() / "c2.h5", 1.1);
  const auto again = run_tailsim(publish_args(c2) + " --version 1.1.0 --registry " + q(fresh));
  CHECK(again.exit_code == 0);
  CHECK_FALSE(contains(again.err, "created"));  // only the first time
}

TEST_CASE("every command with --db takes VERSION --registry DIR, hash checked") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const fs::path copy = dir.path() / "copy.h5";  // the same bytes, outside any registry
  fs::copy_file(reg / "v1.0.0.h5", copy);
  const fs::path sim_case = dir.write("case.toml", R"(duration_s = 2.0
[trim]
kcas = 100.0
alt_ft = 7000.0
flap_deg = 0.0
[inputs]
elevator_deg = [[0.0, 0.0], [0.5, -1.0], [1.0, 0.0]]
)");
  const std::string maneuver =
      q(fs::path(TAILSIM_SOURCE_DIR) / "data/campaign/f00_ct000_clean_lon_e3211_105kt.csv");
  // What follows --db in each command; {} is where the database goes.
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"trim", kTrimPoint},
      {"linear", " --kcas 100 --alt-ft 7000 --flap-deg 0 --ct 0.05 --json"},
      {"vn", " --flap-deg 0 --ct 0 --kcas-count 2 --json"},
      {"sim", " --case " + q(sim_case) + " --json"},
      {"pushover", " --flap-deg 0 --kcas 100 --ice clean --command elevator --json"},
      {"replay", " " + maneuver + " --json"},
      {"tune", " --maneuvers " + maneuver + " --params Cmq_wb --json --out "}};
  for (const auto& [command, rest] : commands) {
    INFO(command);
    const bool tune = command == "tune";
    const auto by_version = run_tailsim(command + " --db 1.0.0 --registry " + q(reg) + rest +
                                        (tune ? q(dir.path() / "tuned_v.h5") : std::string()));
    const auto by_copy = run_tailsim(command + " --db " + q(copy) + rest +
                                     (tune ? q(dir.path() / "tuned_c.h5") : std::string()));
    CHECK(by_version.exit_code == 0);
    CHECK(by_version.exit_code == by_copy.exit_code);
    if (!tune) CHECK(by_version.out == by_copy.out);  // tune's JSON names its own output
  }
  flip_byte_near_end(reg / "v1.0.0.h5");
  for (const auto& [command, rest] : commands)
    for (const std::string& db : {"1.0.0 --registry " + q(reg), q(reg / "v1.0.0.h5")}) {
      INFO(command + " --db " + db);
      const auto r = run_tailsim(command + " --db " + db + rest +
                                 (command == "tune" ? q(dir.path() / "t.h5") : std::string()));
      CHECK(r.exit_code == 1);
      CHECK(contains(r.err, (reg / "v1.0.0.h5").string()));
      CHECK(contains(r.err, "SHA-256"));
    }
  CHECK_FALSE(fs::exists(dir.path() / "t.h5"));
}

TEST_CASE("db show: mass properties with their source, or not recorded") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);  // the linear candidates record none
  const auto none = run_tailsim("db show 1.0.0 --json --registry " + q(reg));
  REQUIRE(none.exit_code == 0);
  CHECK(nlohmann::json::parse(none.out)["mass_properties"].is_null());
  CHECK(contains(run_tailsim("db show 1.0.0 --registry " + q(reg)).out,
                 "mass properties: not recorded"));

  tailsim::simulator::LinearDatabaseInput in = tailsim::simulator::uiuc_twin_otter_linear();
  in.identity.kind = tailsim::DatabaseKind::candidate;
  const tailsim::AeroDatabase plain = tailsim::simulator::make_linear_database(in);
  const tailsim::AircraftMassProperties mass{4535.9237,
                                             26189.0,
                                             33459.0,
                                             47918.0,
                                             1490.0,
                                             tailsim::CgLocation{6.25, 0.5},
                                             "weighed on 2026-12-01"};
  const fs::path c = dir.path() / "weighed.h5";
  tailsim::write_aero_database(
      c,
      tailsim::AeroDatabase(plain.identity(), plain.wing(), plain.tail_geometry(),
                            plain.wing_body(), plain.tail(tailsim::IceState::clean),
                            plain.tail(tailsim::IceState::iced), plain.downwash(), plain.lateral(),
                            plain.envelope(), mass),
      tailsim::Publish::replace);
  // Shown by path: its tables are 1.0.0's, so the registry would not take it as a version.
  const auto shown = run_tailsim("db show " + q(c) + " --json");
  REQUIRE(shown.exit_code == 0);
  const auto m = nlohmann::json::parse(shown.out)["mass_properties"];
  CHECK(m["mass_kg"] == 4535.9237);
  CHECK(m["ixx_kg_m2"] == 26189.0);
  CHECK(m["iyy_kg_m2"] == 33459.0);
  CHECK(m["izz_kg_m2"] == 47918.0);
  CHECK(m["ixz_kg_m2"] == 1490.0);
  CHECK(m["cg_station_m"] == 6.25);
  CHECK(m["cg_waterline_m"] == 0.5);
  CHECK(m["source"] == "weighed on 2026-12-01");
  const std::string text = run_tailsim("db show " + q(c)).out;
  CHECK(contains(text, "mass properties (weighed on 2026-12-01):"));
  CHECK(contains(text, "c.g. station 6.2500 m, waterline 0.5000 m"));
}

TEST_CASE("db export VERSION --csv DIR | --mat FILE | --jsbsim FILE.xml") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);
  const std::string at = " --registry " + q(reg);
  const fs::path csv = dir.path() / "csv";
  const auto r = run_tailsim("db export 1.1.0 --csv " + q(csv) + at);
  REQUIRE(r.exit_code == 0);
  CHECK(names_in(csv).size() == 33);
  const std::string cx = slurp(csv / "wing_body__CX_wb.csv");
  CHECK(contains(cx, "# source: 1.1.0 (sha256 " + sha256_in_index(reg, "1.1.0") + ")\n"));
  CHECK(contains(cx, "# attribute valid_range_source: [\"breakpoints\",\"breakpoints\","));
  CHECK(contains(cx, "\nalpha_rad,flap_rad,thrust_coefficient_1,CX_wb_1\n"));
  // Never over an existing folder, nor inside a registry.
  const auto again = run_tailsim("db export 1.1.0 --csv " + q(csv) + at);
  CHECK(again.exit_code == 1);
  CHECK(single_line(again.err));
  CHECK(slurp(csv / "wing_body__CX_wb.csv") == cx);
  CHECK(run_tailsim("db export 1.1.0 --csv " + q(reg / "csv") + at).exit_code == 1);
  CHECK_FALSE(fs::exists(reg / "csv"));

  const fs::path mat = dir.path() / "tables.mat";
  REQUIRE(run_tailsim("db export 1.1.0 --mat " + q(mat) + at).exit_code == 0);
  CHECK(slurp(mat).starts_with("MATLAB 5.0 MAT-file, tailsim db export of 1.1.0"));
  const std::string mat_bytes = slurp(mat);
  CHECK(run_tailsim("db export 1.1.0 --mat " + q(mat) + at).exit_code == 1);
  CHECK(slurp(mat) == mat_bytes);
  CHECK(run_tailsim("db export 1.1.0 --mat " + q(reg / "t.mat") + at).exit_code == 1);

  // VERSION first, and the older --jsbsim VERSION --out FILE: the same XML.
  const fs::path a = dir.path() / "a.xml", b = dir.path() / "b.xml";
  REQUIRE(run_tailsim("db export 1.1.0 --jsbsim " + q(a) + at).exit_code == 0);
  REQUIRE(run_tailsim("db export --jsbsim 1.1.0 --out " + q(b) + at).exit_code == 0);
  CHECK(slurp(a) == slurp(b));
  CHECK(contains(slurp(a), "aerodynamics"));
  // The lagged downwash the aerodynamics read, beside it.
  CHECK(
      contains(slurp(dir.path() / "a-downwash-lag.xml"), "<system name=\"tailsim-downwash-lag\">"));
  // Usage: no format, two formats, --out with VERSION first.
  for (const char* args : {"db export 1.1.0", "db export 1.1.0 --csv x --mat y.mat",
                           "db export 1.1.0 --jsbsim x.xml --out y.xml", "db export --csv x"}) {
    INFO(args);
    CHECK(run_tailsim(std::string(args) + at).exit_code == 2);
  }
  CHECK(run_tailsim("db export 9.9.9 --csv " + q(dir.path() / "none") + at).exit_code == 1);
  CHECK_FALSE(fs::exists(dir.path() / "none"));
}

TEST_CASE("db export VERSION --jsbsim-aircraft DIR writes a whole aircraft at a trim point") {
  const TempDir dir;
  const fs::path reg = published_registry(dir);  // the linear candidates record no mass
  const fs::path none = dir.path() / "none";
  const auto refused =
      run_tailsim("db export 1.0.0 --jsbsim-aircraft " + q(none) + " --registry " + q(reg));
  CHECK(refused.exit_code == 1);
  CHECK(single_line(refused.err));
  CHECK(contains(refused.err, "mass properties"));
  CHECK_FALSE(fs::exists(none));

  tailsim::simulator::LinearDatabaseInput in = tailsim::simulator::uiuc_twin_otter_linear();
  in.identity.kind = tailsim::DatabaseKind::candidate;
  const tailsim::AeroDatabase plain = tailsim::simulator::make_linear_database(in);
  const tailsim::AircraftMassProperties mass{
      4535.9237, 26189.0, 33459.0, 47918.0, 1490.0, tailsim::CgLocation{6.25, 0.5}, "weighed"};
  const fs::path c = dir.path() / "weighed.h5";
  tailsim::write_aero_database(
      c,
      tailsim::AeroDatabase(plain.identity(), plain.wing(), plain.tail_geometry(),
                            plain.wing_body(), plain.tail(tailsim::IceState::clean),
                            plain.tail(tailsim::IceState::iced), plain.downwash(), plain.lateral(),
                            plain.envelope(), mass),
      tailsim::Publish::replace);
  const fs::path out = dir.path() / "otter";
  const std::string args =
      "db export " + q(c) + " --jsbsim-aircraft " + q(out) + " --alt-ft 5000 --flap-deg 0";
  const auto r = run_tailsim(args + " --kcas 100");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string aircraft = slurp(out / "otter.xml");
  CHECK(contains(aircraft, "<fdm_config name=\"otter\" version=\"2.0\""));
  CHECK(contains(aircraft, "<emptywt unit=\"KG\">4535.9237</emptywt>"));
  CHECK(contains(aircraft, "<ixz unit=\"KG*M2\">-1490</ixz>"));
  CHECK(contains(aircraft, "<system name=\"tailsim-downwash-lag\">"));
  CHECK(contains(aircraft, "<force name=\"tailsim-thrust\" frame=\"BODY\">"));
  CHECK_FALSE(contains(aircraft, "fbx-prop"));
  const std::string ic = slurp(out / "reset00.xml");
  CHECK(contains(ic, "<initialize name=\"reset00\">"));
  CHECK(contains(ic, "100 KCAS, 5000 ft, flaps 0 deg, clean tail"));
  // The same trim as tailsim trim's at that point.
  const auto trim = run_tailsim("trim --db " + q(c) + " --kcas 100 --alt-ft 5000 --flap-deg 0 " +
                                "--weight-lb 10000 --json");
  REQUIRE(trim.exit_code == 0);
  const double elevator = nlohmann::json::parse(trim.out)["elevator_deg"].get<double>();
  std::smatch m;
  REQUIRE(std::regex_search(aircraft, m,
                            std::regex("<property value=\"([^\"]+)\">tailsim/elevator-trim-rad<")));
  CHECK(std::stod(m[1].str()) == Approx(elevator * M_PI / 180.0).epsilon(1e-9));
  // An existing folder: refused, unchanged; replaced with --force.
  const auto again = run_tailsim(args + " --kcas 90");
  CHECK(again.exit_code == 1);
  CHECK(single_line(again.err));
  CHECK(slurp(out / "otter.xml") == aircraft);
  REQUIRE(run_tailsim(args + " --kcas 90 --force").exit_code == 0);
  CHECK(contains(slurp(out / "reset00.xml"), "90 KCAS"));
  // The issue's spelling, --jsbsim-aircraft VERSION --out DIR: the same files.
  const fs::path otter = dir.path() / "old" / "otter";
  fs::create_directories(otter.parent_path());
  REQUIRE(run_tailsim("db export --jsbsim-aircraft " + q(c) + " --out " + q(otter) +
                      " --alt-ft 5000 --flap-deg 0 --kcas 90")
              .exit_code == 0);
  CHECK(slurp(otter / "otter.xml") == slurp(out / "otter.xml"));
  // --force only with --jsbsim-aircraft.
  CHECK(run_tailsim("db export " + q(c) + " --csv " + q(dir.path() / "x") + " --force").exit_code ==
        2);
}

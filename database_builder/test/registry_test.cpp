#include "database_builder/registry.h"

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <future>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "core/aero_database.h"
#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "core/table_hdf5.h"
#include "database_builder/published_database.h"
#include "database_builder/registry_gc.h"
#include "database_builder/registry_lock.h"
#include "database_builder/registry_path.h"
#include "database_builder/same_tables.h"
#include "database_builder/sha256.h"
#include "tests/candidate_database.h"
#include "tests/edit_hdf5.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using namespace tailsim;
using namespace tailsim::database_builder;
using tailsim::test::TempDir;
using tailsim::test::write_candidate;

ReleaseRequest request(const char* version, const char* notes = "test release") {
  // These candidates carry no acceptance record: published as --unaccepted would.
  return ReleaseRequest{require_semantic_version(version), notes, "9.9.9", "abc1234", "", true};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A candidate whose tables differ from those of write_candidate and of every other k
// (Cm_alpha scaled by 1 + k/100): a registry refuses to publish one set of tables twice.
fs::path variant(const TempDir& dir, int k) {
  return write_candidate(dir.path() / ("variant" + std::to_string(k) + ".h5"), 1.0 + 0.01 * k);
}

// Only the registry's own files: index, lock, version files.
bool only_registry_files(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string n = e.path().filename().string();
    if (n != "index.json" && n != ".index.lock" && !(n.starts_with("v") && n.ends_with(".h5")))
      return false;
  }
  return true;
}

TEST_CASE("publish writes a published copy with release metadata and an index entry") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry registry(dir.path() / "tables");
  const IndexEntry e = registry.publish(candidate, request("1.2.3", "first"));
  const fs::path file = registry.folder() / "v1.2.3.h5";
  CHECK(e.version == "1.2.3");
  CHECK(e.file == "v1.2.3.h5");
  CHECK(e.sha256 == sha256_file(file));  // independent re-hash of the file on disk
  CHECK(std::regex_match(e.created, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)")));

  const ReleaseInfo info = read_release_info(file);
  CHECK(info.version == "1.2.3");
  CHECK(info.notes == "first");
  CHECK(info.tailsim_version == "9.9.9");
  CHECK(info.tailsim_git_hash == "abc1234");
  CHECK(info.candidate_file == "candidate.h5");
  CHECK(info.candidate_sha256 == sha256_file(candidate));
  CHECK(info.created_utc == e.created);

  // Tables are the candidate's, value for value; kind is now published.
  const AeroDatabase in = read_aero_database(candidate);
  const AeroDatabase out = read_aero_database(file);
  CHECK(out.identity().kind == DatabaseKind::published);
  CHECK(out.identity().name == in.identity().name);
  CHECK(out.wing_body().cm.values() == in.wing_body().cm.values());
  CHECK(out.tail(IceState::iced).hinge_moment.values() ==
        in.tail(IceState::iced).hinge_moment.values());

  // Every table gets its valid range; the candidate gave none, so the breakpoint span.
  const std::vector<std::string> tables = table_paths(file);
  CHECK(tables.size() == 33);  // 6 wing-body + 2 x 4 tail + 2 eta + 2 downwash + 15 lateral
  const hdf5::File h = hdf5::File::open(file);
  for (const std::string& path : tables) {
    INFO(path);
    const hdf5::Dataset ds = h.root().open_dataset(path.substr(1));
    const auto names = ds.read_strings_attribute("axis_names");
    const auto source = ds.read_strings_attribute("valid_range_source");
    REQUIRE(source.size() == names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto b = ds.read_doubles_attribute("breakpoints_" + std::to_string(i));
      CHECK(source[i] == "breakpoints");
      CHECK(ds.read_doubles_attribute("valid_range_" + std::to_string(i)) ==
            std::vector<double>{b.front(), b.back()});
    }
  }
  const std::vector<IndexEntry> listed = registry.list();
  REQUIRE(listed.size() == 1);
  CHECK(listed[0].sha256 == e.sha256);
  CHECK(registry.verify().ok());
  CHECK(only_registry_files(registry.folder()));
}

TEST_CASE("a candidate's own fitted ranges and provenance attributes are kept") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  tailsim::test::edit_hdf5(candidate, [&](const hdf5::Group& root) {
    root.write_string_attribute("input_sha256_campaign", std::string(64, 'a'));
    const hdf5::Dataset ds = root.open_dataset("wing_body/CX_wb");
    const double fitted[] = {-0.1, 0.2};
    ds.write_doubles_attribute("valid_range_0", fitted);
  });
  const Registry registry(dir.path() / "tables");
  registry.publish(candidate, request("0.1.0"));
  const hdf5::File h = hdf5::File::open(registry.folder() / "v0.1.0.h5");
  CHECK(h.root().read_string_attribute("input_sha256_campaign") == std::string(64, 'a'));
  const hdf5::Dataset ds = h.root().open_dataset("wing_body/CX_wb");
  CHECK(ds.read_doubles_attribute("valid_range_0") == std::vector<double>{-0.1, 0.2});
  CHECK(ds.read_strings_attribute("valid_range_source") ==
        std::vector<std::string>{"candidate", "breakpoints", "breakpoints"});
}

TEST_CASE("publishing an existing version fails and leaves the file and index alone") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const fs::path other = write_candidate(dir.path() / "other.h5", 1.5);
  const Registry registry(dir.path() / "tables");
  registry.publish(candidate, request("1.0.0"));
  const std::string file_before = slurp(registry.folder() / "v1.0.0.h5");
  const std::string index_before = slurp(registry.index_path());
  CHECK_THROWS_WITH(registry.publish(other, request("1.0.0")),
                    Catch::Contains("already published"));
  CHECK(slurp(registry.folder() / "v1.0.0.h5") == file_before);
  CHECK(slurp(registry.index_path()) == index_before);
  CHECK(only_registry_files(registry.folder()));
  // Also when the file is there but the index lost it (and when the index has it but the
  // file went missing: the version number stays taken).
  fs::remove(registry.index_path());
  CHECK_THROWS_WITH(registry.publish(other, request("1.0.0")),
                    Catch::Contains("already published"));
  CHECK(slurp(registry.folder() / "v1.0.0.h5") == file_before);
}

TEST_CASE("a failed publish leaves nothing behind") {
  const TempDir dir;
  const Registry registry(dir.path() / "tables");
  const fs::path junk = dir.write("junk.h5", "not an HDF5 file");
  CHECK_THROWS_AS(registry.publish(junk, request("1.0.0")), InputError);
  CHECK_THROWS_AS(registry.publish(dir.path() / "absent.h5", request("1.0.0")), InputError);
  // An invalid fitted range in the candidate is refused before anything is published.
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  tailsim::test::edit_hdf5(candidate, [&](const hdf5::Group& root) {
    const double inverted[] = {0.2, -0.1};
    root.open_dataset("wing_body/CX_wb").write_doubles_attribute("valid_range_0", inverted);
  });
  CHECK_THROWS_WITH(registry.publish(candidate, request("1.0.0")),
                    Catch::Contains("valid_range_0"));
  REQUIRE(fs::exists(registry.folder()));
  // Only the empty lock file (registry_lock.h), taken before the candidate is read.
  for (const auto& e : fs::directory_iterator(registry.folder()))
    CHECK(e.path().filename() == ".index.lock");
}

TEST_CASE("a published file cannot be published again") {
  const TempDir dir;
  const Registry registry(dir.path() / "tables");
  registry.publish(write_candidate(dir.path() / "c.h5"), request("1.0.0"));
  CHECK_THROWS_WITH(registry.publish(registry.folder() / "v1.0.0.h5", request("2.0.0")),
                    Catch::Contains("already a published database"));
  CHECK_FALSE(fs::exists(registry.folder() / "v2.0.0.h5"));
}

TEST_CASE("the reader refuses a published file of another major schema version") {
  const TempDir dir;
  const Registry registry(dir.path() / "tables");
  registry.publish(write_candidate(dir.path() / "c.h5"), request("1.0.0"));
  const fs::path copy = dir.path() / "future.h5";
  fs::copy_file(registry.folder() / "v1.0.0.h5", copy);
  tailsim::test::edit_hdf5(copy, [&](const hdf5::Group& root) {
    root.remove_attribute("version");
    root.write_string_attribute("version", "2.0");
  });
  CHECK_THROWS_WITH(read_aero_database(copy), Catch::Contains("'2.0' is not readable"));
  // A minor version step is still read.
  tailsim::test::edit_hdf5(copy, [&](const hdf5::Group& root) {
    root.remove_attribute("version");
    root.write_string_attribute("version", "1.7");
  });
  CHECK_NOTHROW(read_aero_database(copy));
}

TEST_CASE("verify finds a flipped byte, a missing file and an unindexed file") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry registry(dir.path() / "tables");
  registry.publish(candidate, request("1.0.0"));
  registry.publish(variant(dir, 1), request("1.1.0"));
  REQUIRE(registry.verify().ok());
  const fs::path file = registry.folder() / "v1.0.0.h5";
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    char c = 0;
    f.read(&c, 1);
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    c = static_cast<char>(c ^ 0x01);
    f.write(&c, 1);
  }
  VerifyReport r = registry.verify();
  CHECK_FALSE(r.ok());
  REQUIRE(r.versions.size() == 2);
  CHECK(r.versions[0].status == "sha256 mismatch");
  CHECK(r.versions[1].status == "ok");
  CHECK_THROWS_WITH(registry.resolve("1.0.0"), Catch::Contains("does not match"));
  CHECK(registry.resolve("1.1.0") == registry.folder() / "v1.1.0.h5");

  fs::remove(file);
  r = registry.verify();
  CHECK(r.versions[0].status == "missing");
  CHECK_FALSE(r.ok());

  // A version file the index does not list: reported, not failed.
  const Registry other(dir.path() / "other");
  other.publish(candidate, request("3.0.0"));
  fs::copy_file(other.folder() / "v3.0.0.h5", registry.folder() / "v3.0.0.h5");
  r = registry.verify();
  CHECK(r.unindexed == std::vector<std::string>{"v3.0.0.h5"});
}

TEST_CASE("the next publish adopts a version file whose index update was lost") {
  // Simulates a publisher killed between its rename and its index update.
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry first(dir.path() / "a");
  const IndexEntry orphan = first.publish(candidate, request("1.0.0"));
  const Registry registry(dir.path() / "tables");
  fs::create_directories(registry.folder());
  fs::copy_file(first.folder() / "v1.0.0.h5", registry.folder() / "v1.0.0.h5");
  // A damaged file under a version name is not adopted.
  std::ofstream(registry.folder() / "v0.9.0.h5") << "truncated";
  registry.publish(variant(dir, 1), request("1.1.0"));
  const std::vector<IndexEntry> listed = registry.list();
  REQUIRE(listed.size() == 2);
  CHECK(listed[0].version == "1.0.0");
  CHECK(listed[0].sha256 == orphan.sha256);
  CHECK(listed[0].created == orphan.created);
  CHECK(listed[1].version == "1.1.0");
  const VerifyReport r = registry.verify();
  CHECK(r.ok());
  CHECK(r.unindexed == std::vector<std::string>{"v0.9.0.h5"});
}

TEST_CASE("the index is sorted by semantic version and has the documented shape") {
  const TempDir dir;
  const Registry registry(dir.path() / "tables");
  int k = 0;
  for (const char* v : {"1.10.0", "1.9.0", "0.1.2"})
    registry.publish(variant(dir, ++k), request(v));
  const nlohmann::json doc = nlohmann::json::parse(slurp(registry.index_path()));
  CHECK(doc["schema"] == "tailsim-database-registry");
  CHECK(doc["schema_version"] == 1);
  REQUIRE(doc["versions"].size() == 3);
  CHECK(doc["versions"][0]["version"] == "0.1.2");
  CHECK(doc["versions"][1]["version"] == "1.9.0");
  CHECK(doc["versions"][2]["version"] == "1.10.0");
  CHECK(doc["versions"][2]["file"] == "v1.10.0.h5");
}

// Runs `publish` in a child process; the child's exit code is 0 on success, 1 on an
// InputError, 2 on anything else. HDF5 is not thread-safe, so concurrency is tested with
// processes (the flock would serialise threads just the same).
pid_t spawn_publish(const fs::path& candidate, const fs::path& folder, const std::string& v) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    int code = 2;
    try {
      Registry(folder).publish(candidate, request(v.c_str()));
      code = 0;
    } catch (const InputError&) {
      code = 1;
    } catch (...) {}
    ::_exit(code);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_CASE("concurrent publishers: different versions all land, the same version once") {
  const TempDir dir;
  const Registry registry(dir.path() / "tables");
  constexpr int kRounds = 12;
  std::vector<std::string> expected;
  for (int round = 0; round < kRounds; ++round) {
    const std::string a = "0." + std::to_string(round) + ".0";
    const std::string b = "0." + std::to_string(round) + ".1";
    const std::string same = "1." + std::to_string(round) + ".0";
    // Each version its own tables; the two publishers of one version the same ones.
    const fs::path ca = variant(dir, 3 * round + 1), cb = variant(dir, 3 * round + 2),
                   cs = variant(dir, 3 * round + 3);
    const pid_t pa = spawn_publish(ca, registry.folder(), a);
    const pid_t pb = spawn_publish(cb, registry.folder(), b);
    const pid_t p1 = spawn_publish(cs, registry.folder(), same);
    const pid_t p2 = spawn_publish(cs, registry.folder(), same);
    CHECK(wait_exit(pa) == 0);
    CHECK(wait_exit(pb) == 0);
    const int c1 = wait_exit(p1), c2 = wait_exit(p2);
    CHECK(((c1 == 0 && c2 == 1) || (c1 == 1 && c2 == 0)));  // one wins, one fails cleanly
    expected.insert(expected.end(), {a, b, same});
  }
  std::vector<std::string> listed;
  for (const IndexEntry& e : registry.list()) listed.push_back(e.version);
  std::sort(expected.begin(), expected.end(), [](const std::string& x, const std::string& y) {
    return *parse_semantic_version(x) < *parse_semantic_version(y);
  });
  CHECK(listed == expected);
  const VerifyReport r = registry.verify();
  CHECK(r.ok());
  CHECK(r.unindexed.empty());
  CHECK(only_registry_files(registry.folder()));
}

TEST_CASE("a publisher killed at any instant leaves no version or a whole one") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry registry(dir.path() / "tables");
  // Time one publication to spread the kills over it.
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(wait_exit(spawn_publish(candidate, registry.folder(), "0.0.1")) == 0);
  const auto span =
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  std::mt19937 random(42);  // fixed seed: the same kill instants every run
  std::uniform_int_distribution<long> delay(0, span.count() + span.count() / 4);
  constexpr int kKills = 30;
  for (int i = 0; i < kKills; ++i) {
    const std::string v = "2." + std::to_string(i) + ".0";
    const fs::path tables = variant(dir, i + 1);  // before the clock: not part of the span
    const pid_t pid = spawn_publish(tables, registry.folder(), v);
    std::this_thread::sleep_for(std::chrono::microseconds(delay(random)));
    ::kill(pid, SIGKILL);
    wait_exit(pid);
    // The index is always valid JSON of whole entries, and every entry verifies.
    const VerifyReport r = registry.verify();
    CHECK(r.ok());
    for (const std::string& name : r.unindexed) {  // committed but not indexed: whole
      INFO(name);
      CHECK_NOTHROW(read_release_info(registry.folder() / name));
      CHECK_NOTHROW(read_aero_database(registry.folder() / name));
    }
  }
  // One more publish adopts every whole orphan; the stale temporaries are only reported.
  registry.publish(variant(dir, 100), request("3.0.0"));
  const VerifyReport r = registry.verify();
  CHECK(r.ok());
  CHECK(r.unindexed.empty());
  for (const std::string& t : r.stale_temporaries) CHECK(t.find(".tmp.") != std::string::npos);
}

// ---- The registry in hostile hands (docs/publishing.md "Hostile input") ----

// A registry with 1.0.0 and 1.1.0; returns it.
Registry two_versions(const TempDir& dir) {
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry registry(dir.path() / "tables");
  registry.publish(candidate, request("1.0.0"));
  registry.publish(variant(dir, 1), request("1.1.0"));
  return registry;
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

TEST_CASE("an index listing a version twice is refused, naming the index and the version") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  nlohmann::json doc = nlohmann::json::parse(slurp(registry.index_path()));
  doc["versions"].push_back(doc["versions"][1]);
  write_text(registry.index_path(), doc.dump());
  try {
    (void)registry.list();
    FAIL("a duplicated version was accepted");
  } catch (const InputError& e) {
    CHECK(e.where().file == registry.index_path().string());
    CHECK_THAT(e.problem(), Catch::Contains("1.1.0 more than once"));
  }
  CHECK_THROWS_AS(registry.verify(), InputError);
  CHECK_THROWS_AS(registry.resolve("1.0.0"), InputError);
  CHECK_THROWS_AS(registry.publish(dir.path() / "candidate.h5", request("2.0.0")), InputError);
  CHECK_FALSE(fs::exists(registry.folder() / "v2.0.0.h5"));
}

TEST_CASE("an index with wrong types or a bad entry is an InputError, never another error") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  const std::string good = slurp(registry.index_path());
  const auto refused = [&](const std::string& text) {
    write_text(registry.index_path(), text);
    CHECK_THROWS_AS(registry.list(), InputError);
  };
  for (const char* text :
       {"", "{", "[]", "null", R"({"schema": 5, "schema_version": 1, "versions": []})",
        R"({"schema": "tailsim-database-registry", "schema_version": "1", "versions": []})",
        R"({"schema": "tailsim-database-registry", "schema_version": 1.5, "versions": []})",
        R"({"schema": "tailsim-database-registry", "schema_version": 1, "versions": {}})",
        R"({"schema": "tailsim-database-registry", "schema_version": 1, "versions": [null]})"}) {
    INFO(text);
    refused(text);
  }
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, nlohmann::json>>{{"version", 1},
                                                           {"version", "1.0"},
                                                           {"version", "../1.0.0"},
                                                           {"file", "../v1.0.0.h5"},
                                                           {"file", "/etc/passwd"},
                                                           {"sha256", std::string(64, 'A')},
                                                           {"size", -1},
                                                           {"size", 1.5},
                                                           {"created", "yesterday"},
                                                           {"created", nullptr}}) {
    INFO(key << " = " << value.dump());
    nlohmann::json doc = nlohmann::json::parse(good);
    doc["versions"][0][key] = value;
    refused(doc.dump());
  }
  write_text(registry.index_path(), good.substr(0, good.size() - 10));  // truncated
  CHECK_THROWS_WITH(registry.list(), Catch::Contains("not valid JSON"));
}

TEST_CASE("an index.json with a UTF-8 byte order mark is read, a directory there is refused") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  const std::string text = slurp(registry.index_path());
  write_text(registry.index_path(), "\xEF\xBB\xBF" + text);
  CHECK(registry.list().size() == 2);
  CHECK(registry.verify().ok());
  fs::remove(registry.index_path());
  fs::create_directory(registry.index_path());
  CHECK_THROWS_WITH(registry.list(), Catch::Contains("is a directory, not a regular file"));
  fs::remove(registry.index_path());
  REQUIRE(::mkfifo(registry.index_path().c_str(), 0644) == 0);  // open would block
  CHECK_THROWS_WITH(registry.list(), Catch::Contains("FIFO"));
}

TEST_CASE("verify and resolve refuse what is not a regular file without reading it") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  const fs::path a = registry.folder() / "v1.0.0.h5", b = registry.folder() / "v1.1.0.h5";
  fs::remove(a);
  REQUIRE(::mkfifo(a.c_str(), 0644) == 0);
  fs::remove(b);
  fs::create_symlink("/dev/zero", b);
  const VerifyReport r = registry.verify();  // returns: neither blocks nor reads forever
  REQUIRE(r.versions.size() == 2);
  CHECK(r.versions[0].status == "unreadable");
  CHECK_THAT(r.versions[0].detail, Catch::Contains("FIFO"));
  CHECK(r.versions[1].status == "unreadable");
  CHECK_THAT(r.versions[1].detail, Catch::Contains("character device"));
  CHECK_THROWS_WITH(registry.resolve("1.0.0"), Catch::Contains("not a regular file"));
  CHECK_THROWS_WITH(registry.resolve("1.1.0"), Catch::Contains("not a regular file"));
  // A dangling symlink counts as missing.
  fs::remove(b);
  fs::create_symlink(dir.path() / "nowhere.h5", b);
  CHECK(registry.verify().versions[1].status == "missing");
}

TEST_CASE("hashing stops at the size the index states, and a mismatch names both hashes") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  const std::vector<IndexEntry> entries = registry.list();
  const fs::path a = registry.folder() / "v1.0.0.h5";
  REQUIRE(entries[0].size);
  CHECK(*entries[0].size == fs::file_size(a));
  { std::ofstream(a, std::ios::binary | std::ios::app) << "appended"; }
  VerifyReport r = registry.verify();
  CHECK(r.versions[0].status == "sha256 mismatch");
  CHECK_THAT(r.versions[0].detail, Catch::Contains("longer than the"));
  CHECK_THROWS_WITH(registry.resolve("1.0.0"), Catch::Contains("expected " + entries[0].sha256) &&
                                                   Catch::Contains("longer than the"));
  // Same size, one byte changed: expected and found hash in the message.
  const fs::path b = registry.folder() / "v1.1.0.h5";
  std::string bytes = slurp(b);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x04);
  write_text(b, bytes);
  CHECK_THROWS_WITH(registry.resolve("1.1.0"), Catch::Contains("expected " + entries[1].sha256) &&
                                                   Catch::Contains("found " + sha256_hex(bytes)));
}

TEST_CASE("an index whose size disagrees with the file fails verification") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  nlohmann::json doc = nlohmann::json::parse(slurp(registry.index_path()));
  doc["versions"][0]["size"] = std::numeric_limits<std::uint64_t>::max();  // no overflow
  doc["versions"][1]["size"] = 0;
  write_text(registry.index_path(), doc.dump());
  const VerifyReport r = registry.verify();
  CHECK(r.versions[0].status == "sha256 mismatch");
  CHECK(r.versions[0].actual_sha256 == sha256_file(registry.folder() / "v1.0.0.h5"));
  CHECK_THAT(r.versions[0].detail, Catch::Contains("the index states"));
  CHECK(r.versions[1].status == "sha256 mismatch");
  CHECK_THAT(r.versions[1].detail, Catch::Contains("longer than the 0 bytes"));
  CHECK_THROWS_AS(registry.resolve("1.0.0"), InputError);
}

TEST_CASE("an index written before sizes were recorded still verifies") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  nlohmann::json doc = nlohmann::json::parse(slurp(registry.index_path()));
  for (auto& v : doc["versions"]) v.erase("size");
  write_text(registry.index_path(), doc.dump());
  CHECK_FALSE(registry.list()[0].size);
  CHECK(registry.verify().ok());
  CHECK(registry.resolve("1.0.0") == registry.folder() / "v1.0.0.h5");
}

TEST_CASE("a path inside a registry is checked against its index") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  const fs::path a = registry.folder() / "v1.0.0.h5";
  REQUIRE(registry_place(a));
  CHECK(registry_place(a)->folder == registry.folder());
  CHECK(registry_place(a)->relative == "v1.0.0.h5");
  CHECK(check_database_file(a) == a);
  CHECK_FALSE(registry_place(dir.path() / "candidate.h5"));
  CHECK(check_database_file(dir.path() / "candidate.h5") == dir.path() / "candidate.h5");

  fs::create_directories(registry.folder() / "sub");
  fs::copy_file(a, registry.folder() / "sub" / "v1.0.0.h5");
  CHECK(registry_place(registry.folder() / "sub" / "v1.0.0.h5")->folder == registry.folder());
  CHECK_THROWS_WITH(check_database_file(registry.folder() / "sub" / "v1.0.0.h5"),
                    Catch::Contains("not a version its index lists"));
  // A symlink from outside into the registry, and one from inside to outside.
  fs::create_symlink(a, dir.path() / "link.h5");
  CHECK(registry_place(dir.path() / "link.h5")->folder == registry.folder());
  fs::create_symlink(dir.path() / "candidate.h5", registry.folder() / "v9.0.0.h5");
  CHECK_THROWS_AS(check_database_file(registry.folder() / "v9.0.0.h5"), InputError);

  std::string bytes = slurp(a);
  bytes[bytes.size() - 50] = static_cast<char>(bytes[bytes.size() - 50] ^ 0x10);
  write_text(a, bytes);
  CHECK_THROWS_WITH(check_database_file(a), Catch::Contains("does not match its SHA-256"));
  CHECK_THROWS_WITH(check_database_file(dir.path() / "link.h5"),
                    Catch::Contains("does not match its SHA-256"));
  CHECK_THROWS_AS(refuse_output_in_registry(registry.folder() / "x.xml"), InputError);
  CHECK_NOTHROW(refuse_output_in_registry(dir.path() / "x.xml"));

  // An index.json of another program does not make its folder a registry.
  const fs::path web = dir.path() / "web";
  fs::create_directories(web);
  write_text(web / "index.json", R"({"name": "a web page"})");
  fs::copy_file(dir.path() / "candidate.h5", web / "c.h5");
  CHECK_FALSE(registry_place(web / "c.h5"));
  CHECK_NOTHROW(check_database_file(web / "c.h5"));
  // One of the registry schema without a lock file does.
  write_text(web / "index.json",
             R"({"schema": "tailsim-database-registry", "schema_version": 1, "versions": []})");
  CHECK_THROWS_WITH(check_database_file(web / "c.h5"),
                    Catch::Contains("not a version its index lists"));
}

TEST_CASE("a symlink under a version name is not adopted") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry elsewhere(dir.path() / "elsewhere");
  elsewhere.publish(candidate, request("5.0.0"));
  const Registry registry(dir.path() / "tables");
  registry.publish(candidate, request("1.0.0"));
  fs::create_symlink(elsewhere.folder() / "v5.0.0.h5", registry.folder() / "v5.0.0.h5");
  registry.publish(variant(dir, 1), request("1.1.0"));
  CHECK(registry.list().size() == 2);
  CHECK(registry.verify().unindexed == std::vector<std::string>{"v5.0.0.h5"});
}

TEST_CASE("the lock file as a directory, a symlink or a FIFO is refused before publishing") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry registry(dir.path() / "tables");
  fs::create_directories(registry.folder());
  const auto setups = std::vector<std::pair<std::string, std::function<void()>>>{
      {"directory", [&] { fs::create_directory(registry.lock_path()); }},
      {"symbolic link",
       [&] { fs::create_symlink(dir.path() / "elsewhere.lock", registry.lock_path()); }},
      {"not a regular file", [&] { REQUIRE(::mkfifo(registry.lock_path().c_str(), 0644) == 0); }}};
  for (const auto& [what, setup] : setups) {
    INFO(what);
    fs::remove_all(registry.lock_path());
    setup();
    try {
      registry.publish(candidate, request("1.0.0"));
      FAIL("published despite the broken lock file");
    } catch (const InputError& e) {
      CHECK(e.where().file == registry.lock_path().string());
      CHECK_THAT(e.problem(), Catch::Contains(what));
    }
    CHECK_FALSE(fs::exists(registry.folder() / "v1.0.0.h5"));
    CHECK_FALSE(fs::exists(registry.index_path()));
    CHECK_FALSE(fs::exists(dir.path() / "elsewhere.lock"));  // not created through the link
  }
}

TEST_CASE("publisher temporaries are told from every other name") {
  for (const char* name : {".v1.2.3.h5.tmp.123.456", ".index.json.tmp.9.0", ".v0.0.0.h5.tmp.1.1"})
    CHECK(is_publisher_temporary(name));
  for (const char* name :
       {"v1.2.3.h5", "index.json", ".index.lock", ".v1.2.3.h5.tmp.123", ".v1.2.3.h5.tmp.x.4",
        ".v1.2.h5.tmp.1.2", ".notes.txt.tmp.1.2", "v1.2.3.h5.tmp.1.2", ".v1.2.3.h5.tmp.1.2.3",
        ".v01.2.3.h5.tmp.1.2", ".aero.xml.tmp.1.2"})
    CHECK_FALSE(is_publisher_temporary(name));
}

TEST_CASE("gc removes stale temporaries, waits for live publishers, keeps everything else") {
  const TempDir dir;
  const Registry registry = two_versions(dir);
  const std::string index = slurp(registry.index_path());
  const std::string file = slurp(registry.folder() / "v1.0.0.h5");
  write_text(registry.folder() / ".v1.2.0.h5.tmp.77.1", "half a file");
  write_text(registry.folder() / ".index.json.tmp.77.2", "{");
  write_text(registry.folder() / "README", "keep me");
  GcReport r;
  {
    // A live publisher between creating its temporary and renaming it holds the lock
    // shared: gc waits for it.
    std::optional<RegistryLock> publisher(std::in_place, registry.lock_path(), LockMode::shared);
    auto gc = std::async(std::launch::async, [&registry] { return collect_garbage(registry); });
    CHECK(gc.wait_for(std::chrono::milliseconds(300)) == std::future_status::timeout);
    CHECK(fs::exists(registry.folder() / ".v1.2.0.h5.tmp.77.1"));
    publisher.reset();
    r = gc.get();
  }
  CHECK(r.removed == std::vector<std::string>{".index.json.tmp.77.2", ".v1.2.0.h5.tmp.77.1"});
  CHECK(r.kept.empty());
  CHECK_FALSE(fs::exists(registry.folder() / ".v1.2.0.h5.tmp.77.1"));
  CHECK(fs::exists(registry.folder() / "README"));
  CHECK(slurp(registry.index_path()) == index);
  CHECK(slurp(registry.folder() / "v1.0.0.h5") == file);
  CHECK(registry.verify().ok());
  CHECK(registry.verify().stale_temporaries.empty());
  CHECK_THROWS_AS(collect_garbage(Registry(dir.path() / "absent")), InputError);
  CHECK_FALSE(fs::exists(dir.path() / "absent"));
}

TEST_CASE("after the kill test's stale temporaries, gc leaves a clean registry") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry registry(dir.path() / "tables");
  registry.publish(candidate, request("0.0.1"));
  // A publisher killed in step 2 holds no lock any more: its temporary is stale.
  const pid_t pid = ::fork();
  if (pid == 0) {
    const RegistryLock shared(registry.lock_path(), LockMode::shared);
    std::ofstream(registry.folder() / ".v0.0.2.h5.tmp.1.1") << "partial";
    ::pause();
    ::_exit(0);
  }
  for (int i = 0; i < 500 && !fs::exists(registry.folder() / ".v0.0.2.h5.tmp.1.1"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(pid, SIGKILL);
  wait_exit(pid);
  CHECK(collect_garbage(registry).removed == std::vector<std::string>{".v0.0.2.h5.tmp.1.1"});
  const VerifyReport r = registry.verify();
  CHECK(r.ok());
  CHECK(r.stale_temporaries.empty());
  CHECK(only_registry_files(registry.folder()));
}

// ---- One set of tables, one version (docs/publishing.md "Identical tables") ----

TEST_CASE("publishing tables bit-identical to a listed version is refused, naming it") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry registry(dir.path() / "tables");
  registry.publish(candidate, request("1.0.0"));
  registry.publish(variant(dir, 1), request("1.1.0"));
  const std::string index = slurp(registry.index_path());
  // The same file again, and a rebuild with other identity and provenance but the same
  // tables: both are 1.0.0's tables, although 1.1.0 is the newest version.
  const fs::path rebuilt = dir.path() / "rebuilt.h5";
  fs::copy_file(candidate, rebuilt);
  tailsim::test::edit_hdf5(rebuilt, [](const hdf5::Group& root) {
    root.remove_attribute("description");
    root.write_string_attribute("description", "rebuilt on another day");
    root.create_group("provenance").write_string_attribute("campaign_sha256", std::string(64, 'b'));
  });
  for (const fs::path& again : {candidate, rebuilt}) {
    INFO(again);
    try {
      registry.publish(again, request("1.2.0"));
      FAIL("published tables that version 1.0.0 holds");
    } catch (const InputError& e) {
      CHECK(e.where().file == (registry.folder() / "v1.0.0.h5").string());
      CHECK_THAT(e.problem(), Catch::Contains("bit for bit those of version 1.0.0"));
    }
    CHECK_FALSE(fs::exists(registry.folder() / "v1.2.0.h5"));
    CHECK(slurp(registry.index_path()) == index);
    CHECK(only_registry_files(registry.folder()));  // no temporary left
  }
  REQUIRE(registry.version_with_same_tables(rebuilt));
  CHECK(registry.version_with_same_tables(rebuilt)->version == "1.0.0");
  CHECK(registry.version_with_same_tables(dir.path() / "variant1.h5")->version == "1.1.0");
  CHECK_FALSE(registry.version_with_same_tables(variant(dir, 2)));
  registry.publish(variant(dir, 2), request("1.2.0"));  // new tables: published
  CHECK(registry.list().size() == 3);
}

TEST_CASE("same_tables tells one ulp, a signed zero, a policy and a table path apart") {
  const TempDir dir;
  const std::vector<StoredTable> a = read_stored_tables(write_candidate(dir.path() / "a.h5"));
  REQUIRE(a.size() == 33);
  CHECK(same_tables(a, a));
  CHECK(same_tables(dir.path() / "a.h5", write_candidate(dir.path() / "b.h5")));
  // The linear database's Cm0_trim_bias is 0 everywhere (simulator/linear_database.h).
  const auto bias = std::find_if(a.begin(), a.end(), [](const StoredTable& t) {
    return t.path == "/wing_body/Cm0_trim_bias";
  });
  REQUIRE(bias != a.end());
  const std::size_t at = static_cast<std::size_t>(bias - a.begin());
  REQUIRE(bias->table.values()[3] == 0.0);
  const auto changed = [&](const std::function<GriddedTable(const GriddedTable&)>& edit) {
    std::vector<StoredTable> b = a;
    b[at].table = edit(b[at].table);
    return b;
  };
  const auto with_value = [](const GriddedTable& t, double v) {
    std::vector<double> values = t.values();
    values[3] = v;
    return GriddedTable(t.name(), t.unit(), t.description(), t.grid().axes(), std::move(values));
  };
  CHECK_FALSE(same_tables(a, changed([&](const GriddedTable& t) {
                            return with_value(
                                t, std::nextafter(0.0, 1.0));  // one ulp (the smallest subnormal)
                          })));
  // 0.0 made -0.0: equal as numbers, not as bits.
  CHECK_FALSE(same_tables(a, changed([&](const GriddedTable& t) { return with_value(t, -0.0); })));
  CHECK_FALSE(same_tables(
      a, changed([](const GriddedTable& t) {
        std::vector<Axis> axes = t.grid().axes();
        axes[0].out_of_range =
            axes[0].out_of_range == OutOfRange::clamp ? OutOfRange::error : OutOfRange::clamp;
        return GriddedTable(t.name(), t.unit(), t.description(), std::move(axes), t.values());
      })));
  std::vector<StoredTable> renamed = a;
  renamed[at].path += "_other";
  CHECK_FALSE(same_tables(a, renamed));
  CHECK_FALSE(same_tables(a, std::span(a).first(32)));
  // Attributes beyond the table format (fitted ranges, release metadata) do not count.
  std::vector<StoredTable> annotated = a;
  annotated[at].attributes.push_back({"valid_range_0", std::vector<double>{0.0, 0.1}});
  CHECK(same_tables(a, annotated));
}

TEST_CASE("publish makes a registry folder only inside an existing folder") {
  const TempDir dir;
  const fs::path candidate = write_candidate(dir.path() / "candidate.h5");
  const Registry deep(dir.path() / "a" / "b" / "c");
  try {
    deep.publish(candidate, request("1.0.0"));
    FAIL("made a folder tree for a registry");
  } catch (const InputError& e) {
    CHECK(e.where().file == deep.folder().string());
    CHECK_THAT(e.problem(), Catch::Contains("neither does its parent"));
  }
  CHECK_FALSE(fs::exists(dir.path() / "a"));
  const Registry fresh(dir.path() / "new");
  CHECK_FALSE(fresh.exists());
  fresh.publish(candidate, request("1.0.0"));
  CHECK(fresh.exists());
  CHECK(fresh.list().size() == 1);
}

TEST_CASE("a registry folder that does not exist: resolve and verify refuse, naming it") {
  const TempDir dir;
  const Registry missing(dir.path() / "typo");
  CHECK(missing.list().empty());  // nothing published yet: what publish starts from
  for (const auto& call : std::vector<std::function<void()>>{
           [&] { missing.require_folder(); }, [&] { (void)missing.verify(); },
           [&] { (void)missing.resolve("1.0.0"); }}) {
    try {
      call();
      FAIL("a missing registry passed");
    } catch (const InputError& e) {
      CHECK(e.where().file == missing.folder().string());
      CHECK_THAT(e.problem(), Catch::Contains("no registry folder"));
    }
  }
  CHECK_FALSE(fs::exists(missing.folder()));
}

}  // namespace

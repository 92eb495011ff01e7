// The command-line contract (../shared/docs/cli-contract.md) on small files the test writes:
// exit codes, one-line errors naming file and line, --json purity, nothing left behind.
#include <catch2/catch.hpp>
#include "tests/temp_dir.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <utility>

#include "tests/run_command.h"

namespace fs = std::filesystem;
using tailsim::test::run_program;
using tailsim::test::run_tailsim;
using tailsim::test::sibling_program;

namespace {

using tailsim::test::TempDir;

// A valid 5-sample, 50 Hz maneuver with every required channel. V is in ft/s so the
// JSON ranges can be checked in the file's own unit.
std::string good_csv(const std::string& v_row3 = "250") {
  std::string s =
      "# aircraft: Test Otter\n"
      "# maneuver: m1\n"
      "t_s,V_ft/s,alpha_deg,beta_deg,p_deg/s,q_deg/s,r_deg/s,phi_deg,theta_deg,ax_g,ay_g,az_g,"
      "elevator_deg,aileron_deg,rudder_deg\n";
  const char* v[] = {"240", "241", nullptr, "243", "244"};
  for (int i = 0; i < 5; ++i) {
    s += std::to_string(0.02 * i).substr(0, 4) + "," + (v[i] ? v[i] : v_row3) +
         ",2,0,0,0,0,0,2,0,0,-1,-1,0,0\n";
  }
  return s;
}

bool single_line(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

}  // namespace

TEST_CASE("the version flag names the version and the git hash", "[cli]") {
  const auto r = run_tailsim("--version");
  CHECK(r.exit_code == 0);
  CHECK(std::regex_search(
      r.out, std::regex(R"(^tailsim \d+\.\d+\.\d+ \(([0-9a-f]+(-dirty)?|unknown)\)\n$)")));
}

TEST_CASE("the help flag works on the program and on each data command", "[cli]") {
  for (const char* args : {"--help", "data --help", "data info --help", "data convert --help"}) {
    INFO(args);
    const auto r = run_tailsim(args);
    CHECK(r.exit_code == 0);
    CHECK_FALSE(r.out.empty());
  }
}

TEST_CASE("every program answers --help and refuses unknown options", "[cli]") {
  for (const char* name : {"tailsim_generate_campaign", "tailsim_generate_section_data",
                           "tailsim_write_reference_totals"}) {
    INFO(name);
    const auto help = run_program(sibling_program(name), "--help");
    CHECK(help.exit_code == 0);
    CHECK(help.out.find(std::string("Usage: ") + name) != std::string::npos);
    CHECK(help.out.find("SYNTHETIC") != std::string::npos);  // says what it makes
    const auto bad = run_program(sibling_program(name), "--no-such-option x");
    CHECK(bad.exit_code == 2);
    CHECK(bad.err.find("--no-such-option") != std::string::npos);
  }
}

TEST_CASE("bad usage exits 2 with one line on stderr", "[cli]") {
  for (const char* args : {"", "no-such-command", "data info", "data info --no-such-flag x.csv"}) {
    INFO(args);
    const auto r = run_tailsim(args);
    CHECK(r.exit_code == 2);
    CHECK(single_line(r.err));
  }
}

TEST_CASE("a misspelt command or option is named, with the nearest known one", "[cli]") {
  const std::vector<std::pair<const char*, const char*>> cases{
      {"pipline x.toml", "unknown command 'pipline' for 'tailsim' (did you mean 'pipeline'?)"},
      {"db shwo 1.0.0", "unknown command 'shwo' for 'tailsim db' (did you mean 'show'?)"},
      {"estimate --modle lon x.csv",
       "unknown option '--modle' for 'tailsim estimate' (did you mean '--model'?)"},
      {"data info --jsn x.csv", "unknown option '--jsn' for 'tailsim data info' (did you mean"},
      {"frobnicate", "unknown command 'frobnicate' for 'tailsim' (see"},  // nothing near
  };
  for (const auto& [args, expected] : cases) {
    INFO(args);
    const auto r = run_tailsim(args);
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(expected) != std::string::npos);
    CHECK(single_line(r.err));
  }
  // With --json the same message is also the error document on stdout.
  const auto r = run_tailsim("estimate --modle lon x.csv --json");
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["error"]["kind"] == "bad_usage");
  CHECK(j["error"]["message"].get<std::string>().find("did you mean '--model'") !=
        std::string::npos);
}

TEST_CASE("data info --json reports samples, rate, duration and ranges in file units", "[cli]") {
  const TempDir dir;
  const auto f = dir.write("m1.csv", good_csv());
  const auto r = run_tailsim("data info --json '" + f.string() + "'");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);  // throws if stdout holds anything else
  REQUIRE(j["files"].size() == 1);
  const auto& m = j["files"][0];
  CHECK(m["path"] == f.string());
  CHECK(m["aircraft"] == "Test Otter");
  CHECK(m["maneuver"] == "m1");
  CHECK(m["samples"] == 5);
  // Times are written with 2 decimals, so 50 Hz and 0.08 s hold to the parse of "0.02".
  CHECK(m["rate_hz"].get<double>() == Approx(50.0).epsilon(1e-12));
  CHECK(m["duration_s"].get<double>() == Approx(0.08).epsilon(1e-12));
  bool saw_v = false;
  for (const auto& c : m["channels"]) {
    if (c["name"] == "V") {
      saw_v = true;
      CHECK(c["unit"] == "ft/s");
      // ft/s -> m/s -> ft/s is a multiply and a divide by 0.3048: a few ulps.
      CHECK(c["min"].get<double>() == Approx(240.0).epsilon(1e-14));
      CHECK(c["max"].get<double>() == Approx(250.0).epsilon(1e-14));
    }
  }
  CHECK(saw_v);
}

TEST_CASE("bad input exits 1 with one line naming the file and the line", "[cli]") {
  const TempDir dir;
  const auto f = dir.write("bad.csv", good_csv("fast"));  // a word where V should be
  for (const char* json : {"", " --json"}) {
    const auto r = run_tailsim(std::string("data info") + json + " '" + f.string() + "'");
    CHECK(r.exit_code == 1);
    if (*json == '\0') {
      CHECK(r.out.empty());
    } else {  // the contract's error document, on stdout, with the same location
      const auto doc = nlohmann::json::parse(r.out);
      CHECK(doc["error"]["file"] == f.string());
      CHECK(doc["error"]["line"] == 6);
      CHECK(doc["error"]["kind"] == "bad_input");
      CHECK(doc["error"]["exit_code"] == 1);
      CHECK(doc["error"]["message"].get<std::string>().find("bad.csv") != std::string::npos);
    }
    CHECK(single_line(r.err));
    CHECK(r.err.find(f.string()) != std::string::npos);
    CHECK(r.err.find(":6") != std::string::npos);  // 2 metadata lines + header + row 3
  }
}

TEST_CASE("a missing file is bad input (exit 1), named in the message", "[cli]") {
  const auto r = run_tailsim("data info /nonexistent/m.csv");
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("/nonexistent/m.csv") != std::string::npos);
}

TEST_CASE("data convert writes nothing when any input is bad", "[cli]") {
  const TempDir dir;
  const auto good = dir.write("good.csv", good_csv());
  const auto bad = dir.write("bad.csv", good_csv("nan"));
  const auto out = dir.path() / "campaign.h5";
  const auto r = run_tailsim("data convert '" + good.string() + "' '" + bad.string() + "' --out '" +
                             out.string() + "'");
  CHECK(r.exit_code == 1);
  CHECK_FALSE(fs::exists(out));
  // Only the two inputs remain: no temporary file either.
  CHECK(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}) == 2);
}

TEST_CASE("data convert round-trips through the campaign file", "[cli]") {
  const TempDir dir;
  const auto csv = dir.write("good.csv", good_csv());
  const auto out = dir.path() / "campaign.h5";
  const auto w = run_tailsim("data convert '" + csv.string() + "' --out '" + out.string() + "'");
  REQUIRE(w.exit_code == 0);
  REQUIRE(fs::exists(out));
  const auto a = nlohmann::json::parse(run_tailsim("data info --json '" + csv.string() + "'").out);
  const auto b = nlohmann::json::parse(run_tailsim("data info --json '" + out.string() + "'").out);
  const auto& ma = a["files"][0];
  const auto& mb = b["files"][0];
  CHECK(mb["maneuver"] == ma["maneuver"]);
  CHECK(mb["samples"] == ma["samples"]);
  CHECK(mb["rate_hz"] == ma["rate_hz"]);
  CHECK(mb["channels"] == ma["channels"]);  // same names, units and ranges, bit for bit
}

TEST_CASE("damaged HDF5 files the fuzzer found: one error line and exit 1, never a crash",
          "[cli][fuzz]") {
  // fuzz/regressions/: campaign and database files on which the HDF5 library itself
  // segfaults (caught by the trial read in a child, core/hdf5_probe.h), leaks while refusing
  // them (its shutdown at exit then printed "infinite loop closing library"), or crashed
  // tailsim reading a group the trial read could not list.
  const std::filesystem::path folder =
      std::filesystem::path(TAILSIM_SOURCE_DIR) / "fuzz/regressions";
  int files = 0;
  for (const auto& [target, command] :
       {std::pair<const char*, const char*>{"fuzz_campaign_h5", "data info '"},
        std::pair<const char*, const char*>{
            "fuzz_database_h5", "trim --kcas 100 --alt-ft 7000 --flap-deg 0 --ct 0.07 --db '"}}) {
    for (const auto& e : std::filesystem::directory_iterator(folder / target)) {
      const auto r = run_tailsim(command + e.path().string() + "'");
      INFO(e.path() << ": " << r.err);
      CHECK(r.exit_code == 1);
      CHECK(single_line(r.err));
      CHECK(r.err.find(e.path().string()) != std::string::npos);
      ++files;
    }
  }
  CHECK(files >= 7);
}

// Every writer on a full disk: the file-size limit of the process (RLIMIT_FSIZE, `ulimit -f`
// in the shell; SIGXFSZ is ignored by tailsim) makes each write fail as a full disk does.
// Each command must exit 1 with one line naming the file, leave neither the target nor a
// temporary behind, and not crash (a crash is exit code -1 or >= 128 here).
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "synthetic/reference_twin_otter.h"
#include "tests/candidate_database.h"
#include "tests/run_command.h"
#include "tests/synthetic_doublets.h"
#include "tests/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using tailsim::test::CommandResult;
using tailsim::test::run_tailsim;
using tailsim::test::slurp;
using tailsim::test::TempDir;

const fs::path kSource = TAILSIM_SOURCE_DIR;

// Built with append: GCC 12 warns (-Wrestrict, a false positive) on "'" + s + "'" at -O3.
std::string q(const fs::path& p) { return std::string("'").append(p.string()).append("'"); }

// Runs tailsim under a file-size limit of `blocks` 512-byte blocks (dash's ulimit unit).
CommandResult run_limited(const TempDir& dir, int blocks, const std::string& args) {
  const fs::path out = dir.path() / "limited.out", err = dir.path() / "limited.err";
  const std::string cmd = std::string("ulimit -f ")
                              .append(std::to_string(blocks))
                              .append("; exec '")
                              .append(TAILSIM_EXE)
                              .append("' ")
                              .append(args)
                              .append(" >")
                              .append(q(out))
                              .append(" 2>")
                              .append(q(err))
                              .append(" </dev/null");
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

// Names in `dir` other than the ones given (temporaries left behind show up here).
std::vector<std::string> extra_files(const fs::path& dir, const std::vector<std::string>& known) {
  std::vector<std::string> extra;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    if (std::find(known.begin(), known.end(), rel) == known.end()) extra.push_back(rel);
  }
  return extra;
}

void check_refused(const CommandResult& r, const fs::path& target) {
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(target.string()) != std::string::npos);
  CHECK(r.err.find("cannot write") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(target));
}

const char* kCase = R"(duration_s = 4.0
[trim]
kcas = 100.0
alt_ft = 7000.0
flap_deg = 0.0
ice = "clean"
weight_lb = 10000.0
gamma_deg = 0.0
[inputs]
elevator_deg = [[0.0, 0.0], [1.0, 0.0], [1.5, -2.0], [2.0, 2.0], [2.5, 0.0]]
)";

}  // namespace

TEST_CASE("sim --out and data convert on a full disk: exit 1, nothing left", "[cli][disk]") {
  const TempDir dir;
  const fs::path db = tailsim::test::write_candidate(dir.path() / "db.h5");
  const fs::path sim_case = dir.write("case.toml", kCase);
  const fs::path csv = dir.path() / "record.csv";
  REQUIRE(
      run_tailsim("sim --db " + q(db) + " --case " + q(sim_case) + " --out " + q(csv)).exit_code ==
      0);
  const std::vector<std::string> known = {"db.h5", "case.toml", "record.csv"};

  const fs::path h5 = dir.path() / "record.h5";
  check_refused(
      run_limited(dir, 4, "sim --db " + q(db) + " --case " + q(sim_case) + " --out " + q(h5)), h5);
  CHECK(extra_files(dir.path(), known).empty());

  const fs::path campaign = dir.path() / "campaign.h5";
  check_refused(run_limited(dir, 4, "data convert " + q(csv) + " --out " + q(campaign)), campaign);
  CHECK(extra_files(dir.path(), known).empty());

  const fs::path corrected = dir.path() / "corrected.h5";
  const fs::path flown = kSource / "data/campaign/f00_ct000_clean_lon_e3211_105kt.csv";
  check_refused(run_limited(dir, 4, "check " + q(flown) + " --corrected " + q(corrected)),
                corrected);
  // A record whose reconstruction fails writes nothing either, and says which file it was.
  const auto unconverged = run_tailsim("check " + q(csv) + " --corrected " + q(corrected));
  CHECK(unconverged.exit_code == 3);
  CHECK(unconverged.err.find(csv.string()) != std::string::npos);
  CHECK_FALSE(fs::exists(corrected));
  CHECK(extra_files(dir.path(), known).empty());

  // With room enough the same writes succeed (the limit, not the command, made them fail).
  CHECK(run_limited(dir, 1 << 20, "data convert " + q(csv) + " --out " + q(campaign)).exit_code ==
        0);
}

TEST_CASE("build and db publish on a full disk: exit 1, registry unchanged", "[cli][disk]") {
  const TempDir dir;
  const fs::path out = dir.path() / "candidate.h5";
  check_refused(
      run_limited(dir, 8,
                  "build " + q(kSource / "data/campaigns/twin_otter.toml") + " --out " + q(out)),
      out);
  CHECK(extra_files(dir.path(), {}).empty());

  const fs::path db = tailsim::test::write_candidate(dir.path() / "db.h5");
  const fs::path registry = dir.path() / "registry";
  const auto r = run_limited(
      dir, 8, "db publish --unaccepted " + q(db) + " --version 1.0.0 --registry " + q(registry));
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("cannot write") != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  // Nothing published: the version is not listed and no database file remains.
  CHECK(run_tailsim("db list --registry " + q(registry)).out.find("1.0.0") == std::string::npos);
  for (const auto& e : fs::recursive_directory_iterator(dir.path()))
    CHECK(e.path().extension() != ".tmp");
}

TEST_CASE("tune --out on a full disk: exit 1, nothing left", "[cli][disk][tune]") {
  const TempDir dir;
  const tailsim::AeroDatabase ref = tailsim::synthetic::reference_twin_otter();
  std::mt19937_64 rng(3);
  const auto spec = tailsim::test::doublet_campaign(1, 5.0).front();
  const fs::path record = dir.path() / "doublet.csv";
  tailsim::test::write_maneuver_csv(record.string(),
                                    tailsim::test::synthetic_doublet(ref, spec, {}, rng));
  const fs::path out = dir.path() / "tuned.h5";
  const std::string args =
      "tune --db reference --params Cmq_wb --maneuvers " + q(record) + " --out " + q(out);
  // tune reports its iterations on stderr first; the error is its one last line.
  const CommandResult r = run_limited(dir, 8, args);
  INFO(r.err);
  CHECK(r.exit_code == 1);
  const std::string last = r.err.substr(r.err.rfind('\n', r.err.size() - 2) + 1);
  CHECK(last.starts_with("tailsim: error: " + out.string() + ": cannot write"));
  CHECK(r.err.find("error") == r.err.rfind("error"));
  CHECK_FALSE(fs::exists(out));
  CHECK(extra_files(dir.path(), {"doublet.csv"}).empty());
  // With room enough the same run writes its candidate.
  CHECK(run_limited(dir, 1 << 20, args).exit_code == 0);
  CHECK(fs::exists(out));
}

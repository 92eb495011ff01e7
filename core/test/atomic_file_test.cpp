#include "core/atomic_file.h"
#include "tests/temp_dir.h"

#include <unistd.h>
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using tailsim::InputError;
using tailsim::Publish;
using tailsim::write_file_atomically;

namespace {

using tailsim::test::TempDir;

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string get(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("atomic_file: replace publishes new and existing targets", "[atomic_file]") {
  const TempDir dir;
  const fs::path target = dir.path() / "out.txt";
  fs::path seen;
  write_file_atomically(target, Publish::replace, [&](const fs::path& temp) {
    seen = temp;
    CHECK(fs::exists(temp));                  // reserved before the writer runs
    CHECK(temp.parent_path() == dir.path());  // same folder, so rename is atomic
    CHECK_FALSE(fs::exists(target));
    put(temp, "first");
  });
  CHECK(get(target) == "first");
  CHECK_FALSE(fs::exists(seen));
  write_file_atomically(target, Publish::replace,
                        [&](const fs::path& temp) { put(temp, "second"); });
  CHECK(get(target) == "second");
  CHECK(dir.entries() == std::vector<fs::path>{"out.txt"});
}

TEST_CASE("atomic_file: a throwing writer leaves no temporary and no target", "[atomic_file]") {
  const TempDir dir;
  const fs::path target = dir.path() / "out.h5";
  for (const Publish mode : {Publish::replace, Publish::no_clobber}) {
    CHECK_THROWS_WITH(write_file_atomically(target, mode,
                                            [&](const fs::path& temp) {
                                              put(temp, "partial");
                                              throw std::runtime_error("disk on fire");
                                            }),
                      "disk on fire");
    CHECK(dir.entries().empty());
  }
  // An existing target is untouched by a failed replace.
  put(target, "precious");
  CHECK_THROWS_AS(write_file_atomically(target, Publish::replace,
                                        [&](const fs::path&) { throw std::runtime_error("x"); }),
                  std::runtime_error);
  CHECK(get(target) == "precious");
  CHECK(dir.entries() == std::vector<fs::path>{"out.h5"});
}

TEST_CASE("atomic_file: no_clobber refuses an existing target", "[atomic_file]") {
  const TempDir dir;
  const fs::path target = dir.path() / "release.h5";
  write_file_atomically(target, Publish::no_clobber,
                        [&](const fs::path& temp) { put(temp, "v1"); });
  CHECK(get(target) == "v1");
  bool called = false;
  CHECK_THROWS_WITH(write_file_atomically(target, Publish::no_clobber,
                                          [&](const fs::path& temp) {
                                            called = true;
                                            put(temp, "v2");
                                          }),
                    Contains("release.h5") && Contains("already exists"));
  CHECK_FALSE(called);  // refused before the work is done
  CHECK(get(target) == "v1");
  CHECK(dir.entries() == std::vector<fs::path>{"release.h5"});
}

TEST_CASE("atomic_file: no_clobber loses cleanly to a concurrent publisher", "[atomic_file]") {
  const TempDir dir;
  const fs::path target = dir.path() / "release.h5";
  // The other publisher's file appears while this one is still writing.
  CHECK_THROWS_AS(write_file_atomically(target, Publish::no_clobber,
                                        [&](const fs::path& temp) {
                                          put(temp, "mine");
                                          put(target, "theirs");
                                        }),
                  InputError);
  CHECK(get(target) == "theirs");
  CHECK(dir.entries() == std::vector<fs::path>{"release.h5"});
}

TEST_CASE("atomic_file: a missing output folder is an InputError naming it", "[atomic_file]") {
  const TempDir dir;
  const fs::path target = dir.path() / "no_such_folder" / "out.h5";
  CHECK_THROWS_WITH(write_file_atomically(target, Publish::replace, [](const fs::path&) {}),
                    Contains("no_such_folder") && Contains("writable"));
  CHECK(dir.entries().empty());
}

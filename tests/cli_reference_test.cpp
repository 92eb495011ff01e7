// docs/cli.md, the command-line reference, against the program itself: every command and
// subcommand that `--help` lists has a section "### `tailsim <command>`", and every option
// its `--help` shows is named in that section. A new option without documentation fails
// here, so the reference cannot fall behind the program. The README names every command.
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tests/run_command.h"

namespace fs = std::filesystem;
using tailsim::test::run_tailsim;
using tailsim::test::slurp;

namespace {

const fs::path kSource = TAILSIM_SOURCE_DIR;

// The names listed under "Subcommands:" in a help text.
std::vector<std::string> subcommands(const std::string& help) {
  std::vector<std::string> out;
  const auto at = help.find("Subcommands:");
  if (at == std::string::npos) return out;
  const std::regex line(R"(\n  ([a-z]+) )");
  for (auto it = std::sregex_iterator(help.begin() + static_cast<long>(at), help.end(), line);
       it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1].str());
  return out;
}

// The long options of a help text, but --help.
std::set<std::string> options(const std::string& help) {
  std::set<std::string> out;
  const std::regex option(R"((?:^|\n)\s+(?:-[a-z],)?(--[a-z0-9-]+))");
  for (auto it = std::sregex_iterator(help.begin(), help.end(), option);
       it != std::sregex_iterator(); ++it)
    if ((*it)[1].str() != "--help") out.insert((*it)[1].str());
  return out;
}

// The text of docs/cli.md from the heading of `command` to the next heading of any level.
std::string section(const std::string& doc, const std::string& command) {
  const std::string heading = "### `tailsim " + command + "`";
  const auto at = doc.find(heading + "\n");
  if (at == std::string::npos) return {};
  const auto end = doc.find("\n#", at + heading.size());
  return doc.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

void walk(const std::string& command, std::vector<std::string>& all) {
  const auto help = run_tailsim(command + " --help");
  REQUIRE(help.exit_code == 0);
  const auto subs = subcommands(help.out);
  if (!command.empty()) all.push_back(command);
  for (const auto& s : subs) walk(command.empty() ? s : command + " " + s, all);
}

}  // namespace

TEST_CASE("docs/cli.md has a section for every command naming every option", "[cli]") {
  const std::string doc = slurp(kSource / "docs" / "cli.md");
  REQUIRE_FALSE(doc.empty());
  std::vector<std::string> commands;
  walk("", commands);
  CHECK(commands.size() > 20);
  for (const auto& command : commands) {
    INFO("tailsim " << command);
    const std::string text = section(doc, command);
    CHECK_FALSE(text.empty());
    if (text.empty()) continue;
    for (const auto& option : options(run_tailsim(command + " --help").out)) {
      INFO(option);
      CHECK(std::regex_search(text, std::regex(option + "(?![a-z0-9-])")));
    }
  }
}

TEST_CASE("the README names every top-level command and links the reference", "[cli]") {
  const std::string readme = slurp(kSource / "README.md");
  CHECK(readme.find("docs/cli.md") != std::string::npos);
  CHECK(readme.find("docs/guide.md") != std::string::npos);
  for (const auto& c : subcommands(run_tailsim("--help").out)) {
    INFO(c);
    CHECK(readme.find("tailsim " + c) != std::string::npos);
  }
}

#pragma once
// Test helper: runs the tailsim executable with arguments through the shell and captures
// its exit code, stdout and stderr (via temporary files, so nothing is lost to pipes).

#include <sys/wait.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tailsim::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs `program <args>`; `args` is passed to /bin/sh as written (quote paths yourself).
inline CommandResult run_program(const std::filesystem::path& program, const std::string& args) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("tailsim_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / "stdout", err = dir / "stderr";
  const std::string cmd = std::string("'").append(program.string()).append("' ") + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove_all(dir);
  return r;
}

/// Runs `TAILSIM_EXE <args>`.
inline CommandResult run_tailsim(const std::string& args) { return run_program(TAILSIM_EXE, args); }

/// The path of another program built beside tailsim (the synthetic-data tools).
inline std::filesystem::path sibling_program(const char* name) {
  return std::filesystem::path(TAILSIM_EXE).parent_path() / name;
}

}  // namespace tailsim::test

#pragma once
// The synthetic-data tools' command-line parsing: CLI11, with the exit codes of tailsim
// itself (0 after --help, 2 for bad usage; CLI11's own codes differ per error).
#include <CLI/CLI.hpp>
#include <optional>

namespace tailsim::synthetic {

/// Parses; returns the exit code when the program should stop now (help or bad usage,
/// with CLI11's message printed), nothing when it should go on.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return std::nullopt;
}

}  // namespace tailsim::synthetic

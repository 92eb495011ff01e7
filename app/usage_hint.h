#pragma once
/// What went wrong on a command line CLI11 refused, said in the user's terms: the first
/// word that is not a command of its parent ("unknown command 'pipline' (did you mean
/// 'pipeline'?)") or the first --option the command does not have, with the nearest known
/// name (core/nearest_name.h). Empty when the arguments name only known commands and
/// options (the refusal was then about values or counts, which CLI11 says well).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace tailsim::cli {

/// `args` are the arguments after the program name.
std::string usage_hint(const CLI::App& app, const std::vector<std::string>& args);

}  // namespace tailsim::cli

#pragma once
/// How the command line reports an error that ends a command: one line on stderr always,
/// and with --json also one JSON document on stdout, {"error": {...}}, so scripts that
/// parse the output get the failure in the same channel (../shared/docs/cli-contract.md).
/// Fields: "message" (the whole line), "kind" (bad_input, bad_usage, numerical, internal),
/// "exit_code", and where known "file", "line", "column", "key" (channel, dataset or key),
/// "sample", "fix"; absent fields are omitted.

#include <exception>

#include "app/exit_code.h"

namespace tailsim::cli {

/// Prints the error for the exception being handled and returns its exit code.
ExitCode report_error(const std::exception& e, bool json);

}  // namespace tailsim::cli

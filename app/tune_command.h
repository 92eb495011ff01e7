#pragma once
/// `tailsim tune --db DB --maneuvers FILE... --params LIST [--out FILE.h5] [--json]`:
/// output-error tuning of database tables with the full nonlinear simulator
/// (tuning_model.h), writing the tuned candidate with a /provenance group (what changed,
/// from which maneuvers, with which bounds; docs/output-error.md "Tuning a database").
/// JSON (cli-contract.md): {"params": {"<name>": {"initial", "value", "crb"}},
/// "cost_initial", "cost_final", "iterations", "db_out"} plus "status", "relaxations",
/// "outputs" and each parameter's "stderr_corrected".

#include <CLI/CLI.hpp>

namespace tailsim::cli {

void add_tune_command(CLI::App& app, int& result);

}  // namespace tailsim::cli

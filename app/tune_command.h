#pragma once
/// `tailsim tune --db DB --maneuvers FILE... --params LIST [--out FILE.h5] [--json]`:
/// output-error tuning of database tables with the full nonlinear simulator
/// (tuning_model.h), writing the tuned candidate with a /provenance group (what changed,
/// from which maneuvers, with which bounds; docs/output-error.md "Tuning a database").
/// JSON (cli-contract.md): {"params": {"<name>": {"initial", "value", "crb"}},
/// "cost_initial", "cost_final", "iterations", "db_out"} plus "status", "relaxations",
/// "outputs" and each parameter's "stderr_corrected".

#include <CLI/CLI.hpp>

#include "estimation/output_error.h"

namespace tailsim::cli {

/// The output-error options of `tailsim tune`: an inner solve stops at an accepted step that
/// lowers the R-normalised cost by less than 0.01 (OeOptions::cost_tolerance: J's roughness
/// at table breakpoints), at a relative cost change of 1e-9 or a relative step of 1e-8,
/// whichever comes first. The estimator's defaults (1e-12, 1e-10, no cost tolerance) serve
/// the linear SIDPAC-comparison models. Effect on the estimates and the time:
/// bench/tuning_bench.cpp and docs/output-error.md.
estimation::OeOptions tuning_options(unsigned threads);

void add_tune_command(CLI::App& app, int& result);

}  // namespace tailsim::cli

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

/// The output-error options of `tailsim tune`: the inner solve stops at a relative cost
/// change of 1e-9 and a relative step of 1e-8 (the estimator's defaults, 1e-12 and 1e-10,
/// serve the linear SIDPAC-comparison models). At the optimum the cost is about
/// outputs x samples / 2 and a cost change dJ moves a parameter by about sqrt(2 dJ) bounds,
/// so this leaves the estimates within ~0.02 Cramér–Rao bound of the fully converged ones
/// (measured < 0.01 on 100 maneuvers, bench/tuning_bench.cpp) in a third of the iterations.
estimation::OeOptions tuning_options(unsigned threads);

void add_tune_command(CLI::App& app, int& result);

}  // namespace tailsim::cli

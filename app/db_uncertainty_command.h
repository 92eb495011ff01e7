#pragma once
/// `tailsim db uncertainty CANDIDATE.h5 (--model FILE.toml | --default)`: records an
/// uncertainty model in a candidate database (group /uncertainty, docs/risk.md "Storing a
/// model"), so that `db publish` releases it with the tables and `tailsim risk --db
/// VERSION` uses it. `db uncertainty show SPEC` prints the model a database records.

namespace CLI {
class App;
}

namespace tailsim::cli {

/// Adds `uncertainty` to the `db` group; its run stores the exit code in `result`.
void add_db_uncertainty_command(CLI::App& db, int& result);

}  // namespace tailsim::cli

#pragma once
/// `tailsim risk`: Monte Carlo of the database's uncertainty through a pushover battery
/// (docs/risk.md): probability of tail stall, hinge break, lightening and divergence per
/// battery point, with intervals and drivers. Threads, and MPI ranks under mpirun.

namespace CLI {
class App;
}

namespace tailsim::cli {

void add_risk_command(CLI::App& app, int& result);

}  // namespace tailsim::cli

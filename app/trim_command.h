#pragma once
/// `tailsim trim --db DB --kcas V --alt-ft H --flap-deg F [--ct C | --gamma-deg G]
/// [--ice clean|iced] [--weight-lb W] [--bank-deg B | --pitch-rate-deg-s Q] [--json]`:
/// trim the full nonlinear model (simulator/trim.h; ../shared/docs/cli-contract.md). Exit 1
/// when no trim exists, with the reason on stderr (and in the JSON "message").
/// The trim options and their translation are shared with `tailsim linear`.

#include <string>

#include "app/aircraft_option.h"
#include "simulator/aircraft_model.h"
#include "simulator/trim.h"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace tailsim::cli {

/// The trim point as the command line gives it (edge units: kt, ft, deg, lbf).
struct TrimPointOptions {
  std::string db;
  std::string registry = "tables";  ///< for a --db given as a version X.Y.Z
  double kcas = 0.0;
  double alt_ft = 0.0;
  double flap_deg = 0.0;
  double ct = 0.0;
  double gamma_deg = 0.0;
  std::string ice = "clean";
  AircraftOptions aircraft;  ///< --aircraft, --weight-lb
  double bank_deg = 0.0;
  double pitch_rate_deg_s = 0.0;
  bool json = false;
  CLI::Option* ct_option = nullptr;  ///< set when --ct was given (CT fixed, gamma free)
};

/// Adds --db --kcas --alt-ft --flap-deg --ct --ice --aircraft --weight-lb --json; with `full` also
/// --gamma-deg, --bank-deg and --pitch-rate-deg-s.
void add_trim_point_options(CLI::App& cmd, TrimPointOptions& o, bool full);

/// Throws InputError for an option value outside the model (e.g. a weight not positive).
simulator::AircraftSetup aircraft_setup(const TrimPointOptions& o, const AeroDatabase& db);
simulator::TrimRequest trim_request(const TrimPointOptions& o);

/// Adds the `trim` subcommand to `app`; it stores its exit code in `result` when it runs.
void add_trim_command(CLI::App& app, int& result);

}  // namespace tailsim::cli

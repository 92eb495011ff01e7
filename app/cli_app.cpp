#include "app/cli_app.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>

#include "app/build_command.h"
#include "app/check_command.h"
#include "app/data_commands.h"
#include "app/db_commands.h"
#include "app/estimate_command.h"
#include "app/exit_code.h"
#include "app/linear_command.h"
#include "app/pipeline_command.h"
#include "app/pushover_command.h"
#include "app/replay_command.h"
#include "app/sim_command.h"
#include "app/trim_command.h"
#include "app/tune_command.h"
#include "app/vn_command.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "tailsim_version.h"

namespace tailsim::cli {

int run(int argc, char** argv) {
  CLI::App app{"tailsim: flight-test data to a validated, versioned aerodynamic database"};
  app.set_version_flag("--version", std::string("tailsim ") + TAILSIM_VERSION_STRING + " (" +
                                        TAILSIM_GIT_HASH + ")");
  app.require_subcommand(1);

  // Each subcommand stores what its run returns; parsing only wires options.
  int result = kSuccess;
  add_data_commands(app, result);
  add_check_command(app, result);
  add_estimate_command(app, result);
  add_build_command(app, result);
  add_pipeline_command(app, result);
  add_trim_command(app, result);
  add_linear_command(app, result);
  add_vn_command(app, result);
  add_sim_command(app, result);
  add_pushover_command(app, result);
  add_replay_command(app, result);
  add_tune_command(app, result);
  add_db_commands(app, result);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "tailsim: %s (see 'tailsim --help' or '<command> --help')\n", e.what());
    return kBadUsage;
  } catch (const InputError& e) {
    std::fprintf(stderr, "tailsim: error: %s\n", e.what());
    return kBadInput;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "tailsim: numerical failure (%s): %s\n",
                 std::string(to_string(e.failure())).c_str(), e.what());
    return kNumericalFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr,
                 "tailsim: internal error (a bug in tailsim, not in your input; please report "
                 "it with the command line): %s\n",
                 e.what());
    return kInternalError;
  }
  return result;
}

}  // namespace tailsim::cli

#include "app/cli_app.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "app/accept_command.h"
#include "app/build_command.h"
#include "app/check_command.h"
#include "app/data_commands.h"
#include "app/db_commands.h"
#include "app/error_report.h"
#include "app/estimate_command.h"
#include "app/exit_code.h"
#include "app/linear_command.h"
#include "app/pipeline_command.h"
#include "app/pushover_command.h"
#include "app/replay_command.h"
#include "app/risk_command.h"
#include "app/sim_command.h"
#include "app/trim_command.h"
#include "app/tune_command.h"
#include "app/usage_hint.h"
#include "app/vn_command.h"
#include "core/hdf5_file.h"
#include "tailsim_version.h"

namespace tailsim::cli {

int run(int argc, char** argv) {
  CLI::App app{"tailsim: flight-test data to a validated, versioned aerodynamic database"};
  app.set_version_flag("--version", std::string("tailsim ") + TAILSIM_VERSION_STRING + " (" +
                                        TAILSIM_GIT_HASH + ")");
  app.name("tailsim");  // the usage lines say "tailsim", not the path it was started by
  app.require_subcommand(1);

  // Each subcommand stores what its run returns; parsing only wires options.
  int result = kSuccess;
  add_data_commands(app, result);
  add_check_command(app, result);
  add_estimate_command(app, result);
  add_build_command(app, result);
  add_pipeline_command(app, result);
  add_accept_command(app, result);
  add_trim_command(app, result);
  add_linear_command(app, result);
  add_vn_command(app, result);
  add_sim_command(app, result);
  add_pushover_command(app, result);
  add_risk_command(app, result);
  add_replay_command(app, result);
  add_tune_command(app, result);
  add_db_commands(app, result);

  // A write past a file-size limit (ulimit -f) fails with EFBIG and is reported like a
  // full disk, instead of the default SIGXFSZ killing the process mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  hdf5::disable_library_close_at_exit();
  const bool json = std::any_of(argv + 1, argv + argc,
                                [](const char* a) { return std::string_view(a) == "--json"; });
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 says "A subcommand is required" for a misspelt command: name the word instead.
    const std::string hint = usage_hint(app, std::vector<std::string>(argv + 1, argv + argc));
    const std::string message = hint.empty() ? std::string(e.what()) : hint;
    std::fprintf(stderr, "tailsim: %s (see 'tailsim --help' or '<command> --help')\n",
                 message.c_str());
    if (json)
      std::fprintf(
          stdout, "%s\n",
          nlohmann::json{{"error", {{"message", message}, {"kind", "bad_usage"}, {"exit_code", 2}}}}
              .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
              .c_str());
    return kBadUsage;
  } catch (const std::exception& e) {
    return report_error(e, json);
  }
  return result;
}

}  // namespace tailsim::cli

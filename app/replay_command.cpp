#include "app/replay_command.h"
#include "app/aircraft_option.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/db_commands.h"
#include "app/envelope_warnings.h"
#include "app/exit_code.h"
#include "app/replay_json.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "flight_data/read_maneuver.h"
#include "simulator/replay.h"
#include "workflows/channel_display.h"
#include "workflows/database_source.h"
#include "workflows/envelope_check.h"
#include "workflows/maneuver_replay.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;

struct ReplayOptions {
  std::string db;
  AircraftOptions aircraft;  ///< --aircraft: for records without mass properties
  std::string registry = "tables";
  std::vector<std::string> files;
  bool trim_start = false;
  double start_window = 0.0;  ///< s; 0: the measured first sample
  bool json = false;
};

}  // namespace

void add_replay_command(CLI::App& app, int& result) {
  auto o = std::make_shared<ReplayOptions>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Replay maneuvers through the model with their measured surfaces; fit metrics per channel");
  add_database_options(*cmd, o->db, o->registry, "Aerodynamic database");
  cmd->add_option("FILE", o->files, "CSV, SIDPAC .mat or tailsim campaign .h5 files")->required();
  cmd->add_flag("--trim-start", o->trim_start,
                "Start from a trim at the measured initial airspeed, altitude and flight-path "
                "angle (surfaces as increments) instead of the measured state");
  cmd->add_option("--start-window", o->start_window,
                  "Start from the initial state and trim biases estimated over the first SECONDS "
                  "at most, before the first input (docs/pipeline.md \"How a replay starts\")")
      ->check(CLI::Range(0.3, 60.0))
      ->excludes("--trim-start");
  add_aircraft_options(*cmd, o->aircraft, false);
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, &result] {
    const AeroDatabase db = workflows::load_database(o->db, o->registry);
    const aircraft::AircraftDefinition aircraft = command_aircraft(o->aircraft, db);
    workflows::ReplayStart start;
    if (o->start_window > 0.0)
      start.window = workflows::StartWindowOptions{.max_duration = o->start_window};
    Json maneuvers = Json::array();
    workflows::QueriedRanges queried;  // over every replay, checked at the end
    for (const std::string& file : o->files) {
      for (const flight_data::Maneuver& m : flight_data::read_maneuvers(file)) {
        simulator::SimulationHistory<double> h;
        std::optional<workflows::StartWindow> window;
        try {
          workflows::ManeuverReplay r = workflows::replay_record(
              m, db, start, o->aircraft.file.empty() ? nullptr : &aircraft);
          r.record.start_from_trim = o->trim_start;
          window = r.start;
          h = workflows::run_replay(db, r);
          queried.add_run(h, r.setup.flap, r.setup.ice, db.wing());
          for (const double ct : r.record.thrust_coefficient)
            queried.add("thrust_coefficient", ct, r.setup.ice);
        } catch (const InputError& e) {
          throw e.in_file(file);
        } catch (const NumericalError& e) {
          throw NumericalError(e.failure(), file,
                               "the replay left the model's range: " + std::string(e.what()),
                               "check the maneuver's initial state and the database's ranges");
        }
        const std::vector<workflows::ChannelFit> fits = workflows::replay_fit(m, h);
        if (o->json) {
          Json channels = Json::object();
          for (const workflows::ChannelFit& f : fits) channels[f.channel] = fit_json(f.fit);
          Json entry = {{"path", file},
                        {"maneuver", m.metadata().maneuver_id},
                        {"samples", h.time.size()},
                        {"channels", channels}};
          if (window) entry["start_window"] = start_window_json(*window);
          maneuvers.push_back(std::move(entry));
        } else {
          fmt::print("{} (maneuver {}): {} samples\n", file, m.metadata().maneuver_id,
                     h.time.size());
          if (window)
            fmt::print(
                "  start window {:.2f} s ({} samples): trim biases CX {:+.5f} CY {:+.5f} "
                "CZ {:+.5f} Cl {:+.6f} Cm {:+.6f} Cn {:+.6f}\n",
                window->duration, window->samples, window->bias.cx, window->bias.cy,
                window->bias.cz, window->bias.cl, window->bias.cm, window->bias.cn);
          fmt::print("  {:<8} {:<6} {:>10} {:>9} {:>9} {:>11} {:>9}\n", "channel", "unit", "rms",
                     "theil_u", "corr", "peak error", "at (s)");
          for (const workflows::ChannelFit& f : fits) {
            const auto [k, unit] = workflows::display_unit(f.channel);
            fmt::print("  {:<8} {:<6} {:>10.4g} {:>9.4f} {:>9.4f} {:>11.4g} {:>9.3f}\n", f.channel,
                       std::string(unit), f.fit.rms * k, f.fit.theil_u, f.fit.correlation,
                       f.fit.peak_error * k, f.fit.peak_error_time);
          }
        }
      }
    }
    if (o->json) std::puts(Json{{"maneuvers", maneuvers}}.dump(2).c_str());
    warn_outside_envelope(db, queried);
    result = kSuccess;
  });
}

}  // namespace tailsim::cli

// replay_published REGISTRY VERSION MANEUVER_FILE...
// Reads a published database version from a registry (its SHA-256 checked against the
// index), replays each maneuver of the files through the nonlinear simulator with it, and
// prints Theil's U per replayed channel: the core of `tailsim replay`, from the library.
// Exit 0 on success, 1 with the message on bad input.

#include <cstdio>
#include <exception>
#include <string>

#include "core/aero_database.h"
#include "core/input_error.h"
#include "database_builder/registry.h"
#include "flight_data/read_maneuver.h"
#include "workflows/maneuver_replay.h"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: replay_published REGISTRY VERSION MANEUVER_FILE...\n");
    return 2;
  }
  using namespace tailsim;
  try {
    const database_builder::Registry registry(argv[1]);
    const AeroDatabase db = read_aero_database(registry.resolve(argv[2]));
    std::printf("%s %s: %s\n", argv[1], argv[2], db.identity().name.c_str());
    for (int i = 3; i < argc; ++i) {
      for (const flight_data::Maneuver& m : flight_data::read_maneuvers(argv[i])) {
        const workflows::ManeuverReplay replay = workflows::replay_record(m, db);
        const auto history = workflows::run_replay(db, replay);
        std::printf("%s (%zu samples)\n", m.metadata().maneuver_id.c_str(), history.time.size());
        for (const workflows::ChannelFit& f : workflows::replay_fit(m, history))
          std::printf("  %-8s theil_u %.4f\n", f.channel.c_str(), f.fit.theil_u);
      }
    }
  } catch (const tailsim::InputError& e) {
    std::fprintf(stderr, "replay_published: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "replay_published: internal error: %s\n", e.what());
    return 4;
  }
  return 0;
}

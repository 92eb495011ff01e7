#include "simulator/replay.h"

#include <string>
#include <utility>

#include "core/input_error.h"
#include "simulator/trim.h"

namespace tailsim::simulator {
namespace {

void check_length(const std::vector<double>& v, std::size_t n, const char* name) {
  if (v.size() == n) return;
  InputLocation where;
  where.channel = name;
  throw InputError(where,
                   std::string("the history has ")
                       .append(std::to_string(v.size()))
                       .append(" samples, the time base ")
                       .append(std::to_string(n)),
                   "give every replayed channel on the record's time base");
}

}  // namespace

ReplaySetup make_replay(const AeroDatabase& db, const AircraftSetup& setup,
                        const ReplayRecord& record) {
  const std::size_t n = record.time.size();
  if (n < 2) throw InputError({}, "a replay needs at least 2 samples", "give a longer record");
  check_length(record.elevator, n, "elevator");
  check_length(record.aileron, n, "aileron");
  check_length(record.rudder, n, "rudder");
  const bool measured_ct = !record.thrust_coefficient.empty();
  if (measured_ct) check_length(record.thrust_coefficient, n, "thrust_coefficient");

  RigidBodyState<double> body = record.initial;
  double trim_ct = 0.0, trim_elevator = 0.0;
  const bool trimmed = record.start_from_trim || !measured_ct;
  if (trimmed) {
    namespace rb = rigid_body;
    const double gamma = flight_path_angle(record.initial);
    const StraightTrim trim =
        trim_straight(db, setup, airspeed(record.initial), record.initial[rb::kAltitude], gamma);
    if (!trim.converged)
      throw InputError({}, std::string("replay trim: ").append(trim.status),
                       "check the initial airspeed and altitude or give CT");
    trim_ct = trim.thrust_coefficient;
    trim_elevator = trim.elevator;
    if (record.start_from_trim) {
      body = trim.body;
      body[rb::kPsi] = record.initial[rb::kPsi];
      body[rb::kNorth] = record.initial[rb::kNorth];
      body[rb::kEast] = record.initial[rb::kEast];
    }
  }
  // From a trim, the surfaces act as increments on the trim's (elevator, 0, 0, CT).
  std::vector<double> elevator = record.elevator, aileron = record.aileron, rudder = record.rudder,
                      ct = record.thrust_coefficient;
  std::vector<double> ct_time = record.time;
  if (!measured_ct) ct = {trim_ct}, ct_time = {record.time[0]};
  if (record.start_from_trim) {
    const auto shift = [](std::vector<double>& v, double to) {
      const double from = v[0];
      for (double& x : v) x = x - from + to;
    };
    shift(elevator, trim_elevator);
    shift(aileron, 0.0);
    shift(rudder, 0.0);
    shift(ct, trim_ct);
  }
  AircraftInputs inputs{PitchInputMode::elevator,
                        time_table("elevator", "rad", record.time, elevator),
                        time_table("aileron", "rad", record.time, aileron),
                        time_table("rudder", "rad", record.time, rudder),
                        time_table("thrust_coefficient", "1", ct_time, ct)};
  AircraftModel model(db, setup, std::move(inputs));
  const AircraftState<double> x0 = model.steady_state(body, elevator[0], record.time[0]);
  return ReplaySetup{std::move(model), x0, trim_ct, trimmed};
}

SimulationHistory<double> replay(const AeroDatabase& db, const AircraftSetup& setup,
                                 const ReplayRecord& record) {
  const ReplaySetup r = make_replay(db, setup, record);
  return simulate(r.model, r.initial, std::span<const double>(record.time));
}

std::optional<OutputChannel> output_channel(std::string_view name) {
  for (int i = 0; i < kOutputChannelCount; ++i) {
    const auto c = static_cast<OutputChannel>(i);
    if (output_name(c) == name) return c;
  }
  return std::nullopt;
}

}  // namespace tailsim::simulator

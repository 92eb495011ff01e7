#include "workflows/fit_change.h"

#include <algorithm>
#include <exception>

namespace tailsim::workflows {
namespace {

// A replay's simulated history and fits, or nothing when it could not run to the end.
struct Replayed {
  simulator::SimulationHistory<double> history;
  std::vector<ChannelFit> fits;
};

std::optional<Replayed> replayed(const AeroDatabase& db, const flight_data::Maneuver& m,
                                 const ReplayStart& start) {
  try {
    const ManeuverReplay r = replay_record(m, db, start);
    auto history = run_replay(db, r);
    auto fits = replay_fit(m, history);
    return Replayed{std::move(history), std::move(fits)};
  } catch (const std::out_of_range&) {
    return std::nullopt;
  }
}

std::optional<simulator::FitMetrics> fit_of(const std::optional<Replayed>& r,
                                            const std::string& channel) {
  if (!r) return std::nullopt;
  const auto it = std::find_if(r->fits.begin(), r->fits.end(),
                               [&](const ChannelFit& f) { return f.channel == channel; });
  if (it == r->fits.end()) return std::nullopt;
  return it->fit;
}

std::vector<double> history_of(const std::optional<Replayed>& r, const std::string& channel) {
  if (!r) return {};
  return simulated_channel(channel, r->history).value_or(std::vector<double>{});
}

}  // namespace

std::vector<FitChange> fit_change(const AeroDatabase& before, const AeroDatabase& after,
                                  const std::vector<flight_data::Maneuver>& maneuvers,
                                  const ReplayStart& start,
                                  const std::vector<std::string>& channels) {
  std::vector<FitChange> out;
  for (const flight_data::Maneuver& m : maneuvers) {
    const auto b = replayed(before, m, start), a = replayed(after, m, start);
    const auto t = m.time();
    for (const std::string& c : channels) {
      if (!m.has(c)) continue;
      const auto z = m.values(c);
      FitChange f;
      f.maneuver = m.metadata().maneuver_id;
      f.channel = c;
      f.before = fit_of(b, c);
      f.after = fit_of(a, c);
      f.time.assign(t.begin(), t.end());
      f.measured.assign(z.begin(), z.end());
      f.simulated_before = history_of(b, c);
      f.simulated_after = history_of(a, c);
      out.push_back(std::move(f));
    }
  }
  return out;
}

}  // namespace tailsim::workflows

#include "workflows/fit_change.h"

#include <algorithm>
#include <exception>

namespace tailsim::workflows {
namespace {

// The replay's fits by channel, or nothing when the replay could not run to the end.
std::optional<std::vector<ChannelFit>> fits(const AeroDatabase& db, const flight_data::Maneuver& m,
                                            const ReplayStart& start) {
  try {
    const ManeuverReplay r = replay_record(m, db, start);
    return replay_fit(m, run_replay(db, r));
  } catch (const std::out_of_range&) {
    return std::nullopt;
  }
}

std::optional<simulator::FitMetrics> of(const std::optional<std::vector<ChannelFit>>& fits,
                                        const std::string& channel) {
  if (!fits) return std::nullopt;
  const auto it = std::find_if(fits->begin(), fits->end(),
                               [&](const ChannelFit& f) { return f.channel == channel; });
  if (it == fits->end()) return std::nullopt;
  return it->fit;
}

}  // namespace

std::vector<FitChange> fit_change(const AeroDatabase& before, const AeroDatabase& after,
                                  const std::vector<flight_data::Maneuver>& maneuvers,
                                  const ReplayStart& start,
                                  const std::vector<std::string>& channels) {
  std::vector<FitChange> out;
  for (const flight_data::Maneuver& m : maneuvers) {
    const auto b = fits(before, m, start), a = fits(after, m, start);
    for (const std::string& c : channels) {
      if (!m.has(c)) continue;
      out.push_back({m.metadata().maneuver_id, c, of(b, c), of(a, c)});
    }
  }
  return out;
}

}  // namespace tailsim::workflows

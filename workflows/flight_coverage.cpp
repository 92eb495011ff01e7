#include "workflows/flight_coverage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace tailsim::workflows {

std::vector<CoveredRange> flight_coverage(const std::vector<flight_data::Maneuver>& maneuvers,
                                          const WingGeometry& wing, IceState ice) {
  struct Span {
    const char* variable;
    const char* unit;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();
    void add(double x) {
      if (!std::isfinite(x)) return;
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  };
  Span v{"airspeed", "m/s"}, beta{"beta", "rad"}, p{"phat", "1"}, q{"qhat", "1"}, r{"rhat", "1"};
  for (const flight_data::Maneuver& m : maneuvers) {
    if (m.metadata().configuration.ice && *m.metadata().configuration.ice != ice) continue;
    if (!m.has("V")) continue;
    const auto speed = m.values("V");
    const auto rate = [&](Span& s, const char* channel, double length) {
      if (!m.has(channel)) return;
      const auto x = m.values(channel);
      for (std::size_t k = 0; k < x.size(); ++k)
        if (speed[k] > 0.0) s.add(x[k] * length / (2.0 * speed[k]));
    };
    for (const double x : speed) v.add(x);
    if (m.has("beta"))
      for (const double x : m.values("beta")) beta.add(x);
    rate(p, "p", wing.span);
    rate(q, "q", wing.chord);
    rate(r, "r", wing.span);
  }
  std::vector<CoveredRange> out;
  for (const Span* s : {&v, &beta, &p, &q, &r})
    if (s->lo <= s->hi) out.push_back({s->variable, s->unit, s->lo, s->hi});
  return out;
}

}  // namespace tailsim::workflows

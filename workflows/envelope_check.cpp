#include "workflows/envelope_check.h"

#include <algorithm>
#include <cmath>

namespace tailsim::workflows {
namespace {

void widen(std::vector<CoveredRange>& ranges, std::string_view variable, double value) {
  for (CoveredRange& r : ranges)
    if (r.variable == variable) {
      r.min = std::min(r.min, value);
      r.max = std::max(r.max, value);
      return;
    }
  ranges.push_back({std::string(variable), "", value, value});
}

const CoveredRange* find(const std::vector<CoveredRange>& ranges, std::string_view variable) {
  for (const CoveredRange& r : ranges)
    if (r.variable == variable) return &r;
  return nullptr;
}

// Outside [min, max] by more than the rounding of a value given in degrees or a rounded CT.
bool below(double x, double edge) { return x < edge - 1e-9 * std::max(1.0, std::abs(edge)); }
bool above(double x, double edge) { return x > edge + 1e-9 * std::max(1.0, std::abs(edge)); }

std::optional<IceState> ice_of(std::string_view path) {
  if (path.starts_with("/tail/clean/") || path == "/eta_t/eta_t_clean") return IceState::clean;
  if (path.starts_with("/tail/iced/") || path == "/eta_t/eta_t_iced") return IceState::iced;
  return std::nullopt;
}

}  // namespace

void QueriedRanges::add(std::string_view variable, double value, IceState ice) {
  if (!std::isfinite(value)) return;
  widen(by_ice_[ice == IceState::clean ? 0 : 1], variable, value);
  widen(all_, variable, value);
}

void QueriedRanges::add_run(const simulator::SimulationHistory<double>& run, double flap,
                            IceState ice, const WingGeometry& wing) {
  add("flap", flap, ice);
  for (const simulator::SimulationOutputs<double>& o : run.outputs) {
    add("alpha", o.alpha, ice);
    add("airspeed", o.airspeed, ice);
    add("beta", o.beta, ice);
    add("alpha_tail", o.alpha_tail, ice);
    add("elevator", o.elevator, ice);
    if (o.airspeed > 0.0) {
      add("phat", o.p * wing.span / (2.0 * o.airspeed), ice);
      add("qhat", o.q * wing.chord / (2.0 * o.airspeed), ice);
      add("rhat", o.r * wing.span / (2.0 * o.airspeed), ice);
    }
  }
}

const CoveredRange* QueriedRanges::range(std::string_view variable, IceState ice) const {
  return find(by_ice_[ice == IceState::clean ? 0 : 1], variable);
}

const CoveredRange* QueriedRanges::range(std::string_view variable) const {
  return find(all_, variable);
}

std::vector<EnvelopeExcursion> envelope_excursions(const AeroDatabase& db,
                                                   const QueriedRanges& queried) {
  std::vector<EnvelopeExcursion> out;
  for (const auto& [path, table] : database_tables(db)) {
    const TableEnvelope* e = find_envelope(db.envelope(), path);
    if (!e) continue;
    const std::optional<IceState> ice = ice_of(path);
    // The configuration first: a flap or CT past the data is what a run cannot see.
    std::vector<const CoveredRange*> order;
    for (const char* first : {"flap", "thrust_coefficient"})
      if (const CoveredRange* c = e->range_of(first)) order.push_back(c);
    for (const CoveredRange& c : e->covered)
      if (c.variable != "flap" && c.variable != "thrust_coefficient") order.push_back(&c);
    for (const CoveredRange* covered : order) {
      const CoveredRange& c = *covered;
      const CoveredRange* q = ice ? queried.range(c.variable, *ice) : queried.range(c.variable);
      if (!q || !(below(q->min, c.min) || above(q->max, c.max))) continue;
      // The extreme furthest outside.
      const double value =
          !above(q->max, c.max) || (below(q->min, c.min) && c.min - q->min > q->max - c.max)
              ? q->min
              : q->max;
      EnvelopeExcursion x{path, c, value, "", false};
      const std::vector<Axis>& axes = table->grid().axes();
      for (std::size_t i = 0; i < axes.size(); ++i) {
        if (axes[i].name != c.variable || i >= e->status.size()) continue;
        // The status of the breakpoint nearest the value among those past the covered
        // range on its side (the end breakpoint when none is).
        const std::vector<double>& b = axes[i].breakpoints;
        const bool low = value < c.min;
        std::size_t k = low ? 0 : b.size() - 1;
        for (std::size_t j = 0; j < b.size(); ++j)
          if ((low ? below(b[j], c.min) : above(b[j], c.max)) &&
              std::abs(b[j] - value) < std::abs(b[k] - value))
            k = j;
        x.status = e->status[i][k];
        x.beyond_breakpoints = below(value, b.front()) || above(value, b.back());
      }
      out.push_back(std::move(x));
      break;  // once per table
    }
  }
  return out;
}

}  // namespace tailsim::workflows

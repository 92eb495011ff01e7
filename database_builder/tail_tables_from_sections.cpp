#include "database_builder/tail_tables_from_sections.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::database_builder {
namespace {

// Linear interpolation of (x, y) at q, held at the ends.
double at(const std::vector<double>& x, const std::vector<double>& y, double q) {
  if (q <= x.front()) return y.front();
  if (q >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), q);
  const std::size_t i = static_cast<std::size_t>(it - x.begin()) - 1;
  const double t = (q - x[i]) / (x[i + 1] - x[i]);
  return (1.0 - t) * y[i] + t * y[i + 1];
}

GriddedTable renamed(const GriddedTable& t, const char* name) {
  std::vector<Axis> axes = t.grid().axes();
  axes[0].name = "alpha_tail";
  for (Axis& a : axes) a.out_of_range = OutOfRange::clamp;
  return GriddedTable(name, "1", t.description(), std::move(axes), t.values());
}

}  // namespace

SectionTables section_tables(const windtunnel_data::SectionDataSet& data, std::string_view ice,
                             double speed) {
  std::vector<const windtunnel_data::SectionRun*> runs;
  for (const auto& r : data.runs)
    if (r.ice == ice && std::abs(r.speed - speed) < 0.5) runs.push_back(&r);
  if (runs.empty())
    throw InputError(
        {.channel = std::string(ice)},
        fmt::format("no section run with ice '{}' at {:g} kt", ice, speed / units::kKnot),
        "name an ice shape and speed that the section data hold");
  std::sort(runs.begin(), runs.end(),
            [](const auto* a, const auto* b) { return a->elevator < b->elevator; });
  std::vector<double> elevators, alphas;
  for (const auto* r : runs) {
    if (!elevators.empty() && r->elevator == elevators.back())
      throw InputError({.channel = r->id}, "two runs at the same elevator deflection",
                       "keep one run per deflection");
    elevators.push_back(r->elevator);
    alphas.insert(alphas.end(), r->alpha.begin(), r->alpha.end());
  }
  std::sort(alphas.begin(), alphas.end());
  // Merge points closer than 0.05 deg (the same test point of different runs).
  std::vector<double> grid;
  for (double a : alphas)
    if (grid.empty() || a - grid.back() > 0.05 * units::kDegree) grid.push_back(a);
  const auto table = [&](const char* name, auto member) {
    std::vector<double> v;
    v.reserve(grid.size() * runs.size());
    for (double a : grid)
      for (const auto* r : runs) v.push_back(at(r->alpha, (*r).*member, a));
    return GriddedTable(
        name, "1",
        fmt::format("section {} of the '{}' runs at {:g} kt", name, ice, speed / units::kKnot),
        {Axis{"alpha", "rad", grid, OutOfRange::clamp},
         Axis{"elevator", "rad", elevators, OutOfRange::clamp}},
        std::move(v));
  };
  using R = windtunnel_data::SectionRun;
  return {table("Cl", &R::cl), table("Cd", &R::cd), table("Cm", &R::cm), table("Ch", &R::ch)};
}

SectionCoverage section_coverage(const windtunnel_data::SectionDataSet& data, std::string_view ice,
                                 double speed) {
  const SectionTables tables = section_tables(data, ice, speed);  // the same checks
  SectionCoverage c;
  c.source = fmt::format("wind-tunnel section data: '{}' runs at {:g} kt, 3-D corrected", ice,
                         speed / units::kKnot);
  c.elevator = tables.cl.grid().axis(1).breakpoints;
  c.alpha_min.assign(c.elevator.size(), 0.0);
  c.alpha_max.assign(c.elevator.size(), 0.0);
  for (const auto& r : data.runs) {
    if (r.ice != ice || !(std::abs(r.speed - speed) < 0.5) || r.alpha.empty()) continue;
    const auto k = static_cast<std::size_t>(
        std::find(c.elevator.begin(), c.elevator.end(), r.elevator) - c.elevator.begin());
    const auto [lo, hi] = std::minmax_element(r.alpha.begin(), r.alpha.end());
    c.alpha_min[k] = *lo;
    c.alpha_max[k] = *hi;
  }
  return c;
}

::tailsim::TailTables schema_tail_tables(const TailTables& t, GriddedTable eta) {
  return {renamed(t.cl, "CL_t"), renamed(t.cd, "CD_t"), renamed(t.cm, "Cm_t"),
          renamed(t.ch, "Ch_t"), std::move(eta)};
}

}  // namespace tailsim::database_builder

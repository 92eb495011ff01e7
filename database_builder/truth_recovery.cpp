#include "database_builder/truth_recovery.h"

#include <cmath>
#include <utility>

namespace tailsim::database_builder {
namespace {

using TableOf = const GriddedTable& (*)(const AeroDatabase&);

// The recovered tables and how to reach each in a database.
const std::vector<std::pair<const char*, TableOf>>& recovered() {
  static const std::vector<std::pair<const char*, TableOf>> list = {
      {"/wing_body/CX_wb",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.wing_body().cx; }},
      {"/wing_body/CZ_wb",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.wing_body().cz; }},
      {"/wing_body/Cm_wb",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.wing_body().cm; }},
      {"/wing_body/CZq_wb",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.wing_body().cz_q; }},
      {"/wing_body/Cmq_wb",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.wing_body().cm_q; }},
      {"/lateral/CY_beta",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cy_beta; }},
      {"/lateral/CY_p",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cy_p; }},
      {"/lateral/CY_r",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cy_r; }},
      {"/lateral/CY_da",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cy_aileron; }},
      {"/lateral/CY_dr",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cy_rudder; }},
      {"/lateral/Cl_beta",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cl_beta; }},
      {"/lateral/Cl_p",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cl_p; }},
      {"/lateral/Cl_r",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cl_r; }},
      {"/lateral/Cl_da",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cl_aileron; }},
      {"/lateral/Cl_dr",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cl_rudder; }},
      {"/lateral/Cn_beta",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cn_beta; }},
      {"/lateral/Cn_p",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cn_p; }},
      {"/lateral/Cn_r",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cn_r; }},
      {"/lateral/Cn_da",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cn_aileron; }},
      {"/lateral/Cn_dr",
       [](const AeroDatabase& d) -> const GriddedTable& { return d.lateral().cn_rudder; }},
  };
  return list;
}

// Breakpoints are copied from the totals (flap, CT) or computed from the same numbers;
// this tolerance only absorbs round-off.
bool same(double a, double b) { return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(b)); }

}  // namespace

std::vector<std::string> recovered_table_paths() {
  std::vector<std::string> out;
  for (const auto& [path, of] : recovered()) out.emplace_back(path);
  return out;
}

std::vector<TableDifference> truth_recovery(const AeroDatabase& candidate,
                                            const AeroDatabase& truth,
                                            const EstimatedTotals& tested) {
  const PointFilter in_tested_range = [&](std::span<const AxisCoordinate> point) {
    for (const TotalsConfiguration& c : tested.configurations) {
      bool inside = true;
      for (const AxisCoordinate& x : point) {
        if (x.axis == "flap") inside = inside && same(x.value, c.flap);
        if (x.axis == "thrust_coefficient") inside = inside && same(x.value, c.thrust_coefficient);
        if (x.axis == "alpha")
          inside = inside && x.value >= c.alpha_min - 1e-12 && x.value <= c.alpha_max + 1e-12;
      }
      if (inside) return true;
    }
    return false;
  };
  std::vector<TableDifference> out;
  for (const auto& [path, of] : recovered())
    out.push_back(diff_tables(path, of(candidate), of(truth), in_tested_range));
  return out;
}

}  // namespace tailsim::database_builder

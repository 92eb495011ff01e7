#include "app/envelope_json.h"

#include <fmt/format.h>

#include "core/units.h"

namespace tailsim::cli {

std::pair<double, std::string> shown(double value, const std::string& unit) {
  if (unit == "rad") return {units::rad_to_deg(value), "deg"};
  return {value, unit};
}

nlohmann::json envelope_json(const TableEnvelope* e, const GriddedTable& table) {
  if (!e) return {{"recorded", false}};
  nlohmann::json covered = nlohmann::json::array(), axes = nlohmann::json::array();
  for (const CoveredRange& r : e->covered)
    covered.push_back({{"variable", r.variable}, {"unit", r.unit}, {"min", r.min}, {"max", r.max}});
  for (std::size_t i = 0; i < e->status.size(); ++i)
    axes.push_back({{"name", table.grid().axis(i).name},
                    {"unit", table.grid().axis(i).unit},
                    {"status", e->status[i]}});
  return {{"recorded", true}, {"source", e->source}, {"covered", covered}, {"axes", axes}};
}

std::string envelope_text(const TableEnvelope* e, const GriddedTable& table) {
  if (!e) return "      envelope: not recorded\n";
  std::string text = fmt::format("      envelope: {}\n", e->source);
  std::string covered;
  for (const CoveredRange& r : e->covered) {
    const auto [lo, unit] = shown(r.min, r.unit);
    const double hi = shown(r.max, r.unit).first;
    covered += fmt::format("{}{} {:.4g}..{:.4g}{}", covered.empty() ? "" : ", ", r.variable, lo, hi,
                           unit == "1" ? "" : " " + unit);
  }
  if (!covered.empty()) text += fmt::format("        covered {}\n", covered);
  // Each axis as runs of breakpoints of one status: "-20..-6 extrapolated: lift_extension".
  for (std::size_t i = 0; i < e->status.size(); ++i) {
    const Axis& a = table.grid().axis(i);
    std::string runs;
    for (std::size_t k = 0; k < a.breakpoints.size();) {
      std::size_t end = k;
      while (end + 1 < a.breakpoints.size() && e->status[i][end + 1] == e->status[i][k]) ++end;
      const double first = shown(a.breakpoints[k], a.unit).first;
      const double last = shown(a.breakpoints[end], a.unit).first;
      runs += fmt::format(
          "{}{} {}", runs.empty() ? "" : "; ",
          end == k ? fmt::format("{:.4g}", first) : fmt::format("{:.4g}..{:.4g}", first, last),
          e->status[i][k]);
      k = end + 1;
    }
    text += fmt::format("        {} [{}]: {}\n", a.name, shown(0.0, a.unit).second, runs);
  }
  return text;
}

nlohmann::json table_envelope_json(const AeroDatabase& db, const std::string& path) {
  for (const auto& [p, table] : database_tables(db))
    if (p == path) return envelope_json(find_envelope(db.envelope(), path), *table);
  return envelope_json(nullptr, GriddedTable("none", "1", "", {Axis{"x", "1", {0.0}}}, {0.0}));
}

std::string table_envelope_text(const AeroDatabase& db, const std::string& path) {
  for (const auto& [p, table] : database_tables(db))
    if (p == path) return envelope_text(find_envelope(db.envelope(), path), *table);
  return envelope_text(nullptr, GriddedTable("none", "1", "", {Axis{"x", "1", {0.0}}}, {0.0}));
}

nlohmann::json database_envelope_json(const AeroDatabase& db) {
  nlohmann::json tables = nlohmann::json::object();
  for (const auto& [path, table] : database_tables(db))
    tables[path] = envelope_json(find_envelope(db.envelope(), path), *table);
  return {{"recorded", !db.envelope().empty()}, {"tables", tables}};
}

std::vector<std::pair<std::string, std::string>> envelope_differences(const AeroDatabase& a,
                                                                      const AeroDatabase& b) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [path, table] : database_tables(a)) {
    std::string d =
        envelope_difference(find_envelope(a.envelope(), path), find_envelope(b.envelope(), path));
    if (!d.empty()) out.emplace_back(path, std::move(d));
  }
  return out;
}

}  // namespace tailsim::cli

#include "core/table_envelope.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/input_error.h"
#include "core/units.h"

namespace tailsim {
namespace {

constexpr std::string_view kExtrapolated = "extrapolated: ";

std::string status_key(std::size_t axis) { return "envelope_status_" + std::to_string(axis); }

bool near(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b)); }

bool known_status(const std::string& s) {
  return s == kStatusEstimated || s == kStatusReference || s == kStatusInterpolated ||
         (s.starts_with(kExtrapolated) && s.size() > kExtrapolated.size());
}

InputError envelope_error(std::string_view path, std::string problem) {
  InputLocation where;
  where.channel = std::string(path);
  return InputError(std::move(where), std::move(problem),
                    "record one status per breakpoint and finite covered ranges "
                    "(docs/aero-database.md \"Envelope\")");
}

}  // namespace

std::string extrapolated(std::string_view rule) { return std::string(kExtrapolated).append(rule); }

const CoveredRange* TableEnvelope::range_of(std::string_view variable) const {
  for (const CoveredRange& r : covered)
    if (r.variable == variable) return &r;
  return nullptr;
}

const TableEnvelope* find_envelope(const DatabaseEnvelope& envelope, std::string_view path) {
  for (const auto& [p, e] : envelope)
    if (p == path) return &e;
  return nullptr;
}

void check_envelope(const TableEnvelope& e, const GriddedTable& table, std::string_view path) {
  const TableGrid& grid = table.grid();
  if (e.status.size() != grid.rank())
    throw envelope_error(path, "the envelope has statuses for " + std::to_string(e.status.size()) +
                                   " axes, the table has " + std::to_string(grid.rank()));
  for (std::size_t i = 0; i < grid.rank(); ++i) {
    if (e.status[i].size() != grid.axis(i).breakpoints.size())
      throw envelope_error(path,
                           "the envelope has " + std::to_string(e.status[i].size()) +
                               " statuses along axis '" + grid.axis(i).name + "', which has " +
                               std::to_string(grid.axis(i).breakpoints.size()) + " breakpoints");
    for (const std::string& s : e.status[i])
      if (!known_status(s))
        throw envelope_error(
            path, "unknown breakpoint status '" + s + "' along axis '" + grid.axis(i).name + "'");
  }
  for (const CoveredRange& r : e.covered)
    if (!std::isfinite(r.min) || !std::isfinite(r.max) || r.min > r.max || r.variable.empty())
      throw envelope_error(path, "the covered range of '" + r.variable + "' is not [min, max]");
}

void write_table_envelope(const hdf5::Dataset& ds, const TableEnvelope& e, const TableGrid& grid) {
  ds.write_string_attribute("envelope_source", e.source);
  if (!e.covered.empty()) {
    std::vector<std::string> names, units;
    std::vector<double> lo, hi;
    for (const CoveredRange& r : e.covered) {
      names.push_back(r.variable);
      units.push_back(r.unit);
      lo.push_back(r.min);
      hi.push_back(r.max);
    }
    ds.write_strings_attribute("envelope_variables", names);
    ds.write_strings_attribute("envelope_units", units);
    ds.write_doubles_attribute("envelope_min", lo);
    ds.write_doubles_attribute("envelope_max", hi);
  }
  for (std::size_t i = 0; i < e.status.size(); ++i) {
    ds.write_strings_attribute(status_key(i), e.status[i]);
    // The publisher's valid range (docs/publishing.md) is the covered one, inside the
    // breakpoints as it must be.
    const Axis& a = grid.axis(i);
    if (const CoveredRange* r = e.range_of(a.name)) {
      const double range[] = {std::clamp(r->min, a.breakpoints.front(), a.breakpoints.back()),
                              std::clamp(r->max, a.breakpoints.front(), a.breakpoints.back())};
      ds.write_doubles_attribute("valid_range_" + std::to_string(i), range);
    }
  }
}

std::optional<TableEnvelope> read_table_envelope(const hdf5::Dataset& ds) {
  if (!ds.has_attribute("envelope_source")) return std::nullopt;
  TableEnvelope e;
  e.source = ds.read_string_attribute("envelope_source");
  if (ds.has_attribute("envelope_variables")) {
    const std::vector<std::string> names = ds.read_strings_attribute("envelope_variables");
    const std::vector<std::string> units = ds.read_strings_attribute("envelope_units");
    const std::vector<double> lo = ds.read_doubles_attribute("envelope_min");
    const std::vector<double> hi = ds.read_doubles_attribute("envelope_max");
    if (units.size() != names.size() || lo.size() != names.size() || hi.size() != names.size())
      throw ds.error(
          "envelope_variables, envelope_units, envelope_min and envelope_max differ "
          "in length",
          "write one unit, min and max per covered variable");
    for (std::size_t k = 0; k < names.size(); ++k)
      e.covered.push_back({names[k], units[k], lo[k], hi[k]});
  }
  for (std::size_t i = 0; ds.has_attribute(status_key(i)); ++i)
    e.status.push_back(ds.read_strings_attribute(status_key(i)));
  return e;
}

std::vector<std::string> range_statuses(const std::vector<double>& breakpoints, double lo,
                                        double hi, std::string_view inside,
                                        std::string_view below_rule, std::string_view above_rule) {
  std::vector<std::string> s;
  for (const double b : breakpoints) {
    if (b < lo && !near(b, lo))
      s.push_back(extrapolated(below_rule));
    else if (b > hi && !near(b, hi))
      s.push_back(extrapolated(above_rule));
    else
      s.emplace_back(inside);
  }
  return s;
}

std::vector<std::string> value_statuses(const std::vector<double>& breakpoints,
                                        const std::vector<double>& values,
                                        std::string_view at_value, std::string_view interior_rule,
                                        std::string_view outside_rule) {
  std::vector<std::string> s;
  if (values.empty())
    return std::vector<std::string>(breakpoints.size(), extrapolated(outside_rule));
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  for (const double b : breakpoints) {
    if (std::any_of(values.begin(), values.end(), [b](double v) { return near(b, v); }))
      s.emplace_back(at_value);
    else if (b > *lo && b < *hi)
      s.push_back(interior_rule.empty() ? std::string(kStatusInterpolated)
                                        : extrapolated(interior_rule));
    else
      s.push_back(extrapolated(outside_rule));
  }
  return s;
}

namespace {

std::string shown(double value, const std::string& unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", unit == "rad" ? units::rad_to_deg(value) : value);
  return text;
}

std::string shown_unit(const std::string& unit) {
  return unit == "rad" ? " deg" : unit == "1" ? "" : " " + unit;
}

}  // namespace

std::string envelope_summary(const TableEnvelope& e, const TableGrid& grid) {
  std::string text = e.source;
  std::string covered;
  for (const CoveredRange& r : e.covered)
    covered.append(covered.empty() ? "" : ", ")
        .append(r.variable + " " + shown(r.min, r.unit) + ".." + shown(r.max, r.unit) +
                shown_unit(r.unit));
  if (!covered.empty()) text.append("; covered ").append(covered);
  for (std::size_t i = 0; i < e.status.size() && i < grid.rank(); ++i) {
    const Axis& a = grid.axis(i);
    text.append("; ").append(a.name).append(":");
    for (std::size_t k = 0; k < a.breakpoints.size();) {
      std::size_t end = k;
      while (end + 1 < a.breakpoints.size() && e.status[i][end + 1] == e.status[i][k]) ++end;
      text.append(k == 0 ? " " : ", ").append(shown(a.breakpoints[k], a.unit));
      if (end > k) text.append("..").append(shown(a.breakpoints[end], a.unit));
      text.append(shown_unit(a.unit)).append(" ").append(e.status[i][k]);
      k = end + 1;
    }
  }
  return text;
}

std::string envelope_difference(const TableEnvelope* a, const TableEnvelope* b) {
  if (!a && !b) return "";
  if (!a) return "not recorded in A";
  if (!b) return "not recorded in B";
  std::vector<std::string> what;
  if (a->source != b->source) what.emplace_back("source");
  for (const CoveredRange& r : a->covered) {
    const CoveredRange* other = b->range_of(r.variable);
    if (!other || !(*other == r)) what.push_back("covered " + r.variable);
  }
  for (const CoveredRange& r : b->covered)
    if (!a->range_of(r.variable)) what.push_back("covered " + r.variable);
  const std::size_t rank = std::max(a->status.size(), b->status.size());
  for (std::size_t i = 0; i < rank; ++i)
    if (i >= a->status.size() || i >= b->status.size() || a->status[i] != b->status[i])
      what.push_back("statuses of axis " + std::to_string(i + 1));
  std::string text;
  for (const std::string& w : what) text.append(text.empty() ? "" : ", ").append(w);
  return text;
}

}  // namespace tailsim

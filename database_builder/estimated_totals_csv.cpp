#include "database_builder/estimated_totals_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::database_builder {
namespace {

using units::kDegree;
constexpr const char* kSchema = "tailsim-estimated-totals 1.0";

struct Column {
  const char* name;
  Estimate TotalsAtAlpha::*estimate;  // or null for the lateral ones
  Estimate LateralEstimates::*lateral;
  const char* unit;
};

using T = TotalsAtAlpha;
using L = LateralEstimates;
const std::array<Column, 22> kValues{{
    {"CX", &T::cx, nullptr, "1"},
    {"CZ", &T::cz, nullptr, "1"},
    {"Cm", &T::cm, nullptr, "1"},
    {"CZq", &T::cz_q, nullptr, "per_rad"},
    {"Cmq", &T::cm_q, nullptr, "per_rad"},
    {"CZde", &T::cz_elevator, nullptr, "per_rad"},
    {"Cmde", &T::cm_elevator, nullptr, "per_rad"},
    {"CYbeta", nullptr, &L::cy_beta, "per_rad"},
    {"CYp", nullptr, &L::cy_p, "per_rad"},
    {"CYr", nullptr, &L::cy_r, "per_rad"},
    {"CYda", nullptr, &L::cy_aileron, "per_rad"},
    {"CYdr", nullptr, &L::cy_rudder, "per_rad"},
    {"Clbeta", nullptr, &L::cl_beta, "per_rad"},
    {"Clp", nullptr, &L::cl_p, "per_rad"},
    {"Clr", nullptr, &L::cl_r, "per_rad"},
    {"Clda", nullptr, &L::cl_aileron, "per_rad"},
    {"Cldr", nullptr, &L::cl_rudder, "per_rad"},
    {"Cnbeta", nullptr, &L::cn_beta, "per_rad"},
    {"Cnp", nullptr, &L::cn_p, "per_rad"},
    {"Cnr", nullptr, &L::cn_r, "per_rad"},
    {"Cnda", nullptr, &L::cn_aileron, "per_rad"},
    {"Cndr", nullptr, &L::cn_rudder, "per_rad"},
}};
const std::array<const char*, 6> kKeys{"flap_deg",      "CT_1",          "alpha_deg",
                                       "alpha_min_deg", "alpha_max_deg", "elevator_deg"};

std::vector<std::string> column_names() {
  std::vector<std::string> names(kKeys.begin(), kKeys.end());
  for (const Column& c : kValues) {
    names.push_back(fmt::format("{}_{}", c.name, c.unit));
    names.push_back(fmt::format("{}_se_{}", c.name, c.unit));
  }
  return names;
}

// Optional, all four or none: Cm's elevator slope per side of zero deflection
// (ElevatorSides); a row's four cells are empty where its configuration has none.
const std::array<const char*, 4> kSideColumns{"Cmde_up_per_rad", "Cmde_up_se_per_rad",
                                              "Cmde_down_per_rad", "Cmde_down_se_per_rad"};

Estimate& field(TotalsAtAlpha& p, const Column& c) {
  return c.estimate ? p.*c.estimate : p.lateral.*c.lateral;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

EstimatedTotals read_estimated_totals_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in)
    throw InputError({.file = file}, "cannot open the estimated-totals file",
                     "check the path in the campaign");
  EstimatedTotals totals;
  totals.source = file;
  std::string line;
  std::size_t line_no = 0;
  bool schema = false;
  std::vector<std::string> header;
  std::vector<int> where;       // cell index of each expected column
  std::vector<int> side_where;  // and of the optional side columns
  bool sides = false;
  const std::vector<std::string> names = column_names();
  std::map<std::pair<double, double>, std::size_t> configs;
  const auto fail = [&](std::optional<std::size_t> column, const std::string& problem,
                        const std::string& fix) {
    throw InputError({.file = file, .line = line_no, .column = column}, problem, fix);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(':');
      if (colon == std::string::npos) continue;
      std::string key = line.substr(1, colon - 1), value = line.substr(colon + 1);
      key.erase(0, key.find_first_not_of(' '));
      value.erase(0, value.find_first_not_of(' '));
      if (key == "schema") {
        if (value != kSchema)
          fail(std::nullopt, fmt::format("schema '{}' is not '{}'", value, kSchema),
               "write an estimated-totals file (docs/database-build.md)");
        schema = true;
      } else if (key == "source") {
        totals.source = value;
      } else if (key == "cx_includes_thrust") {
        if (value != "true" && value != "false")
          fail(std::nullopt, "cx_includes_thrust is neither true nor false", "write true or false");
        totals.cx_includes_thrust = value == "true";
      } else {
        fail(std::nullopt, fmt::format("unknown header key '{}'", key),
             "use only schema, source and cx_includes_thrust");
      }
      continue;
    }
    if (!schema)
      fail(std::nullopt, "no '# schema: tailsim-estimated-totals 1.0' line before the data",
           "start the file with the schema line");
    const std::vector<std::string> cells = split(line);
    if (header.empty()) {
      header = cells;
      where.assign(names.size(), -1);
      side_where.assign(kSideColumns.size(), -1);
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto side = std::find(kSideColumns.begin(), kSideColumns.end(), cells[i]);
        if (side != kSideColumns.end()) {
          int& w = side_where[static_cast<std::size_t>(side - kSideColumns.begin())];
          if (w >= 0) fail(i + 1, fmt::format("column '{}' appears twice", cells[i]), "keep one");
          w = static_cast<int>(i);
          continue;
        }
        const auto it = std::find(names.begin(), names.end(), cells[i]);
        if (it == names.end())
          fail(i + 1, fmt::format("unknown column '{}'", cells[i]),
               "name columns as in docs/database-build.md (units are part of the name)");
        int& w = where[static_cast<std::size_t>(it - names.begin())];
        if (w >= 0) fail(i + 1, fmt::format("column '{}' appears twice", cells[i]), "keep one");
        w = static_cast<int>(i);
      }
      for (std::size_t k = 0; k < names.size(); ++k)
        if (where[k] < 0)
          fail(std::nullopt, fmt::format("missing column '{}'", names[k]), "add the column");
      const auto given =
          std::count_if(side_where.begin(), side_where.end(), [](int w) { return w >= 0; });
      if (given != 0 && given != static_cast<long>(kSideColumns.size()))
        fail(std::nullopt, "the Cmde_up/Cmde_down columns are incomplete",
             "give all four (value and standard error per side) or none");
      sides = given != 0;
      continue;
    }
    if (cells.size() != header.size())
      fail(std::nullopt,
           fmt::format("{} cells where the header has {}", cells.size(), header.size()),
           "give every row one value per column");
    std::vector<double> v(names.size());
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string& text = cells[static_cast<std::size_t>(where[k])];
      char* end = nullptr;
      v[k] = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v[k]))
        fail(static_cast<std::size_t>(where[k]) + 1,
             fmt::format("'{}' in column {} is not a finite number", text, names[k]),
             "write a number");
    }
    const double flap = v[0] * kDegree, ct = v[1];
    auto [it, fresh] = configs.emplace(std::pair{flap, ct}, totals.configurations.size());
    if (fresh) {
      TotalsConfiguration c;
      c.flap = flap;
      c.thrust_coefficient = ct;
      c.alpha_min = v[3] * kDegree;
      c.alpha_max = v[4] * kDegree;
      totals.configurations.push_back(std::move(c));
    }
    TotalsConfiguration& c = totals.configurations[it->second];
    if (c.alpha_min != v[3] * kDegree || c.alpha_max != v[4] * kDegree)
      fail(static_cast<std::size_t>(where[3]) + 1,
           "alpha_min_deg/alpha_max_deg differ within one configuration",
           "give one fitted range per (flap, CT)");
    TotalsAtAlpha p;
    p.alpha = v[2] * kDegree;
    p.elevator = v[5] * kDegree;
    for (std::size_t k = 0; k < kValues.size(); ++k)
      field(p, kValues[k]) = {v[kKeys.size() + 2 * k], v[kKeys.size() + 2 * k + 1]};
    if (sides) {
      std::array<double, 4> sv{};
      std::size_t empty = 0;
      for (std::size_t k = 0; k < kSideColumns.size(); ++k) {
        const auto cell = static_cast<std::size_t>(side_where[k]);
        const std::string& text = cells[cell];
        if (text.empty()) {
          ++empty;
          continue;
        }
        char* end = nullptr;
        sv[k] = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size() || !std::isfinite(sv[k]))
          fail(cell + 1,
               fmt::format("'{}' in column {} is not a finite number", text, kSideColumns[k]),
               "write a number, or leave all four Cmde_up/Cmde_down cells of the row empty");
      }
      if (empty != 0 && empty != kSideColumns.size())
        fail(std::nullopt, "a row gives some of its Cmde_up/Cmde_down cells and not others",
             "give all four or leave all four empty");
      if (empty == 0) p.elevator_sides = ElevatorSides{{sv[0], sv[1]}, {sv[2], sv[3]}};
    }
    c.points.push_back(p);
  }
  if (header.empty())
    throw InputError({.file = file}, "no header row and no data", "write the estimated totals");
  try {
    validate(totals);
  } catch (const InputError& e) {
    throw e.in_file(file);
  }
  return totals;
}

void write_estimated_totals_csv(const std::filesystem::path& path, const EstimatedTotals& totals) {
  validate(totals);
  std::string out = fmt::format("# schema: {}\n# source: {}\n# cx_includes_thrust: {}\n", kSchema,
                                totals.source, totals.cx_includes_thrust ? "true" : "false");
  const std::vector<std::string> names = column_names();
  for (std::size_t i = 0; i < names.size(); ++i) out.append(i ? "," : "").append(names[i]);
  bool sides = false;
  for (const auto& c : totals.configurations)
    sides = sides || (!c.points.empty() && c.points.front().elevator_sides.has_value());
  if (sides)
    for (const char* name : kSideColumns) out.append(",").append(name);
  out.append("\n");
  for (const auto& c : totals.configurations)
    for (TotalsAtAlpha p : c.points) {
      out.append(fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", c.flap / kDegree,
                             c.thrust_coefficient, p.alpha / kDegree, c.alpha_min / kDegree,
                             c.alpha_max / kDegree, p.elevator / kDegree));
      for (const Column& col : kValues) {
        const Estimate& e = field(p, col);
        out.append(fmt::format(",{:.17g},{:.17g}", e.value, e.std_error));
      }
      if (sides) {
        if (p.elevator_sides) {
          const ElevatorSides& e = *p.elevator_sides;
          out.append(fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g}", e.cm_up.value,
                                 e.cm_up.std_error, e.cm_down.value, e.cm_down.std_error));
        } else {
          out.append(",,,,");
        }
      }
      out.append("\n");
    }
  write_file_atomically(path, Publish::replace, [&](const std::filesystem::path& temp) {
    std::ofstream f(temp, std::ios::binary);
    f << out;
    if (!f.flush())
      throw InputError({.file = path.string()}, "cannot write the estimated totals",
                       "check the disk and the folder's permissions");
  });
}

}  // namespace tailsim::database_builder

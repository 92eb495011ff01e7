#include "app/envelope_warnings.h"

#include <fmt/format.h>

#include <cstdio>
#include <utility>

#include "app/envelope_json.h"

namespace tailsim::cli {

std::vector<std::string> envelope_warnings(const AeroDatabase& db,
                                           const workflows::QueriedRanges& queried) {
  std::vector<std::pair<std::string, std::string>> groups;  // what was queried, tables
  for (const workflows::EnvelopeExcursion& x : workflows::envelope_excursions(db, queried)) {
    const auto [value, unit] = shown(x.value, x.covered.unit);
    const double lo = shown(x.covered.min, x.covered.unit).first;
    const double hi = shown(x.covered.max, x.covered.unit).first;
    const std::string suffix = unit == "1" ? "" : " " + unit;
    std::string why =
        x.status.empty() ? "not an axis of the table: the data's values held" : x.status;
    if (x.beyond_breakpoints) why += ", past the last breakpoint";
    std::string what = fmt::format(
        "queried at {} = {:.4g}{}, outside its estimated envelope {:.4g}..{:.4g}{} ({})",
        x.covered.variable, value, suffix, lo, hi, suffix, why);
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const auto& entry) { return entry.first == what; });
    if (g == groups.end())
      groups.emplace_back(std::move(what), x.table);
    else
      g->second += ", " + x.table;
  }
  std::vector<std::string> lines;
  for (const auto& [what, tables] : groups) lines.push_back(tables + " " + what);
  return lines;
}

void warn_outside_envelope(const AeroDatabase& db, const workflows::QueriedRanges& queried) {
  std::fflush(stdout);  // after what the command printed, when both go to one file
  for (const std::string& line : envelope_warnings(db, queried))
    std::fprintf(stderr, "tailsim: warning: %s\n", line.c_str());
}

}  // namespace tailsim::cli

#include "app/lineage_show.h"

#include <fmt/format.h>

#include <cstdio>
#include <optional>
#include <vector>

#include "core/hdf5_file.h"
#include "core/input_error.h"
#include "database_builder/acceptance_record.h"
#include "database_builder/lineage.h"
#include "database_builder/table_digest.h"

namespace tailsim::cli {
namespace {

namespace db = database_builder;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kNotRecorded = "not recorded";

// A parameter value on one line: strings as they are, anything else as compact JSON,
// shortened past 72 characters.
std::string brief(const json& value) {
  std::string text = value.is_string() ? value.get<std::string>() : value.dump();
  if (text.size() > 72) text = text.substr(0, 69) + "...";
  return text;
}

// A provenance value on one line: JSON documents compacted, other line breaks as spaces.
std::string one_line(const std::string& text) {
  if (text.find('\n') == std::string::npos) return text;
  const json parsed = json::parse(text, nullptr, false);
  if (!parsed.is_discarded()) return parsed.dump();
  std::string out = text;
  for (char& ch : out)
    if (ch == '\n') ch = ' ';
  return out;
}

std::string derived_text(const db::DerivedFrom& d) {
  if (d.empty()) return "nothing (made from raw inputs)";
  std::string text = d.version.empty() ? d.file : fmt::format("version {} ({})", d.version, d.file);
  if (!d.sha256.empty()) text += " sha256 " + d.sha256;
  return text;
}

void print_step(std::size_t k, const db::LineageStep& s) {
  fmt::print("step {}: {}  {}  tailsim {}\n", k, s.operation,
             s.created_utc.empty() ? std::string("(time not recorded)") : s.created_utc,
             s.tailsim_version.empty() ? std::string(kNotRecorded) : s.tailsim_version);
  fmt::print("  result           {} sha256 {}\n", s.file.empty() ? std::string("-") : s.file,
             s.sha256.empty() ? std::string("-") : s.sha256);
  fmt::print("  derived from     {}\n", derived_text(s.derived_from));
  for (const auto& [key, value] : s.parameters.items())
    fmt::print("  {:<16} {}\n", key, brief(value));
  if (!s.acceptance.empty()) fmt::print("  acceptance       {}\n", s.acceptance);
  fmt::print("  provenance       {} attribute(s)\n", s.provenance.size());
}

}  // namespace

std::string release_accepted_of(const fs::path& file) {
  try {
    const hdf5::File h = hdf5::File::open(file);
    return h.root().has_attribute("release_accepted")
               ? h.root().read_string_attribute("release_accepted")
               : std::string(kNotRecorded);
  } catch (const InputError&) {
    return "unreadable";
  }
}

json history_json(const fs::path& file) {
  const std::vector<db::LineageStep> chain = db::read_lineage(file);
  const hdf5::File h = hdf5::File::open(file);
  const hdf5::Group root = h.root();
  // The file's own step: a published file's is its publish step.
  const db::LineageStep& own = chain.front();
  json provenance = nullptr;
  if (const ProvenanceAttributes p = db::read_provenance(root); !p.empty()) {
    provenance = json::object();
    for (const auto& [key, value] : p) provenance[key] = value;
  }
  json derived = nullptr;
  if (!own.derived_from.empty())
    derived = {{"operation", own.operation},
               {"version",
                own.derived_from.version.empty() ? json(nullptr) : json(own.derived_from.version)},
               {"sha256", own.derived_from.sha256},
               {"file", own.derived_from.file}};
  json lineage = json::array();
  for (const db::LineageStep& s : chain) lineage.push_back(db::lineage_step_json(s, false));
  json acceptance = nullptr;
  const std::optional<db::AcceptanceRecord> record = db::read_acceptance_record(root);
  if (record) {
    acceptance = db::acceptance_json(*record);
    acceptance["tables_match"] = record->tables_sha256 == db::table_digest(root);
  }
  if (root.has_attribute("release_version")) {
    if (acceptance.is_null()) acceptance = {{"verdict", kNotRecorded}};
    acceptance["release_accepted"] = root.has_attribute("release_accepted")
                                         ? root.read_string_attribute("release_accepted")
                                         : std::string(kNotRecorded);
  }
  return {{"provenance", provenance},
          {"derived_from", derived},
          {"lineage", lineage},
          {"acceptance", acceptance}};
}

void print_history(const fs::path& file) {
  const json j = history_json(file);
  if (j["provenance"].is_null()) {
    fmt::print("provenance: {}\n", kNotRecorded);
  } else {
    fmt::print("provenance (/provenance):\n");
    for (const auto& [key, value] : j["provenance"].items())
      fmt::print("  {:<26} {}\n", key, one_line(value.get<std::string>()));
  }
  const std::vector<db::LineageStep> chain = db::read_lineage(file);
  fmt::print("derived from: {}{}\n", derived_text(chain.front().derived_from),
             chain.front().operation == db::kOperationNotRecorded
                 ? std::string(" (lineage not recorded)")
                 : " by " + chain.front().operation);
  fmt::print("lineage (newest first; 'tailsim db log' prints each step):\n");
  for (std::size_t k = 0; k < chain.size(); ++k)
    fmt::print("  {}. {:<10} {} {}\n", k + 1, chain[k].operation,
               chain[k].file.empty() ? std::string("-") : chain[k].file,
               chain[k].sha256.empty() ? std::string() : chain[k].sha256.substr(0, 16));
  const json& a = j["acceptance"];
  if (a.is_null()) {
    fmt::print("acceptance: {}\n", kNotRecorded);
    return;
  }
  if (a.contains("release_accepted"))
    fmt::print("release accepted: {}\n", a["release_accepted"].get<std::string>());
  if (a["verdict"] == kNotRecorded) {
    fmt::print("acceptance record: {}\n", kNotRecorded);
    return;
  }
  fmt::print("acceptance record: {} against campaign {} ({}, sha256 {}), tables sha256 {}{}\n",
             a["verdict"].get<std::string>(), a["campaign"]["path"].get<std::string>(),
             a["campaign"]["name"].get<std::string>(), a["campaign"]["sha256"].get<std::string>(),
             a["tables_sha256"].get<std::string>(),
             a["tables_match"].get<bool>() ? " (these tables)"
                                           : " (NOT these tables: changed after acceptance)");
  for (const json& m : a["maneuvers"]) {
    std::string cells;
    for (const auto& [name, c] : m["channels"].items())
      if (!c["theil_u_max"].is_null())
        cells +=
            fmt::format("{}{} {}/{:g}", cells.empty() ? "" : "  ", name,
                        c["theil_u"].is_null() ? std::string("nan")
                                               : fmt::format("{:.3f}", c["theil_u"].get<double>()),
                        c["theil_u_max"].get<double>());
    fmt::print("  {:<40} {:<6} {}\n", m["maneuver"].get<std::string>(),
               m["passed"].get<bool>() ? "passed" : "FAILED", cells);
  }
  if (a["truth_recovery"].is_object())
    fmt::print("  truth recovery ({} tables): {}\n", a["truth_recovery"]["tables"].size(),
               a["truth_recovery"]["passed"].get<bool>() ? "passed" : "FAILED");
  for (const json& f : a["failures"]) fmt::print("  FAILED {}\n", f.get<std::string>());
}

void print_log(const fs::path& file, bool as_json) {
  const std::vector<db::LineageStep> chain = db::read_lineage(file);
  if (as_json) {
    json steps = json::array();
    for (const db::LineageStep& s : chain) steps.push_back(db::lineage_step_json(s, true));
    std::puts(json{{"file", file.string()}, {"steps", steps}}.dump(2).c_str());
    return;
  }
  fmt::print("{} ({} step(s), newest first)\n", file.string(), chain.size());
  for (std::size_t k = 0; k < chain.size(); ++k) print_step(k + 1, chain[k]);
}

}  // namespace tailsim::cli

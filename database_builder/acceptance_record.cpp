#include "database_builder/acceptance_record.h"

#include <fmt/format.h>

#include "core/hdf5_file.h"
#include "database_builder/table_digest.h"

namespace tailsim::database_builder {
namespace {

constexpr const char* kGroup = "acceptance";
constexpr const char* kSchema = "tailsim-acceptance-record";

std::string maneuver_key(std::size_t i) { return fmt::format("maneuver_{}_json", i); }

nlohmann::json parse(const hdf5::Group& g, const std::string& key) {
  try {
    return nlohmann::json::parse(g.read_string_attribute(key));
  } catch (const nlohmann::json::exception&) {
    throw g.error("attribute '" + key + "' is not JSON",
                  "accept the candidate again: tailsim accept CAMPAIGN.toml FILE");
  }
}

}  // namespace

void write_acceptance_record(const hdf5::Group& root, const AcceptanceRecord& r) {
  const hdf5::Group g = root.exists(kGroup) ? root.open_group(kGroup) : root.create_group(kGroup);
  for (const std::string& name : g.attribute_names()) g.remove_attribute(name);
  g.write_string_attribute("schema", kSchema);
  g.write_string_attribute("schema_version", "1");
  g.write_string_attribute("verdict", r.passed ? "passed" : "failed");
  g.write_string_attribute("campaign_path", r.campaign_path);
  g.write_string_attribute("campaign_name", r.campaign_name);
  g.write_string_attribute("campaign_sha256", r.campaign_sha256);
  g.write_string_attribute("tables_sha256", r.tables_sha256);
  g.write_string_attribute("tailsim_version", r.tailsim_version);
  g.write_string_attribute("failures_json", nlohmann::json(r.failures).dump());
  g.write_string_attribute("truth_recovery_json", r.truth_recovery.dump());
  std::vector<std::string> ids;
  for (const nlohmann::json& m : r.maneuvers) ids.push_back(m.value("maneuver", std::string()));
  g.write_strings_attribute("maneuvers", ids);
  for (std::size_t i = 0; i < r.maneuvers.size(); ++i)
    g.write_string_attribute(maneuver_key(i), r.maneuvers[i].dump());
}

std::optional<AcceptanceRecord> read_acceptance_record(const hdf5::Group& root) {
  if (!root.exists(kGroup) || !root.is_group(kGroup)) return std::nullopt;
  const hdf5::Group g = root.open_group(kGroup);
  if (g.read_string_attribute("schema") != kSchema ||
      g.read_string_attribute("schema_version") != "1")
    throw g.error(
        "not an acceptance record of schema tailsim-acceptance-record 1",
        "accept the candidate again with this tailsim: tailsim accept CAMPAIGN.toml FILE");
  AcceptanceRecord r;
  const std::string verdict = g.read_string_attribute("verdict");
  if (verdict != "passed" && verdict != "failed")
    throw g.error("verdict '" + verdict + "' is neither passed nor failed",
                  "accept the candidate again: tailsim accept CAMPAIGN.toml FILE");
  r.passed = verdict == "passed";
  r.campaign_path = g.read_string_attribute("campaign_path");
  r.campaign_name = g.read_string_attribute("campaign_name");
  r.campaign_sha256 = g.read_string_attribute("campaign_sha256");
  r.tables_sha256 = g.read_string_attribute("tables_sha256");
  r.tailsim_version = g.read_string_attribute("tailsim_version");
  const nlohmann::json failures = parse(g, "failures_json");
  if (!failures.is_array())
    throw g.error("attribute 'failures_json' is not a JSON array",
                  "accept the candidate again: tailsim accept CAMPAIGN.toml FILE");
  for (const nlohmann::json& f : failures)
    r.failures.push_back(f.is_string() ? f.get<std::string>() : f.dump());
  r.truth_recovery = parse(g, "truth_recovery_json");
  const std::vector<std::string> ids = g.read_strings_attribute("maneuvers");
  for (std::size_t i = 0; i < ids.size(); ++i) r.maneuvers.push_back(parse(g, maneuver_key(i)));
  return r;
}

nlohmann::json acceptance_json(const AcceptanceRecord& r) {
  return {{"verdict", r.passed ? "passed" : "failed"},
          {"passed", r.passed},
          {"campaign",
           {{"path", r.campaign_path}, {"name", r.campaign_name}, {"sha256", r.campaign_sha256}}},
          {"tables_sha256", r.tables_sha256},
          {"tailsim_version", r.tailsim_version},
          {"failures", r.failures},
          {"maneuvers", r.maneuvers},
          {"truth_recovery", r.truth_recovery}};
}

std::string acceptance_problem(const hdf5::Group& root) {
  const std::optional<AcceptanceRecord> r = read_acceptance_record(root);
  if (!r) return "it carries no acceptance record";
  if (!r->passed)
    return fmt::format(
        "its acceptance record (campaign {}) says it failed: {}", r->campaign_path,
        r->failures.empty() ? std::string("see 'tailsim db show'") : r->failures.front());
  if (r->tables_sha256 != table_digest(root))
    return fmt::format(
        "its tables changed after acceptance (the record of campaign {} judged tables {}, the "
        "file holds {})",
        r->campaign_path, r->tables_sha256.substr(0, 12), table_digest(root).substr(0, 12));
  return "";
}

}  // namespace tailsim::database_builder

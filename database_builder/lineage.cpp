#include "database_builder/lineage.h"

#include <optional>

#include "core/hdf5_file.h"
#include "database_builder/acceptance_record.h"
#include "database_builder/sha256.h"

namespace tailsim::database_builder {
namespace {

namespace fs = std::filesystem;

std::string text_or_empty(const hdf5::Group& g, const char* name) {
  return g.has_attribute(name) ? g.read_string_attribute(name) : std::string();
}

LineageStep read_step(const hdf5::Group& g) {
  LineageStep s;
  s.operation = text_or_empty(g, "operation");
  if (s.operation.empty()) s.operation = kOperationNotRecorded;
  s.created_utc = text_or_empty(g, "created_utc");
  s.tailsim_version = text_or_empty(g, "tailsim_version");
  const std::string parameters = text_or_empty(g, "parameters_json");
  if (!parameters.empty()) {
    try {
      s.parameters = nlohmann::json::parse(parameters);
    } catch (const nlohmann::json::exception&) {
      throw g.error("attribute 'parameters_json' is not JSON",
                    "rebuild the database; its lineage was damaged");
    }
  }
  s.sha256 = text_or_empty(g, "sha256");
  s.file = text_or_empty(g, "file");
  s.acceptance = text_or_empty(g, "acceptance");
  s.derived_from = {text_or_empty(g, "derived_from_version"),
                    text_or_empty(g, "derived_from_sha256"), text_or_empty(g, "derived_from_file")};
  if (g.exists("provenance") && g.is_group("provenance")) s.provenance = read_provenance(g);
  return s;
}

void write_step(const hdf5::Group& g, const LineageStep& s, bool self) {
  g.write_string_attribute("operation", s.operation);
  g.write_string_attribute("created_utc", s.created_utc);
  g.write_string_attribute("tailsim_version", s.tailsim_version);
  g.write_string_attribute("parameters_json", s.parameters.dump());
  g.write_string_attribute("derived_from_version", s.derived_from.version);
  g.write_string_attribute("derived_from_sha256", s.derived_from.sha256);
  g.write_string_attribute("derived_from_file", s.derived_from.file);
  if (self) return;  // the file's own hash, acceptance and provenance are the file's
  g.write_string_attribute("sha256", s.sha256);
  g.write_string_attribute("file", s.file);
  g.write_string_attribute("acceptance", s.acceptance);
  if (!s.provenance.empty()) {
    const hdf5::Group p = g.create_group("provenance");
    for (const auto& [key, value] : s.provenance) p.write_string_attribute(key, value);
  }
}

std::string acceptance_summary(const hdf5::Group& root) {
  const std::optional<AcceptanceRecord> r = read_acceptance_record(root);
  if (!r) return "not recorded";
  return std::string(r->passed ? "passed" : "failed") + " (campaign " + r->campaign_path +
         ", sha256 " + r->campaign_sha256 + ")";
}

}  // namespace

ProvenanceAttributes read_provenance(const hdf5::Group& root) {
  ProvenanceAttributes out;
  if (!root.exists("provenance") || !root.is_group("provenance")) return out;
  const hdf5::Group g = root.open_group("provenance");
  for (const std::string& name : g.attribute_names())
    out.emplace_back(name, g.read_string_attribute(name));
  return out;
}

std::vector<LineageStep> read_lineage(const fs::path& file) {
  const std::string sha256 = sha256_file(file);
  const hdf5::File f = hdf5::File::open(file);
  const hdf5::Group root = f.root();
  std::vector<LineageStep> chain;
  std::string own_sha256 = sha256, own_file = file.filename().string();
  if (root.has_attribute("release_version")) {
    LineageStep publish;
    publish.operation = kOperationPublish;
    publish.created_utc = text_or_empty(root, "release_created_utc");
    publish.tailsim_version = text_or_empty(root, "release_tailsim_version");
    publish.parameters = {{"version", text_or_empty(root, "release_version")},
                          {"notes", text_or_empty(root, "release_notes")}};
    const std::string accepted = text_or_empty(root, "release_accepted");
    publish.sha256 = sha256;
    publish.file = own_file;
    publish.acceptance = accepted.empty() ? kOperationNotRecorded : accepted;
    own_sha256 = text_or_empty(root, "release_candidate_sha256");
    own_file = text_or_empty(root, "release_candidate_file");
    publish.derived_from = {"", own_sha256, own_file};
    chain.push_back(std::move(publish));
  }
  LineageStep own;
  if (root.exists("lineage") && root.is_group("lineage"))
    own = read_step(root.open_group("lineage"));
  else
    own.operation = kOperationNotRecorded;
  own.sha256 = own_sha256;
  own.file = own_file;
  own.acceptance = acceptance_summary(root);
  own.provenance = read_provenance(root);
  chain.push_back(std::move(own));
  std::string path = "lineage/parent";
  while (root.exists(path) && root.is_group(path)) {
    chain.push_back(read_step(root.open_group(path)));
    path += "/parent";
  }
  return chain;
}

std::vector<LineageStep> reference_lineage(std::string_view spec, std::string_view model) {
  LineageStep s;
  s.operation = kOperationReference;
  s.parameters = {{"model", std::string(model)}};
  s.file = std::string(spec) + " (built-in)";
  s.acceptance = "not recorded";
  return {s};
}

void write_lineage(const hdf5::Group& root, const LineageStep& own,
                   const std::vector<LineageStep>& parents) {
  hdf5::Group g = root.create_group("lineage");
  write_step(g, own, true);
  for (const LineageStep& p : parents) {
    g = g.create_group("parent");
    write_step(g, p, false);
  }
}

nlohmann::json lineage_step_json(const LineageStep& s, bool with_provenance) {
  nlohmann::json j = {{"operation", s.operation},
                      {"created_utc", s.created_utc.empty() ? nlohmann::json(nullptr)
                                                            : nlohmann::json(s.created_utc)},
                      {"tailsim_version", s.tailsim_version},
                      {"parameters", s.parameters},
                      {"sha256", s.sha256},
                      {"file", s.file},
                      {"acceptance", s.acceptance}};
  j["derived_from"] =
      s.derived_from.empty()
          ? nlohmann::json(nullptr)
          : nlohmann::json{{"version", s.derived_from.version.empty()
                                           ? nlohmann::json(nullptr)
                                           : nlohmann::json(s.derived_from.version)},
                           {"sha256", s.derived_from.sha256},
                           {"file", s.derived_from.file}};
  if (with_provenance) {
    nlohmann::json p = nlohmann::json::object();
    for (const auto& [key, value] : s.provenance) p[key] = value;
    j["provenance"] = std::move(p);
  }
  return j;
}

}  // namespace tailsim::database_builder

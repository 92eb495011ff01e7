#include "app/build_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/exit_code.h"
#include "core/hdf5_file.h"
#include "core/units.h"
#include "database_builder/lineage.h"
#include "database_builder/registry_path.h"
#include "database_builder/sha256.h"
#include "tailsim_version.h"
#include "workflows/build_campaign.h"

namespace tailsim::cli {

using namespace database_builder;
using units::kDegree;

namespace {

struct BuildArgs {
  std::string campaign = workflows::kDefaultCampaign;
  std::string out = "candidate.h5";
  bool json = false;
};

int run_build(const BuildArgs& a) {
  database_builder::refuse_output_in_registry(a.out);  // never over a published version
  const std::filesystem::path campaign_path(a.campaign);
  const workflows::Campaign campaign = workflows::read_campaign(campaign_path);
  const BuildResult built = build_database(campaign.inputs);
  ProvenanceAttributes provenance{
      {"tailsim_version", fmt::format("{} ({})", TAILSIM_VERSION_STRING, TAILSIM_GIT_HASH)},
      {"campaign_path", campaign_path.string()},
      {"campaign_sha256", database_builder::sha256_file(campaign_path)}};
  if (campaign.maneuver_paths.empty()) {
    provenance.emplace_back("input_totals_path", campaign.totals_path.string());
    provenance.emplace_back("input_totals_sha256",
                            database_builder::sha256_file(campaign.totals_path));
  }
  for (std::size_t i = 0; i < campaign.maneuver_paths.size(); ++i) {
    provenance.emplace_back(fmt::format("input_maneuver_{}_path", i),
                            campaign.maneuver_paths[i].string());
    provenance.emplace_back(fmt::format("input_maneuver_{}_sha256", i),
                            database_builder::sha256_file(campaign.maneuver_paths[i]));
  }
  provenance.emplace_back("input_section_data_path", campaign.section_data_path.string());
  provenance.emplace_back("input_section_data_sha256",
                          database_builder::sha256_file(campaign.section_data_path));
  provenance.emplace_back("build_options_json", campaign.options_json);
  database_builder::LineageStep step;
  step.operation = database_builder::kOperationBuild;
  step.tailsim_version = fmt::format("{} ({})", TAILSIM_VERSION_STRING, TAILSIM_GIT_HASH);
  step.parameters = {{"campaign", campaign_path.string()},
                     {"campaign_sha256", database_builder::sha256_file(campaign_path)}};
  write_aero_database(
      a.out, built.database, Publish::replace, provenance,
      [&step](const hdf5::Group& root) { database_builder::write_lineage(root, step, {}); });
  if (a.json) {
    nlohmann::ordered_json j;
    j["out"] = a.out;
    j["name"] = built.database.identity().name;
    j["kind"] = std::string(to_string(built.database.identity().kind));
    for (const auto& [k, v] : provenance)
      if (k.ends_with("sha256")) j["inputs"][k] = v;
    for (const auto& c : built.report.configurations)
      j["configurations"].push_back({{"flap_deg", c.flap / kDegree},
                                     {"ct", c.thrust_coefficient},
                                     {"tested", c.tested},
                                     {"eta_t_clean", c.eta_clean},
                                     {"cl_max", c.cl_max},
                                     {"stall_alpha_deg", c.stall_alpha / kDegree}});
    j["elevator_effectiveness"] = {{"trailing_edge_up", built.report.elevator_up_factor},
                                   {"trailing_edge_down", built.report.elevator_down_factor}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("tailsim build: wrote %s (%s, %zu configurations)\n", a.out.c_str(),
                built.database.identity().name.c_str(), built.report.configurations.size());
  }
  return kSuccess;
}

}  // namespace

void add_build_command(CLI::App& app, int& result) {
  auto args = std::make_shared<BuildArgs>();
  CLI::App* cmd = app.add_subcommand(
      "build",
      "Build a candidate aerodynamic database from a campaign (estimated totals, tail "
      "section data, geometry)");
  cmd->add_option(
      "campaign", args->campaign,
      std::string("campaign TOML (default ").append(workflows::kDefaultCampaign).append(")"));
  cmd->add_option("--out", args->out, "candidate database HDF5 file (default candidate.h5)");
  cmd->add_flag("--json", args->json, "write a JSON summary to stdout");
  cmd->callback([args, &result] { result = run_build(*args); });
}

}  // namespace tailsim::cli

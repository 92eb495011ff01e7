#include "app/db_uncertainty_command.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/db_commands.h"
#include "app/exit_code.h"
#include "core/input_error.h"
#include "database_builder/registry_path.h"
#include "workflows/uncertainty_model_file.h"

namespace tailsim::cli {
namespace {

using Json = nlohmann::ordered_json;

struct UncertaintyOptions {
  std::string candidate, model, registry = "tables";
  bool use_default = false, json = false;
};

Json model_json(const workflows::UncertaintyModel& m, const std::string& source) {
  using workflows::UncertainInput;
  Json inputs = Json::array();
  for (std::size_t i = 0; i < workflows::kUncertainInputs; ++i) {
    const auto input = static_cast<UncertainInput>(i);
    inputs.push_back(
        {{"input", workflows::to_string(input)},
         {"unit", workflows::unit_of(input)},
         {"distribution",
          m.inputs[i].distribution == workflows::InputDistribution::normal ? "normal" : "uniform"},
         {"spread", m.inputs[i].spread}});
  }
  Json correlations = Json::array();
  for (std::size_t i = 0; i < workflows::kUncertainInputs; ++i)
    for (std::size_t j = i + 1; j < workflows::kUncertainInputs; ++j)
      if (const double r = m.correlation[i * workflows::kUncertainInputs + j]; r != 0.0)
        correlations.push_back({{"inputs",
                                 {workflows::to_string(static_cast<UncertainInput>(i)),
                                  workflows::to_string(static_cast<UncertainInput>(j))}},
                                {"value", r}});
  return {{"source", source}, {"inputs", inputs}, {"correlations", correlations}};
}

void print(const Json& j, bool json) {
  if (json) {
    std::puts(j.dump(2).c_str());
    return;
  }
  fmt::print("uncertainty model ({})\n", j["source"].get<std::string>());
  for (const Json& i : j["inputs"])
    fmt::print("  {:<24} {:<8} {:.6g} {}\n", i["input"].get<std::string>(),
               i["distribution"].get<std::string>(), i["spread"].get<double>(),
               i["unit"].get<std::string>());
  for (const Json& c : j["correlations"])
    fmt::print("  corr({}, {}) = {}\n", c["inputs"][0].get<std::string>(),
               c["inputs"][1].get<std::string>(), c["value"].get<double>());
}

int run_write(const UncertaintyOptions& o) {
  if (o.use_default == !o.model.empty())
    throw InputError({.channel = "--model"}, "give exactly one of --model FILE.toml and --default",
                     "e.g. tailsim db uncertainty candidate.h5 --default");
  const workflows::UncertaintyModel m = o.use_default ? workflows::default_uncertainty_model()
                                                      : workflows::read_uncertainty_toml(o.model);
  const std::string source = o.use_default ? "default" : o.model;
  workflows::write_uncertainty_into_candidate(o.candidate, m, source);
  print(model_json(m, source), o.json);
  if (!o.json) fmt::print(stderr, "recorded in {}\n", o.candidate);
  return kSuccess;
}

int run_show(const UncertaintyOptions& o) {
  if (o.candidate == "reference") {
    print(model_json(workflows::default_uncertainty_model(), "default"), o.json);
    return kSuccess;
  }
  const auto file = database_builder::resolve_database_spec(o.candidate, o.registry);
  const std::optional<workflows::UncertaintyModel> m = workflows::read_uncertainty_model(file);
  if (!m) {
    print(model_json(workflows::default_uncertainty_model(), "default (none recorded)"), o.json);
    return kSuccess;
  }
  print(model_json(*m, file.string() + ":/uncertainty"), o.json);
  return kSuccess;
}

}  // namespace

void add_db_uncertainty_command(CLI::App& db, int& result) {
  auto o = std::make_shared<UncertaintyOptions>();
  auto* cmd = db.add_subcommand(
      "uncertainty",
      "Record an uncertainty model in a candidate (published with it; docs/risk.md)");
  cmd->add_option("CANDIDATE", o->candidate, "Candidate database .h5")->required();
  cmd->add_option("--model", o->model, "Uncertainty model file (TOML, docs/risk.md)");
  cmd->add_flag("--default", o->use_default, "Record the documented default model");
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, &result] { result = run_write(*o); });
  auto s = std::make_shared<UncertaintyOptions>();
  auto* show = db.add_subcommand("uncertainty-show",
                                 "Print the uncertainty model a database records (or the default)");
  show->add_option("VERSION", s->candidate, "reference, a version X.Y.Z or a database .h5")
      ->required();
  add_registry_option(*show, s->registry);
  show->add_flag("--json", s->json, "Write one JSON document to stdout");
  show->callback([s, &result] { result = run_show(*s); });
}

}  // namespace tailsim::cli

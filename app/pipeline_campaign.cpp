#include "app/pipeline_campaign.h"

#include <fmt/format.h>

#include "app/toml_reader.h"
#include "core/units.h"

namespace tailsim::cli {

PipelineCampaign read_pipeline_campaign(const std::filesystem::path& path) {
  const TomlReader r(path);
  const toml::table root = r.parse("docs/pipeline.md");
  r.known(root, {"campaign", "truth", "sensors", "biases", "turbulence", "pipeline", "acceptance",
                 "maneuver"},
          "the pipeline campaign");
  PipelineCampaign c;
  c.path = path;

  const toml::table& info = r.table(root, "campaign");
  c.name = *r.text(info, "name", true);
  c.description = r.text(info, "description").value_or("");
  c.synthetic = r.boolean(info, "synthetic").value_or(false);

  const toml::table& truth = r.table(root, "truth", false);
  r.known(truth, {"database", "kind", "file", "source", "description"}, "[truth]");
  if (const auto kind = r.text(truth, "kind")) {
    if (*kind == "reference") {
      c.truth = "reference";
    } else if (*kind == "file") {
      c.truth = r.relative(*r.text(truth, "file", true)).string();
    } else {
      r.fail(truth.get("kind")->source(), "kind", fmt::format("unknown truth kind '{}'", *kind),
             "write kind = \"reference\" or kind = \"file\" with file = \"truth.h5\"");
    }
  }

  const toml::table& p = r.table(root, "pipeline");
  r.known(p, {"build", "nasa_folder", "nasa"}, "[pipeline]");
  c.build = r.relative(*r.text(p, "build", true));
  if (const auto folder = r.text(p, "nasa_folder")) c.nasa_folder = r.relative(*folder);
  for (const toml::table* n : r.tables(p, "nasa", false)) {
    r.known(*n, {"file", "model"}, "[[pipeline.nasa]]");
    c.nasa.push_back({*r.text(*n, "file", true), *r.text(*n, "model", true)});
  }

  const toml::table& acceptance = r.table(root, "acceptance");
  r.known(acceptance, {"longitudinal", "lateral", "peaks", "truth_recovery"}, "[acceptance]");
  for (const char* axis : {"longitudinal", "lateral"}) {
    const toml::table& a = r.table(acceptance, axis);
    r.known(a, {"theil_u_max"}, fmt::format("[acceptance.{}]", axis));
    const toml::table& limits = r.table(a, "theil_u_max");
    for (const auto& [channel, node] : limits) {
      const auto v = node.value<double>();
      if (!v || !(*v > 0.0))
        r.fail(node.source(), std::string(channel.str()), "a Theil U limit is not a positive number",
               "write channel = 0.10");
      c.theil_u_max[axis][std::string(channel.str())] = *v;
    }
  }
  const toml::table& peaks = r.table(acceptance, "peaks", false);
  if (!peaks.empty()) {
    r.known(peaks, {"trim_alpha_deg", "peak_alpha_deg", "peak_time_s"}, "[acceptance.peaks]");
    c.peaks = PeakLimits{r.need(peaks, "trim_alpha_deg") * units::kDegree,
                         r.need(peaks, "peak_alpha_deg") * units::kDegree,
                         r.need(peaks, "peak_time_s")};
  }
  const toml::table& recovery = r.table(acceptance, "truth_recovery", false);
  if (!recovery.empty()) {
    r.known(recovery, {"max_abs"}, "[acceptance.truth_recovery]");
    for (const auto& [table, node] : r.table(recovery, "max_abs")) {
      const auto v = node.value<double>();
      if (!v || !(*v > 0.0))
        r.fail(node.source(), std::string(table.str()), "a recovery bound is not a positive number",
               "write \"wing_body/CZ_wb\" = 0.05 (in the table's unit)");
      c.recovery_max_abs[std::string("/").append(table.str())] = *v;
    }
  }

  for (const toml::table* m : r.tables(root, "maneuver")) {
    // The generator's descriptive keys (inputs, configuration) are the files' metadata too;
    // only the split, axis and file matter here.
    r.known(*m, {"id", "file", "split", "axis", "elevator_input", "aileron_input", "rudder_input",
                 "flap_deg", "thrust_coefficient", "ice", "kcas_kt"},
            "[[maneuver]]");
    PipelineManeuver pm;
    pm.id = *r.text(*m, "id", true);
    pm.file = r.relative(*r.text(*m, "file", true));
    const std::string split = *r.text(*m, "split", true);
    if (split != "estimation" && split != "validation")
      r.fail(m->get("split")->source(), "split", fmt::format("unknown split '{}'", split),
             "write split = \"estimation\" or \"validation\"");
    pm.validation = split == "validation";
    pm.axis = *r.text(*m, "axis", true);
    if (pm.axis != "longitudinal" && pm.axis != "lateral" && pm.axis != "combined")
      r.fail(m->get("axis")->source(), "axis", fmt::format("unknown axis '{}'", pm.axis),
             "write longitudinal, lateral or combined");
    if (!std::filesystem::is_regular_file(pm.file))
      r.fail(m->get("file")->source(), "file",
             fmt::format("maneuver file {} does not exist", pm.file.string()),
             "regenerate the campaign or fix the path (relative to the campaign file)");
    c.maneuvers.push_back(std::move(pm));
  }
  return c;
}

}  // namespace tailsim::cli

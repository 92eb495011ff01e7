#include "workflows/pipeline_campaign.h"

#include <fmt/format.h>

#include "core/units.h"
#include "simulator/replay.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

// A channel the replay compares (maneuver_replay.h): a simulator output or ax, ay, az.
bool replayed_channel(std::string_view name) {
  return simulator::output_channel(name).has_value() || name == "ax" || name == "ay" ||
         name == "az";
}

}  // namespace

std::vector<std::string> default_primary_channels(const std::string& axis) {
  if (axis == "lateral") return {"beta", "p", "r"};
  return {"alpha", "q", "theta"};
}

PipelineCampaign read_pipeline_campaign(const std::filesystem::path& path) {
  const TomlReader r(path);
  const toml::table root = r.parse("docs/pipeline.md");
  r.known(root,
          {"campaign", "truth", "sensors", "biases", "turbulence", "pipeline", "acceptance",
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
  r.known(p, {"build", "nasa_folder", "nasa", "replay_start", "start_window_max_s", "tune"},
          "[pipeline]");
  c.build = r.relative(*r.text(p, "build", true));
  const std::string start = r.text(p, "replay_start").value_or("measured");
  if (start == "window") {
    StartWindowOptions w;
    w.max_duration = r.number(p, "start_window_max_s").value_or(w.max_duration);
    if (!(w.max_duration >= w.min_duration && w.max_duration <= 60.0))
      r.fail(p.get("start_window_max_s")->source(), "start_window_max_s",
             fmt::format("a start window of {:g} s", w.max_duration),
             fmt::format("give {:g} .. 60 s", w.min_duration));
    c.replay_start.window = w;
  } else if (start != "measured") {
    r.fail(p.get("replay_start")->source(), "replay_start",
           fmt::format("unknown replay start '{}'", start),
           "write replay_start = \"measured\" or \"window\"");
  } else if (p.contains("start_window_max_s")) {
    r.fail(p.get("start_window_max_s")->source(), "start_window_max_s",
           "a start window for replays that start from the measured first sample",
           "write replay_start = \"window\" or drop the key");
  }
  const toml::table& tune = r.table(p, "tune", false);
  if (!tune.empty()) {
    r.known(tune, {"params"}, "[pipeline.tune]");
    c.tune = TuneStep{*r.text(tune, "params", true)};
  }
  if (const auto folder = r.text(p, "nasa_folder")) c.nasa_folder = r.relative(*folder);
  for (const toml::table* n : r.tables(p, "nasa", false)) {
    r.known(*n, {"file", "model"}, "[[pipeline.nasa]]");
    c.nasa.push_back({*r.text(*n, "file", true), *r.text(*n, "model", true)});
  }

  const toml::table& acceptance = r.table(root, "acceptance");
  r.known(acceptance, {"longitudinal", "lateral", "peaks", "truth_recovery"}, "[acceptance]");
  for (const char* axis : {"longitudinal", "lateral"}) {
    const toml::table& a = r.table(acceptance, axis);
    const std::string where = fmt::format("[acceptance.{}]", axis);
    r.known(a, {"theil_u_max", "primary_channels", "mean_theil_u_max", "below_reference"}, where);
    const auto channel_named = [&](const toml::node& node, std::string_view channel) {
      if (!replayed_channel(channel))
        r.fail(node.source(), std::string(channel),
               fmt::format("{} names channel '{}', which no replay compares", where, channel),
               "use a replayed channel: V alpha beta p q r phi theta psi alt ax ay az");
    };
    for (const auto& [channel, node] : r.table(a, "theil_u_max", false)) {
      const auto v = node.value<double>();
      if (!v || !(*v > 0.0))
        r.fail(node.source(), std::string(channel.str()),
               "a Theil U limit is not a positive number", "write channel = 0.10");
      channel_named(node, channel.str());
      c.theil_u_max[axis][std::string(channel.str())] = *v;
    }
    MeanTheilLimit mean;
    if (const toml::array* list = a["primary_channels"].as_array()) {
      for (const toml::node& n : *list) {
        const auto name = n.value<std::string>();
        if (!name)
          r.fail(n.source(), "primary_channels", "a channel name is not a string",
                 "write primary_channels = [\"alpha\", \"q\", \"theta\"]");
        channel_named(n, *name);
        mean.channels.push_back(*name);
      }
      if (mean.channels.empty())
        r.fail(a.get("primary_channels")->source(), "primary_channels", "no primary channels",
               "name at least one channel");
    } else if (a.contains("primary_channels")) {
      r.fail(a.get("primary_channels")->source(), "primary_channels", "not an array of names",
             "write primary_channels = [\"alpha\", \"q\", \"theta\"]");
    } else {
      mean.channels = default_primary_channels(axis);
    }
    mean.max = r.number(a, "mean_theil_u_max");
    if (mean.max && !(*mean.max > 0.0))
      r.fail(a.get("mean_theil_u_max")->source(), "mean_theil_u_max",
             "a Theil U limit is not a positive number", "write mean_theil_u_max = 0.12");
    mean.below_reference = r.boolean(a, "below_reference").value_or(false);
    if (c.theil_u_max[axis].empty() && !mean.max && !mean.below_reference)
      r.fail(a.source(), "theil_u_max", fmt::format("{} sets no limit", where),
             "give theil_u_max per channel, mean_theil_u_max or below_reference = true");
    c.mean_theil_u[axis] = std::move(mean);
  }
  const toml::table& peaks = r.table(acceptance, "peaks", false);
  if (!peaks.empty()) {
    r.known(peaks, {"trim_alpha_deg", "peak_alpha_deg", "peak_time_s"}, "[acceptance.peaks]");
    c.peaks =
        PeakLimits{r.need(peaks, "trim_alpha_deg") * units::kDegree,
                   r.need(peaks, "peak_alpha_deg") * units::kDegree, r.need(peaks, "peak_time_s")};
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
    r.known(*m,
            {"id", "file", "split", "axis", "elevator_input", "aileron_input", "rudder_input",
             "flap_deg", "thrust_coefficient", "ice", "kcas_kt", "notes"},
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
    if (const auto flap = r.number(*m, "flap_deg")) pm.flap = *flap * units::kDegree;
    pm.thrust_coefficient = r.number(*m, "thrust_coefficient");
    if (const auto ice = r.text(*m, "ice")) {
      pm.ice = parse_ice_state(*ice);
      if (!pm.ice)
        r.fail(m->get("ice")->source(), "ice", fmt::format("unknown ice state '{}'", *ice),
               "write ice = \"clean\" or \"iced\"");
    }
    for (const PipelineManeuver& other : c.maneuvers)
      if (other.id == pm.id)
        r.fail(m->get("id")->source(), "id", fmt::format("maneuver id '{}' is listed twice", pm.id),
               "give every [[maneuver]] its own id");
    if (!std::filesystem::is_regular_file(pm.file))
      r.fail(m->get("file")->source(), "file",
             fmt::format("maneuver file {} does not exist", pm.file.string()),
             c.synthetic ? "regenerate the campaign or fix the path (relative to the campaign file)"
                         : "put the flight data where the path (relative to the campaign file) "
                           "says, or fix the path");
    c.maneuvers.push_back(std::move(pm));
  }
  return c;
}

}  // namespace tailsim::workflows

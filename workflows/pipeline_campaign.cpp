#include "workflows/pipeline_campaign.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/units.h"
#include "simulator/replay.h"
#include "synthetic/builtin_reference.h"
#include "workflows/output_error_fit.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

// The allowed range of every number in a pipeline campaign, in the file's units. The
// limits are fractions (Theil U is 0 for a perfect replay, 1 for none), the generator's
// record sections ([campaign], [sensors], [biases], [turbulence]) generous bounds on a
// flight-test instrumentation and day; docs/pipeline.md "Allowed ranges" states them.
struct PipelineCampaignRanges {
  Range seed{0.0, 4294967295.0, ""};
  Range sample_rate{1.0, 1000.0, "Hz"};
  Range altitude{-1500.0, 15000.0, "m"};
  Range noise_airspeed{0.0, 10.0, "m/s"};
  Range noise_angle{0.0, 5.0, "deg"};  // alpha_beta, phi_theta, surfaces
  Range noise_heading{0.0, 10.0, "deg"};
  Range noise_rate{0.0, 10.0, "deg/s"};
  Range noise_acceleration{0.0, 5.0, "m/s^2"};
  Range noise_altitude{0.0, 100.0, "m"};
  Range bias_acceleration{-5.0, 5.0, "m/s^2"};
  Range bias_rate{-10.0, 10.0, "deg/s"};
  Range correlation_time{0.01, 100.0, "s"};
  Range turbulence_surface{0.0, 10.0, "deg"};
  Range start_window_max_hi{0.0, 60.0, "s"};  // lo: the window's shortest
  Range theil_u{0.001, 1.0, ""};
  Range trim_alpha{0.01, 10.0, "deg"};
  Range peak_alpha{0.01, 10.0, "deg"};
  Range peak_time{0.001, 10.0, "s"};
  Range recovery{1e-6, 1000.0, "(the table's unit)"};
  Range flap{-15.0, 60.0, "deg"};
  Range thrust_coefficient{-1.0, 2.0, ""};
  Range airspeed{10.0, 400.0, "kt"};
};
constexpr PipelineCampaignRanges kRange{};

// The replayed channels of an axis: its limits and primary channels name these.
std::vector<std::string_view> axis_channels(std::string_view axis) {
  if (axis == "lateral") return {"beta", "p", "r", "phi", "psi", "ay"};
  return {"V", "alpha", "q", "theta", "alt", "ax", "az"};
}

// A channel some replay compares (maneuver_replay.h): a simulator output or ax, ay, az.
bool replayed_channel(std::string_view name) {
  return simulator::output_channel(name).has_value() || name == "ax" || name == "ay" ||
         name == "az";
}

// The number tables of the generator's record sections: read and checked, not used here.
struct RecordNumber {
  const char* key;
  Range range;
};

void record_section(const TomlReader& r, const toml::table& root, const char* name,
                    const std::vector<RecordNumber>& numbers) {
  const toml::table& t = r.table(root, name, false);
  std::vector<std::string_view> keys;
  for (const RecordNumber& n : numbers) keys.push_back(n.key);
  r.known(t, keys, fmt::format("[{}]", name));
  for (const RecordNumber& n : numbers) r.number_in(t, n.key, n.range);
}

}  // namespace

std::vector<std::string> default_primary_channels(const std::string& axis) {
  if (axis == "lateral") return {"beta", "p", "r"};
  return {"alpha", "q", "theta"};
}

PipelineCampaign read_pipeline_campaign(const std::filesystem::path& path) {
  const TomlReader r(path, "docs/pipeline.md");
  const toml::table root = r.parse();
  r.known(root,
          {"campaign", "truth", "sensors", "biases", "turbulence", "pipeline", "acceptance",
           "maneuver"},
          "the pipeline campaign");
  PipelineCampaign c;
  c.path = path;

  const toml::table& info = r.table(root, "campaign");
  r.known(info,
          {"name", "description", "synthetic", "generator", "seed", "sample_rate_hz", "altitude_m",
           "format"},
          "[campaign]");
  c.name = *r.text(info, "name", true);
  c.description = r.text(info, "description").value_or("");
  c.synthetic = r.boolean(info, "synthetic").value_or(false);
  r.text(info, "generator");
  r.text(info, "format");
  r.number_in(info, "seed", kRange.seed);
  r.number_in(info, "sample_rate_hz", kRange.sample_rate);
  r.number_in(info, "altitude_m", kRange.altitude);
  record_section(r, root, "sensors",
                 {{"airspeed_m_s", kRange.noise_airspeed},
                  {"alpha_beta_deg", kRange.noise_angle},
                  {"rates_deg_s", kRange.noise_rate},
                  {"phi_theta_deg", kRange.noise_angle},
                  {"psi_deg", kRange.noise_heading},
                  {"accelerations_m_s2", kRange.noise_acceleration},
                  {"surfaces_deg", kRange.noise_angle},
                  {"altitude_m", kRange.noise_altitude}});
  record_section(r, root, "biases",
                 {{"ax_m_s2", kRange.bias_acceleration},
                  {"ay_m_s2", kRange.bias_acceleration},
                  {"az_m_s2", kRange.bias_acceleration},
                  {"p_deg_s", kRange.bias_rate},
                  {"q_deg_s", kRange.bias_rate},
                  {"r_deg_s", kRange.bias_rate}});
  record_section(r, root, "turbulence",
                 {{"correlation_time_s", kRange.correlation_time},
                  {"elevator_deg", kRange.turbulence_surface},
                  {"aileron_deg", kRange.turbulence_surface},
                  {"rudder_deg", kRange.turbulence_surface}});

  const toml::table& truth = r.table(root, "truth", false);
  r.known(truth, {"database", "kind", "file", "source", "description"}, "[truth]");
  if (const auto kind = r.text(truth, "kind")) {
    if (*kind == "reference") {
      // The built-in reference the campaign names (database), the Twin Otter's without one.
      const std::string name = r.text(truth, "database").value_or("reference");
      const std::optional<std::string> spec = synthetic::builtin_reference_spec(name);
      if (!spec)
        r.fail(truth.get("database")->source(), "database",
               fmt::format("no built-in reference database '{}'", name),
               "write database = \"reference-twin-otter\" or \"reference-trainer\", or kind = "
               "\"file\" with file = \"truth.h5\"");
      c.truth = *spec;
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
    Range window = kRange.start_window_max_hi;
    window.lo = w.min_duration;
    w.max_duration = r.number_in(p, "start_window_max_s", window).value_or(w.max_duration);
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
    if (!is_output_error_model(c.nasa.back().model))
      r.fail(n->get("model")->source(), "model",
             fmt::format("unknown output-error model '{}'", c.nasa.back().model),
             "write model = \"sidpac-lat\", \"sidpac-lon\", \"lat\" or \"lon\"");
  }

  const toml::table& acceptance = r.table(root, "acceptance");
  r.known(acceptance, {"longitudinal", "lateral", "peaks", "truth_recovery"}, "[acceptance]");
  for (const char* axis : {"longitudinal", "lateral"}) {
    const toml::table& a = r.table(acceptance, axis);
    const std::string where = fmt::format("[acceptance.{}]", axis);
    r.known(a, {"theil_u_max", "primary_channels", "mean_theil_u_max", "below_reference"}, where);
    const std::vector<std::string_view> channels = axis_channels(axis);
    const auto channel_named = [&](const toml::node& node, std::string_view channel) {
      if (std::find(channels.begin(), channels.end(), channel) != channels.end()) return;
      r.fail(node.source(), std::string(channel),
             replayed_channel(channel)
                 ? fmt::format("{} names channel '{}', which is not a channel of the {} axis",
                               where, channel, axis)
                 : fmt::format("{} names channel '{}', which no replay compares", where, channel),
             fmt::format("use a channel of the {} axis: {}", axis, fmt::join(channels, " ")));
    };
    for (const auto& [channel, node] : r.table(a, "theil_u_max", false)) {
      channel_named(node, channel.str());
      c.theil_u_max[axis][std::string(channel.str())] =
          r.value_in(node, std::string(channel.str()), kRange.theil_u);
    }
    MeanTheilLimit mean;
    if (const toml::array* list = a["primary_channels"].as_array()) {
      for (const toml::node& n : *list) {
        const auto name = n.value<std::string>();
        if (!name)
          r.fail(n.source(), "primary_channels", "a channel name is not a string",
                 "write primary_channels = [\"alpha\", \"q\", \"theta\"]");
        channel_named(n, *name);
        if (std::find(mean.channels.begin(), mean.channels.end(), *name) != mean.channels.end())
          r.fail(n.source(), "primary_channels",
                 fmt::format("{} lists primary channel '{}' twice", where, *name),
                 "list each channel once");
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
    mean.max = r.number_in(a, "mean_theil_u_max", kRange.theil_u);
    mean.below_reference = r.boolean(a, "below_reference").value_or(false);
    if (c.theil_u_max[axis].empty() && !mean.max && !mean.below_reference)
      r.fail(a.source(), "theil_u_max", fmt::format("{} sets no limit", where),
             "give theil_u_max per channel, mean_theil_u_max or below_reference = true");
    c.mean_theil_u[axis] = std::move(mean);
  }
  const toml::table& peaks = r.table(acceptance, "peaks", false);
  if (!peaks.empty()) {
    r.known(peaks, {"trim_alpha_deg", "peak_alpha_deg", "peak_time_s"}, "[acceptance.peaks]");
    c.peaks = PeakLimits{r.need_in(peaks, "trim_alpha_deg", kRange.trim_alpha) * units::kDegree,
                         r.need_in(peaks, "peak_alpha_deg", kRange.peak_alpha) * units::kDegree,
                         r.need_in(peaks, "peak_time_s", kRange.peak_time)};
  }
  const toml::table& recovery = r.table(acceptance, "truth_recovery", false);
  if (!recovery.empty()) {
    r.known(recovery, {"max_abs"}, "[acceptance.truth_recovery]");
    for (const auto& [table, node] : r.table(recovery, "max_abs"))
      c.recovery_max_abs[std::string("/").append(table.str())] =
          r.value_in(node, std::string(table.str()), kRange.recovery);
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
    if (const auto flap = r.number_in(*m, "flap_deg", kRange.flap))
      pm.flap = *flap * units::kDegree;
    pm.thrust_coefficient = r.number_in(*m, "thrust_coefficient", kRange.thrust_coefficient);
    r.number_in(*m, "kcas_kt", kRange.airspeed);  // descriptive (the record has the speed)
    for (const char* input : {"elevator_input", "aileron_input", "rudder_input", "notes"})
      r.text(*m, input);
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

#include "workflows/sim_case.h"

#include <fmt/format.h>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "core/input_error.h"
#include "core/units.h"
#include "workflows/toml_reader.h"

namespace tailsim::workflows {
namespace {

[[noreturn]] void fail(const std::string& file, const toml::source_region& where,
                       const std::string& key, const std::string& problem, const std::string& fix) {
  TomlReader(file).fail(where, key, problem, fix);
}

void from_json(const nlohmann::json& j, toml::table& out);

toml::array array_from_json(const nlohmann::json& j) {
  toml::array a;
  for (const auto& e : j) {
    if (e.is_array()) {
      a.push_back(array_from_json(e));
    } else if (e.is_object()) {
      toml::table t;
      from_json(e, t);
      a.push_back(std::move(t));
    } else if (e.is_number()) {
      a.push_back(e.get<double>());
    } else if (e.is_string()) {
      a.push_back(e.get<std::string>());
    } else if (e.is_boolean()) {
      a.push_back(e.get<bool>());
    } else {
      a.push_back(std::string("null"));
    }
  }
  return a;
}

void from_json(const nlohmann::json& j, toml::table& out) {
  for (const auto& [key, value] : j.items()) {
    if (value.is_object()) {
      toml::table t;
      from_json(value, t);
      out.insert(key, std::move(t));
    } else if (value.is_array()) {
      out.insert(key, array_from_json(value));
    } else if (value.is_number()) {
      out.insert(key, value.get<double>());
    } else if (value.is_string()) {
      out.insert(key, value.get<std::string>());
    } else if (value.is_boolean()) {
      out.insert(key, value.get<bool>());
    } else {
      out.insert(key, std::string("null"));
    }
  }
}

toml::table parse(const std::string& file) {
  const bool json = file.size() >= 5 && file.substr(file.size() - 5) == ".json";
  std::ifstream in(file);
  if (!in)
    throw InputError(InputLocation{.file = file}, "cannot open the case file",
                     "check the path given to --case");
  if (!json) {
    try {
      return toml::parse(in, file);
    } catch (const toml::parse_error& e) {
      fail(file, e.source(), {}, std::string(e.description()),
           "fix the TOML syntax (docs/simulator.md shows a case file)");
    }
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    fail(file, {}, {}, std::string("JSON syntax: ").append(e.what()),
         "fix the JSON syntax (docs/simulator.md shows a case file)");
  }
  if (!j.is_object())
    fail(file, {}, {}, "the case file is not a JSON object", "write {\"trim\": {...}, ...}");
  toml::table t;
  from_json(j, t);
  return t;
}

void reject_unknown(const std::string& file, const toml::table& table,
                    const std::vector<std::string_view>& known, const std::string& where) {
  TomlReader(file).known(table, known, where);
}

double number(const std::string& file, const toml::node& node, const std::string& key) {
  const std::optional<double> v = node.value<double>();
  if (!v || !std::isfinite(*v) || node.is_boolean() || node.is_string())
    fail(file, node.source(), key, fmt::format("{} is not a finite number", key), "write a number");
  return *v;
}

CaseTable table(const std::string& file, const toml::node& node, const std::string& key,
                double scale) {
  const std::string fix = fmt::format("write {} as [[t_s, value], ...] with increasing t", key);
  const toml::array* rows = node.as_array();
  if (!rows || rows->empty())
    fail(file, node.source(), key, key + " is not a non-empty array", fix);
  CaseTable t;
  for (const toml::node& row : *rows) {
    const toml::array* pair = row.as_array();
    if (!pair || pair->size() != 2)
      fail(file, row.source(), key, fmt::format("{} has a row that is not [t, value]", key), fix);
    const double time = number(file, *pair->get(0), key), value = number(file, *pair->get(1), key);
    if (!t.times.empty() && !(time > t.times.back()))
      fail(file, row.source(), key, fmt::format("{}: time {} s does not increase", key, time), fix);
    t.times.push_back(time);
    t.values.push_back(value * scale);
  }
  return t;
}

}  // namespace

SimCase read_sim_case(const std::string& file) {
  const toml::table root = parse(file);
  reject_unknown(file, root, {"trim", "inputs", "duration_s", "output_rate_hz"}, "the case file");
  SimCase c;
  c.path = file;

  const toml::table* trim = root["trim"].as_table();
  if (!trim)
    fail(file, root.source(), "trim", "the case has no [trim] table",
         "add [trim] with kcas or ktas and alt_ft");
  reject_unknown(file, *trim,
                 {"kcas", "ktas", "alt_ft", "flap_deg", "ice", "weight_lb", "gamma_deg"}, "[trim]");
  for (const auto& [key, node] : *trim) {
    const std::string k(key.str());
    if (k == "ice") {
      const std::optional<std::string> s = node.value<std::string>();
      if (s == "clean") {
        c.ice = IceState::clean;
      } else if (s == "iced") {
        c.ice = IceState::iced;
      } else {
        fail(file, node.source(), k, "ice is not \"clean\" or \"iced\"",
             "write ice = \"clean\" or \"iced\"");
      }
      continue;
    }
    const double v = number(file, node, k);
    if (k == "kcas") c.calibrated_airspeed = v * units::kKnot;
    if (k == "ktas") c.true_airspeed = v * units::kKnot;
    if (k == "alt_ft") c.altitude = v * units::kFoot;
    if (k == "flap_deg") c.flap = units::deg_to_rad(v);
    if (k == "weight_lb") c.mass = v * units::kPoundMass;
    if (k == "gamma_deg") c.flight_path_angle = units::deg_to_rad(v);
    if ((k == "kcas" || k == "ktas" || k == "weight_lb") && !(v > 0.0))
      fail(file, node.source(), k, fmt::format("{} must be positive", k),
           "write a positive number");
  }
  if (c.calibrated_airspeed.has_value() == c.true_airspeed.has_value())
    fail(file, trim->source(), "kcas", "[trim] needs exactly one of kcas and ktas",
         "give the airspeed as kcas or as ktas");
  if (!trim->contains("alt_ft"))
    fail(file, trim->source(), "alt_ft", "[trim] has no alt_ft", "give the altitude in ft");

  if (const toml::node* d = root.get("duration_s")) {
    c.duration = number(file, *d, "duration_s");
    if (!(c.duration > 0.0))
      fail(file, d->source(), "duration_s", "duration_s must be positive",
           "write the run length in s");
  } else {
    fail(file, root.source(), "duration_s", "the case has no duration_s",
         "give the run length in s");
  }
  if (const toml::node* r = root.get("output_rate_hz")) {
    c.output_rate_hz = number(file, *r, "output_rate_hz");
    if (!(c.output_rate_hz > 0.0 && c.output_rate_hz <= 1000.0))
      fail(file, r->source(), "output_rate_hz", "output_rate_hz must be in (0, 1000]",
           "write an output rate in Hz");
  }

  if (const toml::node* node = root.get("inputs")) {
    const toml::table* in = node->as_table();
    if (!in) fail(file, node->source(), "inputs", "inputs is not a table", "write [inputs]");
    reject_unknown(
        file, *in,
        {"elevator_deg", "stick_force_lbf", "load_factor", "aileron_deg", "rudder_deg", "ct"},
        "[inputs]");
    int pitch_inputs = 0;
    for (const auto& [key, value] : *in) {
      const std::string k(key.str());
      using simulator::PitchInputMode;
      if (k == "elevator_deg")
        c.mode = PitchInputMode::elevator, c.pitch = table(file, value, k, units::kDegree),
        ++pitch_inputs;
      if (k == "stick_force_lbf")
        c.mode = PitchInputMode::stick_force, c.pitch = table(file, value, k, units::kPoundForce),
        ++pitch_inputs;
      if (k == "load_factor")
        c.mode = PitchInputMode::load_factor, c.pitch = table(file, value, k, 1.0), ++pitch_inputs;
      if (k == "aileron_deg") c.aileron = table(file, value, k, units::kDegree);
      if (k == "rudder_deg") c.rudder = table(file, value, k, units::kDegree);
      if (k == "ct") c.thrust_coefficient = table(file, value, k, 1.0);
    }
    if (pitch_inputs > 1)
      fail(file, in->source(), "inputs",
           "[inputs] has more than one of elevator_deg, stick_force_lbf and load_factor",
           "give one pitch input");
  }
  return c;
}

}  // namespace tailsim::workflows

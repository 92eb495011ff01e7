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

// The allowed range of every number in a case file, in the file's units: generous for any
// small or medium aircraft, not tuned to the Twin Otter. docs/simulator.md "Case files"
// states them and why.
struct SimCaseRanges {
  Range airspeed{10.0, 400.0, "kt"};       // kcas, ktas
  Range altitude{-5000.0, 49000.0, "ft"};  // -1500 .. 15000 m
  Range flap{-15.0, 60.0, "deg"};
  Range weight{1.0, 330000.0, "lb"};  // 0.45 kg .. 150 t
  Range flight_path_angle{-45.0, 45.0, "deg"};
  Range duration{0.01, 3600.0, "s"};
  Range output_rate{0.1, 1000.0, "Hz"};
  Range time{0.0, 3600.0, "s"};       // input table times
  Range surface{-60.0, 60.0, "deg"};  // elevator, aileron, rudder increments
  Range stick_force{-300.0, 300.0, "lbf"};
  Range load_factor{-5.0, 10.0, ""};
  Range thrust_coefficient{-1.0, 2.0, ""};
};
constexpr SimCaseRanges kRange{};
// Output samples of a run, duration x rate + 1: an hour at 100 Hz, about 90 MB in memory
// and a second of run time (3600 s at 1000 Hz, 3.6 million samples, would be about 0.9 GB).
constexpr long kMaxSamples = 360001;

constexpr const char* kDocs = "docs/simulator.md";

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

toml::table parse(const TomlReader& r) {
  const std::string file = r.file();
  const bool json = file.size() >= 5 && file.substr(file.size() - 5) == ".json";
  std::ifstream in(file);
  if (!in)
    throw InputError(InputLocation{.file = file}, "cannot open the case file",
                     "check the path given to --case");
  if (!json) {
    try {
      return toml::parse(in, file);
    } catch (const toml::parse_error& e) {
      r.fail(e.source(), {}, std::string(e.description()),
             "fix the TOML syntax (docs/simulator.md shows a case file)");
    }
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    r.fail({}, {}, std::string("JSON syntax: ").append(e.what()),
           "fix the JSON syntax (docs/simulator.md shows a case file)");
  }
  if (!j.is_object())
    r.fail({}, {}, "the case file is not a JSON object", "write {\"trim\": {...}, ...}");
  toml::table t;
  from_json(j, t);
  return t;
}

CaseTable table(const TomlReader& r, const toml::node& node, const std::string& key,
                const Range& range, double scale) {
  const std::string fix = fmt::format("write {} as [[t_s, value], ...] with increasing t", key);
  const toml::array* rows = node.as_array();
  if (!rows || rows->empty()) r.fail(node.source(), key, key + " is not a non-empty array", fix);
  CaseTable t;
  for (const toml::node& row : *rows) {
    const toml::array* pair = row.as_array();
    if (!pair || pair->size() != 2)
      r.fail(row.source(), key, fmt::format("{} has a row that is not [t, value]", key), fix);
    const double time = r.value_in(*pair->get(0), key + " time", kRange.time);
    const double value = r.value_in(*pair->get(1), key, range);
    if (!t.times.empty() && !(time > t.times.back()))
      r.fail(row.source(), key, fmt::format("{}: time {} s does not increase", key, time), fix);
    t.times.push_back(time);
    t.values.push_back(value * scale);
  }
  return t;
}

}  // namespace

SimCase read_sim_case(const std::string& file) {
  const TomlReader r(file, kDocs);
  const toml::table root = parse(r);
  r.known(root, {"trim", "inputs", "duration_s", "output_rate_hz"}, "the case file");
  SimCase c;
  c.path = file;

  const toml::node* trim_node = root.get("trim");
  const toml::table* trim = trim_node ? trim_node->as_table() : nullptr;
  if (!trim)
    r.fail(trim_node ? trim_node->source() : root.source(), "trim", "the case has no [trim] table",
           "add [trim] with kcas or ktas and alt_ft");
  r.known(*trim, {"kcas", "ktas", "alt_ft", "flap_deg", "ice", "weight_lb", "gamma_deg"}, "[trim]");
  if (const auto ice = r.text(*trim, "ice")) {
    if (*ice == "clean") {
      c.ice = IceState::clean;
    } else if (*ice == "iced") {
      c.ice = IceState::iced;
    } else {
      r.fail(trim->get("ice")->source(), "ice", fmt::format("unknown ice state '{}'", *ice),
             "write ice = \"clean\" or \"iced\"");
    }
  }
  if (const auto v = r.number_in(*trim, "kcas", kRange.airspeed))
    c.calibrated_airspeed = *v * units::kKnot;
  if (const auto v = r.number_in(*trim, "ktas", kRange.airspeed))
    c.true_airspeed = *v * units::kKnot;
  if (c.calibrated_airspeed.has_value() == c.true_airspeed.has_value())
    r.fail(trim->source(), "kcas", "[trim] needs exactly one of kcas and ktas",
           "give the airspeed as kcas or as ktas");
  c.altitude = r.need_in(*trim, "alt_ft", kRange.altitude) * units::kFoot;
  c.flap = units::deg_to_rad(r.number_in(*trim, "flap_deg", kRange.flap).value_or(0.0));
  if (const auto v = r.number_in(*trim, "weight_lb", kRange.weight)) c.weight_lb = *v;
  c.flight_path_angle =
      units::deg_to_rad(r.number_in(*trim, "gamma_deg", kRange.flight_path_angle).value_or(0.0));

  c.duration = r.need_in(root, "duration_s", kRange.duration);
  c.output_rate_hz = r.number_in(root, "output_rate_hz", kRange.output_rate).value_or(50.0);
  if (const long samples = std::lround(c.duration * c.output_rate_hz) + 1; samples > kMaxSamples)
    r.fail(root.get("duration_s")->source(), "duration_s",
           fmt::format("duration_s {:g} at output_rate_hz {:g} makes {} output samples, more "
                       "than the {} allowed",
                       c.duration, c.output_rate_hz, samples, kMaxSamples),
           "shorten the run or lower output_rate_hz");

  if (const toml::node* node = root.get("inputs")) {
    const toml::table* in = node->as_table();
    if (!in) r.fail(node->source(), "inputs", "inputs is not a table", "write [inputs]");
    r.known(*in,
            {"elevator_deg", "stick_force_lbf", "load_factor", "aileron_deg", "rudder_deg", "ct"},
            "[inputs]");
    // One pitch input at most: an elevator, a stick-force or a load-factor table.
    struct PitchInput {
      const char* key;
      simulator::PitchInputMode mode;
      Range range;
      double scale;
    };
    const toml::node* pitch = nullptr;
    for (const PitchInput& p :
         {PitchInput{"elevator_deg", simulator::PitchInputMode::elevator, kRange.surface,
                     units::kDegree},
          PitchInput{"stick_force_lbf", simulator::PitchInputMode::stick_force, kRange.stick_force,
                     units::kPoundForce},
          PitchInput{"load_factor", simulator::PitchInputMode::load_factor, kRange.load_factor,
                     1.0}}) {
      const toml::node* n = in->get(p.key);
      if (!n) continue;
      if (pitch)
        r.fail(n->source(), p.key,
               "[inputs] has more than one of elevator_deg, stick_force_lbf and load_factor",
               "give one pitch input");
      pitch = n;
      c.mode = p.mode;
      c.pitch = table(r, *n, p.key, p.range, p.scale);
    }
    if (const toml::node* n = in->get("aileron_deg"))
      c.aileron = table(r, *n, "aileron_deg", kRange.surface, units::kDegree);
    if (const toml::node* n = in->get("rudder_deg"))
      c.rudder = table(r, *n, "rudder_deg", kRange.surface, units::kDegree);
    if (const toml::node* n = in->get("ct"))
      c.thrust_coefficient = table(r, *n, "ct", kRange.thrust_coefficient, 1.0);
  }
  return c;
}

}  // namespace tailsim::workflows

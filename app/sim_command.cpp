#include "app/sim_command.h"
#include "app/aircraft_option.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/db_commands.h"
#include "app/envelope_warnings.h"
#include "app/exit_code.h"
#include "core/airspeed.h"
#include "core/atmosphere.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "database_builder/registry_path.h"
#include "flight_data/campaign_hdf5.h"
#include "flight_data/maneuver.h"
#include "simulator/pilot_gain.h"
#include "simulator/simulation.h"
#include "simulator/trim.h"
#include "workflows/database_source.h"
#include "workflows/envelope_check.h"
#include "workflows/sim_case.h"

namespace tailsim::cli {
namespace {

using simulator::OutputChannel;
using simulator::PitchInputMode;
using simulator::SimulationOutputs;
using Json = nlohmann::ordered_json;

struct SimOptions {
  std::string db, case_file, out;
  std::string registry = "tables";
  AircraftOptions aircraft;  ///< --aircraft (the case gives the weight)
  bool json = false;
};

// A table over time from case points plus an offset; a constant when the case gives none.
GriddedTable input_table(const char* name, const char* unit, const workflows::CaseTable& t,
                         double offset, double start_value) {
  if (t.empty()) return simulator::time_table(name, unit, {0.0}, {start_value});
  std::vector<double> v = t.values;
  for (double& x : v) x += offset;
  return simulator::time_table(name, unit, t.times, std::move(v));
}

// One output column: channel name, unit in the CSV header (the contract's spelling), the
// same unit for units::parse (HDF5 source_unit), and the value in SI.
struct Column {
  const char* name;
  const char* csv_unit;
  const char* unit;
  std::function<double(const SimulationOutputs<double>&, double t,
                       const simulator::AircraftInputs&)>
      si;
};

std::vector<Column> columns() {
  using O = SimulationOutputs<double>;
  using I = simulator::AircraftInputs;
  return {
      {"V", "ft/s", "ft/s", [](const O& o, double, const I&) { return o.airspeed; }},
      {"V_cas", "kt", "kt", [](const O& o, double, const I&) { return o.calibrated_airspeed(); }},
      {"alpha", "deg", "deg", [](const O& o, double, const I&) { return o.alpha; }},
      {"beta", "deg", "deg", [](const O& o, double, const I&) { return o.beta; }},
      {"p", "deg/s", "deg/s", [](const O& o, double, const I&) { return o.p; }},
      {"q", "deg/s", "deg/s", [](const O& o, double, const I&) { return o.q; }},
      {"r", "deg/s", "deg/s", [](const O& o, double, const I&) { return o.r; }},
      {"phi", "deg", "deg", [](const O& o, double, const I&) { return o.phi; }},
      {"theta", "deg", "deg", [](const O& o, double, const I&) { return o.theta; }},
      {"psi", "deg", "deg", [](const O& o, double, const I&) { return o.psi; }},
      // Specific force in body axes (what an accelerometer reads): ax = nx g, az = -nz g.
      {"ax", "g", "g", [](const O& o, double, const I&) { return o.nx * units::kStandardGravity; }},
      {"ay", "g", "g", [](const O& o, double, const I&) { return o.ny * units::kStandardGravity; }},
      {"az", "g", "g",
       [](const O& o, double, const I&) { return -o.nz * units::kStandardGravity; }},
      {"nz", "g", "g", [](const O& o, double, const I&) { return o.nz * units::kStandardGravity; }},
      {"gamma", "deg", "deg", [](const O& o, double, const I&) { return o.gamma; }},
      {"alt", "ft", "ft", [](const O& o, double, const I&) { return o.altitude; }},
      {"elevator", "deg", "deg", [](const O& o, double, const I&) { return o.elevator; }},
      {"aileron", "deg", "deg", [](const O&, double t, const I& in) { return in.aileron(t); }},
      {"rudder", "deg", "deg", [](const O&, double t, const I& in) { return in.rudder(t); }},
      {"ct", "1", "1", [](const O&, double t, const I& in) { return in.thrust_coefficient(t); }},
      {"alpha_tail", "deg", "deg", [](const O& o, double, const I&) { return o.alpha_tail; }},
      {"epsilon", "deg", "deg", [](const O& o, double, const I&) { return o.epsilon; }},
      {"epsilon_lag", "deg", "deg", [](const O& o, double, const I&) { return o.epsilon_lagged; }},
      {"hinge_moment", "ftlbf", "ft-lbf",
       [](const O& o, double, const I&) { return o.hinge_moment; }},
      {"stick_force", "lbf", "lbf", [](const O& o, double, const I&) { return o.stick_force; }},
  };
}

bool ends_with(const std::string& s, const char* suffix) {
  const std::string x(suffix);
  return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0;
}

void write_csv(const std::string& path, const simulator::SimulationHistory<double>& h,
               const simulator::AircraftInputs& in) {
  const std::vector<Column> cols = columns();
  write_file_atomically(path, Publish::replace, [&](const std::filesystem::path& temp) {
    std::ofstream f(temp);
    f << "# aircraft: tailsim simulation\n# description: tailsim sim output\nt_s";
    for (const Column& c : cols) f << ',' << c.name << '_' << c.csv_unit;
    f << '\n';
    std::vector<units::Unit> u;
    for (const Column& c : cols) u.push_back(units::parse(c.unit));
    for (std::size_t i = 0; i < h.time.size(); ++i) {
      f << fmt::format("{:.6f}", h.time[i]);
      for (std::size_t k = 0; k < cols.size(); ++k)
        f << ',' << fmt::format("{:.10g}", u[k].from_si(cols[k].si(h.outputs[i], h.time[i], in)));
      f << '\n';
    }
    if (!f)
      throw InputError(InputLocation{.file = path}, "cannot write the output",
                       "check the path and disk space");
  });
}

void write_h5(const std::string& path, const std::string& case_path,
              const simulator::SimulationHistory<double>& h, const simulator::AircraftInputs& in,
              const workflows::SimCase& c, const simulator::MassProperties<double>& mass) {
  std::vector<flight_data::Channel> channels;
  channels.push_back({"t", units::parse("s"), h.time});
  for (const Column& col : columns()) {
    if (std::string(col.name) == "nz" || std::string(col.name) == "ct")
      continue;  // as az, metadata
    flight_data::Channel ch{col.name, units::parse(col.unit), {}};
    for (std::size_t i = 0; i < h.time.size(); ++i)
      ch.si.push_back(col.si(h.outputs[i], h.time[i], in));
    channels.push_back(std::move(ch));
  }
  flight_data::Metadata m;
  m.source_file = path;
  m.aircraft = "tailsim simulation";
  m.maneuver_id = std::filesystem::path(case_path).stem().string();
  m.description = std::string("tailsim sim of ").append(case_path);
  m.configuration.flap_rad = c.flap;
  m.configuration.ice = c.ice;
  if (c.thrust_coefficient.empty()) m.configuration.thrust_coefficient = in.thrust_coefficient(0.0);
  m.mass_properties =
      flight_data::MassProperties{mass.mass, mass.ixx, mass.iyy, mass.izz, mass.ixz, {}};
  const std::vector<flight_data::Maneuver> ms{flight_data::Maneuver(m, std::move(channels))};
  flight_data::write_campaign(path, ms);
}

}  // namespace

void add_sim_command(CLI::App& app, int& result) {
  auto o = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand(
      "sim", "Run a simulation case (trim point plus input tables) through the 6-DOF model");
  add_database_options(*cmd, o->db, o->registry, "Aerodynamic database");
  cmd->add_option("--case", o->case_file, "Case file, TOML or .json (docs/simulator.md)")
      ->required();
  cmd->add_option("--out", o->out, "Write the histories to FILE.csv or FILE.h5");
  add_aircraft_options(*cmd, o->aircraft, false);
  cmd->add_flag("--json", o->json, "Write one JSON document to stdout");
  cmd->callback([o, &result] {
    if (!o->out.empty() && !ends_with(o->out, ".csv") && !ends_with(o->out, ".h5"))
      throw CLI::ValidationError("--out", "the output file must end in .csv or .h5");
    if (!o->out.empty()) database_builder::refuse_output_in_registry(o->out);
    const workflows::SimCase c = workflows::read_sim_case(o->case_file);
    const AeroDatabase db = workflows::load_database(o->db, o->registry);
    const aircraft::AircraftDefinition aircraft = command_aircraft(o->aircraft, db);
    simulator::AircraftSetup setup =
        command_setup({.file = o->aircraft.file, .weight_lb = c.weight_lb}, aircraft);
    setup.flap = c.flap;
    setup.ice = c.ice;
    const double v = c.true_airspeed
                         ? *c.true_airspeed
                         : tas_from_cas(*c.calibrated_airspeed, standard_atmosphere(c.altitude));
    const simulator::StraightTrim trim =
        simulator::trim_straight(db, setup, v, c.altitude, c.flight_path_angle);
    if (!trim.converged) {
      if (o->json) std::puts(Json{{"converged", false}, {"status", trim.status}}.dump(2).c_str());
      std::fprintf(stderr, "tailsim: sim: %s: %s\n", c.path.c_str(), trim.status.c_str());
      result = kBadInput;
      return;
    }
    if (c.mode == PitchInputMode::load_factor)
      setup.pilot_gain =
          simulator::pilot_gain(db, setup, trim.body, trim.elevator, trim.thrust_coefficient);

    const auto inputs_with = [&](PitchInputMode mode, GriddedTable pitch) {
      return simulator::AircraftInputs{
          mode, std::move(pitch), input_table("aileron", "rad", c.aileron, 0.0, 0.0),
          input_table("rudder", "rad", c.rudder, 0.0, 0.0),
          input_table("thrust_coefficient", "1", c.thrust_coefficient, trim.thrust_coefficient,
                      trim.thrust_coefficient)};
    };
    const simulator::AircraftModel probe(
        db, setup,
        inputs_with(PitchInputMode::elevator,
                    simulator::time_table("elevator", "rad", {0.0}, {trim.elevator})),
        simulator::TableHolding::whole);  // one evaluation
    const simulator::AircraftState<double> x0 = probe.steady_state(trim.body, trim.elevator);
    GriddedTable pitch = [&] {
      switch (c.mode) {
        case PitchInputMode::stick_force: {
          const double hold = probe.evaluate(0.0, x0).stick_force;
          return input_table("stick_force", "N", c.pitch, hold, hold);
        }
        case PitchInputMode::load_factor: return input_table("load_factor", "1", c.pitch, 0.0, 1.0);
        case PitchInputMode::elevator: break;
      }
      return input_table("elevator", "rad", c.pitch, trim.elevator, trim.elevator);
    }();
    const simulator::AircraftInputs inputs = inputs_with(c.mode, std::move(pitch));
    const simulator::AircraftModel model(db, setup, inputs);
    const double dt = 1.0 / c.output_rate_hz;
    const std::vector<double> times =
        simulator::regular_time_base(0.0, dt, std::max(1L, std::lround(c.duration / dt)));
    simulator::SimulationHistory<double> h;
    try {
      h = simulator::simulate(model, x0, std::span<const double>(times));
    } catch (const NumericalError& e) {
      throw NumericalError(e.failure(), c.path,
                           "the run left the model's range: " + std::string(e.what()),
                           "shorten the run or soften the inputs");
    }
    if (!o->out.empty()) {
      if (ends_with(o->out, ".csv"))
        write_csv(o->out, h, inputs);
      else
        write_h5(o->out, c.path, h, inputs, c, setup.mass);
    }
    double min_nz = h.outputs[0].nz, max_nz = min_nz, min_at = h.outputs[0].alpha_tail;
    for (const auto& s : h.outputs) {
      min_nz = std::min(min_nz, s.nz);
      max_nz = std::max(max_nz, s.nz);
      min_at = std::min(min_at, s.alpha_tail);
    }
    const SimulationOutputs<double>& last = h.outputs.back();
    // The step actually taken: the output interval split into equal RK4 steps of at most
    // the model's step (a 200-Hz output makes 0.005-s steps even where the model's is 0.02 s).
    const double step_taken =
        times.size() > 1
            ? (times[1] - times[0]) /
                  static_cast<double>(simulator::substeps(times[0], times[1], model.time_step()))
            : model.time_step();
    if (o->json) {
      const Json j{{"converged", true},
                   {"trim",
                    {{"alpha_deg", units::rad_to_deg(trim.alpha)},
                     {"elevator_deg", units::rad_to_deg(trim.elevator)},
                     {"theta_deg", units::rad_to_deg(trim.body[simulator::rigid_body::kTheta])},
                     {"gamma_deg", units::rad_to_deg(c.flight_path_angle)},
                     {"ct", trim.thrust_coefficient},
                     {"true_airspeed", v},
                     {"max_residual", trim.residual}}},
                   {"samples", h.time.size()},
                   {"duration_s", h.time.back() - h.time.front()},
                   {"steps", h.steps},
                   {"time_step_s", step_taken},
                   {"out", o->out},
                   {"min_nz", min_nz},
                   {"max_nz", max_nz},
                   {"min_alpha_tail_deg", units::rad_to_deg(min_at)},
                   {"final",
                    {{"V", last.airspeed},
                     {"alpha_deg", units::rad_to_deg(last.alpha)},
                     {"theta_deg", units::rad_to_deg(last.theta)},
                     {"alt", last.altitude},
                     {"nz", last.nz}}}};
      std::puts(j.dump(2).c_str());
    } else {
      fmt::print(
          "{}: trim alpha {:.3f} deg, elevator {:.3f} deg, CT {:.4f}; {} samples over {:.2f} s "
          "({} RK4 steps of {:.6g} s)\n",
          c.path, units::rad_to_deg(trim.alpha), units::rad_to_deg(trim.elevator),
          trim.thrust_coefficient, h.time.size(), h.time.back(), h.steps, step_taken);
      fmt::print("  nz {:.3f} .. {:.3f} g, min alpha_tail {:.2f} deg{}\n", min_nz, max_nz,
                 units::rad_to_deg(min_at),
                 o->out.empty() ? "" : fmt::format("; wrote {}", o->out));
    }
    workflows::QueriedRanges queried;  // the envelope check, after the run
    queried.add_run(h, c.flap, c.ice, db.wing());
    for (const double t : h.time)
      queried.add("thrust_coefficient", inputs.thrust_coefficient(t), c.ice);
    warn_outside_envelope(db, queried);
    result = kSuccess;
  });
}

}  // namespace tailsim::cli

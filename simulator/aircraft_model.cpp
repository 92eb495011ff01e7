#include "simulator/aircraft_model.h"

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string_view>
#include <utility>

#include "core/input_error.h"
#include "simulator/rk4.h"

namespace tailsim::simulator {
namespace {

void check_input(const GriddedTable& t, std::string_view unit) {
  const std::vector<Axis>& axes = t.grid().axes();
  InputLocation where;
  where.channel = t.name();
  std::string fix("give the input as a table over (time [s]) in ");
  fix.append(unit);
  if (axes.size() != 1 || axes[0].name != "time" || axes[0].unit != "s")
    throw InputError(where, "an input history must have the single axis time [s]", fix);
  if (t.unit() != unit) {
    std::string problem("the input is in '");
    problem.append(t.unit()).append("', this input needs '").append(unit).append("'");
    throw InputError(where, problem, fix);
  }
}

std::string_view pitch_unit(PitchInputMode mode) {
  switch (mode) {
    case PitchInputMode::elevator: return "rad";
    case PitchInputMode::stick_force: return "N";
    case PitchInputMode::load_factor: return "1";
  }
  return "rad";
}

}  // namespace

GriddedTable time_table(std::string name, std::string unit, std::vector<double> times,
                        std::vector<double> values) {
  return GriddedTable(std::move(name), std::move(unit), "input history",
                      {Axis{"time", "s", std::move(times), OutOfRange::clamp}}, std::move(values));
}

AircraftModel::AircraftModel(const AeroDatabase& database, AircraftSetup setup,
                             AircraftInputs inputs, TableHolding holding)
    : db_(holding == TableHolding::whole
              ? database
              : configured_database(database, setup.flap,
                                    inputs.thrust_coefficient.values().size() == 1
                                        ? std::optional(inputs.thrust_coefficient.values()[0])
                                        : std::nullopt)),
      setup_(setup),
      corrected_(setup.corrections.any()),
      inputs_(std::move(inputs)),
      pilot_(setup.pilot) {
  check_input(inputs_.pitch, pitch_unit(inputs_.mode));
  check_input(inputs_.aileron, "rad");
  check_input(inputs_.rudder, "rad");
  check_input(inputs_.thrust_coefficient, "1");
  choose_input_lookups();
  std::string why;
  if (!setup_.mass.is_valid(&why))
    throw InputError({}, std::string("mass properties: ").append(why), "fix the mass and inertias");
  if (!std::isfinite(setup_.pilot_gain) || setup_.pilot_gain == 0.0)
    throw InputError({}, "the pilot gain Kp must be finite and non-zero",
                     "give Kp as the inverse steady-state q/delta_e gain (negative)");
  if (!(std::isfinite(setup_.density_ratio) && setup_.density_ratio > 0.0))
    throw InputError({}, "the density ratio must be finite and positive",
                     "give the day's density over the standard one (1 for a standard day)");
  if (!setup_.circuit.is_valid(&why))
    throw InputError({}, std::string("elevator circuit: ").append(why),
                     "fix the circuit constants");
}

void AircraftModel::set_pitch_input(GriddedTable pitch) {
  check_input(pitch, pitch_unit(inputs_.mode));
  inputs_.pitch = std::move(pitch);
  choose_input_lookups();
}

void AircraftModel::choose_input_lookups() {
  const auto how = [&](const GriddedTable& table) {
    if (table.values().size() == 1 && table.grid().axis(0).out_of_range != OutOfRange::error)
      return InputLookup::constant;
    return table.grid() == inputs_.pitch.grid() ? InputLookup::shared : InputLookup::own;
  };
  input_lookup_ = {how(inputs_.aileron), how(inputs_.rudder), how(inputs_.thrust_coefficient)};
}

AircraftModel::InputValues AircraftModel::inputs_at(double t) const {
  // t located once on the pitch table's time base; the tables on that base blend there
  // (GridPoint: bit for bit the table's own lookup), the others look t up themselves.
  const std::array<double, 1> query{t};
  const GridPoint<double, 1> point = inputs_.pitch.locate<1>(std::span<const double>(query));
  const auto at = [&](const GriddedTable& table, InputLookup how) {
    switch (how) {
      case InputLookup::constant: return table.values()[0];
      case InputLookup::shared: return table.at(point);
      case InputLookup::own: break;
    }
    return table(t);
  };
  return {inputs_.pitch.at(point), at(inputs_.aileron, input_lookup_[0]),
          at(inputs_.rudder, input_lookup_[1]), at(inputs_.thrust_coefficient, input_lookup_[2])};
}

double AircraftModel::time_step() const noexcept {
  return inputs_.mode == PitchInputMode::elevator ? kDefaultTimeStep : kCircuitTimeStep;
}

template AircraftEvaluation<double> AircraftModel::evaluate(const AircraftModel::InputValues&,
                                                            const AircraftState<double>&,
                                                            const AeroAdjustments<double>&) const;
template AircraftState<double> AircraftModel::steady_state(const RigidBodyState<double>&,
                                                           const double&, double) const;

}  // namespace tailsim::simulator

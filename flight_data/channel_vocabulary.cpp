#include "flight_data/channel_vocabulary.h"

#include <array>
#include <string>

#include "core/quoted_text.h"

namespace tailsim::flight_data {
namespace {

using namespace units::dim;

constexpr units::Dimension kPower{2, 1, -3, 0, 0};

struct Kind {
  units::Dimension dimension;
  std::string_view words;
};
constexpr Kind kTimeKind{kTime, "time"};
constexpr Kind kSpeedKind{kSpeed, "speed"};
constexpr Kind kAngleKind{kAngle, "angle"};
constexpr Kind kRateKind{kAngularRate, "angular rate"};
constexpr Kind kAccelKind{kAcceleration, "acceleration"};
constexpr Kind kAngAccelKind{kAngularAcceleration, "angular acceleration"};
constexpr Kind kPressureKind{kPressure, "pressure"};
constexpr Kind kDensityKind{kDensity, "density"};
constexpr Kind kLengthKind{kLength, "length"};
constexpr Kind kForceKind{kForce, "force"};
constexpr Kind kMassKind{kMass, "mass"};
constexpr Kind kInertiaKind{kInertia, "moment of inertia"};
constexpr Kind kAreaKind{kArea, "area"};
constexpr Kind kPowerKind{kPower, "power"};
constexpr Kind kNumberKind{kNone, "dimensionless"};

constexpr KnownChannel known(std::string_view name, Kind kind, std::string_view description) {
  return {name, kind.dimension, kind.words, description};
}

constexpr std::array kVocabulary{
    known("t", kTimeKind, "time from the start of the record"),
    known("time", kTimeKind, "recorder clock time"),
    known("V", kSpeedKind, "true airspeed"),
    known("beta", kAngleKind, "sideslip angle"),
    known("alpha", kAngleKind, "angle of attack"),
    known("p", kRateKind, "body roll rate"),
    known("q", kRateKind, "body pitch rate"),
    known("r", kRateKind, "body yaw rate"),
    known("phi", kAngleKind, "roll (bank) angle"),
    known("theta", kAngleKind, "pitch angle"),
    known("psi", kAngleKind, "heading angle"),
    known("ax", kAccelKind, "body x acceleration at the c.g."),
    known("ay", kAccelKind, "body y acceleration at the c.g."),
    known("az", kAccelKind, "body z acceleration at the c.g."),
    known("elevator", kAngleKind, "elevator deflection"),
    known("aileron", kAngleKind, "aileron deflection"),
    known("rudder", kAngleKind, "rudder deflection"),
    known("te_flap", kAngleKind, "trailing-edge flap deflection"),
    known("le_flap", kAngleKind, "leading-edge flap deflection"),
    known("qbar", kPressureKind, "dynamic pressure"),
    known("mach", kNumberKind, "Mach number"),
    known("rho", kDensityKind, "air density"),
    known("alt", kLengthKind, "altitude"),
    known("lon_stick", kLengthKind, "longitudinal stick position"),
    known("lat_stick", kLengthKind, "lateral stick position"),
    known("rudder_pedal", kLengthKind, "rudder pedal position"),
    known("throttle", kAngleKind, "throttle lever angle"),
    known("thrust", kForceKind, "thrust, engine 1"),
    known("thrust2", kForceKind, "thrust, engine 2"),
    known("thrust3", kForceKind, "thrust, engine 3"),
    known("thrust4", kForceKind, "thrust, engine 4"),
    known("pdot", kAngAccelKind, "roll acceleration"),
    known("qdot", kAngAccelKind, "pitch acceleration"),
    known("rdot", kAngAccelKind, "yaw acceleration"),
    known("xcg", kLengthKind, "c.g. x position (station frame)"),
    known("ycg", kLengthKind, "c.g. y position (station frame)"),
    known("zcg", kLengthKind, "c.g. z position (station frame)"),
    known("mass", kMassKind, "aircraft mass"),
    known("Ixx", kInertiaKind, "roll moment of inertia"),
    known("Iyy", kInertiaKind, "pitch moment of inertia"),
    known("Izz", kInertiaKind, "yaw moment of inertia"),
    known("Ixz", kInertiaKind, "xz product of inertia"),
    known("ax_meas", kAccelKind, "measured body x acceleration (at the sensor)"),
    known("ay_meas", kAccelKind, "measured body y acceleration (at the sensor)"),
    known("az_meas", kAccelKind, "measured body z acceleration (at the sensor)"),
    known("alphadot", kRateKind, "angle-of-attack rate"),
    known("betadot", kRateKind, "sideslip rate"),
    known("roll_tv", kAngleKind, "roll thrust-vector angle"),
    known("pitch_tv", kAngleKind, "pitch thrust-vector angle"),
    known("yaw_tv", kAngleKind, "yaw thrust-vector angle"),
    known("CX", kNumberKind, "body x force coefficient"),
    known("CY", kNumberKind, "body y force coefficient"),
    known("CZ", kNumberKind, "body z force coefficient"),
    known("Cl", kNumberKind, "body rolling moment coefficient"),
    known("Cm", kNumberKind, "body pitching moment coefficient"),
    known("Cn", kNumberKind, "body yawing moment coefficient"),
    known("CD", kNumberKind, "drag coefficient"),
    known("CYw", kNumberKind, "wind-axis side force coefficient"),
    known("CL", kNumberKind, "lift coefficient"),
    known("CT", kNumberKind, "thrust coefficient, thrust / (qbar S)"),
    known("phat", kNumberKind, "non-dimensional roll rate p b / 2V"),
    known("qhat", kNumberKind, "non-dimensional pitch rate q cbar / 2V"),
    known("rhat", kNumberKind, "non-dimensional yaw rate r b / 2V"),
    known("u", kSpeedKind, "body x velocity"),
    known("v", kSpeedKind, "body y velocity"),
    known("w", kSpeedKind, "body z velocity"),
    known("S", kAreaKind, "wing reference area"),
    known("b", kLengthKind, "wing span"),
    known("cbar", kLengthKind, "mean aerodynamic chord"),
    known("power", kPowerKind, "engine power"),
};

}  // namespace

std::span<const KnownChannel> known_channels() { return kVocabulary; }

const KnownChannel* find_known_channel(std::string_view name) {
  for (const KnownChannel& k : kVocabulary)
    if (k.name == name) return &k;
  return nullptr;
}

units::Unit channel_unit(std::string_view name, std::string_view unit_text,
                         const InputLocation& where) {
  units::Unit unit;
  try {
    unit = units::parse(unit_text);
  } catch (const units::UnknownUnit& e) {
    // The reason may quote a character of the unit: escaped, not cut.
    throw InputError(where,
                     "unknown unit " + quoted_text(unit_text) + ": " +
                         printable_text(e.reason(), std::string::npos),
                     "write the unit with the symbols listed (docs/units.md), e.g. deg/s, "
                     "ft/s, lbf/ft2, slug-ft2, or 1 for a dimensionless value");
  }
  const KnownChannel* k = find_known_channel(name);
  if (k != nullptr && unit.dimension != k->dimension) {
    throw InputError(
        where,
        "unit " + quoted_text(unit_text) + " (" + unit.dimension.to_string() +
            ") does not fit channel '" + std::string(name) + "' (" + std::string(k->description) +
            "; expected: " + std::string(k->kind) + ", SI " + units::si_text(k->dimension) + ")",
        "write " + std::string(name) + " in a unit of that kind, e.g. " + std::string(name) + "_" +
            units::si_text(k->dimension) + ", or rename the column if it holds another quantity");
  }
  return unit;
}

}  // namespace tailsim::flight_data

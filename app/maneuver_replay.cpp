#include "app/maneuver_replay.h"

#include <cmath>
#include <span>
#include <string>

#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::cli {
namespace {

std::vector<double> values_or_zero(const flight_data::Maneuver& m, const char* name) {
  if (m.has(name)) {
    const std::span<const double> v = m.values(name);
    return {v.begin(), v.end()};
  }
  return std::vector<double>(m.samples(), 0.0);
}

double first_or_zero(const flight_data::Maneuver& m, const char* name) {
  return m.has(name) ? m.values(name)[0] : 0.0;
}

}  // namespace

ManeuverReplay replay_record(const flight_data::Maneuver& m, double wing_area) {
  namespace rb = simulator::rigid_body;
  ManeuverReplay r;
  const std::span<const double> t = m.time();
  r.record.time.assign(t.begin(), t.end());
  // Maneuver::channel throws an InputError naming the file and the channels available.
  const std::span<const double> de = m.values("elevator");
  r.record.elevator.assign(de.begin(), de.end());
  r.record.aileron = values_or_zero(m, "aileron");
  r.record.rudder = values_or_zero(m, "rudder");
  const double v = m.values("V")[0], alpha = m.values("alpha")[0], beta = first_or_zero(m, "beta");
  r.record.initial[rb::kU] = v * std::cos(alpha) * std::cos(beta);
  r.record.initial[rb::kV] = v * std::sin(beta);
  r.record.initial[rb::kW] = v * std::sin(alpha) * std::cos(beta);
  r.record.initial[rb::kP] = first_or_zero(m, "p");
  r.record.initial[rb::kQ] = first_or_zero(m, "q");
  r.record.initial[rb::kR] = first_or_zero(m, "r");
  r.record.initial[rb::kPhi] = first_or_zero(m, "phi");
  r.record.initial[rb::kTheta] = m.values("theta")[0];
  r.record.initial[rb::kPsi] = first_or_zero(m, "psi");
  r.record.initial[rb::kAltitude] = m.values("alt")[0];

  const flight_data::Metadata& md = m.metadata();
  if (m.has("thrust") && m.has("qbar")) {
    const std::span<const double> qbar = m.values("qbar");
    for (std::size_t i = 0; i < m.samples(); ++i) {
      double thrust = 0.0;
      for (const char* engine : {"thrust", "thrust2", "thrust3", "thrust4"})
        if (m.has(engine)) thrust += m.values(engine)[i];
      if (!(qbar[i] > 0.0)) {
        InputLocation where{.file = md.source_file};
        where.channel = "qbar";
        throw InputError(where, std::string("qbar is not positive at sample ").append(std::to_string(i)),
                         "fix the dynamic-pressure channel (CT = thrust / (qbar S))");
      }
      r.record.thrust_coefficient.push_back(thrust / (qbar[i] * wing_area));
    }
  } else if (md.configuration.thrust_coefficient) {
    r.record.thrust_coefficient.assign(m.samples(), *md.configuration.thrust_coefficient);
  }
  r.setup.flap = md.configuration.flap_rad.value_or(0.0);
  r.setup.ice = md.configuration.ice == flight_data::IceState::iced ? IceState::iced : IceState::clean;
  if (md.mass_properties) {
    const flight_data::MassProperties& p = *md.mass_properties;
    r.setup.mass = {p.mass_kg, p.ixx_kg_m2, p.iyy_kg_m2, p.izz_kg_m2, p.ixz_kg_m2};
  } else {
    r.setup.mass = {10000.0 * units::kPoundMass, 26189.0, 33459.0, 47918.0, 1490.0};
  }
  return r;
}

std::optional<std::vector<double>> simulated_channel(const std::string& name,
                                                     const simulator::SimulationHistory<double>& h) {
  if (const auto out = simulator::output_channel(name)) return h.channel(*out);
  if (name != "ax" && name != "ay" && name != "az") return std::nullopt;
  const double g = units::kStandardGravity;
  std::vector<double> sim;
  sim.reserve(h.outputs.size());
  for (const auto& o : h.outputs)
    sim.push_back(name == "ax" ? o.nx * g : name == "ay" ? o.ny * g : -o.nz * g);
  return sim;
}

std::vector<ChannelFit> replay_fit(const flight_data::Maneuver& m,
                                   const simulator::SimulationHistory<double>& h) {
  std::vector<ChannelFit> fits;
  for (const flight_data::Channel& c : m.channels())
    if (const auto sim = simulated_channel(c.name, h))
      fits.push_back({c.name, simulator::fit_metrics(h.time, c.si, *sim)});
  return fits;
}

}  // namespace tailsim::cli

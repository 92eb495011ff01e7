#include "workflows/maneuver_replay.h"

#include <cmath>
#include <span>
#include <string>

#include "aircraft/twin_otter.h"
#include "core/atmosphere.h"
#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::workflows {
namespace {

std::vector<double> values_or_zero(const flight_data::Maneuver& m, const char* name) {
  if (m.has(name)) {
    const std::span<const double> v = m.values(name);
    return {v.begin(), v.end()};
  }
  return std::vector<double>(m.samples(), 0.0);
}

double at_or_zero(const flight_data::Maneuver& m, const char* name, std::size_t k) {
  return m.has(name) ? m.values(name)[k] : 0.0;
}

// r_ref - r_cg in body axes (x forward, z down) from structural coordinates (station aft,
// buttline right, waterline up), m.
simulator::BuildupCorrections transfer(const MomentReference& ref,
                                       const std::array<double, 3>& cg) {
  simulator::BuildupCorrections c;
  c.transfer_x = cg[0] - ref.station;
  c.transfer_y = -cg[1];
  c.transfer_z = cg[2] - ref.waterline;
  return c;
}

// The day's air density over the standard atmosphere's at the recorded altitude: the mean
// over the record's first second of rho (else 2 qbar / V^2) / rho_std(alt); 1 when the
// record has neither.
double density_ratio(const flight_data::Maneuver& m) {
  const bool rho = m.has("rho");
  if (!rho && !m.has("qbar")) return 1.0;
  const std::span<const double> t = m.time(), alt = m.values("alt");
  double sum = 0.0;
  std::size_t n = 0;
  for (; n < m.samples() && (n == 0 || t[n] - t[0] <= 1.0); ++n) {
    const double v = m.values("V")[n];
    const double measured = rho ? m.values("rho")[n] : 2.0 * m.values("qbar")[n] / (v * v);
    sum += measured / standard_static_air(alt[n]).density_kg_m3();
  }
  const double ratio = sum / static_cast<double>(n);
  if (!(std::isfinite(ratio) && ratio > 0.0)) {
    InputLocation where{.file = m.metadata().source_file};
    where.channel = rho ? "rho" : "qbar";
    throw InputError(where, "the recorded air density is not positive over the first second",
                     "fix the density or dynamic-pressure channel");
  }
  return ratio;
}

}  // namespace

simulator::RigidBodyState<double> measured_state(const flight_data::Maneuver& m, std::size_t k) {
  namespace rb = simulator::rigid_body;
  simulator::RigidBodyState<double> x = simulator::RigidBodyState<double>::Zero();
  // Maneuver::values throws an InputError naming the file and the channels available.
  const double v = m.values("V")[k], alpha = m.values("alpha")[k], beta = at_or_zero(m, "beta", k);
  x[rb::kU] = v * std::cos(alpha) * std::cos(beta);
  x[rb::kV] = v * std::sin(beta);
  x[rb::kW] = v * std::sin(alpha) * std::cos(beta);
  x[rb::kP] = at_or_zero(m, "p", k);
  x[rb::kQ] = at_or_zero(m, "q", k);
  x[rb::kR] = at_or_zero(m, "r", k);
  x[rb::kPhi] = at_or_zero(m, "phi", k);
  x[rb::kTheta] = m.values("theta")[k];
  x[rb::kPsi] = at_or_zero(m, "psi", k);
  x[rb::kAltitude] = m.values("alt")[k];
  return x;
}

ManeuverReplay replay_record(const flight_data::Maneuver& m, const AeroDatabase& db,
                             const aircraft::AircraftDefinition* flown_as) {
  const aircraft::AircraftDefinition flown = flown_as ? *flown_as : aircraft::twin_otter();
  ManeuverReplay r;
  r.source_file = m.metadata().source_file;
  const std::span<const double> t = m.time();
  r.record.time.assign(t.begin(), t.end());
  const std::span<const double> de = m.values("elevator");
  r.record.elevator.assign(de.begin(), de.end());
  r.record.aileron = values_or_zero(m, "aileron");
  r.record.rudder = values_or_zero(m, "rudder");
  r.record.initial = measured_state(m, 0);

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
        throw InputError(where,
                         std::string("qbar is not positive at sample ").append(std::to_string(i)),
                         "fix the dynamic-pressure channel (CT = thrust / (qbar S))");
      }
      r.record.thrust_coefficient.push_back(thrust / (qbar[i] * db.wing().area));
    }
  } else if (md.configuration.thrust_coefficient) {
    r.record.thrust_coefficient.assign(m.samples(), *md.configuration.thrust_coefficient);
  }
  r.setup.circuit = flown.circuit;
  r.setup.pilot = flown.pilot;
  r.setup.density_ratio = density_ratio(m);
  r.setup.flap = md.configuration.flap_rad.value_or(0.0);
  r.setup.ice = md.configuration.ice.value_or(IceState::clean);
  if (md.mass_properties) {
    const flight_data::MassProperties& p = *md.mass_properties;
    r.setup.mass = {p.mass_kg, p.ixx_kg_m2, p.iyy_kg_m2, p.izz_kg_m2, p.ixz_kg_m2};
    if (p.cg_m && db.wing().moment_reference) {
      r.setup.corrections = transfer(*db.wing().moment_reference, *p.cg_m);
      r.cg_transferred = true;
    }
  } else {
    const std::optional<AircraftMassProperties>& built_for = db.mass_properties();
    r.setup.mass = flown_as || !built_for ? flown.analysis_mass()
                                          : simulator::MassProperties<double>{
                                                built_for->mass, built_for->ixx, built_for->iyy,
                                                built_for->izz, built_for->ixz};
  }
  return r;
}

ManeuverReplay replay_record(const flight_data::Maneuver& m, const AeroDatabase& db,
                             const ReplayStart& start,
                             const aircraft::AircraftDefinition* flown_as) {
  ManeuverReplay r = replay_record(m, db, flown_as);
  if (!start.window) return r;
  // A trimmed CT is held at its value for the window's model: the biases are measured
  // against it, and a second trim would cancel the X-force bias it is meant to carry.
  if (r.record.thrust_coefficient.empty()) {
    const simulator::ReplaySetup s = simulator::make_replay(db, r.setup, r.record);
    r.record.thrust_coefficient.assign(m.samples(), s.trim_thrust_coefficient);
  }
  const StartWindow w = estimate_start_window(db, m, r.record, r.setup, *start.window);
  r.record.initial = w.initial;
  simulator::BuildupCorrections& c = r.setup.corrections;
  c.cx = w.bias.cx, c.cy = w.bias.cy, c.cz = w.bias.cz;
  c.cl = w.bias.cl, c.cm = w.bias.cm, c.cn = w.bias.cn;
  r.start = w;
  return r;
}

simulator::SimulationHistory<double> run_replay(const AeroDatabase& db, const ManeuverReplay& r) {
  try {
    return simulator::replay(db, r.setup, r.record);
  } catch (const InputError& e) {
    throw e.in_file(r.source_file);
  }
}

std::optional<std::vector<double>> simulated_channel(
    const std::string& name, const simulator::SimulationHistory<double>& h) {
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

}  // namespace tailsim::workflows

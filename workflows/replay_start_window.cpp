#include "workflows/replay_start_window.h"

#include <fmt/format.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <span>
#include <vector>

#include "core/input_error.h"
#include "workflows/maneuver_replay.h"

namespace tailsim::workflows {
namespace {

namespace rb = simulator::rigid_body;

// Least-squares line y = a + b (t - t0) over the first n samples.
struct Line {
  double at_start = 0.0, slope = 0.0;
};

Line fit_line(std::span<const double> t, std::span<const double> y, std::size_t n) {
  double st = 0.0, sy = 0.0;
  for (std::size_t k = 0; k < n; ++k) st += t[k] - t[0], sy += y[k];
  const double mt = st / static_cast<double>(n), my = sy / static_cast<double>(n);
  double stt = 0.0, sty = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dt = t[k] - t[0] - mt;
    stt += dt * dt;
    sty += dt * (y[k] - my);
  }
  const double slope = stt > 0.0 ? sty / stt : 0.0;
  return {my - slope * mt, slope};
}

// The window's sample count: up to the first surface excursion past the threshold after
// min_duration, within max_duration.
std::size_t window_samples(const simulator::ReplayRecord& r, const StartWindowOptions& o) {
  const std::vector<double>& t = r.time;
  const std::array<const std::vector<double>*, 3> surfaces{&r.elevator, &r.aileron, &r.rudder};
  std::size_t settle = 0;
  while (settle < t.size() && t[settle] - t[0] <= o.min_duration) ++settle;
  std::array<double, 3> initial{};
  for (std::size_t s = 0; s < 3; ++s) {
    for (std::size_t k = 0; k < settle; ++k) initial[s] += (*surfaces[s])[k];
    initial[s] /= static_cast<double>(settle);
  }
  std::size_t n = settle;
  for (; n < t.size() && t[n] - t[0] <= o.max_duration; ++n) {
    bool moved = false;
    for (std::size_t s = 0; s < 3; ++s)
      moved = moved || std::abs((*surfaces[s])[n] - initial[s]) > o.input_threshold;
    if (moved) break;
  }
  return n;
}

}  // namespace

StartWindow estimate_start_window(const AeroDatabase& db, const flight_data::Maneuver& m,
                                  const simulator::ReplayRecord& record,
                                  const simulator::AircraftSetup& setup,
                                  const StartWindowOptions& o) {
  const InputLocation where{.file = m.metadata().source_file};
  const std::vector<double>& t = record.time;
  if (t.size() < 3 || t.back() - t.front() < o.min_duration)
    throw InputError(
        where, fmt::format("the record is shorter than the start window's {:g} s", o.min_duration),
        "give a longer record or replay from the measured first sample");
  const std::size_t n = window_samples(record, o);
  StartWindow w;
  w.samples = n;
  w.duration = t[n - 1] - t[0];

  // Initial state: each channel's line at the first sample.
  const std::array<const char*, 9> kStates{"V", "alpha", "beta",  "p",  "q",
                                           "r", "phi",   "theta", "psi"};
  std::array<double, 9> x0{};
  std::array<Line, 9> lines{};
  for (std::size_t i = 0; i < kStates.size(); ++i) {
    if (!m.has(kStates[i])) continue;  // measured_state's zero
    lines[i] = fit_line(t, m.values(kStates[i]), n);
    x0[i] = lines[i].at_start;
  }
  const double v = x0[0], alpha = x0[1], beta = x0[2];
  w.initial[rb::kU] = v * std::cos(alpha) * std::cos(beta);
  w.initial[rb::kV] = v * std::sin(beta);
  w.initial[rb::kW] = v * std::sin(alpha) * std::cos(beta);
  w.initial[rb::kP] = x0[3];
  w.initial[rb::kQ] = x0[4];
  w.initial[rb::kR] = x0[5];
  w.initial[rb::kPhi] = x0[6];
  w.initial[rb::kTheta] = x0[7];
  w.initial[rb::kPsi] = x0[8];
  w.initial[rb::kAltitude] = fit_line(t, m.values("alt"), n).at_start;

  // The model's mean forces and moments at the window's measured states and inputs.
  const simulator::ReplaySetup replay = simulator::make_replay(db, setup, record);
  const simulator::AircraftModel& model = replay.model;
  Eigen::Vector3d force_model = Eigen::Vector3d::Zero(), moment_model = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel = Eigen::Vector3d::Zero(), gyro = Eigen::Vector3d::Zero();
  double qbar = 0.0;
  const simulator::MassProperties<double>& mp = setup.mass;
  Eigen::Matrix3d inertia;
  inertia << mp.ixx, 0.0, -mp.ixz, 0.0, mp.iyy, 0.0, -mp.ixz, 0.0, mp.izz;
  // Maneuver::values throws an InputError naming the file and the channels available.
  const std::span<const double> ax = m.values("ax"), ay = m.values("ay"), az = m.values("az");
  for (std::size_t k = 0; k < n; ++k) {
    const simulator::RigidBodyState<double> body = measured_state(m, k);
    const auto x = model.steady_state(body, record.elevator[k], t[k]);
    const auto e = model.evaluate(t[k], x);
    force_model += e.aero.wrench.force;
    moment_model += e.aero.wrench.moment;
    qbar += e.dynamic_pressure;
    accel += Eigen::Vector3d(ax[k], ay[k], az[k]);
    const Eigen::Vector3d omega(body[rb::kP], body[rb::kQ], body[rb::kR]);
    gyro += omega.cross(inertia * omega);
  }
  const double count = static_cast<double>(n);
  const Eigen::Vector3d omega_dot(lines[3].slope, lines[4].slope, lines[5].slope);
  const Eigen::Vector3d force = mp.mass * accel / count - force_model / count;
  const Eigen::Vector3d moment = inertia * omega_dot + gyro / count - moment_model / count;
  const double qs = qbar / count * db.wing().area;
  if (!(qs > 0.0) || !force.allFinite() || !moment.allFinite())
    throw InputError(where, "the start window's trim biases are not finite",
                     "check the record's airspeed, accelerations and rates over its first second");
  w.bias.cx = force.x() / qs;
  w.bias.cy = force.y() / qs;
  w.bias.cz = force.z() / qs;
  w.bias.cl = moment.x() / (qs * db.wing().span);
  w.bias.cm = moment.y() / (qs * db.wing().chord);
  w.bias.cn = moment.z() / (qs * db.wing().span);
  return w;
}

}  // namespace tailsim::workflows

#include "estimation/frequency_domain_model.h"

#include <cmath>

#include "core/input_error.h"
#include "core/units.h"
#include "estimation/oe_record_helpers.h"

namespace tailsim::estimation {
namespace {

// Perturbation columns (first sample subtracted), scaled.
Eigen::MatrixXd perturbations(const flight_data::Maneuver& m, const std::vector<std::string>& names,
                              const std::vector<double>& scales, const std::string& model) {
  const auto n = static_cast<Eigen::Index>(m.samples());
  Eigen::MatrixXd out(n, static_cast<Eigen::Index>(names.size()));
  for (std::size_t j = 0; j < names.size(); ++j) {
    const auto v = detail::required(m, names[j], model);
    for (Eigen::Index k = 0; k < n; ++k)
      out(k, static_cast<Eigen::Index>(j)) = (v[static_cast<std::size_t>(k)] - v[0]) * scales[j];
  }
  return out;
}

// Constants c: 0 q̄S/(mV), 1 sin α, 2 cos α, 3 g cos θ/V, 4 tan θ, 5 b/2V, 6 q̄Sb,
// 7 Izz/Γ, 8 Ixz/Γ, 9 Ixx/Γ, 10 q̄S/(m g0).
class LateralFd final : public FrequencyDomainModel {
 public:
  std::string name() const override { return "sidpac-lat"; }
  const std::vector<std::string>& parameter_names() const override { return names_; }
  const std::vector<std::string>& output_names() const override { return outputs_; }
  std::vector<FdEquation> equations() const override {
    return {{"CY", {"beta", "rhat", "rudder"}},
            {"Cl", {"beta", "phat", "rhat", "aileron", "rudder"}},
            {"Cn", {"beta", "phat", "rhat", "aileron", "rudder"}}};
  }
  FdRecord prepare(const flight_data::Maneuver& m) const override {
    const std::string model = "sidpac-lat frequency-domain";
    const double g0 = units::kStandardGravity;
    FdRecord r;
    r.id = m.metadata().maneuver_id;
    r.dt = m.sample_interval_s();
    r.z = perturbations(m, {"beta", "p", "r", "phi", "ay"}, {1, 1, 1, 1, 1.0 / g0}, model);
    r.u = perturbations(m, {"aileron", "rudder"}, {1, 1}, model);
    const double v = detail::mean(detail::required(m, "V", model));
    const double qbar = detail::mean(detail::required(m, "qbar", model));
    const double alpha = detail::mean(detail::required(m, "alpha", model));
    const double theta = detail::mean(detail::required(m, "theta", model));
    const double mass = detail::mean(detail::mass_property(m, "mass", model));
    const double ixx = detail::mean(detail::mass_property(m, "Ixx", model));
    const double izz = detail::mean(detail::mass_property(m, "Izz", model));
    const double ixz = detail::mean(detail::mass_property(m, "Ixz", model));
    const double area = detail::mean(detail::geometry(m, "S", model));
    const double span = detail::mean(detail::geometry(m, "b", model));
    const double gamma = ixx * izz - ixz * ixz;
    r.c.resize(11);
    r.c << qbar * area / (mass * v), std::sin(alpha), std::cos(alpha), g0 * std::cos(theta) / v,
        std::tan(theta), span / (2.0 * v), qbar * area * span, izz / gamma, ixz / gamma,
        ixx / gamma, qbar * area / (mass * g0);
    return r;
  }
  StateSpace system(const Eigen::VectorXd& c, const Eigen::VectorXd& p) const override {
    StateSpace s;
    const double k1 = c[0], b2v = c[5], qsb = c[6], k2 = c[10];
    s.a = Eigen::MatrixXd::Zero(4, 4);
    s.b = Eigen::MatrixXd::Zero(4, 2);
    s.a.row(0) << k1 * p[0], c[1], -c[2] + k1 * p[1] * b2v, c[3];
    const Eigen::RowVector4d roll(qsb * p[3], qsb * p[4] * b2v, qsb * p[5] * b2v, 0.0);
    const Eigen::RowVector4d yaw(qsb * p[8], qsb * p[9] * b2v, qsb * p[10] * b2v, 0.0);
    const Eigen::RowVector2d roll_u(qsb * p[6], qsb * p[7]), yaw_u(qsb * p[11], qsb * p[12]);
    s.a.row(1) = c[7] * roll + c[8] * yaw;
    s.a.row(2) = c[8] * roll + c[9] * yaw;
    s.a.row(3) << 0.0, 1.0, c[4], 0.0;
    s.b.row(0) << 0.0, k1 * p[2];
    s.b.row(1) = c[7] * roll_u + c[8] * yaw_u;
    s.b.row(2) = c[8] * roll_u + c[9] * yaw_u;
    s.c = Eigen::MatrixXd::Zero(5, 4);
    s.c.topRows(4).setIdentity();
    s.c.row(4) << k2 * p[0], 0.0, k2 * p[1] * b2v, 0.0;
    s.d = Eigen::MatrixXd::Zero(5, 2);
    s.d(4, 1) = k2 * p[2];
    return s;
  }
  Eigen::VectorXd typical_start() const override {
    Eigen::VectorXd s(13);
    s << -0.8, 0.8, 0.3, -0.1, -0.5, 0.15, -0.2, 0.03, 0.08, -0.05, -0.2, 0.0, -0.12;
    return s;
  }

 private:
  std::vector<std::string> names_ = {"CY.beta", "CY.rhat",    "CY.rudder", "Cl.beta", "Cl.phat",
                                     "Cl.rhat", "Cl.aileron", "Cl.rudder", "Cn.beta", "Cn.phat",
                                     "Cn.rhat", "Cn.aileron", "Cn.rudder"};
  std::vector<std::string> outputs_ = {"beta", "p", "r", "phi", "ay"};
};

// Constants c: 0 q̄S/(mV), 1 q̄Sc̄/Iyy, 2 c̄/2V, 3 q̄S/(m g0).
class LongitudinalFd final : public FrequencyDomainModel {
 public:
  std::string name() const override { return "sidpac-lon"; }
  const std::vector<std::string>& parameter_names() const override { return names_; }
  const std::vector<std::string>& output_names() const override { return outputs_; }
  std::vector<FdEquation> equations() const override {
    return {{"CZ", {"alpha", "elevator"}}, {"Cm", {"alpha", "qhat", "elevator"}}};
  }
  FdRecord prepare(const flight_data::Maneuver& m) const override {
    const std::string model = "sidpac-lon frequency-domain";
    const double g0 = units::kStandardGravity;
    FdRecord r;
    r.id = m.metadata().maneuver_id;
    r.dt = m.sample_interval_s();
    r.z = perturbations(m, {"alpha", "q", "az"}, {1, 1, 1.0 / g0}, model);
    r.u = perturbations(m, {"elevator"}, {1}, model);
    const double v = detail::mean(detail::required(m, "V", model));
    const double qbar = detail::mean(detail::required(m, "qbar", model));
    const double mass = detail::mean(detail::mass_property(m, "mass", model));
    const double iyy = detail::mean(detail::mass_property(m, "Iyy", model));
    const double area = detail::mean(detail::geometry(m, "S", model));
    const double chord = detail::mean(detail::geometry(m, "cbar", model));
    r.c.resize(4);
    r.c << qbar * area / (mass * v), qbar * area * chord / iyy, chord / (2.0 * v),
        qbar * area / (mass * g0);
    return r;
  }
  StateSpace system(const Eigen::VectorXd& c, const Eigen::VectorXd& p) const override {
    StateSpace s;
    s.a.resize(2, 2);
    s.a << c[0] * p[0], 1.0, c[1] * p[2], c[1] * c[2] * p[3];
    s.b.resize(2, 1);
    s.b << c[0] * p[1], c[1] * p[4];
    s.c.resize(3, 2);
    s.c << 1.0, 0.0, 0.0, 1.0, c[3] * p[0], 0.0;
    s.d = Eigen::MatrixXd::Zero(3, 1);
    s.d(2, 0) = c[3] * p[1];
    return s;
  }
  Eigen::VectorXd typical_start() const override {
    Eigen::VectorXd s(5);
    s << -5.0, -0.4, -1.0, -20.0, -1.5;
    return s;
  }

 private:
  std::vector<std::string> names_ = {"CZ.alpha", "CZ.elevator", "Cm.alpha", "Cm.qhat",
                                     "Cm.elevator"};
  std::vector<std::string> outputs_ = {"alpha", "q", "az"};
};

}  // namespace

bool is_frequency_domain_model(const std::string& name) {
  return name == "sidpac-lat" || name == "sidpac-lon";
}

std::unique_ptr<FrequencyDomainModel> make_frequency_domain_model(const std::string& name) {
  if (name == "sidpac-lat") return std::make_unique<LateralFd>();
  if (name == "sidpac-lon") return std::make_unique<LongitudinalFd>();
  throw InputError({.channel = "--model"}, "model '" + name + "' has no frequency-domain form",
                   "use --model sidpac-lat or sidpac-lon with --method fdls|fdoe");
}

}  // namespace tailsim::estimation

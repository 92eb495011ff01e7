#include "estimation/oe_lateral_model.h"

#include <array>
#include <cmath>

#include "core/units.h"
#include "estimation/least_squares.h"
#include "estimation/oe_cost_function.h"
#include "estimation/oe_record_helpers.h"
#include "estimation/regressor_pool.h"

namespace tailsim::estimation {
namespace {

// Constants c: 0 q̄S/(mV), 1 sin α, 2 cos α, 3 g cos θ/V, 4 tan θ, 5 b/2V, 6 q̄Sb, 7 Ixx,
// 8 Izz, 9 Ixz, 10 q̄S/(m g0). Inputs u: 0 δa, 1 δr.
struct LateralDynamics {
  static constexpr int kShared = 13, kLocal = 9, kOutputs = 5;

  template <class T>
  static void derivative(const Eigen::VectorXd& c, const T* s, const T* l, const T* x, double da,
                         double dr, T* xdot) {
    const T& beta = x[0];
    const T& p = x[1];
    const T& r = x[2];
    const T& phi = x[3];
    const T phat = c[5] * p, rhat = c[5] * r;
    const T cy = s[0] * beta + s[1] * rhat + s[2] * dr;
    const T roll = c[6] * (s[3] * beta + s[4] * phat + s[5] * rhat + s[6] * da + s[7] * dr);
    const T yaw = c[6] * (s[8] * beta + s[9] * phat + s[10] * rhat + s[11] * da + s[12] * dr);
    const double gamma = c[7] * c[8] - c[9] * c[9];
    xdot[0] = c[0] * cy + c[1] * p - c[2] * r + c[3] * phi + l[4];
    xdot[1] = (c[8] * roll + c[9] * yaw) / gamma + l[5];
    xdot[2] = (c[9] * roll + c[7] * yaw) / gamma + l[6];
    xdot[3] = p + c[4] * r + l[7];
  }

  template <class T>
  static void output(const Eigen::VectorXd& c, const T* s, const T* l, const T* x, double dr,
                     T* y) {
    for (int i = 0; i < 4; ++i) y[i] = x[i];
    y[4] = c[10] * (s[0] * x[0] + s[1] * c[5] * x[2] + s[2] * dr) + l[8];
  }

  template <class T>
  using State = std::array<T, 4>;  // β, p, r, φ

  template <class T>
  static State<T> initial_state(const T* l) {
    return {l[0], l[1], l[2], l[3]};
  }

  // Calls sink(k, y_k) with the kOutputs outputs of samples k = begin .. end − 1 in turn,
  // advancing x from sample begin to sample end (the last sample's state is not stepped).
  template <class T, class Sink>
  static void simulate(const OeRecord& rec, const T* s, const T* l, State<T>& x, Eigen::Index begin,
                       Eigen::Index end, Sink&& sink) {
    const Eigen::Index n = rec.z.rows();
    const double h = rec.dt;
    for (Eigen::Index k = begin; k < end; ++k) {
      T y[kOutputs];
      output(rec.c, s, l, x.data(), rec.u(k, 1), y);
      sink(k, static_cast<const T*>(y));
      if (k + 1 == n) break;
      T k1[4], xm[4], k2[4];
      derivative(rec.c, s, l, x.data(), rec.u(k, 0), rec.u(k, 1), k1);
      for (int i = 0; i < 4; ++i) xm[i] = x[i] + (0.5 * h) * k1[i];
      const double da = 0.5 * (rec.u(k, 0) + rec.u(k + 1, 0));
      const double dr = 0.5 * (rec.u(k, 1) + rec.u(k + 1, 1));
      derivative(rec.c, s, l, xm, da, dr, k2);
      for (int i = 0; i < 4; ++i) x[i] = x[i] + h * k2[i];
    }
  }
};

class LateralModel final : public OutputErrorModel {
 public:
  explicit LateralModel(LateralModelOptions o) : options_(o) {}

  std::string name() const override { return options_.hold_initial_state ? "sidpac-lat" : "lat"; }
  const std::vector<std::string>& shared_names() const override { return shared_; }
  const std::vector<std::string>& local_names() const override { return local_; }
  const std::vector<std::string>& output_names() const override { return outputs_; }
  std::vector<int> held_local() const override {
    if (options_.hold_initial_state) return {0, 1, 2, 3};
    return {};
  }

  OeRecord prepare(const flight_data::Maneuver& m) const override {
    const std::string model = "lateral";
    const auto n = static_cast<Eigen::Index>(m.samples());
    OeRecord rec;
    rec.id = m.metadata().maneuver_id;
    rec.dt = m.sample_interval_s();
    const double g0 = units::kStandardGravity;
    const std::vector<std::string> outs = {"beta", "p", "r", "phi", "ay"};
    rec.z.resize(n, 5);
    for (int j = 0; j < 5; ++j) {
      const auto v = detail::required(m, outs[static_cast<std::size_t>(j)], model);
      const double scale = j == 4 ? 1.0 / g0 : 1.0;
      for (Eigen::Index k = 0; k < n; ++k)
        rec.z(k, j) = (v[static_cast<std::size_t>(k)] - v[0]) * scale;
    }
    rec.u.resize(n, 2);
    const std::vector<std::string> ins = {"aileron", "rudder"};
    for (int j = 0; j < 2; ++j) {
      const auto v = detail::required(m, ins[static_cast<std::size_t>(j)], model);
      for (Eigen::Index k = 0; k < n; ++k) rec.u(k, j) = v[static_cast<std::size_t>(k)] - v[0];
    }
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
    rec.c.resize(11);
    rec.c << qbar * area / (mass * v), std::sin(alpha), std::cos(alpha), g0 * std::cos(theta) / v,
        std::tan(theta), span / (2.0 * v), qbar * area * span, ixx, izz, ixz,
        qbar * area / (mass * g0);
    rec.local_start = Eigen::VectorXd::Zero(9);
    return rec;
  }

  Eigen::VectorXd shared_start(const std::vector<flight_data::Maneuver>& maneuvers) const override {
    Eigen::VectorXd s(13);
    // Typical light-twin values, used when the files have no coefficient columns.
    s << -0.8, 0.8, 0.3, -0.1, -0.5, 0.15, -0.2, 0.03, 0.08, -0.05, -0.2, 0.0, -0.12;
    const auto has_all = [&](const char* ch) {
      for (const auto& m : maneuvers)
        if (!m.has(ch) || !m.has("phat") || !m.has("rhat")) return false;
      return true;
    };
    if (!has_all("CY") || !has_all("Cl") || !has_all("Cn")) return s;
    const auto fit = [&](const char* ch, const std::vector<std::string>& terms) {
      return least_squares(build_regressors(maneuvers, terms), stack_response(maneuvers, ch));
    };
    const auto cy = fit("CY", {"beta", "rhat", "rudder", "bias"});
    const auto cl = fit("Cl", {"beta", "phat", "rhat", "aileron", "rudder", "bias"});
    const auto cn = fit("Cn", {"beta", "phat", "rhat", "aileron", "rudder", "bias"});
    if (!cy.ok() || !cl.ok() || !cn.ok()) return s;
    for (int i = 0; i < 3; ++i) s[i] = cy.terms[static_cast<std::size_t>(i)].value;
    for (int i = 0; i < 5; ++i) {
      s[3 + i] = cl.terms[static_cast<std::size_t>(i)].value;
      s[8 + i] = cn.terms[static_cast<std::size_t>(i)].value;
    }
    return s;
  }

  Eigen::MatrixXd simulate(const OeRecord& record, const Eigen::VectorXd& shared,
                           const Eigen::VectorXd& local) const override {
    return detail::simulate_outputs<LateralDynamics>(record, shared, local);
  }

  ceres::CostFunction* cost_function(const OeRecord& record,
                                     std::shared_ptr<const Eigen::VectorXd> weights,
                                     Differentiation differentiation) const override {
    return detail::make_cost_function<LateralDynamics>(record, std::move(weights), differentiation);
  }

  std::vector<ceres::CostFunction*> cost_functions(const OeRecord& record,
                                                   std::shared_ptr<const Eigen::VectorXd> weights,
                                                   Differentiation differentiation) const override {
    return detail::make_cost_functions<LateralDynamics>(record, std::move(weights), differentiation,
                                                        true);
  }

  bool residual_jacobian(const OeRecord& record, std::shared_ptr<const Eigen::VectorXd> weights,
                         const Eigen::VectorXd& shared, const Eigen::VectorXd& local,
                         const JacobianRows& rows) const override {
    return detail::stream_residual_jacobian<LateralDynamics>(record, *weights, shared, local, rows);
  }

 private:
  LateralModelOptions options_;
  std::vector<std::string> shared_ = {"CY.beta", "CY.rhat",    "CY.rudder", "Cl.beta", "Cl.phat",
                                      "Cl.rhat", "Cl.aileron", "Cl.rudder", "Cn.beta", "Cn.phat",
                                      "Cn.rhat", "Cn.aileron", "Cn.rudder"};
  std::vector<std::string> local_ = {"beta0",  "p0",     "r0",       "phi0", "b_betadot",
                                     "b_pdot", "b_rdot", "b_phidot", "b_ay"};
  std::vector<std::string> outputs_ = {"beta", "p", "r", "phi", "ay"};
};

}  // namespace

std::unique_ptr<OutputErrorModel> make_lateral_model(const LateralModelOptions& options) {
  return std::make_unique<LateralModel>(options);
}

}  // namespace tailsim::estimation

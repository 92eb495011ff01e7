#include "estimation/oe_longitudinal_model.h"

#include <array>
#include <cmath>

#include "core/units.h"
#include "estimation/least_squares.h"
#include "estimation/oe_cost_function.h"
#include "estimation/oe_record_helpers.h"
#include "estimation/regressor_pool.h"
#include "estimation/smoothing.h"

namespace tailsim::estimation {
namespace {

// Measured columns u: 0 δe, 1 V, 2 β, 3 p, 4 r, 5 φ, 6 θ, 7 q̄, 8 q̂, 9 ax, 10 mass, 11 Ixx,
// 12 Iyy, 13 Izz, 14 Ixz. Constants c: 0 S, 1 c̄, 2 α_ref, 3 δe_ref.
constexpr int kColumns = 15;

struct LongitudinalDynamics {
  static constexpr int kShared = 5, kLocal = 5, kOutputs = 3;

  template <class T>
  static T cz(const Eigen::VectorXd& c, const T* s, const T* l, const T& alpha, double de) {
    return l[2] + s[0] * (alpha - c[2]) + s[1] * (de - c[3]);
  }

  template <class T>
  static void derivative(const Eigen::VectorXd& c, const T* s, const T* l, const T* x,
                         const double* m, T* xdot) {
    using std::cos;
    using std::sin;
    const double g = units::kStandardGravity;
    const T& alpha = x[0];
    const T& q = x[1];
    const T czv = cz(c, s, l, alpha, m[0]);
    const T cm = l[3] + s[2] * (alpha - c[2]) + s[3] * m[8] + s[4] * (m[0] - c[3]);
    const double v = m[1], beta = m[2], p = m[3], r = m[4], phi = m[5], theta = m[6];
    const double qbar = m[7], ax = m[9], mass = m[10];
    const T ca = cos(alpha), sa = sin(alpha);
    xdot[0] = q - std::tan(beta) * (p * ca + r * sa) +
              (ca * (qbar * c[0] * czv / mass + g * std::cos(theta) * std::cos(phi)) -
               sa * (ax - g * std::sin(theta))) /
                  (v * std::cos(beta));
    xdot[1] = (qbar * c[0] * c[1] * cm + (m[13] - m[11]) * p * r + m[14] * (r * r - p * p)) / m[12];
  }

  template <class T>
  using State = std::array<T, 2>;  // α, q

  template <class T>
  static State<T> initial_state(const T* l) {
    return {l[0], l[1]};
  }

  // Calls sink(k, y_k) with the kOutputs outputs of samples k = begin .. end − 1 in turn,
  // advancing x from sample begin to sample end (the last sample's state is not stepped).
  template <class T, class Sink>
  static void simulate(const OeRecord& rec, const T* s, const T* l, State<T>& x, Eigen::Index begin,
                       Eigen::Index end, Sink&& sink) {
    const Eigen::Index n = rec.z.rows();
    const double h = rec.dt;
    const double g0 = units::kStandardGravity;
    double now[kColumns], mid[kColumns];
    for (Eigen::Index k = begin; k < end; ++k) {
      for (int j = 0; j < kColumns; ++j) now[j] = rec.u(k, j);
      T yk[kOutputs];
      yk[0] = x[0];
      yk[1] = x[1];
      yk[2] = now[7] * rec.c[0] * cz(rec.c, s, l, x[0], now[0]) / (now[10] * g0) + l[4];
      sink(k, static_cast<const T*>(yk));
      if (k + 1 == n) break;
      for (int j = 0; j < kColumns; ++j) mid[j] = 0.5 * (now[j] + rec.u(k + 1, j));
      T k1[2], xm[2], k2[2];
      derivative(rec.c, s, l, x.data(), now, k1);
      for (int i = 0; i < 2; ++i) xm[i] = x[i] + (0.5 * h) * k1[i];
      derivative(rec.c, s, l, xm, mid, k2);
      for (int i = 0; i < 2; ++i) x[i] = x[i] + h * k2[i];
    }
  }
};

class LongitudinalModel final : public OutputErrorModel {
 public:
  explicit LongitudinalModel(LongitudinalModelOptions o) : options_(o) {}

  std::string name() const override { return options_.hold_initial_state ? "sidpac-lon" : "lon"; }
  const std::vector<std::string>& shared_names() const override { return shared_; }
  const std::vector<std::string>& local_names() const override { return local_; }
  const std::vector<std::string>& output_names() const override { return outputs_; }
  std::vector<int> held_local() const override {
    if (options_.hold_initial_state) return {0, 1};
    return {};
  }

  OeRecord prepare(const flight_data::Maneuver& m) const override {
    const std::string model = "longitudinal";
    const auto n = static_cast<Eigen::Index>(m.samples());
    OeRecord rec;
    rec.id = m.metadata().maneuver_id;
    rec.dt = m.sample_interval_s();
    const double g0 = units::kStandardGravity;
    const auto alpha = detail::required(m, "alpha", model);
    const auto q = detail::required(m, "q", model);
    const auto az = detail::required(m, "az", model);
    rec.z.resize(n, 3);
    for (Eigen::Index k = 0; k < n; ++k) {
      const auto i = static_cast<std::size_t>(k);
      rec.z(k, 0) = alpha[i];
      rec.z(k, 1) = q[i];
      rec.z(k, 2) = az[i] / g0;
    }
    std::vector<std::vector<double>> cols;
    for (const char* name : {"elevator", "V", "beta", "p", "r", "phi", "theta", "qbar"})
      cols.push_back(detail::required(m, name, model));
    const auto v = detail::required(m, "V", model);
    const auto cbar = detail::geometry(m, "cbar", model);
    if (m.has("qhat")) {
      cols.push_back(detail::required(m, "qhat", model));
    } else {
      std::vector<double> qhat(m.samples());
      for (std::size_t i = 0; i < qhat.size(); ++i) qhat[i] = q[i] * cbar[i] / (2.0 * v[i]);
      cols.push_back(qhat);
    }
    cols.push_back(detail::required(m, "ax", model));
    for (const char* name : {"mass", "Ixx", "Iyy", "Izz", "Ixz"})
      cols.push_back(detail::mass_property(m, name, model));
    rec.u.resize(n, kColumns);
    for (int j = 0; j < kColumns; ++j)
      for (Eigen::Index k = 0; k < n; ++k)
        rec.u(k, j) = cols[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
    rec.c.resize(4);
    rec.c << detail::mean(detail::geometry(m, "S", model)), detail::mean(cbar), alpha[0],
        cols[0][0];
    // x0 from the data, smoothed at the end point: a local quadratic over ±0.25 s.
    const auto half = static_cast<std::size_t>(std::lround(0.25 / rec.dt));
    const auto a0 = local_polynomial(alpha, rec.dt, half, 2, "alpha").value[0];
    const auto q0 = local_polynomial(q, rec.dt, half, 2, "q").value[0];
    rec.local_start.resize(5);
    rec.local_start << a0, q0, cz_start_, 0.0, 0.0;
    // CZ0 start from the first sample: az = q̄S CZ/(m g0).
    rec.local_start[2] = az[0] * cols[10][0] / (cols[7][0] * rec.c[0]);
    return rec;
  }

  Eigen::VectorXd shared_start(const std::vector<flight_data::Maneuver>& maneuvers) const override {
    Eigen::VectorXd s(5);
    s << -5.0, -0.4, -1.0, -30.0, -1.5;  // typical, when there are no coefficient columns
    for (const auto& m : maneuvers)
      if (!m.has("CZ") || !m.has("Cm") || !m.has("qhat")) return s;
    const auto fit = [&](const char* ch, const std::vector<std::string>& terms) {
      return least_squares(build_regressors(maneuvers, terms), stack_response(maneuvers, ch));
    };
    const auto czf = fit("CZ", {"alpha", "elevator", "bias"});
    const auto cmf = fit("Cm", {"alpha", "qhat", "elevator", "bias"});
    if (!czf.ok() || !cmf.ok()) return s;
    s << czf.terms[0].value, czf.terms[1].value, cmf.terms[0].value, cmf.terms[1].value,
        cmf.terms[2].value;
    return s;
  }

  Eigen::MatrixXd simulate(const OeRecord& record, const Eigen::VectorXd& shared,
                           const Eigen::VectorXd& local) const override {
    return detail::simulate_outputs<LongitudinalDynamics>(record, shared, local);
  }

  ceres::CostFunction* cost_function(const OeRecord& record,
                                     std::shared_ptr<const Eigen::VectorXd> weights,
                                     Differentiation differentiation) const override {
    return detail::make_cost_function<LongitudinalDynamics>(record, std::move(weights),
                                                            differentiation);
  }

  std::vector<ceres::CostFunction*> cost_functions(const OeRecord& record,
                                                   std::shared_ptr<const Eigen::VectorXd> weights,
                                                   Differentiation differentiation) const override {
    return detail::make_cost_functions<LongitudinalDynamics>(record, std::move(weights),
                                                             differentiation, true);
  }

  bool residual_jacobian(const OeRecord& record, std::shared_ptr<const Eigen::VectorXd> weights,
                         const Eigen::VectorXd& shared, const Eigen::VectorXd& local,
                         const JacobianRows& rows) const override {
    return detail::stream_residual_jacobian<LongitudinalDynamics>(record, *weights, shared, local,
                                                                  rows);
  }

 private:
  LongitudinalModelOptions options_;
  double cz_start_ = 0.0;
  std::vector<std::string> shared_ = {"CZ.alpha", "CZ.elevator", "Cm.alpha", "Cm.qhat",
                                      "Cm.elevator"};
  std::vector<std::string> local_ = {"alpha0", "q0", "CZ.bias", "Cm.bias", "b_az"};
  std::vector<std::string> outputs_ = {"alpha", "q", "az"};
};

}  // namespace

std::unique_ptr<OutputErrorModel> make_longitudinal_model(const LongitudinalModelOptions& options) {
  return std::make_unique<LongitudinalModel>(options);
}

}  // namespace tailsim::estimation

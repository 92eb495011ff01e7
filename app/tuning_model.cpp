#include "app/tuning_model.h"

#include <ceres/dynamic_autodiff_cost_function.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "app/maneuver_replay.h"
#include "core/input_error.h"
#include "core/units.h"
#include "simulator/simulation.h"

namespace tailsim::cli {
namespace {

using estimation::OeRecord;
constexpr int kOutputs = 5;
constexpr int kLocal = 6;  // V0, alpha0, q0, theta0, b_alpha, b_az

struct TuningResidual {
  const TuningModel* model;
  const OeRecord* record;
  std::shared_ptr<const Eigen::VectorXd> weights;

  template <class T>
  bool operator()(T const* const* p, T* residuals) const {
    try {
      model->run(*record, p[0], p[1], residuals);
    } catch (const InputError&) {
      return false;  // a table left its range: Ceres rejects the step
    } catch (const std::out_of_range&) {
      return false;  // the altitude left the atmosphere
    }
    const Eigen::Index n = record->z.rows();
    const auto& w = *weights;
    for (Eigen::Index k = 0; k < n; ++k)
      for (int j = 0; j < kOutputs; ++j) {
        T& r = residuals[k * kOutputs + j];
        r = (r - record->z(k, j)) * w[j];
      }
    return true;
  }
};

template <int Stride>
ceres::CostFunction* autodiff(TuningResidual f, int shared, int residuals) {
  auto* c = new ceres::DynamicAutoDiffCostFunction<TuningResidual, Stride>(new TuningResidual(std::move(f)));
  c->AddParameterBlock(shared);
  c->AddParameterBlock(kLocal);
  c->SetNumResiduals(residuals);
  return c;
}

}  // namespace

TuningModel::TuningModel(AeroDatabase db, std::vector<TuningParameter> parameters)
    : db_(std::move(db)),
      parameters_(std::move(parameters)),
      local_names_{"V0", "alpha0", "q0", "theta0", "b_alpha", "b_az"},
      output_names_{"alpha", "q", "theta", "V", "az"} {
  for (const TuningParameter& p : parameters_) {
    terms_.push_back(p.term);
    shared_names_.push_back(p.name);
  }
}

template <class T>
void TuningModel::run(const OeRecord& record, const T* shared, const T* local, T* y) const {
  namespace rb = simulator::rigid_body;
  const Context& c = contexts_.at(static_cast<std::size_t>(record.c[0]));
  const simulator::AircraftModel& model = c.replay.model;
  const simulator::RigidBodyState<double>& b0 = simulator::aircraft_model::Body::get(c.replay.initial);
  simulator::RigidBodyState<T> body = b0.template cast<T>();
  const double v_measured = std::sqrt(b0[rb::kU] * b0[rb::kU] + b0[rb::kV] * b0[rb::kV] + b0[rb::kW] * b0[rb::kW]);
  const double beta = std::asin(b0[rb::kV] / v_measured);
  const T& v0 = local[0];
  const T& alpha0 = local[1];
  using std::cos;
  using std::sin;
  body[rb::kU] = v0 * cos(alpha0) * cos(beta);
  body[rb::kV] = v0 * sin(beta);
  body[rb::kW] = v0 * sin(alpha0) * cos(beta);
  body[rb::kQ] = local[2];
  body[rb::kTheta] = local[3];
  const simulator::AircraftState<T> x0 = model.steady_state(body, T(c.elevator0), c.time.front());
  const simulator::AeroAdjustments<T> adjust{terms_, shared};
  const simulator::SimulationHistory<T> h = simulator::simulate(model, x0, c.time, 0.0, adjust);
  const double g = units::kStandardGravity;
  for (std::size_t k = 0; k < h.outputs.size(); ++k) {
    const simulator::SimulationOutputs<T>& o = h.outputs[k];
    T* row = y + k * kOutputs;
    row[0] = o.alpha + local[4];
    row[1] = o.q;
    row[2] = o.theta;
    row[3] = o.airspeed;
    row[4] = -o.nz * g + local[5];
  }
}

// The Jet of 20 shared + 6 local parameters, for callers that build their own cost
// function of fixed dimensions (bench/tuning_bench.cpp compares it with the dynamic one).
template void TuningModel::run<ceres::Jet<double, 26>>(const OeRecord&, const ceres::Jet<double, 26>*,
                                                       const ceres::Jet<double, 26>*,
                                                       ceres::Jet<double, 26>*) const;

OeRecord TuningModel::prepare(const flight_data::Maneuver& m) const {
  for (const char* name : {"V", "alpha", "q", "theta", "az", "elevator", "alt"})
    if (!m.has(name))
      throw InputError({.file = m.metadata().source_file, .channel = name},
                       fmt::format("maneuver '{}' has no '{}' channel, needed by the tuning",
                                   m.metadata().maneuver_id, name),
                       fmt::format("add the {} channel to the file", name));
  const ManeuverReplay r = replay_record(m, db_.wing().area);
  Context c{simulator::make_replay(db_, r.setup, r.record), r.record.time, r.record.elevator.front()};
  OeRecord rec;
  rec.id = m.metadata().maneuver_id;
  rec.dt = m.sample_interval_s();
  const std::size_t n = m.samples();
  rec.z.resize(static_cast<Eigen::Index>(n), kOutputs);
  const char* outputs[kOutputs] = {"alpha", "q", "theta", "V", "az"};
  for (int j = 0; j < kOutputs; ++j) {
    const auto v = m.values(outputs[j]);
    for (std::size_t k = 0; k < n; ++k) rec.z(static_cast<Eigen::Index>(k), j) = v[k];
  }
  rec.local_start.resize(kLocal);
  rec.local_start << m.values("V")[0], m.values("alpha")[0], m.values("q")[0],
      m.values("theta")[0], 0.0, 0.0;
  rec.c.resize(1);
  rec.c[0] = static_cast<double>(contexts_.size());
  contexts_.push_back(std::move(c));
  return rec;
}

Eigen::VectorXd TuningModel::shared_start(const std::vector<flight_data::Maneuver>&) const {
  Eigen::VectorXd s(static_cast<Eigen::Index>(parameters_.size()));
  for (std::size_t i = 0; i < parameters_.size(); ++i) s[static_cast<Eigen::Index>(i)] = parameters_[i].start;
  return s;
}

Eigen::MatrixXd TuningModel::simulate(const OeRecord& record, const Eigen::VectorXd& shared,
                                      const Eigen::VectorXd& local) const {
  const Eigen::Index n = record.z.rows();
  std::vector<double> y(static_cast<std::size_t>(n * kOutputs));
  run(record, shared.data(), local.data(), y.data());
  Eigen::MatrixXd out(n, kOutputs);
  for (Eigen::Index k = 0; k < n; ++k)
    for (int j = 0; j < kOutputs; ++j) out(k, j) = y[static_cast<std::size_t>(k * kOutputs + j)];
  return out;
}

ceres::CostFunction* TuningModel::cost_function(const OeRecord& record,
                                                std::shared_ptr<const Eigen::VectorXd> weights,
                                                estimation::Differentiation differentiation) const {
  const int shared = static_cast<int>(parameters_.size());
  const int residuals = static_cast<int>(record.z.rows()) * kOutputs;
  TuningResidual f{this, &record, std::move(weights)};
  if (differentiation == estimation::Differentiation::numeric_central) {
    auto* c = new ceres::DynamicNumericDiffCostFunction<TuningResidual, ceres::CENTRAL>(
        new TuningResidual(std::move(f)));
    c->AddParameterBlock(shared);
    c->AddParameterBlock(kLocal);
    c->SetNumResiduals(residuals);
    return c;
  }
  // One Jet pass over both blocks when they fit in the stride (Ceres makes more passes
  // otherwise); strides sized to the usual parameter counts.
  const int total = shared + kLocal;
  if (total <= 8) return autodiff<8>(std::move(f), shared, residuals);
  if (total <= 16) return autodiff<16>(std::move(f), shared, residuals);
  if (total <= 26) return autodiff<26>(std::move(f), shared, residuals);
  return autodiff<32>(std::move(f), shared, residuals);
}

}  // namespace tailsim::cli

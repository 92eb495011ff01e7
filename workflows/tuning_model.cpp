#include "workflows/tuning_model.h"

#include <ceres/dynamic_autodiff_cost_function.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/input_error.h"
#include "core/numerical_error.h"
#include "core/units.h"
#include "estimation/oe_residuals.h"
#include "simulator/simulation.h"
#include "workflows/maneuver_replay.h"

namespace tailsim::workflows {
namespace {

using estimation::OeRecord;

TuningAxes axes_of(const std::vector<TuningParameter>& parameters) {
  return std::any_of(
             parameters.begin(), parameters.end(),
             [](const TuningParameter& p) { return simulator::lateral_table(p.term.table); })
             ? TuningAxes::both
             : TuningAxes::longitudinal;
}

struct TuningResidual {
  const TuningModel* model;
  const OeRecord* record;
  std::shared_ptr<const Eigen::VectorXd> weights;

  template <class T>
  bool operator()(T const* const* p, T* residuals) const {
    try {
      model->run(*record, p[0], p[1], residuals);
    } catch (const NumericalError&) {
      return false;  // a table or the atmosphere left its range: Ceres rejects the step
    }
    estimation::weigh_residuals(*record, *weights, residuals);
    return true;
  }
};

template <int Stride>
ceres::CostFunction* autodiff(TuningResidual f, int shared, int local, int residuals) {
  auto* c = new ceres::DynamicAutoDiffCostFunction<TuningResidual, Stride>(
      new TuningResidual(std::move(f)));
  c->AddParameterBlock(shared);
  c->AddParameterBlock(local);
  c->SetNumResiduals(residuals);
  return c;
}

}  // namespace

TuningModel::TuningModel(AeroDatabase db, std::vector<TuningParameter> parameters,
                         ReplayStart start)
    : db_(std::move(db)),
      parameters_(std::move(parameters)),
      start_(start),
      axes_(axes_of(parameters_)),
      local_names_{"V0", "alpha0", "q0", "theta0", "b_alpha", "b_az"},
      output_names_{"alpha", "q", "theta", "V", "az"} {
  if (axes_ == TuningAxes::both) {
    local_names_.insert(local_names_.end(), {"beta0", "p0", "r0", "phi0", "b_beta", "b_ay"});
    output_names_.insert(output_names_.end(), {"beta", "p", "r", "phi", "ay"});
  }
  // Trim-bias increments (with a start window): the lateral ones whenever lateral tables are
  // tuned; the longitudinal ones unless a tuned table carries a constant part (CX_wb CZ_wb
  // Cm_wb and the tail's CL_t CD_t Cm_t), whose scale a bias would only alias.
  const bool window = start_.window.has_value();
  longitudinal_biases_ =
      window && std::none_of(parameters_.begin(), parameters_.end(), [](const TuningParameter& p) {
        using A = simulator::AdjustedTable;
        const A t = p.term.table;
        // An elevator term is zero at zero deflection: no constant part to alias a bias.
        return t != A::czq_wb && t != A::cmq_wb && !simulator::lateral_table(t) &&
               p.term.kind != simulator::AdjustmentKind::elevator;
      });
  lateral_biases_ = window && axes_ == TuningAxes::both;
  bias_local_ = local_names_.size();
  if (longitudinal_biases_) local_names_.insert(local_names_.end(), {"dCX", "dCZ", "dCm"});
  if (lateral_biases_) local_names_.insert(local_names_.end(), {"dCY", "dCl", "dCn"});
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
  const simulator::RigidBodyState<double>& b0 =
      simulator::aircraft_model::Body::get(c.replay.initial);
  simulator::RigidBodyState<T> body = b0.template cast<T>();
  const double v_measured =
      std::sqrt(b0[rb::kU] * b0[rb::kU] + b0[rb::kV] * b0[rb::kV] + b0[rb::kW] * b0[rb::kW]);
  using std::cos;
  using std::sin;
  const bool both = axes_ == TuningAxes::both;
  const T& v0 = local[0];
  const T& alpha0 = local[1];
  const T beta0 = both ? local[6] : T(std::asin(b0[rb::kV] / v_measured));
  body[rb::kU] = v0 * cos(alpha0) * cos(beta0);
  body[rb::kV] = v0 * sin(beta0);
  body[rb::kW] = v0 * sin(alpha0) * cos(beta0);
  body[rb::kQ] = local[2];
  body[rb::kTheta] = local[3];
  if (both) {
    body[rb::kP] = local[7];
    body[rb::kR] = local[8];
    body[rb::kPhi] = local[9];
  }
  const simulator::AircraftState<T> x0 = model.steady_state(body, T(c.elevator0), c.time.front());
  std::array<T, 6> bias{T(0.0), T(0.0), T(0.0), T(0.0), T(0.0), T(0.0)};  // CX CY CZ Cl Cm Cn
  const T* b = local + bias_local_;
  if (longitudinal_biases_) bias[0] = *b++, bias[2] = *b++, bias[4] = *b++;
  if (lateral_biases_) bias[1] = *b++, bias[3] = *b++, bias[5] = *b++;
  const bool biased = longitudinal_biases_ || lateral_biases_;
  const simulator::AeroAdjustments<T> adjust{terms_, shared, biased ? bias.data() : nullptr};
  const simulator::SimulationHistory<T> h = simulator::simulate(model, x0, c.time, 0.0, adjust);
  const double g = units::kStandardGravity;
  const std::size_t m = output_names_.size();
  for (std::size_t k = 0; k < h.outputs.size(); ++k) {
    const simulator::SimulationOutputs<T>& o = h.outputs[k];
    T* row = y + k * m;
    row[0] = o.alpha + local[4];
    row[1] = o.q;
    row[2] = o.theta;
    row[3] = o.airspeed;
    row[4] = -o.nz * g + local[5];
    if (both) {
      row[5] = o.beta + local[10];
      row[6] = o.p;
      row[7] = o.r;
      row[8] = o.phi;
      row[9] = o.ny * g + local[11];
    }
  }
}

// The Jet of 20 shared + 6 local parameters, for callers that build their own cost
// function of fixed dimensions (bench/tuning_bench.cpp compares it with the dynamic one).
template void TuningModel::run<ceres::Jet<double, 26>>(const OeRecord&,
                                                       const ceres::Jet<double, 26>*,
                                                       const ceres::Jet<double, 26>*,
                                                       ceres::Jet<double, 26>*) const;

OeRecord TuningModel::prepare(const flight_data::Maneuver& m) const {
  const bool both = axes_ == TuningAxes::both;
  std::vector<const char*> needed{"V", "alpha", "q", "theta", "az", "elevator", "alt"};
  if (both) needed.insert(needed.end(), {"beta", "p", "r", "phi", "ay", "aileron", "rudder"});
  for (const char* name : needed)
    if (!m.has(name))
      throw InputError({.file = m.metadata().source_file, .channel = name},
                       fmt::format("maneuver '{}' has no '{}' channel, needed by the tuning",
                                   m.metadata().maneuver_id, name),
                       fmt::format("add the {} channel to the file", name));
  const ManeuverReplay r = replay_record(m, db_, start_);
  Context c{simulator::make_replay(db_, r.setup, r.record), r.record.time,
            r.record.elevator.front()};
  OeRecord rec;
  rec.id = m.metadata().maneuver_id;
  rec.dt = m.sample_interval_s();
  const std::size_t n = m.samples();
  const std::size_t outputs = output_names_.size();
  rec.z.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(outputs));
  for (std::size_t j = 0; j < outputs; ++j) {
    const auto v = m.values(output_names_[j]);
    for (std::size_t k = 0; k < n; ++k)
      rec.z(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) = v[k];
  }
  rec.local_start = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(local_names_.size()));
  if (r.start) {  // the start window's initial state
    namespace rb = simulator::rigid_body;
    const simulator::RigidBodyState<double>& x0 = r.start->initial;
    const double v0 =
        std::sqrt(x0[rb::kU] * x0[rb::kU] + x0[rb::kV] * x0[rb::kV] + x0[rb::kW] * x0[rb::kW]);
    rec.local_start.head(6) << v0, std::atan2(x0[rb::kW], x0[rb::kU]), x0[rb::kQ], x0[rb::kTheta],
        0.0, 0.0;
    if (both)
      rec.local_start.segment(6, 6) << std::asin(x0[rb::kV] / v0), x0[rb::kP], x0[rb::kR],
          x0[rb::kPhi], 0.0, 0.0;
  } else {
    rec.local_start.head(6) << m.values("V")[0], m.values("alpha")[0], m.values("q")[0],
        m.values("theta")[0], 0.0, 0.0;
    if (both)
      rec.local_start.segment(6, 6) << m.values("beta")[0], m.values("p")[0], m.values("r")[0],
          m.values("phi")[0], 0.0, 0.0;
  }
  rec.c.resize(1);
  rec.c[0] = static_cast<double>(contexts_.size());
  contexts_.push_back(std::move(c));
  return rec;
}

Eigen::VectorXd TuningModel::shared_start(const std::vector<flight_data::Maneuver>&) const {
  Eigen::VectorXd s(static_cast<Eigen::Index>(parameters_.size()));
  for (std::size_t i = 0; i < parameters_.size(); ++i)
    s[static_cast<Eigen::Index>(i)] = parameters_[i].start;
  return s;
}

Eigen::MatrixXd TuningModel::simulate(const OeRecord& record, const Eigen::VectorXd& shared,
                                      const Eigen::VectorXd& local) const {
  return estimation::simulated_outputs(
      record.z.rows(), static_cast<Eigen::Index>(output_names_.size()),
      [&](double* y) { run(record, shared.data(), local.data(), y); });
}

ceres::CostFunction* TuningModel::cost_function(const OeRecord& record,
                                                std::shared_ptr<const Eigen::VectorXd> weights,
                                                estimation::Differentiation differentiation) const {
  const int shared = static_cast<int>(parameters_.size());
  const int local = static_cast<int>(local_names_.size());
  const int residuals = static_cast<int>(record.z.rows() * record.z.cols());
  TuningResidual f{this, &record, std::move(weights)};
  if (differentiation == estimation::Differentiation::numeric_central) {
    auto* c = new ceres::DynamicNumericDiffCostFunction<TuningResidual, ceres::CENTRAL>(
        new TuningResidual(std::move(f)));
    c->AddParameterBlock(shared);
    c->AddParameterBlock(local);
    c->SetNumResiduals(residuals);
    return c;
  }
  // One Jet pass over both blocks when they fit in the stride (Ceres makes more passes
  // otherwise); strides sized to the usual parameter counts.
  const int total = shared + local;
  if (total <= 8) return autodiff<8>(std::move(f), shared, local, residuals);
  if (total <= 16) return autodiff<16>(std::move(f), shared, local, residuals);
  if (total <= 26) return autodiff<26>(std::move(f), shared, local, residuals);
  return autodiff<32>(std::move(f), shared, local, residuals);
}

}  // namespace tailsim::workflows

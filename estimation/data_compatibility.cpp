#include "estimation/data_compatibility.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <span>

#include <fmt/format.h>

#include "core/input_error.h"
#include "core/units.h"
#include "estimation/end_point_smoothing.h"

namespace tailsim::estimation {
namespace {

using flight_data::Maneuver;

constexpr int kStates = 6;   // u v w phi theta psi
constexpr int kBiases = 6;   // ax ay az p q r
constexpr int kScales = 4;   // alpha beta phi theta
constexpr int kOffsets = 2;  // alpha beta
constexpr std::array<const char*, 6> kInputs = {"ax", "ay", "az", "p", "q", "r"};
constexpr std::array<const char*, 6> kOutputs = {"V", "alpha", "beta", "phi", "theta", "psi"};
constexpr std::array<const char*, 6> kStateNames = {"u", "v", "w", "phi", "theta", "psi"};

struct Record {
  double dt = 0.0;
  std::size_t samples = 0;
  std::array<std::vector<double>, 6> input;   // kInputs
  std::array<std::vector<double>, 6> output;  // kOutputs; psi unwrapped
  bool has_psi = false;
  std::array<double, 6> sigma{};  // per output channel
  std::vector<int> fitted;        // output channels fitted (kOutputs indices)
  bool scale_about_first = false;
  CompatibilityOptions::Integrator integrator = CompatibilityOptions::Integrator::runge_kutta_4;
  // SIDPAC's setup: states taken from the measurements (empty: integrated).
  std::array<std::vector<double>, 6> measured_state;
};

template <class T>
using Vec6 = std::array<T, 6>;

template <class T>
Vec6<T> kinematics(const Vec6<T>& s, const Vec6<T>& in) {
  using std::cos;
  using std::sin;
  using std::tan;
  constexpr double g = units::kStandardGravity;
  const T &u = s[0], &v = s[1], &w = s[2], &phi = s[3], &theta = s[4];
  const T &p = in[3], &q = in[4], &r = in[5];
  const T sphi = sin(phi), cphi = cos(phi), stheta = sin(theta), ctheta = cos(theta);
  const T qr = q * sphi + r * cphi;
  return {r * v - q * w - g * stheta + in[0],
          p * w - r * u + g * ctheta * sphi + in[1],
          q * u - p * v + g * ctheta * cphi + in[2],
          p + tan(theta) * qr,
          q * cphi - r * sphi,
          qr / ctheta};
}

// Residuals (measured - modelled) / sigma for every sample and output channel.
struct Reconstruction {
  const Record* record;
  std::size_t first;    ///< the segment's first sample
  std::size_t samples;  ///< its length

  template <class T>
  bool operator()(const T* x0, const T* bias, const T* scale, const T* offset, T* residual) const {
    using std::asin;
    using std::atan2;
    using std::sqrt;
    const Record& rec = *record;
    const auto input_at = [&](std::size_t k, double frac) {
      Vec6<T> in;
      for (int c = 0; c < 6; ++c) {
        const auto& x = rec.input[c];
        const double v = frac == 0.0 ? x[k] : x[k] + frac * (x[k + 1] - x[k]);
        in[c] = T(v) - bias[c];
      }
      return in;
    };
    const auto add = [](const Vec6<T>& a, const Vec6<T>& b, double h) {
      Vec6<T> out;
      for (int c = 0; c < 6; ++c) out[c] = a[c] + h * b[c];
      return out;
    };
    // The state with the measured states put in, at sample `at` + frac.
    const auto measured = [&](Vec6<T> x, std::size_t at, double frac) {
      for (int c = 0; c < 6; ++c) {
        const auto& m = rec.measured_state[static_cast<std::size_t>(c)];
        if (!m.empty()) x[c] = T(frac == 0.0 ? m[at] : m[at] + frac * (m[at + 1] - m[at]));
      }
      return x;
    };
    const auto derivative = [&](const Vec6<T>& x, std::size_t at, double frac) {
      return kinematics(measured(x, at, frac), input_at(at, frac));
    };
    Vec6<T> s;
    for (int c = 0; c < 6; ++c) s[c] = x0[c];
    s = measured(s, first, 0.0);
    T* out = residual;
    const double h = rec.dt;
    T first_alpha(0.0), first_beta(0.0), first_phi(0.0), first_theta(0.0);
    std::array<Vec6<T>, 3> history;  // Adams-Bashforth: derivatives at k-1, k-2, k-3
    for (std::size_t k = first; k < first + samples; ++k) {
      if (k > first) {
        const Vec6<T> k1 = derivative(s, k - 1, 0.0);
        if (rec.integrator == CompatibilityOptions::Integrator::runge_kutta_4) {
          const Vec6<T> k2 = derivative(add(s, k1, h / 2), k - 1, 0.5);
          const Vec6<T> k3 = derivative(add(s, k2, h / 2), k - 1, 0.5);
          const Vec6<T> k4 = derivative(add(s, k3, h), k, 0.0);
          for (int c = 0; c < 6; ++c) s[c] += h / 6 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c]);
        } else {
          history = {k1, k == first + 1 ? k1 : history[0], k == first + 1 ? k1 : history[1]};
          if (k <= first + 2) {  // midpoint RK2, the input averaged over the step
            s = add(s, derivative(add(s, k1, h / 2), k - 1, 0.5), h);
          } else {
            for (int c = 0; c < 6; ++c)
              s[c] += h / 12 * (23.0 * history[0][c] - 16.0 * history[1][c] + 5.0 * history[2][c]);
          }
        }
        s = measured(s, k, 0.0);
      }
      const T airspeed = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      const T alpha = atan2(s[2], s[0]), beta = asin(s[1] / airspeed);
      if (k == first && rec.scale_about_first) {
        first_alpha = alpha;
        first_beta = beta;
        first_phi = s[3];
        first_theta = s[4];
      }
      // Scale factors about zero, or (SIDPAC) about the segment's first sample.
      const T model[6] = {airspeed,
                          (1.0 + scale[0]) * (alpha - first_alpha) + first_alpha + offset[0],
                          (1.0 + scale[1]) * (beta - first_beta) + first_beta + offset[1],
                          (1.0 + scale[2]) * (s[3] - first_phi) + first_phi,
                          (1.0 + scale[3]) * (s[4] - first_theta) + first_theta,
                          s[5]};
      for (const int c : rec.fitted) *out++ = (T(rec.output[c][k]) - model[c]) / rec.sigma[c];
    }
    return true;
  }
};

Record make_record(const Maneuver& m, bool use_psi) {
  Record rec;
  rec.samples = m.samples();
  if (rec.samples < 10) {
    throw InputError({.file = m.metadata().source_file},
                     fmt::format("maneuver '{}' has {} samples; flight-path reconstruction "
                                 "needs at least 10",
                                 m.metadata().maneuver_id, rec.samples),
                     "use a longer maneuver");
  }
  rec.dt = m.sample_interval_s();
  for (int c = 0; c < 6; ++c) {
    const auto v = m.values(kInputs[c]);
    rec.input[c].assign(v.begin(), v.end());
  }
  rec.has_psi = use_psi && m.has("psi");
  for (int c = 0; c < (rec.has_psi ? 6 : 5); ++c) {
    const auto v = m.values(kOutputs[c]);
    rec.output[c].assign(v.begin(), v.end());
  }
  const auto bad =
      std::find_if(rec.output[0].begin(), rec.output[0].end(), [](double v) { return !(v > 0.0); });
  if (bad != rec.output[0].end()) {
    throw InputError({.file = m.metadata().source_file,
                      .channel = "V",
                      .sample = static_cast<std::size_t>(bad - rec.output[0].begin())},
                     "airspeed is not positive", "check the V channel of the maneuver");
  }
  if (rec.has_psi) {
    auto& psi = rec.output[5];
    for (std::size_t k = 1; k < psi.size(); ++k) {
      psi[k] -= 2 * std::numbers::pi * std::round((psi[k] - psi[k - 1]) / (2 * std::numbers::pi));
    }
  }
  // First weights: each channel's own spread (about its mean), floored so a constant
  // channel cannot get an infinite weight; later solves use the residual RMS.
  for (int c = 0; c < (rec.has_psi ? 6 : 5); ++c) {
    const auto& y = rec.output[c];
    double mean = 0.0, var = 0.0;
    for (double v : y) mean += v;
    mean /= static_cast<double>(y.size());
    for (double v : y) var += (v - mean) * (v - mean);
    rec.sigma[c] = std::max(std::sqrt(var / static_cast<double>(y.size())), c == 0 ? 0.1 : 1e-3);
  }
  return rec;
}

}  // namespace

const char* to_string(CompatibilityStatus status) {
  switch (status) {
    case CompatibilityStatus::converged: return "converged";
    case CompatibilityStatus::no_convergence: return "no convergence";
    case CompatibilityStatus::unidentifiable: return "unidentifiable";
    case CompatibilityStatus::failed: return "failed";
  }
  return "unknown";
}

CompatibilityOptions excited_scale_factors(const Maneuver& m) {
  const auto spread = [&](const char* channel) {
    const auto x = m.values(channel);
    double mean = 0.0;
    for (const double v : x) mean += v;
    mean /= static_cast<double>(x.size());
    double ss = 0.0;
    for (const double v : x) ss += (v - mean) * (v - mean);
    return ss;
  };
  const double sp = spread("p"), sq = spread("q"), sr = spread("r");
  const bool longitudinal = sq > sp && sq > sr;
  CompatibilityOptions c;
  c.alpha_scale = c.theta_scale = longitudinal;
  c.beta_scale = c.phi_scale = !longitudinal;
  return c;
}

CompatibilityOptions sidpac_setup(const Maneuver& m) {
  return sidpac_setup(excited_scale_factors(m).alpha_scale);
}

CompatibilityOptions sidpac_setup(bool longitudinal) {
  CompatibilityOptions c;
  c.alpha_scale = c.theta_scale = longitudinal;
  c.beta_scale = c.phi_scale = !longitudinal;
  c.hold_initial_state = true;
  c.scale_about_first_sample = true;
  c.initial_state_cutoff_hz = 2.0;  // SIDPAC's dcmp_est and compat demos
  c.integrator = CompatibilityOptions::Integrator::adams_bashforth_3;
  c.scale_errors_by_residual_variance = false;
  c.reweighting = CompatibilityOptions::Reweighting::sidpac;
  if (longitudinal) c.measured_states = {false, true, false, true, false, true};  // v phi psi
  c.biases = longitudinal ? std::array<bool, 6>{true, false, true, false, true, false}
                          : std::array<bool, 6>{false, true, false, true, false, true};
  c.outputs = longitudinal ? std::array<bool, 6>{true, true, false, false, true, false}
                           : std::array<bool, 6>{false, false, true, true, false, true};
  return c;
}

CompatibilityResult reconstruct_flight_path(const Maneuver& m,
                                            const CompatibilityOptions& options) {
  Record rec = make_record(m, options.use_psi);
  rec.scale_about_first = options.scale_about_first_sample;
  rec.integrator = options.integrator;
  // The measured states u v w phi theta psi (psi unwrapped; without the channel, integrated).
  std::array<std::vector<double>, kStates> state_measured;
  for (std::size_t k = 0; k < rec.samples; ++k) {
    const double v = rec.output[0][k], a = rec.output[1][k], b = rec.output[2][k];
    state_measured[0].push_back(v * std::cos(a) * std::cos(b));
    state_measured[1].push_back(v * std::sin(b));
    state_measured[2].push_back(v * std::sin(a) * std::cos(b));
  }
  state_measured[3] = rec.output[3];
  state_measured[4] = rec.output[4];
  if (rec.has_psi) state_measured[5] = rec.output[5];
  for (std::size_t c = 0; c < kStates; ++c)
    if (options.measured_states[c]) rec.measured_state[c] = state_measured[c];
  for (int c = 0; c < (rec.has_psi ? 6 : 5); ++c)
    if (options.outputs[static_cast<std::size_t>(c)]) rec.fitted.push_back(c);
  if (rec.fitted.empty()) {
    throw InputError({.file = m.metadata().source_file},
                     "flight-path reconstruction has no output to fit",
                     "fit at least one of V, alpha, beta, phi, theta (psi needs the channel)");
  }
  const int channels = static_cast<int>(rec.fitted.size());

  // Segments of at most kSegmentSeconds, near-equal in length, each with its own initial
  // state; the biases, scale factors and offsets are the whole record's.
  const auto segment_samples =
      std::max<std::size_t>(10, static_cast<std::size_t>(kSegmentSeconds / rec.dt));
  const std::size_t n_segments = (rec.samples + segment_samples - 1) / segment_samples;
  std::vector<std::size_t> segment_first(n_segments + 1);
  for (std::size_t i = 0; i <= n_segments; ++i) segment_first[i] = rec.samples * i / n_segments;

  // Each segment starts from its measured state (no sensor errors), or (SIDPAC) from that
  // state smoothed at its first sample.
  std::vector<std::array<double, kStates>> x0(n_segments);
  for (std::size_t i = 0; i < n_segments; ++i) {
    const std::size_t k = segment_first[i], length = segment_first[i + 1] - k;
    if (options.initial_state_cutoff_hz > 0.0 && length < kEndPointMinSamples) {
      throw InputError({.file = m.metadata().source_file, .sample = k},
                       fmt::format("maneuver '{}': a segment of {} samples is too short to "
                                   "smooth its initial state (at least {})",
                                   m.metadata().maneuver_id, length, kEndPointMinSamples),
                       "use a record sampled faster than every few seconds, or hold the raw "
                       "first sample (initial_state_cutoff_hz = 0)");
    }
    for (std::size_t c = 0; c < kStates; ++c) {
      const auto& x = state_measured[c];
      if (x.empty()) continue;  // psi without the channel: 0
      x0[i][c] = options.initial_state_cutoff_hz > 0.0
                     ? smoothed_first_sample(std::span(x).subspan(k, length), rec.dt,
                                             options.initial_state_cutoff_hz, kStateNames[c])
                     : x[k];
    }
  }
  std::array<double, kBiases> bias{};
  std::array<double, kScales> scale{};
  std::array<double, kOffsets> offset{};

  // Residual blocks in time order, so the problem's residual vector is the record's.
  const auto add_reconstruction = [&](ceres::Problem& problem) {
    for (std::size_t i = 0; i < n_segments; ++i) {
      const std::size_t samples = segment_first[i + 1] - segment_first[i];
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Reconstruction, ceres::DYNAMIC,
                                                               kStates, kBiases, kScales, kOffsets>(
                                   new Reconstruction{&rec, segment_first[i], samples},
                                   static_cast<int>(samples) * channels),
                               nullptr, x0[i].data(), bias.data(), scale.data(), offset.data());
    }
  };
  ceres::Problem problem;
  add_reconstruction(problem);
  if (options.hold_initial_state) {
    for (auto& x : x0) problem.SetParameterBlockConstant(x.data());
  } else if (!rec.has_psi) {
    for (auto& x : x0) problem.SetManifold(x.data(), new ceres::SubsetManifold(kStates, {5}));
  }
  std::vector<int> held_biases;
  for (int j = 0; j < kBiases; ++j)
    if (!options.biases[static_cast<std::size_t>(j)]) held_biases.push_back(j);
  if (held_biases.size() == kBiases) {
    problem.SetParameterBlockConstant(bias.data());
  } else if (!held_biases.empty()) {
    problem.SetManifold(bias.data(), new ceres::SubsetManifold(kBiases, held_biases));
  }
  const std::array<bool, kScales> scaled = {options.alpha_scale, options.beta_scale,
                                            options.phi_scale, options.theta_scale};
  std::vector<int> held_scales;
  for (int j = 0; j < kScales; ++j) {
    if (!scaled[j]) held_scales.push_back(j);
  }
  if (held_scales.size() == kScales) {
    problem.SetParameterBlockConstant(scale.data());
  } else if (!held_scales.empty()) {
    problem.SetManifold(scale.data(), new ceres::SubsetManifold(kScales, held_scales));
  }
  if (!options.vane_offsets) problem.SetParameterBlockConstant(offset.data());

  ceres::Solver::Options solver;
  // One segment: a dense problem. Several: the initial states are eliminated (each lies in
  // one residual block) and the shared parameters solved on the Schur complement.
  solver.linear_solver_type = n_segments == 1 ? ceres::DENSE_QR : ceres::DENSE_SCHUR;
  solver.max_num_iterations = 100;
  solver.function_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  CompatibilityResult result;
  ceres::Solver::Summary summary;
  // Each fitted channel's residual RMS at the current parameters, SI.
  const auto residual_rms = [&] {
    std::vector<double> residuals;
    problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, &residuals, nullptr, nullptr);
    std::array<double, 6> out{};
    for (int f = 0; f < channels; ++f) {
      const int c = rec.fitted[static_cast<std::size_t>(f)];
      double sum = 0.0;
      for (std::size_t k = 0; k < rec.samples; ++k) {
        const double r = residuals[k * static_cast<std::size_t>(channels) + f] * rec.sigma[c];
        sum += r * r;
      }
      out[c] = std::sqrt(sum / static_cast<double>(rec.samples));
    }
    return out;
  };
  const bool sidpac_weights = options.reweighting == CompatibilityOptions::Reweighting::sidpac;
  if (sidpac_weights) {
    const auto start = residual_rms();
    for (const int c : rec.fitted) rec.sigma[c] = std::max(start[c], 1e-12);
  }
  bool settled = false;
  std::array<double, 6> rms{};
  for (int pass = 0; pass < options.max_reweightings && !settled; ++pass) {
    ceres::Solve(solver, &problem, &summary);
    if (summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::USER_FAILURE) {
      result.status = CompatibilityStatus::failed;
      result.reason = summary.message;
      return result;
    }
    rms = residual_rms();
    settled = true;
    for (const int c : rec.fitted) {
      // Weights settle when no channel's noise level (tailsim: RMS within 1 %; SIDPAC:
      // variance within 5 %) moves by more than that.
      const double change = sidpac_weights
                                ? std::abs(rms[c] * rms[c] / (rec.sigma[c] * rec.sigma[c]) - 1.0)
                                : std::abs(rms[c] - rec.sigma[c]) / rec.sigma[c];
      if (change > (sidpac_weights ? 0.05 : 0.01)) settled = false;
      rec.sigma[c] = std::max(rms[c], 1e-12);
    }
  }
  for (const int c : rec.fitted) result.residuals.push_back({kOutputs[c], rms[c]});

  // Information matrix of the free parameters at the final weights: a problem without
  // manifolds or constant blocks gives the Jacobian in all parameters (the first segment's
  // initial state, the shared 12, then the other segments' initial states), then the held
  // columns are dropped.
  const std::vector<std::string> names = {
      "u0",          "v0",         "w0",        "phi0",        "theta0",       "psi0",
      "ax_bias",     "ay_bias",    "az_bias",   "p_bias",      "q_bias",       "r_bias",
      "alpha_scale", "beta_scale", "phi_scale", "theta_scale", "alpha_offset", "beta_offset"};
  constexpr int kReported = kStates + kBiases + kScales + kOffsets;
  std::vector<double> values(x0.front().begin(), x0.front().end());
  values.insert(values.end(), bias.begin(), bias.end());
  values.insert(values.end(), scale.begin(), scale.end());
  values.insert(values.end(), offset.begin(), offset.end());
  std::vector<int> keep;  // kept columns; the first `reported` are results
  for (int j = 0; j < kReported; ++j) {
    const bool held = (j < kStates && options.hold_initial_state) || (j == 5 && !rec.has_psi) ||
                      (j >= kStates && j < kStates + kBiases &&
                       !options.biases[static_cast<std::size_t>(j - kStates)]) ||
                      (j >= kStates + kBiases && j < kStates + kBiases + kScales &&
                       !scaled[j - kStates - kBiases]) ||
                      (j >= kStates + kBiases + kScales && !options.vane_offsets);
    if (!held) keep.push_back(j);
  }
  const std::size_t reported = keep.size();
  for (std::size_t i = 1; i < n_segments && !options.hold_initial_state; ++i) {
    for (int j = 0; j < kStates; ++j) {
      if (j == 5 && !rec.has_psi) continue;
      keep.push_back(kReported + static_cast<int>(i - 1) * kStates + j);
    }
  }
  ceres::Problem full;
  add_reconstruction(full);
  ceres::Problem::EvaluateOptions order;
  order.parameter_blocks = {x0.front().data(), bias.data(), scale.data(), offset.data()};
  for (std::size_t i = 1; i < n_segments; ++i) order.parameter_blocks.push_back(x0[i].data());
  double cost = 0.0;
  ceres::CRSMatrix crs;
  full.Evaluate(order, &cost, nullptr, nullptr, &crs);
  // JᵀJ over the kept columns, row by row from the sparse Jacobian: memory stays that of
  // the Jacobian Ceres returns, never a dense copy of it (N x 6 rows).
  std::vector<int> kept_index(static_cast<std::size_t>(crs.num_cols), -1);
  for (std::size_t k = 0; k < keep.size(); ++k) kept_index[keep[k]] = static_cast<int>(k);
  const auto n_kept = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(n_kept, n_kept);
  Eigen::VectorXd row_values(n_kept);
  for (int row = 0; row < crs.num_rows; ++row) {
    row_values.setZero();
    for (int i = crs.rows[row]; i < crs.rows[row + 1]; ++i)
      if (const int k = kept_index[crs.cols[i]]; k >= 0) row_values[k] += crs.values[i];
    info.selfadjointView<Eigen::Lower>().rankUpdate(row_values);
  }
  info = info.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(info);
  // After the last reweighting each channel's weight is its mean squared residual, so
  // without the residual-variance factor this is the Cramer-Rao bound (SIDPAC's).
  const double s2 =
      options.scale_errors_by_residual_variance
          ? 2.0 * cost /
                std::max(1, static_cast<int>(rec.samples) * channels - static_cast<int>(n_kept))
          : 1.0;
  // Relative eigenvalue floor: below 1e-12 the inverse would carry no digits.
  if (!(eig.eigenvalues().minCoeff() > 1e-12 * eig.eigenvalues().maxCoeff())) {
    result.status = CompatibilityStatus::unidentifiable;
    result.reason =
        "the information matrix is singular: some biases, scale factors or "
        "initial states cannot be told apart on this maneuver";
  } else {
    const Eigen::MatrixXd cov = info.inverse() * s2;
    for (std::size_t a = 0; a < reported; ++a) {
      result.estimates.push_back({names[keep[a]], values[keep[a]], std::sqrt(cov(a, a))});
    }
    const bool ceres_converged = summary.termination_type == ceres::CONVERGENCE;
    result.status = ceres_converged && settled ? CompatibilityStatus::converged
                                               : CompatibilityStatus::no_convergence;
    result.reason = ceres_converged && !settled
                        ? fmt::format("channel weights still changing after {} solves",
                                      options.max_reweightings)
                        : summary.message;
  }

  std::vector<flight_data::Channel> corrected = m.channels();
  for (auto& ch : corrected) {
    for (int c = 0; c < 6; ++c) {
      if (ch.name == kInputs[c]) {
        for (double& v : ch.si) v -= bias[c];
      }
    }
    // About zero, or (SIDPAC's setup) about the first sample of the held initial state.
    const auto invert = [&](double k, double b, double held_first) {
      const double first = options.scale_about_first_sample ? held_first : 0.0;
      for (double& v : ch.si) v = (v - b - first) / (1.0 + k) + first;
    };
    const auto& s0 = x0.front();
    const double v0 = std::sqrt(s0[0] * s0[0] + s0[1] * s0[1] + s0[2] * s0[2]);
    if (ch.name == "alpha") invert(scale[0], offset[0], std::atan2(s0[2], s0[0]));
    if (ch.name == "beta") invert(scale[1], offset[1], std::asin(s0[1] / v0));
    if (ch.name == "phi") invert(scale[2], 0.0, s0[3]);
    if (ch.name == "theta") invert(scale[3], 0.0, s0[4]);
  }
  result.corrected.emplace(m.metadata(), std::move(corrected));
  return result;
}

}  // namespace tailsim::estimation

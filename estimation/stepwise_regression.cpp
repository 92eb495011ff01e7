#include "estimation/stepwise_regression.h"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace tailsim::estimation {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string format(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value;
  return out.str();
}

// The search works on one Householder QR of the current model, X = QR, applied to the
// response and the whole pool: with [z̃ | C̃] = Qᵀ[z | C], the rows below p hold the parts
// orthogonal to the model, so SSE = |z̃₂|², a candidate's gain is (c̃₂ᵀz̃₂)²/|c̃₂|², and the
// model's estimates and partial F come from R. The official fit (rank test, statuses,
// corrected errors) is least_squares on the forced start and on the final model.
class Search {
 public:
  Search(const RegressorMatrix& pool, const Eigen::VectorXd& z, const StepwiseOptions& options)
      : pool_(pool),
        z_(z),
        options_(options),
        in_(pool.names.size(), false),
        excluded_(pool.names.size(), false),
        n_(static_cast<double>(z.size())),
        sst_((z.array() - z.mean()).square().sum()) {
    stacked_.resize(z.size(), pool.columns.cols() + 1);
    stacked_ << z, pool.columns;
  }

  StepwiseResult run() {
    const auto p = pool_.names.size();
    std::vector<std::pair<std::size_t, std::string>> dropped;
    for (std::size_t c = 0; c < p; ++c) {
      const Eigen::VectorXd col = pool_.columns.col(static_cast<Eigen::Index>(c));
      const bool finite = col.allFinite() && col.cwiseAbs().maxCoeff() <= kMaxMagnitude;
      const bool varies =
          finite && (col.maxCoeff() - col.minCoeff() >
                     8.0 * std::numeric_limits<double>::epsilon() * col.cwiseAbs().maxCoeff());
      if (is_forced(pool_.names[c])) {
        in_[c] = true;
      } else if (!finite || !varies) {
        excluded_[c] = true;
        dropped.emplace_back(c, finite ? "does not vary over the data"
                                       : "has non-finite or out-of-scale (beyond 1e100) samples");
      }
    }
    if (!z_.allFinite()) return fail(FitStatus::non_finite_data, "the response is not finite");
    if (z_.cwiseAbs().maxCoeff() > kMaxMagnitude)
      return fail(FitStatus::out_of_scale, "the response has values beyond 1e100");
    if (!(sst_ > 0.0)) return fail(FitStatus::constant_response, "the response does not vary");
    if (terms() > 0) {
      const auto start = least_squares(model_matrix(), z_, quick());
      if (!start.ok()) return fail(start.status, "forced terms: " + start.message);
    }
    if (options_.sigma_max == SigmaMax::response_variance) {
      result_.sigma2_max = sst_ / (n_ - 1.0);
    } else {
      auto all = in_;
      for (std::size_t c = 0; c < p; ++c) all[c] = !excluded_[c];
      const auto full = least_squares(model_matrix(all), z_, quick());
      if (!full.ok()) return fail(full.status, "full pool: " + full.message);
      result_.sigma2_max = full.s2;
    }
    refit();
    for (auto& [c, why] : dropped) record(StepAction::exclude, pool_.names[c], 0.0, why);

    std::set<std::vector<bool>> visited{in_};
    for (int step = 0;; ++step) {
      if (step == options_.max_steps) {
        stop_record({}, 0.0, "step limit " + std::to_string(options_.max_steps) + " reached");
        break;
      }
      if (backward_step()) {
        visited.insert(in_);
        continue;
      }
      const auto f = entry_f();
      std::size_t best = p;
      for (std::size_t c = 0; c < p; ++c) {
        if (f[c] && (best == p || *f[c] > *f[best])) best = c;
      }
      if (best == p) {
        stop_record({}, 0.0, "no candidate left");
        break;
      }
      const double f_best = *f[best];
      const double threshold = entry_threshold();
      if (f_best < options_.f_in) {
        stop_record(pool_.names[best], f_best,
                    "best candidate's F " + format(f_best) + " < F_in " + format(options_.f_in));
        break;
      }
      const double pse_new =
          (sse_ - entry_gain(best)) / n_ + result_.sigma2_max * (terms() + 1) / n_;
      if (pse_new >= pse_) {
        stop_record(pool_.names[best], f_best,
                    "entering would raise PSE from " + format(pse_) + " to " + format(pse_new) +
                        " (PSE needs F > " + format(pse_entry_f()) + ")");
        break;
      }
      auto next = in_;
      next[best] = true;
      if (visited.count(next)) {
        stop_record(pool_.names[best], f_best, "entering would revisit an earlier model");
        break;
      }
      in_ = next;
      refit();
      visited.insert(in_);
      record(StepAction::enter, pool_.names[best], f_best, {}, threshold);
    }
    return finish();
  }

 private:
  LeastSquaresOptions quick() const {
    LeastSquaresOptions ls = options_.least_squares;
    ls.corrected_covariance = false;
    return ls;
  }

  bool is_forced(const std::string& name) const {
    return std::find(options_.forced.begin(), options_.forced.end(), name) != options_.forced.end();
  }

  double terms() const { return static_cast<double>(std::count(in_.begin(), in_.end(), true)); }

  std::vector<Eigen::Index> model_columns(const std::vector<bool>& in) const {
    std::vector<Eigen::Index> cols;
    for (std::size_t c = 0; c < in.size(); ++c) {
      if (in[c]) cols.push_back(static_cast<Eigen::Index>(c));
    }
    return cols;
  }

  RegressorMatrix model_matrix(const std::vector<bool>& in) const {
    RegressorMatrix m;
    m.segments = pool_.segments;
    const auto cols = model_columns(in);
    for (auto c : cols) m.names.push_back(pool_.names[static_cast<std::size_t>(c)]);
    m.columns = pool_.columns(Eigen::all, cols);
    return m;
  }
  RegressorMatrix model_matrix() const { return model_matrix(in_); }

  // Rotates [z | pool] by the current model's Qᵀ; SSE, R², PSE and the terms' partial F.
  void refit() {
    const auto cols = model_columns(in_);
    const auto p = static_cast<Eigen::Index>(cols.size());
    rotated_ = stacked_;
    model_f_.assign(cols.size(), 0.0);
    if (p > 0) {
      qr_.compute(pool_.columns(Eigen::all, cols));
      rotated_.applyOnTheLeft(qr_.householderQ().adjoint());
      const auto r = qr_.matrixQR().topLeftCorner(p, p).triangularView<Eigen::Upper>();
      const Eigen::VectorXd theta = r.solve(rotated_.col(0).head(p));
      const Eigen::MatrixXd r_inverse = r.solve(Eigen::MatrixXd::Identity(p, p));
      const double s2 =
          rotated_.col(0).tail(z_.size() - p).squaredNorm() / static_cast<double>(z_.size() - p);
      for (Eigen::Index k = 0; k < p; ++k) {
        // Var(θ_k) = s² [(XᵀX)⁻¹]_kk = s² |row k of R⁻¹|².
        const double variance = s2 * r_inverse.row(k).squaredNorm();
        model_f_[static_cast<std::size_t>(k)] =
            variance > 0.0 ? theta[k] * theta[k] / variance : (theta[k] == 0.0 ? 0.0 : kInf);
      }
    }
    sse_ = rotated_.col(0).tail(z_.size() - p).squaredNorm();
    r2_ = 1.0 - sse_ / sst_;
    pse_ = sse_ / n_ + result_.sigma2_max * static_cast<double>(p) / n_;
  }

  // PSE falls iff ΔSSE > σ²_max, i.e. F = ΔSSE/s²_new > σ²_max / ((SSE − σ²_max)/(N − p − 1)).
  double pse_entry_f() const {
    const double rest = sse_ - result_.sigma2_max, dof = n_ - terms() - 1.0;
    return rest > 0.0 && dof >= 1.0 ? result_.sigma2_max / (rest / dof) : kInf;
  }
  double entry_threshold() const { return std::max(options_.f_in, pse_entry_f()); }

  // Removes the weakest non-forced term if its partial F is below F_out.
  bool backward_step() {
    std::size_t weakest = in_.size();
    double f_min = kInf;
    std::size_t k = 0;
    for (std::size_t c = 0; c < in_.size(); ++c) {
      if (!in_[c]) continue;
      const double f = model_f_[k++];
      if (!is_forced(pool_.names[c]) && f < f_min) {
        f_min = f;
        weakest = c;
      }
    }
    if (weakest == in_.size() || f_min >= options_.f_out) return false;
    in_[weakest] = false;
    refit();
    record(StepAction::leave, pool_.names[weakest], f_min,
           "F " + format(f_min) + " < F_out " + format(options_.f_out));
    return true;
  }

  // Part of candidate c (and of z) orthogonal to the model, in the rotated coordinates.
  auto orthogonal(Eigen::Index column) const {
    const auto p = static_cast<Eigen::Index>(terms());
    return rotated_.col(column).tail(z_.size() - p);
  }

  double entry_gain(std::size_t c) const {
    const auto x = orthogonal(static_cast<Eigen::Index>(c) + 1);
    return std::pow(x.dot(orthogonal(0)), 2) / x.squaredNorm();
  }

  // Partial F each candidate would have on entry; empty for model terms, excluded ones and
  // candidates (nearly) inside the model's span.
  std::vector<std::optional<double>> entry_f() {
    std::vector<std::optional<double>> f(in_.size());
    const double dof = n_ - terms() - 1.0;
    notes_.assign(in_.size(), {});
    for (std::size_t c = 0; c < in_.size(); ++c) {
      if (in_[c] || excluded_[c]) continue;
      const double norm = pool_.columns.col(static_cast<Eigen::Index>(c)).norm();
      if (orthogonal(static_cast<Eigen::Index>(c) + 1).norm() <
          options_.least_squares.min_reciprocal_condition * norm) {
        notes_[c] = "collinear with the model terms";
        continue;
      }
      if (dof < 1.0) {
        notes_[c] = "no degree of freedom left";
        continue;
      }
      const double delta = entry_gain(c);
      const double s2 = (sse_ - delta) / dof;
      f[c] = s2 > 0.0 ? delta / s2 : kInf;
    }
    last_entry_f_ = f;
    return f;
  }

  void record(StepAction action, const std::string& term, double f, std::string note,
              double threshold = 0.0) {
    result_.steps.push_back({action, term, f, pse_, r2_, threshold, std::move(note)});
  }

  void stop_record(const std::string& term, double f, std::string note) {
    record(StepAction::stop, term, f, std::move(note), entry_threshold());
  }

  StepwiseResult fail(FitStatus status, std::string message) {
    result_.status = status;
    result_.message = std::move(message);
    return std::move(result_);
  }

  StepwiseResult finish() {
    result_.pse = pse_;
    const auto m = model_matrix();
    result_.selected = m.names;
    if (!m.names.empty()) {
      result_.fit = least_squares(m, z_, options_.least_squares);
      result_.status = result_.fit.status;
      result_.message = result_.fit.message;
    } else {
      result_.message = "no term selected";
    }
    for (std::size_t c = 0; c < in_.size(); ++c) {
      if (in_[c] || excluded_[c]) continue;
      const auto& f = last_entry_f_[c];
      result_.left_out.push_back({pool_.names[c], f ? *f : 0.0, notes_[c]});
    }
    return std::move(result_);
  }

  const RegressorMatrix& pool_;
  const Eigen::VectorXd& z_;
  const StepwiseOptions& options_;
  std::vector<bool> in_;
  std::vector<bool> excluded_;
  const double n_;
  const double sst_;
  Eigen::MatrixXd stacked_;  // [z | pool]
  Eigen::MatrixXd rotated_;  // Qᵀ [z | pool] for the current model
  Eigen::HouseholderQR<Eigen::MatrixXd> qr_;
  std::vector<double> model_f_;  // partial F of the model terms, in pool order
  double sse_ = 0.0;
  double r2_ = 0.0;
  double pse_ = 0.0;
  std::vector<std::optional<double>> last_entry_f_;
  std::vector<std::string> notes_;
  StepwiseResult result_;
};

}  // namespace

std::string StepwiseOptions::validate() const {
  if (!(f_in > 0.0)) return "f_in must be positive";
  if (!(f_out > 0.0)) return "f_out must be positive";
  if (f_out > f_in) return "f_out must not exceed f_in (a term could enter and leave forever)";
  if (max_steps < 1) return "max_steps must be at least 1";
  if (!(least_squares.min_reciprocal_condition > 0.0 &&
        least_squares.min_reciprocal_condition < 1.0)) {
    return "least_squares.min_reciprocal_condition must be in (0, 1)";
  }
  return {};
}

const char* to_string(StepAction action) {
  switch (action) {
    case StepAction::enter: return "enter";
    case StepAction::leave: return "leave";
    case StepAction::exclude: return "exclude";
    case StepAction::stop: return "stop";
  }
  return "unknown";
}

StepwiseResult stepwise_regression(const RegressorMatrix& pool, const Eigen::VectorXd& response,
                                   const StepwiseOptions& options) {
  if (const auto broken = options.validate(); !broken.empty()) {
    throw std::invalid_argument("stepwise options: " + broken);
  }
  if (static_cast<Eigen::Index>(pool.names.size()) != pool.columns.cols() ||
      pool.columns.rows() != response.size() || pool.names.empty()) {
    throw std::invalid_argument(
        "stepwise regression: pool names, columns and response "
        "sizes do not match");
  }
  if (response.size() < 2) {
    StepwiseResult result;
    result.status = FitStatus::too_few_samples;
    result.message = "need at least 2 samples";
    return result;
  }
  return Search(pool, response, options).run();
}

}  // namespace tailsim::estimation

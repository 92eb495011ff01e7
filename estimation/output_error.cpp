#include "estimation/output_error.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "estimation/coloured_residuals.h"

namespace tailsim::estimation {

std::string_view to_string(OeStatus status) {
  switch (status) {
    case OeStatus::ok: return "ok";
    case OeStatus::not_converged: return "not_converged";
    case OeStatus::solver_failure: return "solver_failure";
    case OeStatus::singular: return "singular";
  }
  return "unknown";
}

const OeParameter& OeResult::parameter(const std::string& name) const {
  for (const auto& p : parameters)
    if (p.name == name) return p;
  throw std::out_of_range("output error: no parameter '" + name + "'");
}

namespace {

class ProgressCallback final : public ceres::IterationCallback {
 public:
  ProgressCallback(const std::function<void(const OeProgress&)>& f, const int& relaxation)
      : f_(f), relaxation_(relaxation) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    OeProgress p;
    p.relaxation = relaxation_;
    p.iteration = s.iteration;
    p.cost = s.cost;
    p.step_norm = s.step_norm;
    p.cost_change = s.cost_change;
    p.relative_decrease = s.relative_decrease;
    f_(p);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(const OeProgress&)>& f_;
  const int& relaxation_;
};

// Ends an inner solve (OeOptions::cost_tolerance) at an accepted step that lowered the cost
// by less than `tolerance`, or at a rejected step whose predicted and actual changes were both
// below it. Ceres' relative_decrease is actual / predicted change.
class CostToleranceCallback final : public ceres::IterationCallback {
 public:
  explicit CostToleranceCallback(double tolerance) : tolerance_(tolerance) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (s.iteration == 0 || !s.step_is_valid) return ceres::SOLVER_CONTINUE;
    const double actual = std::abs(s.cost_change);
    const double predicted =
        s.relative_decrease != 0.0 ? std::abs(s.cost_change / s.relative_decrease) : actual;
    const bool small =
        s.step_is_successful ? actual < tolerance_ : actual < tolerance_ && predicted < tolerance_;
    return small ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
  }

 private:
  double tolerance_;
};

struct Residuals {
  std::vector<Eigen::MatrixXd> v;  // per record, z − y
  Eigen::VectorXd r;               // mean square per output
};

// f(i) for i in [0, n) on up to `threads` threads (the caller's among them); the first
// exception thrown by f is rethrown here once every thread has finished.
void for_each_index(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  const std::size_t workers =
      std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), n);
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        f(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

Residuals residuals(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                    const Eigen::VectorXd& shared, const std::vector<Eigen::VectorXd>& local,
                    int threads) {
  Residuals out;
  const auto ny = static_cast<Eigen::Index>(model.output_names().size());
  out.r = Eigen::VectorXd::Zero(ny);
  out.v.resize(records.size());
  for_each_index(records.size(), threads, [&](std::size_t i) {
    out.v[i] = records[i].z - model.simulate(records[i], shared, local[i]);
  });
  double n = 0.0;
  for (std::size_t i = 0; i < records.size(); ++i) {  // in maneuver order: thread-independent
    out.r += out.v[i].colwise().squaredNorm().transpose();
    n += static_cast<double>(records[i].z.rows());
  }
  out.r /= n;
  return out;
}

double weighted_cost(const Residuals& res, const Eigen::VectorXd& r) {
  double c = 0.0;
  for (const auto& v : res.v)
    c += (v.colwise().squaredNorm().transpose().array() / r.array()).sum();
  return 0.5 * c;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// ---- Set-up ------------------------------------------------------------------------------

// The result at the start: the shared and per-maneuver local start values, sizes checked.
OeResult starting_point(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                        const Eigen::VectorXd& shared_start) {
  const int ns = static_cast<int>(model.shared_names().size());
  const int nl = static_cast<int>(model.local_names().size());
  if (records.empty()) throw std::invalid_argument("output error: no maneuvers");
  if (shared_start.size() != ns) throw std::invalid_argument("output error: shared start size");
  OeResult result;
  result.shared = shared_start;
  for (const auto& rec : records) {
    if (rec.local_start.size() != nl) throw std::invalid_argument("output error: local start");
    result.local.push_back(rec.local_start);
  }
  return result;
}

// The measurement-noise estimate R = diag(Σ v²/N), the residuals it comes from, and the
// weights R^(-1/2) that every cost function reads (shared with them, updated in place).
struct NoiseEstimate {
  Residuals res;
  Eigen::VectorXd r;
  std::shared_ptr<Eigen::VectorXd> weights;
};

// The Ceres problem over the result's own parameter vectors: the shared block, and per
// maneuver its residual blocks (model.cost_functions) and local block (the model's held
// entries fixed). Returns the Schur ordering: the local blocks eliminated first (group 0),
// the shared block last.
std::shared_ptr<ceres::ParameterBlockOrdering> add_maneuvers(
    ceres::Problem& problem, const OutputErrorModel& model, const std::vector<OeRecord>& records,
    const std::vector<int>& held, const std::shared_ptr<Eigen::VectorXd>& weights,
    Differentiation differentiation, OeResult& result) {
  const int ns = static_cast<int>(model.shared_names().size());
  const int nl = static_cast<int>(model.local_names().size());
  problem.AddParameterBlock(result.shared.data(), ns);
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  ordering->AddElementToGroup(result.shared.data(), 1);
  for (std::size_t i = 0; i < records.size(); ++i) {
    double* local = result.local[i].data();
    for (ceres::CostFunction* cost : model.cost_functions(records[i], weights, differentiation))
      problem.AddResidualBlock(cost, nullptr, result.shared.data(), local);
    if (static_cast<int>(held.size()) == nl) {
      problem.SetParameterBlockConstant(local);
    } else if (!held.empty()) {
      problem.SetManifold(local, new ceres::SubsetManifold(nl, held));
    }
    ordering->AddElementToGroup(local, 0);
  }
  return ordering;
}

// Levenberg–Marquardt with the Schur complement: DENSE_SCHUR for one maneuver, SPARSE_SCHUR
// (SuiteSparse, when available) for more.
ceres::Solver::Options solver_options(const OeOptions& options, std::size_t maneuvers,
                                      std::shared_ptr<ceres::ParameterBlockOrdering> ordering) {
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  const bool sparse =
      maneuvers > 1 && ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE);
  so.linear_solver_type = sparse ? ceres::SPARSE_SCHUR : ceres::DENSE_SCHUR;
  so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  so.linear_solver_ordering = std::move(ordering);
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  so.num_threads = options.threads;
  so.logging_type = ceres::SILENT;
  return so;
}

// ---- Relaxation --------------------------------------------------------------------------

// Adds one inner solve's iterations and Ceres timers to the result.
void add_solve(const ceres::Solver::Summary& summary, OeResult& result) {
  result.iterations += static_cast<int>(summary.iterations.size()) - 1;
  result.timings.jacobian += summary.jacobian_evaluation_time_in_seconds;
  result.timings.residual += summary.residual_evaluation_time_in_seconds;
  result.timings.linear_solver += summary.linear_solver_time_in_seconds;
  result.timings.minimizer += summary.minimizer_time_in_seconds;
  result.timings.linear_solver_type =
      ceres::LinearSolverTypeToString(summary.linear_solver_type_used);
}

// R re-estimated at the result's current parameters, the weights with it. Returns the
// largest relative change of an entry of R, max |R_new/R − 1|.
double update_noise(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                    int threads, NoiseEstimate& noise, OeResult& result) {
  const auto tr = std::chrono::steady_clock::now();
  noise.res = residuals(model, records, result.shared, result.local, threads);
  result.timings.r_updates += seconds_since(tr);
  const double change = (noise.res.r.array() / noise.r.array() - 1.0).abs().maxCoeff();
  noise.r = noise.res.r;
  *noise.weights = noise.r.cwiseSqrt().cwiseInverse();
  return change;
}

struct Relaxation {
  int steps = 0;              // relaxation steps completed (inner solve and R update)
  bool converged = false;     // R changed by at most r_tolerance in the last step
  std::string inner_problem;  // the last inner solve that hit its iteration limit, if any
};

// SIDPAC's relaxation: Ceres to convergence with R fixed, then R re-estimated, until no entry
// of R changes by more than options.r_tolerance or options.max_relaxations steps are done.
// Leaves the parameters in the result and R at the last optimum in `noise`. Empty when Ceres
// fails (the result's status and message say why).
std::optional<Relaxation> relax(ceres::Problem& problem, ceres::Solver::Options so,
                                const OutputErrorModel& model, const std::vector<OeRecord>& records,
                                const OeOptions& options, NoiseEstimate& noise, OeResult& result) {
  int relaxation = 0;
  std::unique_ptr<ProgressCallback> callback;
  if (options.progress) {
    callback = std::make_unique<ProgressCallback>(options.progress, relaxation);
    so.callbacks.push_back(callback.get());
  }
  CostToleranceCallback cost_stop(options.cost_tolerance);
  if (options.cost_tolerance > 0.0) so.callbacks.push_back(&cost_stop);

  Relaxation out;
  for (relaxation = 0; relaxation < options.max_relaxations; ++relaxation) {
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    add_solve(summary, result);
    if (summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::USER_FAILURE || !summary.IsSolutionUsable()) {
      result.status = OeStatus::solver_failure;
      result.message =
          fmt::format("Ceres failed in relaxation step {}: {}", relaxation, summary.message);
      result.relaxations = out.steps;
      return std::nullopt;
    }
    if (summary.termination_type == ceres::NO_CONVERGENCE) {
      out.inner_problem = fmt::format("relaxation step {}: {}", relaxation, summary.message);
    }
    const double change = update_noise(model, records, options.threads, noise, result);
    ++out.steps;
    if (options.progress) {
      OeProgress p;
      p.relaxation = relaxation;
      p.cost = weighted_cost(noise.res, noise.r);
      p.max_r_change = change;
      p.r_update = true;
      options.progress(p);
    }
    if (change <= options.r_tolerance) {
      out.converged = true;
      break;
    }
  }
  return out;
}

// ---- Fit summary -------------------------------------------------------------------------

// Per output: the residual standard deviation sqrt(R) and R² over all maneuvers.
std::vector<OeOutputFit> output_fits(const OutputErrorModel& model,
                                     const std::vector<OeRecord>& records, const Residuals& res,
                                     const Eigen::VectorXd& r) {
  std::vector<OeOutputFit> fits;
  const auto ny = static_cast<Eigen::Index>(model.output_names().size());
  for (Eigen::Index j = 0; j < ny; ++j) {
    double sse = 0.0, sst = 0.0, sum = 0.0, n = 0.0;
    for (const auto& rec : records) {
      sum += rec.z.col(j).sum();
      n += static_cast<double>(rec.z.rows());
    }
    const double mean = sum / n;
    for (std::size_t i = 0; i < records.size(); ++i) {
      sse += res.v[i].col(j).squaredNorm();
      sst += (records[i].z.col(j).array() - mean).square().sum();
    }
    fits.push_back({model.output_names()[static_cast<std::size_t>(j)], std::sqrt(r[j]),
                    sst > 0.0 ? 1.0 - sse / sst : 0.0});
  }
  return fits;
}

// The indices of the local parameters that are estimated (not held).
std::vector<int> free_locals(int nl, const std::vector<int>& held) {
  std::vector<int> local_free;
  for (int j = 0; j < nl; ++j)
    if (std::find(held.begin(), held.end(), j) == held.end()) local_free.push_back(j);
  return local_free;
}

// The parameter list (shared block, then each maneuver's locals) at the estimates, and the
// parameters[] index of each free one (the covariance's rows).
void list_parameters(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                     const std::vector<int>& held, OeResult& result) {
  const int ns = static_cast<int>(model.shared_names().size());
  const int nl = static_cast<int>(model.local_names().size());
  for (int j = 0; j < ns; ++j) {
    result.parameters.push_back({model.shared_names()[static_cast<std::size_t>(j)], "",
                                 result.shared[j], false, 0.0, 0.0, false});
    result.free_index.push_back(static_cast<int>(result.parameters.size()) - 1);
  }
  for (std::size_t i = 0; i < records.size(); ++i) {
    for (int j = 0; j < nl; ++j) {
      const bool is_held = std::find(held.begin(), held.end(), j) != held.end();
      result.parameters.push_back(
          {fmt::format("{}:{}", records[i].id, model.local_names()[static_cast<std::size_t>(j)]),
           records[i].id, result.local[i][j], is_held, 0.0, 0.0, false});
      if (!is_held) result.free_index.push_back(static_cast<int>(result.parameters.size()) - 1);
    }
  }
}

// ---- Cramér–Rao bounds and corrected errors ----------------------------------------------

// What the coloured middle factor needs of the final residuals: each output's
// autocorrelation over all maneuvers (one segment each), or, with cross-correlated outputs,
// the cross-correlation matrices.
struct ResidualCorrelation {
  std::vector<Eigen::VectorXd> autocorrelation;
  std::vector<Eigen::MatrixXd> cross;
  std::vector<Eigen::MatrixXd> unbiased_cross;  // SIDPAC's form (m_colores)
};

ResidualCorrelation residual_correlation(const std::vector<OeRecord>& records, const Residuals& res,
                                         Eigen::Index ny, bool cross_correlated_outputs) {
  ResidualCorrelation out;
  out.unbiased_cross = residual_cross_correlation(res.v, LagNormalisation::unbiased);
  if (cross_correlated_outputs) {
    out.cross = residual_cross_correlation(res.v);
    return out;
  }
  std::vector<Eigen::Index> segments;
  Eigen::Index total = 0;
  for (const auto& rec : records) {
    segments.push_back(rec.z.rows());
    total += rec.z.rows();
  }
  for (Eigen::Index j = 0; j < ny; ++j) {
    Eigen::VectorXd v(total);
    Eigen::Index at = 0;
    for (const auto& vi : res.v) {
      v.segment(at, vi.rows()) = vi.col(j);
      at += vi.rows();
    }
    out.autocorrelation.push_back(residual_autocorrelation(v, segments));
  }
  return out;
}

// One maneuver's blocks of the Fisher information (mi) and of the coloured middle factor
// (ci) over its columns: the shared parameters, then its free locals. `ok` is false when the
// cost function failed.
struct InformationBlock {
  Eigen::MatrixXd mi, ci;
  Eigen::MatrixXd ci_sidpac;  // empty when the outputs' rows did not fit one pass
  bool ok = false;
};

// The rows of each output in `outputs` of the residual Jacobian (∂r_kj/∂p = w_j·∂y_kj/∂p,
// p the shared then the free local parameters), N × p each, filled from the model's streamed
// Jacobian: no N·outputs × parameters matrix of all outputs and all locals is formed. Empty
// when the cost function failed.
std::vector<Eigen::MatrixXd> output_jacobians(const OutputErrorModel& model, const OeRecord& record,
                                              const std::shared_ptr<Eigen::VectorXd>& weights,
                                              const Eigen::VectorXd& shared,
                                              const Eigen::VectorXd& local,
                                              const std::vector<int>& local_free,
                                              const std::vector<Eigen::Index>& outputs) {
  const Eigen::Index ns = shared.size(), nl = local.size();
  const auto nlf = static_cast<Eigen::Index>(local_free.size());
  std::vector<Eigen::MatrixXd> out(outputs.size(), Eigen::MatrixXd(record.z.rows(), ns + nlf));
  const bool ok = model.residual_jacobian(
      record, weights, shared, local, [&](Eigen::Index k, const double* rows) {
        for (std::size_t o = 0; o < outputs.size(); ++o) {
          const double* row = rows + outputs[o] * (ns + nl);
          Eigen::MatrixXd& m = out[o];
          for (Eigen::Index c = 0; c < ns; ++c) m(k, c) = row[c];
          for (Eigen::Index c = 0; c < nlf; ++c)
            m(k, ns + c) = row[ns + local_free[static_cast<std::size_t>(c)]];
        }
      });
  if (!ok) out.clear();
  return out;
}

// Memory for the outputs' Jacobian rows that one streamed pass may fill (below).
constexpr double kPassBytes = 256.0 * 1024.0 * 1024.0;

// mi = Σ_j J_jᵀ J_j over the outputs' Jacobian rows J_j; ci from the sensitivities
// S_j/R_jj = (w_j·S_j)·w_j = J_j·w_j. With each output's autocorrelation alone (the default),
// ci needs one output's rows at a time: when all outputs' rows (N × p each) exceed
// kPassBytes, the Jacobian is streamed again for each group of outputs that fits, so a long
// record holds one group and one output's spectra (coloured_information) at a time. The
// values do not depend on the grouping (outputs are added in order). Cross-correlated
// outputs need all outputs' rows together: one pass. SIDPAC's form (all outputs' unbiased
// cross-correlations, m_colores) is computed when the outputs' rows fit one pass.
InformationBlock maneuver_information(const OutputErrorModel& model, const OeRecord& record,
                                      const std::shared_ptr<Eigen::VectorXd>& weights,
                                      const Eigen::VectorXd& shared, const Eigen::VectorXd& local,
                                      const std::vector<int>& local_free,
                                      const ResidualCorrelation& correlation,
                                      bool cross_correlated_outputs) {
  const auto ny = static_cast<Eigen::Index>(model.output_names().size());
  const auto p = shared.size() + static_cast<Eigen::Index>(local_free.size());
  InformationBlock b;
  b.mi = Eigen::MatrixXd::Zero(p, p);
  b.ci = Eigen::MatrixXd::Zero(p, p);
  const double output_bytes =
      static_cast<double>(record.z.rows()) * static_cast<double>(p) * sizeof(double);
  const Eigen::Index per_pass =
      cross_correlated_outputs
          ? ny
          : std::clamp<Eigen::Index>(static_cast<Eigen::Index>(kPassBytes / output_bytes), 1, ny);
  std::vector<std::vector<Eigen::Index>> passes;
  for (Eigen::Index out = 0; out < ny; ++out) {
    if (out % per_pass == 0) passes.emplace_back();
    passes.back().push_back(out);
  }
  for (const auto& outputs : passes) {
    std::vector<Eigen::MatrixXd> s =
        output_jacobians(model, record, weights, shared, local, local_free, outputs);
    if (s.empty()) return b;
    const bool all_outputs = static_cast<Eigen::Index>(outputs.size()) == ny;
    for (std::size_t o = 0; o < outputs.size(); ++o) {
      b.mi.selfadjointView<Eigen::Lower>().rankUpdate(s[o].transpose());
      s[o] *= (*weights)[outputs[o]];
      if (cross_correlated_outputs || all_outputs) continue;
      b.ci += coloured_information(
          s[o], correlation.autocorrelation[static_cast<std::size_t>(outputs[o])]);
      s[o] = Eigen::MatrixXd();  // done with: its spectra and the next output's need room
    }
    if (all_outputs) {
      b.ci_sidpac = coloured_information(s, correlation.unbiased_cross, LagSymmetry::sidpac);
      if (cross_correlated_outputs) {
        b.ci = coloured_information(s, correlation.cross);
      } else {
        for (std::size_t o = 0; o < outputs.size(); ++o)
          b.ci += coloured_information(
              s[o], correlation.autocorrelation[static_cast<std::size_t>(outputs[o])]);
      }
    }
  }
  b.mi = Eigen::MatrixXd(b.mi.selfadjointView<Eigen::Lower>());
  b.ok = true;
  return b;
}

// Adds maneuver `i`'s block into the totals over all free parameters (the shared ones, then
// each maneuver's nlf free locals in turn).
void add_block(const InformationBlock& b, std::size_t i, Eigen::Index ns, Eigen::Index nlf,
               Eigen::MatrixXd& information, Eigen::MatrixXd& middle,
               Eigen::MatrixXd& middle_sidpac) {
  std::vector<Eigen::Index> index;
  for (Eigen::Index c = 0; c < ns; ++c) index.push_back(c);
  for (Eigen::Index c = 0; c < nlf; ++c)
    index.push_back(ns + static_cast<Eigen::Index>(i) * nlf + c);
  for (std::size_t a = 0; a < index.size(); ++a) {
    for (std::size_t c = 0; c < index.size(); ++c) {
      information(index[a], index[c]) +=
          b.mi(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(c));
      middle(index[a], index[c]) +=
          b.ci(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(c));
      if (b.ci_sidpac.size() && middle_sidpac.size())
        middle_sidpac(index[a], index[c]) +=
            b.ci_sidpac(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(c));
    }
  }
}

// Covariance M⁻¹ (inverted equilibrated: the parameters' units differ widely), correlation,
// CRBs and corrected errors of the free parameters. False, with the status and message set,
// when the information is singular.
bool set_bounds(const Eigen::MatrixXd& information, const Eigen::MatrixXd& middle,
                const Eigen::MatrixXd& middle_sidpac, OeResult& result) {
  const auto nf = static_cast<Eigen::Index>(result.free_index.size());
  const Eigen::VectorXd d = information.diagonal().cwiseSqrt();
  const auto name = [&](Eigen::Index f) -> const std::string& {
    return result
        .parameters[static_cast<std::size_t>(result.free_index[static_cast<std::size_t>(f)])]
        .name;
  };
  if (!(d.array() > 0.0).all()) {
    std::string none;
    int count = 0;
    for (Eigen::Index f = 0; f < nf; ++f)
      if (!(d[f] > 0.0)) none.append(count++ ? ", " : "").append(name(f));
    result.status = OeStatus::singular;
    result.message = fmt::format(
        "{} {} no influence on any output (zero sensitivity): leave {} out or add a maneuver "
        "that excites {}",
        none, count > 1 ? "have" : "has", count > 1 ? "them" : "it", count > 1 ? "them" : "it");
    return false;
  }
  const Eigen::MatrixXd scaled =
      d.cwiseInverse().asDiagonal() * information * d.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  const double rcond = eig.eigenvalues().minCoeff() / eig.eigenvalues().maxCoeff();
  if (!(rcond > 1e-14)) {
    // The weakest direction (eigenvector of the smallest eigenvalue, the solver sorts them
    // ascending) names the parameters that trade against each other.
    const Eigen::VectorXd weak = eig.eigenvectors().col(0);
    std::vector<Eigen::Index> order(static_cast<std::size_t>(nf));
    for (Eigen::Index f = 0; f < nf; ++f) order[static_cast<std::size_t>(f)] = f;
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index x, Eigen::Index y) {
      return std::abs(weak[x]) > std::abs(weak[y]);
    });
    std::string together;
    for (const Eigen::Index f : order) {
      if (std::abs(weak[f]) < 0.1) break;  // components of a unit vector: the rest is noise
      together.append(together.empty() ? "" : ", ")
          .append(fmt::format("{} ({:+.2f})", name(f), weak[f]));
    }
    result.status = OeStatus::singular;
    result.message = fmt::format(
        "the information matrix is singular (reciprocal condition {:.2g}): {} cannot be "
        "told apart by these maneuvers (the weakest combination); fix or leave out one of "
        "them, or add a maneuver that separates them",
        rcond, together);
    return false;
  }
  const Eigen::MatrixXd scaled_inverse = eig.eigenvectors() *
                                         eig.eigenvalues().cwiseInverse().asDiagonal() *
                                         eig.eigenvectors().transpose();
  result.covariance =
      d.cwiseInverse().asDiagonal() * scaled_inverse * d.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd corrected = result.covariance * middle * result.covariance;
  const Eigen::MatrixXd corrected_sidpac =
      middle_sidpac.size() ? Eigen::MatrixXd(result.covariance * middle_sidpac * result.covariance)
                           : Eigen::MatrixXd();
  const Eigen::VectorXd sigma = result.covariance.diagonal().cwiseSqrt();
  result.correlation =
      sigma.cwiseInverse().asDiagonal() * result.covariance * sigma.cwiseInverse().asDiagonal();
  for (Eigen::Index f = 0; f < nf; ++f) {
    auto& p =
        result.parameters[static_cast<std::size_t>(result.free_index[static_cast<std::size_t>(f)])];
    p.crb = sigma[f];
    p.stderr_corrected = std::sqrt(std::max(corrected(f, f), 0.0));
    p.stderr_corrected_sidpac = corrected_sidpac.size()
                                    ? std::sqrt(std::max(corrected_sidpac(f, f), 0.0))
                                    : std::numeric_limits<double>::quiet_NaN();
    p.bound_exceeds_value = p.crb > std::abs(p.value);
  }
  return true;
}

// Fisher information M = Σ Sᵀ R⁻¹ S and the coloured middle factor, per maneuver with the
// final R (on options.threads threads), summed in maneuver order so the result does not
// depend on the threads; then the bounds. False, with the status set, on a failure.
bool compute_bounds(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                    const std::vector<int>& held, const NoiseEstimate& noise,
                    const OeOptions& options, OeResult& result) {
  const auto ns = static_cast<Eigen::Index>(model.shared_names().size());
  const auto ny = static_cast<Eigen::Index>(model.output_names().size());
  const std::vector<int> local_free =
      free_locals(static_cast<int>(model.local_names().size()), held);
  const auto nlf = static_cast<Eigen::Index>(local_free.size());
  const auto nf = static_cast<Eigen::Index>(result.free_index.size());
  const ResidualCorrelation correlation =
      residual_correlation(records, noise.res, ny, options.cross_correlated_outputs);
  std::vector<InformationBlock> blocks(records.size());
  for_each_index(records.size(), options.threads, [&](std::size_t i) {
    blocks[i] =
        maneuver_information(model, records[i], noise.weights, result.shared, result.local[i],
                             local_free, correlation, options.cross_correlated_outputs);
  });
  Eigen::MatrixXd information = Eigen::MatrixXd::Zero(nf, nf);
  Eigen::MatrixXd middle = Eigen::MatrixXd::Zero(nf, nf);
  // SIDPAC's form only when every maneuver's outputs fitted one pass.
  const bool sidpac = std::all_of(blocks.begin(), blocks.end(),
                                  [](const InformationBlock& b) { return b.ci_sidpac.size() > 0; });
  Eigen::MatrixXd middle_sidpac = sidpac ? Eigen::MatrixXd::Zero(nf, nf) : Eigen::MatrixXd();
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (!blocks[i].ok) {
      result.status = OeStatus::solver_failure;
      result.message = "the cost function failed at the optimum of maneuver " + records[i].id;
      return false;
    }
    add_block(blocks[i], i, ns, nlf, information, middle, middle_sidpac);
  }
  return set_bounds(information, middle, middle_sidpac, result);
}

}  // namespace

OeResult output_error(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                      const Eigen::VectorXd& shared_start, const OeOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  OeResult result = starting_point(model, records, shared_start);
  const std::vector<int> held = model.held_local();
  const auto ny = static_cast<Eigen::Index>(model.output_names().size());

  // R at the start values.
  NoiseEstimate noise{residuals(model, records, result.shared, result.local, options.threads),
                      {},
                      std::make_shared<Eigen::VectorXd>(ny)};
  noise.r = noise.res.r;
  if (!(noise.r.array() > 0.0).all() || !noise.r.allFinite()) {
    result.status = OeStatus::solver_failure;
    result.message = "the starting residuals are zero or not finite for an output";
    return result;
  }
  *noise.weights = noise.r.cwiseSqrt().cwiseInverse();
  const Residuals initial = noise.res;

  ceres::Problem problem;
  auto ordering =
      add_maneuvers(problem, model, records, held, noise.weights, options.differentiation, result);
  const std::optional<Relaxation> relaxation =
      relax(problem, solver_options(options, records.size(), std::move(ordering)), model, records,
            options, noise, result);
  if (!relaxation) return result;

  result.relaxations = relaxation->steps;
  result.cost_initial = weighted_cost(initial, noise.r);
  result.cost_final = weighted_cost(noise.res, noise.r);
  result.residuals = noise.res.v;
  if (!relaxation->converged) {
    result.status = OeStatus::not_converged;
    result.message = fmt::format("R still changed by more than {:g} after {} relaxation steps",
                                 options.r_tolerance, options.max_relaxations);
  } else if (!relaxation->inner_problem.empty()) {
    result.status = OeStatus::not_converged;
    result.message = "inner solve hit its iteration limit: " + relaxation->inner_problem;
  }
  result.outputs = output_fits(model, records, noise.res, noise.r);
  list_parameters(model, records, held, result);
  if (!options.compute_covariance) {
    result.solve_seconds = seconds_since(t0);
    return result;
  }

  const auto tc = std::chrono::steady_clock::now();
  if (!compute_bounds(model, records, held, noise, options, result)) return result;
  result.timings.covariance = seconds_since(tc);
  result.solve_seconds = seconds_since(t0);
  return result;
}

}  // namespace tailsim::estimation

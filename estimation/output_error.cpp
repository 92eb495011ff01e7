#include "estimation/output_error.h"

#include <ceres/ceres.h>
#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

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
    const bool small = s.step_is_successful ? actual < tolerance_
                                            : actual < tolerance_ && predicted < tolerance_;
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
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), n);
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
  for (const auto& v : res.v) c += (v.colwise().squaredNorm().transpose().array() / r.array()).sum();
  return 0.5 * c;
}

}  // namespace

OeResult output_error(const OutputErrorModel& model, const std::vector<OeRecord>& records,
                      const Eigen::VectorXd& shared_start, const OeOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int ns = static_cast<int>(model.shared_names().size());
  const int nl = static_cast<int>(model.local_names().size());
  const auto ny = static_cast<Eigen::Index>(model.output_names().size());
  if (records.empty()) throw std::invalid_argument("output error: no maneuvers");
  if (shared_start.size() != ns) throw std::invalid_argument("output error: shared start size");
  const std::vector<int> held = model.held_local();

  OeResult result;
  result.shared = shared_start;
  for (const auto& rec : records) {
    if (rec.local_start.size() != nl) throw std::invalid_argument("output error: local start");
    result.local.push_back(rec.local_start);
  }

  auto weights = std::make_shared<Eigen::VectorXd>(ny);
  Residuals res = residuals(model, records, result.shared, result.local, options.threads);
  Eigen::VectorXd r = res.r;
  if (!(r.array() > 0.0).all() || !r.allFinite()) {
    result.status = OeStatus::solver_failure;
    result.message = "the starting residuals are zero or not finite for an output";
    return result;
  }
  *weights = r.cwiseSqrt().cwiseInverse();
  const Residuals initial = res;

  ceres::Problem::Options problem_options;
  ceres::Problem problem(problem_options);
  problem.AddParameterBlock(result.shared.data(), ns);
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  ordering->AddElementToGroup(result.shared.data(), 1);
  for (std::size_t i = 0; i < records.size(); ++i) {
    double* local = result.local[i].data();
    problem.AddResidualBlock(
        model.cost_function(records[i], weights, options.differentiation), nullptr,
        result.shared.data(), local);
    if (static_cast<int>(held.size()) == nl) {
      problem.SetParameterBlockConstant(local);
    } else if (!held.empty()) {
      problem.SetManifold(local, new ceres::SubsetManifold(nl, held));
    }
    ordering->AddElementToGroup(local, 0);
  }

  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  const bool sparse = records.size() > 1 &&
                      ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE);
  so.linear_solver_type = sparse ? ceres::SPARSE_SCHUR : ceres::DENSE_SCHUR;
  so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
  so.linear_solver_ordering = ordering;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  so.num_threads = options.threads;
  so.logging_type = ceres::SILENT;
  int relaxation = 0;
  std::unique_ptr<ProgressCallback> callback;
  if (options.progress) {
    callback = std::make_unique<ProgressCallback>(options.progress, relaxation);
    so.callbacks.push_back(callback.get());
  }
  CostToleranceCallback cost_stop(options.cost_tolerance);
  if (options.cost_tolerance > 0.0) so.callbacks.push_back(&cost_stop);

  bool converged = false;
  std::string inner_problem;
  for (relaxation = 0; relaxation < options.max_relaxations; ++relaxation) {
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
    result.iterations += static_cast<int>(summary.iterations.size()) - 1;
    result.timings.jacobian += summary.jacobian_evaluation_time_in_seconds;
    result.timings.residual += summary.residual_evaluation_time_in_seconds;
    result.timings.linear_solver += summary.linear_solver_time_in_seconds;
    result.timings.minimizer += summary.minimizer_time_in_seconds;
    result.timings.linear_solver_type = ceres::LinearSolverTypeToString(summary.linear_solver_type_used);
    if (summary.termination_type == ceres::FAILURE ||
        summary.termination_type == ceres::USER_FAILURE || !summary.IsSolutionUsable()) {
      result.status = OeStatus::solver_failure;
      result.message = fmt::format("Ceres failed in relaxation step {}: {}", relaxation,
                                   summary.message);
      return result;
    }
    if (summary.termination_type == ceres::NO_CONVERGENCE) {
      inner_problem = fmt::format("relaxation step {}: {}", relaxation, summary.message);
    }
    const auto tr = std::chrono::steady_clock::now();
    res = residuals(model, records, result.shared, result.local, options.threads);
    result.timings.r_updates += std::chrono::duration<double>(std::chrono::steady_clock::now() - tr).count();
    const double change = (res.r.array() / r.array() - 1.0).abs().maxCoeff();
    r = res.r;
    *weights = r.cwiseSqrt().cwiseInverse();
    if (options.progress) {
      OeProgress p;
      p.relaxation = relaxation;
      p.cost = weighted_cost(res, r);
      p.max_r_change = change;
      p.r_update = true;
      options.progress(p);
    }
    if (change <= options.r_tolerance) {
      converged = true;
      break;
    }
  }
  result.relaxations = relaxation + 1;
  result.cost_initial = weighted_cost(initial, r);
  result.cost_final = weighted_cost(res, r);
  result.residuals = res.v;
  if (!converged) {
    result.status = OeStatus::not_converged;
    result.message = fmt::format("R still changed by more than {:g} after {} relaxation steps",
                                 options.r_tolerance, options.max_relaxations);
  } else if (!inner_problem.empty()) {
    result.status = OeStatus::not_converged;
    result.message = "inner solve hit its iteration limit: " + inner_problem;
  }

  // Outputs: residual std and R².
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
    result.outputs.push_back({model.output_names()[static_cast<std::size_t>(j)],
                              std::sqrt(r[j]), sst > 0.0 ? 1.0 - sse / sst : 0.0});
  }

  // Parameter list and free-parameter indexing.
  std::vector<int> local_free;
  for (int j = 0; j < nl; ++j)
    if (std::find(held.begin(), held.end(), j) == held.end()) local_free.push_back(j);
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
  const auto nf = static_cast<Eigen::Index>(result.free_index.size());
  if (!options.compute_covariance) {
    result.solve_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
  }

  // Fisher information and the coloured middle factor, per maneuver, with the final R.
  const auto tc = std::chrono::steady_clock::now();
  std::vector<Eigen::VectorXd> autocorrelation;
  std::vector<Eigen::MatrixXd> cross;
  if (options.cross_correlated_outputs) {
    cross = residual_cross_correlation(res.v);
  } else {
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
      autocorrelation.push_back(residual_autocorrelation(v, segments));
    }
  }
  Eigen::MatrixXd information = Eigen::MatrixXd::Zero(nf, nf);
  Eigen::MatrixXd middle = Eigen::MatrixXd::Zero(nf, nf);
  const auto nlf = static_cast<Eigen::Index>(local_free.size());
  // Per maneuver (independent, so evaluated on options.threads threads): the information
  // and middle-factor blocks over its columns (shared, then its free locals). Summed into
  // the totals afterwards in maneuver order, so the result does not depend on the threads.
  struct Block {
    Eigen::MatrixXd mi, ci;
    bool ok = false;
  };
  std::vector<Block> blocks(records.size());
  const auto block = [&](std::size_t i) {
    const Eigen::Index n = records[i].z.rows();
    const auto nr = n * ny;
    std::unique_ptr<ceres::CostFunction> cost(
        model.cost_function(records[i], weights, Differentiation::automatic));
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    RowMajor js(nr, ns), jl(nr, nl);
    Eigen::VectorXd rv(nr);
    const double* params[2] = {result.shared.data(), result.local[i].data()};
    double* jac[2] = {js.data(), jl.data()};
    if (!cost->Evaluate(params, rv.data(), jac)) return;
    Eigen::MatrixXd j(nr, ns + nlf);
    j.leftCols(ns) = js;
    for (Eigen::Index c = 0; c < nlf; ++c) j.col(ns + c) = jl.col(local_free[static_cast<std::size_t>(c)]);
    Block& b = blocks[i];
    b.mi = j.transpose() * j;
    b.ci = Eigen::MatrixXd::Zero(j.cols(), j.cols());
    std::vector<Eigen::MatrixXd> per_output;
    for (Eigen::Index out = 0; out < ny; ++out) {
      // Rows of output `out`: w·S; the factor wants S/R = (w·S)·w.
      Eigen::MatrixXd s(n, j.cols());
      for (Eigen::Index k = 0; k < n; ++k) s.row(k) = j.row(k * ny + out) * (*weights)[out];
      if (!options.cross_correlated_outputs)
        b.ci += coloured_information(s, autocorrelation[static_cast<std::size_t>(out)]);
      per_output.push_back(std::move(s));
    }
    if (options.cross_correlated_outputs) b.ci = coloured_information(per_output, cross);
    b.ok = true;
  };
  for_each_index(records.size(), options.threads, block);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const Block& b = blocks[i];
    if (!b.ok) {
      result.status = OeStatus::solver_failure;
      result.message = "the cost function failed at the optimum of maneuver " + records[i].id;
      return result;
    }
    std::vector<Eigen::Index> index;
    for (int c = 0; c < ns; ++c) index.push_back(c);
    for (Eigen::Index c = 0; c < nlf; ++c) index.push_back(ns + static_cast<Eigen::Index>(i) * nlf + c);
    for (std::size_t a = 0; a < index.size(); ++a) {
      for (std::size_t c = 0; c < index.size(); ++c) {
        information(index[a], index[c]) += b.mi(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(c));
        middle(index[a], index[c]) += b.ci(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(c));
      }
    }
  }
  // Inverse of the equilibrated information (units of the parameters differ widely).
  const Eigen::VectorXd d = information.diagonal().cwiseSqrt();
  if (!(d.array() > 0.0).all()) {
    result.status = OeStatus::singular;
    result.message = "a parameter has no influence on any output (zero sensitivity)";
    return result;
  }
  const Eigen::MatrixXd scaled = d.cwiseInverse().asDiagonal() * information * d.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  const double rcond = eig.eigenvalues().minCoeff() / eig.eigenvalues().maxCoeff();
  if (!(rcond > 1e-14)) {
    result.status = OeStatus::singular;
    result.message = fmt::format("the information matrix is singular (reciprocal condition "
                                 "{:.2g}): some parameters are not identifiable together",
                                 rcond);
    return result;
  }
  const Eigen::MatrixXd scaled_inverse = eig.eigenvectors() *
                                         eig.eigenvalues().cwiseInverse().asDiagonal() *
                                         eig.eigenvectors().transpose();
  result.covariance = d.cwiseInverse().asDiagonal() * scaled_inverse * d.cwiseInverse().asDiagonal();
  const Eigen::MatrixXd corrected = result.covariance * middle * result.covariance;
  const Eigen::VectorXd sigma = result.covariance.diagonal().cwiseSqrt();
  result.correlation = sigma.cwiseInverse().asDiagonal() * result.covariance * sigma.cwiseInverse().asDiagonal();
  for (Eigen::Index f = 0; f < nf; ++f) {
    auto& p = result.parameters[static_cast<std::size_t>(result.free_index[static_cast<std::size_t>(f)])];
    p.crb = sigma[f];
    p.stderr_corrected = std::sqrt(std::max(corrected(f, f), 0.0));
    p.bound_exceeds_value = p.crb > std::abs(p.value);
  }
  result.timings.covariance = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
  result.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace tailsim::estimation

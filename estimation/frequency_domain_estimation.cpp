#include "estimation/frequency_domain_estimation.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>

#include "estimation/fourier_transform.h"
#include "estimation/regressor_pool.h"

namespace tailsim::estimation {
namespace {

using Complex = std::complex<double>;

// The parameter-free part and the per-parameter increments of an affine model's matrices.
struct AffineSystem {
  StateSpace base;                 // at the parameters
  std::vector<StateSpace> slopes;  // ∂/∂p_k (exact: the matrices are affine)
};

AffineSystem affine_system(const FrequencyDomainModel& model, const Eigen::VectorXd& c,
                           const Eigen::VectorXd& p) {
  AffineSystem s{model.system(c, p), {}};
  for (Eigen::Index k = 0; k < p.size(); ++k) {
    Eigen::VectorXd q = p;
    q[k] += 1.0;
    const StateSpace t = model.system(c, q);
    s.slopes.push_back({t.a - s.base.a, t.b - s.base.b, t.c - s.base.c, t.d - s.base.d});
  }
  return s;
}

// Responses of maneuver i (M × outputs) and, when `sens` is given, their sensitivities:
// (*sens)[m] is outputs × parameters at frequency m.
Eigen::MatrixXcd respond(const AffineSystem& s, const Eigen::VectorXd& omega,
                         const Eigen::MatrixXcd& u, std::vector<Eigen::MatrixXcd>* sens) {
  const Eigen::Index ns = s.base.a.rows(), ny = s.base.c.rows();
  const auto np = static_cast<Eigen::Index>(s.slopes.size());
  Eigen::MatrixXcd y(omega.size(), ny);
  if (sens) sens->assign(static_cast<std::size_t>(omega.size()), Eigen::MatrixXcd(ny, np));
  const Eigen::MatrixXcd a = s.base.a.cast<Complex>(), b = s.base.b.cast<Complex>(),
                         c = s.base.c.cast<Complex>(), d = s.base.d.cast<Complex>();
  for (Eigen::Index m = 0; m < omega.size(); ++m) {
    const Eigen::MatrixXcd k = Complex(0.0, omega[m]) * Eigen::MatrixXcd::Identity(ns, ns) - a;
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(k);
    const Eigen::VectorXcd um = u.row(m).transpose();
    const Eigen::VectorXcd x = lu.solve(b * um);
    y.row(m) = (c * x + d * um).transpose();
    if (!sens) continue;
    for (Eigen::Index j = 0; j < np; ++j) {
      const StateSpace& ds = s.slopes[static_cast<std::size_t>(j)];
      const Eigen::VectorXcd dx = lu.solve(ds.a.cast<Complex>() * x + ds.b.cast<Complex>() * um);
      (*sens)[static_cast<std::size_t>(m)].col(j) =
          ds.c.cast<Complex>() * x + c * dx + ds.d.cast<Complex>() * um;
    }
  }
  return y;
}

// SIDPAC's noise spectrum estimate: Σ_ω v̄ vᵀ / M over all maneuvers' frequencies.
Eigen::MatrixXcd noise_spectrum(const std::vector<Eigen::MatrixXcd>& v) {
  Eigen::MatrixXcd s = Eigen::MatrixXcd::Zero(v.front().cols(), v.front().cols());
  Eigen::Index count = 0;
  for (const auto& vi : v) {
    s += vi.adjoint() * vi;
    count += vi.rows();
  }
  return s / static_cast<double>(count);
}

double cost(const std::vector<Eigen::MatrixXcd>& v, const Eigen::MatrixXcd& w) {
  double j = 0.0;
  for (const auto& vi : v) j += (vi.conjugate() * w * vi.transpose()).diagonal().real().sum();
  return 0.5 * j;
}

struct Evaluation {
  std::vector<Eigen::MatrixXcd> residuals;
  Eigen::MatrixXd information;  // Re Σ ∂Yᴴ W ∂Y
  Eigen::VectorXd gradient;     // Re Σ ∂Yᴴ W v  (−∂J/∂p)
};

// Residuals (and, with `derivatives`, information and gradient) at p with weight W.
Evaluation evaluate(const FrequencyDomainModel& model, const FdSpectra& sp,
                    const Eigen::VectorXd& p, const Eigen::MatrixXcd& w, bool derivatives) {
  Evaluation e;
  const Eigen::Index np = p.size();
  e.information = Eigen::MatrixXd::Zero(np, np);
  e.gradient = Eigen::VectorXd::Zero(np);
  // SIDPAC's weighting vᴴ W v with W = (Σ v̄ vᵀ/M)⁻¹ (the conjugate of the usual
  // (Σ v vᴴ/M)⁻¹; the two differ only through the imaginary parts of the cross-spectra).
  for (std::size_t i = 0; i < sp.z.size(); ++i) {
    const AffineSystem s = affine_system(model, sp.constants[i], p);
    std::vector<Eigen::MatrixXcd> sens;
    const Eigen::MatrixXcd y = respond(s, sp.omega, sp.u[i], derivatives ? &sens : nullptr);
    e.residuals.push_back(sp.z[i] - y);
    if (!derivatives) continue;
    for (Eigen::Index m = 0; m < sp.omega.size(); ++m) {
      const Eigen::MatrixXcd& sm = sens[static_cast<std::size_t>(m)];
      const Eigen::VectorXcd vm = e.residuals.back().row(m).transpose();
      e.information += (sm.adjoint() * w * sm).real();
      e.gradient += (sm.adjoint() * w * vm).real();
    }
  }
  return e;
}

Eigen::VectorXd fdls_start(const FrequencyDomainModel& model, const FdlsResult& ls) {
  const auto& names = model.parameter_names();
  Eigen::VectorXd p(static_cast<Eigen::Index>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k) {
    for (const auto& e : ls.equations)
      for (const auto& t : e.terms)
        if (t.name == names[k]) p[static_cast<Eigen::Index>(k)] = t.value;
  }
  return p;
}

}  // namespace

std::string_view to_string(FdStatus status) {
  switch (status) {
    case FdStatus::ok: return "ok";
    case FdStatus::not_converged: return "not_converged";
    case FdStatus::singular: return "singular";
  }
  return "unknown";
}

FdSpectra transform_records(const std::vector<FdRecord>& records, const FdOptions& options) {
  FdSpectra sp;
  sp.omega = frequency_grid(options.lo_hz, options.hi_hz, options.df_hz);
  for (const auto& r : records) {
    sp.z.push_back(fourier_integral(end_point_detrend(r.z), sp.omega, r.dt));
    sp.u.push_back(fourier_integral(end_point_detrend(r.u), sp.omega, r.dt));
    sp.constants.push_back(r.c);
  }
  return sp;
}

std::vector<Eigen::MatrixXcd> model_responses(const FrequencyDomainModel& model,
                                              const FdSpectra& spectra,
                                              const Eigen::VectorXd& parameters) {
  std::vector<Eigen::MatrixXcd> out;
  for (std::size_t i = 0; i < spectra.z.size(); ++i)
    out.push_back(respond(affine_system(model, spectra.constants[i], parameters), spectra.omega,
                          spectra.u[i], nullptr));
  return out;
}

FdlsResult fdls(const FrequencyDomainModel& model,
                const std::vector<flight_data::Maneuver>& maneuvers, const FdOptions& options) {
  FdlsResult out;
  const Eigen::VectorXd omega = frequency_grid(options.lo_hz, options.hi_hz, options.df_hz);
  for (const auto& eq : model.equations()) {
    const RegressorMatrix x = build_regressors(maneuvers, eq.terms);
    const Eigen::VectorXd z = stack_response(maneuvers, eq.channel);
    const auto p = static_cast<Eigen::Index>(eq.terms.size()) + 1;
    const auto nm = static_cast<Eigen::Index>(maneuvers.size());
    Eigen::MatrixXcd xf(omega.size() * nm, p);
    Eigen::VectorXcd zf(omega.size() * nm);
    Eigen::Index start = 0;
    for (Eigen::Index i = 0; i < nm; ++i) {
      const auto n = static_cast<Eigen::Index>(maneuvers[static_cast<std::size_t>(i)].samples());
      const double dt = maneuvers[static_cast<std::size_t>(i)].sample_interval_s();
      const auto rows = Eigen::seqN(i * omega.size(), omega.size());
      xf(rows, Eigen::seqN(0, p - 1)) =
          fourier_integral(end_point_detrend(x.columns.middleRows(start, n)), omega, dt);
      xf(rows, p - 1).setOnes();  // SIDPAC's constant regressor, appended after the transform
      zf(rows) = fourier_integral(end_point_detrend(z.segment(start, n)), omega, dt).col(0);
      start += n;
    }
    const Eigen::MatrixXd xtx = (xf.adjoint() * xf).real();
    const Eigen::VectorXd xtz = (xf.adjoint() * zf).real();
    const Eigen::MatrixXd inv = xtx.ldlt().solve(Eigen::MatrixXd::Identity(p, p));
    const Eigen::VectorXd theta = inv * xtz;
    const Eigen::VectorXcd v = zf - xf * theta.cast<Complex>();
    const auto m = static_cast<double>(zf.size());
    const double s2 = v.squaredNorm() / (m - static_cast<double>(p));
    FdlsEquation e{eq.channel, {}, std::sqrt(s2), 1.0 - v.squaredNorm() / zf.squaredNorm()};
    for (Eigen::Index k = 0; k < p; ++k) {
      const std::string term = k + 1 < p ? eq.terms[static_cast<std::size_t>(k)] : "bias";
      e.terms.push_back({eq.channel + "." + term, theta[k], std::sqrt(s2 * inv(k, k))});
    }
    out.equations.push_back(std::move(e));
    out.frequencies = zf.size();
  }
  return out;
}

FdoeResult fdoe(const FrequencyDomainModel& model, const FdSpectra& sp,
                const Eigen::VectorXd& start, const FdOptions& options) {
  FdoeResult result;
  const auto np = start.size();
  Eigen::VectorXd p = start;
  Eigen::MatrixXcd s = noise_spectrum(evaluate(model, sp, p, {}, false).residuals);
  const std::vector<Eigen::MatrixXcd> initial = evaluate(model, sp, p, s, false).residuals;
  // Relaxation to its fixed point: one Gauss–Newton step (halved while it raises the cost
  // ½ Σ vᴴWv with this step's W) per noise-spectrum update, until the step is below 1e-9
  // of the largest parameter. SIDPAC instead iterates with S fixed to convergence and
  // re-estimates S until it changes by ≤ 5 %: on totter_demo_data that alternation
  // oscillates about the fixed point for more than 30 updates (±0.3 CRB in CZα).
  bool converged = false;
  for (int it = 0; it < options.max_iterations && !converged; ++it) {
    const Eigen::MatrixXcd w = s.inverse();
    const Evaluation e = evaluate(model, sp, p, w, true);
    const double j0 = cost(e.residuals, w);
    const Eigen::VectorXd dp = e.information.ldlt().solve(e.gradient);
    double step = 1.0, j1 = j0;
    Eigen::VectorXd trial = p;
    std::vector<Eigen::MatrixXcd> v;
    for (int h = 0; h < 30; ++h) {
      trial = p + step * dp;
      v = evaluate(model, sp, trial, w, false).residuals;
      j1 = cost(v, w);
      if (j1 <= j0) break;
      step *= 0.5;
    }
    ++result.iterations;
    const double scale = std::max(1.0, p.cwiseAbs().maxCoeff());
    if (!(j1 <= j0)) break;
    converged = (step * dp).cwiseAbs().maxCoeff() < 1e-9 * scale;
    p = trial;
    s = noise_spectrum(v);
  }
  if (!converged) {
    result.status = FdStatus::not_converged;
    result.message =
        fmt::format("Gauss-Newton did not converge in {} iterations", options.max_iterations);
  }
  const Eigen::MatrixXcd w = s.inverse();
  const Evaluation e = evaluate(model, sp, p, w, true);
  result.cost_initial = cost(initial, w);
  result.cost_final = cost(e.residuals, w);
  result.frequencies = sp.omega.size() * static_cast<Eigen::Index>(sp.z.size());
  const Eigen::VectorXd d = e.information.diagonal().cwiseSqrt();
  const Eigen::MatrixXd scaled =
      d.cwiseInverse().asDiagonal() * e.information * d.cwiseInverse().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(scaled);
  if (!(d.array() > 0.0).all() ||
      !(eig.eigenvalues().minCoeff() > 1e-14 * eig.eigenvalues().maxCoeff())) {
    result.status = FdStatus::singular;
    result.message = "the information matrix is singular: some parameters are not identifiable";
    return result;
  }
  result.covariance = d.cwiseInverse().asDiagonal() *
                      (eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
                       eig.eigenvectors().transpose()) *
                      d.cwiseInverse().asDiagonal();
  const Eigen::VectorXd sigma = result.covariance.diagonal().cwiseSqrt();
  result.correlation =
      sigma.cwiseInverse().asDiagonal() * result.covariance * sigma.cwiseInverse().asDiagonal();
  const auto& names = model.parameter_names();
  for (Eigen::Index k = 0; k < np; ++k)
    result.parameters.push_back({names[static_cast<std::size_t>(k)], p[k], sigma[k]});
  for (std::size_t j = 0; j < model.output_names().size(); ++j) {
    double vv = 0.0, zz = 0.0;
    for (std::size_t i = 0; i < sp.z.size(); ++i) {
      vv += e.residuals[i].col(static_cast<Eigen::Index>(j)).squaredNorm();
      zz += sp.z[i].col(static_cast<Eigen::Index>(j)).squaredNorm();
    }
    result.outputs.push_back({model.output_names()[j],
                              s(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)).real(),
                              1.0 - vv / zz});
  }
  return result;
}

FdoeResult fdoe(const FrequencyDomainModel& model,
                const std::vector<flight_data::Maneuver>& maneuvers, const FdOptions& options,
                const Eigen::VectorXd& fallback_start) {
  std::vector<FdRecord> records;
  for (const auto& m : maneuvers) records.push_back(model.prepare(m));
  bool coefficients = true;
  for (const auto& m : maneuvers)
    for (const auto& e : model.equations()) coefficients = coefficients && m.has(e.channel);
  const Eigen::VectorXd start =
      coefficients ? fdls_start(model, fdls(model, maneuvers, options))
                   : (fallback_start.size() ? fallback_start : model.typical_start());
  return fdoe(model, transform_records(records, options), start, options);
}

}  // namespace tailsim::estimation

#pragma once
/// Internal (included by the model .cpp files only): Ceres cost functions of one maneuver
/// from a model's scalar-templated simulation. Dynamics provides kShared, kLocal, kOutputs,
/// `template <class T> using State` (the integrated states), `initial_state(const T* local)`
/// and `template <class T, class Sink> static void simulate(const OeRecord&, const T* shared,
/// const T* local, State<T>& x, Eigen::Index begin, Eigen::Index end, Sink&& sink)` calling
/// sink(k, y_k) with the kOutputs outputs of samples begin .. end − 1 in turn and advancing
/// x from sample begin to sample end.
///
/// Memory, for long records (1M samples × 5 outputs × 22 parameters: 0.9 GB per Jacobian):
/// the automatic cost function runs the simulation once in ceres::Jet<double, kShared +
/// kLocal> and writes each sample's weighted residuals and Jacobian rows straight into
/// Ceres' arrays (ceres::AutoDiffCostFunction would first fill an array of N·outputs jets,
/// 1 GB more). And since Ceres keeps, per evaluation thread, a zeroed scratch the size of a
/// residual block's Jacobian, a record longer than kBlockDerivatives allows is split into
/// several residual blocks of consecutive samples (cost_functions()): each block starts from
/// the state where the previous one ended, recorded at the current parameter point (in
/// double and in jets) by ChunkStarts, so the blocks together integrate the record once.
/// The values are the same to the bit as one pass over the record (the same arithmetic,
/// oe_residuals.h). The numeric variant uses central differences over the whole record (for
/// the Jacobian check only).

#include <ceres/cost_function.h>
#include <ceres/jet.h>
#include <ceres/numeric_diff_cost_function.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <type_traits>
#include <vector>

#include "estimation/oe_residuals.h"
#include "estimation/output_error_model.h"

namespace tailsim::estimation::detail {

/// Jacobian doubles (rows × parameters) per residual block at most: 16 MiB.
constexpr Eigen::Index kBlockDerivatives = Eigen::Index{1} << 21;

template <class Dynamics>
using OeJet = ceres::Jet<double, Dynamics::kShared + Dynamics::kLocal>;

/// Seeds jets on both blocks (shared first).
template <class Dynamics>
struct SeededParameters {
  std::array<OeJet<Dynamics>, Dynamics::kShared> shared;
  std::array<OeJet<Dynamics>, Dynamics::kLocal> local;

  SeededParameters(const double* s, const double* l) {
    for (int i = 0; i < Dynamics::kShared; ++i) shared[i] = OeJet<Dynamics>(s[i], i);
    for (int i = 0; i < Dynamics::kLocal; ++i)
      local[i] = OeJet<Dynamics>(l[i], Dynamics::kShared + i);
  }
};

/// A record cut into chunks of consecutive samples, and the state at each chunk's first
/// sample at the parameter point last asked for (one point in double, one in jets), shared
/// by the chunks' cost functions. Thread-safe: Ceres evaluates the chunks in any order, on
/// several threads; a chunk whose start is not known yet integrates from the nearest known
/// earlier one (in order, as on one thread, it is always known).
template <class Dynamics>
class ChunkStarts {
 public:
  ChunkStarts(Eigen::Index samples, Eigen::Index chunk_samples)
      : samples_(samples),
        chunk_(std::max<Eigen::Index>(chunk_samples, 1)),
        chunks_(std::max(1, static_cast<int>((samples + chunk_ - 1) / chunk_))) {}

  int chunks() const { return chunks_; }
  Eigen::Index begin(int c) const { return c * chunk_; }
  Eigen::Index end(int c) const { return std::min(samples_, (c + 1) * chunk_); }

  /// The state at chunk c's first sample at the point (shared, local), whose values in T
  /// (double, or jets seeded as the caller's) are s and l.
  template <class T>
  typename Dynamics::template State<T> start(const OeRecord& record, int c, const double* shared,
                                             const double* local, const T* s, const T* l) {
    auto x = Dynamics::initial_state(l);
    int from = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      Known<T>& k = known<T>();
      if (!k.at(shared, local)) k.reset(shared, local, chunks_);
      for (from = c; from > 0 && !k.start[static_cast<std::size_t>(from)]; --from) {}
      if (from > 0) x = *k.start[static_cast<std::size_t>(from)];
    }
    for (; from < c; ++from) {
      Dynamics::simulate(record, s, l, x, begin(from), end(from), [](Eigen::Index, const T*) {});
      finish(from, shared, local, x);
    }
    return x;
  }

  /// Records x, the state after chunk c, as chunk c + 1's start at the point (shared, local).
  template <class T>
  void finish(int c, const double* shared, const double* local,
              const typename Dynamics::template State<T>& x) {
    if (c + 1 >= chunks_) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    Known<T>& k = known<T>();
    if (k.at(shared, local)) k.start[static_cast<std::size_t>(c + 1)] = x;
  }

 private:
  template <class T>
  struct Known {
    std::array<double, Dynamics::kShared + Dynamics::kLocal> point{};
    bool valid = false;
    std::vector<std::optional<typename Dynamics::template State<T>>> start;

    bool at(const double* shared, const double* local) const {
      return valid && std::memcmp(point.data(), shared, sizeof(double) * Dynamics::kShared) == 0 &&
             std::memcmp(point.data() + Dynamics::kShared, local,
                         sizeof(double) * Dynamics::kLocal) == 0;
    }
    void reset(const double* shared, const double* local, int chunks) {
      std::copy(shared, shared + Dynamics::kShared, point.begin());
      std::copy(local, local + Dynamics::kLocal, point.begin() + Dynamics::kShared);
      valid = true;
      start.assign(static_cast<std::size_t>(chunks), std::nullopt);
    }
  };

  template <class T>
  Known<T>& known() {
    if constexpr (std::is_same_v<T, double>) {
      return values_;
    } else {
      return jets_;
    }
  }

  Eigen::Index samples_, chunk_;
  int chunks_;
  std::mutex mutex_;
  Known<double> values_;
  Known<OeJet<Dynamics>> jets_;
};

/// Residuals (y − z)·w of one chunk's samples row-major (sample k, output j at
/// (k − begin)·kOutputs + j); Jacobians, when asked for, row-major num_residuals × block
/// size (a null block is constant: skipped). Without Jacobians it runs in double.
template <class Dynamics>
class OeCostFunction final : public ceres::CostFunction {
 public:
  OeCostFunction(const OeRecord& record, std::shared_ptr<const Eigen::VectorXd> weights,
                 std::shared_ptr<ChunkStarts<Dynamics>> starts, int chunk)
      : record_(record), weights_(std::move(weights)), starts_(std::move(starts)), chunk_(chunk) {
    const Eigen::Index samples = starts_->end(chunk) - starts_->begin(chunk);
    set_num_residuals(static_cast<int>(samples) * Dynamics::kOutputs);
    mutable_parameter_block_sizes()->push_back(Dynamics::kShared);
    mutable_parameter_block_sizes()->push_back(Dynamics::kLocal);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    constexpr int ns = Dynamics::kShared, nl = Dynamics::kLocal, ny = Dynamics::kOutputs;
    const double* shared = parameters[0];
    const double* local = parameters[1];
    const Eigen::VectorXd& w = *weights_;
    const Eigen::Index begin = starts_->begin(chunk_), end = starts_->end(chunk_);
    if (jacobians == nullptr) {
      auto x = starts_->start(record_, chunk_, shared, local, shared, local);
      Dynamics::simulate(record_, shared, local, x, begin, end,
                         [&](Eigen::Index k, const double* y) {
                           double* r = residuals + (k - begin) * ny;
                           for (int j = 0; j < ny; ++j)
                             r[j] = weighted_residual(y[j], record_.z(k, j), w[j]);
                         });
      starts_->finish(chunk_, shared, local, x);
      return true;
    }
    const SeededParameters<Dynamics> p(shared, local);
    auto x = starts_->start(record_, chunk_, shared, local, p.shared.data(), p.local.data());
    Dynamics::simulate(record_, p.shared.data(), p.local.data(), x, begin, end,
                       [&](Eigen::Index k, const OeJet<Dynamics>* y) {
                         for (int j = 0; j < ny; ++j) {
                           const OeJet<Dynamics> r = weighted_residual(y[j], record_.z(k, j), w[j]);
                           const Eigen::Index row = (k - begin) * ny + j;
                           residuals[row] = r.a;
                           if (jacobians[0] != nullptr)
                             for (int c = 0; c < ns; ++c) jacobians[0][row * ns + c] = r.v[c];
                           if (jacobians[1] != nullptr)
                             for (int c = 0; c < nl; ++c) jacobians[1][row * nl + c] = r.v[ns + c];
                         }
                       });
    starts_->finish(chunk_, shared, local, x);
    return true;
  }

 private:
  const OeRecord& record_;
  std::shared_ptr<const Eigen::VectorXd> weights_;
  std::shared_ptr<ChunkStarts<Dynamics>> starts_;
  int chunk_;
};

/// Runs Dynamics::simulate over the whole record in T, calling sink(k, y_k).
template <class Dynamics, class T, class Sink>
void simulate_record(const OeRecord& record, const T* shared, const T* local, Sink&& sink) {
  auto x = Dynamics::initial_state(local);
  Dynamics::simulate(record, shared, local, x, 0, record.z.rows(), sink);
}

/// The double-only residual functor of the central-difference cost function.
template <class Dynamics>
struct OeResidual {
  const OeRecord* record;
  std::shared_ptr<const Eigen::VectorXd> weights;

  bool operator()(const double* shared, const double* local, double* residuals) const {
    const Eigen::VectorXd& w = *weights;
    simulate_record<Dynamics>(*record, shared, local, [&](Eigen::Index k, const double* y) {
      for (int j = 0; j < Dynamics::kOutputs; ++j)
        residuals[k * Dynamics::kOutputs + j] = weighted_residual(y[j], record->z(k, j), w[j]);
    });
    return true;
  }
};

/// The cost functions of the record's residual blocks: automatic, chunks of at most
/// kBlockDerivatives Jacobian entries (`chunked`) or the whole record in one; central
/// differences, always the whole record (a perturbed point has no recorded chunk starts).
template <class Dynamics>
std::vector<ceres::CostFunction*> make_cost_functions(
    const OeRecord& record, std::shared_ptr<const Eigen::VectorXd> weights,
    Differentiation differentiation, bool chunked) {
  const Eigen::Index n = record.z.rows();
  if (differentiation == Differentiation::numeric_central) {
    using F = OeResidual<Dynamics>;
    return {new ceres::NumericDiffCostFunction<F, ceres::CENTRAL, ceres::DYNAMIC, Dynamics::kShared,
                                               Dynamics::kLocal>(
        new F{&record, std::move(weights)}, ceres::TAKE_OWNERSHIP,
        static_cast<int>(n) * Dynamics::kOutputs)};
  }
  const Eigen::Index per_sample = Dynamics::kOutputs * (Dynamics::kShared + Dynamics::kLocal);
  const auto starts =
      std::make_shared<ChunkStarts<Dynamics>>(n, chunked ? kBlockDerivatives / per_sample : n);
  std::vector<ceres::CostFunction*> out;
  for (int c = 0; c < starts->chunks(); ++c)
    out.push_back(new OeCostFunction<Dynamics>(record, weights, starts, c));
  return out;
}

template <class Dynamics>
ceres::CostFunction* make_cost_function(const OeRecord& record,
                                        std::shared_ptr<const Eigen::VectorXd> weights,
                                        Differentiation differentiation) {
  return make_cost_functions<Dynamics>(record, std::move(weights), differentiation, false).front();
}

/// The residual Jacobian of OeCostFunction, one sample's rows (kOutputs × (kShared + kLocal),
/// row-major) at a time: OutputErrorModel::residual_jacobian of the built-in models.
template <class Dynamics>
bool stream_residual_jacobian(const OeRecord& record, const Eigen::VectorXd& weights,
                              const Eigen::VectorXd& shared, const Eigen::VectorXd& local,
                              const JacobianRows& rows) {
  constexpr int np = Dynamics::kShared + Dynamics::kLocal;
  const SeededParameters<Dynamics> p(shared.data(), local.data());
  std::array<double, Dynamics::kOutputs * np> sample;
  simulate_record<Dynamics>(
      record, p.shared.data(), p.local.data(), [&](Eigen::Index k, const OeJet<Dynamics>* y) {
        for (int j = 0; j < Dynamics::kOutputs; ++j) {
          const OeJet<Dynamics> r = weighted_residual(y[j], record.z(k, j), weights[j]);
          for (int c = 0; c < np; ++c) sample[static_cast<std::size_t>(j * np + c)] = r.v[c];
        }
        rows(k, sample.data());
      });
  return true;
}

/// Runs Dynamics::simulate in double: the N × kOutputs outputs.
template <class Dynamics>
Eigen::MatrixXd simulate_outputs(const OeRecord& record, const Eigen::VectorXd& shared,
                                 const Eigen::VectorXd& local) {
  Eigen::MatrixXd y(record.z.rows(), Dynamics::kOutputs);
  simulate_record<Dynamics>(record, shared.data(), local.data(),
                            [&](Eigen::Index k, const double* yk) {
                              for (int j = 0; j < Dynamics::kOutputs; ++j) y(k, j) = yk[j];
                            });
  return y;
}

}  // namespace tailsim::estimation::detail

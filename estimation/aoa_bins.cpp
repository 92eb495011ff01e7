#include "estimation/aoa_bins.h"

#include "core/units.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace tailsim::estimation {

std::vector<double> standard_alpha_bin_edges() {
  std::vector<double> edges;
  for (int deg = -3; deg <= 13; deg += 2) edges.push_back(units::deg_to_rad(deg));
  return edges;
}

namespace {

// Rows of one bin and its segments: contiguous runs of in-bin samples inside each record.
struct BinRows {
  std::vector<Eigen::Index> rows;
  std::vector<Eigen::Index> segments;
};

BinRows bin_rows(const Eigen::VectorXd& alpha, const std::vector<Eigen::Index>& records,
                 double lower, double upper) {
  BinRows out;
  Eigen::Index start = 0;
  for (const Eigen::Index n : records) {
    Eigen::Index run = 0;
    for (Eigen::Index i = start; i < start + n; ++i) {
      if (alpha[i] >= lower && alpha[i] < upper) {
        out.rows.push_back(i);
        ++run;
      } else if (run > 0) {
        out.segments.push_back(run);
        run = 0;
      }
    }
    if (run > 0) out.segments.push_back(run);
    start += n;
  }
  return out;
}

}  // namespace

std::vector<AlphaBin> estimate_alpha_bins(const RegressorMatrix& regressors,
                                          const Eigen::VectorXd& response,
                                          const Eigen::VectorXd& alpha,
                                          const AlphaBinOptions& options) {
  const auto& edges = options.edges;
  if (edges.size() < 2 || !std::is_sorted(edges.begin(), edges.end(), std::less_equal<>{})) {
    throw std::invalid_argument("alpha bins: need at least two strictly increasing edges");
  }
  const Eigen::Index n = response.size();
  if (regressors.columns.rows() != n || alpha.size() != n ||
      static_cast<Eigen::Index>(regressors.names.size()) != regressors.columns.cols()) {
    throw std::invalid_argument("alpha bins: regressors, response and alpha sizes differ");
  }
  const std::vector<Eigen::Index> records =
      regressors.segments.empty() ? std::vector<Eigen::Index>{n} : regressors.segments;

  std::vector<AlphaBin> bins;
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
    AlphaBin bin;
    bin.lower = edges[b];
    bin.upper = edges[b + 1];
    const auto [rows, segments] = bin_rows(alpha, records, bin.lower, bin.upper);
    bin.samples = static_cast<Eigen::Index>(rows.size());
    bin.alpha_centre = rows.empty() ? 0.5 * (bin.lower + bin.upper) : alpha(rows).mean();
    bin.alpha_low = rows.empty() ? bin.lower : alpha(rows).minCoeff();
    bin.alpha_high = rows.empty() ? bin.upper : alpha(rows).maxCoeff();
    if (bin.samples < options.min_samples) {
      bin.status = FitStatus::too_few_samples;
      bin.message = std::to_string(bin.samples) + " samples, fewer than the minimum " +
                    std::to_string(options.min_samples);
      bins.push_back(std::move(bin));
      continue;
    }
    const RegressorMatrix x{regressors.names, regressors.columns(rows, Eigen::all), segments};
    const Eigen::VectorXd z = response(rows);
    if (options.method == BinMethod::least_squares) {
      bin.fit = least_squares(x, z, options.least_squares);
      bin.status = bin.fit.status;
      bin.message = bin.fit.message;
    } else {
      auto selected = stepwise_regression(x, z, options.stepwise);
      bin.status = selected.status;
      bin.message = selected.message;
      bin.fit = std::move(selected.fit);
      bin.steps = std::move(selected.steps);
    }
    bins.push_back(std::move(bin));
  }
  return bins;
}

std::vector<BinEstimate> term_series(const std::vector<AlphaBin>& bins, const std::string& term) {
  std::vector<BinEstimate> series;
  for (const auto& bin : bins) {
    if (!bin.ok()) continue;
    for (const auto& t : bin.fit.terms) {
      if (t.name != term) continue;
      const double sigma = t.std_error_corrected > 0.0 ? t.std_error_corrected : t.std_error;
      series.push_back({bin.alpha_centre, t.value, sigma});
    }
  }
  return series;
}

}  // namespace tailsim::estimation

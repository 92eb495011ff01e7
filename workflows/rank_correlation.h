#pragma once
/// Spearman's rank correlation: Pearson's correlation of the ranks, ties given their mean
/// rank (so a two-valued outcome, e.g. stalled or not, still ranks). Nothing (std::nullopt)
/// when fewer than two values or either series is constant: no correlation is defined.
/// The sums run in index order: the same inputs give the same result bit for bit.

#include <optional>
#include <span>
#include <vector>

namespace tailsim::workflows {

/// Ranks 1..n, ties averaged.
std::vector<double> mean_ranks(std::span<const double> values);

/// std::invalid_argument when the series differ in length.
std::optional<double> rank_correlation(std::span<const double> a, std::span<const double> b);

}  // namespace tailsim::workflows

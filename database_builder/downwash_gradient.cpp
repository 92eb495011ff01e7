#include "database_builder/downwash_gradient.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace tailsim::database_builder {

GriddedTable alpha_gradient(const GriddedTable& epsilon, std::string name,
                            std::string description) {
  const std::vector<double>& x = epsilon.grid().axis(0).breakpoints;
  const std::vector<double>& eps = epsilon.values();
  const std::size_t n = x.size();
  const std::size_t stride = eps.size() / n;  // row-major: alpha is the slowest axis
  if (n < 2)
    return GriddedTable(std::move(name), "1", std::move(description), epsilon.grid().axes(),
                        std::vector<double>(eps.size(), 0.0));
  double narrowest = x[1] - x[0];
  for (std::size_t i = 1; i + 1 < n; ++i) narrowest = std::min(narrowest, x[i + 1] - x[i]);
  const double d = 1e-3 * narrowest;
  std::vector<Axis> axes = epsilon.grid().axes();
  std::vector<double> around;
  for (const double b : x) {
    around.push_back(b - d);
    around.push_back(b + d);
  }
  axes[0].breakpoints = std::move(around);
  std::vector<double> g(2 * eps.size());
  for (std::size_t k = 0; k < stride; ++k) {
    const auto slope = [&](std::size_t i) {  // of cell i; 0 outside the table
      if (i >= n - 1) return 0.0;
      return (eps[(i + 1) * stride + k] - eps[i * stride + k]) / (x[i + 1] - x[i]);
    };
    for (std::size_t i = 0; i < n; ++i) {
      g[(2 * i) * stride + k] = i == 0 ? 0.0 : slope(i - 1);  // just before x_i
      g[(2 * i + 1) * stride + k] = slope(i);                 // just after x_i
    }
  }
  return GriddedTable(std::move(name), "1", std::move(description), std::move(axes), std::move(g));
}

}  // namespace tailsim::database_builder

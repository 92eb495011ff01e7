#include "core/gridded_table.h"

#include "core/numerical_error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/input_error.h"

namespace tailsim {
namespace {

// 17 significant digits read back to the same double, so messages show exact values.
std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

InputError table_error(std::string_view table, std::string problem, std::string fix) {
  InputLocation where;
  where.channel = std::string(table);
  return InputError(std::move(where), std::move(problem), std::move(fix));
}

std::string axis_label(const Axis& axis, std::size_t i) {
  return "axis " + std::to_string(i) + " '" + axis.name + "'";
}

}  // namespace

std::string_view to_string(OutOfRange policy) {
  switch (policy) {
    case OutOfRange::clamp: return "clamp";
    case OutOfRange::extrapolate: return "extrapolate";
    case OutOfRange::error: return "error";
  }
  throw std::invalid_argument("to_string: not an OutOfRange value");
}

std::optional<OutOfRange> parse_out_of_range(std::string_view text) {
  for (const OutOfRange p : {OutOfRange::clamp, OutOfRange::extrapolate, OutOfRange::error})
    if (text == to_string(p)) return p;
  return std::nullopt;
}

TableGrid::TableGrid(std::vector<Axis> axes) : axes_(std::move(axes)) {
  const std::string fix = "correct the table's axes";
  if (axes_.empty() || axes_.size() > max_rank)
    throw table_error("",
                      "a table needs 1 to " + std::to_string(max_rank) + " axes, got " +
                          std::to_string(axes_.size()),
                      fix);
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const Axis& axis = axes_[i];
    const std::vector<double>& b = axis.breakpoints;
    if (axis.name.empty()) throw table_error("", axis_label(axis, i) + " has no name", fix);
    if (!names.insert(axis.name).second)
      throw table_error("", axis_label(axis, i) + " repeats an axis name", fix);
    if (b.empty()) throw table_error("", axis_label(axis, i) + " has no breakpoints", fix);
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (!std::isfinite(b[k]))
        throw table_error(
            "", axis_label(axis, i) + ": breakpoint " + std::to_string(k) + " is " + number(b[k]),
            fix);
      if (k > 0 && !(b[k - 1] < b[k]))
        throw table_error("",
                          axis_label(axis, i) +
                              ": breakpoints must increase strictly, "
                              "but breakpoint " +
                              std::to_string(k) + " = " + number(b[k]) + " follows " +
                              number(b[k - 1]),
                          fix);
    }
  }
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const std::vector<double>& b = axes_[i].breakpoints;
    if (b.size() < 3) continue;
    const std::size_t cells = b.size() - 1;
    double narrowest = b[1] - b[0];
    for (std::size_t k = 2; k < b.size(); ++k) narrowest = std::min(narrowest, b[k] - b[k - 1]);
    const double span = b.back() - b.front();
    const double wanted = std::ceil(span / narrowest);  // inf or NaN for extreme axes: capped
    const std::size_t buckets = !(wanted < static_cast<double>(4 * cells))
                                    ? 4 * cells
                                    : std::max(cells, static_cast<std::size_t>(wanted));
    CellGuide& g = guides_[i];
    g.per_bucket = static_cast<double>(buckets) / span;
    g.first = guide_cells_.size();
    g.buckets = buckets;
    std::size_t cell = 0;
    for (std::size_t k = 0; k < buckets; ++k) {
      const double edge =
          b.front() + span * (static_cast<double>(k) / static_cast<double>(buckets));
      while (cell + 1 < cells && b[cell + 1] <= edge) ++cell;
      guide_cells_.push_back(static_cast<std::uint32_t>(cell));
    }
    guide_cells_.push_back(static_cast<std::uint32_t>(cells - 1));
  }
  size_ = 1;
  for (std::size_t i = axes_.size(); i-- > 0;) {
    strides_[i] = size_;
    size_ *= axes_[i].breakpoints.size();
  }
}

std::vector<std::size_t> TableGrid::shape() const {
  std::vector<std::size_t> s;
  for (const Axis& a : axes_) s.push_back(a.breakpoints.size());
  return s;
}

void detail::throw_bad_query(const TableGrid& grid, std::size_t axis, double x,
                             std::string_view table) {
  const Axis& a = grid.axis(axis);
  const std::string range =
      "[" + number(a.breakpoints.front()) + ", " + number(a.breakpoints.back()) + "] " + a.unit;
  const std::string subject = "table '" + std::string(table) + "'";
  if (!std::isfinite(x))
    throw NumericalError(
        NumericalFailure::non_finite, subject,
        axis_label(a, axis) + " queried at " + number(x) + " (table range " + range + ")",
        "check the input that feeds this table for missing or invalid data");
  throw NumericalError(NumericalFailure::left_table_range, subject,
                       axis_label(a, axis) + " = " + number(x) + " " + a.unit +
                           " is outside the table range " + range,
                       "extend the table, or set this axis's out_of_range to clamp or "
                       "extrapolate if that is physically justified");
}

GriddedTable::GriddedTable(std::string name, std::string unit, std::string description,
                           std::vector<Axis> axes, std::vector<double> values)
    : name_(std::move(name)),
      unit_(std::move(unit)),
      description_(std::move(description)),
      grid_([&] {
        try {
          return TableGrid(std::move(axes));
        } catch (const InputError& e) {
          throw table_error(name_, e.problem(), e.fix());
        }
      }()),
      values_(std::move(values)) {
  if (values_.size() != grid_.size())
    throw table_error(name_,
                      "the grid holds " + std::to_string(grid_.size()) + " values but " +
                          std::to_string(values_.size()) + " were given",
                      "give one value per grid point, row-major");
  for (std::size_t k = 0; k < values_.size(); ++k)
    if (!std::isfinite(values_[k]))
      throw table_error(name_,
                        "value " + std::to_string(k) + " (row-major) is " + number(values_[k]),
                        "give finite values only");
}

}  // namespace tailsim

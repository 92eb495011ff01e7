#include "simulator/aero_adjustments.h"

#include <array>

namespace tailsim::simulator {
namespace {

constexpr std::array<std::string_view, kAdjustedTableCount> kNames{
    "CX_wb",   "CZ_wb", "Cm_wb",   "CZq_wb", "Cmq_wb", "CL_t",    "CD_t", "Cm_t",
    "CY_beta", "CY_p",  "CY_r",    "CY_da",  "CY_dr",  "Cl_beta", "Cl_p", "Cl_r",
    "Cl_da",   "Cl_dr", "Cn_beta", "Cn_p",   "Cn_r",   "Cn_da",   "Cn_dr"};

}  // namespace

std::string_view adjusted_table_name(AdjustedTable table) {
  return kNames[static_cast<std::size_t>(table)];
}

bool lateral_table(AdjustedTable table) {
  switch (table) {
    case AdjustedTable::cx_wb:
    case AdjustedTable::cz_wb:
    case AdjustedTable::cm_wb:
    case AdjustedTable::czq_wb:
    case AdjustedTable::cmq_wb:
    case AdjustedTable::cl_t:
    case AdjustedTable::cd_t:
    case AdjustedTable::cm_t: return false;
    default: return true;
  }
}

std::optional<AdjustedTable> parse_adjusted_table(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<AdjustedTable>(i);
  return std::nullopt;
}

}  // namespace tailsim::simulator

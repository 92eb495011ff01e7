#include "workflows/tuning_parameters.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

#include "core/elevator_increment.h"
#include "core/input_error.h"
#include "core/units.h"

namespace tailsim::workflows {
namespace {

using simulator::AdjustedTable;

template <class WB, class Tail, class Lat>
auto* table_in(WB& wb, Tail& tail, Lat& lat, AdjustedTable t) {
  switch (t) {
    case AdjustedTable::cx_wb: return &wb.cx;
    case AdjustedTable::cz_wb: return &wb.cz;
    case AdjustedTable::cm_wb: return &wb.cm;
    case AdjustedTable::czq_wb: return &wb.cz_q;
    case AdjustedTable::cmq_wb: return &wb.cm_q;
    case AdjustedTable::cl_t: return &tail.lift;
    case AdjustedTable::cd_t: return &tail.drag;
    case AdjustedTable::cm_t: return &tail.pitching_moment;
    case AdjustedTable::cy_beta: return &lat.cy_beta;
    case AdjustedTable::cy_p: return &lat.cy_p;
    case AdjustedTable::cy_r: return &lat.cy_r;
    case AdjustedTable::cy_aileron: return &lat.cy_aileron;
    case AdjustedTable::cy_rudder: return &lat.cy_rudder;
    case AdjustedTable::cl_beta: return &lat.cl_beta;
    case AdjustedTable::cl_p: return &lat.cl_p;
    case AdjustedTable::cl_r: return &lat.cl_r;
    case AdjustedTable::cl_aileron: return &lat.cl_aileron;
    case AdjustedTable::cl_rudder: return &lat.cl_rudder;
    case AdjustedTable::cn_beta: return &lat.cn_beta;
    case AdjustedTable::cn_p: return &lat.cn_p;
    case AdjustedTable::cn_r: return &lat.cn_r;
    case AdjustedTable::cn_aileron: return &lat.cn_aileron;
    case AdjustedTable::cn_rudder: return &lat.cn_rudder;
  }
  return &wb.cz;
}

InputError bad(const std::string& what, const std::string& fix) {
  return InputError(InputLocation{.channel = "--params"}, what, fix);
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

}  // namespace

const GriddedTable& adjusted_table(const AeroDatabase& db, AdjustedTable table, IceState ice) {
  return *table_in(db.wing_body(), db.tail(ice), db.lateral(), table);
}

std::vector<TuningParameter> parse_tuning_parameters(const AeroDatabase& db,
                                                     const std::string& list, IceState ice) {
  std::vector<TuningParameter> out;
  std::stringstream s(list);
  for (std::string item; std::getline(s, item, ',');) {
    item = trim(item);
    if (item.empty()) continue;
    const auto at = item.find('@');
    const std::string table_name = item.substr(0, at);
    const auto table = simulator::parse_adjusted_table(table_name);
    if (!table)
      throw bad(fmt::format("'{}' is not a table a tuning can adjust", table_name),
                "use a table name of the database: CX_wb CZ_wb Cm_wb CZq_wb Cmq_wb CL_t CD_t "
                "Cm_t CY_beta ... Cn_dr (docs/output-error.md)");
    for (const TuningParameter& p : out)
      if (p.name == item) throw bad(fmt::format("'{}' is given twice", item), "name it once");
    TuningParameter p{item, {.table = *table}, 1.0};
    const std::string suffix = at == std::string::npos ? std::string() : item.substr(at + 1);
    if (suffix == "up" || suffix == "down") {
      using simulator::AdjustedTable;
      if (*table != AdjustedTable::cl_t && *table != AdjustedTable::cd_t &&
          *table != AdjustedTable::cm_t)
        throw bad(fmt::format("'{}': only the tail tables CL_t CD_t Cm_t have an elevator", item),
                  "write CL_t@up or CL_t@down");
      if (!has_zero_elevator(adjusted_table(db, *table, ice)))
        throw bad(fmt::format("'{}': {} has no breakpoint at zero elevator", item, table_name),
                  "tune a scale factor of this table instead");
      p.term.kind = simulator::AdjustmentKind::elevator;
      p.term.side =
          suffix == "up" ? ElevatorSide::trailing_edge_up : ElevatorSide::trailing_edge_down;
    } else if (at != std::string::npos) {
      const std::string deg_text = item.substr(at + 1);
      char* end = nullptr;
      const double deg = std::strtod(deg_text.c_str(), &end);
      if (deg_text.empty() || end != deg_text.c_str() + deg_text.size() || !std::isfinite(deg))
        throw bad(fmt::format("'{}': '{}' is not a breakpoint in degrees", item, deg_text),
                  "write TABLE@DEG, e.g. CZ_wb@4, or CL_t@up / CL_t@down");
      const Axis& axis = adjusted_table(db, *table, ice).grid().axis(0);
      if (axis.out_of_range == OutOfRange::extrapolate)
        throw bad(fmt::format("'{}': the first axis of {} extrapolates", item, table_name),
                  "tune a scale factor of this table instead");
      const std::vector<double>& b = axis.breakpoints;
      std::size_t i = 0;
      while (i < b.size() && std::abs(units::rad_to_deg(b[i]) - deg) > 1e-6) ++i;
      if (i == b.size()) {
        std::string have;
        for (double x : b)
          have += fmt::format("{}{:g}", have.empty() ? "" : " ", units::rad_to_deg(x));
        throw bad(fmt::format("'{}': {} deg is not a breakpoint of {} ({})", item, deg, table_name,
                              axis.name),
                  fmt::format("use one of: {}", have));
      }
      p.term.kind = simulator::AdjustmentKind::increment;
      p.term.centre = b[i];
      p.term.lower = i > 0 ? b[i - 1] : b[i];
      p.term.upper = i + 1 < b.size() ? b[i + 1] : b[i];
      p.start = 0.0;
    }
    out.push_back(std::move(p));
  }
  if (out.empty()) throw bad("no parameters to tune", "give --params, e.g. Cmq_wb,CL_t,CZ_wb@4");
  return out;
}

AeroDatabase tuned_database(const AeroDatabase& db, const std::vector<TuningParameter>& parameters,
                            const std::vector<double>& values, IceState ice) {
  WingBodyTables wb = db.wing_body();
  TailTables clean = db.tail(IceState::clean), iced = db.tail(IceState::iced);
  LateralTables lat = db.lateral();
  TailTables& tail = ice == IceState::clean ? clean : iced;
  // An elevator term commutes with a scale factor and with an increment (constant along
  // the elevator axis), so the list's order is the build-up's for it.
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const simulator::AdjustmentTerm& term = parameters[k].term;
    GriddedTable* t = table_in(wb, tail, lat, term.table);
    if (term.kind == simulator::AdjustmentKind::elevator) {
      *t = scaled_elevator_increment(*t, term.side, values[k]);
      continue;
    }
    std::vector<double> v = t->values();
    if (term.kind == simulator::AdjustmentKind::scale) {
      for (double& x : v) x *= values[k];
    } else {
      const std::vector<double>& b = t->grid().axis(0).breakpoints;
      std::size_t i = 0;
      while (b[i] != term.centre) ++i;  // parse_tuning_parameters took centre from b
      const std::size_t stride = t->grid().stride(0), n0 = b.size();
      for (std::size_t j = 0; j < v.size(); ++j)
        if ((j / stride) % n0 == i) v[j] += values[k];
    }
    *t = GriddedTable(t->name(), t->unit(), t->description(), t->grid().axes(), std::move(v));
  }
  DatabaseIdentity id = db.identity();
  id.kind = DatabaseKind::candidate;
  id.description = fmt::format("{} (output-error tuned; /provenance lists the changes)",
                               db.identity().description);
  // Tuned on the data the tables were estimated from: the envelope stays theirs.
  return AeroDatabase(id, db.wing(), db.tail_geometry(), wb, clean, iced, db.downwash(), lat,
                      db.envelope(), db.mass_properties());
}

}  // namespace tailsim::workflows

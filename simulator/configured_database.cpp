#include "simulator/configured_database.h"

#include <utility>

#include "core/table_slice.h"

namespace tailsim::simulator {

AeroDatabase configured_database(const AeroDatabase& db, double flap,
                                 std::optional<double> thrust_coefficient) {
  // CT before flap: CT follows flap in every table, so once CT is held the flap is the
  // innermost moving axis and its slice is exact wherever it falls.
  const auto held = [&](const GriddedTable& table) {
    std::optional<GriddedTable> by_ct;
    if (thrust_coefficient) by_ct = exact_slice(table, "thrust_coefficient", *thrust_coefficient);
    std::optional<GriddedTable> by_flap = exact_slice(by_ct ? *by_ct : table, "flap", flap);
    if (by_flap) return std::move(*by_flap);
    return by_ct ? std::move(*by_ct) : table;
  };
  const WingBodyTables& wb = db.wing_body();
  const auto tail = [&](IceState ice) {
    const TailTables& t = db.tail(ice);
    return TailTables{held(t.lift), held(t.drag), held(t.pitching_moment), held(t.hinge_moment),
                      held(t.eta)};
  };
  const DownwashTables& dw = db.downwash();
  const LateralTables& l = db.lateral();
  return AeroDatabase(
      db.identity(), db.wing(), db.tail_geometry(),
      WingBodyTables{held(wb.cx), held(wb.cz), held(wb.cm), held(wb.cz_q), held(wb.cm_q),
                     held(wb.cm0_trim_bias)},
      tail(IceState::clean), tail(IceState::iced),
      DownwashTables{held(dw.epsilon), held(dw.depsilon_dalpha)},
      LateralTables{held(l.cy_beta), held(l.cy_p), held(l.cy_r), held(l.cy_aileron),
                    held(l.cy_rudder), held(l.cl_beta), held(l.cl_p), held(l.cl_r),
                    held(l.cl_aileron), held(l.cl_rudder), held(l.cn_beta), held(l.cn_p),
                    held(l.cn_r), held(l.cn_aileron), held(l.cn_rudder)},
      DatabaseEnvelope{}, db.mass_properties());
}

}  // namespace tailsim::simulator

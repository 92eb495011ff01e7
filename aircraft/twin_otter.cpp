#include "aircraft/twin_otter.h"

#include "core/units.h"

namespace tailsim::aircraft {

using units::kDegree;
using units::kFoot;

AircraftDefinition twin_otter() {
  AircraftDefinition a;
  a.name = "dhc6-twin-otter";
  a.description = "DHC-6 Twin Otter (NASA Glenn icing research aircraft, Hiltner 1998)";
  a.source =
      "Hiltner 1998 Table 3.1 (geometry, loadings), §5.4 (elevator circuit, pilot model), "
      "Appendix D (tail 3-D constants), Appendix E (downwash, propellers); elevator 30 % of "
      "the tail's area and chord (assumed)";
  const double ft2 = kFoot * kFoot;
  a.wing = WingGeometry{420.0 * ft2, 65.0 * kFoot, 6.5 * kFoot, std::nullopt};
  a.tail = ::tailsim::TailGeometry{.area = 97.95 * ft2,
                                   .span = 20.67 * kFoot,
                                   .chord = 4.75 * kFoot,
                                   .arm = 20.37 * kFoot,
                                   .incidence = 0.0 * kDegree,
                                   .elevator_area = 29.385 * ft2,
                                   .elevator_chord = 1.425 * kFoot,
                                   .downwash_lag_length = 20.37 * kFoot};
  for (database_builder::Tail3dOptions* t : {&a.tail_clean, &a.tail_iced}) {
    t->geometry.area = a.tail.area;
    t->geometry.span = a.tail.span;
    t->geometry.mean_chord = a.tail.chord;
    t->geometry.aspect_ratio = a.tail.span * a.tail.span / a.tail.area;
  }
  a.tail_clean.deflections = database_builder::appendix_d_baseline();
  a.tail_iced.deflections = database_builder::appendix_d_lewice();
  a.downwash = database_builder::DownwashGeometry{};
  a.downwash_power = database_builder::PowerEffect{};
  a.propulsion = Propulsion{.thrust_through_cg = true};
  a.body_normal_force_slope = 0.396 + 0.10;
  a.loadings = simulator::LoadingTable{
      {{9943.0, 26189.0, 33459.0, 47918.0, 1490.0}, {10957.0, 26659.0, 34649.0, 51648.0, 1560.0}}};
  a.analysis_weight_lb = 10000.0;
  a.mass_source =
      "seed Table 3.1 at 10,000 lb (inertias linear in weight between its 9,943 and 10,957 lb "
      "entries); no c.g. given";
  a.circuit = simulator::ElevatorCircuitParams{};
  a.pilot = simulator::PilotModelParams{};
  return a;
}

}  // namespace tailsim::aircraft

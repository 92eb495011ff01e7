#include "synthetic/reference_twin_otter.h"

#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "aircraft/twin_otter.h"
#include "core/units.h"
#include "database_builder/tail_tables_from_sections.h"
#include "synthetic/linear_reference_totals.h"
#include "synthetic/section_data.h"

namespace tailsim::synthetic {

using namespace database_builder;

namespace {

using units::kDegree;
using units::kFoot;

Estimate est(double v) { return {v, 0.0}; }

// Appendix D per deflection (-26.6, -20, -10, 0, 10, 14.2 deg): section chdelta (1/deg) and
// the scan's third hinge column, which the synthetic section data reads as Ch at alpha = 0
// (reference-facts §3).
struct HingeColumns {
  std::array<double, 6> ch_delta, column3;
};
constexpr std::array<double, 6> kAppendixDDeflections{-26.6, -20.0, -10.0, 0.0, 10.0, 14.2};
constexpr HingeColumns kBaselineHinge{{-0.00442, -0.00476, -0.00089, -0.00656, -0.00408, -0.00127},
                                      {0.0531, 0.0449, 0.0529, 0.0097, 0.0613, 0.0659}};
constexpr HingeColumns kLewiceHinge{{-0.00427, -0.00462, -0.00292, -0.00442, -0.00392, -0.00285},
                                    {0.0473, 0.0427, 0.0517, 0.0161, 0.0518, 0.0643}};

// Read as Ch at alpha = 0, the third column is not monotonic in the deflection (0.0097 at
// 0 deg, 0.0613 at +10 deg): dCh/d delta > 0 above about -2 deg, against Appendix D's own
// chdelta (negative at every deflection), and a reversible elevator with that table is
// statically unstable (it runs to a stop under any trailing-edge-down stick force). So the
// reference keeps the column's value at delta = 0 and re-bases every other deflection on
// chdelta: Ch(0, delta_j) = column3(0) + the trapezoid integral of chdelta from 0 to
// delta_j. Each deflection's whole section Ch curve is shifted by the same amount, so its
// alpha shape (slope, break, ice rise) is the synthetic data's.
SectionTables with_restoring_hinge(SectionTables s, const HingeColumns& h) {
  std::array<double, 6> target{};
  target[3] = h.column3[3];
  for (std::size_t j = 4; j < 6; ++j)
    target[j] = target[j - 1] + 0.5 * (h.ch_delta[j] + h.ch_delta[j - 1]) *
                                    (kAppendixDDeflections[j] - kAppendixDDeflections[j - 1]);
  for (std::size_t j = 3; j-- > 0;)
    target[j] = target[j + 1] - 0.5 * (h.ch_delta[j] + h.ch_delta[j + 1]) *
                                    (kAppendixDDeflections[j + 1] - kAppendixDDeflections[j]);
  const std::vector<Axis>& axes = s.ch.grid().axes();
  const std::size_t e = axes[0].name == "elevator" ? 0 : 1;
  const std::vector<double>& de = axes[e].breakpoints;
  const std::vector<std::size_t> shape = s.ch.grid().shape();
  std::vector<double> v = s.ch.values();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t j = e == 1 ? i % shape[1] : i / shape[1];
    for (std::size_t k = 0; k < 6; ++k)
      if (std::abs(de[j] - kAppendixDDeflections[k] * kDegree) < 1e-6)
        v[i] += target[k] - h.column3[k];
  }
  s.ch = GriddedTable(s.ch.name(), s.ch.unit(), s.ch.description(), axes, std::move(v));
  return s;
}

}  // namespace

EstimatedTotals reference_twin_otter_totals() {
  // UIUC Smart Icing Systems clean derivatives (reference-facts §8), per rad.
  return linear_reference_totals(
      {.source = "reference Twin Otter totals (UIUC derivatives; synthetic/reference_twin_otter.h)",
       .cx0 = -0.0488,
       .cxa = 0.223,
       .cxa2 = 1.659,
       .cz0 = -0.360,
       .cza = -5.660,
       .czq = -19.97,
       .czde = -0.608,
       .cm0 = 0.040,
       .cma = -1.310,
       .cmq = -34.2,
       .cmde = -1.740,
       .lateral = {est(-0.6), est(-0.2), est(0.4), est(0.0), est(0.15), est(-0.08), est(-0.5),
                   est(0.06), est(-0.15), est(0.015), est(0.1), est(-0.06), est(-0.18), est(-0.001),
                   est(-0.125)},
       .flaps_deg = {0.0, 10.0},
       .thrust_coefficients = {0.0, 0.07, 0.14},
       .flap_cx = -0.012,
       .flap_cz = -0.30,
       .flap_cm = -0.06,
       .thrust_cz = -0.2});
}

namespace {
// The runs the reference tail is made from, named as what they are.
SectionCoverage synthetic_runs(const windtunnel_data::SectionDataSet& sections, const char* ice,
                               double speed) {
  SectionCoverage c = section_coverage(sections, ice, speed);
  c.source = "reference model: SYNTHETIC OSU-like section data (synthetic/section_data.h), " +
             c.source.substr(c.source.find('\''));
  return c;
}

// The analyses' 10,000 lb (aircraft/twin_otter.h); the seed gives no c.g. position.
AircraftMassProperties reference_mass_properties() {
  const simulator::MassProperties<double> m = aircraft::twin_otter().analysis_mass();
  return {m.mass,
          m.ixx,
          m.iyy,
          m.izz,
          m.ixz,
          std::nullopt,
          "seed Table 3.1 at 10,000 lb (inertias linear in weight between its 9,943 and 10,957 lb "
          "entries); no c.g. given"};
}

}  // namespace

BuildInputs reference_twin_otter_inputs() {
  DatabaseIdentity identity{
      "reference-twin-otter",
      "Reference DHC-6 Twin Otter: UIUC totals, synthetic OSU-like tail clean and iced, "
      "DATCOM downwash, extended to +-20 deg alpha",
      DatabaseKind::reference,
      "REFERENCE MODEL - NOT FLIGHT-TEST TRUTH. Totals: UIUC Smart Icing Systems derivatives "
      "(reference-facts §8) with assumed flap, power and CLmax increments; geometry: Hiltner "
      "1998 Table 3.1 and Appendix E; tail: SYNTHETIC OSU-like section data (Baseline clean, "
      "LEWICE iced, 100 kt) turned 3-D per seed Appendix D; downwash: DATCOM 4.4.1 per seed "
      "Appendix E; assumptions in docs/database-build.md"};
  const WingGeometry wing{420.0 * kFoot * kFoot, 65.0 * kFoot, 6.5 * kFoot, std::nullopt};
  const double tail_area = 97.95 * kFoot * kFoot, tail_chord = 4.75 * kFoot;
  const double arm = 20.37 * kFoot;
  const ::tailsim::TailGeometry tail{.area = tail_area,
                                     .span = 20.67 * kFoot,
                                     .chord = tail_chord,
                                     .arm = arm,
                                     .incidence = 0.0,
                                     .elevator_area = 0.3 * tail_area,
                                     .elevator_chord = 0.3 * tail_chord,
                                     .downwash_lag_length = arm};
  const windtunnel_data::SectionDataSet sections =
      synthetic::synthetic_osu_twin_otter({.seed = 1998, .noise = false});
  const double speed = 100.0 * units::kKnot;
  Tail3dOptions clean, iced;
  clean.deflections = appendix_d_baseline();
  // Appendix D fairs the Baseline -26.6 deg column from 8 deg up to a positive stall, but the
  // synthetic column's positive-alpha peak (Cl -0.92 near 9 deg) becomes a 3-D stall at
  // 6.1 deg by DATCOM's formula: the fairing starts at the end of the linear range (4 deg).
  for (DeflectionConstants& d : clean.deflections)
    if (std::abs(d.elevator + 26.6 * kDegree) < 1e-9) d.alpha_fairing_max = 4.0 * kDegree;
  iced.deflections = appendix_d_lewice();
  BuildOptions options;
  options.flaps = {{0.0, 1.60, 0.0},
                   {10.0 * kDegree, 1.95, 0.0},
                   {20.0 * kDegree, 2.20, 0.010},
                   {30.0 * kDegree, 2.45, 0.020},
                   {40.0 * kDegree, 2.60, 0.030}};
  return BuildInputs{
      std::move(identity),
      wing,
      tail,
      reference_twin_otter_totals(),
      with_restoring_hinge(section_tables(sections, "baseline", speed), kBaselineHinge),
      with_restoring_hinge(section_tables(sections, "LEWICE", speed), kLewiceHinge),
      std::move(clean),
      std::move(iced),
      DownwashGeometry{},
      PowerEffect{},
      std::move(options),
      DataCoverage{{},
                   synthetic_runs(sections, "baseline", speed),
                   synthetic_runs(sections, "LEWICE", speed)},
      reference_mass_properties()};
}

AeroDatabase reference_twin_otter() {
  return build_database(reference_twin_otter_inputs()).database;
}

}  // namespace tailsim::synthetic

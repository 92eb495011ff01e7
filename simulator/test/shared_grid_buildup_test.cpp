// The build-up with one located query per shared grid (core/shared_grid_query.h) against
// the plain per-table build-up it replaced (reference_buildup below, the equations of
// simulator/aero_buildup.h before the change, every table looked up on its own): every
// output must be equal bit for bit, value and Jet derivatives, on databases whose tables
// share grids (the fast path) and whose grids differ (the per-table fallback).

#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "simulator/aero_buildup.h"
#include "simulator/aero_buildup_jets.h"
#include "simulator/linear_database.h"

using namespace tailsim;
using namespace tailsim::simulator;

namespace {

template <class T>
AeroBuildup<T> reference_buildup(const AeroDatabase& db, const FlightCondition<T>& f,
                                 const ControlSurfaces<T>& c, const AeroConfiguration<T>& k,
                                 const T& epsilon_lagged) {
  using std::cos;
  using std::sin;
  const WingGeometry& w = db.wing();
  const TailGeometry& g = db.tail_geometry();
  const T flap(k.flap);
  const T& ct = k.thrust_coefficient;
  const T& alpha = f.alpha;
  const T qs = f.dynamic_pressure * w.area;
  const T half_over_v = 0.5 / f.airspeed;
  const T qhat = f.q * w.chord * half_over_v;
  const T phat = f.p * w.span * half_over_v;
  const T rhat = f.r * w.span * half_over_v;
  const WingBodyTables& wb = db.wing_body();
  const T cx = wb.cx(alpha, flap, ct);
  const T cz = wb.cz(alpha, flap, ct) + wb.cz_q(alpha, flap) * qhat;
  const T cm = wb.cm(alpha, flap, ct) + wb.cm_q(alpha, flap) * qhat;
  AeroBuildup<T> out;
  out.epsilon = db.downwash().epsilon(alpha, flap, ct, f.airspeed);
  out.depsilon_dalpha = db.downwash().depsilon_dalpha(alpha, flap, ct, f.airspeed);
  const TailTables& tail = db.tail(k.ice);
  const T flow = alpha - epsilon_lagged + f.q * g.arm / f.airspeed;
  out.alpha_tail = flow + g.incidence;
  out.eta_t = tail.eta(flap, ct);
  const T qt = out.eta_t * f.dynamic_pressure;
  out.lift_coefficient_tail = tail.lift(out.alpha_tail, c.elevator);
  const T lift = qt * g.area * out.lift_coefficient_tail;
  const T drag = qt * g.area * tail.drag(out.alpha_tail, c.elevator);
  const T sf = sin(flow), cf = cos(flow);
  const T x_tail = lift * sf - drag * cf;
  const T z_tail = -lift * cf - drag * sf;
  const T m_tail =
      g.arm * z_tail + qt * g.area * g.chord * tail.pitching_moment(out.alpha_tail, c.elevator);
  out.hinge_coefficient = tail.hinge_moment(out.alpha_tail, c.elevator);
  out.hinge_moment = qt * g.elevator_area * g.elevator_chord * out.hinge_coefficient;
  const LateralTables& lat = db.lateral();
  const auto lateral = [&](const GriddedTable& beta, const GriddedTable& p, const GriddedTable& r,
                           const GriddedTable& da, const GriddedTable& dr) {
    return beta(alpha, flap) * f.beta + p(alpha, flap) * phat + r(alpha, flap) * rhat +
           da(alpha, flap) * c.aileron + dr(alpha, flap) * c.rudder;
  };
  const T cy = lateral(lat.cy_beta, lat.cy_p, lat.cy_r, lat.cy_aileron, lat.cy_rudder);
  const T cl = lateral(lat.cl_beta, lat.cl_p, lat.cl_r, lat.cl_aileron, lat.cl_rudder);
  const T cn = lateral(lat.cn_beta, lat.cn_p, lat.cn_r, lat.cn_aileron, lat.cn_rudder);
  out.thrust = ct * qs;
  out.wrench.force = Vector3<T>(qs * cx + x_tail + out.thrust, qs * cy, qs * cz + z_tail);
  out.wrench.moment = Vector3<T>(qs * w.span * cl, qs * w.chord * cm + m_tail, qs * w.span * cn);
  return out;
}

using J = ceres::Jet<double, 4>;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const J& a, const J& b) {
  if (!same_bits(a.a, b.a)) return false;
  for (int i = 0; i < 4; ++i)
    if (!same_bits(a.v[i], b.v[i])) return false;
  return true;
}

template <class T>
void require_same(const AeroBuildup<T>& a, const AeroBuildup<T>& b) {
  for (int i = 0; i < 3; ++i) {
    REQUIRE(same_bits(a.wrench.force[i], b.wrench.force[i]));
    REQUIRE(same_bits(a.wrench.moment[i], b.wrench.moment[i]));
  }
  REQUIRE(same_bits(a.thrust, b.thrust));
  REQUIRE(same_bits(a.alpha_tail, b.alpha_tail));
  REQUIRE(same_bits(a.epsilon, b.epsilon));
  REQUIRE(same_bits(a.depsilon_dalpha, b.depsilon_dalpha));
  REQUIRE(same_bits(a.eta_t, b.eta_t));
  REQUIRE(same_bits(a.lift_coefficient_tail, b.lift_coefficient_tail));
  REQUIRE(same_bits(a.hinge_coefficient, b.hinge_coefficient));
  REQUIRE(same_bits(a.hinge_moment, b.hinge_moment));
}

// A table on `like`'s axes (flap axis replaced by `flap` when given) with values that
// vary along every axis and are not round in binary.
GriddedTable varied(const GriddedTable& like, const std::vector<double>* flap, double seed) {
  std::vector<Axis> axes = like.grid().axes();
  if (flap != nullptr) axes[1].breakpoints = *flap;
  std::size_t n = 1;
  for (const Axis& a : axes) n *= a.breakpoints.size();
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 0.1 * std::sin(seed + 0.37 * static_cast<double>(i));
  return GriddedTable(like.name(), like.unit(), "test", std::move(axes), std::move(v));
}

enum class Layout { linear, rates_and_lateral, two_flaps, mixed };

AeroDatabase database(Layout layout) {
  const AeroDatabase base = make_linear_database(uiuc_twin_otter_linear());
  if (layout == Layout::linear) return base;
  const std::vector<double> flaps{0.0, 0.35};
  const std::vector<double>* flap = layout == Layout::rates_and_lateral ? nullptr : &flaps;
  const WingBodyTables& b = base.wing_body();
  WingBodyTables wb{varied(b.cx, flap, 1),   varied(b.cz, flap, 2),   varied(b.cm, flap, 3),
                    varied(b.cz_q, flap, 4), varied(b.cm_q, flap, 5), b.cm0_trim_bias};
  if (layout == Layout::mixed) wb.cz = varied(b.cz, nullptr, 2);  // CZ_wb on another grid
  // Lateral tables on CZq_wb's grid (alpha every degree), or on that grid with two flaps.
  const GriddedTable& on = b.cz_q;
  const auto t = [&](const char* name, double s) {
    const GriddedTable g = varied(on, flap, s);
    return GriddedTable(name, "1/rad", "test", g.grid().axes(), g.values());
  };
  LateralTables lat{t("CY_beta", 10), t("CY_p", 11), t("CY_r", 12), t("CY_da", 13), t("CY_dr", 14),
                    t("Cl_beta", 15), t("Cl_p", 16), t("Cl_r", 17), t("Cl_da", 18), t("Cl_dr", 19),
                    t("Cn_beta", 20), t("Cn_p", 21), t("Cn_r", 22), t("Cn_da", 23), t("Cn_dr", 24)};
  if (layout == Layout::mixed) {
    const GriddedTable g = varied(on, nullptr, 25);
    lat.cn_r = GriddedTable("Cn_r", "1/rad", "test", g.grid().axes(), g.values());
  }
  TailTables clean = base.tail(IceState::clean), iced = base.tail(IceState::iced);
  if (layout == Layout::mixed) {
    std::vector<Axis> axes = iced.drag.grid().axes();
    axes[0].breakpoints = {-0.5, 0.1, 0.5};
    iced.drag = GriddedTable("CD_t", "1", "test", axes, {0.02, 0.03, 0.025, 0.04, 0.05, 0.06});
  }
  return AeroDatabase(base.identity(), base.wing(), base.tail_geometry(), wb, clean, iced,
                      base.downwash(), lat);
}

}  // namespace

TEST_CASE("shared-grid build-up equals the per-table build-up bit for bit", "[aero_buildup]") {
  const auto [layout, shared_rates_lateral, shared_all] = GENERATE(
      std::tuple{Layout::linear, false, true}, std::tuple{Layout::rates_and_lateral, true, true},
      std::tuple{Layout::two_flaps, true, true}, std::tuple{Layout::mixed, false, false});
  const AeroDatabase db = database(layout);
  const SharedGrids& s = db.shared_grids();
  INFO("layout " << static_cast<int>(layout));
  // Which path runs: the flags say what the layouts were built to have.
  CHECK(s.rates_and_lateral == shared_rates_lateral);
  CHECK(s.wing_body == shared_all);
  CHECK(s.lateral == shared_all);
  CHECK(s.tail_iced == shared_all);
  CHECK(s.wing_body_rates);
  CHECK(s.tail_clean);
  CHECK(s.downwash);

  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double flap = layout == Layout::linear || layout == Layout::rates_and_lateral
                          ? uiuc_twin_otter_linear().flap
                          : 0.2;
  for (int i = 0; i < 200; ++i) {
    // Inside and beyond the tables (alpha to +-0.6 rad: extrapolated ends).
    const double v = 50.0 + 20.0 * u(rng), alpha = 0.6 * u(rng), beta = 0.1 * u(rng);
    const double p = 0.3 * u(rng), q = 0.3 * u(rng), r = 0.3 * u(rng), qbar = 0.6 * v * v;
    const double de = 0.3 * u(rng), da = 0.2 * u(rng), dr = 0.2 * u(rng);
    const double ct = 0.1 + 0.1 * u(rng), lag = 0.05 * u(rng);
    const IceState ice = i % 2 == 0 ? IceState::clean : IceState::iced;
    const FlightCondition<double> f{v, alpha, beta, p, q, r, qbar};
    const ControlSurfaces<double> c{de, da, dr};
    const AeroConfiguration<double> k{flap, ct, ice};
    require_same(aero_buildup(db, f, c, k, lag), reference_buildup(db, f, c, k, lag));

    const FlightCondition<J> fj{J(v), J(alpha, 0), J(beta, 1), J(p), J(q, 2), J(r), J(qbar)};
    const ControlSurfaces<J> cj{J(de, 3), J(da), J(dr, 1)};
    const AeroConfiguration<J> kj{flap, J(ct, 0), ice};
    require_same(aero_buildup(db, fj, cj, kj, J(lag, 2)),
                 reference_buildup(db, fj, cj, kj, J(lag, 2)));
  }
}

#include "simulator/aero_buildup.h"

#include <ceres/jet.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "core/units.h"
#include "simulator/aero_buildup_jets.h"
#include "simulator/linear_database.h"

using namespace tailsim;
using namespace tailsim::simulator;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Case {
  LinearDatabaseInput in = uiuc_twin_otter_linear();
  AeroDatabase db = make_linear_database(in);
  double v = 60.0, qbar = 0.5 * 1.0 * 60.0 * 60.0;
  double alpha = 0.0, beta = 0.0, p = 0.0, q = 0.0, r = 0.0;
  double de = 0.0, da = 0.0, dr = 0.0;
  double ct = 0.0;
  bool steady_downwash = true;  // eps_lag = eps(alpha) of the linear downwash
  double eps_lag = 0.0;

  AeroBuildup<double> run() const {
    const double lag = steady_downwash ? in.epsilon0 + in.depsilon_dalpha * alpha : eps_lag;
    return aero_buildup<double>(db, {v, alpha, beta, p, q, r, qbar}, {de, da, dr},
                                {in.flap, ct, IceState::clean}, lag);
  }
  double qs() const { return qbar * db.wing().area; }
  // Coefficients of the aerodynamic force (thrust taken out) and moment.
  double cx() const {
    const auto b = run();
    return (b.wrench.force.x() - b.thrust) / qs();
  }
  double cy() const { return run().wrench.force.y() / qs(); }
  double cz() const { return run().wrench.force.z() / qs(); }
  double cl() const { return run().wrench.moment.x() / (qs() * db.wing().span); }
  double cm() const { return run().wrench.moment.y() / (qs() * db.wing().chord); }
  double cn() const { return run().wrench.moment.z() / (qs() * db.wing().span); }
};

// Central difference of coefficient `c` of Case in the member `x`, scaled by `scale`
// (so that a rate derivative comes out per qhat or phat).
double slope(Case k, double Case::*x, double (Case::*c)() const, double h, double scale = 1.0) {
  const double x0 = k.*x;
  k.*x = x0 + h * scale;
  const double up = (k.*c)();
  k.*x = x0 - h * scale;
  const double down = (k.*c)();
  return (up - down) / (2.0 * h);
}

}  // namespace

TEST_CASE("build-up reproduces the linear totals at the reference point", "[aero_buildup]") {
  const Case k;
  const LinearDerivatives& d = k.in.totals;
  const double qhat = 2.0 * k.v / k.db.wing().chord;  // q per unit qhat
  const double bhat = 2.0 * k.v / k.db.wing().span;   // p, r per unit phat, rhat
  // Central differences with h = 1e-5: the tables are linear in each cell (the reference
  // alpha is a breakpoint, and a central difference across it of the tabulated quadratic CX
  // is exactly its slope), so the only truncation is the tail's rotation by a_l, |f'''| h^2/6
  // < 1e-10; rounding is ~10 eps |C| / h < 1e-10. Bar: 1e-8.
  const double h = 1e-5, tol = 1e-8;
  // Values at the reference point (rounding of a few terms of order 1).
  CHECK(k.cx() == Approx(d.cx0).margin(64 * kEps));
  CHECK(k.cz() == Approx(d.cz0).margin(64 * kEps));
  CHECK(k.cm() == Approx(d.cm0).margin(64 * kEps));

  CHECK(slope(k, &Case::alpha, &Case::cx, h) == Approx(d.cx_alpha).margin(tol));
  CHECK(slope(k, &Case::alpha, &Case::cz, h) == Approx(d.cz_alpha).margin(tol));
  CHECK(slope(k, &Case::alpha, &Case::cm, h) == Approx(d.cm_alpha).margin(tol));
  CHECK(slope(k, &Case::q, &Case::cz, h, qhat) == Approx(d.cz_q).margin(tol));
  CHECK(slope(k, &Case::q, &Case::cm, h, qhat) == Approx(d.cm_q).margin(tol));
  CHECK(slope(k, &Case::de, &Case::cz, h) == Approx(d.cz_elevator).margin(tol));
  CHECK(slope(k, &Case::de, &Case::cm, h) == Approx(d.cm_elevator).margin(tol));

  CHECK(slope(k, &Case::beta, &Case::cy, h) == Approx(d.cy_beta).margin(tol));
  CHECK(slope(k, &Case::p, &Case::cy, h, bhat) == Approx(d.cy_p).margin(tol));
  CHECK(slope(k, &Case::r, &Case::cy, h, bhat) == Approx(d.cy_r).margin(tol));
  CHECK(slope(k, &Case::da, &Case::cy, h) == Approx(d.cy_aileron).margin(tol));
  CHECK(slope(k, &Case::dr, &Case::cy, h) == Approx(d.cy_rudder).margin(tol));
  CHECK(slope(k, &Case::beta, &Case::cl, h) == Approx(d.cl_beta).margin(tol));
  CHECK(slope(k, &Case::p, &Case::cl, h, bhat) == Approx(d.cl_p).margin(tol));
  CHECK(slope(k, &Case::r, &Case::cl, h, bhat) == Approx(d.cl_r).margin(tol));
  CHECK(slope(k, &Case::da, &Case::cl, h) == Approx(d.cl_aileron).margin(tol));
  CHECK(slope(k, &Case::dr, &Case::cl, h) == Approx(d.cl_rudder).margin(tol));
  CHECK(slope(k, &Case::beta, &Case::cn, h) == Approx(d.cn_beta).margin(tol));
  CHECK(slope(k, &Case::p, &Case::cn, h, bhat) == Approx(d.cn_p).margin(tol));
  CHECK(slope(k, &Case::r, &Case::cn, h, bhat) == Approx(d.cn_r).margin(tol));
  CHECK(slope(k, &Case::da, &Case::cn, h) == Approx(d.cn_aileron).margin(tol));
  CHECK(slope(k, &Case::dr, &Case::cn, h) == Approx(d.cn_rudder).margin(tol));

  // The tail really carries the pitch derivatives: without it Cm_alpha is the wing-body's,
  // which for these numbers is statically unstable (positive).
  Case no_tail = k;
  TailGeometry g = k.db.tail_geometry();
  g.area = 0.0;
  no_tail.db =
      AeroDatabase(k.db.identity(), k.db.wing(), g, k.db.wing_body(), k.db.tail(IceState::clean),
                   k.db.tail(IceState::iced), k.db.downwash(), k.db.lateral());
  CHECK(slope(no_tail, &Case::alpha, &Case::cm, h) > 0.0);
}

TEST_CASE("build-up: double and Jet agree, Jet derivatives match differences", "[aero_buildup]") {
  using J = ceres::Jet<double, 4>;
  Case k;  // off the reference point, inside table cells, with every input non-zero
  k.alpha = 2.3 * units::kDegree;
  k.q = 0.05;
  k.de = -3.0 * units::kDegree;
  k.beta = 0.02;
  k.p = 0.1;
  k.r = -0.04;
  k.da = 0.03;
  k.dr = -0.02;
  k.ct = 0.07;
  k.steady_downwash = false;
  k.eps_lag = 0.011;
  const AeroBuildup<double> b = k.run();
  const J alpha(k.alpha, 0), q(k.q, 1), de(k.de, 2), lag(k.eps_lag, 3);
  const AeroBuildup<J> j =
      aero_buildup<J>(k.db, {J(k.v), alpha, J(k.beta), J(k.p), q, J(k.r), J(k.qbar)},
                      {de, J(k.da), J(k.dr)}, {k.in.flap, J(k.ct), IceState::clean}, lag);
  for (int i = 0; i < 3; ++i) {
    CHECK(j.wrench.force[i].a == b.wrench.force[i]);
    CHECK(j.wrench.moment[i].a == b.wrench.moment[i]);
  }
  CHECK(j.alpha_tail.a == b.alpha_tail);
  CHECK(j.hinge_moment.a == b.hinge_moment);

  // Central differences in coefficients (divided by qbar S): h = 1e-6 inside a cell,
  // truncation |f'''| h^2/6 < 1e-12, rounding ~10 eps |C|/h ~ 1e-9. Bar: 1e-8 relative
  // to the coefficient scale.
  const double h = 1e-6, qs = k.qs();
  const auto fd = [&](double Case::*x, int comp) {
    Case up = k, down = k;
    up.*x += h;
    down.*x -= h;
    const auto pick = [comp](const AeroBuildup<double>& r) {
      return comp < 3 ? r.wrench.force[comp] : r.wrench.moment[comp - 3];
    };
    return (pick(up.run()) - pick(down.run())) / (2.0 * h);
  };
  const auto jet = [&](int comp, int var) {
    return comp < 3 ? j.wrench.force[comp].v[var] : j.wrench.moment[comp - 3].v[var];
  };
  double Case::*vars[] = {&Case::alpha, &Case::q, &Case::de, &Case::eps_lag};
  for (int var = 0; var < 4; ++var)
    for (int comp = 0; comp < 6; ++comp) {
      INFO("variable " << var << " component " << comp);
      CHECK(jet(comp, var) / qs == Approx(fd(vars[var], comp) / qs).margin(1e-8));
    }
}

TEST_CASE("build-up without a tail is the wing-body tables", "[aero_buildup]") {
  Case k;
  TailGeometry g = k.db.tail_geometry();
  g.area = 0.0;
  g.elevator_area = 0.0;
  k.db = AeroDatabase(k.db.identity(), k.db.wing(), g, k.db.wing_body(), k.db.tail(IceState::clean),
                      k.db.tail(IceState::iced), k.db.downwash(), k.db.lateral());
  k.alpha = 0.08;
  k.q = 0.1;
  k.de = 0.1;
  k.beta = -0.03;
  k.p = 0.2;
  k.r = 0.05;
  k.da = -0.04;
  k.dr = 0.06;
  k.ct = 0.14;
  const AeroBuildup<double> b = k.run();
  const WingBodyTables& wb = k.db.wing_body();
  const LateralTables& l = k.db.lateral();
  const WingGeometry& w = k.db.wing();
  const double fl = k.in.flap, a = k.alpha;
  const double qs = k.qs();
  const double qhat = k.q * w.chord / (2 * k.v);
  const double phat = k.p * w.span / (2 * k.v), rhat = k.r * w.span / (2 * k.v);
  const auto lat = [&](const GriddedTable& cb, const GriddedTable& cp, const GriddedTable& cr,
                       const GriddedTable& cda, const GriddedTable& cdr) {
    return cb(a, fl) * k.beta + cp(a, fl) * phat + cr(a, fl) * rhat + cda(a, fl) * k.da +
           cdr(a, fl) * k.dr;
  };
  // The same few products and sums in another order: a few ulps of the largest term.
  const double ulps = 16 * kEps;
  const double x = qs * wb.cx(a, fl, k.ct) + k.ct * qs;
  const double z = qs * (wb.cz(a, fl, k.ct) + wb.cz_q(a, fl) * qhat);
  const double m = qs * w.chord * (wb.cm(a, fl, k.ct) + wb.cm_q(a, fl) * qhat);
  const double y = qs * lat(l.cy_beta, l.cy_p, l.cy_r, l.cy_aileron, l.cy_rudder);
  const double ll = qs * w.span * lat(l.cl_beta, l.cl_p, l.cl_r, l.cl_aileron, l.cl_rudder);
  const double n = qs * w.span * lat(l.cn_beta, l.cn_p, l.cn_r, l.cn_aileron, l.cn_rudder);
  CHECK(b.wrench.force.x() == Approx(x).margin(ulps * qs));
  CHECK(b.wrench.force.y() == Approx(y).margin(ulps * qs));
  CHECK(b.wrench.force.z() == Approx(z).margin(ulps * qs));
  CHECK(b.wrench.moment.x() == Approx(ll).margin(ulps * qs * w.span));
  CHECK(b.wrench.moment.y() == Approx(m).margin(ulps * qs * w.chord));
  CHECK(b.wrench.moment.z() == Approx(n).margin(ulps * qs * w.span));
  CHECK(b.thrust == k.ct * qs);
  CHECK(b.hinge_moment == 0.0);
}

TEST_CASE("tail angle of attack, force direction, moment and hinge moment", "[aero_buildup]") {
  Case k;
  TailGeometry g = k.db.tail_geometry();
  g.incidence = -2.0 * units::kDegree;
  k.db = AeroDatabase(k.db.identity(), k.db.wing(), g, k.db.wing_body(), k.db.tail(IceState::clean),
                      k.db.tail(IceState::iced), k.db.downwash(), k.db.lateral());
  Case bare = k;  // the same without a tail: the difference is the tail's force and moment
  TailGeometry g0 = g;
  g0.area = 0.0;
  bare.db =
      AeroDatabase(k.db.identity(), k.db.wing(), g0, k.db.wing_body(), k.db.tail(IceState::clean),
                   k.db.tail(IceState::iced), k.db.downwash(), k.db.lateral());
  for (Case* c : {&k, &bare}) {
    c->alpha = 0.1;
    c->q = 0.2;
    c->de = -0.15;
    c->steady_downwash = false;
    c->eps_lag = 0.03;
  }
  const AeroBuildup<double> b = k.run(), b0 = bare.run();
  const double flow = k.alpha - k.eps_lag + k.q * g.arm / k.v;
  const double at = flow + g.incidence;
  CHECK(b.alpha_tail == Approx(at).margin(4 * kEps));

  // By hand from the linear tail of the fixture.
  const LinearTail& t = k.in.clean;
  const double lift_de = b.lift_coefficient_tail - t.lift_slope * (at - t.zero_lift_angle);
  const double qt = t.eta * k.qbar;
  const double lift = qt * g.area * b.lift_coefficient_tail, drag = qt * g.area * t.drag;
  CHECK(b.lift_coefficient_tail < 0.0);  // a nose-up (negative) elevator loads the tail down
  CHECK(lift_de / k.de > 0.0);           // trailing edge down raises CL_t
  const double fx = b.wrench.force.x() - b0.wrench.force.x();
  const double fz = b.wrench.force.z() - b0.wrench.force.z();
  // Drag along the local relative wind (cos a_l, sin a_l) backwards, lift normal to it.
  const double scale = 64 * kEps * k.qs();
  CHECK(fx * std::cos(flow) + fz * std::sin(flow) == Approx(-drag).margin(scale));
  CHECK(fx * std::sin(flow) - fz * std::cos(flow) == Approx(lift).margin(scale));
  // Moment: force at x = -l_t plus Cm_t about the tail a.c.
  const double cm_t = k.db.tail(IceState::clean).pitching_moment(at, k.de);
  const double m = b.wrench.moment.y() - b0.wrench.moment.y();
  CHECK(m == Approx(g.arm * fz + qt * g.area * g.chord * cm_t).margin(scale * g.arm));
  CHECK(m > 0.0);  // a down-loaded tail pitches the nose up
  CHECK(b.hinge_moment == Approx(qt * g.elevator_area * g.elevator_chord *
                                 (t.hinge0 + t.hinge_alpha * at + t.hinge_elevator * k.de))
                              .margin(64 * kEps * qt * g.elevator_area * g.elevator_chord));
  CHECK(b.eta_t == t.eta);
  CHECK(b.epsilon == Approx(k.in.epsilon0 + k.in.depsilon_dalpha * k.alpha).margin(4 * kEps));
}

#pragma once
/// The force and moment build-up with the tailplane separated (seed §3.4, Ch. 5;
/// reference-facts §5, §6): wing-body tables (flight-test totals minus the tail) plus the
/// tail's own tables at its local angle of attack, plus thrust. docs/aero-database.md lists
/// every equation; in short, with qhat = q cbar/2V, phat = p b/2V, rhat = r b/2V:
///   a_l = alpha - eps_lag + q l_t/V           local flow angle at the tail, body axes
///   alpha_t = a_l + i_t
///   L_t = eta_t qbar S_t CL_t(alpha_t, de),  D_t = eta_t qbar S_t CD_t(alpha_t, de)
///   X_t = L_t sin a_l - D_t cos a_l,  Z_t = -L_t cos a_l - D_t sin a_l
///   M_t = l_t Z_t + eta_t qbar S_t c_t Cm_t      (tail a.c. at x = -l_t on the body x axis)
///   He  = eta_t qbar S_e c_e Ch_t(alpha_t, de)   (trailing edge down positive)
///   X = qbar S CX_wb + X_t + T,  T = CT qbar S   (thrust along body x, through the cg)
///   Z = qbar S (CZ_wb + CZq_wb qhat) + Z_t,  M = qbar S cbar (Cm_wb + Cmq_wb qhat) + M_t
///   Y, L, N = qbar S {1, b, b} (C_beta beta + C_p phat + C_r rhat + C_da da + C_dr dr)
/// Signs: body axes x forward, z down; a down-loading tail has CL_t < 0; elevator trailing
/// edge down positive. eps_lag is the lagged downwash, a state of the simulation
/// (downwash_lag.h); the build-up also returns the unlagged eps and d eps/d alpha that drive
/// it. Templated on the scalar T (double, ceres::Jet): one set of equations for both,
/// compiled once for double and the library's Jets (aero_buildup.cpp, aero_buildup_jets.h).
/// `adjust` (aero_adjustments.h; default none) scales or increments chosen tables in T, or
/// scales a tail table's elevator increment on one side of zero deflection.
/// A configuration may carry BuildupCorrections (below): the moment transfer to a c.g.
/// other than the database's moment reference, and constant coefficient increments.

#include <array>
#include <cmath>
#include <optional>

#include "core/aero_database.h"
#include "core/shared_grid_query.h"
#include "simulator/aero_adjustments.h"
#include "simulator/rigid_body.h"

namespace tailsim::simulator {

/// The air-relative state the coefficients depend on, SI (m/s, rad, rad/s, Pa).
template <class T>
struct FlightCondition {
  T airspeed, alpha, beta;
  T p, q, r;
  T dynamic_pressure;
};

/// Surface deflections, rad: elevator trailing edge down, aileron and rudder as the
/// database's derivatives define them.
template <class T>
struct ControlSurfaces {
  T elevator, aileron, rudder;
};

/// What a replay of a measured maneuver adds to the build-up (simulator/replay.h):
///   transfer  d = r_ref - r_cg (body axes, m): the database's moments are about its
///             moment reference point, the aircraft's c.g. lies elsewhere, so
///             M_cg = M_ref + d x F with F the aerodynamic force (thrust acts through the
///             c.g., as above);
///   bias      constant increments of the six total coefficients (body axes; moments about
///             the c.g.), e.g. the start-window trim biases of a replay.
/// All zero (the default) changes nothing.
struct BuildupCorrections {
  double transfer_x = 0.0, transfer_y = 0.0, transfer_z = 0.0;  ///< m
  double cx = 0.0, cy = 0.0, cz = 0.0, cl = 0.0, cm = 0.0, cn = 0.0;

  bool any() const noexcept {
    return transfer_x != 0.0 || transfer_y != 0.0 || transfer_z != 0.0 || cx != 0.0 || cy != 0.0 ||
           cz != 0.0 || cl != 0.0 || cm != 0.0 || cn != 0.0;
  }
};

template <class T>
struct AeroConfiguration {
  double flap = 0.0;              ///< rad
  T thrust_coefficient = T(0.0);  ///< CT = T / (qbar S)
  IceState ice = IceState::clean;
  const BuildupCorrections* corrections = nullptr;  ///< none when null
};

template <class T>
struct AeroBuildup {
  BodyWrench<T> wrench;  ///< aerodynamics and thrust, body axes, about the cg
  T thrust;              ///< N
  T alpha_tail;          ///< rad
  T epsilon;             ///< unlagged downwash at the wing's alpha, rad
  T depsilon_dalpha;
  T eta_t;
  T lift_coefficient_tail;  ///< CL_t
  T hinge_coefficient;      ///< Ch_t
  T hinge_moment;           ///< He, N m, trailing edge down positive
};

/// Forces and moments at condition f with lagged downwash epsilon_lagged (rad).
/// Precondition: f.airspeed > 0. Table lookups throw InputError where an axis says error.
template <class T>
AeroBuildup<T> aero_buildup(const AeroDatabase& db, const FlightCondition<T>& f,
                            const ControlSurfaces<T>& c, const AeroConfiguration<T>& k,
                            const T& epsilon_lagged, const AeroAdjustments<T>& adjust = {}) {
  using A = AdjustedTable;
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

  // Tables on one grid locate their query once (core/shared_grid_query.h): same values.
  const SharedGrids& shared = db.shared_grids();
  const WingBodyTables& wb = db.wing_body();
  const SharedGridQuery<T, 3> config(wb.cx, {alpha, flap, ct}, shared.wing_body);
  const SharedGridQuery<T, 2> wing(wb.cz_q, {alpha, flap}, shared.wing_body_rates);
  const T cx = adjust(A::cx_wb, config(wb.cx), alpha);
  const T cz =
      adjust(A::cz_wb, config(wb.cz), alpha) + adjust(A::czq_wb, wing(wb.cz_q), alpha) * qhat;
  const T cm =
      adjust(A::cm_wb, config(wb.cm), alpha) + adjust(A::cmq_wb, wing(wb.cm_q), alpha) * qhat;

  AeroBuildup<T> out;
  const DownwashTables& dw = db.downwash();
  const SharedGridQuery<T, 4> wash(dw.epsilon, {alpha, flap, ct, f.airspeed}, shared.downwash);
  out.epsilon = wash(dw.epsilon);
  out.depsilon_dalpha = wash(dw.depsilon_dalpha);

  const TailTables& tail = db.tail(k.ice);
  const T flow = alpha - epsilon_lagged + f.q * g.arm / f.airspeed;
  out.alpha_tail = flow + g.incidence;
  // A held eta_t is its one value: its axes' checks are the wing-body lookup's, just made.
  out.eta_t = shared.eta_held(k.ice) ? T(tail.eta.values()[0]) : tail.eta(flap, ct);
  const T qt = out.eta_t * f.dynamic_pressure;
  const SharedGridQuery<T, 2> at_tail(tail.lift, {out.alpha_tail, c.elevator}, shared.tail(k.ice));
  const auto tail_value = [&](A table, const GriddedTable& t) {
    T v = at_tail(t);
    if (adjust.scales_elevator(table))
      v = adjust.elevator(table, v, t(out.alpha_tail, T(0.0)), c.elevator);
    return adjust(table, v, out.alpha_tail);
  };
  out.lift_coefficient_tail = tail_value(A::cl_t, tail.lift);
  const T lift = qt * g.area * out.lift_coefficient_tail;
  const T drag = qt * g.area * tail_value(A::cd_t, tail.drag);
  const T sf = sin(flow), cf = cos(flow);
  const T x_tail = lift * sf - drag * cf;
  const T z_tail = -lift * cf - drag * sf;
  const T m_tail =
      g.arm * z_tail + qt * g.area * g.chord * tail_value(A::cm_t, tail.pitching_moment);
  out.hinge_coefficient = at_tail(tail.hinge_moment);
  out.hinge_moment = qt * g.elevator_area * g.elevator_chord * out.hinge_coefficient;

  const LateralTables& lat = db.lateral();
  std::optional<SharedGridQuery<T, 2>> own_lateral;  // referred to, not copied (see the query)
  if (!shared.rates_and_lateral)
    own_lateral.emplace(lat.cy_beta, std::array<T, 2>{alpha, flap}, shared.lateral);
  const SharedGridQuery<T, 2>& lateral_query = own_lateral ? *own_lateral : wing;
  // first: the AdjustedTable of the group's beta entry (beta, p, r, aileron, rudder follow).
  const auto lateral = [&](A first, const GriddedTable& beta, const GriddedTable& p,
                           const GriddedTable& r, const GriddedTable& da, const GriddedTable& dr) {
    const auto at = [&](int i, const GriddedTable& table) {
      return adjust(static_cast<A>(static_cast<int>(first) + i), lateral_query(table), alpha);
    };
    return at(0, beta) * f.beta + at(1, p) * phat + at(2, r) * rhat + at(3, da) * c.aileron +
           at(4, dr) * c.rudder;
  };
  const T cy = lateral(A::cy_beta, lat.cy_beta, lat.cy_p, lat.cy_r, lat.cy_aileron, lat.cy_rudder);
  const T cl = lateral(A::cl_beta, lat.cl_beta, lat.cl_p, lat.cl_r, lat.cl_aileron, lat.cl_rudder);
  const T cn = lateral(A::cn_beta, lat.cn_beta, lat.cn_p, lat.cn_r, lat.cn_aileron, lat.cn_rudder);

  out.thrust = ct * qs;
  out.wrench.force = Vector3<T>(qs * cx + x_tail + out.thrust, qs * cy, qs * cz + z_tail);
  out.wrench.moment = Vector3<T>(qs * w.span * cl, qs * w.chord * cm + m_tail, qs * w.span * cn);
  if (k.corrections != nullptr) {
    const BuildupCorrections& b = *k.corrections;
    const T fx = out.wrench.force.x() - out.thrust, fy = out.wrench.force.y(),
            fz = out.wrench.force.z();
    out.wrench.moment +=
        Vector3<T>(b.transfer_y * fz - b.transfer_z * fy, b.transfer_z * fx - b.transfer_x * fz,
                   b.transfer_x * fy - b.transfer_y * fx);
    out.wrench.force += qs * Vector3<T>(T(b.cx), T(b.cy), T(b.cz));
    out.wrench.moment += qs * Vector3<T>(T(w.span * b.cl), T(w.chord * b.cm), T(w.span * b.cn));
  }
  if (adjust.bias != nullptr) {
    const T* b = adjust.bias;
    out.wrench.force += qs * Vector3<T>(b[0], b[1], b[2]);
    out.wrench.moment += qs * Vector3<T>(w.span * b[3], w.chord * b[4], w.span * b[5]);
  }
  return out;
}

// Compiled once, in aero_buildup.cpp (the library's Jets: aero_buildup_jets.h).
extern template AeroBuildup<double> aero_buildup(const AeroDatabase&,
                                                 const FlightCondition<double>&,
                                                 const ControlSurfaces<double>&,
                                                 const AeroConfiguration<double>&, const double&,
                                                 const AeroAdjustments<double>&);

}  // namespace tailsim::simulator

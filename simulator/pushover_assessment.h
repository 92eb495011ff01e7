#pragma once
/// What a pushover run shows (seed §6.3–6.6, reference-facts §7, 14 CFR 25.143). From the
/// run's histories and the tail's own limits (tail_limits.h, of the run's ice state):
///   min alpha_t, its time, q and elevator there; min and max nz;
///   hinge_break  alpha_t fell below the hinge-break angle at the elevator of that sample;
///   tail_stall   alpha_t fell below the CL_t stall angle at the elevator of that sample;
///   stick-force gradient: the secant S = (Fs - Fs_trim)/(nz - 1) (N per g, positive = a
///                push for less than 1 g) over the push (event 1 to the recovery start) at
///                samples with nz <= 0.8 g while nz is still falling (up to the push's
///                lowest nz); S_ref = its value at the first such sample;
///   lightening   min S < (1 - lightening_fraction) S_ref (default 50 %);
///   reversal     (14 CFR 25.143) S <= 0 at a push sample with 0.5 <= nz <= 0.8 g: no push
///                force (or a pull) needed to be below 1 g;
///   divergent    nz or q not returning after the recovery command: over the last
///                `settle_window` s (2 s) of the run |nz - 1| > 0.5 g or |q| > 10 deg/s,
///                or the run left the model;
///   departure    the run left the model (pushover_run.h), or alpha left the wing-body
///                tables' alpha range, or nz < -1 g.
/// Positive control (§6.6): the elevator stayed 0.5 deg off its trailing-edge-down stop
/// during the push and q turned positive within 3 s of the recovery command.
/// SI inside (rad, N, g for load factors).

#include "core/aero_database.h"
#include "simulator/pushover_run.h"
#include "simulator/tail_limits.h"

namespace tailsim::simulator {

struct PushoverCriteria {
  double lightening_fraction = 0.5;
  double settle_window = 2.0;                         ///< s
  double divergence_nz = 0.5;                         ///< g
  double divergence_q = 10.0 * 0.017453292519943295;  ///< rad/s
  double departure_nz = -1.0;                         ///< g
};

struct PushoverAssessment {
  bool trimmed = false;
  double min_alpha_tail = 0.0, min_alpha_tail_time = 0.0;       ///< rad, s
  double q_at_min_alpha_tail = 0.0;                             ///< rad/s
  double elevator_at_min_alpha_tail = 0.0;                      ///< rad
  double stall_alpha_tail = 0.0, hinge_break_alpha_tail = 0.0;  ///< rad, at that elevator
  double min_nz = 0.0, max_nz = 0.0, final_nz = 0.0;            ///< g
  double min_q = 0.0;                                           ///< rad/s
  double max_elevator = 0.0;                                    ///< rad
  double q_at_half_g = 0.0;  ///< rad/s at the first push sample with nz <= 0.5 (0 if none)
  double gradient_reference = 0.0, gradient_min = 0.0;  ///< S_ref, min S, N/g
  bool hinge_break = false, tail_stall = false, lightening = false, reversal = false;
  bool divergent = false, departure = false, positive_control = false;
};

PushoverAssessment assess_pushover(const AeroDatabase& db, const PushoverRun& run,
                                   const TailLimitSchedule& limits,
                                   const PushoverCriteria& criteria = {});

}  // namespace tailsim::simulator

#pragma once
/// The load-factor command of a pushover (seed §6.3–6.6, reference-facts §7), built as the
/// run goes: phases end on events, so the command table is extended at each event.
///
/// Zero-g pushover (defaults): hold 1 g for `settle` s; push to `first_push_nz` (0.8 g)
/// with a `ramp` (0.5 s) and hold it `first_push_hold` s; pull to `pull_nz` until theta
/// reaches `pull_theta` (20 deg; event 1, or `max_pull` s); push with a ramp to the command
/// target_nz + command_offset (the seed commands -0.2 g below the target so the slow pilot
/// reaches it in time) until nz <= target_nz (event 2, or `max_push` s after event 1; the
/// push is then held 1-2 s in all, ramp included); hold `hold` s more (default 0: the seed's
/// pilot model recovers as the target is reached, §6.5); recover with a ramp to `recovery_nz` and
/// hold it `recovery_duration` s. Alternate pushover (§6.6, `alternate_pushover_profile`): no first
/// push and no pull: from 1 g straight to n_c = 0.3 g at a low maneuvering speed, through 0.5 g
/// near -10 deg/s. Load factors in g, times in s, angles in rad.

#include <vector>

namespace tailsim::simulator {

struct PushoverProfile {
  double settle = 2.0;
  double ramp = 0.5;
  bool first_push_and_pull = true;  ///< false: the alternate pushover's direct push
  double first_push_nz = 0.8;
  double first_push_hold = 1.5;
  double pull_nz = 1.6;  ///< assumed: the seed gives only the end condition theta ~ 20 deg
  double pull_theta = 0.3490658503988659;  ///< 20 deg
  double max_pull = 10.0;
  double target_nz = 0.0;
  double command_offset = -0.2;
  double max_push = 5.0;
  double hold = 0.0;  ///< s after event 2: the seed's pilot recovers as the target is reached
  double recovery_nz = 1.0;
  double recovery_duration = 8.0;
};

PushoverProfile zero_g_pushover_profile(double target_nz = 0.0);
/// §6.6: n_c = 0.3 g with no offset, 1-s ramp, otherwise as above.
PushoverProfile alternate_pushover_profile();

/// The phase boundaries a run found (s; negative = not reached).
struct PushoverEvents {
  double push_start = -1.0;      ///< event 1 (theta reached, or max_pull)
  double target_reached = -1.0;  ///< event 2 (nz <= target), -1 if only max_push ended it
  double recovery_start = -1.0;  ///< start of the recovery ramp
  double end = -1.0;             ///< the run's planned end
};

/// The command as a table of points (linear between them, last value held), grown by
/// `on_sample` as the run reaches each output time.
class PushoverCommand {
 public:
  explicit PushoverCommand(PushoverProfile profile);
  /// Feeds one output sample (time, theta in rad, nz in g). Returns true when the table
  /// changed (an event fired): the caller re-installs times()/values() in the model.
  bool on_sample(double t, double theta, double nz);
  const std::vector<double>& times() const noexcept { return times_; }
  const std::vector<double>& values() const noexcept { return values_; }
  const PushoverEvents& events() const noexcept { return events_; }
  const PushoverProfile& profile() const noexcept { return profile_; }
  /// The run's planned end: the recovery's end once known, else an upper bound.
  double planned_end() const noexcept;

 private:
  enum class Phase { pull, push, recovery };
  void add(double t, double v);
  PushoverProfile profile_;
  std::vector<double> times_, values_;
  PushoverEvents events_;
  Phase phase_;
  double pull_ramp_end_ = 0.0;
};

}  // namespace tailsim::simulator

#include "simulator/pushover_profile.h"

#include <algorithm>
#include <utility>

namespace tailsim::simulator {

PushoverProfile zero_g_pushover_profile(double target_nz) {
  PushoverProfile p;
  p.target_nz = target_nz;
  return p;
}

PushoverProfile alternate_pushover_profile() {
  PushoverProfile p;
  p.first_push_and_pull = false;
  p.target_nz = 0.3;
  p.command_offset = 0.0;
  p.ramp = 1.0;
  return p;
}

PushoverCommand::PushoverCommand(PushoverProfile profile) : profile_(std::move(profile)) {
  const PushoverProfile& p = profile_;
  add(0.0, 1.0);
  add(p.settle, 1.0);
  if (p.first_push_and_pull) {
    const double t1 = p.settle + p.ramp;
    add(t1, p.first_push_nz);
    add(t1 + p.first_push_hold, p.first_push_nz);
    pull_ramp_end_ = t1 + p.first_push_hold + p.ramp;
    add(pull_ramp_end_, p.pull_nz);
    phase_ = Phase::pull;
  } else {
    events_.push_start = p.settle;
    add(p.settle + p.ramp, p.target_nz + p.command_offset);
    phase_ = Phase::push;
  }
}

void PushoverCommand::add(double t, double v) {
  times_.push_back(t);
  values_.push_back(v);
}

double PushoverCommand::planned_end() const noexcept {
  const PushoverProfile& p = profile_;
  if (events_.end > 0.0) return events_.end;
  const double push_start =
      events_.push_start >= 0.0 ? events_.push_start : pull_ramp_end_ + p.max_pull;
  return push_start + p.max_push + p.hold + p.ramp + p.recovery_duration;
}

bool PushoverCommand::on_sample(double t, double theta, double nz) {
  const PushoverProfile& p = profile_;
  const double n_push = p.target_nz + p.command_offset;
  switch (phase_) {
    case Phase::pull:
      if (t < pull_ramp_end_ || (theta < p.pull_theta && t < pull_ramp_end_ + p.max_pull))
        return false;
      events_.push_start = t;
      if (t > times_.back()) add(t, values_.back());
      add(t + p.ramp, n_push);
      phase_ = Phase::push;
      return true;
    case Phase::push: {
      const bool reached = nz <= p.target_nz;
      if (!reached && t < events_.push_start + p.max_push) return false;
      if (reached) events_.target_reached = t;
      // The recovery starts `hold` s after the event, never before the push ramp is over.
      const double start = std::max(t + p.hold, times_.back());
      events_.recovery_start = start;
      if (start > times_.back()) add(start, values_.back());
      add(start + p.ramp, p.recovery_nz);
      events_.end = start + p.ramp + p.recovery_duration;
      phase_ = Phase::recovery;
      return true;
    }
    case Phase::recovery: return false;
  }
  return false;
}

}  // namespace tailsim::simulator

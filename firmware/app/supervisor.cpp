#include "app/supervisor.hpp"

namespace skid::app {

void Supervisor::enter(SupervisorState to, std::uint64_t now_us, StopCause cause) {
  if (to == state_) return;
  SupervisorEvent e;
  e.kind = SupervisorEvent::Kind::kTransition;
  e.from = state_;
  e.to = to;
  e.cause = cause;
  e.time_us = now_us;
  state_ = to;
  if (observer_ != nullptr) observer_->on_supervisor_event(e);
}

bool Supervisor::start(std::uint64_t now_us) {
  if (state_ != SupervisorState::kIdle || latched_ != 0) return false;
  stop_reaction_ = Reaction::kWarn;
  stop_cause_ = StopCause::kNone;
  faulted_ = false;
  running_ = false;
  cycle_ = 0;
  first_fault_ = FaultRecord{};
  missing_in_row_ = 0;
  refused_in_row_ = 0;
  tracking_in_row_ = 0;
  saturated_in_row_ = 0;
  enter(SupervisorState::kStartup, now_us);
  return true;
}

void Supervisor::startup_complete(std::uint64_t now_us) {
  if (state_ == SupervisorState::kStartup) enter(SupervisorState::kReady, now_us);
}

void Supervisor::tracking_started(std::uint64_t now_us) {
  if (state_ != SupervisorState::kReady) return;
  running_ = true;
  cycle_ = 0;
  enter(SupervisorState::kTracking, now_us);
}

void Supervisor::stop_with(Reaction r, StopCause cause, std::uint64_t now_us) {
  switch (state_) {
    case SupervisorState::kStartup:
    case SupervisorState::kReady:
    case SupervisorState::kTracking:
      stop_reaction_ = r;
      stop_cause_ = cause;
      enter(SupervisorState::kStopping, now_us, cause);
      return;
    case SupervisorState::kStopping:
      stop_reaction_ = more_severe(stop_reaction_, r);  // a fault during a controlled stop escalates it
      if (cause == StopCause::kFault) stop_cause_ = StopCause::kFault;
      return;
    default:
      return;
  }
}

Reaction Supervisor::report(FaultCode code, std::uint8_t node, std::uint32_t detail, std::uint32_t aux,
                            std::uint64_t now_us) {
  FaultRecord r;
  r.code = code;
  r.reaction = reaction_of(code);
  r.node = node;
  r.detail = detail;
  r.aux = aux;
  r.cycle = cycle_;
  r.running = running_;
  r.time_us = now_us;
  const int i = static_cast<int>(code);
  if (i > 0 && i < kFaultCodeCount) {
    ++counts_[i];
    latched_ |= std::uint64_t{1} << static_cast<unsigned>(i);
  }
  last_report_ = r;
  if (observer_ != nullptr) {
    SupervisorEvent e;
    e.kind = SupervisorEvent::Kind::kFault;
    e.from = e.to = state_;
    e.fault = r;
    e.time_us = now_us;
    observer_->on_supervisor_event(e);
  }
  if (!stops(r.reaction) || !active()) return r.reaction;
  if (first_fault_.code == FaultCode::kNone) first_fault_ = r;
  faulted_ = true;
  stop_with(r.reaction, StopCause::kFault, now_us);
  return r.reaction;
}

void Supervisor::begin_stop(StopCause cause, std::uint64_t now_us) {
  if (state_ == SupervisorState::kStopping || !active()) return;
  stop_with(Reaction::kControlledStop, cause, now_us);
}

void Supervisor::stop_finished(std::uint64_t now_us) {
  if (state_ != SupervisorState::kStopping) return;
  enter(faulted_ ? SupervisorState::kFault : SupervisorState::kStopped, now_us);
}

bool Supervisor::reset(std::uint64_t now_us) {
  if (active()) return false;
  latched_ = 0;
  first_fault_ = FaultRecord{};
  faulted_ = false;
  if (observer_ != nullptr) {
    SupervisorEvent e;
    e.kind = SupervisorEvent::Kind::kReset;
    e.from = state_;
    e.to = SupervisorState::kIdle;
    e.time_us = now_us;
    observer_->on_supervisor_event(e);
  }
  state_ = SupervisorState::kIdle;
  return true;
}

Reaction Supervisor::cycle_missing(std::uint32_t missing, std::uint64_t now_us) {
  if (++missing_in_row_ < limits_.max_missing_cycles) return Reaction::kWarn;
  return report(FaultCode::kFeedbackMissing, 0, missing, missing_in_row_, now_us);
}

Reaction Supervisor::sync_periods_skipped(std::uint64_t periods, std::uint64_t now_us) {
  if (periods == 0) return Reaction::kWarn;
  const std::uint64_t n = missing_in_row_ + periods;
  missing_in_row_ = n > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<std::uint32_t>(n);
  if (missing_in_row_ < limits_.max_missing_cycles) return Reaction::kWarn;
  return report(FaultCode::kSyncStarved, 0, static_cast<std::uint32_t>(periods > 0xFFFFFFFFu ? 0xFFFFFFFFu : periods),
                missing_in_row_, now_us);
}

Reaction Supervisor::targets_offered(bool queued, std::uint64_t now_us) {
  if (queued) {
    refused_in_row_ = 0;
    return Reaction::kWarn;
  }
  if (++refused_in_row_ < limits_.max_missing_cycles) return Reaction::kWarn;
  return report(FaultCode::kTargetsRefused, 0, 0, refused_in_row_, now_us);
}

Reaction Supervisor::controller_output(control::ControlStatus status, bool u_finite, std::uint64_t now_us) {
  if (status == control::ControlStatus::kNonFinite || !u_finite)
    return report(FaultCode::kControllerNonFinite, 0, static_cast<std::uint32_t>(status), 0, now_us);
  if (status == control::ControlStatus::kSingularGain)
    return report(FaultCode::kControllerSingular, 0, static_cast<std::uint32_t>(status), 0, now_us);
  if (status == control::ControlStatus::kVelocityFloor)
    return report(FaultCode::kControllerVelocityFloor, 0, static_cast<std::uint32_t>(status), 0, now_us);
  return Reaction::kWarn;
}

Reaction Supervisor::tracking(double error_m, std::uint8_t limit_bits, std::uint64_t now_us) {
  Reaction r = Reaction::kWarn;
  const bool beyond = !(error_m <= limits_.max_tracking_error_m);  // NaN counts as beyond
  tracking_in_row_ = beyond ? (tracking_in_row_ < 0xFFFFFFFFu ? tracking_in_row_ + 1 : tracking_in_row_) : 0;
  saturated_in_row_ =
      limit_bits != 0 ? (saturated_in_row_ < 0xFFFFFFFFu ? saturated_in_row_ + 1 : saturated_in_row_) : 0;
  if (limits_.tracking_error_cycles > 0 && tracking_in_row_ == limits_.tracking_error_cycles) {
    const double mm = error_m * 1000.0;
    const std::uint32_t detail = !(mm < 4294967295.0) ? 0xFFFFFFFFu : static_cast<std::uint32_t>(mm);
    r = more_severe(r, report(FaultCode::kTrackingErrorExceeded, 0, detail, tracking_in_row_, now_us));
  }
  if (limits_.saturation_cycles > 0 && saturated_in_row_ == limits_.saturation_cycles)
    r = more_severe(r, report(FaultCode::kSaturatedTooLong, 0, limit_bits, saturated_in_row_, now_us));
  return r;
}

}  // namespace skid::app

#include "app/stop_sequence.hpp"

namespace skid::app {

using canopen::Cia402State;

bool drive_stopped(std::uint16_t sw) {
  switch (canopen::decode_statusword(sw)) {
    case Cia402State::kNotReadyToSwitchOn:
    case Cia402State::kSwitchOnDisabled:
    case Cia402State::kReadyToSwitchOn:
    case Cia402State::kSwitchedOn:
    case Cia402State::kFault:
      return true;
    case Cia402State::kQuickStopActive:
      return (sw & canopen::statusword::kTargetReached) != 0;
    default:
      return false;
  }
}

bool drive_may_apply_torque(std::uint16_t sw) {
  switch (canopen::decode_statusword(sw)) {
    case Cia402State::kOperationEnabled:
    case Cia402State::kFaultReactionActive:
      return true;
    case Cia402State::kQuickStopActive:
      return (sw & canopen::statusword::kTargetReached) == 0;
    default:
      return false;
  }
}

void StopSequence::begin(Reaction kind, std::uint8_t watch, std::uint64_t now_us, std::uint64_t bound_us,
                         std::uint64_t retry_us, std::uint64_t decel_bound_us) {
  kind_ = kind == Reaction::kWarn ? Reaction::kControlledStop : kind;
  watch_ = static_cast<std::uint8_t>(watch & 0x0F);
  confirmed_ = 0;
  pending_commands_ = 0;
  began_us_ = now_us;
  ended_us_ = 0;
  bound_us_ = bound_us;
  retry_us_ = retry_us;
  decel_bound_us_ = decel_bound_us;
  wait_began_us_ = 0;
  decel_timed_out_ = false;
  phase_ = kind_ == Reaction::kControlledStop && decel_bound_us > 0 ? StopPhase::kDecelerate : StopPhase::kWaitDrives;
  if (phase_ == StopPhase::kWaitDrives) enter_wait(now_us);
  update(now_us);
}

void StopSequence::escalate(Reaction kind, std::uint64_t now_us) {
  if (!active() || static_cast<int>(kind) <= static_cast<int>(kind_)) return;
  const bool command_changes = drive_command() !=
                               (kind == Reaction::kDisableVoltage ? canopen::Cia402Command::kDisableVoltage
                                                                  : canopen::Cia402Command::kQuickStop);
  kind_ = kind;
  if (phase_ == StopPhase::kDecelerate) {
    enter_wait(now_us);
  } else if (command_changes) {
    pending_commands_ = static_cast<std::uint8_t>(0x0F & ~confirmed_);  // the new command to every drive still going
    last_command_us_ = now_us;
  }
  update(now_us);
}

void StopSequence::standstill_reached(std::uint64_t now_us) {
  if (phase_ != StopPhase::kDecelerate) return;
  enter_wait(now_us);
  update(now_us);
}

void StopSequence::enter_wait(std::uint64_t now_us) {
  phase_ = StopPhase::kWaitDrives;
  wait_began_us_ = now_us;
  pending_commands_ = 0x0F;  // every drive, watched or not
  last_command_us_ = now_us;
}

void StopSequence::on_statusword(int wheel, std::uint16_t sw) {
  if (wheel < 0 || wheel >= canopen::kWheelCount) return;
  const std::uint8_t bit = static_cast<std::uint8_t>(1u << wheel);
  if (drive_stopped(sw)) {
    confirmed_ = static_cast<std::uint8_t>(confirmed_ | bit);
  } else {
    confirmed_ = static_cast<std::uint8_t>(confirmed_ & ~bit);
  }
}

void StopSequence::update(std::uint64_t now_us) {
  if (phase_ == StopPhase::kDecelerate) {
    if (now_us - began_us_ < decel_bound_us_) return;  // the node brakes and reports standstill
    decel_timed_out_ = true;
    enter_wait(now_us);
  }
  if (phase_ != StopPhase::kWaitDrives) return;
  if (unconfirmed() == 0 || now_us - wait_began_us_ >= bound_us_) {
    phase_ = StopPhase::kDone;
    ended_us_ = now_us;
    return;
  }
  if (retry_us_ > 0 && now_us - last_command_us_ >= retry_us_) {
    pending_commands_ = static_cast<std::uint8_t>(pending_commands_ | unconfirmed());
    last_command_us_ = now_us;
  }
}

std::uint8_t StopSequence::take_commands(std::uint64_t /*now_us*/) {
  const std::uint8_t c = pending_commands_;
  pending_commands_ = 0;
  return c;
}

}  // namespace skid::app

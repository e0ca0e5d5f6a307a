#include "canopen/402/cia402.hpp"

namespace skid::canopen {

const char* to_string(Cia402State s) {
  switch (s) {
    case Cia402State::kNotReadyToSwitchOn: return "not ready to switch on";
    case Cia402State::kSwitchOnDisabled: return "switch on disabled";
    case Cia402State::kReadyToSwitchOn: return "ready to switch on";
    case Cia402State::kSwitchedOn: return "switched on";
    case Cia402State::kOperationEnabled: return "operation enabled";
    case Cia402State::kQuickStopActive: return "quick stop active";
    case Cia402State::kFaultReactionActive: return "fault reaction active";
    case Cia402State::kFault: return "fault";
    case Cia402State::kUnknown: return "unknown";
  }
  return "?";
}

const char* to_string(Cia402Command c) {
  switch (c) {
    case Cia402Command::kNone: return "none";
    case Cia402Command::kShutdown: return "shutdown";
    case Cia402Command::kSwitchOn: return "switch on";
    case Cia402Command::kDisableVoltage: return "disable voltage";
    case Cia402Command::kQuickStop: return "quick stop";
    case Cia402Command::kDisableOperation: return "disable operation";
    case Cia402Command::kEnableOperation: return "enable operation";
    case Cia402Command::kFaultReset: return "fault reset";
  }
  return "?";
}

StatuswordPattern statusword_pattern(Cia402State s) {
  switch (s) {
    case Cia402State::kNotReadyToSwitchOn: return {0x004F, 0x0000};  // x0xx 0000
    case Cia402State::kSwitchOnDisabled: return {0x004F, 0x0040};    // x1xx 0000
    case Cia402State::kReadyToSwitchOn: return {0x006F, 0x0021};     // x01x 0001
    case Cia402State::kSwitchedOn: return {0x006F, 0x0023};          // x01x 0011
    case Cia402State::kOperationEnabled: return {0x006F, 0x0027};    // x01x 0111
    case Cia402State::kQuickStopActive: return {0x006F, 0x0007};     // x00x 0111
    case Cia402State::kFaultReactionActive: return {0x004F, 0x000F}; // x0xx 1111
    case Cia402State::kFault: return {0x004F, 0x0008};               // x0xx 1000
    case Cia402State::kUnknown: break;
  }
  return {0, 0xFFFF};  // matches nothing
}

Cia402State decode_statusword(std::uint16_t sw) {
  for (int i = 0; i < kCia402StateCount; ++i) {
    const Cia402State s = static_cast<Cia402State>(i);
    const StatuswordPattern p = statusword_pattern(s);
    if ((sw & p.mask) == p.value) return s;
  }
  return Cia402State::kUnknown;
}

std::uint16_t controlword_of(Cia402Command c) {
  switch (c) {
    case Cia402Command::kShutdown: return 0x0006;
    case Cia402Command::kSwitchOn: return 0x0007;
    case Cia402Command::kDisableVoltage: return 0x0000;
    case Cia402Command::kQuickStop: return 0x0002;
    case Cia402Command::kDisableOperation: return 0x0007;
    case Cia402Command::kEnableOperation: return 0x000F;
    case Cia402Command::kFaultReset: return 0x0080;
    case Cia402Command::kNone: break;
  }
  return 0x0000;
}

Cia402Command command_of(std::uint16_t cw, std::uint16_t previous_cw) {
  if ((cw & controlword::kFaultReset) != 0)
    return (previous_cw & controlword::kFaultReset) == 0 ? Cia402Command::kFaultReset : Cia402Command::kNone;
  if ((cw & 0x0002) == 0x0000) return Cia402Command::kDisableVoltage;  // 0xxx xx0x
  if ((cw & 0x0006) == 0x0002) return Cia402Command::kQuickStop;       // 0xxx x01x
  if ((cw & 0x0007) == 0x0006) return Cia402Command::kShutdown;        // 0xxx x110
  if ((cw & 0x000F) == 0x0007) return Cia402Command::kSwitchOn;        // 0xxx 0111
  return Cia402Command::kEnableOperation;                              // 0xxx 1111
}

namespace {

using S = Cia402State;
constexpr Cia402Transition stay(S s) { return {s, 0, 0}; }
constexpr Cia402Transition go(S s, std::uint8_t n, std::uint8_t then = 0) { return {s, n, then}; }

// Rows: states in enum order. Columns: kNone, kShutdown, kSwitchOn, kDisableVoltage, kQuickStop,
// kDisableOperation, kEnableOperation, kFaultReset.
constexpr Cia402Transition kTable[kCia402StateCount][kCia402CommandCount] = {
    // not ready to switch on: only the automatic transition 1
    {stay(S::kNotReadyToSwitchOn), stay(S::kNotReadyToSwitchOn), stay(S::kNotReadyToSwitchOn),
     stay(S::kNotReadyToSwitchOn), stay(S::kNotReadyToSwitchOn), stay(S::kNotReadyToSwitchOn),
     stay(S::kNotReadyToSwitchOn), stay(S::kNotReadyToSwitchOn)},
    // switch on disabled
    {stay(S::kSwitchOnDisabled), go(S::kReadyToSwitchOn, 2), stay(S::kSwitchOnDisabled), stay(S::kSwitchOnDisabled),
     stay(S::kSwitchOnDisabled), stay(S::kSwitchOnDisabled), stay(S::kSwitchOnDisabled), stay(S::kSwitchOnDisabled)},
    // ready to switch on
    {stay(S::kReadyToSwitchOn), stay(S::kReadyToSwitchOn), go(S::kSwitchedOn, 3), go(S::kSwitchOnDisabled, 7),
     go(S::kSwitchOnDisabled, 7), go(S::kSwitchedOn, 3), go(S::kOperationEnabled, 3, 4), stay(S::kReadyToSwitchOn)},
    // switched on
    {stay(S::kSwitchedOn), go(S::kReadyToSwitchOn, 6), stay(S::kSwitchedOn), go(S::kSwitchOnDisabled, 10),
     go(S::kSwitchOnDisabled, 10), stay(S::kSwitchedOn), go(S::kOperationEnabled, 4), stay(S::kSwitchedOn)},
    // operation enabled
    {stay(S::kOperationEnabled), go(S::kReadyToSwitchOn, 8), go(S::kSwitchedOn, 5), go(S::kSwitchOnDisabled, 9),
     go(S::kQuickStopActive, 11), go(S::kSwitchedOn, 5), stay(S::kOperationEnabled), stay(S::kOperationEnabled)},
    // quick stop active
    {stay(S::kQuickStopActive), stay(S::kQuickStopActive), stay(S::kQuickStopActive), go(S::kSwitchOnDisabled, 12),
     stay(S::kQuickStopActive), stay(S::kQuickStopActive), go(S::kOperationEnabled, 16), stay(S::kQuickStopActive)},
    // fault reaction active: only the automatic transition 14
    {stay(S::kFaultReactionActive), stay(S::kFaultReactionActive), stay(S::kFaultReactionActive),
     stay(S::kFaultReactionActive), stay(S::kFaultReactionActive), stay(S::kFaultReactionActive),
     stay(S::kFaultReactionActive), stay(S::kFaultReactionActive)},
    // fault
    {stay(S::kFault), stay(S::kFault), stay(S::kFault), stay(S::kFault), stay(S::kFault), stay(S::kFault),
     stay(S::kFault), go(S::kSwitchOnDisabled, 15)},
};

}  // namespace

Cia402Transition cia402_transition(Cia402State s, Cia402Command c) {
  const int si = static_cast<int>(s);
  const int ci = static_cast<int>(c);
  if (si >= kCia402StateCount || ci >= kCia402CommandCount) return stay(s);
  return kTable[si][ci];
}

void Cia402Device::power_up_complete() {
  if (state_ == Cia402State::kNotReadyToSwitchOn) state_ = Cia402State::kSwitchOnDisabled;
}

Cia402Transition Cia402Device::on_controlword(std::uint16_t cw) {
  const Cia402Command c = command_of(cw, last_cw_);
  last_cw_ = cw;
  Cia402Transition t = cia402_transition(state_, c);
  if (t.number == 16 && !config_.quick_stop_stays_active) return stay(state_);
  if (t.number == 15 && fault_present_) return stay(state_);
  if (t.next != state_) quick_stop_done_ = false;
  state_ = t.next;
  return t;
}

void Cia402Device::raise_fault() {
  if (state_ == Cia402State::kFaultReactionActive || state_ == Cia402State::kFault) return;
  quick_stop_done_ = false;
  state_ = Cia402State::kFaultReactionActive;
  fault_present_ = true;
}

void Cia402Device::fault_reaction_complete() {
  if (state_ == Cia402State::kFaultReactionActive) state_ = Cia402State::kFault;
}

void Cia402Device::quick_stop_complete() {
  if (state_ != Cia402State::kQuickStopActive) return;
  if (config_.quick_stop_stays_active) {
    quick_stop_done_ = true;
  } else {
    state_ = Cia402State::kSwitchOnDisabled;
  }
}

void Cia402Device::reset() {
  state_ = Cia402State::kNotReadyToSwitchOn;
  last_cw_ = 0;
  fault_present_ = false;
  warning_ = false;
  quick_stop_done_ = false;
}

std::uint16_t Cia402Device::statusword() const {
  std::uint16_t sw = statusword_pattern(state_).value;
  switch (state_) {
    case Cia402State::kReadyToSwitchOn:
    case Cia402State::kSwitchedOn:
    case Cia402State::kOperationEnabled:
    case Cia402State::kQuickStopActive:
      sw = static_cast<std::uint16_t>(sw | statusword::kVoltageEnabled);
      break;
    default:
      break;
  }
  if (warning_) sw = static_cast<std::uint16_t>(sw | statusword::kWarning);
  if (quick_stop_done_ && state_ == Cia402State::kQuickStopActive)
    sw = static_cast<std::uint16_t>(sw | statusword::kTargetReached);
  return static_cast<std::uint16_t>(sw | statusword::kRemote);
}

Cia402Command next_command(Cia402State s, Cia402Goal goal) {
  switch (goal) {
    case Cia402Goal::kOperationEnabled:
      switch (s) {
        case S::kSwitchOnDisabled: return Cia402Command::kShutdown;
        case S::kReadyToSwitchOn: return Cia402Command::kSwitchOn;
        case S::kSwitchedOn: return Cia402Command::kEnableOperation;
        case S::kQuickStopActive: return Cia402Command::kDisableVoltage;
        case S::kFault: return Cia402Command::kFaultReset;
        default: return Cia402Command::kNone;
      }
    case Cia402Goal::kSwitchOnDisabled:
      switch (s) {
        case S::kReadyToSwitchOn:
        case S::kSwitchedOn:
        case S::kOperationEnabled:
        case S::kQuickStopActive: return Cia402Command::kDisableVoltage;
        case S::kFault: return Cia402Command::kFaultReset;
        default: return Cia402Command::kNone;
      }
    case Cia402Goal::kQuickStop:
      switch (s) {
        case S::kReadyToSwitchOn:
        case S::kSwitchedOn:
        case S::kOperationEnabled: return Cia402Command::kQuickStop;
        default: return Cia402Command::kNone;
      }
  }
  return Cia402Command::kNone;
}

void Cia402Master::reset() {
  state_ = Cia402State::kUnknown;
  sent_any_ = false;
  last_cw_ = 0;
  last_send_us_ = 0;
}

bool Cia402Master::reached() const {
  switch (goal_) {
    case Cia402Goal::kOperationEnabled: return state_ == S::kOperationEnabled;
    case Cia402Goal::kSwitchOnDisabled: return state_ == S::kSwitchOnDisabled;
    case Cia402Goal::kQuickStop: return state_ == S::kQuickStopActive || state_ == S::kSwitchOnDisabled;
  }
  return false;
}

bool Cia402Master::on_statusword(std::uint16_t sw, std::uint64_t now_us, std::uint16_t& cw) {
  state_ = decode_statusword(sw);
  const Cia402Command c = next_command(state_, goal_);
  if (c == Cia402Command::kNone) return false;
  std::uint16_t want = controlword_of(c);
  const bool retry_due = now_us - last_send_us_ >= retry_us_;
  if (c == Cia402Command::kFaultReset && sent_any_ && (last_cw_ & controlword::kFaultReset) != 0) {
    // Bit 7 is still high from the last reset: a new reset needs it low first.
    if (!retry_due) return false;
    want = 0x0000;
  } else if (sent_any_ && want == last_cw_ && !retry_due) {
    return false;
  }
  cw = want;
  last_cw_ = want;
  last_send_us_ = now_us;
  sent_any_ = true;
  return true;
}

}  // namespace skid::canopen

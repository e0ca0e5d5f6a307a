// CiA 402 (IEC 61800-7-201) power drive state machine, table-driven, both ends:
//  - the codings: statusword 0x6041 (state bits 0,1,2,3,5,6 under the standard masks) and
//    controlword 0x6040 (commands on bits 7,3,2,1,0);
//  - the transition table state x command -> next state (transition numbers as in CiA 402);
//  - the device side (emulated drives): Cia402Device, state + controlword -> next state, statusword;
//  - the master side (firmware): decode a statusword, the next command towards a goal (operation
//    enabled, switch on disabled, quick stop), fault reset on a rising edge of bit 7.
#pragma once

#include <cstdint>

namespace skid::canopen {

enum class Cia402State : std::uint8_t {
  kNotReadyToSwitchOn = 0,
  kSwitchOnDisabled,
  kReadyToSwitchOn,
  kSwitchedOn,
  kOperationEnabled,
  kQuickStopActive,
  kFaultReactionActive,
  kFault,
  kUnknown,  ///< statusword matches no state pattern (master side only)
};
inline constexpr int kCia402StateCount = 8;  ///< states of the table (without kUnknown)

enum class Cia402Command : std::uint8_t {
  kNone = 0,          ///< no command (e.g. bit 7 held high without an edge)
  kShutdown,          ///< 0x06 (0xxx x110)
  kSwitchOn,          ///< 0x07 (0xxx 0111)
  kDisableVoltage,    ///< 0x00 (0xxx xx0x)
  kQuickStop,         ///< 0x02 (0xxx x01x)
  kDisableOperation,  ///< 0x07 (0xxx 0111), same coding as switch on
  kEnableOperation,   ///< 0x0F (0xxx 1111), "switch on + enable operation" from ready to switch on
  kFaultReset,        ///< 0x80: rising edge of bit 7
};
inline constexpr int kCia402CommandCount = 8;

const char* to_string(Cia402State s);
const char* to_string(Cia402Command c);

namespace statusword {
inline constexpr std::uint16_t kReadyToSwitchOn = 1u << 0;
inline constexpr std::uint16_t kSwitchedOn = 1u << 1;
inline constexpr std::uint16_t kOperationEnabled = 1u << 2;
inline constexpr std::uint16_t kFault = 1u << 3;
inline constexpr std::uint16_t kVoltageEnabled = 1u << 4;
inline constexpr std::uint16_t kQuickStop = 1u << 5;  ///< 0 = quick stop active
inline constexpr std::uint16_t kSwitchOnDisabled = 1u << 6;
inline constexpr std::uint16_t kWarning = 1u << 7;
inline constexpr std::uint16_t kRemote = 1u << 9;
inline constexpr std::uint16_t kTargetReached = 1u << 10;
inline constexpr std::uint16_t kInternalLimitActive = 1u << 11;
}  // namespace statusword

namespace controlword {
inline constexpr std::uint16_t kSwitchOn = 1u << 0;
inline constexpr std::uint16_t kEnableVoltage = 1u << 1;
inline constexpr std::uint16_t kQuickStop = 1u << 2;  ///< 0 = quick stop
inline constexpr std::uint16_t kEnableOperation = 1u << 3;
inline constexpr std::uint16_t kFaultReset = 1u << 7;
inline constexpr std::uint16_t kHalt = 1u << 8;
}  // namespace controlword

/// Mask and value of the statusword bits that identify a state (CiA 402 table "state coding").
struct StatuswordPattern {
  std::uint16_t mask;
  std::uint16_t value;
};
StatuswordPattern statusword_pattern(Cia402State s);

/// The state a statusword shows (kUnknown if no pattern matches).
Cia402State decode_statusword(std::uint16_t sw);

/// The controlword of a command (bits 7, 3..0; kNone gives 0x0000, as disable voltage).
std::uint16_t controlword_of(Cia402Command c);

/// The command a controlword carries, given the previous controlword (for the bit-7 edge).
/// 0x07 decodes as kSwitchOn (its other name, disable operation, gives the same transitions).
Cia402Command command_of(std::uint16_t cw, std::uint16_t previous_cw);

struct Cia402Transition {
  Cia402State next;
  std::uint8_t number;       ///< CiA 402 transition number, 0 = no transition
  std::uint8_t then_number;  ///< a second transition taken at once (3 then 4), else 0
};

/// The transition table (commands only; the automatic transitions 0, 1, 12 on quick stop completion,
/// 13 fault, 14 fault reaction completion are Cia402Device events). Quick stop active x enable
/// operation gives transition 16, which a device takes only with quick-stop option codes 5..8.
Cia402Transition cia402_transition(Cia402State s, Cia402Command c);

struct Cia402DeviceConfig {
  /// Quick-stop option code 0x605A in 5..8: stay in quick stop active after the stop (transition 16
  /// allowed); false (codes 1..3): go to switch on disabled when the stop completes (transition 12).
  bool quick_stop_stays_active = false;
};

/// Device side of the state machine (an emulated drive).
class Cia402Device {
 public:
  explicit Cia402Device(const Cia402DeviceConfig& config = {}) : config_(config) {}

  /// Transition 0 happened at construction; transition 1 (self-test done, NotReady -> SwitchOnDisabled).
  void power_up_complete();
  /// Applies a received controlword. Returns the transition taken (number 0 = none).
  Cia402Transition on_controlword(std::uint16_t cw);
  /// Transition 13: a fault occurs (from any state but fault reaction active and fault).
  void raise_fault();
  /// Transition 14: the fault reaction has finished.
  void fault_reaction_complete();
  /// Whether the fault condition is still present; a fault reset is refused while it is.
  void set_fault_present(bool present) { fault_present_ = present; }
  /// The quick stop has brought the motor to rest: transition 12 to switch on disabled (option codes 1..3),
  /// or, staying in quick stop active (5..8), statusword bit 10 (target reached) set.
  void quick_stop_complete();
  /// The quick stop option code's choice (0x605A 5..8: true), changeable at run time.
  void set_quick_stop_stays_active(bool stays) { config_.quick_stop_stays_active = stays; }
  void set_warning(bool warning) { warning_ = warning; }
  /// Restores the power-on state (NMT reset node).
  void reset();

  Cia402State state() const { return state_; }
  std::uint16_t statusword() const;
  /// Torque may be applied (operation enabled; quick stop active applies the stop ramp instead).
  bool operation_enabled() const { return state_ == Cia402State::kOperationEnabled; }
  std::uint16_t last_controlword() const { return last_cw_; }

 private:
  Cia402DeviceConfig config_;
  Cia402State state_ = Cia402State::kNotReadyToSwitchOn;
  std::uint16_t last_cw_ = 0;
  bool fault_present_ = false;
  bool warning_ = false;
  bool quick_stop_done_ = false;  ///< quick stop active and at rest (option codes 5..8)
};

enum class Cia402Goal : std::uint8_t { kOperationEnabled, kSwitchOnDisabled, kQuickStop };

/// Master side: the next command on the way from state s to the goal (kNone when there, or when the
/// drive has to move on its own: not ready to switch on, fault reaction active, unknown).
Cia402Command next_command(Cia402State s, Cia402Goal goal);

/// Master side of one drive: feed every statusword received; it returns a controlword to send when
/// the command changes (event-driven), repeats it after retry_us without progress, and makes the
/// rising edge of the fault reset (0x80 is sent only after a controlword with bit 7 clear).
class Cia402Master {
 public:
  void set_goal(Cia402Goal goal) { goal_ = goal; }
  Cia402Goal goal() const { return goal_; }
  void set_retry_us(std::uint64_t retry_us) { retry_us_ = retry_us; }
  void reset();

  /// True (and cw) when a controlword is to be sent now.
  bool on_statusword(std::uint16_t sw, std::uint64_t now_us, std::uint16_t& cw);

  Cia402State state() const { return state_; }
  bool reached() const;
  bool has_sent() const { return sent_any_; }
  std::uint16_t last_controlword() const { return last_cw_; }

 private:
  Cia402Goal goal_ = Cia402Goal::kOperationEnabled;
  std::uint64_t retry_us_ = 100000;
  Cia402State state_ = Cia402State::kUnknown;
  bool sent_any_ = false;
  std::uint16_t last_cw_ = 0;
  std::uint64_t last_send_us_ = 0;
};

}  // namespace skid::canopen

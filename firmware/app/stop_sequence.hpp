// How the master stops the drives, as a sequence it steps through on its own clock and the drives'
// statuswords (pure logic; the control node sends the frames):
//
//   kDecelerate  (controlled stop only) the master brakes the robot itself, within its deceleration limits,
//                through the torque allocation (app/stop_braking.hpp; the node computes the torques each cycle);
//                it ends when the node reports standstill (standstill_reached()), or at the deceleration bound
//                (decel_timed_out() then tells), after which the drive command follows as for a quick stop;
//   kWaitDrives  the drive command goes to every drive (quick stop 0x0002 for a controlled or quick stop,
//                disable voltage 0x0000 for the disable-voltage reaction), and is repeated every retry_us to
//                drives that have not confirmed; a watched drive (one that may have applied torque when the
//                stop began) confirms with a statusword that shows it applies none: switch on disabled, ready
//                to switch on, switched on, fault, not ready to switch on, or quick stop active with bit 10
//                (target reached: the stop has finished, quick stop option codes 5..8). The wait ends when
//                every watched drive confirmed, or at the bound;
//                The wait's bound counts from its own beginning (after the deceleration, if any);
//   kDone        the node sends NMT stop; unconfirmed() names the drives that did not confirm in time.
// NMT stop therefore never cuts a drive's quick stop short: it follows the drive's own report, or the bound.
// A more severe stop while stopping (escalate) skips the deceleration and changes the drive command.
#pragma once

#include <cstdint>

#include "app/fault.hpp"
#include "canopen/402/cia402.hpp"
#include "canopen/robot_bus_layout.hpp"

namespace skid::app {

enum class StopPhase : std::uint8_t { kIdle = 0, kDecelerate, kWaitDrives, kDone };

/// True when the statusword shows a drive that applies no torque (see above).
bool drive_stopped(std::uint16_t statusword);
/// True when the statusword shows a state in which the drive may apply torque (operation enabled, quick stop
/// active still ramping, fault reaction active).
bool drive_may_apply_torque(std::uint16_t statusword);

class StopSequence {
 public:
  /// kind: kControlledStop, kQuickStop or kDisableVoltage. watch: bit w for each drive that must confirm.
  /// bound_us: the wait for the drives; decel_bound_us: the deceleration of a controlled stop (0: none, the
  /// drive command follows at once).
  void begin(Reaction kind, std::uint8_t watch, std::uint64_t now_us, std::uint64_t bound_us, std::uint64_t retry_us,
             std::uint64_t decel_bound_us = 0);
  /// The robot is at standstill: the deceleration ends, the drive command follows.
  void standstill_reached(std::uint64_t now_us);
  /// A more severe stop (more_severe) while stopping.
  void escalate(Reaction kind, std::uint64_t now_us);
  /// Drops drives from the watch (a drive known dead: its heartbeat timed out).
  void unwatch(std::uint8_t mask) { watch_ = static_cast<std::uint8_t>(watch_ & ~mask); }
  /// A statusword of drive `wheel` received while stopping.
  void on_statusword(int wheel, std::uint16_t statusword);
  /// Steps the sequence at now_us (deceleration done, every watched drive confirmed, the bound).
  void update(std::uint64_t now_us);
  /// Drives the drive command is due to now (first on entering kWaitDrives, then every retry to the drives not
  /// yet confirmed); marks them sent.
  std::uint8_t take_commands(std::uint64_t now_us);

  StopPhase phase() const { return phase_; }
  bool active() const { return phase_ == StopPhase::kDecelerate || phase_ == StopPhase::kWaitDrives; }
  bool decelerating() const { return phase_ == StopPhase::kDecelerate; }
  /// The deceleration ended at its bound, not at standstill.
  bool decel_timed_out() const { return decel_timed_out_; }
  /// When the deceleration ended (the drive command's first time); 0 before.
  std::uint64_t wait_began_us() const { return wait_began_us_; }
  bool done() const { return phase_ == StopPhase::kDone; }
  Reaction kind() const { return kind_; }
  /// The CiA 402 command of the kind: quick stop, or disable voltage.
  canopen::Cia402Command drive_command() const {
    return kind_ == Reaction::kDisableVoltage ? canopen::Cia402Command::kDisableVoltage
                                              : canopen::Cia402Command::kQuickStop;
  }
  std::uint8_t watched() const { return watch_; }
  std::uint8_t confirmed() const { return confirmed_; }
  /// Watched drives that have not confirmed.
  std::uint8_t unconfirmed() const { return static_cast<std::uint8_t>(watch_ & ~confirmed_); }
  std::uint64_t began_us() const { return began_us_; }
  std::uint64_t ended_us() const { return ended_us_; }

 private:
  void enter_wait(std::uint64_t now_us);

  StopPhase phase_ = StopPhase::kIdle;
  Reaction kind_ = Reaction::kQuickStop;
  std::uint8_t watch_ = 0;
  std::uint8_t confirmed_ = 0;
  std::uint8_t pending_commands_ = 0;
  std::uint64_t began_us_ = 0;
  std::uint64_t ended_us_ = 0;
  std::uint64_t bound_us_ = 0;
  std::uint64_t retry_us_ = 0;
  std::uint64_t decel_bound_us_ = 0;
  std::uint64_t wait_began_us_ = 0;
  bool decel_timed_out_ = false;
  std::uint64_t last_command_us_ = 0;
};

}  // namespace skid::app

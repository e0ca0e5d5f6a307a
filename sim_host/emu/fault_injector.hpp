// Fault injection at the emulated robot's side of the bus (the scenario's `faults:`, scenario/fault_schedule.hpp):
// the same code in skid-sim --mode firmware (in-memory bus) and in skid-plant (SocketCAN), so that both runs
// see the same faults at the same cycles and stay byte-identical.
//
// Frames of the robot go out through the injector (a canopen::FrameSink in front of the bus): a heartbeat of a
// killed node and every frame of a silenced node are withheld, a frame in a drop window is withheld, in a delay
// window held back for N SYNCs (it goes out at that SYNC, before the SYNC's answer), in a reorder window sent
// after the robot's next frame, in a duplicate window sent twice and in a corrupt window with its first data
// byte inverted, each with its probability. The frames to the robot pass before_frame() and after_frame()
// around RobotEmulator::on_frame(): at each SYNC the delayed frames due go out and the state faults due by then
// are applied first (a drive fault, the localization's offset, freeze or NaN), so that the SYNC's feedback shows
// them, and after it the flood frames go out, then, when the answer lost a frame (drop, delay, silence) or
// carried "no fix", the lock-step period-complete frame (app/lockstep_period.hpp): the master's period then
// ends without the frame, as on the robot, instead of waiting for it. The time is t = k T with k the robot's cycle (its SYNCs since the first
// cycle). The draws come from one generator seeded by `seed` (std::mt19937, whose sequence the standard
// fixes), consumed only by frames in a window, in the order they pass.
#pragma once

#include <cstdint>
#include <random>

#include "canopen/frame_sink.hpp"
#include "emu/robot_emulator.hpp"
#include "scenario/fault_schedule.hpp"

namespace skid::emu {

struct InjectionCounts {
  std::uint64_t drive_faults = 0, heartbeats_dropped = 0, duplicated = 0, corrupted = 0, flood_frames = 0;
  std::uint64_t localization_jumps = 0, localization_frozen_cycles = 0;
  std::uint64_t dropped = 0, delayed = 0, reordered = 0, silenced = 0, localization_no_fix_cycles = 0;
  std::uint64_t delay_overflow = 0;    ///< frames to delay that found the delay buffer full (withheld instead)
  std::uint64_t periods_completed = 0;  ///< period-complete frames sent
};

/// Frames held back by delay windows at once.
inline constexpr int kMaxDelayedFrames = 64;

class FaultInjector final : public canopen::FrameSink {
 public:
  FaultInjector(const sim::FaultSchedule& schedule, std::uint32_t period_us, std::uint32_t sync_cob_id,
                canopen::FrameSink& out);

  /// A frame of the robot.
  bool send(const hal::CanFrame& frame, std::uint64_t tx_deadline_us) override;
  /// Before the robot handles a frame from the bus.
  void before_frame(const hal::CanFrame& frame, RobotEmulator& robot);
  /// After it.
  void after_frame(const hal::CanFrame& frame, RobotEmulator& robot);
  /// A frame from the bus to the robot, the robot's frames through the injector: before_frame(),
  /// robot.on_frame(frame, *this), after_frame().
  void deliver(const hal::CanFrame& frame, RobotEmulator& robot) {
    before_frame(frame, robot);
    robot.on_frame(frame, *this);
    after_frame(frame, robot);
  }

  const InjectionCounts& counts() const { return counts_; }
  /// The run's cycle k the injector is at (the robot's SYNCs since its first cycle; 0 before).
  std::uint64_t cycle() const { return k_; }

 private:
  double t_s() const { return static_cast<double>(k_) * period_s_; }
  bool draw(double probability);
  /// True when the frame is withheld (silence, drop, delay), counted.
  bool withhold(const hal::CanFrame& frame, std::uint32_t id, double t);
  /// The frame out, then a frame held for reordering.
  bool emit(const hal::CanFrame& frame, std::uint64_t tx_deadline_us, bool twice);

  struct Delayed {
    hal::CanFrame frame;
    std::uint64_t due_k = 0;
  };

  sim::FaultSchedule s_;
  double period_s_;
  std::uint32_t sync_cob_id_;
  canopen::FrameSink& out_;
  std::mt19937 rng_;
  bool started_ = false;
  std::uint64_t sync0_ = 0;  ///< the robot's SYNC count at its cycle 0
  std::uint64_t k_ = 0;
  bool fired_[sim::kMaxFaultEntries] = {};  ///< drive_fault entries applied
  Delayed delayed_[kMaxDelayedFrames];      ///< in the order they were held back
  int delayed_count_ = 0;
  hal::CanFrame held_;                      ///< a reordered frame, sent after the next one
  bool holding_ = false;
  bool withheld_ = false;                   ///< the current SYNC's answer lost a frame or carried "no fix"
  InjectionCounts counts_;
};

}  // namespace skid::emu

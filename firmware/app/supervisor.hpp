// The supervisor: the one place that decides whether the firmware may command torque. A state machine
//
//   kIdle --start--> kStartup --startup_complete--> kReady --tracking_started--> kTracking
//     ^                 |                              |                            |
//     |                 +------ fault / stop ----------+----------------------------+--> kStopping
//     |                                                                                    |
//     +------------------- reset ------------ kStopped (end of run, stop request) <--------+
//                                             kFault   (a fault caused the stop)   <-------+
//
// kTracking is the only state in which torque is commanded (may_command_torque()). Faults are reported with
// their code (app/fault.hpp); the reaction table decides: a warning is counted and latched, every other
// reaction starts (or escalates) the stop, whose kind is the reaction; the node carries it out
// (app/stop_sequence.hpp) and reports its end (stop_finished()), which leaves kStopped or, when a fault
// caused or joined the stop, kFault. Faults latch: latched(code) stays true, and kFault stays, until reset()
// (allowed in kIdle, kStopped and kFault), which returns to kIdle; start() refuses while anything is latched.
//
// Signals with memory are counted here: cycles in a row without complete feedback (a SYNC period the loop
// skipped counts as one), cycles in a row whose targets were refused; they become faults at
// max_missing_cycles. Cycles in a row whose tracking error exceeds max_tracking_error_m become
// kTrackingErrorExceeded at tracking_error_cycles, cycles in a row whose allocation limited u become
// kSaturatedTooLong at saturation_cycles (0: not supervised). Controller outputs are classified (non-finite: fault; near-singular (27), DFL's vx
// floor: warnings).
//
// Every transition and every report goes to the observer, in order (the log of a run); no heap, no text.
#pragma once

#include <cstdint>

#include "app/fault.hpp"
#include "control/tracking_controller.hpp"

namespace skid::app {

enum class SupervisorState : std::uint8_t { kIdle = 0, kStartup, kReady, kTracking, kStopping, kStopped, kFault };

/// Why a stop began.
enum class StopCause : std::uint8_t { kNone = 0, kEndOfRun, kRequest, kFault };

struct SupervisorEvent {
  enum class Kind : std::uint8_t { kTransition, kFault, kReset };
  Kind kind = Kind::kTransition;
  SupervisorState from = SupervisorState::kIdle;
  SupervisorState to = SupervisorState::kIdle;
  FaultRecord fault;       ///< kFault: the record
  StopCause cause = StopCause::kNone;  ///< kTransition into kStopping: why
  std::uint64_t time_us = 0;
};

class SupervisorObserver {
 public:
  virtual void on_supervisor_event(const SupervisorEvent& e) = 0;

 protected:
  ~SupervisorObserver() = default;
};

/// The bounds of the signals with memory.
struct SupervisionLimits {
  std::uint32_t max_missing_cycles = 3;     ///< cycles in a row without feedback / with refused targets
  double max_tracking_error_m = 1.0;        ///< |z - p_r| beyond this ...
  std::uint32_t tracking_error_cycles = 0;  ///< ... for this many cycles in a row: kTrackingErrorExceeded (0: off)
  std::uint32_t saturation_cycles = 0;      ///< cycles in a row with a limit flag: kSaturatedTooLong (0: off)
};

class Supervisor {
 public:
  void configure(std::uint32_t max_missing_cycles) { limits_.max_missing_cycles = max_missing_cycles; }
  void configure(const SupervisionLimits& limits) { limits_ = limits; }
  const SupervisionLimits& limits() const { return limits_; }
  void set_observer(SupervisorObserver* observer) { observer_ = observer; }

  /// kIdle -> kStartup; false (nothing changes) in any other state or while a fault is latched.
  bool start(std::uint64_t now_us);
  /// kStartup -> kReady: every drive is enabled, torque not yet commanded.
  void startup_complete(std::uint64_t now_us);
  /// kReady -> kTracking: the run started (t = 0); cycle() counts from here.
  void tracking_started(std::uint64_t now_us);
  /// The control cycle the following reports belong to.
  void set_cycle(std::uint64_t k) { cycle_ = k; }

  /// A fault or warning. Returns its reaction (the table's). Latches it; a stopping reaction in kStartup,
  /// kReady or kTracking enters kStopping, in kStopping it may escalate the stop (stop_reaction()); after the
  /// stop (kStopped, kFault, kIdle) it is recorded only.
  Reaction report(FaultCode code, std::uint8_t node, std::uint32_t detail, std::uint32_t aux, std::uint64_t now_us);
  /// A stop without a fault (end of run, a stop request): a controlled stop. Ignored unless active and not
  /// stopping already.
  void begin_stop(StopCause cause, std::uint64_t now_us);
  /// The node has carried out the stop (NMT stop sent): kStopping -> kStopped, or kFault when a fault caused
  /// or joined the stop.
  void stop_finished(std::uint64_t now_us);
  /// Clears the latches and returns to kIdle; false (nothing changes) while active.
  bool reset(std::uint64_t now_us);

  // ---- signals with memory
  /// The cycle's feedback was complete: the in-a-row counters restart.
  void cycle_complete() { missing_in_row_ = 0; }
  /// A SYNC period ended without complete feedback (missing: the feedback bits that did not come).
  /// kFeedbackMissing once max_missing_cycles are missing in a row; the reaction, kWarn before.
  Reaction cycle_missing(std::uint32_t missing, std::uint64_t now_us);
  /// The loop skipped `periods` whole SYNC periods (it was late): each counts as a cycle without feedback;
  /// kSyncStarved at max_missing_cycles in a row.
  Reaction sync_periods_skipped(std::uint64_t periods, std::uint64_t now_us);
  /// The torque targets of a cycle were offered: queued or refused. kTargetsRefused once max_missing_cycles
  /// cycles in a row were refused.
  Reaction targets_offered(bool queued, std::uint64_t now_us);
  /// The controller's output of this cycle: non-finite (status or u) is a fault, near-singular and the vx
  /// floor are warnings.
  Reaction controller_output(control::ControlStatus status, bool u_finite, std::uint64_t now_us);
  /// A control cycle's tracking error |z - p_r| [m] (a non-finite one counts as beyond the bound) and the
  /// allocation's limit flags (LimitFlags::bits(), 0: u followed).
  Reaction tracking(double error_m, std::uint8_t limit_bits, std::uint64_t now_us);
  std::uint32_t tracking_error_in_row() const { return tracking_in_row_; }
  std::uint32_t saturated_in_row() const { return saturated_in_row_; }

  // ---- what it decided
  SupervisorState state() const { return state_; }
  bool active() const {
    return state_ == SupervisorState::kStartup || state_ == SupervisorState::kReady ||
           state_ == SupervisorState::kTracking || state_ == SupervisorState::kStopping;
  }
  bool may_command_torque() const { return state_ == SupervisorState::kTracking; }
  /// The kind of the stop in progress (or of the last one).
  Reaction stop_reaction() const { return stop_reaction_; }
  StopCause stop_cause() const { return stop_cause_; }
  /// True when a fault (not a warning) caused or joined the current / last stop.
  bool faulted() const { return faulted_; }
  /// The first stopping fault since start() (its code is kNone if there was none).
  const FaultRecord& first_fault() const { return first_fault_; }
  /// The last report of any kind.
  const FaultRecord& last_report() const { return last_report_; }
  bool latched(FaultCode code) const { return ((latched_ >> static_cast<unsigned>(code)) & 1u) != 0; }
  std::uint64_t latched_mask() const { return latched_; }
  /// Reports of a code since construction (not cleared by reset()).
  std::uint64_t count(FaultCode code) const { return counts_[static_cast<int>(code)]; }
  std::uint32_t missing_in_row() const { return missing_in_row_; }
  std::uint64_t cycle() const { return cycle_; }
  bool running() const { return running_; }

 private:
  void enter(SupervisorState to, std::uint64_t now_us, StopCause cause = StopCause::kNone);
  void stop_with(Reaction r, StopCause cause, std::uint64_t now_us);

  SupervisorObserver* observer_ = nullptr;
  SupervisionLimits limits_;
  SupervisorState state_ = SupervisorState::kIdle;
  Reaction stop_reaction_ = Reaction::kWarn;
  StopCause stop_cause_ = StopCause::kNone;
  bool faulted_ = false;
  bool running_ = false;
  std::uint64_t cycle_ = 0;
  std::uint64_t latched_ = 0;
  FaultRecord first_fault_;
  FaultRecord last_report_;
  std::uint64_t counts_[kFaultCodeCount] = {};
  std::uint32_t missing_in_row_ = 0;
  std::uint32_t refused_in_row_ = 0;
  std::uint32_t tracking_in_row_ = 0;
  std::uint32_t saturated_in_row_ = 0;
};

}  // namespace skid::app

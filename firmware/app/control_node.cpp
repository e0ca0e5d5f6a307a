#include "app/control_node.hpp"

#include "canopen/301/cob_id.hpp"
#include "canopen/301/nmt.hpp"
#include "model/rigid_body_dynamics.hpp"
#include "model/vehicle_state.hpp"

namespace skid::app {

namespace {

bool finite(double x) { return x == x && x - x == 0.0; }  // false for NaN and +-inf

std::uint32_t clip32(std::uint64_t v) { return v > 0xFFFFFFFFu ? 0xFFFFFFFFu : static_cast<std::uint32_t>(v); }

}  // namespace

config::ConfigError ControlNodeConfig::check() const {
  const config::ConfigError e = startup.check();
  if (!e.ok()) return e;
  if (period_us == 0) return {"period_us", "> 0"};
  if (feedback_deadline_us == 0 || feedback_deadline_us > period_us) return {"feedback_deadline_us", "1..period_us"};
  if (max_missing_cycles == 0) return {"max_missing_cycles", ">= 1"};
  if (!(max_tracking_error_m > 0.0) || !finite(max_tracking_error_m)) return {"max_tracking_error_m", "finite, > 0"};
  if (const config::ConfigError m = motor.check(); !m.ok()) return m;
  if (const config::ConfigError a = allocation.check(); !a.ok()) return a;
  if (const config::ConfigError g = governor.check(); !g.ok()) return g;
  if (stop_timeout_us == 0) return {"stop_timeout_us", "> 0"};
  if (!(braking.decel_mps2 > 0.0) || !finite(braking.decel_mps2)) return {"braking.decel_mps2", "finite, > 0"};
  if (!(braking.yaw_decel_radps2 > 0.0) || !finite(braking.yaw_decel_radps2))
    return {"braking.yaw_decel_radps2", "finite, > 0"};
  if (!(braking.standstill_mps > 0.0) || !finite(braking.standstill_mps)) return {"braking.standstill_mps", "finite, > 0"};
  if (!(braking.standstill_radps > 0.0) || !finite(braking.standstill_radps))
    return {"braking.standstill_radps", "finite, > 0"};
  if (decel_timeout_us == 0) return {"decel_timeout_us", "> 0"};
  return {};
}

const char* to_string(NodePhase p) {
  switch (p) {
    case NodePhase::kIdle: return "idle";
    case NodePhase::kStartup: return "startup";
    case NodePhase::kRunning: return "running";
    case NodePhase::kFinished: return "finished";
    case NodePhase::kFailed: return "failed";
    case NodePhase::kStopping: return "stopping";
    case NodePhase::kStopped: return "stopped";
  }
  return "?";
}

std::size_t receive_filters(const canopen::RobotBusLayout& l, hal::CanFilter* out, std::size_t capacity) {
  std::size_t n = 0;
  const auto add = [&](std::uint32_t id) {
    if (n < capacity) out[n++] = hal::CanFilter::standard(id);
  };
  std::uint8_t nodes[canopen::kWheelCount + 1];
  for (int w = 0; w < canopen::kWheelCount; ++w) nodes[w] = l.drive_node[w];
  nodes[canopen::kWheelCount] = l.localization_node;
  for (const std::uint8_t node : nodes) {
    add(canopen::cob_id(canopen::function_code::kHeartbeat, node));
    add(canopen::cob_id(canopen::function_code::kEmcy, node));
    add(canopen::cob_id(canopen::function_code::kSdoServerToClient, node));
  }
  for (int w = 0; w < canopen::kWheelCount; ++w) add(l.drive_tpdo1_cob_id(w));
  add(l.localization_tpdo1_cob_id());
  add(l.localization_tpdo2_cob_id());
  return n;
}

ControlNode::ControlNode(const ControlNodeConfig& config, const model::VehicleParams<double>& vehicle,
                         const trajectory::AnyTrajectory<double>& trajectory,
                         control::TrackingController<double>& controller, canopen::FrameSink& sink)
    : config_(config),
      vehicle_(vehicle),
      trajectory_(trajectory),
      controller_(controller),
      startup_(config.startup),
      tx_(sink, counters_.tx_refused) {
  canopen::SyncConfig sc;
  sc.cob_id = config_.startup.layout.sync_cob_id;
  sc.period_us = config_.period_us;
  sc.counter_overflow = config_.startup.layout.sync_counter_overflow;
  sync_.configure(sc);
  const auto& l = config_.startup.layout;
  for (int w = 0; w < canopen::kWheelCount; ++w) emcy_.add_node(l.drive_node[w]);
  emcy_.add_node(l.localization_node);
  // The governor's feed-forward table over the run's span of reference time (start-up work, no heap).
  const double period_s = static_cast<double>(config_.period_us) * 1e-6;
  governor_.init(config_.governor, config_.governor_envelope, trajectory_.get(),
                 static_cast<double>(config_.cycles) * period_s, period_s);
  master_heartbeat_.configure(l.master_node, l.master_heartbeat_ms);
  SupervisionLimits limits;
  limits.max_missing_cycles = config_.max_missing_cycles;
  limits.max_tracking_error_m = config_.max_tracking_error_m;
  limits.tracking_error_cycles = config_.tracking_error_cycles;
  limits.saturation_cycles = config_.saturation_cycles;
  supervisor_.configure(limits);
}

void ControlNode::start(std::uint64_t now_us) {
  if (active() || !supervisor_.start(now_us)) return;
  poll_us_ = now_us;
  counters_ = NodeCounters{};
  refused_reported_ = 0;
  bus_state_ = hal::CanBusState::kErrorActive;  // a bus still bus-off fails at the loop's next report
  bus_state_since_us_ = now_us;
  config_error_ = {};
  running_ = false;
  sync_number_ = 0;
  cycle_done_ = true;
  period_ended_ = false;
  stop_requested_ = false;
  network_started_ = false;
  heartbeat_on_ = false;
  sync_missed_seen_ = sync_.missed();
  skipped_reported_ = 0;
  sw_seen_ = 0;
  heard_prev_ = 0;
  stop_ = StopSequence{};
  heartbeat_.clear_nodes();
  emcy_.reset();
  theta_.reset();
  phase_ = NodePhase::kStartup;
  if (const config::ConfigError e = config_.check(); !e.ok()) {
    config_error_ = e;
    report(FaultCode::kConfigInvalid, 0, 0, 0, now_us);
    return;
  }
  heartbeat_on_ = true;
  master_heartbeat_.start(now_us);
  startup_.start(now_us, tx_);
  if (startup_.failed()) report_startup_error(now_us);
  report_refused(now_us);
}

bool ControlNode::reset(std::uint64_t now_us) {
  if (active()) return false;
  if (!supervisor_.reset(now_us)) return false;
  phase_ = NodePhase::kIdle;
  return true;
}

void ControlNode::request_stop(std::uint64_t now_us) {
  if (!active() || stop_requested_) return;
  stop_requested_ = true;
  if (running_) return;  // the next complete feedback logs the final record, then the stop begins (run_cycle)
  supervisor_.begin_stop(StopCause::kRequest, now_us);
  follow_supervisor(now_us);
  report_refused(now_us);
}

void ControlNode::report_sync_late(std::uint64_t late_us, std::uint64_t now_us) {
  if (active()) report(FaultCode::kSyncLate, 0, clip32(late_us), 0, now_us);
}

std::uint64_t ControlNode::next_deadline_us() const {
  std::uint64_t due = sync_.running() ? sync_.next_due_us() : poll_us_ + kStartupPollUs;
  if (heartbeat_on_ && active() && master_heartbeat_.next_due_us() < due) due = master_heartbeat_.next_due_us();
  return due;
}

bool ControlNode::awaiting() const {
  if (!active()) return false;
  if (phase_ == NodePhase::kStartup) {
    const canopen::StartupPhase p = startup_.phase();
    if (p == canopen::StartupPhase::kWaitBootUp || p == canopen::StartupPhase::kConfigure) return true;
  }
  return sync_number_ > 0 && !cycle_done_ && !period_ended_;
}

void ControlNode::end_of_period(std::uint8_t sync_counter) {
  if (active() && sync_number_ > 0 && sync_counter == sync_.last_counter()) period_ended_ = true;
}

// ---- reports and the stop ---------------------------------------------------------------------------

void ControlNode::report(FaultCode code, std::uint8_t node, std::uint32_t detail, std::uint32_t aux,
                         std::uint64_t now_us) {
  supervisor_.report(code, node, detail, aux, now_us);
  follow_supervisor(now_us);
}

void ControlNode::report_refused(std::uint64_t now_us) {
  if (counters_.tx_refused == refused_reported_) return;
  const std::uint64_t n = counters_.tx_refused - refused_reported_;
  refused_reported_ = counters_.tx_refused;
  supervisor_.report(FaultCode::kFrameRefused, 0, tx_.last_refused_id(), clip32(n), now_us);  // a warning
}

void ControlNode::report_startup_error(std::uint64_t now_us) {
  const canopen::StartupError& e = startup_.error();
  const std::uint32_t object = object_aux(e.index, e.sub);
  switch (e.kind) {
    case canopen::StartupErrorKind::kBootUpTimeout: report(FaultCode::kBootUpTimeout, e.node, 0, 0, now_us); return;
    case canopen::StartupErrorKind::kSdoFailed:
      // aux: the object, and in bits 24..31 how the transfer ended (canopen::SdoStatus)
      report(FaultCode::kSdoFailed, e.node, e.abort_code, object | (static_cast<std::uint32_t>(e.sdo_status) << 24),
             now_us);
      return;
    case canopen::StartupErrorKind::kObjectMissing: report(FaultCode::kObjectMissing, e.node, e.abort_code, object, now_us); return;
    case canopen::StartupErrorKind::kRatedTorqueZero: report(FaultCode::kRatedTorqueZero, e.node, 0, object, now_us); return;
    case canopen::StartupErrorKind::kEnableTimeout:
      report(FaultCode::kEnableTimeout, e.node, static_cast<std::uint32_t>(e.drive_state), 0, now_us);
      return;
    case canopen::StartupErrorKind::kMaxTorqueRange: report(FaultCode::kMaxTorqueRange, e.node, e.value, object, now_us); return;
    case canopen::StartupErrorKind::kValueOutOfRange: report(FaultCode::kValueOutOfRange, e.node, e.value, object, now_us); return;
    case canopen::StartupErrorKind::kScriptOverflow: report(FaultCode::kScriptOverflow, e.node, 0, 0, now_us); return;
    case canopen::StartupErrorKind::kInvalidConfig:
    case canopen::StartupErrorKind::kNone:
      config_error_ = config_.startup.check();
      report(FaultCode::kConfigInvalid, 0, 0, 0, now_us);
      return;
  }
}

bool ControlNode::follow_startup(std::uint64_t now_us) {
  report_skipped_objects(now_us);
  if (startup_.failed()) {
    report_startup_error(now_us);
    report_refused(now_us);
    return false;
  }
  if (startup_.sync_required() && !sync_.running()) {
    sync_.start(now_us);
    network_started_ = true;
  }
  // Only a drive's statusword frame makes the sequencer operational; the supervisor's transition is idempotent.
  if (startup_.operational()) supervisor_.startup_complete(now_us);
  return true;
}

void ControlNode::report_skipped_objects(std::uint64_t now_us) {
  for (; skipped_reported_ < startup_.skipped_count(); ++skipped_reported_) {
    const canopen::SkippedObject& s = startup_.skipped()[skipped_reported_];
    report(FaultCode::kObjectSkipped, s.node, s.abort_code, object_aux(s.index, s.sub), now_us);
  }
}

std::uint8_t ControlNode::drives_that_may_apply_torque() const {
  std::uint8_t m = 0;
  for (int w = 0; w < canopen::kWheelCount; ++w) {
    const std::uint8_t bit = static_cast<std::uint8_t>(1u << w);
    if ((sw_seen_ & bit) == 0 || !drive_may_apply_torque(last_sw_[w])) continue;
    if (heartbeat_.timed_out(config_.startup.layout.drive_node[w])) continue;  // it cannot report
    m = static_cast<std::uint8_t>(m | bit);
  }
  return m;
}

void ControlNode::follow_supervisor(std::uint64_t now_us) {
  if (supervisor_.state() != SupervisorState::kStopping) return;
  if (phase_ != NodePhase::kStopping) {
    phase_ = NodePhase::kStopping;
    const std::uint8_t watch = drives_that_may_apply_torque();
    // A controlled stop of a running robot whose drives may apply torque brakes it first.
    const bool brake = running_ && watch != 0 && supervisor_.stop_reaction() == Reaction::kControlledStop &&
                       sync_.running();
    stop_.begin(supervisor_.stop_reaction(), watch, now_us, config_.stop_timeout_us,
                config_.startup.controlword_retry_us, brake ? config_.decel_timeout_us : 0);
    if (stop_.decelerating()) {
      brake_step(now_us);  // from the latest feedback; the next ones follow at each complete feedback
    } else {
      send_zero_targets(hal::kNoTxDeadline);
    }
    if (!stop_.decelerating()) {
      // The period in progress is complete once the drives heard in the previous one have reported.
      const std::uint8_t awaited = static_cast<std::uint8_t>(heard_prev_ & stop_.watched());
      cycle_done_ = sync_number_ == 0 || (feedback_ & awaited) == awaited;
    }
  } else {
    stop_.escalate(supervisor_.stop_reaction(), now_us);
  }
  step_stop(now_us);
}

void ControlNode::step_stop(std::uint64_t now_us) {
  if (phase_ != NodePhase::kStopping) return;
  stop_.update(now_us);
  if (const std::uint8_t due = stop_.take_commands(now_us); due != 0) {
    const std::uint16_t cw = canopen::controlword_of(stop_.drive_command());
    for (int w = 0; w < canopen::kWheelCount; ++w)
      if ((due >> w) & 1u) tx_.send(canopen::encode_controlword_rpdo(config_.startup.layout, w, cw), hal::kNoTxDeadline);
  }
  // A bus-off controller neither sends nor receives: no drive can confirm, the drives' own loss-of-master
  // reaction (0x1016 / 0x6007, the target RPDO's deadline) stops them.
  if (stop_.done() || bus_state_ == hal::CanBusState::kBusOff) finish_stop(now_us);
}

void ControlNode::finish_stop(std::uint64_t now_us) {
  const auto& layout = config_.startup.layout;
  const std::uint8_t unconfirmed = stop_.unconfirmed();
  if (unconfirmed != 0) {
    supervisor_.report(FaultCode::kStopUnconfirmed, 0, unconfirmed, 0, now_us);
    // Its reaction: disable voltage to the drives that did not report, before the NMT stop (unless that was
    // the stop's command already).
    if (stop_.kind() != Reaction::kDisableVoltage) {
      const std::uint16_t cw = canopen::controlword_of(canopen::Cia402Command::kDisableVoltage);
      for (int w = 0; w < canopen::kWheelCount; ++w)
        if ((unconfirmed >> w) & 1u) tx_.send(canopen::encode_controlword_rpdo(layout, w, cw), hal::kNoTxDeadline);
    }
  }
  sync_.stop();
  tx_.send(canopen::encode_nmt(canopen::NmtCommand::kStop, 0), hal::kNoTxDeadline);
  const StopCause cause = supervisor_.stop_cause();
  supervisor_.stop_finished(now_us);
  if (supervisor_.state() == SupervisorState::kFault) {
    phase_ = NodePhase::kFailed;
  } else {
    phase_ = cause == StopCause::kEndOfRun ? NodePhase::kFinished : NodePhase::kStopped;
  }
}

bool ControlNode::send_targets(const std::int16_t permille[canopen::kWheelCount], std::uint64_t tx_deadline_us,
                               hal::CanFrame* shared) {
  const auto& layout = config_.startup.layout;
  const std::uint8_t own = startup_.own_target_mask();
  const hal::CanFrame f = canopen::encode_torque_targets_raw(layout, permille);
  if (shared != nullptr) *shared = f;
  bool queued = true;
  if (own != 0x0F) queued = tx_.send(f, tx_deadline_us) && queued;
  for (int w = 0; w < canopen::kWheelCount; ++w)
    if ((own >> w) & 1u) queued = tx_.send(canopen::encode_own_target(layout, w, permille[w]), tx_deadline_us) && queued;
  return queued;
}

void ControlNode::send_zero_targets(std::uint64_t tx_deadline_us) {
  const std::int16_t zero[canopen::kWheelCount] = {0, 0, 0, 0};
  send_targets(zero, tx_deadline_us, nullptr);
}

control::Allocation<double> ControlNode::allocate_torques(double F1_n, double F2_nm) const {
  double speed[canopen::kWheelCount], cap[canopen::kWheelCount];
  for (int w = 0; w < canopen::kWheelCount; ++w) {
    cap[w] = startup_.torque_limit_nm(w);  // 0x6072 as written to the drive, with the rated torque it reported
    speed[w] = drive_fb_[w].velocity_radps;
  }
  return control::allocate(vehicle_, control::wheel_bounds(config_.motor, speed, cap), F1_n, F2_nm,
                           config_.allocation);
}

void ControlNode::to_permille(const control::Allocation<double>& a, std::int16_t permille[canopen::kWheelCount],
                              bool* saturated) const {
  for (int w = 0; w < canopen::kWheelCount; ++w)
    permille[w] = canopen::torque_to_permille(a.torque.nm[w], startup_.rated_torque_nm(w), saturated);
}

void ControlNode::brake_step(std::uint64_t now_us) {
  if (control::at_standstill(config_.braking, loc_.vx_mps, loc_.omega_radps)) {
    send_zero_targets(hal::kNoTxDeadline);
    stop_.standstill_reached(now_us);
    return;
  }
  const double T_s = static_cast<double>(config_.period_us) * 1e-6;
  const math::Vec2<double> u = control::braking_demand(vehicle_, config_.braking, loc_.vx_mps, loc_.omega_radps, T_s);
  std::int16_t permille[canopen::kWheelCount];
  to_permille(allocate_torques(u[0], u[1]), permille, nullptr);
  send_targets(permille, sync_.next_due_us(), nullptr);  // stale once the next SYNC is due
  ++counters_.braking_cycles;
}

void ControlNode::on_braking_feedback(const hal::CanFrame& frame, bool drive_feedback, int wheel,
                                      const canopen::DriveFeedback& fb, std::uint64_t now_us) {
  if (drive_feedback) {
    drive_fb_[wheel] = fb;
    feedback_ = static_cast<std::uint8_t>(feedback_ | (1u << wheel));
    stop_.on_statusword(wheel, fb.statusword);
    if (canopen::decode_statusword(fb.statusword) != canopen::Cia402State::kOperationEnabled) {
      report(FaultCode::kDriveLeftOperationEnabled, config_.startup.layout.drive_node[wheel], fb.statusword, 0, now_us);
      step_stop(now_us);
      return;
    }
  } else if (take_pose(frame, now_us)) {
    if (!active()) return;
  } else if (canopen::decode_localization_twist(config_.startup.layout, frame, loc_, &theta_bam_)) {
    feedback_ |= feedback_bit::kLocalizationTwist;
  } else {
    return;
  }
  if (feedback_ != feedback_bit::kComplete) return;
  cycle_done_ = true;
  supervisor_.cycle_complete();
  brake_step(now_us);
  step_stop(now_us);
}

// ---- frames and time --------------------------------------------------------------------------------

bool ControlNode::take_pose(const hal::CanFrame& frame, std::uint64_t now_us) {
  canopen::LocalizationState pose = loc_;
  if (!canopen::decode_localization_pose(config_.startup.layout, frame, pose)) return false;
  if (pose.fix) {
    loc_ = pose;
    feedback_ |= feedback_bit::kLocalizationPose;
  } else {
    // No valid estimate: the pose is not used and the cycle lacks it (max_missing_cycles in a row: kFeedbackMissing).
    ++counters_.localization_no_fix;
    report(FaultCode::kLocalizationNoFix, config_.startup.layout.localization_node, 0, 0, now_us);
  }
  return true;
}

void ControlNode::on_heartbeat_event(const canopen::HeartbeatEvent& ev, std::uint64_t now_us) {
  if (phase_ != NodePhase::kRunning) return;
  if (ev.kind == canopen::HeartbeatEventKind::kBootUp) {
    report(FaultCode::kNodeRebooted, ev.node, 0, 0, now_us);
  } else if ((ev.kind == canopen::HeartbeatEventKind::kStateChanged || ev.kind == canopen::HeartbeatEventKind::kResumed) &&
             ev.state != canopen::NmtState::kOperational) {
    report(FaultCode::kNodeStateChanged, ev.node, static_cast<std::uint32_t>(ev.state), 0, now_us);
  }
}

void ControlNode::on_frame(const hal::CanFrame& frame, std::uint64_t now_us) {
  if (!active()) return;
  const auto& layout = config_.startup.layout;

  if (emcy_.on_frame(frame, now_us)) {
    ++counters_.emcy;
    const std::uint8_t node = canopen::node_of(frame.identifier());
    if (const canopen::EmcyRecord* r = emcy_.record(node)) {
      if (r->last_dlc < 8) {
        ++counters_.short_emcy;
        report(FaultCode::kShortEmcy, node, r->last_dlc, 0, now_us);
      }
      if (r->last.error_code != 0) report(FaultCode::kEmcy, node, r->last.error_code, r->last.error_register, now_us);
    }
    report_refused(now_us);
    return;
  }
  if (running_) {
    canopen::HeartbeatEvent ev;
    if (heartbeat_.on_frame(frame, now_us, &ev)) {
      on_heartbeat_event(ev, now_us);
      report_refused(now_us);
      return;
    }
  } else if (phase_ == NodePhase::kStartup && startup_.phase() != canopen::StartupPhase::kWaitBootUp) {
    // A node that boots again after its boot-up was seen has lost its configuration.
    canopen::HeartbeatMessage hb;
    if (canopen::decode_heartbeat(frame, hb) && hb.state == canopen::NmtState::kBootUp &&
        (layout.wheel_of_node(hb.node) >= 0 || hb.node == layout.localization_node)) {
      report(FaultCode::kNodeRebooted, hb.node, 0, 0, now_us);
      report_refused(now_us);
      return;
    }
  }

  // A drive's TPDO1 is decoded once, here: the sequencer's enable phase, the stop and the cycle all use it.
  double rated[canopen::kWheelCount];
  for (int w = 0; w < canopen::kWheelCount; ++w) rated[w] = startup_.rated_torque_nm(w);
  int wheel = -1;
  canopen::DriveFeedback fb;
  const bool drive_feedback = canopen::decode_drive_feedback(layout, frame, rated, wheel, fb);
  if (drive_feedback) {
    last_sw_[wheel] = fb.statusword;
    sw_seen_ = static_cast<std::uint8_t>(sw_seen_ | (1u << wheel));
  }

  if (phase_ == NodePhase::kStartup) {
    if (drive_feedback) {
      startup_.on_drive_statusword(wheel, fb.statusword, now_us, tx_);
    } else {
      startup_.on_frame(frame, now_us, tx_);
    }
    if (!follow_startup(now_us)) return;
  }

  if (phase_ == NodePhase::kStopping && stop_.decelerating() && sync_number_ > 0 && !cycle_done_) {
    on_braking_feedback(frame, drive_feedback, wheel, fb, now_us);
    report_refused(now_us);
    return;
  }
  if (phase_ == NodePhase::kStopping) {
    if (drive_feedback && sync_number_ > 0) {
      feedback_ = static_cast<std::uint8_t>(feedback_ | (1u << wheel));
      const std::uint8_t awaited = static_cast<std::uint8_t>(heard_prev_ & stop_.watched());
      if ((feedback_ & awaited) == awaited) cycle_done_ = true;
      stop_.on_statusword(wheel, fb.statusword);
      step_stop(now_us);
    }
    report_refused(now_us);
    return;
  }

  if (sync_number_ == 0 || cycle_done_) {
    report_refused(now_us);
    return;
  }
  if (drive_feedback) {
    drive_fb_[wheel] = fb;
    feedback_ = static_cast<std::uint8_t>(feedback_ | (1u << wheel));
    if (running_ && canopen::decode_statusword(fb.statusword) != canopen::Cia402State::kOperationEnabled) {
      report(FaultCode::kDriveLeftOperationEnabled, layout.drive_node[wheel], fb.statusword, 0, now_us);
      if (phase_ == NodePhase::kStopping) {
        stop_.on_statusword(wheel, fb.statusword);
        step_stop(now_us);
      }
      report_refused(now_us);
      return;
    }
  } else if (take_pose(frame, now_us)) {
    if (!active()) return;
  } else if (canopen::decode_localization_twist(layout, frame, loc_, &theta_bam_)) {
    feedback_ |= feedback_bit::kLocalizationTwist;
  } else {
    return;
  }
  if (feedback_ != feedback_bit::kComplete) return;
  if (!running_ && phase_ == NodePhase::kStartup && startup_.operational()) {
    running_ = true;
    k0_sync_ = sync_number_;
    phase_ = NodePhase::kRunning;
    supervisor_.tracking_started(now_us);
    const std::uint64_t timeout_us = static_cast<std::uint64_t>(layout.heartbeat_timeout_ms) * 1000u;
    for (int w = 0; w < canopen::kWheelCount; ++w) heartbeat_.add_node(layout.drive_node[w], timeout_us);
    heartbeat_.add_node(layout.localization_node, timeout_us);
  }
  if (running_) {
    run_cycle(now_us);
  } else {
    cycle_done_ = true;  // an enable-phase SYNC: the sequencer has seen the statuswords
  }
  report_refused(now_us);
}

void ControlNode::on_time(std::uint64_t now_us) {
  poll_us_ = now_us;
  if (!active()) return;
  if (heartbeat_on_ &&
      master_heartbeat_.process(now_us, network_started_ ? canopen::NmtState::kOperational : canopen::NmtState::kPreOperational,
                                tx_) > 0)
    ++counters_.master_heartbeats;
  if (phase_ == NodePhase::kStartup) {
    startup_.process(now_us, tx_);
    if (!follow_startup(now_us)) return;
  }
  if (running_ && active()) {
    canopen::HeartbeatEvent ev[canopen::kWheelCount + 1];
    const int n = heartbeat_.check_timeouts(now_us, ev, canopen::kWheelCount + 1);
    for (int i = 0; i < n; ++i) {
      if (ev[i].kind != canopen::HeartbeatEventKind::kTimeout) continue;
      ++counters_.heartbeat_timeouts;
      const int w = config_.startup.layout.wheel_of_node(ev[i].node);
      if (w >= 0) stop_.unwatch(static_cast<std::uint8_t>(1u << w));
      report(FaultCode::kHeartbeatTimeout, ev[i].node, 0, 0, now_us);
    }
  }
  if (active() && sync_.running() && now_us >= sync_.next_due_us()) send_sync(now_us);
  step_stop(now_us);  // the stop's bound and its repeated commands
  report_refused(now_us);
}

void ControlNode::on_bus_state(hal::CanBusState state, std::uint64_t now_us) {
  if (state == bus_state_) return;
  bus_state_ = state;
  bus_state_since_us_ = now_us;
  if (state == hal::CanBusState::kErrorPassive) {
    ++counters_.error_passive;
    if (active()) report(FaultCode::kErrorPassive, 0, 0, 0, now_us);
  }
  if (state == hal::CanBusState::kBusOff) {
    ++counters_.bus_off;
    if (active()) report(FaultCode::kBusOff, 0, 0, 0, now_us);
  }
  report_refused(now_us);
}

void ControlNode::send_sync(std::uint64_t now_us) {
  if (sync_number_ > 0) {
    heard_prev_ = static_cast<std::uint8_t>(feedback_ & 0x0F);
    if (!cycle_done_ && phase_ != NodePhase::kStopping) {
      ++counters_.missing_feedback;
      if (running_ && stop_requested_) {
        // The stop was requested and the cycle that would have logged it never completed: stop without it.
        supervisor_.begin_stop(StopCause::kRequest, now_us);
        follow_supervisor(now_us);
      } else if (running_) {
        const std::uint32_t missing = static_cast<std::uint32_t>(feedback_bit::kComplete & ~feedback_);
        supervisor_.cycle_missing(missing, now_us);
        follow_supervisor(now_us);
      }
      if (!active()) return;
    } else if (!cycle_done_ && stop_.decelerating()) {
      // The braking needs the feedback as the control cycles do: missing it max_missing_cycles in a row is
      // kFeedbackMissing, which turns the stop into a quick stop.
      ++counters_.missing_feedback;
      supervisor_.cycle_missing(static_cast<std::uint32_t>(feedback_bit::kComplete & ~feedback_), now_us);
      follow_supervisor(now_us);
      if (!active()) return;
    }
  }
  if (sync_.process(now_us, tx_) == 0) return;
  const std::uint64_t skipped = sync_.missed() - sync_missed_seen_;
  sync_missed_seen_ = sync_.missed();
  ++sync_number_;
  ++counters_.syncs_sent;
  last_sync_us_ = now_us;
  feedback_ = 0;
  cycle_done_ = false;
  period_ended_ = false;
  if (running_) supervisor_.set_cycle(sync_number_ - k0_sync_);
  if (skipped > 0) {
    counters_.sync_skipped += skipped;
    if (phase_ == NodePhase::kRunning) {
      supervisor_.sync_periods_skipped(skipped, now_us);
      follow_supervisor(now_us);
    }
  }
  if (phase_ == NodePhase::kStopping && stop_.decelerating()) {
    cycle_done_ = false;  // the braking targets follow the period's complete feedback (on_braking_feedback)
  } else if (phase_ == NodePhase::kStopping) {
    // Zero targets every period (they keep the drives' target deadline fed while they stop), and the period
    // is complete once the drives still watched that reported in the last one have reported.
    send_zero_targets(hal::kNoTxDeadline);
    cycle_done_ = (heard_prev_ & stop_.watched()) == 0;
  }
}

void ControlNode::run_cycle(std::uint64_t now_us) {
  const auto& layout = config_.startup.layout;
  cycle_done_ = true;
  supervisor_.cycle_complete();
  ++counters_.cycles;
  const double T_s = static_cast<double>(config_.period_us) * 1e-6;

  CycleRecord r;
  r.k = sync_number_ - k0_sync_;
  r.t_s = static_cast<double>(r.k) * T_s;
  r.feedback = feedback_;
  r.late = now_us - last_sync_us_ > config_.feedback_deadline_us;
  if (r.late) ++counters_.late_feedback;
  for (int w = 0; w < canopen::kWheelCount; ++w) r.statusword[w] = drive_fb_[w].statusword;
  const double theta = theta_.update(theta_bam_);
  r.measured << loc_.x_m, loc_.y_m, theta, loc_.vx_mps, loc_.vy_mps, loc_.omega_radps;
  if (r.k == 0) {
    governor_.reset();
    actuation_ = control::Actuation<double>{};
    actuation_.bounded = config_.motor.enabled;
  }
  const Eigen::Vector3d z = model::point_pose(vehicle_, r.measured);  // the pose (z, theta) of section 2.2
  if (governor_.enabled()) {
    r.s_s = governor_.state().s;
    r.sdot = governor_.state().sdot;
    r.ref = governor_.update(r.t_s, z.head<2>(), actuation_.limits);
  } else {
    r.s_s = r.t_s;
    r.ref = trajectory_.sample(r.t_s);
  }
  supervisor_.set_cycle(r.k);
  // The tracking error the supervisor judges: against the reference the controller is given (with the
  // governor, p_r(s): the lag t - s is the governor's deliberate slowing, not an error of the loop).
  r.tracking_error_m = (z.head<2>() - r.ref.p.head<2>()).norm();

  if (r.k >= config_.cycles || stop_requested_) {
    r.final = true;
    r.stop = r.k < config_.cycles;
    r.control = controller_.evaluate(r.ref, r.measured, controller_.state(), nullptr);
    if (observer_ != nullptr) observer_->on_cycle(r);
    supervisor_.begin_stop(r.stop ? StopCause::kRequest : StopCause::kEndOfRun, now_us);
    follow_supervisor(now_us);
    return;
  }
  if (r.k == 0) controller_.reset(r.ref, r.measured);
  r.control = controller_.step(r.ref, r.measured, T_s, actuation_);
  // The supervisor judges the output before it reaches the drives: a non-finite one stops the robot.
  if (stops(supervisor_.controller_output(r.control.status, finite(r.control.u[0]) && finite(r.control.u[1]), now_us))) {
    if (observer_ != nullptr) observer_->on_cycle(r);
    follow_supervisor(now_us);
    return;
  }

  // u -> wheel torques within the envelope at the reported wheel speeds and 0x6072 (eq. 9).
  // The yaw-rate guard first (control/wheel_allocation.hpp): above the limit no moment that turns faster.
  const control::YawGuard<double> guard =
      control::limit_yaw_rate(vehicle_, r.control.u[1], r.measured[5], T_s, config_.allocation);
  control::Allocation<double> a = allocate_torques(r.control.u[0], guard.F2_nm);
  a.u_demanded = r.control.u;
  a.limits.F2_left = a.limits.F2_left || guard.limits.F2_left;
  a.limits.F2_right = a.limits.F2_right || guard.limits.F2_right;
  r.u_achieved = a.u;
  r.limits = a.limits;
  r.torque_clamped = a.limits.any();
  if (r.torque_clamped) ++counters_.torque_clamps;
  actuation_.valid = true;
  actuation_.u_commanded = r.control.u;
  actuation_.u_achieved = a.u;
  actuation_.limits = a.limits;
  std::int16_t permille[canopen::kWheelCount];
  to_permille(a, permille, &r.torque_saturated);
  hal::CanFrame f;
  const bool queued = send_targets(permille, sync_.next_due_us(), &f);  // stale once the next SYNC is due
  ++counters_.targets_sent;
  last_targets_us_ = now_us;
  canopen::decode_torque_targets_raw(layout, f, permille);
  for (int w = 0; w < canopen::kWheelCount; ++w)
    r.torque_command.nm[w] = canopen::permille_to_torque(permille[w], startup_.rated_torque_nm(w));
  if (observer_ != nullptr) observer_->on_cycle(r);
  supervisor_.targets_offered(queued, now_us);
  supervisor_.tracking(r.tracking_error_m, a.limits.bits(), now_us);
  follow_supervisor(now_us);
}

}  // namespace skid::app

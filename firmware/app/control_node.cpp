#include "app/control_node.hpp"

#include "canopen/301/cob_id.hpp"
#include "canopen/301/nmt.hpp"
#include "model/rigid_body_dynamics.hpp"
#include "model/vehicle_state.hpp"

namespace skid::app {

namespace {

/// Bounded text builder for the failure reason (no stdio in the core).
class Text {
 public:
  Text(char* buf, std::size_t cap) : buf_(buf), cap_(cap) { buf_[0] = '\0'; }
  Text& str(const char* s) {
    while (s != nullptr && *s != '\0') put(*s++);
    return *this;
  }
  Text& dec(std::uint64_t v) {
    char tmp[24];
    int n = 0;
    do {
      tmp[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0) put(tmp[--n]);
    return *this;
  }
  Text& hex(std::uint32_t v, int digits) {
    put('0');
    put('x');
    for (int i = digits - 1; i >= 0; --i) put("0123456789ABCDEF"[(v >> (4 * i)) & 0xFu]);
    return *this;
  }

 private:
  void put(char c) {
    if (len_ + 1 < cap_) {
      buf_[len_++] = c;
      buf_[len_] = '\0';
    }
  }
  char* buf_;
  std::size_t cap_;
  std::size_t len_ = 0;
};

}  // namespace

config::ConfigError ControlNodeConfig::check() const {
  const config::ConfigError e = startup.check();
  if (!e.ok()) return e;
  if (period_us == 0) return {"period_us", "> 0"};
  if (feedback_deadline_us == 0 || feedback_deadline_us > period_us) return {"feedback_deadline_us", "1..period_us"};
  if (max_missing_cycles == 0) return {"max_missing_cycles", ">= 1"};
  if (const config::ConfigError m = motor.check(); !m.ok()) return m;
  if (const config::ConfigError a = allocation.check(); !a.ok()) return a;
  if (const config::ConfigError g = governor.check(); !g.ok()) return g;
  return {};
}

const char* to_string(NodePhase p) {
  switch (p) {
    case NodePhase::kIdle: return "idle";
    case NodePhase::kStartup: return "startup";
    case NodePhase::kRunning: return "running";
    case NodePhase::kFinished: return "finished";
    case NodePhase::kFailed: return "failed";
  }
  return "?";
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
}

void ControlNode::start(std::uint64_t now_us) {
  poll_us_ = now_us;
  counters_ = NodeCounters{};
  bus_state_ = hal::CanBusState::kErrorActive;  // a bus still bus-off fails at the loop's next report
  bus_state_since_us_ = now_us;
  reason_[0] = '\0';
  running_ = false;
  sync_number_ = 0;
  cycle_done_ = true;
  missing_in_row_ = 0;
  heartbeat_.clear_nodes();
  emcy_.reset();
  theta_.reset();
  if (const config::ConfigError e = config_.check(); !e.ok()) {
    phase_ = NodePhase::kStartup;  // active, so that fail() stops the outputs
    fail("invalid configuration", 0, 0, e.field, e.allowed);
    return;
  }
  phase_ = NodePhase::kStartup;
  startup_.start(now_us, tx_);
  if (startup_.failed()) fail("start-up failed", 0, 0, canopen::to_string(startup_.error().kind));
}

std::uint64_t ControlNode::next_deadline_us() const {
  if (sync_.running()) return sync_.next_due_us();
  return poll_us_ + kStartupPollUs;
}

bool ControlNode::awaiting() const {
  if (!active()) return false;
  if (phase_ == NodePhase::kStartup) {
    const canopen::StartupPhase p = startup_.phase();
    if (p == canopen::StartupPhase::kWaitBootUp || p == canopen::StartupPhase::kConfigure) return true;
  }
  return sync_number_ > 0 && !cycle_done_;
}

void ControlNode::on_frame(const hal::CanFrame& frame, std::uint64_t now_us) {
  if (!active()) return;
  const auto& layout = config_.startup.layout;

  if (emcy_.on_frame(frame, now_us)) {
    ++counters_.emcy;
    const std::uint8_t node = canopen::node_of(frame.identifier());
    const canopen::EmcyRecord* r = emcy_.record(node);
    if (r != nullptr && r->error_active()) fail("EMCY", node, r->last.error_code, nullptr);
    return;
  }
  if (running_) {
    canopen::HeartbeatEvent ev;
    if (heartbeat_.on_frame(frame, now_us, &ev)) return;
  }

  // A drive's TPDO1 is decoded once, here: the sequencer's enable phase and the cycle both use it.
  double rated[canopen::kWheelCount];
  for (int w = 0; w < canopen::kWheelCount; ++w) rated[w] = startup_.rated_torque_nm(w);
  int wheel = -1;
  canopen::DriveFeedback fb;
  const bool drive_feedback = canopen::decode_drive_feedback(layout, frame, rated, wheel, fb);

  if (phase_ == NodePhase::kStartup) {
    if (drive_feedback) {
      startup_.on_drive_statusword(wheel, fb.statusword, now_us, tx_);
    } else {
      startup_.on_frame(frame, now_us, tx_);
    }
    if (startup_.failed()) {
      fail("start-up failed", startup_.error().node, 0, canopen::to_string(startup_.error().kind));
      return;
    }
    if (startup_.sync_required() && !sync_.running()) sync_.start(now_us);
  }

  if (sync_number_ == 0 || cycle_done_) return;
  if (drive_feedback) {
    drive_fb_[wheel] = fb;
    feedback_ = static_cast<std::uint8_t>(feedback_ | (1u << wheel));
    if (running_ && canopen::decode_statusword(fb.statusword) != canopen::Cia402State::kOperationEnabled) {
      fail("drive left operation enabled", layout.drive_node[wheel], fb.statusword,
           canopen::to_string(canopen::decode_statusword(fb.statusword)));
      return;
    }
  } else if (canopen::decode_localization_pose(layout, frame, loc_)) {
    feedback_ |= feedback_bit::kLocalizationPose;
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
    const std::uint64_t timeout_us = static_cast<std::uint64_t>(layout.heartbeat_timeout_ms) * 1000u;
    for (int w = 0; w < canopen::kWheelCount; ++w) heartbeat_.add_node(layout.drive_node[w], timeout_us);
    heartbeat_.add_node(layout.localization_node, timeout_us);
  }
  if (running_) {
    run_cycle(now_us);
  } else {
    cycle_done_ = true;  // an enable-phase SYNC: the sequencer has seen the statuswords
  }
}

void ControlNode::on_time(std::uint64_t now_us) {
  poll_us_ = now_us;
  if (!active()) return;
  if (phase_ == NodePhase::kStartup) {
    startup_.process(now_us, tx_);
    if (startup_.failed()) {
      const canopen::StartupError& e = startup_.error();
      fail("start-up failed", e.node, 0, canopen::to_string(e.kind));
      return;
    }
    if (startup_.sync_required() && !sync_.running()) sync_.start(now_us);
  }
  if (running_) {
    canopen::HeartbeatEvent ev[canopen::kWheelCount + 1];
    const int n = heartbeat_.check_timeouts(now_us, ev, canopen::kWheelCount + 1);
    for (int i = 0; i < n; ++i) {
      if (ev[i].kind != canopen::HeartbeatEventKind::kTimeout) continue;
      ++counters_.heartbeat_timeouts;
      fail("heartbeat timeout", ev[i].node, 0, nullptr);
      return;
    }
  }
  if (sync_.running() && now_us >= sync_.next_due_us()) send_sync(now_us);
}

void ControlNode::on_bus_state(hal::CanBusState state, std::uint64_t now_us) {
  if (state == bus_state_) return;
  bus_state_ = state;
  bus_state_since_us_ = now_us;
  if (state == hal::CanBusState::kErrorPassive) ++counters_.error_passive;
  if (state == hal::CanBusState::kBusOff) {
    ++counters_.bus_off;
    fail("CAN bus-off", 0, 0, nullptr);
  }
}

void ControlNode::send_sync(std::uint64_t now_us) {
  if (sync_number_ > 0 && !cycle_done_) {
    ++counters_.missing_feedback;
    if (running_ && ++missing_in_row_ >= config_.max_missing_cycles) {
      std::uint32_t missing = static_cast<std::uint32_t>(feedback_bit::kComplete & ~feedback_);
      fail("feedback missing", 0, missing, "cycles in a row without complete feedback");
      return;
    }
  }
  if (sync_.process(now_us, tx_) == 0) return;
  ++sync_number_;
  ++counters_.syncs_sent;
  last_sync_us_ = now_us;
  feedback_ = 0;
  cycle_done_ = false;
}

void ControlNode::run_cycle(std::uint64_t now_us) {
  const auto& layout = config_.startup.layout;
  cycle_done_ = true;
  missing_in_row_ = 0;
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
  if (governor_.enabled()) {
    const Eigen::Vector3d z = model::point_pose(vehicle_, r.measured);
    r.s_s = governor_.state().s;
    r.sdot = governor_.state().sdot;
    r.ref = governor_.update(r.t_s, z.head<2>(), actuation_.limits);
  } else {
    r.s_s = r.t_s;
    r.ref = trajectory_.sample(r.t_s);
  }

  if (r.k >= config_.cycles) {
    r.final = true;
    r.control = controller_.evaluate(r.ref, r.measured, controller_.state(), nullptr);
    if (observer_ != nullptr) observer_->on_cycle(r);
    finish_run();
    return;
  }
  if (r.k == 0) controller_.reset(r.ref, r.measured);
  r.control = controller_.step(r.ref, r.measured, T_s, actuation_);

  // u -> wheel torques within the envelope at the reported wheel speeds and 0x6072 (eq. 9).
  double rated[canopen::kWheelCount], speed[canopen::kWheelCount], cap[canopen::kWheelCount];
  for (int w = 0; w < canopen::kWheelCount; ++w) {
    rated[w] = startup_.rated_torque_nm(w);
    cap[w] = static_cast<double>(config_.startup.max_torque_permille) * 1e-3 * rated[w];
    speed[w] = drive_fb_[w].velocity_radps;
  }
  const control::Allocation<double> a = control::allocate(
      vehicle_, control::wheel_bounds(config_.motor, speed, cap), r.control.u[0], r.control.u[1], config_.allocation);
  double torque[canopen::kWheelCount];
  for (int w = 0; w < canopen::kWheelCount; ++w) torque[w] = a.torque.nm[w];
  r.u_achieved = a.u;
  r.limits = a.limits;
  r.torque_clamped = a.limits.any();
  if (r.torque_clamped) ++counters_.torque_clamps;
  actuation_.valid = true;
  actuation_.u_commanded = r.control.u;
  actuation_.u_achieved = a.u;
  actuation_.limits = a.limits;
  const hal::CanFrame f = canopen::encode_torque_targets(layout, torque, rated, &r.torque_saturated);
  tx_.send(f, sync_.next_due_us());  // stale once the next SYNC is due
  ++counters_.targets_sent;
  last_targets_us_ = now_us;
  std::int16_t permille[canopen::kWheelCount];
  canopen::decode_torque_targets_raw(layout, f, permille);
  for (int w = 0; w < canopen::kWheelCount; ++w) r.torque_command.nm[w] = canopen::permille_to_torque(permille[w], rated[w]);
  if (observer_ != nullptr) observer_->on_cycle(r);
}

void ControlNode::send_zero_targets() {
  const std::int16_t zero[canopen::kWheelCount] = {0, 0, 0, 0};
  tx_.send(canopen::encode_torque_targets_raw(config_.startup.layout, zero), hal::kNoTxDeadline);
}

void ControlNode::stop_outputs(bool quick_stop) {
  const auto& layout = config_.startup.layout;
  sync_.stop();
  send_zero_targets();
  const canopen::Cia402Command c = quick_stop ? canopen::Cia402Command::kQuickStop : canopen::Cia402Command::kDisableVoltage;
  for (int w = 0; w < canopen::kWheelCount; ++w)
    tx_.send(canopen::encode_controlword_rpdo(layout, w, canopen::controlword_of(c)), hal::kNoTxDeadline);
  tx_.send(canopen::encode_nmt(canopen::NmtCommand::kStop, 0), hal::kNoTxDeadline);
}

void ControlNode::finish_run() {
  stop_outputs(false);
  phase_ = NodePhase::kFinished;
}

void ControlNode::fail(const char* what, std::uint8_t node, std::uint32_t code, const char* detail,
                       const char* allowed) {
  if (!active()) return;
  Text t(reason_, kReasonCapacity);
  t.str(what);
  if (node != 0) t.str(" (node ").dec(node).str(")");
  if (code != 0) t.str(" code ").hex(code, code > 0xFFFFu ? 8 : 4);
  if (detail != nullptr) t.str(": ").str(detail);
  if (allowed != nullptr) t.str(" must be ").str(allowed);
  if (running_) t.str(" at cycle ").dec(sync_number_ - k0_sync_);
  if (startup_.failed()) {
    const canopen::StartupError& e = startup_.error();
    if (e.index != 0) t.str(", object ").hex(e.index, 4).str(":").hex(e.sub, 2);
    if (e.kind == canopen::StartupErrorKind::kSdoFailed)
      t.str(", SDO ").str(canopen::to_string(e.sdo_status)).str(" abort ").hex(e.abort_code, 8);
    if (e.kind == canopen::StartupErrorKind::kEnableTimeout) t.str(", drive state ").str(canopen::to_string(e.drive_state));
  }
  stop_outputs(true);
  phase_ = NodePhase::kFailed;
}

}  // namespace skid::app

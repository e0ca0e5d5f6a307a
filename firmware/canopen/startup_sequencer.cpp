#include "canopen/startup_sequencer.hpp"

#include "canopen/301/cob_id.hpp"
#include "canopen/301/nmt.hpp"

namespace skid::canopen {

config::ConfigError StartupConfig::check() const {
  const config::ConfigError e = layout.check();
  if (!e.ok()) return e;
  if (boot_up_timeout_us == 0) return {"boot_up_timeout_us", "> 0"};
  if (sdo_timeout_us == 0) return {"sdo_timeout_us", "> 0"};
  if (enable_timeout_us == 0) return {"enable_timeout_us", "> 0"};
  if (!(peak_torque_nm >= 0.0) || peak_torque_nm > 1e12) return {"peak_torque_nm", "0 (no limit) or > 0"};
  if (period_us == 0) return {"period_us", "> 0"};
  if (abort_connection_option < abort_connection::kNoAction || abort_connection_option > abort_connection::kQuickStop)
    return {"abort_connection_option", "0..3"};
  return {};
}

std::uint32_t max_torque_permille(double peak_torque_nm, double rated_nm) {
  if (!(peak_torque_nm > 0.0)) return kMaxTorqueWireOnly;
  if (!(rated_nm > 0.0)) return 0;
  const double p = 1000.0 * peak_torque_nm / rated_nm + 0.5;
  return p >= 4294967295.0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(p);
}

namespace {

// event_timer_ms: written (optional) when > 0; the deadline monitoring of an RPDO (CiA 301).
void add_pdo(SdoScriptBase& s, std::uint8_t node, std::uint16_t comm, std::uint16_t map, std::uint32_t cob,
             bool tpdo, const PdoMapping& m, std::uint8_t type, bool with_start, std::uint8_t start,
             std::uint16_t event_timer_ms = 0) {
  const std::uint32_t flags = tpdo ? cob_id_bits::kNoRtr : 0u;
  s.add_write(node, comm, 1, cob_id_bits::kInvalid | flags | cob, 4);
  s.add_write(node, map, 0, 0, 1);
  for (int i = 0; i < m.count; ++i) s.add_write(node, map, static_cast<std::uint8_t>(i + 1), m.entries[i].raw(), 4);
  s.add_write(node, map, 0, m.count, 1);
  s.add_write(node, comm, 2, type, 1);
  if (with_start) s.add_write(node, comm, 6, start, 1);
  if (event_timer_ms > 0) s.add_optional_write(node, comm, od::kPdoEventTimerSub, event_timer_ms, 2);
  s.add_write(node, comm, 1, flags | cob, 4);
}

// The SYNC consumer's objects, all optional: 0x1006 is cleared first because a node may refuse a new 0x1019
// while its cycle period is nonzero (CiA 301), then set to T; the SYNC window 0x1007 is the whole period, the
// master's own rule for its targets (their transmit deadline is the next SYNC).
void add_sync_objects(SdoScriptBase& s, std::uint8_t node, const StartupConfig& c) {
  s.add_optional_write(node, od::kCommunicationCyclePeriod, 0, 0, 4);
  s.add_optional_write(node, od::kSyncCounterOverflow, 0, c.layout.sync_counter_overflow, 1);
  s.add_optional_write(node, od::kCommunicationCyclePeriod, 0, c.period_us, 4);
  s.add_optional_write(node, od::kSynchronousWindowLength, 0, c.period_us, 4);
}

std::uint16_t idx(std::uint16_t base, int n) { return static_cast<std::uint16_t>(base + n - 1); }

}  // namespace

bool build_drive_script(const StartupConfig& c, int wheel, std::uint32_t max_torque, bool own_target,
                        SdoScriptBase& s) {
  const RobotBusLayout& l = c.layout;
  const std::uint8_t node = l.drive_node[wheel];
  s.clear();
  s.add_write(node, od::kModesOfOperation, 0, static_cast<std::uint8_t>(od::kModeCyclicSynchronousTorque), 1);
  s.add_write(node, od::kHeartbeatProducer, 0, l.heartbeat_producer_ms, 2);
  s.add_write(node, od::kMaxTorque, 0, max_torque, 2);
  s.add_write(node, od::kConsumerHeartbeatTime, 1, consumer_heartbeat_entry(l.master_node, l.master_heartbeat_timeout_ms), 4);
  s.add_write(node, od::kAbortConnectionOption, 0, static_cast<std::uint16_t>(c.abort_connection_option), 2);
  add_sync_objects(s, node, c);
  add_pdo(s, node, idx(od::kRpdoComm, kDriveControlwordRpdo), idx(od::kRpdoMap, kDriveControlwordRpdo),
          l.controlword_cob_id(wheel), false, controlword_rpdo_mapping(), transmission::kEventProfile, false, 0);
  add_pdo(s, node, idx(od::kRpdoComm, kDriveTargetRpdo), idx(od::kRpdoMap, kDriveTargetRpdo),
          own_target ? l.own_target_cob_id(wheel) : l.target_cob_id, false,
          own_target ? own_target_rpdo_mapping() : target_rpdo_mapping(wheel), l.target_transmission_type(), false, 0,
          c.target_deadline_ms);
  add_pdo(s, node, idx(od::kTpdoComm, kDriveFeedbackTpdo), idx(od::kTpdoMap, kDriveFeedbackTpdo),
          l.drive_tpdo1_cob_id(wheel), true, drive_tpdo1_mapping(), 1, false, 0);
  add_pdo(s, node, idx(od::kTpdoComm, kDrivePositionTpdo), idx(od::kTpdoMap, kDrivePositionTpdo),
          l.drive_tpdo2_cob_id(wheel), true, drive_tpdo2_mapping(), l.position_transmission_type(), true,
          l.position_sync_start(wheel));
  return !s.overflowed() && !s.out_of_range();
}

bool build_localization_script(const StartupConfig& c, SdoScriptBase& s) {
  const RobotBusLayout& l = c.layout;
  const std::uint8_t node = l.localization_node;
  s.clear();
  s.add_write(node, od::kHeartbeatProducer, 0, l.heartbeat_producer_ms, 2);
  add_sync_objects(s, node, c);
  add_pdo(s, node, idx(od::kTpdoComm, kLocalizationPoseTpdo), idx(od::kTpdoMap, kLocalizationPoseTpdo),
          l.localization_tpdo1_cob_id(), true, localization_tpdo1_mapping(), 1, false, 0);
  add_pdo(s, node, idx(od::kTpdoComm, kLocalizationTwistTpdo), idx(od::kTpdoMap, kLocalizationTwistTpdo),
          l.localization_tpdo2_cob_id(), true, localization_tpdo2_mapping(), 1, false, 0);
  return !s.overflowed() && !s.out_of_range();
}

const char* to_string(StartupPhase p) {
  switch (p) {
    case StartupPhase::kIdle: return "idle";
    case StartupPhase::kWaitBootUp: return "waiting for boot-up";
    case StartupPhase::kConfigure: return "configuring";
    case StartupPhase::kEnableDrives: return "enabling drives";
    case StartupPhase::kOperational: return "operational";
    case StartupPhase::kFailed: return "failed";
  }
  return "?";
}

const char* to_string(StartupErrorKind k) {
  switch (k) {
    case StartupErrorKind::kNone: return "none";
    case StartupErrorKind::kBootUpTimeout: return "no boot-up";
    case StartupErrorKind::kSdoFailed: return "SDO transfer failed";
    case StartupErrorKind::kRatedTorqueZero: return "rated torque 0x6076 is 0";
    case StartupErrorKind::kEnableTimeout: return "drive did not reach operation enabled";
    case StartupErrorKind::kInvalidConfig: return "invalid configuration";
    case StartupErrorKind::kScriptOverflow: return "start-up script exceeds its capacity";
    case StartupErrorKind::kObjectMissing: return "required object missing";
    case StartupErrorKind::kMaxTorqueRange: return "torque limit 0x6072 out of its UNSIGNED16 range";
    case StartupErrorKind::kValueOutOfRange: return "value out of its object's range";
  }
  return "?";
}

StartupSequencer::StartupSequencer(const StartupConfig& config) : config_(config), runner_(client_) {
  client_.set_timeout_us(config_.sdo_timeout_us);
  runner_.set_retries(config_.sdo_retries);
  for (Cia402Master& d : drive_) {
    d.set_goal(Cia402Goal::kOperationEnabled);
    d.set_retry_us(config_.controlword_retry_us);
  }
}

std::uint8_t StartupSequencer::node_of_index(int n) const {
  return n < kWheelCount ? config_.layout.drive_node[n] : config_.layout.localization_node;
}

void StartupSequencer::fail(const StartupError& e) {
  error_ = e;
  progress_.phase = StartupPhase::kFailed;
}

void StartupSequencer::start(std::uint64_t now_us, FrameSink& sink) {
  progress_ = StartupProgress{};
  error_ = StartupError{};
  for (bool& b : booted_) b = false;
  for (double& r : rated_torque_nm_) r = 0.0;
  for (std::uint16_t& m : max_torque_permille_) m = 0;
  own_target_mask_ = 0;
  skipped_count_ = 0;
  for (Cia402Master& d : drive_) d.reset();
  if (!config_.check().ok()) {
    StartupError e;
    e.kind = StartupErrorKind::kInvalidConfig;
    fail(e);
    return;
  }
  sink.send(encode_nmt(NmtCommand::kResetCommunication, 0), hal::kNoTxDeadline);
  progress_.phase = StartupPhase::kWaitBootUp;
  progress_.node = node_of_index(0);
  phase_start_us_ = now_us;
}

void StartupSequencer::configure_node(int n, std::uint64_t now_us, FrameSink& sink) {
  configuring_ = n;
  progress_.phase = StartupPhase::kConfigure;
  progress_.node = node_of_index(n);
  if (n < kWheelCount) {
    // The rated torque first: the torque limit 0x6072 is computed from it.
    reading_rated_ = true;
    script_.clear();
    script_.add_read(progress_.node, od::kRatedTorque, 0, 4);
  } else {
    reading_rated_ = false;
    if (!build_localization_script(config_, script_)) {
      fail_script();
      return;
    }
  }
  progress_.steps = script_.size();
  progress_.step = 0;
  script_first_ = 0;
  runner_.start(script_, now_us, sink);
  after_script(now_us, sink);
}

void StartupSequencer::fail_script() {
  StartupError e;
  e.kind = script_.out_of_range() ? StartupErrorKind::kValueOutOfRange : StartupErrorKind::kScriptOverflow;
  e.node = progress_.node;
  e.index = script_.bad_request().index;
  e.sub = script_.bad_request().sub;
  e.value = script_.bad_request().value;
  fail(e);
}

void StartupSequencer::configure_drive_main(std::uint64_t now_us, FrameSink& sink, std::size_t first) {
  const int w = configuring_;
  if (!build_drive_script(config_, w, max_torque_permille_[w], ((own_target_mask_ >> w) & 1u) != 0, script_)) {
    fail_script();
    return;
  }
  progress_.steps = script_.size();
  progress_.step = first;
  script_first_ = first;
  runner_.start(script_, now_us, sink, first);
  after_script(now_us, sink);
}

void StartupSequencer::collect_skipped(std::size_t from, std::size_t to) {
  for (std::size_t i = from; i < to && i < script_.size(); ++i) {
    const SdoResult& r = script_.result(i);
    if (!r.skipped || skipped_count_ >= kMaxSkippedObjects) continue;
    skipped_[skipped_count_++] = {r.request.node, r.request.index, r.request.sub, r.abort_code};
  }
}

bool StartupSequencer::try_own_target(const SdoResult& failed, std::uint64_t now_us, FrameSink& sink) {
  // A drive without dummy mapping refuses a dummy entry of the shared target RPDO: it gets its own target
  // RPDO, and its script goes on from the start of that PDO.
  const int w = configuring_;
  const SdoRequest& r = failed.request;
  const std::uint16_t map = idx(od::kRpdoMap, kDriveTargetRpdo);
  if (reading_rated_ || w >= kWheelCount || ((own_target_mask_ >> w) & 1u) != 0) return false;
  if (failed.status != SdoStatus::kServerAbort || r.index != map || r.sub == 0) return false;
  if (!PdoMapEntry::from_raw(r.value).is_dummy()) return false;
  own_target_mask_ = static_cast<std::uint8_t>(own_target_mask_ | (1u << w));
  const std::size_t first = script_.find(idx(od::kRpdoComm, kDriveTargetRpdo), 1);
  configure_drive_main(now_us, sink, first);
  return true;
}

void StartupSequencer::after_script(std::uint64_t now_us, FrameSink& sink) {
  progress_.step = runner_.current();
  if (runner_.status() == SdoScriptStatus::kFailed) {
    const SdoResult* r = runner_.failed_result();
    collect_skipped(script_first_, runner_.current());
    if (r != nullptr && try_own_target(*r, now_us, sink)) return;
    StartupError e;
    e.kind = StartupErrorKind::kSdoFailed;
    e.node = progress_.node;
    if (r != nullptr) {
      e.index = r->request.index;
      e.sub = r->request.sub;
      e.sdo_status = r->status;
      e.abort_code = r->abort_code;
      if (r->status == SdoStatus::kServerAbort && is_missing_object_abort(r->abort_code))
        e.kind = StartupErrorKind::kObjectMissing;
    }
    fail(e);
    return;
  }
  if (runner_.status() != SdoScriptStatus::kDone) return;
  collect_skipped(script_first_, script_.size());
  if (reading_rated_) {
    const std::uint32_t mnm = script_.result(0).value;
    StartupError e;
    e.node = progress_.node;
    e.index = od::kRatedTorque;
    if (mnm == 0) {
      e.kind = StartupErrorKind::kRatedTorqueZero;
      fail(e);
      return;
    }
    const int w = configuring_;
    rated_torque_nm_[w] = canopen::rated_torque_nm(mnm);
    const std::uint32_t permille = canopen::max_torque_permille(config_.peak_torque_nm, rated_torque_nm_[w]);
    if (permille == 0 || permille > 0xFFFFu) {  // UNSIGNED16 on the wire
      e.kind = StartupErrorKind::kMaxTorqueRange;
      e.index = od::kMaxTorque;
      e.value = permille;
      fail(e);
      return;
    }
    max_torque_permille_[w] = static_cast<std::uint16_t>(permille);
    reading_rated_ = false;
    configure_drive_main(now_us, sink, 0);
    return;
  }
  node_done(now_us, sink);
}

void StartupSequencer::node_done(std::uint64_t now_us, FrameSink& sink) {
  progress_.nodes_done = static_cast<std::uint8_t>(configuring_ + 1);
  if (configuring_ < kWheelCount) {
    configure_node(configuring_ + 1, now_us, sink);
    return;
  }
  sink.send(encode_nmt(NmtCommand::kStart, 0), hal::kNoTxDeadline);
  progress_.phase = StartupPhase::kEnableDrives;
  progress_.node = 0;
  progress_.nodes_done = 0;
  phase_start_us_ = now_us;
}

void StartupSequencer::on_frame(const hal::CanFrame& frame, std::uint64_t now_us, FrameSink& sink) {
  switch (progress_.phase) {
    case StartupPhase::kWaitBootUp: {
      HeartbeatMessage hb;
      if (!decode_heartbeat(frame, hb) || hb.state != NmtState::kBootUp) return;
      bool all = true;
      for (int n = 0; n <= kWheelCount; ++n) {
        if (node_of_index(n) == hb.node) booted_[n] = true;
        all = all && booted_[n];
      }
      for (int n = 0; n <= kWheelCount; ++n)
        if (!booted_[n]) {
          progress_.node = node_of_index(n);
          break;
        }
      if (all) configure_node(0, now_us, sink);
      return;
    }
    case StartupPhase::kConfigure:
      if (runner_.on_frame(frame, now_us, sink)) after_script(now_us, sink);
      return;
    case StartupPhase::kEnableDrives:
    case StartupPhase::kOperational: {
      int wheel = -1;
      DriveFeedback fb;
      if (decode_drive_feedback(config_.layout, frame, rated_torque_nm_, wheel, fb))
        on_drive_statusword(wheel, fb.statusword, now_us, sink);
      return;
    }
    default:
      return;
  }
}

void StartupSequencer::on_drive_statusword(int wheel, std::uint16_t statusword, std::uint64_t now_us,
                                           FrameSink& sink) {
  if (wheel < 0 || wheel >= kWheelCount) return;
  if (progress_.phase != StartupPhase::kEnableDrives && progress_.phase != StartupPhase::kOperational) return;
  std::uint16_t cw = 0;
  if (progress_.phase == StartupPhase::kOperational) {
    drive_[wheel].on_statusword(statusword, now_us, cw);  // state tracking only
    return;
  }
  if (drive_[wheel].on_statusword(statusword, now_us, cw))
    sink.send(encode_controlword_rpdo(config_.layout, wheel, cw), hal::kNoTxDeadline);  // repeated on no progress
  std::uint8_t enabled = 0;
  for (const Cia402Master& d : drive_) enabled = static_cast<std::uint8_t>(enabled + (d.reached() ? 1 : 0));
  progress_.nodes_done = enabled;
  if (enabled == kWheelCount) progress_.phase = StartupPhase::kOperational;
}

void StartupSequencer::process(std::uint64_t now_us, FrameSink& sink) {
  switch (progress_.phase) {
    case StartupPhase::kWaitBootUp:
      if (now_us - phase_start_us_ > config_.boot_up_timeout_us) {
        StartupError e;
        e.kind = StartupErrorKind::kBootUpTimeout;
        e.node = progress_.node;
        fail(e);
      }
      return;
    case StartupPhase::kConfigure:
      runner_.process(now_us, sink);
      after_script(now_us, sink);
      return;
    case StartupPhase::kEnableDrives:
      if (now_us - phase_start_us_ > config_.enable_timeout_us) {
        for (int w = 0; w < kWheelCount; ++w) {
          if (drive_[w].reached()) continue;
          StartupError e;
          e.kind = StartupErrorKind::kEnableTimeout;
          e.node = config_.layout.drive_node[w];
          e.index = od::kStatusword;
          e.drive_state = drive_[w].state();
          fail(e);
          return;
        }
      }
      return;
    default:
      return;
  }
}

}  // namespace skid::canopen

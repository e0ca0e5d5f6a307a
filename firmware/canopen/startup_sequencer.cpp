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
  if (max_torque_permille == 0) return {"max_torque_permille", "1..65535"};
  return {};
}

namespace {

void add_pdo(SdoScriptBase& s, std::uint8_t node, std::uint16_t comm, std::uint16_t map, std::uint32_t cob,
             bool tpdo, const PdoMapping& m, std::uint8_t type, bool with_start, std::uint8_t start) {
  const std::uint32_t flags = tpdo ? cob_id_bits::kNoRtr : 0u;
  s.add_write(node, comm, 1, cob_id_bits::kInvalid | flags | cob, 4);
  s.add_write(node, map, 0, 0, 1);
  for (int i = 0; i < m.count; ++i) s.add_write(node, map, static_cast<std::uint8_t>(i + 1), m.entries[i].raw(), 4);
  s.add_write(node, map, 0, m.count, 1);
  s.add_write(node, comm, 2, type, 1);
  if (with_start) s.add_write(node, comm, 6, start, 1);
  s.add_write(node, comm, 1, flags | cob, 4);
}

std::uint16_t idx(std::uint16_t base, int n) { return static_cast<std::uint16_t>(base + n - 1); }

}  // namespace

bool build_drive_script(const StartupConfig& c, int wheel, SdoScriptBase& s) {
  const RobotBusLayout& l = c.layout;
  const std::uint8_t node = l.drive_node[wheel];
  s.clear();
  s.add_write(node, od::kModesOfOperation, 0, static_cast<std::uint8_t>(od::kModeCyclicSynchronousTorque), 1);
  s.add_write(node, od::kHeartbeatProducer, 0, l.heartbeat_producer_ms, 2);
  s.add_write(node, od::kMaxTorque, 0, c.max_torque_permille, 2);
  s.add_read(node, od::kRatedTorque, 0, 4);
  add_pdo(s, node, idx(od::kRpdoComm, kDriveControlwordRpdo), idx(od::kRpdoMap, kDriveControlwordRpdo),
          l.controlword_cob_id(wheel), false, controlword_rpdo_mapping(), transmission::kEventProfile, false, 0);
  add_pdo(s, node, idx(od::kRpdoComm, kDriveTargetRpdo), idx(od::kRpdoMap, kDriveTargetRpdo), l.target_cob_id, false,
          target_rpdo_mapping(wheel), l.target_transmission_type(), false, 0);
  add_pdo(s, node, idx(od::kTpdoComm, kDriveFeedbackTpdo), idx(od::kTpdoMap, kDriveFeedbackTpdo),
          l.drive_tpdo1_cob_id(wheel), true, drive_tpdo1_mapping(), 1, false, 0);
  add_pdo(s, node, idx(od::kTpdoComm, kDrivePositionTpdo), idx(od::kTpdoMap, kDrivePositionTpdo),
          l.drive_tpdo2_cob_id(wheel), true, drive_tpdo2_mapping(), l.position_transmission_type(), true,
          l.position_sync_start(wheel));
  return !s.overflowed();
}

bool build_localization_script(const StartupConfig& c, SdoScriptBase& s) {
  const RobotBusLayout& l = c.layout;
  const std::uint8_t node = l.localization_node;
  s.clear();
  s.add_write(node, od::kHeartbeatProducer, 0, l.heartbeat_producer_ms, 2);
  add_pdo(s, node, idx(od::kTpdoComm, kLocalizationPoseTpdo), idx(od::kTpdoMap, kLocalizationPoseTpdo),
          l.localization_tpdo1_cob_id(), true, localization_tpdo1_mapping(), 1, false, 0);
  add_pdo(s, node, idx(od::kTpdoComm, kLocalizationTwistTpdo), idx(od::kTpdoMap, kLocalizationTwistTpdo),
          l.localization_tpdo2_cob_id(), true, localization_tpdo2_mapping(), 1, false, 0);
  return !s.overflowed();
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
  }
  return "?";
}

StartupSequencer::StartupSequencer(const StartupConfig& config) : config_(config), runner_(client_) {
  client_.set_timeout_us(config_.sdo_timeout_us);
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
  const bool complete =
      n < kWheelCount ? build_drive_script(config_, n, script_) : build_localization_script(config_, script_);
  if (!complete) {
    StartupError e;
    e.kind = StartupErrorKind::kScriptOverflow;
    e.node = progress_.node;
    fail(e);
    return;
  }
  progress_.steps = script_.size();
  progress_.step = 0;
  runner_.start(script_, now_us, sink);
  after_script(now_us, sink);
}

void StartupSequencer::after_script(std::uint64_t now_us, FrameSink& sink) {
  progress_.step = runner_.current();
  if (runner_.status() == SdoScriptStatus::kFailed) {
    StartupError e;
    e.kind = StartupErrorKind::kSdoFailed;
    e.node = progress_.node;
    if (const SdoResult* r = runner_.failed_result()) {
      e.index = r->request.index;
      e.sub = r->request.sub;
      e.sdo_status = r->status;
      e.abort_code = r->abort_code;
    }
    fail(e);
    return;
  }
  if (runner_.status() != SdoScriptStatus::kDone) return;
  if (configuring_ < kWheelCount) {
    for (std::size_t i = 0; i < script_.size(); ++i) {
      const SdoRequest& r = script_.request(i);
      if (r.direction == SdoDirection::kRead && r.index == od::kRatedTorque) {
        const std::uint32_t mnm = script_.result(i).value;
        if (mnm == 0) {
          StartupError e;
          e.kind = StartupErrorKind::kRatedTorqueZero;
          e.node = progress_.node;
          e.index = od::kRatedTorque;
          fail(e);
          return;
        }
        rated_torque_nm_[configuring_] = canopen::rated_torque_nm(mnm);
      }
    }
  }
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

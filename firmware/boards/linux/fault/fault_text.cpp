#include "fault/fault_text.hpp"

#include <cstdio>

#include "canopen/301/nmt.hpp"
#include "canopen/301/sdo.hpp"
#include "canopen/301/sdo_client.hpp"
#include "canopen/402/cia402.hpp"
#include "control/tracking_controller.hpp"

namespace skid::fault_text {

using app::FaultCode;

const char* to_string(FaultCode code) {
  switch (code) {
    case FaultCode::kNone: return "none";
    case FaultCode::kConfigInvalid: return "invalid configuration";
    case FaultCode::kBootUpTimeout: return "no boot-up";
    case FaultCode::kSdoFailed: return "SDO transfer failed";
    case FaultCode::kObjectMissing: return "required object missing";
    case FaultCode::kRatedTorqueZero: return "rated torque 0x6076 is 0";
    case FaultCode::kMaxTorqueRange: return "torque limit 0x6072 out of its UNSIGNED16 range";
    case FaultCode::kValueOutOfRange: return "value out of its object's range";
    case FaultCode::kScriptOverflow: return "start-up script exceeds its capacity";
    case FaultCode::kEnableTimeout: return "drive did not reach operation enabled";
    case FaultCode::kObjectSkipped: return "optional object missing, skipped";
    case FaultCode::kEmcy: return "EMCY";
    case FaultCode::kShortEmcy: return "EMCY shorter than 8 bytes";
    case FaultCode::kHeartbeatTimeout: return "heartbeat timeout";
    case FaultCode::kNodeRebooted: return "unexpected boot-up";
    case FaultCode::kNodeStateChanged: return "node left NMT operational";
    case FaultCode::kDriveLeftOperationEnabled: return "drive left operation enabled";
    case FaultCode::kLocalizationNoFix: return "localization without a fix";
    case FaultCode::kFeedbackMissing: return "feedback missing";
    case FaultCode::kSyncStarved: return "SYNC starved (the loop was late by whole periods)";
    case FaultCode::kSyncLate: return "SYNC late";
    case FaultCode::kFrameRefused: return "frames refused by the bus";
    case FaultCode::kTargetsRefused: return "torque targets refused by the bus";
    case FaultCode::kBusOff: return "CAN bus-off";
    case FaultCode::kErrorPassive: return "CAN error-passive";
    case FaultCode::kControllerNonFinite: return "controller output not finite";
    case FaultCode::kControllerSingular: return "controller near-singular (27)";
    case FaultCode::kControllerVelocityFloor: return "controller at its vx floor";
    case FaultCode::kTrackingErrorExceeded: return "tracking error beyond its bound for too long";
    case FaultCode::kSaturatedTooLong: return "torque allocation limited for too long";
    case FaultCode::kStopUnconfirmed: return "drives did not report the stop";
    case FaultCode::kCount: break;
  }
  return "?";
}

const char* to_string(app::Reaction r) {
  switch (r) {
    case app::Reaction::kWarn: return "warning";
    case app::Reaction::kControlledStop: return "controlled stop";
    case app::Reaction::kQuickStop: return "quick stop";
    case app::Reaction::kDisableVoltage: return "disable voltage";
  }
  return "?";
}

const char* to_string(app::SupervisorState s) {
  switch (s) {
    case app::SupervisorState::kIdle: return "idle";
    case app::SupervisorState::kStartup: return "start-up";
    case app::SupervisorState::kReady: return "ready";
    case app::SupervisorState::kTracking: return "tracking";
    case app::SupervisorState::kStopping: return "stopping";
    case app::SupervisorState::kStopped: return "stopped";
    case app::SupervisorState::kFault: return "fault";
  }
  return "?";
}

const char* to_string(app::StopCause c) {
  switch (c) {
    case app::StopCause::kNone: return "none";
    case app::StopCause::kEndOfRun: return "end of run";
    case app::StopCause::kRequest: return "stop requested";
    case app::StopCause::kFault: return "fault";
  }
  return "?";
}

namespace {

std::string hex(std::uint32_t v, int digits) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%0*X", digits, static_cast<unsigned>(v));
  return b;
}

std::string object(std::uint32_t aux) {
  return hex((aux >> 8) & 0xFFFFu, 4) + ":" + hex(aux & 0xFFu, 2);
}

std::string drives(std::uint32_t mask) {
  std::string s;
  for (int w = 0; w < 4; ++w)
    if ((mask >> w) & 1u) s += (s.empty() ? "wheel " : ", ") + std::to_string(w + 1);
  return s.empty() ? "none" : s;
}

}  // namespace

std::string describe(const app::FaultRecord& r) {
  std::string s = to_string(r.code);
  if (r.node != 0) s += " (node " + std::to_string(r.node) + ")";
  switch (r.code) {
    case FaultCode::kSdoFailed: {
      const auto status = static_cast<canopen::SdoStatus>(r.aux >> 24);
      s += ", object " + object(r.aux & 0xFFFFFFu) + ", SDO " + canopen::to_string(status) + " abort " +
           hex(r.detail, 8) + " (" + canopen::sdo_abort_text(r.detail) + ")";
      break;
    }
    case FaultCode::kObjectMissing:
    case FaultCode::kObjectSkipped:
      s += ": object " + object(r.aux) + ", abort " + hex(r.detail, 8) + " (" + canopen::sdo_abort_text(r.detail) + ")";
      break;
    case FaultCode::kMaxTorqueRange:
      s += ": 1000 peak / rated (0x6076) = " + std::to_string(r.detail) + " per mille, must be 1..65535";
      break;
    case FaultCode::kValueOutOfRange: s += ": object " + object(r.aux) + " value " + std::to_string(r.detail); break;
    case FaultCode::kEnableTimeout:
      s += ", drive state " + std::string(canopen::to_string(static_cast<canopen::Cia402State>(r.detail)));
      break;
    case FaultCode::kEmcy: s += " code " + hex(r.detail, 4) + ", error register " + hex(r.aux, 2); break;
    case FaultCode::kShortEmcy: s += ": " + std::to_string(r.detail) + " bytes"; break;
    case FaultCode::kNodeStateChanged:
      s += ": NMT " + std::string(canopen::to_string(static_cast<canopen::NmtState>(r.detail)));
      break;
    case FaultCode::kDriveLeftOperationEnabled:
      s += " code " + hex(r.detail, 4) + ": " +
           canopen::to_string(canopen::decode_statusword(static_cast<std::uint16_t>(r.detail)));
      break;
    case FaultCode::kFeedbackMissing:
      s += " code " + hex(r.detail, 4) + ": " + std::to_string(r.aux) + " cycles in a row without complete feedback";
      break;
    case FaultCode::kSyncStarved:
      s += ": " + std::to_string(r.detail) + " SYNC periods skipped, " + std::to_string(r.aux) +
           " cycles in a row without feedback";
      break;
    case FaultCode::kSyncLate: s += " by " + std::to_string(r.detail) + " us"; break;
    case FaultCode::kFrameRefused: s += ": " + std::to_string(r.aux) + ", the last " + hex(r.detail, 3); break;
    case FaultCode::kTargetsRefused: s += ": " + std::to_string(r.aux) + " cycles in a row"; break;
    case FaultCode::kControllerNonFinite:
    case FaultCode::kControllerSingular:
    case FaultCode::kControllerVelocityFloor:
      s += ": status " + std::string(control::to_string(static_cast<control::ControlStatus>(r.detail)));
      break;
    case FaultCode::kTrackingErrorExceeded:
      s += ": " + std::to_string(r.detail) + " mm, " + std::to_string(r.aux) + " cycles in a row beyond the bound";
      break;
    case FaultCode::kSaturatedTooLong:
      s += ": limit flags " + hex(r.detail, 1) + ", " + std::to_string(r.aux) + " cycles in a row";
      break;
    case FaultCode::kStopUnconfirmed: s += ": " + drives(r.detail); break;
    default: break;
  }
  if (r.running) s += " at cycle " + std::to_string(r.cycle);
  return s;
}

std::string describe_with_reaction(const app::FaultRecord& r) { return describe(r) + ": " + to_string(r.reaction); }

std::string failure_reason(const app::ControlNode& node) {
  const app::FaultRecord& f = node.supervisor().first_fault();
  if (f.code == FaultCode::kNone) return "";
  if (f.code == FaultCode::kConfigInvalid) {
    const config::ConfigError& e = node.config_error();
    char path[128];
    e.write_path(path, sizeof path);
    return std::string("invalid configuration: ") + path + " must be " + (e.allowed != nullptr ? e.allowed : "?");
  }
  return describe(f);
}

}  // namespace skid::fault_text

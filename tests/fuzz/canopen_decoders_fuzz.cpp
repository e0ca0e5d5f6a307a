// libFuzzer target: every frame decoder of firmware/canopen on arbitrary frames (NMT, heartbeat, EMCY,
// SYNC, SDO request and response, PDO by mapping and into a dictionary, the robot bus layout's targets,
// controlword, drive feedback and position, localization pose and twist) and the consumers that take raw
// frames (heartbeat, EMCY, the RPDO SYNC latch). Invariants: a decoded frame encodes back to a frame that
// decodes to the same fields; decoded values are finite; the CiA 402 statusword and command decoders
// return defined states.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "canopen/301/emcy.hpp"
#include "canopen/301/heartbeat_consumer.hpp"
#include "canopen/301/nmt.hpp"
#include "canopen/301/object_dictionary.hpp"
#include "canopen/301/pdo.hpp"
#include "canopen/301/sdo.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/402/cia402.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "fuzz_input.hpp"

using namespace skid;
using namespace skid::canopen;

namespace {

const RobotBusLayout kLayout{};
const double kRated[kWheelCount] = {30.0, 30.0, 30.0, 30.0};

void nmt_and_heartbeat(const hal::CanFrame& f) {
  NmtRequest req;
  if (decode_nmt(f, req)) {
    NmtRequest again;
    SKID_FUZZ_CHECK(decode_nmt(encode_nmt(req.command, req.node), again));
    SKID_FUZZ_CHECK(again.command == req.command && again.node == req.node);
    bool boot = false;
    (void)nmt_next_state(NmtState::kPreOperational, req.command, &boot);
  }
  HeartbeatMessage hb;
  if (decode_heartbeat(f, hb)) {
    HeartbeatMessage again;
    SKID_FUZZ_CHECK(decode_heartbeat(encode_heartbeat(hb.node, hb.state), again));
    SKID_FUZZ_CHECK(again.node == hb.node && again.state == hb.state);
  }
}

void emcy(const hal::CanFrame& f) {
  EmcyMessage m;
  if (!decode_emcy(f, m)) return;
  EmcyMessage again;
  SKID_FUZZ_CHECK(decode_emcy(encode_emcy(m), again));
  SKID_FUZZ_CHECK(again.node == m.node && again.error_code == m.error_code &&
                  again.error_register == m.error_register &&
                  std::memcmp(again.manufacturer, m.manufacturer, sizeof m.manufacturer) == 0);
}

void sync(const hal::CanFrame& f) {
  SyncMessage s;
  if (!decode_sync(f, kLayout.sync_cob_id, s)) return;
  SyncMessage again;
  SKID_FUZZ_CHECK(decode_sync(encode_sync(kLayout.sync_cob_id, s.has_counter ? s.counter : 0), kLayout.sync_cob_id, again));
  SKID_FUZZ_CHECK(again.has_counter == s.has_counter && (!s.has_counter || again.counter == s.counter));
}

void sdo(const hal::CanFrame& f) {
  const std::uint8_t node = static_cast<std::uint8_t>(f.identifier() & 0x7Fu);
  SdoFrame s;
  if (decode_sdo_request(f, node, s)) {
    SKID_FUZZ_CHECK(s.size <= 4);
    if (s.kind == SdoFrameKind::kDownloadRequest && s.size > 0) {
      SdoFrame again;
      SKID_FUZZ_CHECK(decode_sdo_request(encode_sdo_download_request(node, s.index, s.sub, s.value, s.size), node, again));
      SKID_FUZZ_CHECK(again.kind == s.kind && again.index == s.index && again.sub == s.sub && again.value == s.value);
    }
  }
  if (decode_sdo_response(f, node, s)) {
    SKID_FUZZ_CHECK(s.size <= 4);
    if (s.kind == SdoFrameKind::kUploadResponse && s.size > 0) {
      SdoFrame again;
      SKID_FUZZ_CHECK(decode_sdo_response(encode_sdo_upload_response(node, s.index, s.sub, s.value, s.size), node, again));
      SKID_FUZZ_CHECK(again.kind == s.kind && again.index == s.index && again.sub == s.sub && again.value == s.value);
    }
  }
}

/// A mapping built from the data bytes themselves: up to 8 entries of 1..64 bits, some dummies.
PdoMapping mapping_from(const std::uint8_t* bytes) {
  PdoMapping m;
  for (int i = 0; i < 4; ++i) {
    const std::uint8_t b = bytes[i];
    const std::uint8_t bits = static_cast<std::uint8_t>(1 + (b & 0x3Fu));
    const std::uint16_t index = (b & 0x40u) != 0 ? std::uint16_t{0x0003} : static_cast<std::uint16_t>(0x6000u + i);
    if (!m.add({index, 0, bits})) break;
  }
  return m;
}

void pdo(const hal::CanFrame& f, const std::uint8_t* extra) {
  const PdoMapping m = mapping_from(extra);
  std::uint64_t values[8] = {};
  if (m.valid() && decode_pdo(m, f, values)) {
    hal::CanFrame back;
    if (encode_pdo(m, values, f.identifier(), back)) {
      std::uint64_t again[8] = {};
      SKID_FUZZ_CHECK(decode_pdo(m, back, again));
      SKID_FUZZ_CHECK(std::memcmp(values, again, sizeof values) == 0);
    }
  }
  // Into a dictionary of the drive objects the layout maps.
  static OdEntry entries[] = {
      {0x6071, 0, 2, OdAccess::kReadWrite, true, 0}, {0x6040, 0, 2, OdAccess::kReadWrite, true, 0},
      {0x6041, 0, 2, OdAccess::kReadOnly, true, 0},  {0x6077, 0, 2, OdAccess::kReadOnly, true, 0},
      {0x606C, 0, 4, OdAccess::kReadOnly, true, 0},
  };
  static OdTable od(entries, sizeof entries / sizeof entries[0]);
  (void)decode_pdo_to_od(target_rpdo_mapping(f.data[0] & 3), f, od);
  (void)decode_pdo_to_od(controlword_rpdo_mapping(), f, od);
}

void layout_frames(const hal::CanFrame& f) {
  std::int16_t permille[kWheelCount] = {};
  if (decode_torque_targets_raw(kLayout, f, permille)) {
    std::int16_t again[kWheelCount] = {};
    SKID_FUZZ_CHECK(decode_torque_targets_raw(kLayout, encode_torque_targets_raw(kLayout, permille), again));
    SKID_FUZZ_CHECK(std::memcmp(permille, again, sizeof again) == 0);
  }
  int wheel = -1;
  std::uint16_t cw = 0;
  if (decode_controlword_rpdo(kLayout, f, wheel, cw)) {
    SKID_FUZZ_CHECK(wheel >= 0 && wheel < kWheelCount);
    (void)command_of(cw, 0);
  }
  DriveFeedback fb;
  if (decode_drive_feedback(kLayout, f, kRated, wheel, fb)) {
    SKID_FUZZ_CHECK(wheel >= 0 && wheel < kWheelCount);
    SKID_FUZZ_CHECK(std::isfinite(fb.torque_nm) && std::isfinite(fb.velocity_radps));
    (void)decode_statusword(fb.statusword);
  }
  double position = 0;
  if (decode_drive_position(kLayout, f, wheel, position)) SKID_FUZZ_CHECK(std::isfinite(position));
  LocalizationState s;
  // A pose with either coordinate at the no-fix value (0x80000000) decodes as no fix with NaN coordinates, any other
  // as a fix with finite ones.
  if (decode_localization_pose(kLayout, f, s))
    SKID_FUZZ_CHECK(s.fix ? std::isfinite(s.x_m) && std::isfinite(s.y_m) : std::isnan(s.x_m) && std::isnan(s.y_m));
  std::int16_t bam = 0;
  if (decode_localization_twist(kLayout, f, s, &bam)) {
    SKID_FUZZ_CHECK(std::isfinite(s.vx_mps) && std::isfinite(s.vy_mps) && std::isfinite(s.omega_radps));
    SKID_FUZZ_CHECK(s.theta_rad >= -3.1415926535897932 - 1e-12 && s.theta_rad < 3.1415926535897932 + 1e-12);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  HeartbeatConsumer<kWheelCount + 1> heartbeat;
  EmcyConsumer<kWheelCount + 1> emcy_consumer;
  for (int w = 0; w < kWheelCount; ++w) {
    heartbeat.add_node(kLayout.drive_node[w], 250000);
    emcy_consumer.add_node(kLayout.drive_node[w]);
  }
  RpdoSyncLatch latch;
  latch.configure(1);
  ThetaUnwrapper unwrap;
  fuzz::RecordReader in(data, size);
  fuzz::Record r;
  std::uint64_t now_us = 0;
  while (in.next(r)) {
    const hal::CanFrame& f = r.frame;
    now_us += 1000;
    nmt_and_heartbeat(f);
    emcy(f);
    sync(f);
    sdo(f);
    pdo(f, f.data + 4);
    layout_frames(f);
    HeartbeatEvent ev;
    (void)heartbeat.on_frame(f, now_us, &ev);
    HeartbeatEvent events[8];
    SKID_FUZZ_CHECK(heartbeat.check_timeouts(now_us, events, 8) <= 8);
    (void)emcy_consumer.on_frame(f, now_us);
    hal::CanFrame held;
    (void)latch.on_frame(f);
    if ((r.op & 1u) != 0) (void)latch.on_sync(held);
    (void)decode_statusword(static_cast<std::uint16_t>(f.data[0] | f.data[1] << 8));
    SKID_FUZZ_CHECK(std::isfinite(unwrap.update(static_cast<std::int16_t>(f.data[2] | f.data[3] << 8))));
  }
  return 0;
}

// ControlNode against scripted frames: a hand-written peer answers boot-up and every SDO request, then
// the test plays the drives and the localization node frame by frame.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "app/control_node.hpp"
#include "canopen/301/emcy.hpp"
#include "canopen/301/nmt.hpp"
#include "canopen/301/sync.hpp"
#include "canopen/402/cia402.hpp"
#include "canopen/robot_bus_layout.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using hal::CanFrame;

namespace {

/// u fixed by the test; records what it was given.
class FixedController final : public control::TrackingController<double> {
 public:
  Eigen::Vector2d u{0, 0};
  mutable int evaluations = 0;
  mutable model::StateVector<double> last_x = model::StateVector<double>::Zero();
  mutable double last_ref_x = 0;
  control::ControllerKind kind() const override { return control::ControllerKind::kIol; }
  int state_dim() const override { return 0; }
  control::ControlOutput<double> evaluate(const trajectory::ReferenceSample<double>& ref,
                                          const model::StateVector<double>& x, const State&, State* xc_dot) const override {
    ++evaluations;
    last_x = x;
    last_ref_x = ref.p[0];
    if (xc_dot != nullptr) xc_dot->setZero();
    control::ControlOutput<double> out;
    out.u = u;
    out.e.setZero();
    out.y.setZero();
    out.eta = 0;
    out.det_kg = 0;
    return out;
  }
};

/// Records every frame with its transmit deadline; refuses (and records nothing) while `refuse` is set.
struct VectorSink final : canopen::FrameSink {
  std::vector<CanFrame> frames;
  std::vector<std::uint64_t> deadlines;
  bool refuse = false;
  std::size_t refused = 0;
  bool send(const CanFrame& f, std::uint64_t tx_deadline_us) override {
    if (refuse) {
      ++refused;
      return false;
    }
    frames.push_back(f);
    deadlines.push_back(tx_deadline_us);
    return true;
  }
};

struct Records final : app::CycleObserver {
  std::vector<app::CycleRecord> r;
  void on_cycle(const app::CycleRecord& c) override { r.push_back(c); }
};

CanFrame frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f = CanFrame::standard(id, static_cast<std::uint8_t>(bytes.size()));
  int i = 0;
  for (std::uint8_t b : bytes) f.data[i++] = b;
  return f;
}

constexpr std::uint16_t kOpEnabled = 0x0037;  // ready, switched on, operation enabled, voltage, quick stop off

}  // namespace

TEST_GROUP(ControlNode) {
  app::ControlNodeConfig cfg;
  model::VehicleParams<double> vp;
  trajectory::AnyTrajectory<double> traj;
  FixedController ctrl;
  VectorSink sink;
  Records rec;
  app::ControlNode* node = nullptr;
  std::uint64_t now = 1000;
  std::size_t served = 0;

  void setup() override {
    cfg.period_us = 2000;
    cfg.cycles = 1000;
    cfg.feedback_deadline_us = 1000;
    cfg.startup.peak_torque_nm = 99.99;  // 0x6072 = 3333 per mille of the 30 N m read from 0x6076
  }
  void teardown() override { delete node; }
  void make() {
    node = new app::ControlNode(cfg, vp, traj, ctrl, sink);
    node->set_observer(&rec);
  }
  // Answers every SDO request sent so far: downloads acknowledged, the read of 0x6076 with 30 N m.
  void serve_sdo() {
    while (served < sink.frames.size()) {
      const CanFrame f = sink.frames[served++];
      const std::uint32_t id = f.identifier();
      if (id < 0x601 || id > 0x67F) continue;
      const std::uint32_t node_id = id - 0x600;
      if (f.data[0] == 0x40) {  // upload request
        CHECK_EQUAL(0x76, f.data[1]);
        CHECK_EQUAL(0x60, f.data[2]);
        node->on_frame(frame(0x580 + node_id, {0x43, 0x76, 0x60, 0x00, 0x30, 0x75, 0x00, 0x00}), now);  // 30000 mN m
      } else {
        node->on_frame(frame(0x580 + node_id, {0x60, f.data[1], f.data[2], f.data[3], 0, 0, 0, 0}), now);
      }
    }
  }
  void feedback(std::uint16_t sw, const canopen::LocalizationState& s) {
    const double rated[4] = {30, 30, 30, 30};
    for (int w = 0; w < 4; ++w) {
      canopen::DriveFeedback fb{sw, 0.0, 0.0};
      node->on_frame(canopen::encode_drive_feedback(cfg.startup.layout, w, fb, rated[w], nullptr), now);
    }
    node->on_frame(canopen::encode_localization_pose(cfg.startup.layout, s, nullptr), now);
    node->on_frame(canopen::encode_localization_twist(cfg.startup.layout, s, nullptr), now);
  }
  void drives_report(std::uint16_t sw) {
    for (int w = 0; w < 4; ++w)
      node->on_frame(canopen::encode_drive_feedback(cfg.startup.layout, w, {sw, 0.0, 0.0}, 30.0, nullptr), now);
  }
  // Runs a stop to its end: the next periods' SYNCs, each answered by the drives with statusword sw.
  // Returns the SYNCs it took (the drives report the stop at the first one after the command).
  int complete_stop(std::uint16_t sw = 0x0040) {
    int syncs = 0;
    for (int i = 0; i < 1000 && node->active(); ++i) {
      const std::uint64_t n = node->counters().syncs_sent;
      now = node->next_deadline_us();
      node->on_time(now);
      syncs += static_cast<int>(node->counters().syncs_sent - n);
      if (node->active()) drives_report(sw);
    }
    return syncs;
  }
  const app::FaultRecord& first_fault() const { return node->supervisor().first_fault(); }
  void sync_now() {
    CHECK_FALSE(node->awaiting());
    now = node->next_deadline_us();
    node->on_time(now);
  }
  void to_running(const canopen::LocalizationState& s = {}) {
    make();
    node->start(now);
    CHECK(sink.frames.at(0) == frame(0x000, {0x82, 0x00}));
    CHECK_TRUE(node->awaiting());
    for (int n : {1, 2, 3, 4, 16}) node->on_frame(canopen::encode_boot_up(static_cast<std::uint8_t>(n)), now);
    serve_sdo();
    CHECK(sink.frames.back() == frame(0x000, {0x01, 0x00}));  // NMT start all
    CHECK(node->phase() == app::NodePhase::kStartup);
    sync_now();
    CHECK(sink.frames.back() == frame(0x080, {0x01}));
    CHECK_TRUE(node->awaiting());
    feedback(kOpEnabled, s);
    CHECK(node->phase() == app::NodePhase::kRunning);
  }
  std::size_t count_id(std::uint32_t id, std::size_t from = 0) const {
    std::size_t n = 0;
    for (std::size_t i = from; i < sink.frames.size(); ++i) n += sink.frames[i].identifier() == id ? 1 : 0;
    return n;
  }
};

TEST(ControlNode, StartupReachesRunningAtTheFirstSyncWithAllDrivesEnabled) {
  make();
  node->start(now);
  CHECK(node->phase() == app::NodePhase::kStartup);
  CHECK_TRUE(node->awaiting());  // boot-ups
  for (int n : {1, 2, 3, 4, 16}) node->on_frame(canopen::encode_boot_up(static_cast<std::uint8_t>(n)), now);
  CHECK_TRUE(node->awaiting());  // SDO reply
  serve_sdo();
  // 40 transfers per drive: the read of 0x6076, 0x6060, 0x1017, 0x6072, 0x1016:1, 0x6007, 0x1006 = 0,
  // 0x1019, 0x1006 = T, 0x1007, then 30 for the four PDOs; localization (21): 0x1017, the four SYNC
  // objects, TPDO1 (7: COB-ID, count 0, 2 entries, count, type, COB-ID), TPDO2 (9: 4 entries).
  CHECK_EQUAL(4u * 40u + 21u, count_id(0x601) + count_id(0x602) + count_id(0x603) + count_id(0x604) + count_id(0x610));
  // Enable phase: first SYNC one period after NMT start; drives in switch on disabled get shutdown.
  sync_now();
  CHECK_EQUAL(now, node->last_sync_us());
  const std::size_t before = sink.frames.size();
  feedback(0x0040, {});
  CHECK(node->phase() == app::NodePhase::kStartup);
  CHECK_EQUAL(1u, count_id(0x201, before));
  CHECK(sink.frames[before] == frame(0x201, {0x06, 0x00}));
  CHECK_FALSE(node->awaiting());
  CHECK_TRUE(rec.r.empty());
  // Next SYNC: all four report operation enabled -> this SYNC is t = 0 and the first cycle runs.
  sync_now();
  feedback(kOpEnabled, {});
  CHECK(node->phase() == app::NodePhase::kRunning);
  CHECK_EQUAL(2u, node->run_start_sync());
  CHECK_EQUAL(1u, rec.r.size());
  CHECK_EQUAL(0u, rec.r[0].k);
  CHECK_EQUAL(app::feedback_bit::kComplete, rec.r[0].feedback);
  CHECK_EQUAL(0x200u, sink.frames.back().identifier());
}

TEST(ControlNode, OneCycleFeedbackInTargetsOutWithHandComputedBytes) {
  // F1 = 400 N, F2 = 63 N m, tau = 0.315 m: F_left + F_right = 200 N, F_right - F_left = 100 N, so
  // F_left = 50 N, F_right = 150 N; r = 0.2 m: 10 N m on wheels 1, 4 and 30 N m on wheels 2, 3;
  // rated 30 N m: 333.3 -> 333 = 0x014D and 1000 = 0x03E8 per mille.
  ctrl.u = Eigen::Vector2d(400.0, 63.0);
  canopen::LocalizationState s;
  s.x_m = 1.2345;
  s.y_m = -0.5;
  s.theta_rad = 0.5;
  s.vx_mps = 0.8;
  s.vy_mps = -0.1;
  s.omega_radps = 0.25;
  to_running(s);
  CHECK(sink.frames.back() == frame(0x200, {0x4D, 0x01, 0xE8, 0x03, 0xE8, 0x03, 0x4D, 0x01}));
  const app::CycleRecord& r = rec.r.at(0);
  DOUBLES_EQUAL(1.2345, r.measured[0], 1e-12);
  DOUBLES_EQUAL(-0.5, r.measured[1], 1e-12);
  DOUBLES_EQUAL(5215 * 2 * M_PI / 65536, r.measured[2], 1e-12);  // 0.5 rad as a binary angle
  DOUBLES_EQUAL(0.8, r.measured[3], 1e-12);
  DOUBLES_EQUAL(-0.1, r.measured[4], 1e-12);
  DOUBLES_EQUAL(0.25, r.measured[5], 1e-12);
  DOUBLES_EQUAL(1.2345, ctrl.last_x[0], 1e-12);
  DOUBLES_EQUAL(traj.sample(0.0).p[0], ctrl.last_ref_x, 1e-12);
  DOUBLES_EQUAL(9.99, r.torque_command.nm[0], 1e-9);  // as sent: 333 per mille of 30 N m
  DOUBLES_EQUAL(30.0, r.torque_command.nm[1], 1e-9);
  CHECK_FALSE(r.torque_clamped);
  // Second cycle at t = T with the reference sampled there; clamp to 0x6072 = 3333 per mille (99.99 N m).
  ctrl.u = Eigen::Vector2d(4000.0, 0.0);
  sync_now();
  CHECK(sink.frames.back() == frame(0x080, {0x02}));
  feedback(kOpEnabled, s);
  CHECK(sink.frames.back() == frame(0x200, {0x05, 0x0D, 0x05, 0x0D, 0x05, 0x0D, 0x05, 0x0D}));
  CHECK_EQUAL(1u, rec.r.at(1).k);
  DOUBLES_EQUAL(0.002, rec.r.at(1).t_s, 1e-15);
  DOUBLES_EQUAL(traj.sample(0.002).p[0], ctrl.last_ref_x, 1e-12);
  CHECK_TRUE(rec.r.at(1).torque_clamped);
  CHECK_EQUAL(1u, node->counters().torque_clamps);
}

TEST(ControlNode, MissingFeedbackStopsTheDrivesAfterThreeCycles) {
  to_running();
  for (int i = 0; i < 3; ++i) {
    now = node->next_deadline_us();
    node->on_time(now);  // the previous SYNC's feedback never came (the first one did)
  }
  CHECK_EQUAL(2u, node->counters().missing_feedback);
  CHECK(node->phase() == app::NodePhase::kRunning);
  std::size_t before = sink.frames.size();
  now = node->next_deadline_us();
  node->on_time(now);
  // The stop begins: zero targets, quick stop to each drive; SYNC goes on so that the drives report.
  CHECK(node->phase() == app::NodePhase::kStopping);
  CHECK(first_fault().code == app::FaultCode::kFeedbackMissing);
  CHECK(first_fault().reaction == app::Reaction::kQuickStop);
  CHECK_EQUAL(3u, first_fault().aux);  // cycles in a row
  CHECK(sink.frames.at(before) == frame(0x200, {0, 0, 0, 0, 0, 0, 0, 0}));
  for (std::uint32_t n = 1; n <= 4; ++n) CHECK(sink.frames.at(before + n) == frame(0x200 + n, {0x02, 0x00}));  // quick stop
  CHECK_EQUAL(0u, count_id(0x000, before));  // no NMT stop before the drives report
  drives_report(0x0040);  // switch on disabled: the quick stop has completed
  CHECK(node->phase() == app::NodePhase::kFailed);
  CHECK(sink.frames.back() == frame(0x000, {0x02, 0x00}));
  CHECK_FALSE(node->active());
  CHECK_FALSE(node->awaiting());
}

TEST(ControlNode, HeartbeatTimeoutFails) {
  to_running();
  for (int n : {1, 2, 3, 4, 16})
    node->on_frame(canopen::encode_heartbeat(static_cast<std::uint8_t>(n), canopen::NmtState::kOperational), now);
  const std::uint64_t t_hb = now;
  // Cycles with complete feedback but no heartbeat: fails once more than 250 ms have passed.
  while (node->next_deadline_us() - t_hb <= 250000) {
    sync_now();
    feedback(kOpEnabled, {});
  }
  CHECK(node->phase() == app::NodePhase::kRunning);
  now = node->next_deadline_us();
  node->on_time(now);
  CHECK(node->phase() == app::NodePhase::kFailed);  // every node silent: no drive can report, NMT stop at once
  CHECK(first_fault().code == app::FaultCode::kHeartbeatTimeout);
  CHECK_EQUAL(1, first_fault().node);
  CHECK_EQUAL(5u, node->counters().heartbeat_timeouts);  // all five nodes fell silent together
  CHECK(sink.frames.back() == frame(0x000, {0x02, 0x00}));
}

TEST(ControlNode, EmcyWithAnErrorCodeFails) {
  to_running();
  canopen::EmcyMessage m;
  m.node = 3;
  m.error_code = 0x2310;
  node->on_frame(canopen::encode_emcy(m), now);
  CHECK(node->phase() == app::NodePhase::kStopping);
  CHECK(first_fault().code == app::FaultCode::kEmcy);
  CHECK_EQUAL(3, first_fault().node);
  CHECK_EQUAL(0x2310u, first_fault().detail);
  CHECK_EQUAL(0u, first_fault().cycle);
  // Zero targets and quick stop on the EMCY's reception; the drives report the stop at the next SYNC.
  CHECK_EQUAL(1, complete_stop());
  CHECK(node->phase() == app::NodePhase::kFailed);
  CHECK(sink.frames.back() == frame(0x000, {0x02, 0x00}));
}

TEST(ControlNode, DriveLeavingOperationEnabledFails) {
  to_running();
  sync_now();
  node->on_frame(canopen::encode_drive_feedback(cfg.startup.layout, 1, {0x0008, 0, 0}, 30.0, nullptr), now);  // fault
  CHECK(node->phase() == app::NodePhase::kStopping);
  CHECK(first_fault().code == app::FaultCode::kDriveLeftOperationEnabled);
  CHECK_EQUAL(2, first_fault().node);
  CHECK_EQUAL(0x0008u, first_fault().detail);
  // The drive in fault applies no torque: only the other three are awaited.
  CHECK_EQUAL(0x0Du, node->stop_sequence().watched());
  CHECK_EQUAL(1, complete_stop());
  CHECK(node->phase() == app::NodePhase::kFailed);
}

TEST(ControlNode, EndOfRunLogsTheFinalStateAndMakesAControlledStop) {
  cfg.cycles = 2;
  ctrl.u = Eigen::Vector2d(400.0, 63.0);
  to_running();
  sync_now();
  feedback(kOpEnabled, {});
  sync_now();
  const std::size_t before = sink.frames.size();
  const int evals = ctrl.evaluations;
  feedback(kOpEnabled, {});
  // A controlled stop: zero targets and quick stop, NMT stop once the drives report the stop complete.
  CHECK(node->phase() == app::NodePhase::kStopping);
  CHECK(node->supervisor().stop_cause() == app::StopCause::kEndOfRun);
  CHECK(node->supervisor().stop_reaction() == app::Reaction::kControlledStop);
  CHECK_EQUAL(before + 5, sink.frames.size());
  drives_report(0x0040);
  CHECK(node->phase() == app::NodePhase::kFinished);
  CHECK(first_fault().code == app::FaultCode::kNone);
  CHECK_EQUAL(3u, rec.r.size());
  CHECK_TRUE(rec.r[2].final);
  CHECK_EQUAL(2u, rec.r[2].k);
  CHECK_EQUAL(evals + 1, ctrl.evaluations);
  CHECK_EQUAL(0.0, rec.r[2].torque_command.nm[0]);
  CHECK(sink.frames.at(before) == frame(0x200, {0, 0, 0, 0, 0, 0, 0, 0}));
  for (std::uint32_t n = 1; n <= 4; ++n) CHECK(sink.frames.at(before + n) == frame(0x200 + n, {0x02, 0x00}));  // quick stop
  CHECK(sink.frames.back() == frame(0x000, {0x02, 0x00}));
  CHECK_EQUAL(before + 6, sink.frames.size());
}

TEST(ControlNode, BootUpMissingFailsWithTheNode) {
  make();
  node->start(now);
  for (int n : {1, 2, 4, 16}) node->on_frame(canopen::encode_boot_up(static_cast<std::uint8_t>(n)), now);
  for (int i = 0; i < 2100 && node->active(); ++i) {
    now += 1000;
    node->on_time(now);
  }
  CHECK(node->phase() == app::NodePhase::kFailed);
  CHECK(first_fault().code == app::FaultCode::kBootUpTimeout);
  CHECK_EQUAL(3, first_fault().node);
  CHECK_FALSE(first_fault().running);
}

TEST(ControlNode, ConfigCheckNamesTheField) {
  cfg.feedback_deadline_us = 5000;
  STRCMP_EQUAL("feedback_deadline_us", cfg.check().field);
  cfg.feedback_deadline_us = 1000;
  cfg.max_missing_cycles = 0;
  STRCMP_EQUAL("max_missing_cycles", cfg.check().field);
}

TEST(ControlNode, StartWithAnInvalidConfigurationFailsNamingTheFieldAndTheRange) {
  cfg.max_missing_cycles = 0;
  make();
  node->start(now);
  CHECK(node->phase() == app::NodePhase::kFailed);
  CHECK(first_fault().code == app::FaultCode::kConfigInvalid);
  STRCMP_EQUAL("max_missing_cycles", node->config_error().field);
  STRCMP_EQUAL(">= 1", node->config_error().allowed);
  // No start-up frame (NMT reset) went out; only the stop: zero targets, quick stop to each drive, NMT stop.
  CHECK_EQUAL(1u, count_id(0x000));  // the NMT stop only
  CHECK(sink.frames.at(0) == frame(0x200, {0, 0, 0, 0, 0, 0, 0, 0}));
  CHECK(sink.frames.back() == frame(0x000, {0x02, 0x00}));
  CHECK_EQUAL(6u, sink.frames.size());
}

TEST(ControlNode, TargetsAndSyncCarryTheNextSyncAsDeadlineStopFramesNone) {
  cfg.cycles = 1;
  to_running();
  // SYNC sent at `now`, targets on its feedback at `now`: both stale once the next SYNC is due.
  const std::uint64_t t_sync = now;
  CHECK_EQUAL(0x200u, sink.frames.back().identifier());
  CHECK_EQUAL(t_sync + 2000u, sink.deadlines.back());
  CHECK(sink.frames[sink.frames.size() - 2] == frame(0x080, {0x01}));  // SYNC 1 (the run's t = 0), then the targets
  CHECK_EQUAL(t_sync + 2000u, sink.deadlines[sink.frames.size() - 2]);
  // Start-up frames (NMT, SDO) and the end-of-run frames have no deadline.
  CHECK_EQUAL(hal::kNoTxDeadline, sink.deadlines.front());
  const std::size_t before = sink.frames.size();
  sync_now();
  feedback(kOpEnabled, {});  // k = 1 = cycles: final record, zero targets, quick stop
  drives_report(0x0040);     // the drives report the stop: NMT stop
  CHECK(node->phase() == app::NodePhase::kFinished);
  CHECK_EQUAL(before + 1 + 6, sink.frames.size());  // SYNC, then the six stop frames
  for (std::size_t i = before + 1; i < sink.frames.size(); ++i) CHECK_EQUAL(hal::kNoTxDeadline, sink.deadlines[i]);
  CHECK_EQUAL(1u, node->counters().targets_sent);
  CHECK_EQUAL(0u, node->counters().tx_refused);
}

TEST(ControlNode, RefusedFramesAreCounted) {
  to_running();
  sink.refuse = true;
  sync_now();  // the SYNC is refused
  feedback(kOpEnabled, {});  // so are the targets of this cycle
  CHECK_EQUAL(2u, node->counters().tx_refused);
  CHECK_EQUAL(2u, node->counters().targets_sent);  // offered, whether queued or not
  CHECK_EQUAL(2u, node->counters().syncs_sent);
  CHECK(node->phase() == app::NodePhase::kRunning);
}

TEST(ControlNode, BusOffWhileRunningFailsAndTheRefusedStopFramesAreCounted) {
  to_running();
  node->on_bus_state(hal::CanBusState::kErrorWarning, now);
  node->on_bus_state(hal::CanBusState::kErrorPassive, now);
  node->on_bus_state(hal::CanBusState::kErrorPassive, now);  // still passive: counted once
  node->on_bus_state(hal::CanBusState::kErrorActive, now);
  node->on_bus_state(hal::CanBusState::kErrorPassive, now + 7);
  node->on_bus_state(hal::CanBusState::kErrorPassive, now + 9);
  CHECK_EQUAL(2u, node->counters().error_passive);
  CHECK_TRUE(node->supervisor().latched(app::FaultCode::kErrorPassive));  // a warning
  CHECK_EQUAL(2u, node->supervisor().count(app::FaultCode::kErrorPassive));
  CHECK_EQUAL(now + 7, node->bus_state_since_us());
  CHECK(node->phase() == app::NodePhase::kRunning);
  sync_now();
  const std::size_t before = sink.frames.size();
  sink.refuse = true;  // a bus-off controller takes no frame
  node->on_bus_state(hal::CanBusState::kBusOff, now);
  CHECK(node->phase() == app::NodePhase::kFailed);  // nothing can go out or come in: NMT stop at once
  CHECK(first_fault().code == app::FaultCode::kBusOff);
  CHECK(first_fault().reaction == app::Reaction::kDisableVoltage);
  CHECK_TRUE(first_fault().running);
  CHECK_EQUAL(1u, first_fault().cycle);
  CHECK_EQUAL(1u, node->counters().bus_off);
  CHECK_EQUAL(6u, node->counters().tx_refused);  // zero targets, 4 disable voltage, NMT stop
  CHECK_EQUAL(before, sink.frames.size());
  CHECK(node->bus_state() == hal::CanBusState::kBusOff);
}

TEST(ControlNode, BusOffBeforeStartFailsAtTheFirstReportAfterStart) {
  make();
  node->on_bus_state(hal::CanBusState::kBusOff, now);  // idle: nothing to stop
  CHECK(node->phase() == app::NodePhase::kIdle);
  node->start(now);
  node->on_bus_state(hal::CanBusState::kBusOff, now);
  CHECK(node->phase() == app::NodePhase::kFailed);
  CHECK(first_fault().code == app::FaultCode::kBusOff);
  CHECK_FALSE(first_fault().running);
}

TEST(ControlNode, NonFiniteControllerOutputIsAFaultAndItsTargetsNeverLeave) {
  to_running();
  ctrl.u = Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0);
  sync_now();
  const std::size_t before = sink.frames.size();
  feedback(kOpEnabled, {});
  CHECK(node->phase() == app::NodePhase::kStopping);
  CHECK(first_fault().code == app::FaultCode::kControllerNonFinite);
  CHECK_EQUAL(1u, first_fault().cycle);
  // The cycle's record is logged, then zero targets and quick stop: no frame carries the NaN's torque.
  CHECK(sink.frames.at(before) == frame(0x200, {0, 0, 0, 0, 0, 0, 0, 0}));
  CHECK_EQUAL(1u, node->counters().targets_sent);  // cycle 0's only
  CHECK_EQUAL(1, complete_stop());
  CHECK(node->phase() == app::NodePhase::kFailed);
}

TEST(ControlNode, AFailedNodeStaysFailedUntilResetThenStartsAgain) {
  to_running();
  canopen::EmcyMessage m;
  m.node = 1;
  m.error_code = 0x5000;
  node->on_frame(canopen::encode_emcy(m), now);
  complete_stop();
  CHECK(node->phase() == app::NodePhase::kFailed);
  const std::size_t before = sink.frames.size();
  node->start(now);  // latched: nothing happens
  CHECK(node->phase() == app::NodePhase::kFailed);
  CHECK_EQUAL(before, sink.frames.size());
  CHECK_TRUE(node->supervisor().latched(app::FaultCode::kEmcy));
  CHECK_TRUE(node->reset(now));
  CHECK(node->phase() == app::NodePhase::kIdle);
  CHECK_FALSE(node->supervisor().latched(app::FaultCode::kEmcy));
  node->start(now);
  CHECK(node->phase() == app::NodePhase::kStartup);
  CHECK(sink.frames.at(before) == frame(0x000, {0x82, 0x00}));  // NMT reset communication: a new start-up
}

TEST(ControlNode, AStopRequestLogsTheNextCycleAsTheStopAndEndsStopped) {
  to_running();
  node->request_stop(now);
  CHECK(node->phase() == app::NodePhase::kRunning);  // until the next complete feedback
  sync_now();
  feedback(kOpEnabled, {});
  CHECK(node->phase() == app::NodePhase::kStopping);
  CHECK_TRUE(rec.r.back().final);
  CHECK_TRUE(rec.r.back().stop);
  CHECK_EQUAL(1u, rec.r.back().k);
  complete_stop();
  CHECK(node->phase() == app::NodePhase::kStopped);
  CHECK(first_fault().code == app::FaultCode::kNone);
  CHECK(sink.frames.back() == frame(0x000, {0x02, 0x00}));
}

TEST(ControlNode, TheMasterProducesItsHeartbeatFromStartOnPreOperationalThenOperational) {
  make();
  node->start(now);
  const std::uint64_t t0 = now;
  for (int n : {1, 2, 3, 4, 16}) node->on_frame(canopen::encode_boot_up(static_cast<std::uint8_t>(n)), now);
  // Before the configuration is done: pre-operational (0x7F) every 50 ms (can.master_heartbeat_ms) from t0.
  std::vector<std::uint64_t> at;
  std::vector<std::uint8_t> state;
  std::size_t seen = sink.frames.size();
  const auto collect = [&] {
    for (; seen < sink.frames.size(); ++seen) {
      if (sink.frames[seen].identifier() != 0x77F) continue;
      CHECK_EQUAL(1, sink.frames[seen].dlc);
      at.push_back(now);
      state.push_back(sink.frames[seen].data[0]);
    }
  };
  while (now < t0 + 120000) {
    now = node->next_deadline_us();
    node->on_time(now);
    collect();
  }
  CHECK_EQUAL(2u, at.size());
  CHECK_EQUAL(t0 + 50000, at[0]);
  CHECK_EQUAL(t0 + 100000, at[1]);
  CHECK_EQUAL(0x7F, state[0]);
  serve_sdo();  // configuration done: NMT start, then operational (0x05)
  while (now < t0 + 220000) {
    now = node->next_deadline_us();
    node->on_time(now);
    if (node->awaiting()) feedback(kOpEnabled, {});
    collect();
  }
  CHECK_EQUAL(4u, at.size());
  CHECK_EQUAL(t0 + 200000, at[3]);
  CHECK_EQUAL(0x05, state[3]);
}

TEST(ControlNode, AShortEmcyIsCountedAndReportedNotDropped) {
  to_running();
  node->on_frame(frame(0x083, {}), now);  // DLC 0: no error code to act on; a warning, the run goes on
  CHECK_EQUAL(1u, node->counters().short_emcy);
  CHECK_TRUE(node->supervisor().latched(app::FaultCode::kShortEmcy));
  CHECK_EQUAL(3, node->supervisor().last_report().node);
  CHECK_EQUAL(0u, node->supervisor().last_report().detail);  // its DLC
  CHECK(node->phase() == app::NodePhase::kRunning);
  node->on_frame(frame(0x083, {0x00, 0x10, 0x01}), now);  // DLC 3 with error code 0x1000: also an EMCY fault
  CHECK_EQUAL(2u, node->counters().short_emcy);
  CHECK_EQUAL(2u, node->supervisor().count(app::FaultCode::kShortEmcy));
  CHECK(first_fault().code == app::FaultCode::kEmcy);
  CHECK_EQUAL(0x1000u, first_fault().detail);
  CHECK(node->phase() == app::NodePhase::kStopping);
}

TEST(ControlNode, ADriveThatRebootsOrLeavesOperationalStopsTheRobot) {
  to_running();
  node->on_frame(canopen::encode_heartbeat(2, canopen::NmtState::kOperational), now);
  node->on_frame(canopen::encode_boot_up(2), now);  // drive 2 reset itself: its configuration is gone
  CHECK(first_fault().code == app::FaultCode::kNodeRebooted);
  CHECK_EQUAL(2, first_fault().node);
  CHECK(node->phase() == app::NodePhase::kStopping);

  delete node;
  node = nullptr;
  sink.frames.clear();
  served = 0;
  to_running();
  node->on_frame(canopen::encode_heartbeat(16, canopen::NmtState::kOperational), now);
  node->on_frame(canopen::encode_heartbeat(16, canopen::NmtState::kPreOperational), now);  // its PDOs stop
  CHECK(first_fault().code == app::FaultCode::kNodeStateChanged);
  CHECK_EQUAL(16, first_fault().node);
  CHECK_EQUAL(static_cast<std::uint32_t>(canopen::NmtState::kPreOperational), first_fault().detail);
  CHECK_EQUAL(1, complete_stop());
  CHECK(node->phase() == app::NodePhase::kFailed);
}

TEST(ControlNode, TargetsRefusedForMaxMissingCyclesInARowStopTheRobot) {
  to_running();
  sink.refuse = true;
  for (int i = 0; i < 2; ++i) {
    sync_now();
    feedback(kOpEnabled, {});
    CHECK(node->phase() == app::NodePhase::kRunning);
    CHECK_TRUE(node->supervisor().latched(app::FaultCode::kFrameRefused));  // a warning
  }
  sync_now();
  feedback(kOpEnabled, {});  // the third cycle in a row whose targets did not go out
  CHECK(first_fault().code == app::FaultCode::kTargetsRefused);
  CHECK_EQUAL(3u, first_fault().aux);
  CHECK_EQUAL(3u, first_fault().cycle);
}

TEST(ControlNode, ATrackingErrorBeyondItsBoundForTheConfiguredCyclesIsAControlledStopThatBrakes) {
  cfg.max_tracking_error_m = 0.5;
  cfg.tracking_error_cycles = 5;
  canopen::LocalizationState far;
  far.x_m = 50.0;  // every reference of the default trajectory is tens of metres away
  far.vx_mps = 1.0;
  to_running(far);  // cycle 0: the first beyond the bound
  for (int k = 1; k < 4; ++k) {
    sync_now();
    feedback(kOpEnabled, far);
    CHECK(node->phase() == app::NodePhase::kRunning);
  }
  sync_now();
  const std::size_t before = sink.frames.size();
  feedback(kOpEnabled, far);  // cycle 4: the 5th in a row
  CHECK(node->phase() == app::NodePhase::kStopping);
  CHECK(first_fault().code == app::FaultCode::kTrackingErrorExceeded);
  CHECK_EQUAL(4u, first_fault().cycle);
  CHECK_EQUAL(5u, first_fault().aux);
  CHECK(first_fault().detail > 40000u);  // [mm]
  CHECK(node->supervisor().stop_reaction() == app::Reaction::kControlledStop);
  CHECK_TRUE(node->stop_sequence().decelerating());
  // The braking step from vx = 1 m/s: F1 = -m a_max, F2 = 0, a quarter of F1 r per wheel, no drive command.
  const double per_wheel_nm = -vp.mass_kg * cfg.braking.decel_mps2 * vp.wheel_radius_m / 4.0;
  std::int16_t p[4];
  CHECK(canopen::decode_torque_targets_raw(cfg.startup.layout, sink.frames.back(), p));
  for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(per_wheel_nm, canopen::permille_to_torque(p[w], 30.0), 0.015 + 1e-12);
  for (std::size_t i = before; i < sink.frames.size(); ++i) CHECK(sink.frames[i].identifier() != 0x201);
  // The next periods brake again at each complete feedback; standstill ends the braking: quick stop.
  sync_now();
  CHECK_TRUE(node->awaiting());
  feedback(kOpEnabled, far);
  CHECK_EQUAL(2u, node->counters().braking_cycles);
  CHECK_TRUE(node->stop_sequence().decelerating());
  sync_now();
  canopen::LocalizationState still = far;
  still.vx_mps = 0.0;
  const std::size_t at_still = sink.frames.size();
  feedback(kOpEnabled, still);
  CHECK_FALSE(node->stop_sequence().decelerating());
  CHECK(sink.frames.at(at_still) == frame(0x200, {0, 0, 0, 0, 0, 0, 0, 0}));
  for (std::uint32_t n = 1; n <= 4; ++n) CHECK(sink.frames.at(at_still + n) == frame(0x200 + n, {0x02, 0x00}));
  complete_stop();
  CHECK(node->phase() == app::NodePhase::kFailed);
}

TEST(ControlNode, FeedbackMissingWhileBrakingTurnsTheControlledStopIntoAQuickStop) {
  canopen::LocalizationState moving;
  moving.vx_mps = 2.0;
  to_running(moving);
  node->request_stop(now);
  sync_now();
  feedback(kOpEnabled, moving);  // the stop's cycle: braking begins
  CHECK_TRUE(node->stop_sequence().decelerating());
  const std::size_t before = sink.frames.size();
  // The first SYNC opens a period, the next three close periods without feedback (nothing answers).
  const std::uint64_t s0 = node->counters().syncs_sent;
  while (node->counters().syncs_sent < s0 + 3) {
    CHECK_TRUE(node->stop_sequence().decelerating());
    now = node->next_deadline_us();
    node->on_time(now);
  }
  CHECK_TRUE(node->stop_sequence().decelerating());
  while (node->counters().syncs_sent < s0 + 4 && node->stop_sequence().decelerating()) {
    now = node->next_deadline_us();
    node->on_time(now);
  }
  // The third period without feedback: kFeedbackMissing, a quick stop; the drive command at once.
  CHECK(first_fault().code == app::FaultCode::kFeedbackMissing);
  CHECK(node->supervisor().stop_reaction() == app::Reaction::kQuickStop);
  CHECK_FALSE(node->stop_sequence().decelerating());
  CHECK_EQUAL(4u, count_id(0x201, before) + count_id(0x202, before) + count_id(0x203, before) + count_id(0x204, before));
  complete_stop();
  CHECK(node->phase() == app::NodePhase::kFailed);
}

TEST(ControlNode, TheEndOfAPeriodForTheCurrentSyncStopsTheWaitAnEarlierOneIsIgnored) {
  to_running();
  sync_now();  // SYNC counter 2 (1: t = 0)
  CHECK(sink.frames.back() == frame(0x080, {0x02}));
  drives_report(kOpEnabled);  // the localization's frames never come
  CHECK_TRUE(node->awaiting());
  node->end_of_period(1);  // a late one, for the SYNC before: ignored
  CHECK_TRUE(node->awaiting());
  node->end_of_period(2);
  CHECK_FALSE(node->awaiting());
  CHECK_EQUAL(0u, node->counters().missing_feedback);
  sync_now();  // the period ends: a cycle without complete feedback, and the next SYNC is awaited again
  CHECK_EQUAL(1u, node->counters().missing_feedback);
  CHECK_EQUAL(1u, node->supervisor().missing_in_row());
  CHECK_TRUE(node->awaiting());
  CHECK_EQUAL(1u, rec.r.size());  // only cycle 0 ran
}

TEST(ControlNode, APoseWithoutAFixIsAWarningAndNotUsed) {
  canopen::LocalizationState s;
  s.x_m = 0.5;
  to_running(s);
  sync_now();
  canopen::LocalizationState lost = s;
  lost.fix = false;
  feedback(kOpEnabled, lost);
  CHECK_TRUE(node->awaiting());  // the cycle lacks its pose
  CHECK_EQUAL(1u, node->counters().localization_no_fix);
  CHECK_TRUE(node->supervisor().latched(app::FaultCode::kLocalizationNoFix));
  CHECK(node->supervisor().first_fault().code == app::FaultCode::kNone);  // a warning
  CHECK(node->phase() == app::NodePhase::kRunning);
  node->on_frame(canopen::encode_localization_pose(cfg.startup.layout, s, nullptr), now);  // a valid one completes it
  CHECK_FALSE(node->awaiting());
  CHECK_EQUAL(2u, rec.r.size());
  DOUBLES_EQUAL(0.5, rec.r.back().measured[0], 1e-12);
}

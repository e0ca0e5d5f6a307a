// The control node's running cycle (SYNC out, feedback in, controller step, targets out) performs no heap
// allocation: malloc/calloc/realloc of this executable are interposed and counted while 500 cycles run
// with the IOL controller; a fixed-capacity sink collects the frames.
#include <cstddef>
#include <cstdlib>
#include <memory>

#include <Eigen/Core>

#include "app/control_node.hpp"
#include "canopen/301/nmt.hpp"
#include "canopen/frame_sink.hpp"
#include "canopen/robot_bus_layout.hpp"
#include "control/iol_controller.hpp"
#include "support/allocation_counter.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using hal::CanFrame;

namespace {

/// Plays the nodes: answers SDO requests (0x6076 = 30 N m) and boot-ups; frames kept in a fixed buffer.
struct Peer final : canopen::FrameSink {
  canopen::FrameBuffer<64> out;
  void send(const CanFrame& f) override { out.send(f); }
};

CanFrame sdo_reply(const CanFrame& req) {
  CanFrame r = CanFrame::standard(0x580 + (req.identifier() - 0x600), 8);
  r.data[0] = req.data[0] == 0x40 ? 0x43 : 0x60;
  r.data[1] = req.data[1];
  r.data[2] = req.data[2];
  r.data[3] = req.data[3];
  if (req.data[0] == 0x40) canopen::put_le(&r.data[4], 30000, 4);
  return r;
}

}  // namespace

TEST_GROUP(ControlNodeAllocation){};

TEST(ControlNodeAllocation, RunningCyclesAllocateNothing) {
  static trajectory::AnyTrajectory<double> traj;
  trajectory::TrajectoryConfig<double> tc;
  tc.type = trajectory::TrajectoryKind::kPolynomial;
  CHECK(traj.init(tc).ok());
  control::IolController<double> iol(control::ControllerModel<double>{}, control::IolGains<double>{});
  app::ControlNodeConfig cfg;
  cfg.cycles = 100000;
  Peer peer;
  static app::ControlNode node(cfg, model::VehicleParams<double>{}, traj, iol, peer);
  std::uint64_t now = 0;
  node.start(now);
  for (int n : {1, 2, 3, 4, 16}) node.on_frame(canopen::encode_boot_up(static_cast<std::uint8_t>(n)), now);
  for (int guard = 0; guard < 1000 && node.awaiting(); ++guard) {
    canopen::FrameBuffer<64> pending;
    for (const CanFrame& f : peer.out) pending.send(f);
    peer.out.clear();
    for (const CanFrame& f : pending)
      if (f.identifier() > 0x600 && f.identifier() < 0x680) node.on_frame(sdo_reply(f), now);
  }
  canopen::LocalizationState s;
  s.vx_mps = 0.5;
  auto cycle = [&] {
    now = node.next_deadline_us();
    node.on_time(now);
    const double rated[4] = {30, 30, 30, 30};
    for (int w = 0; w < 4; ++w)
      node.on_frame(canopen::encode_drive_feedback(cfg.startup.layout, w, {0x0037, 0.0, 0.0}, rated[w], nullptr), now);
    node.on_frame(canopen::encode_localization_pose(cfg.startup.layout, s, nullptr), now);
    node.on_frame(canopen::encode_localization_twist(cfg.startup.layout, s, nullptr), now);
    for (int n : {1, 2, 3, 4, 16})
      node.on_frame(canopen::encode_heartbeat(static_cast<std::uint8_t>(n), canopen::NmtState::kOperational), now);
    s.x_m += 0.001;
    peer.out.clear();
  };
  cycle();
  CHECK(node.phase() == app::NodePhase::kRunning);
  long allocations = 0;
  {
    test::AllocationGuard guard;
    for (int k = 0; k < 500; ++k) cycle();
    allocations = guard.count();
  }
  CHECK(node.phase() == app::NodePhase::kRunning);
  CHECK_EQUAL(501u, node.counters().cycles);
  LONGS_EQUAL(0, allocations);
  // The counter does see an allocation.
  std::unique_ptr<int> p;
  {
    test::AllocationGuard guard;
    p = std::make_unique<int>(3);
    allocations = guard.count();
  }
  CHECK(*p == 3 && allocations >= 1);
}

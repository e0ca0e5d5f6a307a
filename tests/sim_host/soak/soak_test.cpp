// The endurance soak (docs/faults.md, "Endurance soak"): one control node, lock-step at 500 Hz, through
// consecutive runs of the emulated robot (each a fresh robot on the same in-memory bus, as after a power cycle)
// with seeded random faults that the supervisor tolerates: duplicated, reordered and corrupted frames, single
// dropped and delayed feedback frames, single periods without a localization fix, short floods of a foreign
// identifier, localization jumps well within the tracking-error gate. Every other run ends with a drive fault
// (EMCY: fault latched, quick stop), the others at their end (controlled stop); after each the node is reset
// explicitly and started again. Asserted: no heap allocation from the start of tracking to the end of each
// stop (the allocation counter of tests/support), the supervisor's log complete and in order against the
// schedule, the counters equal to what the schedule implies (no counter lost or wrapped), the drives at zero
// torque and stopped after every run.
//
// FiveSimulatedMinutes runs in the default suite (label soak); OneSimulatedHour (label soak-long, disabled in
// the default suite) with ctest -L soak-long or tools/run-soak.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/lockstep_loop.hpp"
#include "app/robot_config.hpp"
#include "bus/in_memory_bus.hpp"
#include "emu/fault_injector.hpp"
#include "emu/robot_emulator.hpp"
#include "hal/lockstep/lockstep_clock.hpp"
#include "scenario/scenario_parser.hpp"
#include "sim/controller_factory.hpp"
#include "support/allocation_counter.hpp"
#include "trajectory/any_trajectory.hpp"

#include <CppUTest/TestHarness.h>

using namespace skid;
using app::FaultCode;
using app::SupervisorEvent;
using app::SupervisorState;

namespace {

constexpr double kT = 0.002;  // 500 Hz
constexpr int kSingles = sim::kMaxFaultEntries;  // single-cycle drops, delays and fixes lost per run

// Every counter the soak relies on is 64 bits wide: at 500 Hz they would wrap after 1.2e9 years. The SYNC
// counter (8 bits, 1..240) wraps every 0.48 s by design; the period-complete frames are matched on it.
static_assert(sizeof(app::NodeCounters::cycles) == 8 && sizeof(app::NodeCounters::syncs_sent) == 8 &&
              sizeof(app::NodeCounters::missing_feedback) == 8 && sizeof(app::NodeCounters::localization_no_fix) == 8,
              "the node's counters are 64-bit");
static_assert(sizeof(emu::InjectionCounts::periods_completed) == 8, "the injector's counters are 64-bit");

/// What one run's schedule implies.
struct RunPlan {
  sim::FaultSchedule faults;
  std::vector<std::uint64_t> no_fix_cycles;  ///< sorted: the kLocalizationNoFix warnings expected, in order
  std::uint64_t missing_cycles = 0;          ///< periods that end without complete feedback
  bool drive_fault = false;
  std::uint64_t fault_cycle = 0;
  int fault_wheel = 0;
};

/// A window around cycle k only (the injector compares t = k T).
void around(std::uint64_t k, double& t0, double& t1) {
  t0 = (static_cast<double>(k) - 0.25) * kT;
  t1 = (static_cast<double>(k) + 0.25) * kT;
}

RunPlan plan_run(std::mt19937& rng, double run_s, bool drive_fault, const canopen::RobotBusLayout& layout) {
  RunPlan p;
  sim::FaultSchedule& f = p.faults;
  f.seed = static_cast<std::uint32_t>(rng() % 1000000000u) + 1u;
  const std::uint32_t feedback_ids[6] = {layout.drive_tpdo1_cob_id(0), layout.drive_tpdo1_cob_id(1),
                                         layout.drive_tpdo1_cob_id(2), layout.drive_tpdo1_cob_id(3),
                                         layout.localization_tpdo1_cob_id(), layout.localization_tpdo2_cob_id()};
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
  };
  const double last_s = run_s - 6.0;  // every fault before the drive fault at run_s - 5 s and the end
  // The single-cycle faults, each in a second of its own (so no two fall into one period or three in a row).
  std::vector<int> seconds;
  for (int s = 1; s < static_cast<int>(last_s); ++s) seconds.push_back(s);
  std::shuffle(seconds.begin(), seconds.end(), rng);
  int next = 0;
  const auto single_cycle = [&] {
    return static_cast<std::uint64_t>(seconds[static_cast<std::size_t>(next++)]) * 500u + rng() % 400u;
  };
  for (int i = 0; i < kSingles; ++i) {
    sim::FrameWindow& d = f.drop[static_cast<std::size_t>(i)];
    around(single_cycle(), d.t0_s, d.t1_s);
    d.cob_id = feedback_ids[rng() % 6];
    d.value = 1.0;
    sim::FrameWindow& l = f.delay[static_cast<std::size_t>(i)];
    around(single_cycle(), l.t0_s, l.t1_s);
    l.cob_id = feedback_ids[rng() % 6];
    l.value = 1.0 + static_cast<double>(rng() % 2);  // 1 or 2 cycles: one period lacks it, the next ones do not
    const std::uint64_t k = single_cycle();
    sim::Window& n = f.localization_nan[static_cast<std::size_t>(i)];
    around(k, n.t0_s, n.t1_s);
    p.no_fix_cycles.push_back(k);
  }
  f.drop_count = f.delay_count = f.localization_nan_count = kSingles;
  std::sort(p.no_fix_cycles.begin(), p.no_fix_cycles.end());
  p.missing_cycles = 3u * kSingles;
  // Frames duplicated and reordered all run long, corrupted rarely where it is tolerated: the pose's lowest byte
  // (X off by at most 25.5 mm for a cycle) and the drives' position frames (not used by the node).
  // (Not the pose: a duplicated "no fix" is a second warning of its cycle.)
  const std::uint32_t duplicated_ids[5] = {feedback_ids[0], feedback_ids[1], feedback_ids[2], feedback_ids[3],
                                           feedback_ids[5]};
  for (int i = 0; i < 2; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    f.duplicate[idx] = {0.0, run_s, static_cast<double>(duplicated_ids[rng() % 5]), uniform(0.01, 0.1)};
    f.reorder[idx] = {0.0, run_s, static_cast<double>(feedback_ids[rng() % 6]), uniform(0.01, 0.1)};
  }
  f.duplicate_count = f.reorder_count = 2;
  f.corrupt[0] = {0.0, run_s, static_cast<double>(layout.localization_tpdo1_cob_id()), 0.001};
  f.corrupt[1] = {0.0, run_s, static_cast<double>(layout.drive_tpdo2_cob_id(static_cast<int>(rng() % 4))), 0.01};
  f.corrupt_count = 2;
  // Two short floods of a foreign identifier, and a localization jump and its return, 5 cm each.
  for (int i = 0; i < 2; ++i) {
    const double t0 = uniform(1.0, last_s - 1.0);
    f.flood[static_cast<std::size_t>(i)] = {t0, t0 + 0.1, 0x7F0, 16};
  }
  f.flood_count = 2;
  const double tj = uniform(1.0, last_s / 2);
  f.localization_jump[0] = {tj, 0.05, -0.03};
  f.localization_jump[1] = {tj + uniform(1.0, last_s / 2 - 1.0), -0.05, 0.03};
  f.localization_jump_count = 2;
  if (drive_fault) {
    p.drive_fault = true;
    p.fault_cycle = static_cast<std::uint64_t>((run_s - 5.0) / kT + 0.5);
    p.fault_wheel = static_cast<int>(rng() % 4);
    f.drive_fault[0] = {static_cast<double>(p.fault_cycle) * kT, static_cast<double>(p.fault_wheel + 1), 0x2310};
    f.drive_fault_count = 1;
  }
  return p;
}

/// The supervisor's log, and the allocations from each start of tracking to the end of its stop.
struct SoakLog final : app::SupervisorObserver {
  std::vector<SupervisorEvent> events;
  std::optional<test::AllocationGuard> guard;
  long allocations = 0;
  std::uint64_t guarded_runs = 0;

  void on_supervisor_event(const SupervisorEvent& e) override {
    events.push_back(e);  // within the capacity reserved at start-up
    if (e.kind != SupervisorEvent::Kind::kTransition) return;
    if (e.to == SupervisorState::kTracking) guard.emplace();
    if ((e.to == SupervisorState::kStopped || e.to == SupervisorState::kFault) && guard) {
      allocations += guard->count();
      guard.reset();
      ++guarded_runs;
    }
  }
};

bool is_transition(const SupervisorEvent& e, SupervisorState from, SupervisorState to) {
  return e.kind == SupervisorEvent::Kind::kTransition && e.from == from && e.to == to;
}

/// Checks one run's part of the log, from `at` on; returns the index after it.
std::size_t check_run_log(const std::vector<SupervisorEvent>& ev, std::size_t at, const RunPlan& p,
                          const sim::Scenario& sc) {
  const auto next = [&]() -> const SupervisorEvent& {
    CHECK(at < ev.size());
    return ev[std::min(at++, ev.size() - 1)];
  };
  CHECK(is_transition(next(), SupervisorState::kIdle, SupervisorState::kStartup));
  CHECK(is_transition(next(), SupervisorState::kStartup, SupervisorState::kReady));
  CHECK(is_transition(next(), SupervisorState::kReady, SupervisorState::kTracking));
  for (const std::uint64_t k : p.no_fix_cycles) {
    const SupervisorEvent& e = next();
    CHECK(e.kind == SupervisorEvent::Kind::kFault);
    CHECK(e.fault.code == FaultCode::kLocalizationNoFix);
    CHECK_EQUAL(k, e.fault.cycle);
    CHECK(e.fault.reaction == app::Reaction::kWarn);
  }
  if (p.drive_fault) {
    const SupervisorEvent& f = next();
    CHECK(f.kind == SupervisorEvent::Kind::kFault);
    CHECK(f.fault.code == FaultCode::kEmcy);
    CHECK_EQUAL(sc.robot.can.drive_node_ids[static_cast<std::size_t>(p.fault_wheel)], f.fault.node);
    CHECK_EQUAL(0x2310u, f.fault.detail);
    CHECK_EQUAL(p.fault_cycle, f.fault.cycle);
    const SupervisorEvent& s = next();
    CHECK(is_transition(s, SupervisorState::kTracking, SupervisorState::kStopping));
    CHECK(s.cause == app::StopCause::kFault);
    CHECK(is_transition(next(), SupervisorState::kStopping, SupervisorState::kFault));
  } else {
    const SupervisorEvent& s = next();
    CHECK(is_transition(s, SupervisorState::kTracking, SupervisorState::kStopping));
    CHECK(s.cause == app::StopCause::kEndOfRun);
    CHECK(is_transition(next(), SupervisorState::kStopping, SupervisorState::kStopped));
  }
  CHECK(next().kind == SupervisorEvent::Kind::kReset);
  return at;
}

/// Runs `runs` consecutive runs of run_s each and checks them.
void soak(int runs, double run_s, std::uint32_t seed) {
  sim::Scenario sc = sim::load_scenario(SKID_SOURCE_DIR "/scenarios/atrv2-circle-tangent.yaml");
  // The circle at 1 m/s (radius 10 m, 0.1 rad/s): a reference that the drives follow for any length of time.
  sc.robot.trajectory.circle.rate_radps = 0.1;
  sc.robot.duration_s = run_s;
  sc.metrics.rms_window_s = {0.0, run_s};
  sc.metrics.path_window_s = {0.0, run_s};
  sc.robot.output.log_period_s = 1.0;
  auto ctrl = sim::make_controller(sc, control::ControllerKind::kIol);
  trajectory::AnyTrajectory<double> traj;
  CHECK(traj.init(sc.robot.trajectory).ok());
  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  const app::ControlNodeConfig config = app::control_node_config(sc.robot);
  const std::uint64_t K = config.cycles;

  hal::LockstepClock clock;
  sim::InMemoryBus bus(clock);
  sim::InMemoryEndpoint& fw_ep = bus.attach(1024);
  sim::InMemoryEndpoint& emu_ep = bus.attach(1024);
  app::BusFrameSink fw_sink(fw_ep);
  app::BusFrameSink emu_sink(emu_ep);
  app::ControlNode node(config, sc.robot.vehicle, traj, *ctrl, fw_sink);
  SoakLog log;
  log.events.reserve(static_cast<std::size_t>(runs) * (kSingles + 16));
  node.set_supervisor_observer(&log);

  std::mt19937 rng(seed);
  std::vector<RunPlan> plans;
  // The node's counters restart with every run (start()); the supervisor's counts survive the resets.
  std::uint64_t syncs = 0, cycles = 0, missing = 0, robot_syncs = 0, periods_completed = 0, dropped = 0, delayed = 0;
  std::uint64_t no_fix = 0, duplicated = 0, reordered = 0, corrupted = 0, flood_frames = 0;
  for (int run = 0; run < runs; ++run) {
    plans.push_back(plan_run(rng, run_s, run % 2 == 1, layout));
    const RunPlan& p = plans.back();
    sc.faults = p.faults;
    CHECK(sc.faults.check().ok());
    // A new robot (its plant from the initial state) and injector: start-up on the host side.
    auto robot = std::make_unique<emu::RobotEmulator>(sc, layout, config.period_us);
    auto faults = std::make_unique<emu::FaultInjector>(sc.faults, config.period_us, layout.sync_cob_id, emu_sink);
    auto drain = [&] {
      hal::CanFrame f;
      std::uint64_t ts = 0;
      while (emu_ep.receive(f, ts)) faults->deliver(f, *robot);
    };
    bus.set_wait_hook([&](sim::InMemoryEndpoint& w, std::uint64_t) {
      if (&w == &fw_ep) drain();
    });
    const app::LockstepOutcome outcome = app::run_lockstep(node, fw_ep, clock, 0);
    drain();
    bus.set_wait_hook({});

    CHECK(outcome == (p.drive_fault ? app::LockstepOutcome::kNodeFailed : app::LockstepOutcome::kFinished));
    // The drives end safe: zero torque targets, stopped by the master.
    for (int w = 0; w < 4; ++w) DOUBLES_EQUAL(0.0, robot->drive(w).torque_target_nm(), 0.0);
    CHECK(robot->stopped_after_run());
    // The counters against the schedule.
    const app::NodeCounters& c = node.counters();
    const emu::InjectionCounts& n = faults->counts();
    CHECK_EQUAL(p.missing_cycles, c.missing_feedback);
    CHECK_EQUAL(static_cast<std::uint64_t>(kSingles), c.localization_no_fix);
    CHECK_EQUAL(p.missing_cycles, n.periods_completed);
    CHECK_EQUAL(static_cast<std::uint64_t>(kSingles), n.dropped);
    CHECK_EQUAL(static_cast<std::uint64_t>(kSingles), n.delayed);
    CHECK_EQUAL(static_cast<std::uint64_t>(kSingles), n.localization_no_fix_cycles);
    CHECK_EQUAL(0u, n.delay_overflow);
    CHECK(n.duplicated > 0 && n.reordered > 0 && n.flood_frames > 0);
    CHECK_EQUAL(robot->syncs(), c.syncs_sent);  // every SYNC reached the robot
    // Control cycles: every period of the run but those without complete feedback (through K, the final
    // record, at the end of a run; up to the drive fault's period, which never ran, otherwise).
    const std::uint64_t ran = p.drive_fault ? p.fault_cycle - p.missing_cycles : K + 1 - p.missing_cycles;
    CHECK_EQUAL(ran, c.cycles);
    syncs += c.syncs_sent;
    cycles += c.cycles;
    missing += c.missing_feedback;
    robot_syncs += robot->syncs();
    periods_completed += n.periods_completed;
    dropped += n.dropped;
    delayed += n.delayed;
    no_fix += n.localization_no_fix_cycles;
    duplicated += n.duplicated;
    reordered += n.reordered;
    corrupted += n.corrupted;
    flood_frames += n.flood_frames;
    // Fault latched -> explicit reset -> restart.
    CHECK_EQUAL(p.drive_fault, node.supervisor().latched(FaultCode::kEmcy));
    CHECK(node.reset(clock.now_us()));
    CHECK_EQUAL(0u, node.supervisor().latched_mask());
  }

  // The log: every run's transitions, warnings and faults in order, then its reset; nothing else.
  std::size_t at = 0;
  for (const RunPlan& p : plans) at = check_run_log(log.events, at, p, sc);
  CHECK_EQUAL(log.events.size(), at);
  // No allocation in any run, from the start of tracking to the end of its stop.
  CHECK_EQUAL(static_cast<std::uint64_t>(runs), log.guarded_runs);
  LONGS_EQUAL(0, log.allocations);
  // The totals.
  CHECK_EQUAL(robot_syncs, syncs);
  CHECK_EQUAL(periods_completed, missing);
  CHECK_EQUAL(no_fix, node.supervisor().count(FaultCode::kLocalizationNoFix));
  CHECK_EQUAL(static_cast<std::uint64_t>(runs / 2), node.supervisor().count(FaultCode::kEmcy));
  std::printf("\nsoak: %d runs of %.0f s at 500 Hz: %llu SYNCs, %llu control cycles, %llu periods ended without "
              "complete feedback (%llu dropped, %llu delayed, %llu without a fix), %llu duplicated, %llu reordered, "
              "%llu corrupted, %llu flood frames, %d drive faults reset (the SYNC counter wrapped %llu times); "
              "allocations while tracking: %ld\n",
              runs, run_s, static_cast<unsigned long long>(syncs), static_cast<unsigned long long>(cycles),
              static_cast<unsigned long long>(missing), static_cast<unsigned long long>(dropped),
              static_cast<unsigned long long>(delayed), static_cast<unsigned long long>(no_fix),
              static_cast<unsigned long long>(duplicated), static_cast<unsigned long long>(reordered),
              static_cast<unsigned long long>(corrupted), static_cast<unsigned long long>(flood_frames), runs / 2,
              static_cast<unsigned long long>(syncs / 240u), log.allocations);
}

}  // namespace

TEST_GROUP(Soak){};

TEST(Soak, FiveSimulatedMinutes) { soak(5, 60.0, 20261215u); }

TEST(Soak, OneSimulatedHour) { soak(6, 600.0, 3600u); }

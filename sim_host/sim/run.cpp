#include "sim/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/rigid_body_dynamics.hpp"
#include "plant/robot_plant.hpp"
#include "sim/error_accumulator.hpp"
#include "trajectory/any_trajectory.hpp"
#include "app/bus_frame_sink.hpp"
#include "app/control_node.hpp"
#include "app/lockstep_loop.hpp"
#include "bus/in_memory_bus.hpp"
#include "emu/fault_injector.hpp"
#include "emu/robot_emulator.hpp"
#include "hal/lockstep/lockstep_clock.hpp"
#include "app/robot_config.hpp"
#include "fault/fault_text.hpp"

namespace skid::sim {
namespace {

using Ctrl = control::TrackingController<double>;

Eigen::Vector3d pose_error(const model::VehicleParams<double>& vp, const State& x,
                           const trajectory::ReferenceSample<double>& ref) {
  return model::point_pose(vp, x) - ref.p;  // eq. (8)
}

class RunBookkeeping {
 public:
  RunBookkeeping(const Scenario& sc, RunResult& r)
      : sc_(sc), r_(r), acc_(sc.metrics.rms_window_s[0], sc.metrics.rms_window_s[1]) {}

  /// Accumulates the error at t and checks divergence; false (and the failure recorded) if diverged.
  bool track(double t, const State& x, const Eigen::Vector3d& p_tilde) {
    acc_.add(t, p_tilde);
    r_.t_end_s = t;
    const std::string why = divergence_reason(sc_.divergence, x, p_tilde);
    if (!why.empty()) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "diverged at t = %.4f s: ", t);
      r_.failure = buf + why;
      return false;
    }
    return true;
  }

  /// One control step: the controller's output and the (F1, F2) the allocation gave for it (paper mode:
  /// the output itself).
  void control(const control::ControlOutput<double>& out, const Input& u_achieved) {
    r_.peak_abs_F1_n = std::max(r_.peak_abs_F1_n, std::fabs(u_achieved[0]));
    r_.peak_abs_F2_nm = std::max(r_.peak_abs_F2_nm, std::fabs(u_achieved[1]));
    r_.peak_demand_F1_n = std::max(r_.peak_demand_F1_n, std::fabs(out.u[0]));
    r_.peak_demand_F2_nm = std::max(r_.peak_demand_F2_nm, std::fabs(out.u[1]));
    ++r_.status_counts[static_cast<int>(out.status)];
  }

  /// Paper mode: a controller output that is not finite (or that the controller flags so) ends the run, as
  /// the firmware's supervisor does in firmware mode; false (and the failure recorded) then.
  bool output_finite(double t, const control::ControlOutput<double>& out) {
    if (out.status != control::ControlStatus::kNonFinite && std::isfinite(out.u[0]) && std::isfinite(out.u[1]))
      return true;
    char buf[96];
    std::snprintf(buf, sizeof buf, "controller output not finite at t = %.4f s (status %s)", t,
                  control::to_string(out.status));
    r_.failure = buf;
    r_.t_end_s = t;
    return false;
  }

  void finish(bool completed) {
    r_.completed = completed;
    const Eigen::Vector3d rms = acc_.rms();
    for (int i = 0; i < 3; ++i) r_.rms[i] = rms[i];
    r_.rms_window_covered_s = acc_.covered_s();
  }

 private:
  const Scenario& sc_;
  RunResult& r_;
  ErrorAccumulator acc_;
};

int steps_for(double duration_s, double step_s) { return static_cast<int>(std::llround(duration_s / step_s)); }

/// The scenario's trajectory, checked when the scenario was read; false (and the run failed) if it is not.
bool init_trajectory(trajectory::AnyTrajectory<double>& traj, const Scenario& sc, RunResult& result) {
  const config::ConfigError e = traj.init(sc.robot.trajectory);
  if (e.ok()) return true;
  result.completed = false;
  result.failure = std::string("invalid trajectory: ") + e.field + " must be " + e.allowed;
  return false;
}

RunResult run_paper(const Scenario& sc, Ctrl& ctrl, RunObserver* obs) {
  RunResult result;
  RunBookkeeping book(sc, result);
  const model::VehicleParams<double>& vehicle = sc.robot.vehicle;
  const Plant plant(sc.plant.vehicle, sc.plant.beta, sc.terrain);  // the truth; `vehicle` is the nominal model
  trajectory::AnyTrajectory<double> traj;
  if (!init_trajectory(traj, sc, result)) return result;
  const auto& ref_of = traj.get();

  const double h = sc.timing.substep_s;
  const int n = steps_for(sc.robot.duration_s, h);
  const int log_every = std::max(1, steps_for(sc.robot.output.log_period_s, h));
  const int nc = ctrl.state_dim();

  State x = sc.initial_state;
  ctrl.reset(ref_of.sample(0.0), x);
  Ctrl::State xc = ctrl.state();

  for (int i = 0;; ++i) {
    const double t = i * h;
    // Stage 1 (also the logged instant).
    const auto ref1 = ref_of.sample(t);
    Ctrl::State dc1 = Ctrl::State::Zero();
    const auto out1 = ctrl.evaluate(ref1, x, xc, &dc1);
    const Eigen::Vector3d pt = pose_error(vehicle, x, ref1);
    book.control(out1, out1.u);
    if (obs != nullptr && i % log_every == 0) {
      RunSample s;
      s.t_s = t;
      s.ref = ref1;
      s.measured = x;
      s.control = out1;
      s.torque_command = model::side_forces_to_wheel_torques(
          vehicle, model::inputs_to_side_forces(vehicle, out1.u[0], out1.u[1]));
      s.truth = x;
      s.p_tilde = pt;
      s.torque_applied = s.torque_command;
      s.u_applied = out1.u;
      s.friction = plant.friction_at(x);
      s.s_s = t;
      s.u_achieved = out1.u;
      obs->on_sample(s);
    }
    if (!book.track(t, x, pt) || !book.output_finite(t, out1)) {
      book.finish(false);
      return result;
    }
    if (i == n) break;

    // Classical RK4 on (x, x_c), the controller evaluated at every stage.
    const State k1 = plant.derivative(x, out1.u);
    Ctrl::State dc2, dc3, dc4;
    const State x2 = x + 0.5 * h * k1;
    const Ctrl::State xc2 = xc + 0.5 * h * dc1;
    const auto out2 = ctrl.evaluate(ref_of.sample(t + 0.5 * h), x2, xc2, &dc2);
    const State k2 = plant.derivative(x2, out2.u);
    const State x3 = x + 0.5 * h * k2;
    const Ctrl::State xc3 = xc + 0.5 * h * dc2;
    const auto out3 = ctrl.evaluate(ref_of.sample(t + 0.5 * h), x3, xc3, &dc3);
    const State k3 = plant.derivative(x3, out3.u);
    const State x4 = x + h * k3;
    const Ctrl::State xc4 = xc + h * dc3;
    const auto out4 = ctrl.evaluate(ref_of.sample(t + h), x4, xc4, &dc4);
    const State k4 = plant.derivative(x4, out4.u);
    if (!book.output_finite(t, out2) || !book.output_finite(t, out3) || !book.output_finite(t, out4)) {
      book.finish(false);
      return result;
    }
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (nc > 0) {
      xc += (h / 6.0) * (dc1 + 2.0 * dc2 + 2.0 * dc3 + dc4);
      ctrl.project(xc);
    }
  }
  ctrl.set_state(xc);
  book.finish(true);
  result.s_end_s = result.t_end_s;
  return result;
}

// Firmware mode: the firmware's control node and the emulated robot on an in-memory bus, on a lock-step
// clock, in one thread (app::run_lockstep, the same loop skid-fw runs over vcan). The bus's wait hook
// runs the emulator on the frames queued for it, so every frame is handled in send order.
class FirmwareRunMerge final : public app::CycleObserver, public emu::PlantObserver {
 public:
  FirmwareRunMerge(RunBookkeeping& book, RunObserver* obs, std::uint64_t log_every)
      : book_(book), obs_(obs), log_every_(log_every) {}
  void on_plant_sample(const emu::PlantSample& s) override {
    flush_plant_only();
    plant_ = s;
    have_plant_ = true;
    merged_ = false;
  }
  /// After the run: the last plant sample, if its cycle did not run.
  void finish() { flush_plant_only(); }
  void on_cycle(const app::CycleRecord& r) override {
    if (!r.final) {
      book_.control(r.control, r.u_achieved);
      if (r.limits.any()) ++saturated_cycles_;
    }
    s_end_s_ = r.s_s;
    lag_end_s_ = r.t_s - r.s_s;
    max_lag_s_ = std::max(max_lag_s_, lag_end_s_);
    if (obs_ == nullptr || r.k % log_every_ != 0 || !have_plant_ || plant_.k != r.k) return;
    RunSample s = plant_half();
    s.t_s = r.t_s;
    s.ref = r.ref;
    s.measured = r.measured;
    s.control = r.control;
    s.torque_command = r.torque_command;
    s.s_s = r.s_s;
    s.sdot = r.sdot;
    s.u_achieved = r.u_achieved;
    s.limits = r.limits;
    obs_->on_sample(s);
    merged_ = true;
  }

  std::uint64_t saturated_cycles() const { return saturated_cycles_; }
  double s_end_s() const { return s_end_s_; }
  double lag_end_s() const { return lag_end_s_; }
  double max_lag_s() const { return max_lag_s_; }

 private:
  /// The plant's half of a sample, from the plant sample held.
  RunSample plant_half() const {
    RunSample s;
    s.t_s = plant_.t_s;
    s.truth = plant_.truth;
    s.p_tilde = plant_.p_tilde;
    s.torque_applied = plant_.torque_applied;
    s.u_applied = plant_.u_applied;
    s.friction = plant_.friction;
    s.path_distance_m = plant_.path_distance_m;
    return s;
  }
  /// The plant sample held, when no control cycle of its instant ran: logged alone (as skid-plant logs it).
  void flush_plant_only() {
    if (obs_ == nullptr || !have_plant_ || merged_) return;
    merged_ = true;
    obs_->on_plant_only(plant_half());
  }

  std::uint64_t saturated_cycles_ = 0;
  double s_end_s_ = 0, lag_end_s_ = 0, max_lag_s_ = 0;
  RunBookkeeping& book_;
  RunObserver* obs_;
  std::uint64_t log_every_;
  emu::PlantSample plant_;
  bool have_plant_ = false;
  bool merged_ = false;  ///< plant_ went out (with its cycle or alone)
};

RunResult run_firmware(const Scenario& sc, Ctrl& ctrl, RunObserver* obs) {
  RunResult result;
  RunBookkeeping book(sc, result);
  trajectory::AnyTrajectory<double> traj;
  if (!init_trajectory(traj, sc, result)) return result;

  const canopen::RobotBusLayout layout = app::bus_layout(sc.robot);
  const app::ControlNodeConfig config = app::control_node_config(sc.robot);
  hal::LockstepClock clock;
  InMemoryBus bus(clock);
  InMemoryEndpoint& fw_ep = bus.attach(1024);
  InMemoryEndpoint& emu_ep = bus.attach(1024);
  app::BusFrameSink emu_sink(emu_ep);
  emu::RobotEmulator robot(sc, layout, config.period_us);
  emu::FaultInjector faults(sc.faults, config.period_us, layout.sync_cob_id, emu_sink);  // the scenario's faults:
  auto drain_robot = [&] {
    hal::CanFrame f;
    std::uint64_t ts = 0;
    while (emu_ep.receive(f, ts)) faults.deliver(f, robot);
  };
  bus.set_wait_hook([&](InMemoryEndpoint& waiter, std::uint64_t) {
    if (&waiter == &fw_ep) drain_robot();
  });

  app::BusFrameSink fw_sink(fw_ep);
  app::ControlNode node(config, sc.robot.vehicle, traj, ctrl, fw_sink);
  FirmwareRunMerge merge(book, obs, app::log_every_cycles(sc.robot));
  node.set_observer(&merge);
  robot.set_observer(&merge);
  const app::LockstepOutcome outcome = app::run_lockstep(node, fw_ep, clock, 0);
  drain_robot();  // the final disable / NMT stop
  merge.finish();

  const emu::EmulatorResult er = robot.result();
  result.t_end_s = er.t_end_s;
  for (int i = 0; i < 3; ++i) result.rms[i] = er.rms[i];
  result.rms_window_covered_s = er.rms_window_covered_s;
  result.path_rms_m = er.path_rms_m;
  result.max_path_distance_m = er.max_path_distance_m;
  result.max_abs_omega_radps = er.max_abs_omega_radps;
  result.max_wheel_speed_radps = er.max_wheel_speed_radps;
  result.peak_torque_nm = er.peak_torque_nm;
  result.s_end_s = merge.s_end_s();
  result.lag_end_s = merge.lag_end_s();
  result.max_lag_s = merge.max_lag_s();
  result.saturated_s = static_cast<double>(merge.saturated_cycles()) * static_cast<double>(config.period_us) * 1e-6;
  result.completed = er.completed && outcome == app::LockstepOutcome::kFinished;
  if (er.diverged) {
    result.failure = er.failure;
  } else if (outcome == app::LockstepOutcome::kNodeFailed) {
    result.failure = std::string("firmware failed: ") + fault_text::failure_reason(node);
  } else if (outcome == app::LockstepOutcome::kPeerSilent) {
    result.failure = "firmware: no response from the emulated robot (lock-step deadlock)";
  } else if (!result.completed) {
    result.failure = "the emulated robot did not complete the run";
  }
  return result;
}

}  // namespace

RunResult run_scenario(const Scenario& sc, Mode mode, control::TrackingController<double>& controller,
                       RunObserver* observer) {
  return mode == Mode::kPaper ? run_paper(sc, controller, observer) : run_firmware(sc, controller, observer);
}

}  // namespace skid::sim

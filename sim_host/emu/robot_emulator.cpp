#include "emu/robot_emulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "canopen/301/nmt.hpp"
#include "canopen/301/sync.hpp"
#include "model/rigid_body_dynamics.hpp"

namespace skid::emu {
namespace {

/// The scenario was checked when it was read, its trajectory built once: a failure here is a caller's bug.
const trajectory::AnyTrajectory<double>& init_trajectory(trajectory::AnyTrajectory<double>& traj,
                                                         const sim::Scenario& sc) {
  if (const config::ConfigError e = traj.init(sc.robot.trajectory); !e.ok())
    throw std::invalid_argument(std::string("RobotEmulator: the scenario's trajectory is invalid: ") + e.field);
  return traj;
}

}  // namespace

RobotEmulator::RobotEmulator(const sim::Scenario& sc, const canopen::RobotBusLayout& layout, std::uint32_t period_us)
    : sc_(sc),
      layout_(layout),
      plant_(sc.plant.vehicle, sc.plant.beta, sc.terrain),
      robot_(plant_, sim::robot_plant_config(sc), sc.initial_state),
      period_s_(static_cast<double>(period_us) * 1e-6),
      cycles_(static_cast<std::uint64_t>(std::llround(sc.robot.duration_s / period_s_))),
      log_every_(static_cast<std::uint64_t>(std::max<long long>(1, std::llround(sc.robot.output.log_period_s / period_s_)))),
      acc_(sc.metrics.rms_window_s[0], sc.metrics.rms_window_s[1]),
      path_(init_trajectory(traj_, sc), 0.0, sc.robot.duration_s),
      path_acc_(sc.metrics.path_window_s[0], sc.metrics.path_window_s[1]) {
  for (int w = 0; w < canopen::kWheelCount; ++w) {
    DriveEmulatorOptions o;
    o.dummy_mapping = sc.drives.dummy_mapping[static_cast<std::size_t>(w)] != 0;
    drive_[w] = std::make_unique<DriveEmulator>(layout.drive_node[w], sc.robot.motor.rated_torque_nm, o);
  }
  loc_ = std::make_unique<LocalizationEmulator>(layout.localization_node);
  if (!loc_frozen_) {
    sim::State reported = robot_.state();
    reported[model::kX] += loc_dx_m_;
    reported[model::kY] += loc_dy_m_;
    loc_->set_state(reported);
  }
}

std::uint64_t RobotEmulator::master_consumer_time_us() const {
  return std::uint64_t{drive_[0]->consumer_time_ms()} * 1000u;
}

void RobotEmulator::advance_nodes(std::uint64_t now_us, canopen::FrameSink& sink, bool heartbeats) {
  if (now_us > node_us_) node_us_ = now_us;
  for (auto& d : drive_) d->set_time(node_us_);
  loc_->set_time(node_us_);
  for (auto& d : drive_) {
    d->process_timers(node_us_, sink);
    d->cycle(node_us_);
  }
  loc_->process_timers(node_us_, sink);
  if (!heartbeats) return;
  for (auto& d : drive_) d->heartbeat(node_us_, sink);
  loc_->heartbeat(node_us_, sink);
}

void RobotEmulator::poll(canopen::FrameSink& sink) {
  if (node_clock_ == nullptr) return;
  advance_nodes(node_clock_->now_us(), sink, true);
}

void RobotEmulator::on_silence(std::uint64_t silent_us, canopen::FrameSink& sink) {
  if (node_clock_ != nullptr) return;
  advance_nodes(silence_base_us_ + silent_us, sink, true);
}

void RobotEmulator::on_frame(const hal::CanFrame& frame, canopen::FrameSink& sink) {
  if (node_clock_ != nullptr) {
    if (const std::uint64_t now_us = node_clock_->now_us(); now_us > node_us_) node_us_ = now_us;
    for (auto& d : drive_) d->set_time(node_us_);
    loc_->set_time(node_us_);
  }
  silence_base_us_ = node_us_;
  canopen::SyncMessage sm;
  if (canopen::decode_sync(frame, layout_.sync_cob_id, sm)) {
    on_sync(sm, sink);
    return;
  }
  canopen::NmtRequest nmt;
  if (started_ && canopen::decode_nmt(frame, nmt) && nmt.command == canopen::NmtCommand::kStop) stopped_after_run_ = true;
  for (auto& d : drive_) d->on_frame(frame, sink);
  loc_->on_frame(frame, sink);
}

bool RobotEmulator::track(double t_s, const sim::State& x) {
  const Eigen::Vector3d pt = model::point_pose(sc_.robot.vehicle, x) - traj_.pose(t_s);  // eq. (8)
  acc_.add(t_s, pt);
  t_end_s_ = t_s;
  const std::string why = sim::divergence_reason(sc_.divergence, x, pt);
  if (why.empty()) return true;
  char buf[64];
  std::snprintf(buf, sizeof buf, "diverged at t = %.4f s: ", t_s);
  failure_ = buf + why;
  diverged_ = true;
  return false;
}

PlantSample RobotEmulator::plant_sample() const {
  PlantSample s;
  s.k = k_;
  s.t_s = static_cast<double>(k_) * period_s_;
  s.truth = robot_.state();
  s.p_tilde = model::point_pose(sc_.robot.vehicle, s.truth) - traj_.pose(s.t_s);
  s.torque_applied = robot_.applied_torques();
  s.u_applied = robot_.applied_input();
  s.friction = plant_.friction_at(s.truth);
  s.path_distance_m = path_distance_;
  return s;
}

void RobotEmulator::sample() {
  if (observer_ == nullptr || k_ % log_every_ != 0) return;
  observer_->on_plant_sample(plant_sample());
}

void RobotEmulator::track_path(double t_s) {
  const Eigen::Vector3d z = model::point_pose(sc_.robot.vehicle, robot_.state());
  path_distance_ = path_.distance(z.head<2>());
  path_acc_.add(t_s, Eigen::Vector3d(path_distance_, 0.0, 0.0));
  if (t_s >= sc_.metrics.path_window_s[0] && t_s <= sc_.metrics.path_window_s[1])
    max_path_distance_m_ = std::max(max_path_distance_m_, path_distance_);
}

void RobotEmulator::on_sync(const canopen::SyncMessage& sync, canopen::FrameSink& sink) {
  ++syncs_;
  // The nodes' time: the SYNC count (lock-step), or the node clock; their supervision runs first.
  advance_nodes(node_clock_ != nullptr ? node_clock_->now_us()
                                       : syncs_ * static_cast<std::uint64_t>(std::llround(period_s_ * 1e6)),
                sink, false);
  silence_base_us_ = node_us_;
  bool accepted[canopen::kWheelCount];
  for (int w = 0; w < canopen::kWheelCount; ++w) accepted[w] = drive_[w]->accept_sync(sync, sink);
  const bool loc_accepted = loc_->accept_sync(sync, sink);
  bool fault = false;
  if (!started_) {
    bool all = true;
    for (auto& d : drive_) all = all && d->operation_enabled();
    if (all) {
      started_ = true;
      k_ = 0;
      fault = !track(0.0, robot_.state());
      track_path(0.0);
      if (!fault) sample();
    }
  } else if (k_ < cycles_ && !diverged_) {
    model::WheelTorques<double> targets{{0, 0, 0, 0}};
    for (int w = 0; w < canopen::kWheelCount; ++w) targets.nm[w] = drive_[w]->torque_target_nm();
    robot_.set_torque_targets(targets);
    const double t_prev = static_cast<double>(k_) * period_s_;
    const bool ok = robot_.advance_period(period_s_, [&](double dt, double h, const sim::State& x) {
      const std::array<double, 4> speed = robot_.wheel_speeds_radps();
      for (int w = 0; w < canopen::kWheelCount; ++w) {
        position_rad_[w] += speed[static_cast<std::size_t>(w)] * h;
        max_wheel_speed_ = std::max(max_wheel_speed_, std::fabs(speed[static_cast<std::size_t>(w)]));
        peak_torque_ = std::max(peak_torque_, std::fabs(robot_.applied_torques().nm[w]));
      }
      max_abs_omega_ = std::max(max_abs_omega_, std::fabs(x[model::kOmega]));
      return track(t_prev + dt, x);
    });
    ++k_;
    track_path(static_cast<double>(k_) * period_s_);
    if (ok) sample();
    fault = !ok;
  } else if (!diverged_) {
    // After the run's end the robot still moves while the master stops it (its braking, then the drives'
    // quick stop): the plant goes on with the drives' targets, outside the run's metrics.
    model::WheelTorques<double> targets{{0, 0, 0, 0}};
    for (int w = 0; w < canopen::kWheelCount; ++w) targets.nm[w] = drive_[w]->torque_target_nm();
    robot_.set_torque_targets(targets);
    robot_.advance_period(period_s_, [&](double, double h, const sim::State&) {
      const std::array<double, 4> speed = robot_.wheel_speeds_radps();
      for (int w = 0; w < canopen::kWheelCount; ++w) position_rad_[w] += speed[static_cast<std::size_t>(w)] * h;
      return true;
    });
    ++stop_k_;
    if (observer_ != nullptr) {
      PlantSample s = plant_sample();
      s.k = k_ + stop_k_;
      s.t_s = static_cast<double>(s.k) * period_s_;
      observer_->on_stop_sample(s);
    }
  }
  if (fault)
    for (auto& d : drive_) d->raise_fault(kEmcyPlantDiverged, sink);

  for (int w = 0; w < canopen::kWheelCount; ++w)
    if (accepted[w]) drive_[w]->latch_on_sync();
  const std::array<double, 4> speed = robot_.wheel_speeds_radps();
  for (int w = 0; w < canopen::kWheelCount; ++w)
    drive_[w]->set_actual(robot_.applied_torques().nm[w], speed[static_cast<std::size_t>(w)], position_rad_[w]);
  if (loc_no_fix_) {
    sim::State reported = robot_.state();
    reported[model::kX] = reported[model::kY] = std::numeric_limits<double>::quiet_NaN();
    loc_->set_state(reported);
  } else if (!loc_frozen_) {
    sim::State reported = robot_.state();
    reported[model::kX] += loc_dx_m_;
    reported[model::kY] += loc_dy_m_;
    loc_->set_state(reported);
  }

  if (node_clock_ == nullptr) {
    for (auto& d : drive_) d->heartbeat(node_us_, sink);
    loc_->heartbeat(node_us_, sink);
  }
  for (int w = 0; w < canopen::kWheelCount; ++w)
    if (accepted[w]) drive_[w]->tpdo_on_sync(canopen::kDrivePositionTpdo, sync, sink);
  for (int w = 0; w < canopen::kWheelCount; ++w)
    if (accepted[w]) drive_[w]->tpdo_on_sync(canopen::kDriveFeedbackTpdo, sync, sink);
  if (loc_accepted) {
    loc_->tpdo_on_sync(canopen::kLocalizationPoseTpdo, sync, sink);
    loc_->tpdo_on_sync(canopen::kLocalizationTwistTpdo, sync, sink);
  }
}

EmulatorResult RobotEmulator::result() const {
  EmulatorResult r;
  r.started = started_;
  r.diverged = diverged_;
  r.completed = started_ && !diverged_ && k_ >= cycles_;
  r.failure = failure_;
  r.t_end_s = t_end_s_;
  const Eigen::Vector3d rms = acc_.rms();
  for (int i = 0; i < 3; ++i) r.rms[i] = rms[i];
  r.rms_window_covered_s = acc_.covered_s();
  r.path_rms_m = path_acc_.rms()[0];
  r.max_path_distance_m = max_path_distance_m_;
  r.max_abs_omega_radps = max_abs_omega_;
  r.max_wheel_speed_radps = max_wheel_speed_;
  r.peak_torque_nm = peak_torque_;
  return r;
}

}  // namespace skid::emu

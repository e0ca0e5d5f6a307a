#include "scenario/trajectory_parser.hpp"

#include <algorithm>
#include <memory>

#include "trajectory/any_trajectory.hpp"

namespace skid::sim {

void parse_trajectory(const MapReader& top, double duration_s, trajectory::TrajectoryConfig<double>& c) {
  using trajectory::TrajectoryKind;
  const YAML::Node node = top.node("trajectory");
  if (!node.IsMap()) top.fail("trajectory", "expected a mapping with a type");
  const std::string type = node["type"].IsDefined() ? node["type"].as<std::string>() : "";
  const std::string path = top.key_path("trajectory");
  if (type == "circle") {
    const MapReader m(node, path, {"type", "center_m", "radius_m", "rate_radps", "heading"});
    c.kind = TrajectoryKind::kCircle;
    if (m.has("center_m")) {
      const auto ctr = m.numbers("center_m", Range::any(), 2, 2);
      c.circle.xc_m = ctr[0];
      c.circle.yc_m = ctr[1];
    }
    c.circle.rc_m = m.number("radius_m", c.circle.rc_m, Range::positive());
    c.circle.wr_radps = m.number("rate_radps", c.circle.wr_radps, Range::any());
    c.circle.heading = m.string("heading", "as_written", {"as_written", "tangent"}) == "tangent"
                           ? trajectory::CircleHeading::kTangent
                           : trajectory::CircleHeading::kAsWritten;
  } else if (type == "polynomial") {
    const MapReader m(node, path, {"type", "x_coeffs", "y_coeffs", "heading_horizon_s"});
    c.kind = TrajectoryKind::kPolynomial;
    const std::size_t n_max = c.polynomial.x_coeffs.size();
    for (const char* key : {"x_coeffs", "y_coeffs"}) {
      if (!m.has(key)) continue;
      const auto v = m.numbers(key, Range::any(), 1, n_max);
      auto& dst = std::string(key) == "x_coeffs" ? c.polynomial.x_coeffs : c.polynomial.y_coeffs;
      dst.fill(0.0);
      for (std::size_t i = 0; i < v.size(); ++i) dst[i] = v[i];
    }
    // The heading table must cover the run (docs/trajectories.md).
    const double min_horizon = duration_s + 1.0;
    c.polynomial.heading_horizon_s =
        m.number("heading_horizon_s", std::max(c.polynomial.heading_horizon_s, min_horizon), Range::positive());
    if (c.polynomial.heading_horizon_s < duration_s)
      m.fail("heading_horizon_s", "must be >= duration_s (" + std::to_string(duration_s) + " s)");
  } else if (type == "sine") {
    const MapReader m(node, path, {"type", "x0_m", "y0_m", "vx_mps", "amplitude_m", "w_radps", "phase_rad"});
    c.kind = TrajectoryKind::kSine;
    c.sine.x0_m = m.number("x0_m", c.sine.x0_m, Range::any());
    c.sine.y0_m = m.number("y0_m", c.sine.y0_m, Range::any());
    c.sine.vx_mps = m.number("vx_mps", c.sine.vx_mps, Range::any());
    c.sine.amplitude_m = m.number("amplitude_m", c.sine.amplitude_m, Range::any());
    c.sine.w_radps = m.number("w_radps", c.sine.w_radps, Range::any());
    c.sine.phase_rad = m.number("phase_rad", c.sine.phase_rad, Range::any());
  } else if (type == "spline") {
    const MapReader m(node, path, {"type", "waypoints", "start_velocity_mps", "end_velocity_mps"});
    c.kind = TrajectoryKind::kSpline;
    c.spline = {};
    const YAML::Node w = node["waypoints"];
    if (!w.IsSequence()) m.fail("waypoints", "expected a list of [t_s, x_m, y_m] entries (2 to 64)");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string wp = m.key_path("waypoints") + "[" + std::to_string(i) + "]";
      if (!w[i].IsSequence() || w[i].size() != 3) throw ScenarioError(wp + ": expected [t_s, x_m, y_m]");
      c.spline.push_back(as_number(w[i][0], wp + "[0]", Range::non_negative()), as_number(w[i][1], wp + "[1]", Range::any()),
                         as_number(w[i][2], wp + "[2]", Range::any()));
    }
    for (const char* key : {"start_velocity_mps", "end_velocity_mps"}) {
      if (!m.has(key)) continue;
      const auto v = m.numbers(key, Range::any(), 2, 2);
      if (std::string(key) == "start_velocity_mps") {
        c.spline.start_velocity_given = true;
        c.spline.start_velocity_mps << v[0], v[1];
      } else {
        c.spline.end_velocity_given = true;
        c.spline.end_velocity_mps << v[0], v[1];
      }
    }
  } else {
    top.fail("trajectory", "type '" + type + "' is not allowed; expected one of: circle, polynomial, sine, spline");
  }
  // Build it once: the spline's speed and turn-rate checks need the built curve.
  auto probe = std::make_unique<trajectory::AnyTrajectory<double>>();
  const config::ConfigError e = probe->init(c);
  if (!e.ok()) throw ScenarioError(path + "." + e.field + ": must be " + e.allowed);
}

}  // namespace skid::sim

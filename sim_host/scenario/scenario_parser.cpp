#include "scenario/scenario_parser.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "scenario/trajectory_parser.hpp"

namespace skid::sim {
namespace {

template <int N>
Eigen::Matrix<double, N, N> matrix(const MapReader& m, const char* key, const Eigen::Matrix<double, N, N>& fallback,
                                   Range r) {
  if (!m.has(key)) return fallback;
  const YAML::Node n = m.node(key);
  Eigen::Matrix<double, N, N> out = Eigen::Matrix<double, N, N>::Zero();
  const std::string what = "expected a list of " + std::to_string(N) + " diagonal entries or a " + std::to_string(N) +
                           "x" + std::to_string(N) + " list of rows";
  if (!n.IsSequence() || n.size() != static_cast<std::size_t>(N)) m.fail(key, what);
  if (n[0].IsSequence()) {
    for (int i = 0; i < N; ++i) {
      if (!n[i].IsSequence() || n[i].size() != static_cast<std::size_t>(N)) m.fail(key, what);
      for (int j = 0; j < N; ++j)
        out(i, j) = as_number(n[i][j], m.key_path(key) + "[" + std::to_string(i) + "][" + std::to_string(j) + "]",
                              Range::any());
    }
  } else {
    for (int i = 0; i < N; ++i) out(i, i) = as_number(n[i], m.key_path(key) + "[" + std::to_string(i) + "]", r);
  }
  return out;
}

void raise(const std::string& section, const config::ConfigError& e) {
  if (e.ok()) return;
  throw ScenarioError(section + "." + e.field + ": must be " + e.allowed);
}

void parse_vehicle(const MapReader& m, model::VehicleParams<double>& v) {
  v.a_m = m.number("a_m", v.a_m, Range::positive());
  v.b_m = m.number("b_m", v.b_m, Range::positive());
  v.tau_m = m.number("tau_m", v.tau_m, Range::positive());
  v.wheel_radius_m = m.number("wheel_radius_m", v.wheel_radius_m, Range::positive());
  v.mass_kg = m.number("mass_kg", v.mass_kg, Range::positive());
  v.inertia_kgm2 = m.number("inertia_kgm2", v.inertia_kgm2, Range::positive());
  v.gravity_mps2 = m.number("gravity_mps2", v.gravity_mps2, Range::positive());
  v.d0_m = m.number("d0_m", v.d0_m, Range::positive());
  if (!(v.d0_m < v.a_m))
    m.fail("d0_m", "must satisfy 0 < d0_m < a_m (section 2.2); a_m = " + std::to_string(v.a_m));
}

void parse_terrain(const MapReader& m, TerrainMap& t) {
  const std::string type = m.string("type", "constant", {"constant", "bump", "step", "grid"});
  const Range coeff = Range::non_negative();
  t.mu0 = m.number("mu", t.mu0, coeff);
  t.fr0 = m.number("fr", t.fr0, coeff);
  if (type == "constant") {
    t.kind = TerrainMap::Kind::kConstant;
  } else if (type == "bump") {
    t.kind = TerrainMap::Kind::kBump;
    t.bump_amplitude_per_m = m.number("amplitude_per_m", t.bump_amplitude_per_m, Range::any());
    t.bump_center_x_m = m.number("center_x_m", t.bump_center_x_m, Range::any());
    t.bump_width_per_m2 = m.number("width_per_m2", t.bump_width_per_m2, Range::positive());
  } else if (type == "step") {
    t.kind = TerrainMap::Kind::kStep;
    t.step_x_m = m.number("step_x_m", t.step_x_m, Range::any());
    t.mu1 = m.number("mu_after", t.mu1, coeff);
    t.fr1 = m.number("fr_after", t.fr1, coeff);
  } else {
    t.kind = TerrainMap::Kind::kGrid;
    t.grid_x0_m = m.required_number("x0_m", Range::any());
    t.grid_y0_m = m.required_number("y0_m", Range::any());
    t.grid_dx_m = m.required_number("dx_m", Range::positive());
    t.grid_dy_m = m.required_number("dy_m", Range::positive());
    t.grid_nx = m.integer("nx", 0, 2, 4096);
    t.grid_ny = m.integer("ny", 0, 2, 4096);
    if (t.grid_nx < 2) m.fail("nx", "missing; allowed integers in [2, 4096]");
    if (t.grid_ny < 2) m.fail("ny", "missing; allowed integers in [2, 4096]");
    const std::size_t n = static_cast<std::size_t>(t.grid_nx) * static_cast<std::size_t>(t.grid_ny);
    t.grid_mu = m.numbers("mu_values", coeff, n, n);
    t.grid_fr = m.numbers("fr_values", coeff, n, n);
  }
  // Keys that belong to other terrain types are an error, not silently ignored.
  auto only_for = [&](const char* key, const char* owner) {
    if (m.has(key) && type != owner) m.fail(key, std::string("only allowed with type: ") + owner);
  };
  for (const char* k : {"amplitude_per_m", "center_x_m", "width_per_m2"}) only_for(k, "bump");
  for (const char* k : {"step_x_m", "mu_after", "fr_after"}) only_for(k, "step");
  for (const char* k : {"x0_m", "y0_m", "dx_m", "dy_m", "nx", "ny", "mu_values", "fr_values"}) only_for(k, "grid");
  if (type == "grid" && (m.has("mu") || m.has("fr"))) m.fail(m.has("mu") ? "mu" : "fr", "not allowed with type: grid");
}

void parse_iol(const MapReader& m, control::IolGains<double>& g) {
  g.Kp = matrix<3>(m, "Kp", g.Kp, Range::positive());
  g.K0 = matrix<2>(m, "K0", g.K0, Range::positive());
  g.k11 = m.number("k11", g.k11, Range::any());
  g.k12 = m.number("k12", g.k12, Range::any());
  g.k22 = m.number("k22", g.k22, Range::any());
  g.alpha1 = m.number("alpha1", g.alpha1, Range::any());
  g.alpha2 = m.number("alpha2", g.alpha2, Range::any());
  g.det_min = m.number("det_min", g.det_min, Range::positive());
  const std::string kin = m.string("kinematics", "paper", {"paper", "exact"});
  g.kinematics = kin == "exact" ? control::PointKinematics::kExact : control::PointKinematics::kPaper;
  raise(m.path(), g.check());
}

void parse_dfl(const MapReader& m, control::DflGains<double>& g) {
  g.Kp = matrix<2>(m, "Kp", g.Kp, Range::positive());
  g.Kv = matrix<2>(m, "Kv", g.Kv, Range::positive());
  g.Ka = matrix<2>(m, "Ka", g.Ka, Range::positive());
  g.vx_min = m.number("vx_min_mps", g.vx_min, Range::positive());
  raise(m.path(), g.check());
}

void parse_backstepping(const MapReader& m, control::BacksteppingGains<double>& g) {
  g.kx = m.number("k1", g.kx, Range::any());
  g.ky = m.number("k2", g.ky, Range::any());
  g.kth = m.number("k3", g.kth, Range::any());
  g.kv = m.number("k4", g.kv, Range::any());
  g.gamma_fr = m.number("k5", g.gamma_fr, Range::any());
  g.kw = m.number("k6", g.kw, Range::any());
  g.gamma_mu = m.number("k7", g.gamma_mu, Range::any());
  g.fr_min = m.number("fr_min", g.fr_min, Range::any());
  g.fr_max = m.number("fr_max", g.fr_max, Range::any());
  g.mu_min = m.number("mu_min", g.mu_min, Range::any());
  g.mu_max = m.number("mu_max", g.mu_max, Range::any());
  config::ConfigError e = g.check();
  if (!e.ok()) {
    // Report in the file's names (k1..k7) where the field has one.
    static const char* const kNames[][2] = {{"kx", "k1"}, {"ky", "k2"}, {"kth", "k3"}, {"kv", "k4"},
                                            {"gamma_fr", "k5"}, {"kw", "k6"}, {"gamma_mu", "k7"}};
    for (const auto& n : kNames)
      if (std::string(e.field) == n[0]) e.field = n[1];
    raise(m.path(), e);
  }
}

}  // namespace

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ": not valid YAML: " + e.what());
  }
  try {
    Scenario sc;
    const MapReader top(root, "",
                        {"name", "description", "duration_s", "vehicle", "plant", "terrain", "initial_state",
                         "trajectory", "estimates", "controllers", "timing", "motor", "metrics", "divergence",
                         "output"});
    sc.name = top.text("name", "");
    if (sc.name.empty()) top.fail("name", "missing; a non-empty name (used in output file names)");
    for (char c : sc.name)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
        top.fail("name", "'" + sc.name + "' may contain only letters, digits, '-' and '_'");
    sc.description = top.text("description", "");
    sc.duration_s = top.required_number("duration_s", Range::open_closed(0, 3600));

    if (top.has("vehicle"))
      parse_vehicle(top.map("vehicle", {"a_m", "b_m", "tau_m", "wheel_radius_m", "mass_kg", "inertia_kgm2", "d0_m",
                                        "gravity_mps2"}),
                    sc.vehicle);
    if (top.has("plant")) sc.plant_beta = top.map("plant", {"beta"}).number("beta", sc.plant_beta, Range::positive());
    if (top.has("terrain"))
      parse_terrain(top.map("terrain", {"type", "mu", "fr", "amplitude_per_m", "center_x_m", "width_per_m2",
                                        "step_x_m", "mu_after", "fr_after", "x0_m", "y0_m", "dx_m", "dy_m", "nx",
                                        "ny", "mu_values", "fr_values"}),
                    sc.terrain);
    {
      if (!top.has("initial_state")) top.fail("initial_state", "missing");
      const MapReader m = top.map("initial_state", {"X_m", "Y_m", "theta_rad", "vx_mps", "vy_mps", "omega_radps"});
      const char* keys[] = {"X_m", "Y_m", "theta_rad", "vx_mps", "vy_mps", "omega_radps"};
      for (int i = 0; i < 6; ++i) sc.initial_state[i] = m.number(keys[i], 0.0, Range::any());
    }
    if (!top.has("trajectory")) top.fail("trajectory", "missing");
    parse_trajectory(top, sc.duration_s, sc.trajectory);

    if (top.has("estimates")) {
      const MapReader m = top.map("estimates", {"mu", "fr", "beta"});
      sc.estimates.mu = m.number("mu", sc.estimates.mu, Range::non_negative());
      sc.estimates.fr = m.number("fr", sc.estimates.fr, Range::non_negative());
      sc.estimates.beta = m.number("beta", sc.estimates.beta, Range::positive());
    }
    if (top.has("controllers")) {
      const MapReader c = top.map("controllers", {"iol", "dfl", "backstepping"});
      if (c.has("iol"))
        parse_iol(c.map("iol", {"Kp", "K0", "k11", "k12", "k22", "alpha1", "alpha2", "det_min", "kinematics"}), sc.iol);
      if (c.has("dfl")) parse_dfl(c.map("dfl", {"Kp", "Kv", "Ka", "vx_min_mps"}), sc.dfl);
      if (c.has("backstepping"))
        parse_backstepping(c.map("backstepping", {"k1", "k2", "k3", "k4", "k5", "k6", "k7", "fr_min", "fr_max",
                                                  "mu_min", "mu_max"}),
                           sc.backstepping);
    }
    if (top.has("timing")) {
      const MapReader m = top.map("timing", {"substep_s", "rate_hz", "actuation_delay_periods"});
      sc.timing.substep_s = m.number("substep_s", sc.timing.substep_s, Range::closed(1e-6, 1e-2));
      sc.timing.rate_hz = m.number("rate_hz", sc.timing.rate_hz, Range::closed(1, 100000));
      sc.timing.actuation_delay_periods = m.integer("actuation_delay_periods", 0, 0, 1);
      const double ratio = 1.0 / (sc.timing.rate_hz * sc.timing.substep_s);
      if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1)
        m.fail("rate_hz", "the control period 1/rate_hz must be a whole multiple (>= 1) of substep_s; got " +
                              std::to_string(ratio) + " substeps");
      const double period_us = 1e6 / sc.timing.rate_hz;
      if (std::fabs(period_us - std::round(period_us)) > 1e-6)
        m.fail("rate_hz", "the control period must be a whole number of microseconds; got " + std::to_string(period_us));
    }
    if (top.has("motor")) {
      const MapReader m = top.map("motor", {"enabled", "rated_torque_nm", "peak_torque_nm", "stall_torque_nm",
                                            "no_load_speed_radps"});
      sc.torque_limits = m.boolean("enabled", sc.torque_limits);
      sc.motor.rated_torque_nm = m.number("rated_torque_nm", sc.motor.rated_torque_nm, Range::positive());
      sc.motor.peak_torque_nm = m.number("peak_torque_nm", sc.motor.peak_torque_nm, Range::positive());
      sc.motor.stall_torque_nm = m.number("stall_torque_nm", sc.motor.stall_torque_nm, Range::positive());
      sc.motor.no_load_speed_radps = m.number("no_load_speed_radps", sc.motor.no_load_speed_radps, Range::positive());
      if (sc.motor.peak_torque_nm < sc.motor.rated_torque_nm)
        m.fail("peak_torque_nm", "must be >= rated_torque_nm");
    }
    sc.rms_t0_s = 0;
    sc.rms_t1_s = sc.duration_s;
    if (top.has("metrics")) {
      const MapReader m = top.map("metrics", {"rms_window_s"});
      if (m.has("rms_window_s")) {
        const auto w = m.numbers("rms_window_s", Range::non_negative(), 2, 2);
        if (!(w[0] < w[1]) || w[1] > sc.duration_s)
          m.fail("rms_window_s", "must be [t0, t1] with 0 <= t0 < t1 <= duration_s");
        sc.rms_t0_s = w[0];
        sc.rms_t1_s = w[1];
      }
    }
    if (top.has("divergence")) {
      const MapReader m = top.map("divergence", {"max_speed_mps", "max_yaw_rate_radps", "max_position_error_m"});
      sc.bounds.max_speed_mps = m.number("max_speed_mps", sc.bounds.max_speed_mps, Range::positive());
      sc.bounds.max_yaw_rate_radps = m.number("max_yaw_rate_radps", sc.bounds.max_yaw_rate_radps, Range::positive());
      sc.bounds.max_position_error_m =
          m.number("max_position_error_m", sc.bounds.max_position_error_m, Range::positive());
    }
    if (top.has("output")) {
      const MapReader m = top.map("output", {"log_period_s"});
      sc.log_period_s = m.number("log_period_s", sc.log_period_s, Range::closed(1e-6, 10));
    }
    const double steps = sc.log_period_s / sc.timing.substep_s;
    if (std::fabs(steps - std::round(steps)) > 1e-9 * steps)
      throw ScenarioError("output.log_period_s: must be a whole multiple of timing.substep_s");
    return sc;
  } catch (ScenarioError& e) {
    throw ScenarioError(source + ": " + e.what());
  }
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scenario(ss.str(), path);
}

}  // namespace skid::sim

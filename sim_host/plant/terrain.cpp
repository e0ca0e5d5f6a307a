#include "plant/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skid::sim {
namespace {

double bilinear(const std::vector<double>& v, int nx, int ny, double fx, double fy) {
  // A position that is not a number (a diverging state) has no friction: NaN, which the run's divergence check
  // reports. It must not reach the index arithmetic below (a NaN survives std::clamp, and its conversion to int
  // is undefined).
  if (std::isnan(fx) || std::isnan(fy)) return std::numeric_limits<double>::quiet_NaN();
  fx = std::clamp(fx, 0.0, static_cast<double>(nx - 1));
  fy = std::clamp(fy, 0.0, static_cast<double>(ny - 1));
  const int i0 = std::min(static_cast<int>(fx), nx - 2 < 0 ? 0 : nx - 2);
  const int j0 = std::min(static_cast<int>(fy), ny - 2 < 0 ? 0 : ny - 2);
  const int i1 = std::min(i0 + 1, nx - 1);
  const int j1 = std::min(j0 + 1, ny - 1);
  const double tx = fx - i0, ty = fy - j0;
  const auto val = [&](int i, int j) { return v[static_cast<std::size_t>(j * nx + i)]; };
  return (1 - ty) * ((1 - tx) * val(i0, j0) + tx * val(i1, j0)) + ty * ((1 - tx) * val(i0, j1) + tx * val(i1, j1));
}

}  // namespace

FrictionAt TerrainMap::at(double X_m, double Y_m) const {
  switch (type) {
    case TerrainType::kConstant:
      return {mu, fr};
    case TerrainType::kBump: {
      const double d = X_m - center_x_m;
      const double shape = 1.0 + amplitude_per_m * d * std::exp(-width_per_m2 * d * d);  // section 4.2
      return {mu * shape, fr * shape};
    }
    case TerrainType::kStep:
      return X_m < step_x_m ? FrictionAt{mu, fr} : FrictionAt{mu_after, fr_after};  // section 4.3
    case TerrainType::kGrid: {
      const double fx = (X_m - x0_m) / dx_m;
      const double fy = (Y_m - y0_m) / dy_m;
      return {bilinear(mu_values, nx, ny, fx, fy), bilinear(fr_values, nx, ny, fx, fy)};
    }
  }
  return {mu, fr};
}


config::ConfigError TerrainMap::check() const {
  if (const config::ConfigError e = config::check_params(*this); !e.ok()) return e;
  if (type == TerrainType::kGrid) {
    const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    if (mu_values.size() != n) return config::rule_violation(params(), "mu_values");
    if (fr_values.size() != n) return config::rule_violation(params(), "fr_values");
  }
  return {};
}

}  // namespace skid::sim

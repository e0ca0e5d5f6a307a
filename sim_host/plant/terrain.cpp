#include "plant/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace skid::sim {
namespace {

/// The grid cell around a position in grid units (fx, fy) and the position's fractions within it.
struct GridCell {
  int i0, j0, i1, j1;
  double tx, ty;
};

/// False for a position that is not a number (a diverging state): it has no friction, NaN, which the run's
/// divergence check reports. It must not reach the index arithmetic (a NaN survives std::clamp, and its
/// conversion to int is undefined).
bool grid_cell(int nx, int ny, double fx, double fy, GridCell& c) {
  if (std::isnan(fx) || std::isnan(fy)) return false;
  fx = std::clamp(fx, 0.0, static_cast<double>(nx - 1));
  fy = std::clamp(fy, 0.0, static_cast<double>(ny - 1));
  c.i0 = std::min(static_cast<int>(fx), nx - 2 < 0 ? 0 : nx - 2);
  c.j0 = std::min(static_cast<int>(fy), ny - 2 < 0 ? 0 : ny - 2);
  c.i1 = std::min(c.i0 + 1, nx - 1);
  c.j1 = std::min(c.j0 + 1, ny - 1);
  c.tx = fx - c.i0;
  c.ty = fy - c.j0;
  return true;
}

/// Bilinear interpolation of the grid values v (row-major, j outer) in cell c.
double bilinear(const std::vector<double>& v, int nx, const GridCell& c) {
  const auto val = [&](int i, int j) { return v[static_cast<std::size_t>(j * nx + i)]; };
  const double tx = c.tx, ty = c.ty;
  return (1 - ty) * ((1 - tx) * val(c.i0, c.j0) + tx * val(c.i1, c.j0)) +
         ty * ((1 - tx) * val(c.i0, c.j1) + tx * val(c.i1, c.j1));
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
      constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
      GridCell c;  // one cell for both maps
      if (!grid_cell(nx, ny, fx, fy, c)) return {kNan, kNan};
      return {bilinear(mu_values, nx, c), bilinear(fr_values, nx, c)};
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

// Terrain friction maps mu(X, Y), f_r(X, Y) seen by the plant at the vehicle's centre of mass (the scenario's
// `terrain` mapping; field names are its keys).
#pragma once

#include <string>
#include <vector>

#include "config/param_table.hpp"

namespace skid::sim {

struct FrictionAt {
  double mu;  ///< lateral friction coefficient [-]
  double fr;  ///< rolling resistance coefficient [-]
};

/// constant; the smooth bump of section 4.2; the step of section 4.3; a user grid.
enum class TerrainType { kConstant = 0, kBump = 1, kStep = 2, kGrid = 3 };

inline constexpr const char* kTerrainTypeNames[] = {"constant", "bump", "step", "grid"};

/// The largest grid side (nx, ny): 256 x 256 points, so that a grid's two lists (131072 values) stay within the
/// loader's node limit (config_file::kMaxYamlNodes) and its file within the size limit.
inline constexpr int kMaxTerrainGridSide = 256;

struct TerrainMap {
  TerrainType type = TerrainType::kConstant;

  // constant; base values of the bump; before the step
  double mu = 0.9;
  double fr = 0.1;

  // bump (4.2): c(X) = c0 (1 + amplitude (X - center_x) exp(-width (X - center_x)^2)) for c in {mu, fr}
  double amplitude_per_m = 0.1;
  double center_x_m = 25.0;
  double width_per_m2 = 0.005;

  // step (4.3): (mu, fr) for X < step_x, (mu_after, fr_after) for X >= step_x
  double step_x_m = 10.0;
  double mu_after = 1.8;
  double fr_after = 0.2;

  // grid: values at x0 + i dx, y0 + j dy (row-major, j outer), bilinear inside, clamped outside
  double x0_m = 0.0, y0_m = 0.0, dx_m = 1.0, dy_m = 1.0;
  int nx = 2, ny = 2;
  std::vector<double> mu_values, fr_values;

  FrictionAt at(double X_m, double Y_m) const;

  static constexpr const config::ParamTable& params();
  /// The table's ranges; a grid holds nx * ny values of each.
  config::ConfigError check() const;
};

inline constexpr config::Param kTerrainParams[] = {
    config::choice<&TerrainMap::type>("type", kTerrainTypeNames,
                             "constant, the bump of 4.2, the step of 4.3, or a grid (bilinear, clamped outside)"),
    config::number<&TerrainMap::mu>("mu", "", "[0, 10]", "mu (constant; base of the bump; before the step)")
        .only_with("type", TerrainType::kConstant, TerrainType::kBump, TerrainType::kStep),
    config::number<&TerrainMap::fr>("fr", "", "[0, 10]", "f_r (constant; base of the bump; before the step)")
        .only_with("type", TerrainType::kConstant, TerrainType::kBump, TerrainType::kStep),
    config::number<&TerrainMap::amplitude_per_m>("amplitude_per_m", "1/m", "[-10, 10]",
                                        "A of c(X) = c0 (1 + A (X - Xc) exp(-w (X - Xc)^2))")
        .only_with("type", TerrainType::kBump),
    config::number<&TerrainMap::center_x_m>("center_x_m", "m", "[-1e6, 1e6]", "Xc of the bump").only_with("type", TerrainType::kBump),
    config::number<&TerrainMap::width_per_m2>("width_per_m2", "1/m^2", "[1e-9, 1e3]", "w of the bump").only_with("type", TerrainType::kBump),
    config::number<&TerrainMap::step_x_m>("step_x_m", "m", "[-1e6, 1e6]", "X of the step").only_with("type", TerrainType::kStep),
    config::number<&TerrainMap::mu_after>("mu_after", "", "[0, 10]", "mu for X >= step_x_m").only_with("type", TerrainType::kStep),
    config::number<&TerrainMap::fr_after>("fr_after", "", "[0, 10]", "f_r for X >= step_x_m").only_with("type", TerrainType::kStep),
    config::number<&TerrainMap::x0_m>("x0_m", "m", "[-1e6, 1e6]", "X of the first grid column").only_with("type", TerrainType::kGrid).as_required(),
    config::number<&TerrainMap::y0_m>("y0_m", "m", "[-1e6, 1e6]", "Y of the first grid row").only_with("type", TerrainType::kGrid).as_required(),
    config::number<&TerrainMap::dx_m>("dx_m", "m", "[1e-3, 1e5]", "grid spacing in X").only_with("type", TerrainType::kGrid).as_required(),
    config::number<&TerrainMap::dy_m>("dy_m", "m", "[1e-3, 1e5]", "grid spacing in Y").only_with("type", TerrainType::kGrid).as_required(),
    config::integer<&TerrainMap::nx>("nx", "", "[2, 256]", "grid columns").only_with("type", TerrainType::kGrid).as_required(),
    config::integer<&TerrainMap::ny>("ny", "", "[2, 256]", "grid rows").only_with("type", TerrainType::kGrid).as_required(),
    config::list<&TerrainMap::mu_values>("mu_values", "", "[0, 10]", "mu at the grid points, row-major (y outer)", 4,
                                kMaxTerrainGridSide * kMaxTerrainGridSide)
        .only_with("type", TerrainType::kGrid)
        .as_required()
        .with_rule("nx * ny values"),
    config::list<&TerrainMap::fr_values>("fr_values", "", "[0, 10]", "f_r at the grid points, row-major (y outer)", 4,
                                kMaxTerrainGridSide * kMaxTerrainGridSide)
        .only_with("type", TerrainType::kGrid)
        .as_required()
        .with_rule("nx * ny values"),
};

inline constexpr config::ParamTable kTerrainTable{kTerrainParams};

constexpr const config::ParamTable& TerrainMap::params() { return kTerrainTable; }

}  // namespace skid::sim

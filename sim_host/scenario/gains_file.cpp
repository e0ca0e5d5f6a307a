#include "scenario/gains_file.hpp"

#include <sstream>

#include "config_file/yaml_params.hpp"

namespace skid::sim {
namespace {

/// The fragment's root: the sections controllers and allocation.
struct GainsFile {
  control::ControllersConfig<double> controllers{};
  control::AllocationConfig<double> allocation{};
  static constexpr const config::ParamTable& params();
  config::ConfigError check() const { return config::check_params(*this); }  // paths from the root: controllers.*
};

inline constexpr config::Param kGainsFileParams[] = {
    config::section<&GainsFile::controllers>("controllers", "the controllers' keys that replace the scenario's"),
    config::section<&GainsFile::allocation>("allocation", "the allocation's keys that replace the scenario's"),
};
inline constexpr config::ParamTable kGainsFileTable{kGainsFileParams};
constexpr const config::ParamTable& GainsFile::params() { return kGainsFileTable; }

void apply(Scenario& sc, const YAML::Node& root, const std::string& source) {
  GainsFile g;
  g.controllers = sc.robot.controllers;
  g.allocation = sc.robot.allocation;
  const config_file::KeyLocations where = config_file::read_params(GainsFile::params(), &g, {{root, source, ~0u}});
  config_file::raise_if_failed(g.check(), GainsFile::params(), &g, where, source);
  sc.robot.controllers = g.controllers;
  sc.robot.allocation = g.allocation;
}

/// Appends each line of text to out, after prefix.
void append_lines(std::string& out, const std::string& text, const char* prefix) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) out += prefix + line + "\n";
}

}  // namespace

void apply_gains_text(Scenario& sc, const std::string& yaml_text, const std::string& source) {
  apply(sc, config_file::parse_yaml(yaml_text, source), source);
}

void apply_gains_file(Scenario& sc, const std::string& path) { apply(sc, config_file::load_yaml(path), path); }

std::string gains_fragment(const control::ControllersConfig<double>& c, control::ControllerKind kind,
                           const std::string& comment, const control::AllocationConfig<double>* allocation) {
  std::string out;
  append_lines(out, comment, "# ");
  out += "controllers:\n  ";
  out += control::to_string(kind);
  out += ":\n";
  std::string body;
  switch (kind) {
    case control::ControllerKind::kIol: body = config_file::write_yaml(c.iol.params(), &c.iol); break;
    case control::ControllerKind::kDfl: body = config_file::write_yaml(c.dfl.params(), &c.dfl); break;
    case control::ControllerKind::kBackstepping:
      body = config_file::write_yaml(c.backstepping.params(), &c.backstepping);
      break;
  }
  append_lines(out, body, "    ");
  if (allocation != nullptr) {
    out += "allocation:\n";
    append_lines(out, config_file::write_yaml(allocation->params(), allocation), "  ");
  }
  return out;
}

}  // namespace skid::sim

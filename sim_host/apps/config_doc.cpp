#include "apps/config_doc.hpp"

#include "app/robot_config.hpp"
#include "config_file/param_text.hpp"
#include "scenario/scenario.hpp"

namespace skid::sim {
namespace {

using config::Param;
using config_file::ParamLeaf;

const std::string kBegin = "<!-- BEGIN GENERATED ";
const std::string kEnd = "<!-- END GENERATED ";
const std::string kClose = " -->";

std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string default_of(const ParamLeaf& l) {
  const Param& p = *l.param;
  if (p.required) return "required";
  if (p.default_text != nullptr) return p.default_text;
  const std::string v = config_file::file_value(p, l.owner);
  return v.empty() ? "\"\"" : v;
}

void rows(const std::vector<ParamLeaf>& leaves, std::string& out) {
  for (const ParamLeaf& l : leaves) {
    const Param& p = *l.param;
    std::string meaning = p.description;
    if (p.unit[0] != '\0') meaning += std::string(" [") + p.unit + "]";
    std::string allowed = config_file::allowed_with_rule(p);
    if (!l.condition.empty()) allowed = "only with " + l.condition + "; " + allowed;
    out += "| `" + l.path + "` | " + cell(meaning) + " | " + cell(default_of(l)) + " | " + cell(allowed) + " |\n";
  }
}

const char* kHeader = "| key | meaning [unit] | default | allowed |\n|---|---|---|---|\n";

std::string robot_keys() {
  app::RobotConfig defaults;
  std::string out = kHeader;
  rows(config_file::param_leaves(app::RobotConfig::params(), &defaults, true), out);
  return out;
}

std::string scenario_keys() {
  Scenario defaults;
  std::string out = kHeader;
  std::vector<ParamLeaf> leaves;
  for (const Param& p : Scenario::params()) {
    if (p.inlined) continue;  // the robot part: robot-keys
    if (p.type != config::ParamType::kSection) {
      leaves.push_back({p.key, &p, &defaults, &Scenario::params(), true, "", nullptr});
      continue;
    }
    for (ParamLeaf l : config_file::param_leaves(*p.table, p.sub(&defaults), true)) {
      l.path = std::string(p.key) + "." + l.path;
      leaves.push_back(l);
    }
  }
  rows(leaves, out);
  return out;
}

}  // namespace

std::string config_doc_region(const std::string& name) {
  if (name == "robot-keys") return robot_keys();
  if (name == "scenario-keys") return scenario_keys();
  return "";
}

ConfigDocResult regenerate_config_doc(const std::string& md) {
  ConfigDocResult r;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t b = md.find(kBegin, pos);
    if (b == std::string::npos) break;
    const std::size_t name_end = md.find(kClose, b);
    const std::size_t line_end = md.find('\n', b);
    if (name_end == std::string::npos || line_end == std::string::npos || name_end > line_end) {
      r.malformed = true;
      break;
    }
    const std::string name = md.substr(b + kBegin.size(), name_end - b - kBegin.size());
    const std::string end_marker = kEnd + name + kClose;
    const std::size_t e = md.find(end_marker, line_end);
    if (e == std::string::npos) {
      r.malformed = true;
      break;
    }
    r.text += md.substr(pos, line_end + 1 - pos);
    const std::string old = md.substr(line_end + 1, e - line_end - 1);
    const std::string generated = config_doc_region(name);
    if (generated.empty()) {
      r.unknown.push_back(name);
      r.text += old;
    } else {
      if (generated != old) r.changed.push_back(name);
      r.text += generated;
    }
    pos = e;
  }
  r.text += md.substr(pos);
  return r;
}

}  // namespace skid::sim

// The reference tables of the configuration files, generated from the parameter tables into marked regions of
// the docs (skid-sim config-doc; a CTest test fails when the committed docs differ):
//   <!-- BEGIN GENERATED robot-keys -->  ...  <!-- END GENERATED robot-keys -->     app::RobotConfig (robot file)
//   <!-- BEGIN GENERATED scenario-keys --> ... <!-- END GENERATED scenario-keys -->  a scenario's plant keys
#pragma once

#include <string>
#include <vector>

namespace skid::sim {

/// The markdown of a region ("robot-keys", "scenario-keys"); "" for an unknown name.
std::string config_doc_region(const std::string& name);

struct ConfigDocResult {
  std::string text;                  ///< the document with every region regenerated
  std::vector<std::string> changed;  ///< regions whose content differed
  std::vector<std::string> unknown;  ///< regions without a generator
  bool malformed = false;            ///< a BEGIN without its END
};

/// Regenerates every marked region of a markdown document.
ConfigDocResult regenerate_config_doc(const std::string& markdown);

}  // namespace skid::sim

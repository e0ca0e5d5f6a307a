// Host-side text of parameter tables (config/param_table.hpp): numbers printed exactly, values in the file's
// syntax, dotted key paths, and a walk over every entry of a table with its path. Used by the file reader and
// writer, the generated docs (skid-sim config-doc) and tools that vary parameters by key path.
#pragma once

#include <string>
#include <vector>

#include "config/config_error.hpp"
#include "config/param_table.hpp"

namespace skid::config_file {

/// The shortest text that reads back as exactly v ("0.37", "1e-09", "100"); ".inf", "-.inf", ".nan" (YAML).
std::string format_number(double v);

/// The dotted path of an error ("controllers.iol.Kp[0][1]").
std::string error_path(const config::ConfigError& e);

/// "must be <allowed>" text of an entry with its rule: "> 0; < a_m (...)".
std::string allowed_with_rule(const config::Param& p);

/// Where an entry applies only with some values of a sibling choice: "type: bump" / "type: constant, bump or
/// step"; "" when it always applies.
std::string condition_text(const config::ParamTable& table, const config::Param& p);

/// The value of an entry as the file writes it: 0.37, true, tangent, [0, 3], [[0, 0, 0], [1, 2, 3]], [1, 2]
/// for a diagonal matrix, its rows otherwise; a name as is. Sections give "".
std::string file_value(const config::Param& p, const void* owner);

/// One leaf entry (not a section) of a table, with its dotted path.
struct ParamLeaf {
  std::string path;                     ///< "controllers.iol.k11"; inline sections add no key
  const config::Param* param = nullptr;
  void* owner = nullptr;                ///< the struct holding the member
  const config::ParamTable* table = nullptr;  ///< the table holding the entry (its siblings)
  bool applies = true;                  ///< its condition (and its inline section's) holds for the object
  std::string condition;                ///< condition_text() of the entry or of its inline section
  const config::Param* section = nullptr;     ///< the innermost named section entry above it, null at the top
};

/// Every leaf below table on object in file order; with all = false only the applicable ones.
std::vector<ParamLeaf> param_leaves(const config::ParamTable& table, void* object, bool all);

}  // namespace skid::config_file

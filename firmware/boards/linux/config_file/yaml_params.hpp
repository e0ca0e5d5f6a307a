// Strict reading and writing of YAML configuration files through parameter tables (config/param_table.hpp).
//
// Reading: every key of a mapping must be an entry of the table (or of an inline section), every value of the
// entry's type and shape (a number, a whole number within the integer's range, true/false, one of the names,
// a list of the allowed length, a matrix as its diagonal or its rows); required keys must be present; keys of
// an entry that does not apply ("only allowed with type: bump") are errors. Ranges and cross-field rules are
// the struct's check() afterwards (check_loaded()), which reports through the key locations the read
// recorded. Nothing of the object is valid before the whole read and the check succeed.
//
// Several sources may fill one object: a scenario file and the robot file it includes. Each source may give
// the keys of some scopes only (Param::scope marks the section that starts a scope, e.g. the robot part of a
// scenario); a key given by two sources is an error that names both places. Sections of the same key from
// different tables (the scenario's `timing.substep_s` beside the robot's `timing.rate_hz`) are one mapping.
//
// Limits, checked before anything is built from the text (docs/scenario-format.md, "File limits"): a file is
// a regular file of at most kMaxConfigFileBytes whose last line ends with a newline (a file cut off mid-line is
// refused); the text is one YAML document of at most kMaxYamlNodes nodes, counted by a streaming pass over the
// parser's events before the node tree is built (yaml-cpp's tree takes about 500 bytes per node). Numbers and
// booleans are plain scalars: a quoted scalar ("1.5"), a `!!str` or any other tag but the core schema's own
// (!!float, !!int, !!bool) is an error where one belongs; `key: ~`, `key: null` and `key:` with nothing are
// errors (leave the key out for its default); a key that is not a name (a mapping or a list as a key) is an
// error.
//
// Writing: every applicable entry, in table order, as block mappings with flow lists; numbers printed exactly
// (format_number), so that reading the text back gives the identical struct.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "config/param_table.hpp"
#include "config_file/config_file_error.hpp"

namespace skid::config_file {

/// One document that gives keys: its parsed root, the file name for messages, the scopes it may give
/// (bit s set: keys of scope s; scope 0 is everything outside a scoped section).
struct YamlSource {
  YAML::Node root;
  std::string file;
  unsigned scopes = ~0u;
};

/// Where a key was given: file and line (1-based; 0 unknown).
struct KeyLocation {
  std::string file;
  int line = 0;
};

/// Every key read (sections, entries, list entries "trajectory.waypoints[2]") by dotted path.
using KeyLocations = std::map<std::string, KeyLocation>;

/// Largest configuration file (robot file, scenario, included robot file) [bytes].
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;
/// Most YAML nodes (scalars, lists, mappings) of one file: bounds the parser's memory (about 130 MB).
inline constexpr std::size_t kMaxYamlNodes = std::size_t{1} << 18;

/// Parses YAML text of one document within the limits above; a syntax error, a second document, too many
/// nodes or too long a text is a ConfigFileError naming `file` (and the key path and line where known).
YAML::Node parse_yaml(const std::string& text, const std::string& file);
/// Reads a whole file and parses it: refused up front (ConfigFileError) unless it is a regular file of at most
/// kMaxConfigFileBytes whose last line is complete (FIFOs, devices, directories are never read).
YAML::Node load_yaml(const std::string& path);

/// Reads the sources into object through table (see above). Throws ConfigFileError.
KeyLocations read_params(const config::ParamTable& table, void* object, const std::vector<YamlSource>& sources);

/// The location of the key an error names, or of its nearest enclosing key that was given.
const KeyLocation* locate(const KeyLocations& where, const std::string& path);

/// Throws the ConfigFileError of a failed check() on an object read by read_params(): "<file>: <path>: must
/// be <allowed>; got <value> (line N)", file and line of the key where it was given, default_file otherwise.
/// Returns if e is ok.
void raise_if_failed(const config::ConfigError& e, const config::ParamTable& table, void* object,
                     const KeyLocations& where, const std::string& default_file);

/// The object as YAML: `key: value` lines, sections as nested block mappings (two spaces), lists in flow style.
std::string write_yaml(const config::ParamTable& table, const void* object);

}  // namespace skid::config_file

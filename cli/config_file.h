#pragma once
// The `classmate slam --config FILE.yaml` format: a YAML mapping from
// SlamConfig field names to values, e.g. `grid_levels: 3`. Fields not in the
// file keep their values. `classmate slam-config` prints every field with its
// default, bounds and documentation, in this format.

#include <stdexcept>
#include <string>

#include "engine/slam/slam_config.h"

namespace classmate::cli {

/// A configuration file that cannot be used. what() reads
/// "FILE:LINE: KEY: problem" ("FILE: KEY: problem" when no line applies).
class ConfigFileError : public std::runtime_error {
 public:
  ConfigFileError(std::string file, int line, std::string key, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when no line applies
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

/// Reads `path` over `*config` and validates the result (SlamConfig::Validate).
/// An unknown key is an error that suggests the nearest field name; so are a
/// value of the wrong type, out of its bounds, or a key given twice.
/// `*config` is unchanged when it throws.
/// @throws ConfigFileError
void LoadSlamConfig(const std::string& path, slam::SlamConfig* config);

/// `config` as a file LoadSlamConfig reads back to the same values: every
/// field, one per line, with its bounds and documentation as a comment.
std::string SlamConfigYaml(const slam::SlamConfig& config);

}  // namespace classmate::cli

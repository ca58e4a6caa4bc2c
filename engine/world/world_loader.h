#pragma once
// Loads a world from YAML (format: docs/worlds.md).

#include <stdexcept>
#include <string>

#include "engine/world/world.h"

namespace classmate::world {

/// A world file that cannot be used. what() reads "FILE:LINE: FIELD: problem".
class WorldFormatError : public std::runtime_error {
 public:
  WorldFormatError(std::string file, int line, std::string field, const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  ///< 1-based; 0 when unknown
  const std::string& field() const { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

/// Parses a world from YAML text. `file` names the source in error messages.
/// @throws WorldFormatError on any malformed or missing field.
World ParseWorld(const std::string& yaml_text, const std::string& file);

/// Reads and parses a world file.
/// @throws WorldFormatError when the file cannot be read or is malformed.
World LoadWorldFile(const std::string& path);

}  // namespace classmate::world

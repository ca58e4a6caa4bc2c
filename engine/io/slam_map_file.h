#pragma once
// The native SLAM map file (suggested extension .cmap): a chunk file
// (chunk_file.h) holding the pose graph and every submap's grid, so that
// mapping can resume where it stopped and localization can use the map at
// full fidelity. The ROS map_server YAML + PGM beside it (map_writer.h) is
// for interoperability; this file is what Classmate reads back.
//
//   META  JSON: format, version, resolution, counts, last robot pose
//   SUBM  one per submap (deflated): id, poses, insertions, grid limits, cells
//   NODE  every node: id, stamp, poses, submap ids, place signature
//   CONS  every constraint: both ends, measurement, sigmas, Huber scale, kind
//   END   counts of the chunks above (a file cut at a chunk boundary is caught)
//
// Writes are atomic (a temporary file renamed into place); a truncated,
// corrupt or foreign file is a MapFileError naming the file and the byte.

#include <stdexcept>
#include <string>

#include "engine/common/map_archive.h"

namespace classmate::io {

class MapFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @throws MapFileError (nothing is left under `path` on failure).
void WriteSlamMap(const std::string& path, const MapArchive& map);

/// @throws MapFileError
MapArchive ReadSlamMap(const std::string& path);

/// True when the file starts like a native map file (any version).
bool LooksLikeSlamMap(const std::string& path);

}  // namespace classmate::io

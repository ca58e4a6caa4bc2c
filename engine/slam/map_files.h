#pragma once
// Saving and loading maps as files: the native map (STEM.cmap: the pose
// graph and its submaps, engine/io/slam_map_file.h) beside the ROS
// map_server map (STEM.yaml + STEM.pgm) for interoperability. Loading takes
// either: a native map can be localized on and continued; a map_server map
// (from Classmate or from ROS) can be localized on.

#include <memory>
#include <string>

#include "engine/common/grid.h"
#include "engine/common/map_archive.h"

namespace classmate::slam {

struct SavedMapFiles {
  std::string native;    ///< STEM.cmap
  std::string ros_yaml;  ///< STEM.yaml (its image STEM.pgm)
};

/// Writes both files, each atomically. `stem` may end in .cmap or .yaml.
/// @throws std::runtime_error (io::MapFileError or the map writer's) naming the file.
SavedMapFiles SaveMapFiles(const MapArchive& map, const std::string& stem);

struct LoadedMap {
  std::shared_ptr<const MapArchive> archive;  ///< null for a map_server map
  std::shared_ptr<const OccupancyGrid> grid;  ///< the occupancy grid (composed for a native map)
};

/// Reads a native map (by its magic) or a map_server YAML; a .cmap without
/// the native header is an error saying so.
/// @throws io::MapFileError, io::MapFormatError naming the file and the problem.
LoadedMap LoadMapFile(const std::string& path);

}  // namespace classmate::slam

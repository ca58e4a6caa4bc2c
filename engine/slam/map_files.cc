#include "engine/slam/map_files.h"

#include <cstring>
#include <fstream>

#include "engine/io/map_reader.h"
#include "engine/io/map_writer.h"
#include "engine/io/slam_map_file.h"
#include "engine/slam/map_compositor.h"

namespace classmate::slam {
namespace {

bool EndsWith(const std::string& path, const std::string& e) {
  return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
}

std::string Stem(const std::string& path) {
  for (const char* ext : {".cmap", ".yaml", ".yml"}) {
    if (EndsWith(path, ext)) return path.substr(0, path.size() - std::strlen(ext));
  }
  return path;
}

}  // namespace

SavedMapFiles SaveMapFiles(const MapArchive& map, const std::string& stem_or_path) {
  const std::string stem = Stem(stem_or_path);
  SavedMapFiles files{stem + ".cmap", stem + ".yaml"};
  const OccupancyGrid grid = ComposeArchive(map, map.resolution);
  if (grid.empty()) throw std::runtime_error(files.native + ": the map is empty, nothing to save");
  io::WriteSlamMap(files.native, map);
  io::WriteRosMap(files.ros_yaml, grid);
  return files;
}

LoadedMap LoadMapFile(const std::string& path) {
  LoadedMap loaded;
  const bool native = io::LooksLikeSlamMap(path);
  // A .cmap without the native header is no map_server YAML either: say what it is not.
  if (!native && EndsWith(path, ".cmap") && std::ifstream(path, std::ios::binary).good()) {
    throw io::MapFileError(path + ": not a Classmate map (it does not begin with the .cmap header)");
  }
  if (native) {
    auto archive = std::make_shared<MapArchive>(io::ReadSlamMap(path));
    auto grid = std::make_shared<OccupancyGrid>(ComposeArchive(*archive, archive->resolution));
    if (grid->empty()) throw io::MapFileError(path + ": the map holds no submap");
    loaded.archive = std::move(archive);
    loaded.grid = std::move(grid);
    return loaded;
  }
  loaded.grid = std::make_shared<const OccupancyGrid>(io::ReadRosMap(path));
  return loaded;
}

}  // namespace classmate::slam

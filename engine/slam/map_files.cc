#include "engine/slam/map_files.h"

#include "engine/io/map_reader.h"
#include "engine/io/map_writer.h"
#include "engine/io/slam_map_file.h"
#include "engine/slam/map_compositor.h"

namespace classmate::slam {
namespace {

std::string Stem(const std::string& path) {
  for (const char* ext : {".cmap", ".yaml", ".yml"}) {
    const std::string e(ext);
    if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0) {
      return path.substr(0, path.size() - e.size());
    }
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
  if (io::LooksLikeSlamMap(path)) {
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

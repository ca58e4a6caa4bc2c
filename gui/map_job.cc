#include "gui/map_job.h"

#include <exception>
#include <filesystem>
#include <unordered_map>
#include <new>
#include <stdexcept>

#include "engine/common/thread_util.h"
#include "engine/slam/map_compositor.h"
#include "engine/slam/map_files.h"
#include "engine/slam/online_slam.h"

namespace classmate::gui {

namespace {

// The visual landmarks of the exported or given map; null when it has none.
std::shared_ptr<const localization::LandmarkMap> Landmarks(const MapJobRequest& request,
                                                           const MapArchive& archive) {
  if (request.landmark_keyframes.empty()) return request.base_landmarks;
  std::unordered_map<int, Rigid2> nodes;
  for (const ArchivedNode& n : archive.nodes) nodes.emplace(n.id, n.map_from_base);
  auto lookup = [&nodes](int id) -> std::optional<Rigid2> {
    const auto it = nodes.find(id);
    return it == nodes.end() ? std::nullopt : std::optional<Rigid2>(it->second);
  };
  auto map = std::make_shared<localization::LandmarkMap>(
      localization::BuildLandmarkMap(request.landmark_keyframes, lookup, request.base_landmarks.get()));
  if (map->size() == 0) return request.base_landmarks;
  return map;
}

MapJobResult Run(const MapJobRequest& request) {
  MapJobResult result;
  try {
    if (!request.load_from.isEmpty()) {
      const slam::LoadedMap loaded = slam::LoadMapFile(request.load_from.toStdString());
      result.archive = loaded.archive;
      result.grid = loaded.grid;
      const std::string landmarks = localization::LandmarkFileFor(request.load_from.toStdString());
      try {
        result.landmarks = localization::LoadLandmarkFile(landmarks);
        if (result.landmarks) result.landmarks_file = QString::fromStdString(landmarks);
      } catch (const std::exception& e) {  // the map stands without them
        result.landmarks_error = QString::fromStdString(e.what());
      }
      return result;
    }
    result.archive = request.source ? std::make_shared<const MapArchive>(request.source->ExportMap())
                                    : request.archive;
    if (!result.archive) throw std::runtime_error("there is no map to save");
    if (request.compose) {
      result.grid = std::make_shared<const OccupancyGrid>(slam::ComposeArchive(*result.archive, request.resolution));
      if (result.grid->empty()) throw std::runtime_error("the map is empty");
    }
    result.landmarks = Landmarks(request, *result.archive);
    if (!request.save_to.isEmpty()) {
      const slam::SavedMapFiles files = slam::SaveMapFiles(*result.archive, request.save_to.toStdString());
      result.native = QString::fromStdString(files.native);
      result.ros_yaml = QString::fromStdString(files.ros_yaml);
      const std::string landmarks = localization::LandmarkFileFor(files.native);
      if (result.landmarks) {
        localization::SaveLandmarkFile(*result.landmarks, landmarks);
        result.landmarks_file = QString::fromStdString(landmarks);
      } else {
        std::error_code ec;  // an earlier map's landmarks do not belong to this one
        std::filesystem::remove(landmarks, ec);
      }
    }
  } catch (const std::bad_alloc&) {
    const QString file = request.load_from.isEmpty() ? request.save_to : request.load_from;
    result.error = file.isEmpty() ? QStringLiteral("out of memory") : file + QStringLiteral(": out of memory");
  } catch (const std::exception& e) {  // the map files' errors name the file (io::MapFileError, MapFormatError)
    result.error = QString::fromStdString(e.what());
  }
  return result;
}

}  // namespace

MapJob::MapJob(QObject* parent) : QObject(parent) {}

MapJob::~MapJob() { Wait(); }

bool MapJob::Start(MapJobRequest request) {
  if (running_) return false;
  Wait();  // the previous job's thread, already done
  running_ = true;
  thread_ = std::thread([this, request = std::move(request)] {
    NameCurrentThread("map-job");
    MapJobResult result = Run(request);
    // Queued to the GUI thread; dropped if this object is destroyed first.
    QMetaObject::invokeMethod(this, [this, result = std::move(result)] { Deliver(result); }, Qt::QueuedConnection);
  });
  return true;
}

void MapJob::Wait() {
  if (thread_.joinable()) thread_.join();
}

void MapJob::Deliver(const MapJobResult& result) {
  Wait();
  running_ = false;
  emit finished(result);
}

}  // namespace classmate::gui

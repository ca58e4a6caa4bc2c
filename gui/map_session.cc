#include "gui/map_session.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <atomic>

#include "engine/localization/particle_localizer.h"
#include "engine/localization/visual_landmarks.h"
#include "engine/slam/map_localizer.h"
#include "engine/slam/online_slam.h"

namespace classmate::gui {

RuntimeFactory MappingRuntime(const slam::SlamConfig& config) {
  return [config](slam::SnapshotCallback on_snapshot, const Rigid2& anchor) {
    slam::OnlineSlamOptions options;
    options.map_from_base_at_start = anchor;
    return std::unique_ptr<slam::SlamRuntime>(
        std::make_unique<slam::OnlineSlam>(config, std::move(on_snapshot), options));
  };
}

std::uint64_t MapSession::NextFrame() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

QString MapSession::name() const {
  return file_.isEmpty() ? QCoreApplication::translate("MapSession", "the current map") : QFileInfo(file_).fileName();
}

void MapSession::StartMapping() { *this = MapSession(); }

void MapSession::Open(const slam::LoadedMap& map, const QString& path, slam::SlamMode mode,
                      std::shared_ptr<const localization::LandmarkMap> landmarks) {
  const QString file = QFileInfo(path).absoluteFilePath();
  // The map in use, from its file again: it has the same frame, so the robot
  // is where it is now. Another map's archive knows where the robot was when
  // it was saved (the engine finds it if it has moved since); a map_server
  // map does not (the localizer searches the whole map).
  if (file == file_) {
    start_ = Start::kAtAnchor;
  } else if (map.archive) {
    start_ = Start::kAtPose;
    start_pose_ = map.archive->last_map_from_base;
  } else {
    start_ = Start::kUnknown;
  }
  if (file != file_) frame_ = NextFrame();
  mode_ = mode;
  navigation_ = false;
  grid_ = map.grid;
  archive_ = map.archive;
  landmarks_ = opened_landmarks_ = std::move(landmarks);
  file_ = file;
  unsaved_ = false;
  saved_here_ = false;
}

void MapSession::LocalizeOnExported(std::shared_ptr<const MapArchive> archive,
                                    std::shared_ptr<const OccupancyGrid> grid,
                                    std::shared_ptr<const localization::LandmarkMap> landmarks) {
  mode_ = slam::SlamMode::kLocalization;
  navigation_ = false;
  archive_ = std::move(archive);
  grid_ = std::move(grid);
  landmarks_ = std::move(landmarks);
  start_ = Start::kAtAnchor;  // the map is the one the robot was just mapping: its pose holds
}

void MapSession::ContinueOnMap() {
  mode_ = slam::SlamMode::kContinueMapping;
  navigation_ = false;
  start_ = Start::kAtAnchor;  // where the localizer has the robot
}

void MapSession::RuntimeStarted() {
  saved_nodes_ = 0;
  has_nodes_ = false;
}

bool MapSession::Observe(const slam::SlamSnapshot& s) {
  const bool unsaved = unsaved_, has_nodes = has_nodes_;
  has_nodes_ = s.stats.nodes > 0;
  // A frozen map does not change; a mapped node is a change no file holds.
  if (mode_ != slam::SlamMode::kLocalization && s.stats.nodes > saved_nodes_) unsaved_ = true;
  return unsaved != unsaved_ || has_nodes != has_nodes_;
}

void MapSession::Saved(const QString& native, int nodes) {
  file_ = QFileInfo(native).absoluteFilePath();
  saved_nodes_ = nodes;
  unsaved_ = false;
  saved_here_ = true;
}

RuntimeFactory MapSession::Factory(const slam::SlamConfig& config, const std::vector<nav::MapEdit>& edits) const {
  const Start start = start_;
  const Rigid2 pose = start_pose_;
  auto start_pose = [start, pose](const Rigid2& anchor) { return start == Start::kAtPose ? pose : anchor; };
  switch (mode_) {
    case slam::SlamMode::kMapping:
      return MappingRuntime(config);
    case slam::SlamMode::kContinueMapping:
      return [config, archive = archive_, start_pose](slam::SnapshotCallback on_snapshot, const Rigid2& anchor) {
        slam::OnlineSlamOptions options;
        options.resume = archive;
        // A wrong pose is found again by the engine's global loop search.
        options.map_from_base_at_start = start_pose(anchor);
        return std::unique_ptr<slam::SlamRuntime>(
            std::make_unique<slam::OnlineSlam>(config, std::move(on_snapshot), options));
      };
    case slam::SlamMode::kLocalization: {
      std::shared_ptr<const OccupancyGrid> grid = grid_;
      if (grid && !edits.empty()) {
        auto edited = std::make_shared<OccupancyGrid>(*grid);
        nav::ApplyEdits(edits, edited.get());
        grid = std::move(edited);
      }
      return [config, grid, start, start_pose, landmarks = landmarks_](slam::SnapshotCallback on_snapshot,
                                                                      const Rigid2& anchor) {
        if (config.localization_particle_filter) {
          localization::ParticleLocalizerOptions particles;
          if (start != Start::kUnknown) particles.initial_map_from_base = start_pose(anchor);
          particles.collator_window = config.collator_window;
          // Seed 000's fused model U·V where the map has visual landmarks;
          // the camera's mounting comes with its frames.
          if (landmarks && landmarks->size() > 0) {
            particles.mcl.model = localization::ObservationModel::kFused;
            particles.landmarks = landmarks;
          }
          return std::unique_ptr<slam::SlamRuntime>(
              std::make_unique<localization::ParticleLocalizer>(grid, std::move(on_snapshot), particles));
        }
        slam::LocalizerOptions options;
        if (start != Start::kUnknown) options.initial_map_from_base = start_pose(anchor);
        return std::unique_ptr<slam::SlamRuntime>(
            std::make_unique<slam::MapLocalizer>(config, grid, std::move(on_snapshot), options));
      };
    }
  }
  return MappingRuntime(config);
}

std::shared_ptr<const slam::SlamSnapshot> MapSession::OpeningSnapshot(const Rigid2& anchor) const {
  if (mode_ == slam::SlamMode::kMapping || !grid_) return nullptr;
  auto s = std::make_shared<slam::SlamSnapshot>();
  s->mode = mode_;
  s->tracking = slam::TrackingState::kInitializing;
  s->map_from_base = s->map_from_laser = StartPose(anchor);
  s->map = grid_;
  return s;
}

}  // namespace classmate::gui

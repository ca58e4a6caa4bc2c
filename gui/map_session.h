#pragma once
// What the console does with maps, as plain state (no widget, no thread):
// the mode — mapping afresh, localization on a frozen map, or continuing a
// saved map — the map that mode runs on (read from a file, or the SLAM map
// exported on the spot), the file it came from or was last saved to, and
// whether it has changes no file holds. From that it makes the runtime
// factory for the mode, and the opening snapshot that shows a saved map
// before the engine's first. ConsoleController owns one and changes it only
// once the new mode's runtime is running, so a failed switch leaves the
// previous mode and map as they were; the Map menu and the mode toolbar
// only read it.

#include <QString>
#include <cstdint>
#include <functional>
#include <memory>

#include "engine/common/grid.h"
#include "engine/common/map_archive.h"
#include "engine/common/rigid2.h"
#include "engine/nav/map_sidecar.h"
#include "engine/slam/map_files.h"
#include "engine/slam/slam_config.h"
#include "engine/slam/slam_runtime.h"

namespace classmate::localization {
class LandmarkMap;
}

namespace classmate::gui {

/// Makes a runtime that calls `on_snapshot` (on its own thread). `anchor`
/// is where the robot is in the map frame as far as the console knows (the
/// world's start pose, or the latest pose on a mode switch); a mode that
/// knows better (a saved map's last pose) uses that instead.
using RuntimeFactory =
    std::function<std::unique_ptr<slam::SlamRuntime>(slam::SnapshotCallback on_snapshot, const Rigid2& anchor)>;

/// What a map job is doing (ConsoleController::mapActivity()).
enum class MapActivity { kIdle, kOpening, kSaving, kExporting };

/// Live mapping afresh (slam::OnlineSlam), its map anchored at `anchor`.
RuntimeFactory MappingRuntime(const slam::SlamConfig& config);

class MapSession {
 public:
  slam::SlamMode mode() const { return mode_; }
  /// Navigation mode: localization on the map (the same runtime) with the
  /// robot sent on trips; plain localization only finds the robot's place.
  bool navigation() const { return navigation_; }
  /// In localization only (other modes keep it false).
  void SetNavigation(bool on) { navigation_ = on && mode_ == slam::SlamMode::kLocalization; }
  /// The map localization or continued mapping runs on (null when mapping afresh).
  const std::shared_ptr<const OccupancyGrid>& grid() const { return grid_; }
  /// Its pose graph and submaps (null for a map_server map).
  const std::shared_ptr<const MapArchive>& archive() const { return archive_; }
  /// The map's file: where it was opened from or last saved to (empty: never saved).
  const QString& file() const { return file_; }
  /// The file's name ("classroom.cmap"), or "the current map" for one never saved.
  QString name() const;
  /// The map has changes that no file holds (new nodes since it was opened or saved).
  bool unsaved() const { return unsaved_; }
  /// file() was written by this console (saved), not only opened.
  bool savedHere() const { return saved_here_; }
  /// The running runtime has mapped at least one node (there is a map to export).
  bool hasNodes() const { return has_nodes_; }
  /// The map's visual landmarks, which the particle filter's fused model
  /// matches the camera against (null: none; it localizes by the laser).
  const std::shared_ptr<const localization::LandmarkMap>& landmarks() const { return landmarks_; }
  /// Those the map was opened with (its file's): what this frame's camera
  /// keyframes are added to when the map is exported or saved.
  const std::shared_ptr<const localization::LandmarkMap>& openedLandmarks() const {
    return opened_landmarks_;
  }

  /// Mapping afresh: the map and its file are forgotten.
  void StartMapping();
  /// A map read from `path`, in `mode` (kLocalization, or kContinueMapping
  /// for a map with an archive). The robot starts where it is if `path` is
  /// the file of the map in use (same frame), else at the archive's last
  /// pose; on a map_server map its pose is unknown (the localizer searches).
  /// `landmarks`: those read beside it (may be null).
  void Open(const slam::LoadedMap& map, const QString& path, slam::SlamMode mode,
            std::shared_ptr<const localization::LandmarkMap> landmarks = nullptr);
  /// Localization on the SLAM map just exported (with the landmarks built
  /// from it, may be null), from where the robot is now.
  void LocalizeOnExported(std::shared_ptr<const MapArchive> archive, std::shared_ptr<const OccupancyGrid> grid,
                          std::shared_ptr<const localization::LandmarkMap> landmarks = nullptr);
  /// Continue mapping on the map localized on (needs an archive), from where the robot is now.
  void ContinueOnMap();

  /// A new runtime started: its nodes are counted from zero.
  void RuntimeStarted();
  /// Follows the runtime's snapshots. True when unsaved() or hasNodes() changed.
  bool Observe(const slam::SlamSnapshot& snapshot);
  /// The map was saved as `native` (.cmap) when the running runtime had `nodes` nodes.
  void Saved(const QString& native, int nodes);

  /// Changes when the map frame does (mapping afresh, another map opened);
  /// localizing on the map just built, or continuing it, keeps it.
  std::uint64_t frame() const { return frame_; }

  /// The runtime for the mode, on the map; localization runs on the map
  /// with `edits` painted in (specks erased, walls painted: what the
  /// teacher sees and the navigator plans on).
  RuntimeFactory Factory(const slam::SlamConfig& config, const std::vector<nav::MapEdit>& edits = {}) const;
  /// What the views show until the engine's first snapshot: the saved map,
  /// the robot at its start pose (null when mapping afresh).
  std::shared_ptr<const slam::SlamSnapshot> OpeningSnapshot(const Rigid2& anchor) const;

 private:
  enum class Start { kAtAnchor, kAtPose, kUnknown };
  Rigid2 StartPose(const Rigid2& anchor) const { return start_ == Start::kAtPose ? start_pose_ : anchor; }

  slam::SlamMode mode_ = slam::SlamMode::kMapping;
  bool navigation_ = false;
  std::shared_ptr<const OccupancyGrid> grid_;
  std::shared_ptr<const MapArchive> archive_;
  std::shared_ptr<const localization::LandmarkMap> landmarks_, opened_landmarks_;
  QString file_;
  bool unsaved_ = false;
  bool saved_here_ = false;
  bool has_nodes_ = false;
  int saved_nodes_ = 0;  // nodes of the running runtime that a file holds
  Start start_ = Start::kAtAnchor;
  Rigid2 start_pose_;
  std::uint64_t frame_ = NextFrame();
  static std::uint64_t NextFrame();
};

}  // namespace classmate::gui

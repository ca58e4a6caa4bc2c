#pragma once
// The console's background work on maps, on a thread of its own ("map-job")
// so that the GUI thread never waits for it: reading a map file
// (slam::LoadMapFile, which composes a .cmap's grid), exporting the SLAM map
// (OnlineSlam::ExportMap blocks for the final optimisation), composing its
// grid, building the visual landmarks from the camera's keyframes at the
// exported nodes' poses, and writing the files (slam::SaveMapFiles, with
// STEM.landmarks beside them). One job at a time; the
// result comes back as finished() on the GUI thread. Whoever owns the
// runtime a job exports waits for the job (Wait) before destroying it.

#include <QObject>
#include <QString>
#include <memory>
#include <thread>

#include "engine/common/grid.h"
#include "engine/common/map_archive.h"
#include "engine/localization/landmark_keyframes.h"

namespace classmate::slam {
class OnlineSlam;
}

namespace classmate::gui {

struct MapJobRequest {
  /// Read this map file (.cmap or map_server .yaml); nothing else is done ...
  QString load_from;
  /// ... or export this runtime's map (mapping goes on meanwhile) ...
  slam::OnlineSlam* source = nullptr;
  /// ... or use this map (one loaded or exported before).
  std::shared_ptr<const MapArchive> archive;
  /// Save it as this .cmap (+ .yaml + .pgm beside it); empty: do not save.
  QString save_to;
  /// Compose its occupancy grid (at `resolution`), e.g. to localize on it.
  bool compose = false;
  double resolution = 0.05;
  /// The visual landmarks: the camera's keyframes of this map frame, placed
  /// at the exported or given archive's nodes, added to `base_landmarks`
  /// (those the map was opened with). Neither: the map has no landmarks,
  /// and saving removes a STEM.landmarks left from an earlier map.
  localization::FeatureKeyframes landmark_keyframes;
  std::shared_ptr<const localization::LandmarkMap> base_landmarks;
};

struct MapJobResult {
  std::shared_ptr<const MapArchive> archive;  ///< null for a map_server map read
  std::shared_ptr<const OccupancyGrid> grid;  ///< when composing was asked for, or a map read
  QString native, ros_yaml;                    ///< the files written, when saving
  QString error;                               ///< empty on success; names the file
  /// The map's visual landmarks (built, or read beside a map file); null: none.
  std::shared_ptr<const localization::LandmarkMap> landmarks;
  QString landmarks_file;   ///< written or read
  /// The landmark file beside a map read could not be used (the map is
  /// still read, and localized on without the camera); names the file.
  QString landmarks_error;
};

class MapJob : public QObject {
  Q_OBJECT
 public:
  explicit MapJob(QObject* parent = nullptr);
  ~MapJob() override;  ///< waits for a running job (its result is not delivered)

  /// Starts the job; false when one is running.
  bool Start(MapJobRequest request);
  /// A job started and its result was not delivered yet.
  bool running() const { return running_; }
  /// Blocks until the job's thread is done (its result is still delivered,
  /// later, by the event loop).
  void Wait();

 signals:
  /// GUI thread.
  void finished(const classmate::gui::MapJobResult& result);

 private:
  void Deliver(const MapJobResult& result);

  std::thread thread_;
  bool running_ = false;
};

}  // namespace classmate::gui

#include "gui/console_controller.h"

#include "engine/cloud/cloud_mapper.h"
#include "engine/perception/live_perception.h"
#include "engine/io/map_reader.h"
#include "engine/io/map_writer.h"
#include "engine/slam/map_files.h"
#include "engine/slam/online_slam.h"
#include "gui/map_job.h"
#include "gui/navigation_session.h"
#include "gui/site_document.h"

namespace classmate::gui {

// ConsoleController's map modes and map files (console_controller.h, "Maps"):
// each mode is a runtime from the MapSession's factory, switched to only once
// it runs; reading, exporting and saving maps are MapJobs off the GUI thread.

bool ConsoleController::mapBusy() const { return job_->running(); }

MapActivity ConsoleController::mapActivity() const { return mapBusy() ? job_purpose_ : MapActivity::kIdle; }

bool ConsoleController::RefuseWhileBusy() {
  if (!mapBusy()) return false;
  Fail(job_purpose_ == MapActivity::kOpening ? tr("A map is being opened; try again when it is done.")
                                             : tr("The map is being saved; try again when it is done."));
  return true;
}

bool ConsoleController::Apply(MapSession next, const std::vector<nav::MapEdit>* edits) {
  const std::vector<nav::MapEdit> painted = edits ? *edits : site_->site().edits;
  RuntimeFactory factory = next.Factory(config_, painted);
  if (link_) {
    const Rigid2 anchor = LatestPose();
    if (!SwapRuntime(factory, anchor)) return false;  // the previous mode and map stay
    anchor_ = anchor;
    // The 3D map stays in the same map frame (no longer hung on the old
    // graph's nodes); another map's frame starts it afresh.
    if (cloud_ && next.frame() == maps_.frame()) cloud_->Detach();
    if (cloud_ && next.frame() != maps_.frame()) cloud_->Reset();
    if (perception_ && next.frame() != maps_.frame()) perception_->Reset();
  }
  localization_edits_ = next.mode() == slam::SlamMode::kLocalization ? painted : std::vector<nav::MapEdit>();
  maps_ = std::move(next);
  maps_.RuntimeStarted();
  factory_ = std::move(factory);
  UpdateTripPolicy();
  if (link_) RuntimeSwapped();
  emit mapStateChanged();
  return true;
}

bool ConsoleController::NewMap() {
  if (RefuseWhileBusy()) return false;
  MapSession next;
  next.StartMapping();
  if (!Apply(std::move(next))) return false;
  site_->Clear();  // places and zones belong to the map they were drawn on
  return true;
}

void ConsoleController::UpdateTripPolicy() {
  if (!navigation_) return;
  const bool localization = maps_.mode() == slam::SlamMode::kLocalization;
  navigation_->SetTripsAllowed(!localization || maps_.navigation(),
                               tr("the console is in Localization mode, which only finds the robot's place: "
                                  "switch to Navigation to send it"));
  navigation_->SetNeedsLocalization(localization && maps_.navigation());
}

bool ConsoleController::CanSwitchToNavigation() const {
  if (maps_.mode() == slam::SlamMode::kLocalization) return !maps_.navigation() && !mapBusy();
  return CanSwitchTo(slam::SlamMode::kLocalization);
}

bool ConsoleController::SwitchToNavigation() {
  if (RefuseWhileBusy()) return false;
  if (maps_.navigation()) return true;
  if (maps_.mode() == slam::SlamMode::kLocalization) {  // the same localizer goes on
    maps_.SetNavigation(true);
    UpdateTripPolicy();
    emit mapStateChanged();
    return true;
  }
  if (!CanSwitchTo(slam::SlamMode::kLocalization)) {
    Fail(tr("Cannot switch to Navigation now: there is no map for it."));
    return false;
  }
  if (!SwitchMode(slam::SlamMode::kLocalization)) return false;
  // At once (no session, or a map opened), or after the export.
  if (mapBusy()) {
    job_navigation_ = true;
  } else {
    maps_.SetNavigation(true);
    UpdateTripPolicy();
    emit mapStateChanged();
  }
  return true;
}

bool ConsoleController::OpenMap(const QString& path, slam::SlamMode mode, bool navigate) {
  if (RefuseWhileBusy()) return false;
  if (mode == slam::SlamMode::kMapping) {
    Fail(tr("Open %1 to localize on it or to continue mapping it.").arg(path));
    return false;
  }
  // Read off the GUI thread (a .cmap's grid is composed as it is read);
  // OnMapRead switches to it.
  MapJobRequest request;
  request.load_from = path;
  job_purpose_ = MapActivity::kOpening;
  job_runtime_ = runtime_serial_;
  job_path_ = path;
  job_mode_ = mode;
  job_navigation_ = navigate && mode == slam::SlamMode::kLocalization;
  job_->Start(std::move(request));
  emit mapStateChanged();
  return true;
}

void ConsoleController::OnMapRead(const MapJobResult& result) {
  if (!result.error.isEmpty()) {  // io::MapFileError, io::MapFormatError: they name the file
    Fail(tr("Could not open the map: %1").arg(result.error));
    return;
  }
  if (job_mode_ == slam::SlamMode::kContinueMapping && !result.archive) {
    Fail(tr("%1 is a map_server map: it can be localized on, but continuing needs a Classmate map (.cmap).")
             .arg(job_path_));
    return;
  }
  // The places and zones beside it first: a bad file keeps the current map.
  nav::MapSidecar site;
  if (const QString error = SiteDocument::ReadFor(job_path_, &site); !error.isEmpty()) {
    Fail(tr("Could not open the map: its places and zones are unreadable: %1").arg(error));
    return;
  }
  slam::LoadedMap loaded;
  loaded.archive = result.archive;
  loaded.grid = result.grid;
  MapSession next = maps_;
  next.Open(loaded, job_path_, job_mode_, result.landmarks);
  next.SetNavigation(job_navigation_);
  if (!Apply(std::move(next), &site.edits)) return;
  // The file's landmarks stand for what the camera saw of this map: the
  // keyframes gathered before (the same map, opened again) would count twice.
  if (cloud_) cloud_->ClearLandmarkKeyframes();
  site_->Adopt(site);
  last_error_.clear();
  emit mapOpened(maps_.file());
  if (!result.landmarks_error.isEmpty())
    Fail(tr("The map was opened, but its camera landmarks are unusable (%1): the robot is localized by "
            "the laser alone.")
             .arg(result.landmarks_error));
}

void ConsoleController::ApplyEditsToLocalization() {
  if (maps_.mode() != slam::SlamMode::kLocalization || site_->site().edits == localization_edits_) return;
  if (mapBusy()) {  // a save or an open first; then again
    edits_timer_->start();
    return;
  }
  localization_edits_ = site_->site().edits;
  factory_ = maps_.Factory(config_, localization_edits_);
  ReplaceRuntime();  // from where the robot is, on the edited map
}

void ConsoleController::AddLandmarks(MapJobRequest* request) const {
  if (cloud_) request->landmark_keyframes = cloud_->LandmarkKeyframes();
  request->base_landmarks = maps_.openedLandmarks();
}

bool ConsoleController::CanSave() const {
  if (mapBusy()) return false;
  if (maps_.mode() != slam::SlamMode::kLocalization) return runtime_ != nullptr && maps_.hasNodes();
  return maps_.archive() != nullptr;
}

bool ConsoleController::SaveMap(const QString& path) {
  if (RefuseWhileBusy()) return false;
  const QString target = path.isEmpty() ? maps_.file() : path;
  if (target.isEmpty()) {
    Fail(tr("The map has no file yet: choose where to save it (Map ▸ Save map as…)."));
    return false;
  }
  MapJobRequest request;
  request.save_to = target;
  AddLandmarks(&request);
  if (maps_.mode() != slam::SlamMode::kLocalization) {
    request.source = dynamic_cast<slam::OnlineSlam*>(runtime_.get());
    if (!request.source) {
      Fail(tr("There is no map to save: no robot is being mapped."));
      return false;
    }
  } else if (!(request.archive = maps_.archive())) {
    Fail(tr("%1 is a map_server map, localized on and unchanged: there is nothing to save.").arg(maps_.name()));
    return false;
  }
  job_purpose_ = MapActivity::kSaving;
  job_runtime_ = runtime_serial_;
  job_nodes_ = latest_ ? latest_->stats.nodes : 0;
  job_->Start(std::move(request));
  emit mapSaveStarted(target);
  emit mapStateChanged();
  return true;
}

bool ConsoleController::CanSwitchTo(slam::SlamMode mode) const {
  if (mode == slam::SlamMode::kLocalization && maps_.navigation()) return !mapBusy();  // out of Navigation
  if (mapBusy() || mode == maps_.mode()) return false;
  switch (mode) {
    case slam::SlamMode::kMapping:
      return true;
    case slam::SlamMode::kLocalization:  // on the map being built, or the one opened
      return (runtime_ != nullptr && maps_.hasNodes()) || maps_.grid() != nullptr;
    case slam::SlamMode::kContinueMapping:
      return maps_.mode() == slam::SlamMode::kLocalization && maps_.archive() != nullptr;
  }
  return false;
}

bool ConsoleController::SwitchMode(slam::SlamMode mode) {
  if (RefuseWhileBusy()) return false;
  if (mode == slam::SlamMode::kLocalization && maps_.navigation()) {  // out of Navigation: the same localizer
    maps_.SetNavigation(false);
    UpdateTripPolicy();
    emit mapStateChanged();
    return true;
  }
  if (mode == maps_.mode()) return true;
  if (!CanSwitchTo(mode)) {
    Fail(tr("Cannot switch to %1 now: there is no map for it.").arg(QString::fromLatin1(slam::ModeName(mode))));
    return false;
  }
  if (mode == slam::SlamMode::kMapping) return NewMap();
  MapSession next = maps_;
  if (mode == slam::SlamMode::kContinueMapping) {
    next.ContinueOnMap();
    return Apply(std::move(next));
  }
  // Localization on what is being mapped: export it first, off the GUI thread.
  if (auto* slam = dynamic_cast<slam::OnlineSlam*>(runtime_.get()); slam && maps_.hasNodes()) {
    MapJobRequest request;
    request.source = slam;
    request.compose = true;
    AddLandmarks(&request);
    request.resolution = config_.map_resolution;
    job_purpose_ = MapActivity::kExporting;
    job_navigation_ = false;  // SwitchToNavigation sets it after this
    job_runtime_ = runtime_serial_;
    job_nodes_ = latest_ ? latest_->stats.nodes : 0;
    job_->Start(std::move(request));
    emit mapStateChanged();
    return true;
  }
  next.LocalizeOnExported(maps_.archive(), maps_.grid(), maps_.landmarks());
  return Apply(std::move(next));
}

void ConsoleController::OnMapJobFinished(const MapJobResult& result) {
  const bool same_runtime = job_runtime_ == runtime_serial_;
  switch (job_purpose_) {
    case MapActivity::kOpening:
      OnMapRead(result);
      break;
    case MapActivity::kSaving:
      if (!result.error.isEmpty()) {
        Fail(tr("Could not save the map: %1").arg(result.error));
        break;
      }
      if (same_runtime) maps_.Saved(result.native, job_nodes_);
      // The places and zones beside the map, with Nav2's masks on its grid.
      if (const QString error = site_->Save(result.native, latest_ && latest_->map ? latest_->map.get()
                                                                                    : maps_.grid().get());
          !error.isEmpty()) {
        Fail(tr("The map was saved, but not its places and zones: %1").arg(error));
        break;
      }
      // For ROS users the map_server map carries the edits painted in (the
      // .cmap keeps SLAM's own map; the sidecar's strokes apply on opening).
      if (!site_->site().edits.empty() && !result.ros_yaml.isEmpty()) {
        try {
          OccupancyGrid ros = io::ReadRosMap(result.ros_yaml.toStdString());
          nav::ApplyEdits(site_->site().edits, &ros);
          io::WriteRosMap(result.ros_yaml.toStdString(), ros);
        } catch (const std::exception& e) {
          Fail(tr("The map was saved, but its map_server copy lacks the map edits: %1").arg(e.what()));
          break;
        }
      }
      emit mapSaved(result.native, result.ros_yaml);
      break;
    case MapActivity::kExporting:
      if (!result.error.isEmpty()) {
        Fail(tr("Could not localize on the current map: %1").arg(result.error));
      } else if (same_runtime) {
        MapSession next = maps_;
        next.LocalizeOnExported(result.archive, result.grid, result.landmarks);
        next.SetNavigation(job_navigation_);
        Apply(std::move(next));
      }
      break;
    case MapActivity::kIdle:
      break;
  }
  emit mapStateChanged();
}

}  // namespace classmate::gui

#include "gui/snapshot_bridge.h"

namespace classmate::gui {

void RegisterSnapshotMetaType() {
  static const bool done = [] {
    qRegisterMetaType<std::shared_ptr<const classmate::slam::SlamSnapshot>>();
    return true;
  }();
  (void)done;
}

SnapshotBridge::SnapshotBridge(QObject* parent) : QObject(parent) {
  RegisterSnapshotMetaType();
  // Queued even when emitted on the GUI thread (a test's Flush()), so the
  // receivers never run inside the engine's call.
  connect(this, &SnapshotBridge::published, this, &SnapshotBridge::snapshotArrived,
          Qt::QueuedConnection);
}

slam::SnapshotCallback SnapshotBridge::callback() {
  return [this](const std::shared_ptr<const slam::SlamSnapshot>& snapshot) { emit published(snapshot); };
}

}  // namespace classmate::gui

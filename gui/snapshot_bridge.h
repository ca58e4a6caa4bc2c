#pragma once
// The one bridge from the SLAM engine to the GUI thread (RTAB-Map's pattern).
// callback() is what the engine runtime is constructed with: called on the
// engine's own thread, it only emits a signal carrying the immutable
// snapshot, which Qt queues to this object on the GUI thread; there it is
// re-emitted as snapshotArrived(). One bridge serves one runtime: destroying
// the bridge after its runtime drops the snapshots still queued, so an old
// runtime's results never reach the views.

#include <QObject>
#include <memory>

#include "engine/slam/slam_runtime.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::gui {

class SnapshotBridge : public QObject {
  Q_OBJECT
 public:
  /// Lives on (and must be created on) the GUI thread.
  explicit SnapshotBridge(QObject* parent = nullptr);

  /// For the runtime's constructor. The bridge must outlive the runtime.
  slam::SnapshotCallback callback();

 signals:
  /// GUI thread: a snapshot arrived (every one; receivers keep the newest).
  void snapshotArrived(std::shared_ptr<const classmate::slam::SlamSnapshot> snapshot);
  /// Engine thread: emitted by callback(); queued to this object.
  void published(std::shared_ptr<const classmate::slam::SlamSnapshot> snapshot);
};

/// Registers the snapshot pointer with Qt's meta-type system (idempotent).
void RegisterSnapshotMetaType();

}  // namespace classmate::gui

Q_DECLARE_METATYPE(std::shared_ptr<const classmate::slam::SlamSnapshot>)

#pragma once
// The GUI thread's end of the bridge: keeps only the newest SLAM snapshot and
// the newest camera frame, and hands them on at most `max_hz` times a second
// (15 by default), so a fast stream cannot starve the GUI thread and nothing
// piles up. A value offered after a quiet spell goes out at once; one offered
// sooner waits for the rest of the period, and is replaced by a newer one
// meanwhile.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>
#include <cstdint>
#include <memory>

#include "engine/common/sensor_data.h"
#include "engine/slam/slam_snapshot.h"

namespace classmate::gui {

class RedrawThrottle : public QObject {
  Q_OBJECT
 public:
  explicit RedrawThrottle(double max_hz = 15.0, QObject* parent = nullptr);

  void OfferSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot);
  void OfferFrame(std::shared_ptr<const RgbdFrame> frame);
  /// Forgets what is waiting (a new session starts).
  void Clear();

  /// Snapshots offered, and of those replaced by a newer one before going out.
  std::uint64_t offered() const { return offered_; }
  std::uint64_t replaced() const { return replaced_; }

 signals:
  void snapshotDue(std::shared_ptr<const classmate::slam::SlamSnapshot> snapshot);
  void frameDue(std::shared_ptr<const classmate::RgbdFrame> frame);

 private:
  void Schedule();
  void Release();

  int period_ms_;
  QTimer timer_;
  QElapsedTimer since_release_;
  std::shared_ptr<const slam::SlamSnapshot> snapshot_;  // waiting, newest only
  std::shared_ptr<const RgbdFrame> frame_;             // waiting, newest only
  std::uint64_t offered_ = 0, replaced_ = 0;
};

}  // namespace classmate::gui

#include "gui/redraw_throttle.h"

#include <algorithm>
#include <cmath>

namespace classmate::gui {

RedrawThrottle::RedrawThrottle(double max_hz, QObject* parent)
    : QObject(parent), period_ms_(static_cast<int>(std::ceil(1000.0 / std::max(0.1, max_hz)))) {
  timer_.setSingleShot(true);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &RedrawThrottle::Release);
}

void RedrawThrottle::OfferSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot) {
  ++offered_;
  if (snapshot_) ++replaced_;
  snapshot_ = std::move(snapshot);
  Schedule();
}

void RedrawThrottle::OfferFrame(std::shared_ptr<const RgbdFrame> frame) {
  frame_ = std::move(frame);
  Schedule();
}

void RedrawThrottle::Clear() {
  timer_.stop();
  snapshot_.reset();
  frame_.reset();
}

void RedrawThrottle::Schedule() {
  if (timer_.isActive()) return;  // the waiting value goes out with the next release
  const qint64 since = since_release_.isValid() ? since_release_.elapsed() : period_ms_;
  timer_.start(static_cast<int>(std::max<qint64>(0, period_ms_ - since)));
}

void RedrawThrottle::Release() {
  since_release_.start();
  // Moved out first: a receiver may offer again (or clear) while we emit.
  if (auto snapshot = std::move(snapshot_)) emit snapshotDue(std::move(snapshot));
  if (auto frame = std::move(frame_)) emit frameDue(std::move(frame));
}

}  // namespace classmate::gui

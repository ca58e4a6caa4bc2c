#pragma once
// What a user feels of the console while it works (issue 12's
// responsiveness benchmark), measured from inside the GUI thread:
//   - frame time: how long each render of the 2D and 3D views takes (the
//     VTK render window's StartEvent to EndEvent), and how late a 10 ms
//     heartbeat timer fires (the longest the event loop was blocked: cloud
//     uploads, map uploads, everything on the GUI thread);
//   - input latency: a mouse-wheel event posted to the 2D map every
//     `input_period_ms` (zooming in, then out), from the moment it is
//     posted to the end of the first render of that view after the view
//     received it.
// Start() begins, Stop() ends; Report() is the figures as JSON.

#include <QElapsedTimer>
#include <QJsonObject>
#include <QObject>
#include <QTimer>
#include <memory>
#include <vector>

class QVTKOpenGLNativeWidget;

namespace classmate::gui {

class ResponsivenessProbe : public QObject {
  Q_OBJECT
 public:
  /// Every view's renders are timed; the first (the 2D map) receives the
  /// wheel events (none with `input_period_ms` 0). The views must outlive the probe.
  explicit ResponsivenessProbe(std::vector<QVTKOpenGLNativeWidget*> views,
                               int input_period_ms = 250, QObject* parent = nullptr);
  ~ResponsivenessProbe() override;

  void Start();
  void Stop();
  /// {"frame_ms": {p50, p95, max, n}, "render_ms_by_view": [...], "event_loop_late_ms": {...},
  ///  "input_latency_ms": {...}, "inputs_lost": n}
  QJsonObject Report() const;

  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void PostInput();
  void OnRenderStart(int view);
  void OnRenderEnd(int view);

  QVTKOpenGLNativeWidget* input_view_;
  std::vector<QVTKOpenGLNativeWidget*> views_;
  int input_period_ms_;
  QTimer heartbeat_, input_timer_;
  QElapsedTimer clock_;
  bool running_ = false;
  qint64 last_beat_ns_ = 0;
  std::vector<qint64> render_start_ns_;
  std::vector<std::vector<double>> render_ms_;  // per view
  std::vector<double> late_ms_;
  std::vector<double> input_ms_;
  qint64 posted_ns_ = -1;     // the wheel event waiting to be delivered
  qint64 delivered_ns_ = -1;  // delivered, waiting for the view's render
  qint64 pending_posted_ns_ = -1;
  int inputs_posted_ = 0;
  int wheel_sign_ = 1;
  struct Observers;
  std::unique_ptr<Observers> observers_;
};

}  // namespace classmate::gui

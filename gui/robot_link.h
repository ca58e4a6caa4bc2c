#pragma once
// The bridge between the robot link and the rest of the console (RTAB-Map's
// pattern): the client's io thread turns each message into an immutable value.
// Odometry and scans go first, on that thread, to the sensor sink (the SLAM
// runtime), so a busy GUI thread cannot delay the engine; then every value is
// emitted as a signal, which Qt queues to receivers on the GUI thread. RGB-D
// images are decoded on a thread of their own, newest frame first (a frame
// still waiting when a newer one arrives is skipped), so a camera stream
// cannot delay odometry and scans. Commands go the other way through
// client(), which is thread-safe.

#include <QObject>
#include <QString>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"
#include "gui/sensor_sink.h"
#include "net/client.h"

namespace classmate::gui {

/// One scan with the LiDAR's mounting on the base.
struct LiveScan {
  LaserScan scan;
  Rigid2 base_from_laser;
};

/// What the status bar and the safety buttons show.
struct LiveStatus {
  QString mode;  ///< "idle", "driving", "protective stop", "e-stop", "replay"
  bool estop_latched = false;
  QString estop_reason;
  double linear_velocity = 0.0;
  double angular_velocity = 0.0;
  float battery_fraction = 1.0f;
  bool lease_held_by_me = false;
  bool lease_held = false;
  /// Why the robot stands though asked to drive, from the robot's own
  /// report (docs/protocol.md §7): empty when it is not stopped by its
  /// safety layer, or the robot does not say.
  QString stop_reason;
};

class RobotLink : public QObject {
  Q_OBJECT
 public:
  explicit RobotLink(net::ClientConfig config, QObject* parent = nullptr);
  ~RobotLink() override;  ///< stops the client first, so no signal outlives the link

  void Start();
  /// Stops the client and the image decoder. Idempotent.
  void Stop();
  /// The sink the io thread feeds odometry and scans to, before the signals
  /// (null: none). Thread-safe: when it returns, the previous sink is no
  /// longer called and may be destroyed.
  void SetSensorSink(SensorSink* sink);
  /// RGB-D frames skipped because a newer one arrived before they were decoded.
  std::uint64_t skipped_frames() const;
  /// Thread-safe commands (velocity, e-stop, lease) and link statistics.
  net::RobotClient& client() { return client_; }
  QString endpoint() const { return endpoint_; }

 signals:
  void odometryReceived(classmate::OdometryReading odometry);
  void scanReceived(std::shared_ptr<const classmate::gui::LiveScan> scan);
  void rgbdReceived(std::shared_ptr<const classmate::RgbdFrame> frame);
  void statusReceived(classmate::gui::LiveStatus status);
  void eventReceived(QString severity, QString code, QString text);
  void linkStateChanged(QString state, QString reason);

 private:
  void OnMessage(const v1::RobotMessage& message);
  void DecodeFrames();

  net::RobotClient client_;
  QString endpoint_;

  std::mutex sink_mutex_;         // held while the io thread calls the sink
  SensorSink* sink_ = nullptr;    // guarded by sink_mutex_

  mutable std::mutex decode_mutex_;
  std::condition_variable decode_wake_;
  std::optional<v1::RgbdFrame> pending_frame_;  // guarded by decode_mutex_
  bool decoder_stop_ = false;                   // guarded by decode_mutex_
  std::uint64_t skipped_frames_ = 0;            // guarded by decode_mutex_
  std::thread decoder_;
};

}  // namespace classmate::gui

Q_DECLARE_METATYPE(classmate::OdometryReading)
Q_DECLARE_METATYPE(std::shared_ptr<const classmate::gui::LiveScan>)
Q_DECLARE_METATYPE(std::shared_ptr<const classmate::RgbdFrame>)
Q_DECLARE_METATYPE(classmate::gui::LiveStatus)

#include "gui/robot_link.h"

#include <algorithm>

#include "net/convert.h"

namespace classmate::gui {

namespace {

QString ModeName(v1::RobotMode mode) {
  switch (mode) {
    case v1::MODE_IDLE: return QObject::tr("idle");
    case v1::MODE_DRIVING: return QObject::tr("driving");
    case v1::MODE_PROTECTIVE_STOP: return QObject::tr("protective stop");
    case v1::MODE_ESTOP: return QObject::tr("e-stop");
    case v1::MODE_REPLAY: return QObject::tr("replay");
    default: return QObject::tr("unknown");
  }
}

// The safety layer's reason, in the robot's own numbers (§7, §8).
QString StopReason(const v1::RobotStatus& s) {
  if (s.stop_cause() == v1::STOP_CAUSE_WATCHDOG) return QObject::tr("no command in time (watchdog)");
  if (s.stop_cause() != v1::STOP_CAUSE_PROTECTIVE) return {};
  const bool behind = s.target_linear_velocity() < 0.0 || s.commanded_linear_velocity() < 0.0;
  const double free = behind ? s.free_distance_behind() : s.free_distance_ahead();
  return (behind ? QObject::tr("obstacle %1 m behind, %2 m needed") : QObject::tr("obstacle %1 m ahead, %2 m needed"))
      .arg(std::max(free, 0.0), 0, 'f', 2)
      .arg(s.stopping_distance(), 0, 'f', 2);
}

void RegisterMetaTypes() {
  static const bool done = [] {
    qRegisterMetaType<classmate::OdometryReading>();
    qRegisterMetaType<std::shared_ptr<const classmate::gui::LiveScan>>();
    qRegisterMetaType<std::shared_ptr<const classmate::RgbdFrame>>();
    qRegisterMetaType<classmate::gui::LiveStatus>();
    return true;
  }();
  (void)done;
}

}  // namespace

RobotLink::RobotLink(net::ClientConfig config, QObject* parent)
    : QObject(parent),
      client_(config),
      endpoint_(QString::fromStdString(config.host) + ":" + QString::number(config.port)) {
  RegisterMetaTypes();
  // Both handlers run on the client's io thread; emitting from there queues
  // the signal to receivers on the GUI thread.
  client_.SetMessageHandler([this](const v1::RobotMessage& m) { OnMessage(m); });
  client_.SetStateHandler([this](net::LinkState state, const std::string& reason) {
    emit linkStateChanged(QString::fromLatin1(net::ToString(state)), QString::fromStdString(reason));
  });
}

RobotLink::~RobotLink() { Stop(); }

void RobotLink::Start() {
  {
    std::lock_guard<std::mutex> lock(decode_mutex_);
    decoder_stop_ = false;
  }
  if (!decoder_.joinable()) decoder_ = std::thread([this] { DecodeFrames(); });
  client_.Start();
}

void RobotLink::Stop() {
  client_.Stop();  // no more messages after this
  {
    std::lock_guard<std::mutex> lock(decode_mutex_);
    decoder_stop_ = true;
  }
  decode_wake_.notify_all();
  if (decoder_.joinable()) decoder_.join();
}

void RobotLink::SetSensorSink(SensorSink* sink) {
  std::lock_guard<std::mutex> lock(sink_mutex_);
  sink_ = sink;
}

std::uint64_t RobotLink::skipped_frames() const {
  std::lock_guard<std::mutex> lock(decode_mutex_);
  return skipped_frames_;
}

void RobotLink::DecodeFrames() {
  for (;;) {
    v1::RgbdFrame message;
    {
      std::unique_lock<std::mutex> lock(decode_mutex_);
      decode_wake_.wait(lock, [this] { return decoder_stop_ || pending_frame_.has_value(); });
      if (decoder_stop_) return;
      message = std::move(*pending_frame_);
      pending_frame_.reset();
    }
    auto frame = net::DecodeRgbd(message);  // corrupt images: nullopt, skipped
    if (!frame) continue;
    auto shared = std::make_shared<const RgbdFrame>(std::move(*frame));
    {
      std::lock_guard<std::mutex> lock(sink_mutex_);
      if (sink_) sink_->AddDepth(shared, net::FromProto(message.laser_from_camera()));
    }
    emit rgbdReceived(std::move(shared));
  }
}

void RobotLink::OnMessage(const v1::RobotMessage& m) {
  using M = v1::RobotMessage;
  switch (m.msg_case()) {
    case M::kOdometry: {
      const OdometryReading odometry = net::FromProto(m.odometry());
      {
        std::lock_guard<std::mutex> lock(sink_mutex_);
        if (sink_) sink_->AddOdometry(odometry);
      }
      emit odometryReceived(odometry);
      break;
    }
    case M::kScan: {
      auto scan = net::FromProto(m.scan());
      if (!scan) break;  // inconsistent message: the client counts it, we skip it
      auto live = std::make_shared<LiveScan>();
      live->scan = std::move(*scan);
      live->base_from_laser = net::FromProto(m.scan().base_from_laser());
      {
        std::lock_guard<std::mutex> lock(sink_mutex_);
        if (sink_) sink_->AddScan(live->scan, live->base_from_laser);
      }
      emit scanReceived(std::move(live));
      break;
    }
    case M::kRgbd: {
      {
        std::lock_guard<std::mutex> lock(decode_mutex_);
        if (pending_frame_) ++skipped_frames_;
        pending_frame_ = m.rgbd();
      }
      decode_wake_.notify_one();
      break;
    }
    case M::kStatus: {
      const auto& s = m.status();
      LiveStatus status;
      status.mode = ModeName(s.mode());
      status.estop_latched = s.estop_latched();
      status.estop_reason = QString::fromStdString(s.estop_reason());
      status.linear_velocity = s.measured_linear_velocity();
      status.angular_velocity = s.measured_angular_velocity();
      status.battery_fraction = s.battery_fraction();
      status.lease_held_by_me = s.lease_held_by_you();
      status.lease_held = s.lease_held();
      status.stop_reason = StopReason(s);
      emit statusReceived(status);
      break;
    }
    case M::kEvent: {
      static const char* kSeverity[] = {"info", "warning", "critical"};
      const int sev = m.event().severity();
      emit eventReceived(QString::fromLatin1(kSeverity[sev >= 0 && sev <= 2 ? sev : 0]),
                         QString::fromStdString(m.event().code()),
                         QString::fromStdString(m.event().text()));
      break;
    }
    case M::kError:
      emit eventReceived(QStringLiteral("warning"), QStringLiteral("refused"),
                         QString::fromStdString(m.error().message()));
      break;
    default:
      break;
  }
}

}  // namespace classmate::gui

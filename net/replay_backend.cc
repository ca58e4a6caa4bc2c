#include "net/replay_backend.h"

#include <sstream>

#include "net/convert.h"

namespace classmate::net {

ReplayBackend::ReplayBackend(const std::string& path, double speed, std::size_t burst_bytes)
    : path_(path), error_(CheckRecording(path)), reader_(path), speed_(speed), burst_bytes_(burst_bytes) {
  if (error_.empty()) Fetch();
  finished_ = !next_;
}

std::string ReplayBackend::Describe() const {
  std::ostringstream s;
  s << "replay of " << path_ << " at ";
  if (speed_ > 0) {
    s << speed_ << "x the recorded pace";
  } else {
    s << "full speed";
  }
  return s.str();
}

void ReplayBackend::Fetch() { next_ = reader_.Next(); }

void ReplayBackend::Advance(double dt, const Twist& /*wheels: a replay cannot move*/,
                            BackendOutput* out) {
  if (finished_) return;
  clock_ += dt * speed_;
  std::size_t bytes = 0;
  while (next_ && (speed_ <= 0.0 ? bytes < burst_bytes_ : next_->time_ns * 1e-9 <= clock_)) {
    v1::RobotMessage m;
    bytes += next_->payload.size();
    if (!m.ParseFromString(next_->payload)) {
      ++skipped_;
    } else {
      switch (m.msg_case()) {
        case v1::RobotMessage::kOdometry:
          out->odometry.push_back(FromProto(m.odometry()));
          ++served_;
          break;
        case v1::RobotMessage::kScan:
          if (auto scan = FromProto(m.scan())) {
            out->scans.push_back({std::move(*scan), FromProto(m.scan().base_from_laser())});
            ++served_;
          } else {
            ++skipped_;  // inconsistent scan in the file
          }
          break;
        case v1::RobotMessage::kRgbd:
          out->encoded_frames.push_back(EncodedFromProto(m.rgbd()));
          ++served_;
          break;
        case v1::RobotMessage::kEvent:
          out->events.push_back(FromProto(m.event()));
          ++served_;
          break;
        case v1::RobotMessage::kStatus:
          // The daemon reports its own status; keep what was measured.
          state_.battery_fraction = m.status().battery_fraction();
          state_.linear_velocity = m.status().measured_linear_velocity();
          state_.angular_velocity = m.status().measured_angular_velocity();
          break;
        default:  // session-specific replies (acks, errors, lease) are not replayed
          ++skipped_;
      }
    }
    Fetch();
  }
  if (!next_) {
    finished_ = true;
    // Damaged after CheckRecording() passed (the file changed meanwhile): say so.
    if (!reader_.error().empty()) {
      error_ = reader_.error();
      RobotEvent damaged;
      damaged.stamp = clock_;
      damaged.severity = EventSeverity::kWarning;
      damaged.code = "replay_damaged";
      damaged.text = error_;
      out->events.push_back(std::move(damaged));
    }
  }
}

}  // namespace classmate::net

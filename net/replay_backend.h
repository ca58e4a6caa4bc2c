#pragma once
// Serves a recording (recording.h) as a robot: sensor messages come out at the
// recorded pace, or `speed` times faster. The replayed robot cannot move.
// Recorded camera frames are served as recorded (already compressed).

#include <memory>
#include <optional>
#include <string>

#include "net/recording.h"
#include "net/robot_backend.h"

namespace classmate::net {

class ReplayBackend : public RobotBackend {
 public:
  /// `speed` 1 = recorded pace, 4 = four times faster, 0 = as fast as the
  /// daemon's loop takes them (at most `burst_bytes` per Advance()).
  ReplayBackend(const std::string& path, double speed, std::size_t burst_bytes = 2 * 1024 * 1024);

  /// Empty if the recording opened and is whole (CheckRecording); otherwise why not.
  const std::string& error() const { return error_; }

  std::string Describe() const override;
  bool CanMove() const override { return false; }
  void Advance(double dt, const Twist& wheels, BackendOutput* out) override;
  BackendState State() const override { return state_; }
  bool Finished() const override { return finished_; }

  std::size_t served() const { return served_; }
  std::size_t skipped() const { return skipped_; }

 private:
  void Fetch();

  std::string path_;
  std::string error_;
  RecordingReader reader_;
  double speed_;
  std::size_t burst_bytes_;
  double clock_ = 0.0;  // s of recording time served so far
  std::optional<RecordedMessage> next_;
  BackendState state_;
  bool finished_ = false;
  std::size_t served_ = 0, skipped_ = 0;
};

}  // namespace classmate::net

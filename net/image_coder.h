#pragma once
// The daemon's image thread: takes the backend's camera frames (CameraSink),
// compresses them (JPEG + 16-bit PNG, net/convert.h) and hands each to
// `deliver`, so that neither coding nor a slow frame delays the control loop.
// Newest first: a frame still waiting when a newer one comes is skipped.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "net/robot_backend.h"

namespace classmate::net {

class ImageCoder : public CameraSink {
 public:
  using Encoder = std::function<std::optional<EncodedCameraReading>(const CameraReading&)>;
  using Deliver = std::function<void(EncodedCameraReading)>;

  /// Starts the thread; `deliver` is called on it, once per coded frame.
  ImageCoder(Encoder encoder, Deliver deliver);
  ~ImageCoder() override;  ///< Stop()
  ImageCoder(const ImageCoder&) = delete;
  ImageCoder& operator=(const ImageCoder&) = delete;

  /// Joins the thread; afterwards frames are dropped and `deliver` is not called.
  void Stop();
  void SetWanted(bool wanted) { wanted_ = wanted; }
  bool Wanted() const override { return wanted_; }
  void OnFrame(CameraReading frame) override;

  struct Counts {
    std::uint64_t coded = 0;
    std::uint64_t skipped = 0;  ///< replaced by a newer frame before coding
    std::uint64_t failed = 0;   ///< buffers not matching the intrinsics, or the codec failed
  };
  Counts counts() const;

 private:
  void Run();

  Encoder encoder_;
  Deliver deliver_;
  std::atomic<bool> wanted_{false};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<CameraReading> pending_;  // guarded by mutex_
  bool stop_ = false;                     // guarded by mutex_
  Counts counts_;                         // guarded by mutex_
  std::thread thread_;
};

}  // namespace classmate::net

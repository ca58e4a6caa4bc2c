#include "net/image_coder.h"

#include <utility>

#include "engine/common/thread_util.h"

namespace classmate::net {

ImageCoder::ImageCoder(Encoder encoder, Deliver deliver)
    : encoder_(std::move(encoder)), deliver_(std::move(deliver)), thread_([this] { Run(); }) {}

ImageCoder::~ImageCoder() { Stop(); }

void ImageCoder::Stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void ImageCoder::OnFrame(CameraReading frame) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    if (pending_) ++counts_.skipped;
    pending_ = std::move(frame);
  }
  wake_.notify_one();
}

ImageCoder::Counts ImageCoder::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_;
}

void ImageCoder::Run() {
  NameCurrentThread("robot-images");
  // Images are best effort: the control and io threads go first.
  LowerCurrentThreadPriority(5);
  for (;;) {
    CameraReading frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
      if (stop_) return;
      frame = std::move(*pending_);
      pending_.reset();
    }
    std::optional<EncodedCameraReading> coded = encoder_(frame);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stop_) return;
      ++(coded ? counts_.coded : counts_.failed);
    }
    if (coded) deliver_(std::move(*coded));
  }
}

}  // namespace classmate::net

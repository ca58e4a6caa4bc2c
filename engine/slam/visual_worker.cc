#include "engine/slam/visual_worker.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "engine/common/thread_util.h"

namespace classmate::slam {

VisualWorker::VisualWorker(const rgbd::VisualLinkConfig& config, PoseAt local_pose_at, LinkSink on_link,
                           bool lower_priority, int max_pending)
    : local_pose_at_(std::move(local_pose_at)),
      on_link_(std::move(on_link)),
      max_pending_(std::max(1, max_pending)),
      linker_(config) {
  thread_ = std::thread([this, lower_priority] { Run(lower_priority); });
}

VisualWorker::~VisualWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  idle_.notify_all();
  thread_.join();
}

void VisualWorker::AddFrame(std::shared_ptr<const RgbdFrame> frame, const Eigen::Isometry3d& base_from_camera) {
  if (!frame) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++stats_.frames;
    if (static_cast<int>(queue_.size()) >= max_pending_) {
      queue_.pop_front();
      ++stats_.dropped;
    }
    queue_.push_back({std::move(frame), base_from_camera});
  }
  wake_.notify_one();
}

void VisualWorker::ScanProcessed(double stamp) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    processed_until_ = std::max(processed_until_, stamp);
  }
  wake_.notify_one();
}

bool VisualWorker::Ready() const { return !queue_.empty() && queue_.front().frame->stamp <= processed_until_; }

void VisualWorker::Drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_.notify_one();
  idle_.wait(lock, [this] { return stop_ || (!busy_ && !Ready()); });
}

bool VisualWorker::WaitForRoom(std::chrono::milliseconds limit) {
  Drain();
  std::unique_lock<std::mutex> lock(mutex_);
  // The worker notifies idle_ each time it takes a frame; ScanProcessed wakes it.
  return idle_.wait_for(lock, limit, [this] { return stop_ || static_cast<int>(queue_.size()) < max_pending_; });
}

VisualWorkerStats VisualWorker::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void VisualWorker::Run(bool lower_priority) {
  NameCurrentThread("slam-visual");
  if (lower_priority) LowerCurrentThreadPriority(10);
  for (;;) {
    Waiting item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      idle_.notify_all();  // Drain(): nothing ready, nothing in hand
      wake_.wait(lock, [this] { return stop_ || Ready(); });
      if (stop_) return;
      item = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
    }
    std::optional<rgbd::VisualLink> link;
    bool malformed = false;
    if (const std::optional<Rigid2> estimate = local_pose_at_(item.frame->stamp)) {
      try {
        link = linker_.Add(*item.frame, item.base_from_camera, *estimate);
      } catch (const std::invalid_argument&) {  // a corrupt frame: the next ones still count
        malformed = true;
      }
    }
    if (link) on_link_(*link);
    std::lock_guard<std::mutex> lock(mutex_);
    if (malformed) ++stats_.malformed;
    stats_.linker = linker_.stats();
    busy_ = false;
  }
}

}  // namespace classmate::slam

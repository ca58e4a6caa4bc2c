#include "engine/perception/live_perception.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <optional>

#include "engine/common/thread_util.h"
#include "engine/slam/odometry_model.h"

namespace classmate::perception {

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

int PersonClassIndex(const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string n = Lower(names[i]);
    if (n == "child" || n == "person" || n == "kid" || n == "pedestrian")
      return static_cast<int>(i);
  }
  return -1;
}

std::string PerceptionSnapshot::ClassName(const Obstacle& o) const {
  if (!class_names || o.cls < 0 || o.cls >= static_cast<int>(class_names->size())) return {};
  return (*class_names)[static_cast<std::size_t>(o.cls)];
}

struct LivePerception::State {
  State(const PipelineConfig& config, std::unique_ptr<YoloDetector> detector)
      : pipeline(config, std::move(detector)) {}
  PerceptionPipeline pipeline;
  slam::OdometryBuffer odometry;  // guarded by the owner's mutex_
  Rigid2 base_from_laser;         // the newest scan's mount
  bool have_mount = false;        // a scan came: the camera's place on the base is known
  double last_perceived = -1e9;
  std::uint64_t frames_perceived = 0, frames_unplaced = 0, frames_too_soon = 0, mapped_dropped = 0;
};

LivePerception::LivePerception(PerceptionCallback on_result, LivePerceptionOptions options)
    : on_result_(std::move(on_result)), options_(std::move(options)) {
  std::unique_ptr<YoloDetector> detector;
  if (!options_.detector.model_path.empty()) {
    try {
      detector = std::make_unique<YoloDetector>(options_.detector);
      class_names_ = std::make_shared<const std::vector<std::string>>(detector->names());
      person_class_ = PersonClassIndex(detector->names());
    } catch (const std::exception& e) {  // DetectorError, or OpenCV's own
      detector_error_ = e.what();
    }
  }
  state_ = std::make_unique<State>(options_.pipeline, std::move(detector));
  thread_ = std::thread([this] {
    NameCurrentThread("perception");
    LowerCurrentThreadPriority(5);  // the sensor path, SLAM's local thread and the GUI come first
    Run();
  });
}

LivePerception::~LivePerception() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  flushed_.notify_all();
  thread_.join();
}

bool LivePerception::has_detector() const { return state_->pipeline.has_detector(); }

void LivePerception::AddOdometry(const OdometryReading& reading) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_->odometry.Add(reading);
}

void LivePerception::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  Item item;
  item.kind = Item::kScan;
  item.scan = scan;
  item.base_from_laser = base_from_laser;
  Push(std::move(item));
}

void LivePerception::AddFrame(std::shared_ptr<const RgbdFrame> frame,
                              const Eigen::Isometry3d& laser_from_camera) {
  if (!frame) return;
  Item item;
  item.kind = Item::kFrame;
  item.frame = std::move(frame);
  item.laser_from_camera = laser_from_camera;
  Push(std::move(item));
}

void LivePerception::OnSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (snapshot && snapshot->map) map_ = snapshot->map;  // most snapshots carry none
  snapshot_ = std::move(snapshot);
}

void LivePerception::Reset() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot_.reset();  // the old map frame's
    map_.reset();
  }
  Item item;
  item.kind = Item::kReset;
  Push(std::move(item));
}

void LivePerception::Flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t id = ++flush_requested_;
  Item item;
  item.kind = Item::kFlush;
  item.flush_id = id;
  queue_.push_back(std::move(item));
  wake_.notify_one();
  flushed_.wait(lock, [&] { return flush_done_ >= id || stop_; });
}

std::shared_ptr<const PerceptionSnapshot> LivePerception::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

void LivePerception::Push(Item item) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stop_) return;
    if (item.kind == Item::kFrame && frame_waiting_) {
      // The waiting frame makes room for the newest.
      auto waiting = std::find_if(queue_.begin(), queue_.end(),
                                  [](const Item& i) { return i.kind == Item::kFrame; });
      if (waiting != queue_.end()) {
        *waiting = std::move(item);
        ++frames_skipped_;
        return;
      }
    }
    if (item.kind == Item::kFrame) frame_waiting_ = true;
    if (item.kind == Item::kScan && queue_.size() > 100)
      queue_.pop_front();  // a stalled thread keeps the newest
    queue_.push_back(std::move(item));
  }
  wake_.notify_one();
}

void LivePerception::Run() {
  for (;;) {
    Item item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      item = std::move(queue_.front());
      queue_.pop_front();
      if (item.kind == Item::kFrame) frame_waiting_ = false;
    }
    Process(item);
    if (item.kind == Item::kFlush) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        flush_done_ = std::max(flush_done_, item.flush_id);
      }
      flushed_.notify_all();
    }
  }
}

void LivePerception::Process(const Item& item) {
  State& st = *state_;
  std::shared_ptr<const slam::SlamSnapshot> snap;
  std::optional<Rigid2> odom_from_base;
  std::shared_ptr<const OccupancyGrid> map;
  const double stamp = item.kind == Item::kScan ? item.scan.stamp
                       : item.frame             ? item.frame->stamp
                                                : 0.0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snap = snapshot_;
    map = map_;
    if (item.kind == Item::kScan || item.kind == Item::kFrame)
      odom_from_base = st.odometry.PoseAt(stamp);
  }
  switch (item.kind) {
    case Item::kReset:
      st.pipeline.Reset();
      st.last_perceived = -1e9;
      return;
    case Item::kFlush:
      return;
    case Item::kScan:
      st.base_from_laser = item.base_from_laser;
      st.have_mount = true;
      if (snap && odom_from_base)
        st.pipeline.AddScan(snap->map_from_odom * *odom_from_base * item.base_from_laser,
                            item.scan);
      return;
    case Item::kFrame:
      break;
  }
  const RgbdFrame& frame = *item.frame;
  if (!snap || !odom_from_base || !st.have_mount) {
    ++st.frames_unplaced;
    return;
  }
  // Frames from a restarted stream (stamps went back) are not "too soon".
  if (frame.stamp - st.last_perceived < options_.min_period && frame.stamp >= st.last_perceived) {
    ++st.frames_too_soon;
    return;
  }
  st.last_perceived = frame.stamp;
  const Rigid2 map_from_base = snap->map_from_odom * *odom_from_base;
  const Eigen::Isometry3d map_from_camera =
      Lift(map_from_base) *
      CameraOnBase(st.base_from_laser, item.laser_from_camera, options_.laser_height);
  st.pipeline.SetMap(map);
  PerceptionStep step = st.pipeline.AddFrame(map_from_camera, frame);
  ++st.frames_perceived;

  auto out = std::make_shared<PerceptionSnapshot>();
  out->stamp = frame.stamp;
  out->frame = item.frame;
  out->boxes = std::move(step.boxes);
  st.mapped_dropped += static_cast<std::uint64_t>(step.mapped_dropped);
  out->obstacles = std::move(step.tracks);
  out->mapped_dropped = st.mapped_dropped;
  out->class_names = class_names_;
  out->person_class = person_class_;
  out->detector_ms = step.detector_ms;
  out->step_ms = step.total_ms;
  out->frames_perceived = st.frames_perceived;
  out->frames_unplaced = st.frames_unplaced;
  out->detector_error = detector_error_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    out->frames_skipped = frames_skipped_ + st.frames_too_soon;
    latest_ = out;
  }
  if (on_result_) on_result_(out);
}

}  // namespace classmate::perception

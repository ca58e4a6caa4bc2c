#include "engine/cloud/cloud_mapper.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/common/thread_util.h"
#include "engine/nav/depth_obstacle_layer.h"
#include "engine/nav/dwa_controller.h"
#include "engine/nav/obstacle_tracker.h"
#include "engine/slam/odometry_model.h"

namespace classmate::cloud {

namespace {

using Clock = std::chrono::steady_clock;

// The node of `s` whose stamp is nearest `stamp`: local SLAM's newest nodes,
// then the graph's (in id order, so in time order).
const slam::NodePose* NearestNode(const slam::SlamSnapshot& s, double stamp) {
  const slam::NodePose* best = nullptr;
  auto consider = [&](const slam::NodePose& n) {
    if (best == nullptr || std::abs(n.stamp - stamp) < std::abs(best->stamp - stamp)) best = &n;
  };
  for (const slam::NodePose& n : s.recent_nodes) consider(n);
  if (s.global) {
    const std::vector<slam::NodePose>& nodes = s.global->nodes;
    auto it = std::lower_bound(nodes.begin(), nodes.end(), stamp,
                               [](const slam::NodePose& n, double t) { return n.stamp < t; });
    if (it != nodes.end()) consider(*it);
    if (it != nodes.begin()) consider(*std::prev(it));
  }
  return best;
}

std::optional<Rigid2> NodeAt(const slam::SlamSnapshot& s, int id) {
  for (const slam::NodePose& n : s.recent_nodes)
    if (n.id == id) return n.map_from_base;
  if (s.global) {
    const std::vector<slam::NodePose>& nodes = s.global->nodes;
    auto it = std::lower_bound(nodes.begin(), nodes.end(), id,
                               [](const slam::NodePose& n, int i) { return n.id < i; });
    if (it != nodes.end() && it->id == id) return it->map_from_base;
  }
  return std::nullopt;
}

}  // namespace

struct CloudMapper::State {
  State(const LiveCloudConfig& config, const localization::LandmarkKeyframesOptions& landmark)
      : cloud(config), landmarks(landmark) {}
  LiveCloud cloud;
  localization::LandmarkKeyframes landmarks;
  slam::OdometryBuffer odometry;  // guarded by the mapper's mutex_
  nav::ObstacleTracker tracker;
  std::uint64_t tracker_map_version = 0;
  std::shared_ptr<const slam::GlobalState>
      placed_with;  // the graph the keyframes were last placed by
  std::uint64_t published_version = static_cast<std::uint64_t>(-1);
  Clock::time_point last_publish;
  std::uint64_t frames_unplaced = 0;
};

CloudMapper::CloudMapper(CloudCallback on_cloud, CloudMapperOptions options)
    : on_cloud_(std::move(on_cloud)),
      options_(options),
      state_(std::make_unique<State>(options.cloud, options.landmark_keyframes)) {
  thread_ = std::thread([this] {
    NameCurrentThread("cloud-map");
    Run();
  });
}

CloudMapper::~CloudMapper() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void CloudMapper::AddOdometry(const OdometryReading& reading) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_->odometry.Add(reading);
}

void CloudMapper::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  if (!options_.exclude_people) return;
  Item item;
  item.kind = Item::kScan;
  item.scan = scan;
  item.base_from_laser = base_from_laser;
  Push(std::move(item));
}

void CloudMapper::AddFrame(std::shared_ptr<const RgbdFrame> frame,
                           const Eigen::Isometry3d& laser_from_camera) {
  if (!frame) return;
  Item item;
  item.kind = Item::kFrame;
  item.frame = std::move(frame);
  item.laser_from_camera = laser_from_camera;
  Push(std::move(item));
}

void CloudMapper::OnSnapshot(std::shared_ptr<const slam::SlamSnapshot> snapshot) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot_ = std::move(snapshot);
  }
  wake_.notify_one();
  flushed_.notify_all();  // WaitForSnapshot()
}

void CloudMapper::Reset() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snapshot_.reset();  // the old frame's
  }
  Item item;
  item.kind = Item::kReset;
  Push(std::move(item));
}

void CloudMapper::Detach() {
  Item item;
  item.kind = Item::kDetach;
  Push(std::move(item));
}

void CloudMapper::Flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t id = ++flush_requested_;
  Item item;
  item.kind = Item::kFlush;
  item.flush_id = id;
  queue_.push_back(std::move(item));
  wake_.notify_one();
  flushed_.wait(lock, [&] { return flush_done_ >= id || stop_; });
}

void CloudMapper::WaitForRoom() {
  std::unique_lock<std::mutex> lock(mutex_);
  flushed_.wait(lock, [&] { return pending_frames_ == 0 || stop_; });
}

bool CloudMapper::WaitForSnapshot(std::chrono::milliseconds limit) {
  std::unique_lock<std::mutex> lock(mutex_);
  return flushed_.wait_for(lock, limit, [&] { return snapshot_ != nullptr || stop_; });
}

std::shared_ptr<const CloudSnapshot> CloudMapper::Latest() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

localization::FeatureKeyframes CloudMapper::LandmarkKeyframes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return landmark_keyframes_;
}

void CloudMapper::ClearLandmarkKeyframes() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    landmark_keyframes_.clear();
  }
  Item item;
  item.kind = Item::kClearLandmarks;
  Push(std::move(item));
}

void CloudMapper::Push(Item item) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (item.kind == Item::kFrame) {
      // The oldest waiting frame makes room for the newest.
      if (pending_frames_ >= std::max(1, options_.max_pending_frames)) {
        auto oldest = std::find_if(queue_.begin(), queue_.end(),
                                   [](const Item& i) { return i.kind == Item::kFrame; });
        queue_.erase(oldest);
        --pending_frames_;
        ++frames_dropped_;
      }
      ++pending_frames_;
    }
    if (item.kind == Item::kScan && queue_.size() > 200)
      queue_.pop_front();  // a stalled thread keeps the newest
    queue_.push_back(std::move(item));
  }
  wake_.notify_one();
}

void CloudMapper::Run() {
  for (;;) {
    Item item;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(200),
                     [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      if (queue_.empty()) {
        lock.unlock();
        Process(Item());  // no reading: follow the graph, publish what is due
        continue;
      }
      item = std::move(queue_.front());
      queue_.pop_front();
      if (item.kind == Item::kFrame) --pending_frames_;
    }
    if (item.kind == Item::kFrame) flushed_.notify_all();  // WaitForRoom()
    Process(item);
  }
}

void CloudMapper::Process(const Item& item) {
  State& st = *state_;
  std::shared_ptr<const slam::SlamSnapshot> snap;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    snap = snapshot_;
  }
  auto odom_at = [this](double stamp) {
    std::lock_guard<std::mutex> lock(mutex_);
    return state_->odometry.PoseAt(stamp);
  };
  auto share_landmarks = [this] {
    std::lock_guard<std::mutex> lock(mutex_);
    landmark_keyframes_ = state_->landmarks.keyframes();
  };
  switch (item.kind) {
    case Item::kReset:
      st.cloud.Clear();
      st.landmarks.Clear();
      share_landmarks();
      st.tracker = nav::ObstacleTracker();
      st.tracker_map_version = 0;
      st.placed_with.reset();
      break;
    case Item::kDetach:
      st.cloud.Detach();
      if (snap) {
        st.landmarks.Detach([&snap](int id) { return NodeAt(*snap, id); });
        share_landmarks();
      }
      st.placed_with.reset();
      break;
    case Item::kClearLandmarks:
      st.landmarks.Clear();
      share_landmarks();
      break;
    case Item::kScan: {
      const std::optional<Rigid2> odom_from_base = odom_at(item.scan.stamp);
      if (!snap || !odom_from_base) break;
      if (snap->map && snap->map_version != st.tracker_map_version) {
        st.tracker.SetMap(*snap->map);
        st.tracker_map_version = snap->map_version;
      }
      st.tracker.Update(item.scan.stamp,
                        snap->map_from_odom * *odom_from_base * item.base_from_laser, item.scan);
      break;
    }
    case Item::kFrame: {
      const RgbdFrame& frame = *item.frame;
      const std::optional<Rigid2> odom_from_base = odom_at(frame.stamp);
      if (!snap || !odom_from_base) {
        ++st.frames_unplaced;
        break;
      }
      const Rigid2 map_from_base = snap->map_from_odom * *odom_from_base;
      // The camera on the base, on the laser's mount of the newest scan.
      const Rigid2 base_from_laser = snap->map_from_base.inverse() * snap->map_from_laser;
      const Eigen::Isometry3d base_from_camera =
          CameraOnBase(base_from_laser, item.laser_from_camera, options_.laser_height);
      const slam::NodePose* node =
          snap->mode == slam::SlamMode::kLocalization ? nullptr : NearestNode(*snap, frame.stamp);
      std::vector<rgbd::ExcludedDisc> people;
      for (const nav::TrackedObstacle& o : st.tracker.tracks())
        if (nav::PersonLike(o)) people.push_back({o.position, o.radius + nav::kPersonDepthMargin});
      st.cloud.Offer(frame, base_from_camera, map_from_base, node ? node->id : -1,
                     node ? node->map_from_base : Rigid2(), people);
      if (options_.landmarks && snap->mode != slam::SlamMode::kLocalization &&
          st.landmarks.Wants(map_from_base)) {
        std::vector<localization::ExcludedArea> areas;
        for (const rgbd::ExcludedDisc& d : people) areas.push_back({d.center, d.radius});
        if (st.landmarks.Offer(frame, base_from_camera, map_from_base, node ? node->id : -1,
                               node ? node->map_from_base : Rigid2(), areas)) {
          share_landmarks();
        }
      }
      break;
    }
    case Item::kIdle:
    case Item::kFlush:
      break;
  }
  // Follow the graph: a new optimisation may have moved the keyframes' nodes.
  if (snap && snap->global && snap->global != st.placed_with) {
    st.cloud.Reposition([&snap](int id) { return NodeAt(*snap, id); });
    st.placed_with = snap->global;
  }
  const Clock::time_point now = Clock::now();
  const bool due = now - st.last_publish >= std::chrono::duration<double>(options_.publish_period);
  if (item.kind == Item::kFlush || (due && st.cloud.version() != st.published_version)) Publish();
  if (item.kind == Item::kFlush) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      flush_done_ = std::max(flush_done_, item.flush_id);
    }
    flushed_.notify_all();
  }
}

void CloudMapper::Publish() {
  State& st = *state_;
  auto s = std::make_shared<CloudSnapshot>();
  s->points = std::make_shared<const std::vector<ColouredPoint>>(st.cloud.Points());
  s->version = st.cloud.version();
  s->stats = st.cloud.stats();
  s->frames_unplaced = st.frames_unplaced;
  s->landmarks = st.landmarks.stats();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s->frames_dropped = frames_dropped_;
    latest_ = s;
  }
  st.published_version = s->version;
  st.last_publish = Clock::now();
  if (on_cloud_) on_cloud_(s);
}

}  // namespace classmate::cloud

#include "engine/localization/particle_localizer.h"

#include <chrono>
#include <deque>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <variant>

#include "engine/common/thread_util.h"
#include "engine/slam/latency_stats.h"
#include "engine/slam/runtime_items.h"
#include "engine/slam/sensor_pipeline.h"
#include "engine/slam/work_queue.h"

namespace classmate::localization {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::size_t kTrailLength = 600;  // poses kept for the trajectory view

using slam::Barrier;
using slam::FlushItem;
using slam::TimedScan;
struct SetPoseItem {
  std::optional<Rigid2> map_from_base;  ///< nullopt: global
};
struct CameraFrame {
  std::shared_ptr<const RgbdFrame> frame;
  Eigen::Isometry3d base_from_camera;
};
using Item = std::variant<OdometryReading, TimedScan, CameraFrame, FlushItem, SetPoseItem>;

}  // namespace

struct ParticleLocalizer::Impl {
  Impl(std::shared_ptr<const OccupancyGrid> m, slam::SnapshotCallback cb,
       const ParticleLocalizerOptions& o)
      : map(std::move(m)),
        on_snapshot(std::move(cb)),
        options(o),
        mcl(map, o.mcl, o.landmarks, o.base_from_camera),
        pipeline(
            o.collator_window, [this](const OdometryReading& r) { mcl.AddOdometry(r); },
            [this](const LaserScan& s, const Rigid2& mounting) { Track(s, mounting); }) {
    if (o.initial_map_from_base) {
      mcl.SetPose(*o.initial_map_from_base);
      mcl.CheckPoseAtNextScan(o.check_linear, o.check_angular);
    } else {
      mcl.StartGlobal();
    }
    thread = std::thread([this] { Loop(); });
  }

  ~Impl() {
    queue.Close();
    thread.join();
  }

  void Loop() {
    NameCurrentThread("loc-mcl");
    Item item;
    while (queue.Pop(&item)) {
      if (auto* o = std::get_if<OdometryReading>(&item)) {
        pipeline.AddOdometry(*o);
      } else if (auto* s = std::get_if<TimedScan>(&item)) {
        arrivals.Add(s->scan.stamp, s->arrival);
        pipeline.AddScan(s->scan, s->base_from_laser);
      } else if (auto* f = std::get_if<CameraFrame>(&item)) {
        // Frames are not collated: a frame is weighed when it comes, the
        // odometry then known carrying the particles to its stamp.
        if (!f->base_from_camera.isApprox(mcl.base_from_camera(), 1e-9))
          mcl.SetCameraMount(f->base_from_camera);
        mcl.AddFrame(*f->frame);
      } else if (auto* flush = std::get_if<FlushItem>(&item)) {
        pipeline.Flush();
        flush->done->set_value();
      } else {
        const auto& p = std::get<SetPoseItem>(item);
        if (p.map_from_base) {
          mcl.SetPose(*p.map_from_base);
          mcl.CheckPoseAtNextScan(options.check_linear, options.check_angular);
        } else {
          mcl.StartGlobal();
        }
        ever_converged = false;
      }
    }
  }

  void Track(const LaserScan& scan, const Rigid2& base_from_laser) {
    mcl.AddScan(scan, base_from_laser);
    const PoseEstimate e = mcl.Estimate();
    if (e.converged) ever_converged = true;
    const Rigid2 map_from_laser = e.pose * base_from_laser;
    auto s = std::make_shared<slam::SlamSnapshot>();
    s->sequence = ++sequence;
    s->mode = slam::SlamMode::kLocalization;
    s->tracking = e.converged      ? slam::TrackingState::kTracking
                  : ever_converged ? slam::TrackingState::kLost
                                   : slam::TrackingState::kInitializing;
    s->match_score = e.confidence;
    s->stamp = scan.stamp;
    s->map_from_base = e.pose;
    const std::optional<Rigid2> odom = last_odom(scan.stamp);
    s->map_from_odom = odom ? e.pose * odom->inverse() : Rigid2();
    s->map_from_laser = map_from_laser;
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      if (!scan.IsValid(i)) continue;
      const double a = scan.AngleOf(i), r = scan.ranges[i];
      s->scan_in_map.push_back(map_from_laser * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
    }
    trail.push_back({static_cast<int>(sequence), scan.stamp, e.pose});
    if (trail.size() > kTrailLength) trail.pop_front();
    s->recent_nodes.assign(trail.begin(), trail.end());
    s->map = map;
    s->map_version = 1;
    slam::SnapshotStats& st = s->stats;
    st.scans = mcl.stats().scans;
    st.relocalizations = mcl.filter().global_restarts();
    st.dropped_readings = pipeline.dropped();
    if (mcl.uses_camera()) {
      st.landmarks = static_cast<int>(mcl.landmarks());
      st.camera_frames = mcl.stats().frames;
      st.visual_matches = mcl.stats().last_matches;
    }
    const Clock::time_point now = Clock::now();
    if (const std::optional<double> ms = arrivals.Take(scan.stamp, now)) {
      st.latency_ms = *ms;
      latency.Add(st.latency_ms);
    }
    st.latency_p99_ms = latency.Percentile(0.99);
    st.scans_per_second = rate.Tick(now);
    ParticleStats ps;
    ps.particles = e.particles;
    ps.confidence = e.confidence;
    ps.likelihood_ratio = mcl.filter().LikelihoodRatio();
    ps.global_restarts = mcl.filter().global_restarts();
    ps.update_ms = mcl.stats().last_update_ms;
    std::shared_ptr<const slam::SlamSnapshot> frozen = std::move(s);
    {
      std::lock_guard<std::mutex> lock(snapshot_mutex);
      latest = frozen;
      particle_stats = ps;
    }
    if (on_snapshot) on_snapshot(frozen);
  }

  // The odometry pose at `stamp` the filter moved by (for map_from_odom).
  std::optional<Rigid2> last_odom(double stamp) const { return mcl.OdometryAt(stamp); }

  std::shared_ptr<const OccupancyGrid> map;
  slam::SnapshotCallback on_snapshot;
  ParticleLocalizerOptions options;
  MonteCarloLocalizer mcl;  // the loop thread only
  slam::SensorPipeline pipeline;
  bool ever_converged = false;
  std::deque<slam::NodePose> trail;
  slam::ScanArrivals arrivals;
  std::uint64_t sequence = 0;
  slam::LatencyWindow latency{1000};
  slam::RateMeter rate{std::chrono::seconds(3)};

  slam::WorkQueue<Item> queue;
  mutable std::mutex snapshot_mutex;
  std::shared_ptr<const slam::SlamSnapshot> latest;  // guarded by snapshot_mutex
  ParticleStats particle_stats;                      // guarded by snapshot_mutex
  std::thread thread;
};

ParticleLocalizer::ParticleLocalizer(std::shared_ptr<const OccupancyGrid> map,
                                     slam::SnapshotCallback on_snapshot,
                                     const ParticleLocalizerOptions& options) {
  if (!map || map->empty()) throw std::invalid_argument("ParticleLocalizer: the map is empty");
  if (!(options.collator_window > 0.0))
    throw std::invalid_argument("ParticleLocalizer: collator_window must be positive");
  impl_ = std::make_unique<Impl>(std::move(map), std::move(on_snapshot), options);
}

ParticleLocalizer::~ParticleLocalizer() = default;

void ParticleLocalizer::AddOdometry(const OdometryReading& reading) { impl_->queue.Push(reading); }

void ParticleLocalizer::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  impl_->queue.Push(TimedScan{scan, base_from_laser, Clock::now()});
}

void ParticleLocalizer::AddRgbd(const std::shared_ptr<const RgbdFrame>& frame,
                                const Eigen::Isometry3d& base_from_camera) {
  if (frame && impl_->mcl.uses_camera()) impl_->queue.Push(CameraFrame{frame, base_from_camera});
}

void ParticleLocalizer::Flush() {
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> finished = done->get_future();
  impl_->queue.Push(FlushItem{done});
  finished.wait();
}

std::shared_ptr<const slam::SlamSnapshot> ParticleLocalizer::LatestSnapshot() const {
  std::lock_guard<std::mutex> lock(impl_->snapshot_mutex);
  return impl_->latest;
}

ParticleStats ParticleLocalizer::LatestParticleStats() const {
  std::lock_guard<std::mutex> lock(impl_->snapshot_mutex);
  return impl_->particle_stats;
}

void ParticleLocalizer::SetPose(const Rigid2& map_from_base) {
  impl_->queue.Push(SetPoseItem{map_from_base});
}

void ParticleLocalizer::StartGlobal() { impl_->queue.Push(SetPoseItem{std::nullopt}); }

}  // namespace classmate::localization

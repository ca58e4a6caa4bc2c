#include "engine/slam/map_localizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <future>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <variant>

#include "engine/common/scan_points.h"
#include "engine/common/thread_util.h"
#include "engine/slam/fast_correlative_matcher.h"
#include "engine/slam/latency_stats.h"
#include "engine/slam/likelihood_field.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/odometry_model.h"
#include "engine/slam/runtime_items.h"
#include "engine/slam/scan_matcher.h"
#include "engine/slam/sensor_pipeline.h"
#include "engine/slam/work_queue.h"

namespace classmate::slam {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDegree = M_PI / 180.0;
constexpr std::size_t kTrailLength = 600;  // poses kept for the trajectory view

struct SetPoseItem {
  Rigid2 map_from_base;
};
/// A scan to relocalize, and what the worker found for it.
struct RelocRequest {
  double stamp = 0.0;
  Rigid2 odom_from_base;
  PointCloud sparse, filtered;
};
struct RelocResult {
  RelocRequest request;
  std::optional<MatchResult> match;
};
using TrackItem = std::variant<OdometryReading, TimedScan, FlushItem, SetPoseItem, RelocResult>;
using RelocItem = std::variant<RelocRequest, Barrier>;

// Depth of the precomputation so that the coarsest level covers the map in
// a handful of cells: the search starts with few candidates per heading.
int PrecomputationDepth(const ProbabilityGrid& grid) {
  int depth = 0;
  while (depth < 10 && (std::max(grid.width(), grid.height()) >> depth) > 8) ++depth;
  return depth;
}

}  // namespace

struct MapLocalizer::Impl {
  Impl(const SlamConfig& c, std::shared_ptr<const OccupancyGrid> m, SnapshotCallback cb, const LocalizerOptions& o)
      : config(c),
        options(o),
        map(std::move(m)),
        on_snapshot(std::move(cb)),
        pipeline(
            c.collator_window, [this](const OdometryReading& r) { odometry.Add(r); },
            [this](const LaserScan& s, const Rigid2& mounting) { Track(s, mounting); }) {
    levels.push_back(LikelihoodField(*map, config.localization_field_sigma));
    for (int k = 1; k < std::max(1, config.grid_levels); ++k) levels.push_back(levels.back().Coarsened());
    precomputation = std::make_unique<PrecomputationStack>(levels.front(), PrecomputationDepth(levels.front()));
    if (options.initial_map_from_base) {
      map_from_base = *options.initial_map_from_base;
      state = State::kConfirming;
      confirm_remaining = config.relocalization_confirm_scans;
    }
    track_thread = std::thread([this] { TrackLoop(); });
    reloc_thread = std::thread([this] { RelocLoop(); });
  }

  ~Impl() {
    track_queue.Close();
    reloc_queue.Close();
    track_thread.join();
    reloc_thread.join();
  }

  enum class State { kLost, kConfirming, kTracking };

  // ---- tracking thread -------------------------------------------------------
  void TrackLoop() {
    NameCurrentThread("loc-track");
    TrackItem item;
    while (track_queue.Pop(&item)) {
      if (auto* o = std::get_if<OdometryReading>(&item)) {
        pipeline.AddOdometry(*o);
      } else if (auto* s = std::get_if<TimedScan>(&item)) {
        arrivals.Add(s->scan.stamp, s->arrival);
        pipeline.AddScan(s->scan, s->base_from_laser);
      } else if (auto* f = std::get_if<FlushItem>(&item)) {
        pipeline.Flush();
        f->done->set_value();
      } else if (auto* p = std::get_if<SetPoseItem>(&item)) {
        map_from_base = p->map_from_base;
        state = State::kConfirming;
        confirm_remaining = config.relocalization_confirm_scans;
        bad_scans = 0;
      } else {
        OnRelocResult(std::get<RelocResult>(item));
      }
    }
  }

  void Track(const LaserScan& scan, const Rigid2& base_from_laser) {
    ++scans;
    const Rigid2 odom = odometry.PoseAt(scan.stamp).value_or(last_odom);
    const Rigid2 motion = have_odom ? Between(last_odom, odom) : Rigid2();
    have_odom = true;
    last_odom = odom;
    const Rigid2 previous = map_from_base;
    const Rigid2 predicted = map_from_base * motion;
    map_from_base = predicted;

    const PointCloud returns = ScanPoints(scan, Rigid2(), config.min_range, config.max_range);
    PointCloud in_base;
    in_base.reserve(returns.size());
    for (const Eigen::Vector2d& p : returns) in_base.push_back(base_from_laser * p);
    const PointCloud filtered = VoxelFilter(in_base, config.voxel_size);
    const PointCloud sparse = VoxelFilter(in_base, config.loop_voxel_size);

    score = -1.0;
    if (state != State::kLost && filtered.size() >= 5) {
      const MatchOptions o = ScanMatchOptions(config, Rigid2());
      const SearchWindow window = RecoveryWindow(config);
      const bool large = IsLargeMotion(config, motion);
      const MatchResult r = MatchWithRecovery(levels, filtered, {predicted, previous * last_motion, previous}, o,
                                              window, config.correlative_min_score, large, nullptr, &sparse);
      score = r.score;
      if (r.score >= config.localization_min_score) {
        map_from_base = r.pose;
        bad_scans = 0;
        if (state == State::kConfirming && --confirm_remaining <= 0) state = State::kTracking;
      } else {
        ++rejected;
        // A relocalization not confirmed by the scans after it was wrong.
        if (state == State::kConfirming || ++bad_scans >= config.localization_lost_after_scans) state = State::kLost;
      }
    }
    last_motion = Between(previous, map_from_base);
    if (state == State::kLost && !reloc_pending && filtered.size() >= 5) {
      reloc_pending = true;
      reloc_queue.Push(RelocRequest{scan.stamp, odom, sparse, filtered});
    }
    map_from_laser = map_from_base * base_from_laser;
    scan_in_map.clear();
    for (const Eigen::Vector2d& p : returns) scan_in_map.push_back(map_from_laser * p);
    trail.push_back({static_cast<int>(scans), scan.stamp, map_from_base});
    if (trail.size() > kTrailLength) trail.pop_front();
    Publish(scan.stamp);
  }

  void OnRelocResult(const RelocResult& r) {
    reloc_pending = false;
    if (!r.match || state != State::kLost) return;
    ++relocalizations;
    // The pose found for that scan, carried forward by the odometry since.
    map_from_base = r.match->pose * Between(r.request.odom_from_base, last_odom);
    state = State::kConfirming;
    confirm_remaining = config.relocalization_confirm_scans;
    bad_scans = 0;
  }

  void Publish(double stamp) {
    auto s = std::make_shared<SlamSnapshot>();
    s->sequence = ++sequence;
    s->mode = SlamMode::kLocalization;
    // Initializing until the pose was first confirmed; lost (or
    // re-confirming) after that.
    if (state == State::kTracking) ever_tracked = true;
    s->tracking = state == State::kTracking ? TrackingState::kTracking
                  : ever_tracked            ? TrackingState::kLost
                                            : TrackingState::kInitializing;
    s->match_score = score;
    s->stamp = stamp;
    s->map_from_base = map_from_base;
    s->map_from_odom = map_from_base * last_odom.inverse();
    s->map_from_laser = map_from_laser;
    s->scan_in_map = scan_in_map;
    s->recent_nodes.assign(trail.begin(), trail.end());
    s->map = map;
    s->map_version = 1;
    SnapshotStats& st = s->stats;
    st.scans = static_cast<int>(scans);
    st.rejected_matches = rejected;
    st.relocalizations = relocalizations;
    st.dropped_readings = pipeline.dropped();
    const Clock::time_point now = Clock::now();
    if (const std::optional<double> ms = arrivals.Take(stamp, now)) {
      st.latency_ms = *ms;
      latency.Add(st.latency_ms);
    }
    st.latency_p99_ms = latency.Percentile(0.99);
    st.scans_per_second = rate.Tick(now);
    std::shared_ptr<const SlamSnapshot> frozen = std::move(s);
    {
      std::lock_guard<std::mutex> lock(snapshot_mutex);
      latest = frozen;
    }
    if (on_snapshot) on_snapshot(frozen);
  }

  // ---- relocalization worker -------------------------------------------------
  void RelocLoop() {
    NameCurrentThread("loc-reloc");
    if (options.lower_worker_priority) LowerCurrentThreadPriority(10);
    RelocItem item;
    while (reloc_queue.Pop(&item)) {
      if (auto* barrier = std::get_if<Barrier>(&item)) {
        (*barrier)->set_value();
        continue;
      }
      RelocRequest& request = std::get<RelocRequest>(item);
      std::optional<MatchResult> match = Relocalize(request);
      track_queue.Push(RelocResult{std::move(request), match});
    }
  }

  // Branch and bound over the whole map and the full circle, then
  // Gauss-Newton on the finest level.
  std::optional<MatchResult> Relocalize(const RelocRequest& r) const {
    const ProbabilityGrid& grid = levels.front();
    const MapLimits limits = grid.limits();
    const Eigen::Vector2d center = limits.origin + 0.5 * (limits.max() - limits.origin);
    BranchAndBoundWindow window;
    window.linear = 0.5 * (limits.max() - limits.origin).maxCoeff() + grid.resolution();
    window.angular = M_PI;
    window.angular_step_range = config.loop_angular_step_range;
    const auto coarse = MatchBranchAndBound(grid, *precomputation, r.sparse, Rigid2(center.x(), center.y(), 0.0),
                                            window, config.relocalization_min_score);
    if (!coarse) return std::nullopt;
    MatchOptions refine;
    refine.max_iterations = config.matcher_iterations;
    const MatchResult refined = MatchMultiResolution(levels, r.filtered, coarse->pose, refine);
    if (refined.score < config.relocalization_min_score) return std::nullopt;
    return refined;
  }

  std::shared_ptr<const SlamSnapshot> LatestSnapshot() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex);
    return latest;
  }

  SlamConfig config;
  LocalizerOptions options;
  std::shared_ptr<const OccupancyGrid> map;
  SnapshotCallback on_snapshot;
  std::vector<ProbabilityGrid> levels;  // finest first; read-only after construction
  std::unique_ptr<PrecomputationStack> precomputation;

  // Tracking thread only.
  OdometryBuffer odometry;
  SensorPipeline pipeline;
  State state = State::kLost;
  int confirm_remaining = 0, bad_scans = 0, rejected = 0, relocalizations = 0;
  bool reloc_pending = false, have_odom = false, ever_tracked = false;
  Rigid2 map_from_base, map_from_laser, last_odom, last_motion;
  double score = -1.0;
  std::vector<Eigen::Vector2d> scan_in_map;
  std::deque<NodePose> trail;
  ScanArrivals arrivals;
  std::uint64_t scans = 0, sequence = 0;
  LatencyWindow latency{1000};
  RateMeter rate{std::chrono::seconds(3)};

  WorkQueue<TrackItem> track_queue;
  WorkQueue<RelocItem> reloc_queue;
  mutable std::mutex snapshot_mutex;
  std::shared_ptr<const SlamSnapshot> latest;  // guarded by snapshot_mutex
  std::thread track_thread, reloc_thread;
};

MapLocalizer::MapLocalizer(const SlamConfig& config, std::shared_ptr<const OccupancyGrid> map,
                           SnapshotCallback on_snapshot, const LocalizerOptions& options) {
  config.Validate();
  if (!map || map->empty()) throw std::invalid_argument("MapLocalizer: the map is empty");
  impl_ = std::make_unique<Impl>(config, std::move(map), std::move(on_snapshot), options);
}

MapLocalizer::~MapLocalizer() = default;

void MapLocalizer::AddOdometry(const OdometryReading& reading) { impl_->track_queue.Push(reading); }

void MapLocalizer::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  impl_->track_queue.Push(TimedScan{scan, base_from_laser, Clock::now()});
}

void MapLocalizer::Flush() {
  // Tracking catches up; a relocalization under way finishes and posts its
  // result; tracking takes it in.
  for (int phase = 0; phase < 3; ++phase) {
    auto done = std::make_shared<std::promise<void>>();
    std::future<void> finished = done->get_future();
    if (phase == 1) {
      impl_->reloc_queue.Push(done);
    } else {
      impl_->track_queue.Push(FlushItem{done});
    }
    finished.wait();
  }
}

std::shared_ptr<const SlamSnapshot> MapLocalizer::LatestSnapshot() const { return impl_->LatestSnapshot(); }

void MapLocalizer::SetPose(const Rigid2& map_from_base) { impl_->track_queue.Push(SetPoseItem{map_from_base}); }

}  // namespace classmate::slam

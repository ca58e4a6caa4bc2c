#include "engine/slam/online_slam.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <future>
#include <map>
#include <mutex>
#include <thread>
#include <variant>

#include "engine/common/thread_util.h"
#include "engine/slam/global_slam.h"
#include "engine/slam/latency_stats.h"
#include "engine/slam/local_slam.h"
#include "engine/slam/runtime_items.h"
#include "engine/slam/sensor_pipeline.h"
#include "engine/slam/visual_worker.h"
#include "engine/slam/work_queue.h"
#include "engine/slam/map_compositor.h"

namespace classmate::slam {
namespace {

using Clock = std::chrono::steady_clock;

// Barriers (runtime_items.h) are set by the thread that pops them, after
// everything queued before them; a FlushItem on the local thread is passed
// on to global SLAM.
/// Local thread: publish a snapshot of global SLAM's current state.
struct RefreshItem {
  Barrier done;
};
/// Local thread: copies of the active submaps, for a saved map.
struct ActiveExportItem {
  std::shared_ptr<std::promise<std::vector<ArchivedSubmap>>> done;
};
using LocalItem = std::variant<OdometryReading, TimedScan, FlushItem, RefreshItem, ActiveExportItem>;

struct OptimizeItem {
  int iterations;
};
/// Global worker: the graph as plain data.
struct ExportItem {
  std::shared_ptr<std::promise<MapArchive>> done;
};
/// Global worker: one of the camera's links, between two graph nodes.
struct RelativeItem {
  ScanTrajectory::NodeLink link;
  double translation_sigma, rotation_sigma, huber_scale;
};
using GlobalItem = std::variant<InsertionResult, OptimizeItem, ExportItem, RelativeItem, Barrier>;

// Ids a resumed map's new nodes and submaps start from.
int NextId(const MapArchive* archive, bool submaps) {
  int next = 0;
  if (archive == nullptr) return next;
  if (submaps) {
    for (const ArchivedSubmap& s : archive->submaps) next = std::max(next, s.id + 1);
  } else {
    for (const ArchivedNode& n : archive->nodes) next = std::max(next, n.id + 1);
  }
  return next;
}

}  // namespace

struct OnlineSlam::Impl {
  Impl(const SlamConfig& c, SnapshotCallback cb, const OnlineSlamOptions& o)
      : config(c),
        options(o),
        on_snapshot(std::move(cb)),
        local(c, NextId(o.resume.get(), false), NextId(o.resume.get(), true)),
        pipeline(
            c.collator_window, [this](const OdometryReading& odometry) { local.AddOdometry(odometry); },
            [this](const LaserScan& s, const Rigid2& mounting) { OnLocalResult(local.AddScan(s, mounting)); }),
        global(c, o.map_from_base_at_start) {
    if (options.resume) {
      global.Restore(*options.resume);
      for (const ArchivedSubmap& a : options.resume->submaps) finished_submaps[a.id] = global.FinishedSubmap(a.id);
      local_from_base = Rigid2();
      odom_from_base = Rigid2();
    }
    global_state = std::make_shared<const GlobalState>(global.State());
    if (options.camera) {
      visual = std::make_unique<VisualWorker>(
          rgbd::VisualLinkConfig{},
          [this](double at) {
            std::lock_guard<std::mutex> lock(trajectory_mutex);
            return trajectory.LocalPoseAt(at);
          },
          [this](const rgbd::VisualLink& l) { OnVisualLink(l); }, options.lower_worker_priority);
    }
    local_thread = std::thread([this] { LocalLoop(); });
    global_thread = std::thread([this] { GlobalLoop(); });
    map_thread = std::thread([this] { MapLoop(); });
  }

  ~Impl() {
    local_queue.Close();
    local_thread.join();
    visual.reset();  // its last links go to the global queue, closed next
    global_queue.Close();
    {
      std::lock_guard<std::mutex> lock(map_mutex);
      stopping = true;
    }
    map_wake.notify_all();
    global_thread.join();
    map_thread.join();
  }

  // ---- local thread ---------------------------------------------------------
  void LocalLoop() {
    NameCurrentThread("slam-local");
    LocalItem item;
    while (local_queue.Pop(&item)) {
      if (auto* odometry = std::get_if<OdometryReading>(&item)) {
        pipeline.AddOdometry(*odometry);
      } else if (auto* scan = std::get_if<TimedScan>(&item)) {
        arrivals.Add(scan->scan.stamp, scan->arrival);
        pipeline.AddScan(scan->scan, scan->base_from_laser);
      } else if (auto* flush = std::get_if<FlushItem>(&item)) {
        pipeline.Flush();
        if (visual) visual->Drain();  // the links of frames up to the last scan, before the barrier
        // Forward the barrier: it completes once global SLAM has caught up.
        global_queue.Push(flush->done);
      } else if (auto* refresh = std::get_if<RefreshItem>(&item)) {
        Publish(nullptr);
        refresh->done->set_value();
      } else {
        std::get<ActiveExportItem>(item).done->set_value(ActiveSubmaps());
      }
    }
  }

  std::vector<ArchivedSubmap> ActiveSubmaps() const {
    std::vector<ArchivedSubmap> out;
    for (const ActiveSubmap& a : local.active_submaps()) {
      ArchivedSubmap s;
      s.id = a.id;
      s.local_from_submap = a.submap->local_from_submap();
      s.num_insertions = a.submap->num_insertions();
      s.limits = a.submap->grid(0).limits();
      s.cells = a.submap->grid(0).cells();
      out.push_back(std::move(s));
    }
    return out;
  }

  void OnLocalResult(LocalResult&& r) {
    if (r.insertion) {
      for (const auto& [id, submap] : r.insertion->finished) finished_submaps[id] = submap;
      recent_nodes.push_back({r.insertion->node->id, r.insertion->node->stamp, r.insertion->node->local_from_base});
      last_node = r.insertion->node->id;
      last_node_local = r.insertion->node->local_from_base;
      global_queue.Push(*r.insertion);
    }
    {
      std::lock_guard<std::mutex> lock(trajectory_mutex);
      trajectory.Add(r.stamp, r.local_from_base, last_node, last_node_local);
    }
    if (visual) visual->ScanProcessed(r.stamp);
    Publish(&r);
  }

  // The visual worker's thread: a link between frame stamps, onto the graph
  // nodes of the scans nearest them (their insertions are queued already).
  void OnVisualLink(const rgbd::VisualLink& l) {
    std::optional<ScanTrajectory::NodeLink> link;
    {
      std::lock_guard<std::mutex> lock(trajectory_mutex);
      link = trajectory.BetweenNodes(l.stamp_from, l.stamp_to, l.from_from_to);
    }
    if (link) global_queue.Push(RelativeItem{*link, l.translation_sigma, l.rotation_sigma, l.huber_scale});
  }

  // Builds and publishes the snapshot that follows a scan (or, with null,
  // refreshes the last one after global work).
  void Publish(const LocalResult* r) {
    auto snapshot = std::make_shared<SlamSnapshot>();
    snapshot->sequence = ++sequence;
    const std::shared_ptr<const GlobalState> g = GlobalStateNow();
    snapshot->global = g;
    const Rigid2 map_from_local = g->map_from_local;
    if (r != nullptr) {
      stamp = r->stamp;
      match_score = r->score;
      // Mapping is "lost" while scans match nothing and ride on odometry.
      tracking = r->used_odometry && r->score >= 0.0 ? TrackingState::kLost : TrackingState::kTracking;
      local_from_base = r->local_from_base;
      odom_from_base = r->odom_from_base;
      base_from_laser = r->base_from_laser;
      scan_in_laser = r->returns;
    }
    snapshot->mode = options.resume ? SlamMode::kContinueMapping : SlamMode::kMapping;
    snapshot->stamp = stamp;
    snapshot->match_score = match_score;
    snapshot->tracking = tracking;
    snapshot->map_from_base = map_from_local * local_from_base;
    snapshot->map_from_odom = snapshot->map_from_base * odom_from_base.inverse();
    snapshot->map_from_laser = snapshot->map_from_base * base_from_laser;
    snapshot->scan_in_map.reserve(scan_in_laser.size());
    for (const Eigen::Vector2d& p : scan_in_laser) snapshot->scan_in_map.push_back(snapshot->map_from_laser * p);

    // Nodes global SLAM has not placed yet ride on map_from_local.
    while (!recent_nodes.empty() && recent_nodes.front().id <= g->last_node) recent_nodes.pop_front();
    for (const NodePose& n : recent_nodes) snapshot->recent_nodes.push_back({n.id, n.stamp, map_from_local * n.map_from_base});

    snapshot->submaps = Submaps(*g);
    {
      std::lock_guard<std::mutex> lock(map_mutex);
      snapshot->map = map;
      snapshot->map_version = map_version;
    }
    FillStats(*g, r, snapshot.get());
    std::shared_ptr<const SlamSnapshot> frozen = std::move(snapshot);
    {
      std::lock_guard<std::mutex> lock(snapshot_mutex);
      latest = frozen;
    }
    if (on_snapshot) on_snapshot(frozen);
  }

  std::vector<SubmapSlice> Submaps(const GlobalState& g) {
    std::map<int, Rigid2> map_from_submap(g.submaps.begin(), g.submaps.end());
    // Global SLAM trims submaps newer ones cover: a finished submap it no
    // longer lists, older than one it does, is gone (and its memory with it).
    const int newest_known = g.submaps.empty() ? -1 : g.submaps.back().first;
    for (auto it = finished_submaps.begin(); it != finished_submaps.end();) {
      it = it->first < newest_known && map_from_submap.count(it->first) == 0 ? finished_submaps.erase(it) : std::next(it);
    }
    std::vector<SubmapSlice> out;
    auto place = [&](int id, const Submap& submap) {
      const auto it = map_from_submap.find(id);
      // A submap global SLAM does not know yet is where local SLAM put it.
      return it != map_from_submap.end() ? it->second * submap.local_from_submap().inverse() : g.map_from_local;
    };
    for (const auto& [id, submap] : finished_submaps) {
      // Aliasing pointer: the slice shares the finished submap's grid.
      out.push_back({id, submap->num_insertions(), true, place(id, *submap),
                     std::shared_ptr<const ProbabilityGrid>(submap, &submap->grid(0))});
    }
    for (const ActiveSubmap& a : local.active_submaps()) {
      ActiveCopy& copy = active_copies[a.id];
      if (!copy.grid || copy.version != a.submap->num_insertions()) {
        copy.grid = std::make_shared<const ProbabilityGrid>(a.submap->grid(0).CopyForReading());
        copy.version = a.submap->num_insertions();
      }
      out.push_back({a.id, copy.version, false, place(a.id, *a.submap), copy.grid});
    }
    for (auto it = active_copies.begin(); it != active_copies.end();) {
      it = finished_submaps.count(it->first) != 0 ? active_copies.erase(it) : std::next(it);
    }
    return out;
  }

  void FillStats(const GlobalState& g, const LocalResult* r, SlamSnapshot* s) {
    const LocalStats& l = local.stats();
    SnapshotStats& st = s->stats;
    st.scans = l.scans;
    st.nodes = l.nodes;
    st.submaps = l.submaps;
    st.correlative_searches = l.correlative_searches;
    st.rejected_matches = l.rejected_matches;
    st.degenerate_matches = l.degenerate_matches;
    st.recoveries_held_along_weak_axis = l.recoveries_held_along_weak_axis;
    st.degenerate_nodes_unsearched = g.stats.degenerate_nodes_unsearched;
    st.loop_searches = g.stats.loop_searches;
    st.loop_closures = g.stats.loop_closures;
    st.global_searches = g.stats.global_searches;
    st.global_closures = g.stats.global_closures;
    st.rejected_closures = g.stats.rejected_closures;
    st.tracking_breaks = l.tracking_breaks;
    st.optimizations = g.stats.optimizations;
    st.trimmed_submaps = g.stats.trimmed_submaps;
    st.last_optimization_seconds = g.stats.last_optimization_seconds;
    st.global_queue = static_cast<int>(global_queue.size());
    st.dropped_readings = pipeline.dropped();
    st.visual_constraints = g.stats.visual_constraints;
    if (visual) {
      const VisualWorkerStats v = visual->stats();
      st.camera_frames = static_cast<int>(v.frames);
      st.camera_keyframes = v.linker.keyframes;
      st.camera_links = v.linker.links;
      st.camera_failures = v.linker.failures;
      st.camera_frames_dropped = v.dropped;
    }
    if (r == nullptr) return;
    const Clock::time_point now = Clock::now();
    if (const std::optional<double> ms = arrivals.Take(r->stamp, now)) {
      st.latency_ms = *ms;
      latency.Add(st.latency_ms);
      st.latency_p99_ms = latency.Percentile(0.99);
    }
    st.scans_per_second = rate.Tick(now);
  }

  // ---- global worker --------------------------------------------------------
  void GlobalLoop() {
    NameCurrentThread("slam-global");
    if (options.lower_worker_priority) LowerCurrentThreadPriority(10);
    GlobalItem item;
    int since_publish = 0;
    while (global_queue.Pop(&item)) {
      if (auto* insertion = std::get_if<InsertionResult>(&item)) {
        const int optimizations = global.stats().optimizations;
        global.AddInsertion(*insertion);
        // Node poses move only when the graph is optimised; in between, new
        // nodes are placed by local SLAM. Publish then, and now and again.
        if (global.stats().optimizations != optimizations || ++since_publish >= 10) {
          PublishGlobalState();
          since_publish = 0;
        }
      } else if (auto* optimize = std::get_if<OptimizeItem>(&item)) {
        global.Optimize(optimize->iterations);
        PublishGlobalState();
      } else if (auto* request = std::get_if<ExportItem>(&item)) {
        request->done->set_value(global.Export());
      } else if (auto* relative = std::get_if<RelativeItem>(&item)) {
        global.AddRelativeConstraint(relative->link.from, relative->link.to, relative->link.from_from_to,
                                     relative->translation_sigma, relative->rotation_sigma, relative->huber_scale);
      } else {
        PublishGlobalState();
        std::get<Barrier>(item)->set_value();
      }
    }
  }

  void PublishGlobalState() {
    auto state = std::make_shared<const GlobalState>(global.State());
    std::lock_guard<std::mutex> lock(global_mutex);
    global_state = std::move(state);
  }

  std::shared_ptr<const GlobalState> GlobalStateNow() const {
    std::lock_guard<std::mutex> lock(global_mutex);
    return global_state;
  }

  // ---- map worker -----------------------------------------------------------
  void MapLoop() {
    NameCurrentThread("slam-map");
    if (options.lower_worker_priority) LowerCurrentThreadPriority(10);
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(std::max(0.0, options.map_period_seconds)));
    // Composing a large building's map takes tens of milliseconds: waiting
    // four times as long as the last one took keeps this worker to a fifth
    // of a core, whatever the map's size (on one core, the sensor path and
    // global SLAM keep the rest).
    Clock::duration wait = period;
    std::uint64_t composed_sequence = 0;
    Clock::time_point last_release = Clock::now();
    for (;;) {
      std::shared_ptr<const SlamSnapshot> snapshot;
      {
        std::unique_lock<std::mutex> lock(map_mutex);
        map_wake.wait_for(lock, wait, [this] { return stopping; });
        if (stopping) return;
      }
      snapshot = LatestSnapshot();
      if (!snapshot || snapshot->sequence == composed_sequence || !SubmapsChanged(*snapshot)) continue;
      composed_sequence = snapshot->sequence;
      const Clock::time_point start = Clock::now();
      auto composed = std::make_shared<const OccupancyGrid>(ComposeSubmaps(snapshot->submaps, config.map_resolution));
      wait = std::max(period, 4 * (Clock::now() - start));
      {
        std::lock_guard<std::mutex> lock(map_mutex);
        map = std::move(composed);
        ++map_version;
      }
      // Free pages go back to the system now and again (with
      // UseOneAllocatorArena: bounded memory over hours).
      if (Clock::now() - last_release > std::chrono::seconds(10)) {
        ReleaseFreeMemory();
        last_release = Clock::now();
      }
    }
  }

  // True when a submap's cells or pose differ from what the map was composed of.
  bool SubmapsChanged(const SlamSnapshot& s) {
    std::vector<std::tuple<int, int, double, double, double>> key;
    key.reserve(s.submaps.size());
    for (const SubmapSlice& m : s.submaps) {
      key.emplace_back(m.id, m.version, m.map_from_grid.x, m.map_from_grid.y, m.map_from_grid.theta);
    }
    if (key == composed_key) return false;
    composed_key = std::move(key);
    return true;
  }

  std::shared_ptr<const SlamSnapshot> LatestSnapshot() const {
    std::lock_guard<std::mutex> lock(snapshot_mutex);
    return latest;
  }

  void RunOnLocalThread(LocalItem item) { local_queue.Push(std::move(item)); }

  SlamConfig config;
  OnlineSlamOptions options;
  SnapshotCallback on_snapshot;

  // Local thread only.
  LocalSlam local;
  SensorPipeline pipeline;
  ScanArrivals arrivals;
  std::map<int, std::shared_ptr<const Submap>> finished_submaps;
  struct ActiveCopy {
    int version = -1;
    std::shared_ptr<const ProbabilityGrid> grid;
  };
  std::map<int, ActiveCopy> active_copies;
  std::deque<NodePose> recent_nodes;  // map_from_base holds local_from_base here
  int last_node = -1;
  Rigid2 last_node_local, local_from_base, odom_from_base, base_from_laser;
  std::vector<Eigen::Vector2d> scan_in_laser;
  double stamp = 0.0, match_score = -1.0;
  TrackingState tracking = TrackingState::kInitializing;
  std::uint64_t sequence = 0;
  LatencyWindow latency{1000};
  RateMeter rate{std::chrono::seconds(3)};

  // Global worker only (state published through global_state).
  GlobalSlam global;

  WorkQueue<LocalItem> local_queue;
  WorkQueue<GlobalItem> global_queue;

  mutable std::mutex global_mutex;
  std::shared_ptr<const GlobalState> global_state;  // guarded by global_mutex

  mutable std::mutex snapshot_mutex;
  std::shared_ptr<const SlamSnapshot> latest;  // guarded by snapshot_mutex

  mutable std::mutex trajectory_mutex;
  ScanTrajectory trajectory;  // guarded by trajectory_mutex

  std::mutex map_mutex;
  std::condition_variable map_wake;
  bool stopping = false;                     // guarded by map_mutex
  std::shared_ptr<const OccupancyGrid> map;  // guarded by map_mutex
  std::uint64_t map_version = 0;             // guarded by map_mutex
  std::vector<std::tuple<int, int, double, double, double>> composed_key;  // map thread only

  std::thread local_thread, global_thread, map_thread;
  std::unique_ptr<VisualWorker> visual;  // last: stopped before what its callbacks use
};

OnlineSlam::OnlineSlam(const SlamConfig& config, SnapshotCallback on_snapshot, const OnlineSlamOptions& options) {
  config.Validate();  // before anything is sized from it or a thread starts
  UseOneAllocatorArena();  // bounded memory over hours (thread_util.h)
  impl_ = std::make_unique<Impl>(config, std::move(on_snapshot), options);
}

OnlineSlam::~OnlineSlam() = default;

void OnlineSlam::AddOdometry(const OdometryReading& reading) { impl_->RunOnLocalThread(reading); }

void OnlineSlam::AddScan(const LaserScan& scan, const Rigid2& base_from_laser) {
  impl_->RunOnLocalThread(TimedScan{scan, base_from_laser, Clock::now()});
}

void OnlineSlam::AddRgbd(const std::shared_ptr<const RgbdFrame>& frame, const Eigen::Isometry3d& base_from_camera) {
  if (impl_->visual) impl_->visual->AddFrame(frame, base_from_camera);
}

void OnlineSlam::WaitForCamera() {
  // Frames a lagging local SLAM cannot place yet wait in the worker's queue;
  // a replay waits for room rather than drop them (10 s: a laser gone silent
  // would leave them waiting for ever).
  if (impl_->visual) impl_->visual->WaitForRoom(std::chrono::seconds(10));
}

void OnlineSlam::Flush() {
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> finished = done->get_future();
  impl_->RunOnLocalThread(FlushItem{done});
  finished.wait();
  // A snapshot that shows global SLAM's final state, published by the local thread.
  auto published = std::make_shared<std::promise<void>>();
  std::future<void> refreshed = published->get_future();
  impl_->RunOnLocalThread(RefreshItem{published});
  refreshed.wait();
}

void OnlineSlam::FinishTrajectory() {
  Flush();
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> optimized = done->get_future();
  impl_->global_queue.Push(OptimizeItem{impl_->config.final_optimize_iterations});
  impl_->global_queue.Push(done);
  optimized.wait();
  Flush();
}

std::shared_ptr<const SlamSnapshot> OnlineSlam::LatestSnapshot() const { return impl_->LatestSnapshot(); }

SlamMode OnlineSlam::mode() const {
  return impl_->options.resume ? SlamMode::kContinueMapping : SlamMode::kMapping;
}

MapArchive OnlineSlam::ExportMap() {
  FinishTrajectory();
  auto graph = std::make_shared<std::promise<MapArchive>>();
  std::future<MapArchive> exported = graph->get_future();
  impl_->global_queue.Push(ExportItem{graph});
  auto active = std::make_shared<std::promise<std::vector<ArchivedSubmap>>>();
  std::future<std::vector<ArchivedSubmap>> copies = active->get_future();
  impl_->RunOnLocalThread(ActiveExportItem{active});
  MapArchive archive = exported.get();
  // Submaps still receiving scans: their grids as local SLAM holds them now.
  for (ArchivedSubmap& copy : copies.get()) {
    for (ArchivedSubmap& s : archive.submaps) {
      if (s.id != copy.id || !s.cells.empty()) continue;
      s.num_insertions = copy.num_insertions;
      s.limits = copy.limits;
      s.cells = std::move(copy.cells);
    }
  }
  // A submap global SLAM placed but nobody filled (cannot happen after the
  // flush above, but a saved map must never hold an empty grid).
  archive.submaps.erase(std::remove_if(archive.submaps.begin(), archive.submaps.end(),
                                       [](const ArchivedSubmap& s) { return s.cells.empty(); }),
                        archive.submaps.end());
  if (const auto s = LatestSnapshot()) archive.last_map_from_base = s->map_from_base;
  return archive;
}

std::vector<TrajectoryPose> OnlineSlam::Trajectory() const {
  const std::shared_ptr<const GlobalState> g = impl_->GlobalStateNow();
  std::map<int, Rigid2> nodes;
  for (const NodePose& n : g->nodes) nodes.emplace_hint(nodes.end(), n.id, n.map_from_base);
  for (const NodePose& n : *g->trimmed_nodes) nodes.emplace(n.id, n.map_from_base);
  std::lock_guard<std::mutex> lock(impl_->trajectory_mutex);
  return impl_->trajectory.Poses(
      [&nodes](int id) -> std::optional<Rigid2> {
        const auto it = nodes.find(id);
        if (it == nodes.end()) return std::nullopt;
        return it->second;
      },
      g->map_from_local);
}

OccupancyGrid OnlineSlam::BuildMap() const {
  const std::shared_ptr<const SlamSnapshot> s = impl_->LatestSnapshot();
  if (!s) return {};
  return ComposeSubmaps(s->submaps, impl_->config.map_resolution);
}

}  // namespace classmate::slam

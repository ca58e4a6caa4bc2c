#include "cli/slam_online.h"

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "cli/beam_model_file.h"
#include "engine/io/log_replay.h"
#include "engine/io/session_reader.h"
#include "engine/localization/particle_localizer.h"
#include "engine/slam/map_files.h"
#include "engine/slam/map_localizer.h"
#include "engine/slam/online_slam.h"

namespace classmate::cli {
namespace {

// Resident set size of this process, MiB (/proc/self/statm).
// Bytes the allocator has handed out and not taken back (glibc): RSS minus
// this is what fragmentation and free lists hold.
double HeapInUseMib() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd) / (1024.0 * 1024.0);
}

double ResidentMib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// What the snapshots said while the log streamed.
struct Recorder {
  std::mutex mutex;
  std::vector<double> latencies;
  std::map<double, Rigid2> poses;  // map_from_base as estimated at each scan
  std::size_t snapshots = 0, tracked = 0;

  std::function<void(const std::shared_ptr<const slam::SlamSnapshot>&)> forward;  // set before the engine starts

  void operator()(const std::shared_ptr<const slam::SlamSnapshot>& s) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++snapshots;
      if (s->stats.latency_ms > 0.0) latencies.push_back(s->stats.latency_ms);
      if (s->tracking == slam::TrackingState::kTracking) ++tracked;
      poses[s->stamp] = s->map_from_base;
    }
    if (forward) forward(s);
  }
};

std::unique_ptr<slam::SlamRuntime> MakeEngine(const slam::SlamConfig& config, const OnlineRunOptions& options,
                                              Recorder* recorder) {
  auto callback = [recorder](const std::shared_ptr<const slam::SlamSnapshot>& s) { (*recorder)(s); };
  if (!options.localize.empty()) {
    const slam::LoadedMap map = slam::LoadMapFile(options.localize);
    if (options.localizer != "matcher") {
      localization::ParticleLocalizerOptions mcl;
      mcl.mcl.model = options.localizer == "amcl" ? localization::ObservationModel::kAmcl
                                                  : localization::ObservationModel::kLaser;
      mcl.initial_map_from_base = options.map_from_base_at_start;
      mcl.collator_window = config.collator_window;
      if (!options.beam_model.empty()) mcl.mcl.beam = ReadBeamModelFile(options.beam_model, mcl.mcl.beam);
      return std::make_unique<localization::ParticleLocalizer>(map.grid, callback, mcl);
    }
    slam::LocalizerOptions localizer;
    localizer.initial_map_from_base = options.map_from_base_at_start;
    return std::make_unique<slam::MapLocalizer>(config, map.grid, callback, localizer);
  }
  slam::OnlineSlamOptions online;
  if (!options.resume.empty()) {
    const slam::LoadedMap map = slam::LoadMapFile(options.resume);
    if (!map.archive) throw std::runtime_error(options.resume + ": not a native map (.cmap): cannot continue mapping");
    online.resume = map.archive;
    online.map_from_base_at_start = map.archive->last_map_from_base;
  }
  if (options.map_from_base_at_start) online.map_from_base_at_start = *options.map_from_base_at_start;
  online.camera = options.camera_links && !options.frames_session.empty();
  return std::make_unique<slam::OnlineSlam>(config, callback, online);
}

// The session's RGB-D frames, read as the replay reaches their stamps (a
// 2-hour session's frames do not fit in memory), for the engine and the 3D map.
class FrameFeed {
 public:
  explicit FrameFeed(const std::string& path) : reader_(path) {
    const std::optional<Eigen::Isometry3d> base_from_camera = io::BaseFromCamera(reader_.meta());
    if (!reader_.meta().laser_from_camera || !base_from_camera)
      throw std::runtime_error(path + ": the session does not give the camera's mount");
    laser_from_camera_ = *reader_.meta().laser_from_camera;
    base_from_camera_ = *base_from_camera;
    Read();
  }
  const io::SessionMeta& meta() const { return reader_.meta(); }
  void SetSinks(slam::OnlineSlam* engine, cloud::CloudMapper* mapper) {
    engine_ = engine;
    mapper_ = mapper;
  }
  /// Hands every frame stamped up to `stamp` on; `lossless`: waits for the
  /// engine and the mapper to take each (a replay as fast as it can), else
  /// they drop what they cannot keep up with, as live.
  void Until(double stamp, bool lossless) {
    while (pending_ && pending_->stamp <= stamp) {
      std::shared_ptr<const RgbdFrame> frame = std::move(pending_);
      if (engine_ != nullptr) {
        if (lossless) engine_->WaitForCamera();
        engine_->AddRgbd(frame, base_from_camera_);
      }
      if (mapper_ != nullptr) {
        // The engine's first snapshot places the frames after the first scan.
        if (lossless && scan_fed_ && !have_snapshot_) have_snapshot_ = mapper_->WaitForSnapshot(std::chrono::seconds(10));
        if (lossless) mapper_->WaitForRoom();
        mapper_->AddFrame(frame, laser_from_camera_);
      }
      ++frames_;
      Read();
    }
  }
  /// The replay handed the engine a scan.
  void ScanFed() { scan_fed_ = true; }
  std::uint64_t frames() const { return frames_; }
  const std::string& warning() const { return warning_; }

 private:
  // A corrupt or truncated chunk ends the frames there (with a warning), as
  // the log's reader keeps the scans before it: what was read still counts.
  void Read() {
    pending_.reset();
    if (!warning_.empty()) return;
    io::SessionRecord record;
    try {
      while (reader_.Next(&record)) {
        if (record.type != io::SessionChunk::kRgbd) continue;
        pending_ = std::make_shared<RgbdFrame>(std::move(record.frame));
        return;
      }
    } catch (const io::SessionError& e) {
      warning_ = e.what();
    }
  }
  io::SessionReader reader_;
  slam::OnlineSlam* engine_ = nullptr;
  cloud::CloudMapper* mapper_ = nullptr;
  Eigen::Isometry3d laser_from_camera_, base_from_camera_;
  std::shared_ptr<RgbdFrame> pending_;
  std::uint64_t frames_ = 0;
  bool scan_fed_ = false, have_snapshot_ = false;
  std::string warning_;
};

}  // namespace

OnlineRunResult RunOnline(const io::LogData& log, const slam::SlamConfig& config, const Rigid2& base_from_laser,
                          const OnlineRunOptions& options) {
  OnlineRunResult result;
  Recorder recorder;
  // The console's composition: the 3D map sees every snapshot after the
  // recorder (gui/console_controller.cc).
  std::unique_ptr<cloud::CloudMapper> mapper;
  std::unique_ptr<FrameFeed> frames;
  if (!options.frames_session.empty() && options.localize.empty()) {
    frames = std::make_unique<FrameFeed>(options.frames_session);
    if (options.cloud) {
      cloud::CloudMapperOptions cloud_options;
      if (frames->meta().lidar_height) cloud_options.laser_height = *frames->meta().lidar_height;
      mapper = std::make_unique<cloud::CloudMapper>([](std::shared_ptr<const cloud::CloudSnapshot>) {}, cloud_options);
      recorder.forward = [m = mapper.get()](const std::shared_ptr<const slam::SlamSnapshot>& s) { m->OnSnapshot(s); };
    }
  } else if (options.cloud) {
    throw std::runtime_error("the 3D map is built while mapping, from a session's frames");
  }
  std::unique_ptr<slam::SlamRuntime> engine = MakeEngine(config, options, &recorder);
  result.mode = engine->mode();
  if (frames) {
    auto* mapping = dynamic_cast<slam::OnlineSlam*>(engine.get());
    frames->SetSinks(options.camera_links ? mapping : nullptr, mapper.get());
  }

  const auto start = std::chrono::steady_clock::now();
  const double first = std::min(log.scans.empty() ? 0.0 : log.scans.front().stamp,
                                log.odometry.empty() ? 1e300 : log.odometry.front().stamp);
  // Paced: each reading is handed over when its stamp falls due.
  auto wait_for = [&](double stamp) {
    if (options.realtime_factor <= 0.0) return;
    const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>((stamp - first) / options.realtime_factor));
    std::this_thread::sleep_until(due);
  };
  std::ofstream memory_log;
  if (!options.memory_log.empty()) {
    memory_log.open(options.memory_log, std::ios::trunc);
    if (!memory_log) throw std::runtime_error(options.memory_log + ": cannot write the memory log");
    memory_log << "# data_s rss_mib nodes submaps trimmed_submaps global_queue graph_nodes constraints global_busy_s heap_mib"
               << (mapper ? " cloud_points keyframe_points cloud_keyframes landmark_keyframes frames_dropped" : "") << "\n";
  }
  double next_sample = first;
  auto sample = [&](double stamp) {
    if (!memory_log.is_open() || stamp < next_sample) return;
    next_sample = stamp + options.memory_log_period;
    const auto s = engine->LatestSnapshot();
    memory_log << stamp - first << " " << ResidentMib() << " " << (s ? s->stats.nodes : 0) << " "
               << (s ? s->stats.submaps - s->stats.trimmed_submaps : 0) << " " << (s ? s->stats.trimmed_submaps : 0)
               << " " << (s ? s->stats.global_queue : 0);
    const slam::GlobalStats* g = s && s->global ? &s->global->stats : nullptr;
    memory_log << " " << (g ? g->nodes : 0) << " " << (g ? g->constraints : 0) << " " << (g ? g->busy_seconds : 0.0)
               << " " << HeapInUseMib();
    if (mapper) {
      // The cloud as last published (it is published when it changes); the
      // landmarks' keyframes as kept now (they grow while the cloud is full).
      const auto c = mapper->Latest();
      memory_log << " " << (c ? c->stats.points : 0) << " " << (c ? c->stats.keyframe_points : 0) << " "
                 << (c ? c->stats.keyframes : 0) << " " << mapper->LandmarkKeyframes().size() << " "
                 << (c ? c->frames_dropped : 0);
    }
    memory_log << std::endl;
  };
  io::ReplayInStampOrder(
      log,
      [&](const OdometryReading& o) {
        wait_for(o.stamp);
        engine->AddOdometry(o);
        if (mapper) mapper->AddOdometry(o);
        // After the odometry that brackets them: the mapper places a frame
        // by the odometry at its stamp.
        if (frames) frames->Until(o.stamp, options.realtime_factor <= 0.0);
        return true;
      },
      [&](const LaserScan& scan) {
        wait_for(scan.stamp);
        engine->AddScan(scan, base_from_laser);
        if (mapper) mapper->AddScan(scan, base_from_laser);
        if (frames) frames->ScanFed();
        sample(scan.stamp);
        return true;
      });

  if (auto* mapping = dynamic_cast<slam::OnlineSlam*>(engine.get())) {
    if (!options.save_map.empty()) {
      slam::SaveMapFiles(mapping->ExportMap(), options.save_map);  // includes the final optimisation
    } else {
      mapping->FinishTrajectory();
    }
    result.trajectory = mapping->Trajectory();
    result.map = mapping->BuildMap();
  } else {
    engine->Flush();
    std::lock_guard<std::mutex> lock(recorder.mutex);
    for (const auto& [stamp, pose] : recorder.poses) result.trajectory.push_back({stamp, pose});
  }
  if (const auto last = engine->LatestSnapshot()) result.stats = last->stats;
  engine.reset();  // joins its threads: the recorder is not called any more
  if (mapper) {
    mapper->Flush();  // places what is queued at the final snapshot's poses
    result.cloud = mapper->Latest();
  }
  if (frames) {
    result.frames = frames->frames();
    result.frames_warning = frames->warning();
  }
  result.snapshots = recorder.snapshots;
  result.tracked_scans = recorder.tracked;
  std::vector<double>& latencies = recorder.latencies;
  if (!latencies.empty()) {
    std::sort(latencies.begin(), latencies.end());
    auto at = [&](double q) { return latencies[static_cast<std::size_t>(q * static_cast<double>(latencies.size() - 1))]; };
    result.latency_p50_ms = at(0.5);
    result.latency_p99_ms = at(0.99);
    result.latency_max_ms = latencies.back();
  }
  return result;
}

}  // namespace classmate::cli

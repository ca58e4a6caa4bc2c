#include "engine/experiment/localization_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/experiment/free_space.h"
#include "engine/localization/visual_landmarks.h"
#include "engine/sim/route_driver.h"

namespace classmate::experiment {
namespace {

using localization::MonteCarloLocalizer;
using localization::ObservationModel;
constexpr double kDegree = M_PI / 180.0;

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i =
      std::min(v.size() - 1,
               static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5)));
  return v[i];
}

// The four error sources of seed 000 raised above a good LiDAR's, so that
// each shows in every scan (docs/localization.md gives the numbers).
void RaiseErrors(sim::LidarProfile* lidar) {
  lidar->range_noise_stddev = 0.01;
  lidar->short_return_probability = 0.02;
  lidar->opaque_failure_probability = 0.01;
  lidar->random_return_probability = 0.01;
}

// One filter and what is recorded of it.
struct Tracked {
  std::unique_ptr<MonteCarloLocalizer> filter;
  double horizon = 0.0;  ///< 0: every observation
  double last_scan = -1e9, last_frame = -1e9;
  std::vector<double> position_errors, heading_errors, update_ms;
  std::optional<double> localized_at;  ///< global / kidnap: first converged and correct
  bool global = false;
  bool tracking = false;  ///< the model's tracking filter (observes every scan, runs on after the kidnapping)
  double particles = 0.0;  ///< summed over the scored scans
  int scored = 0;
};

struct ModelFilters {
  ObservationModel model;
  Tracked track, global;
  std::array<Tracked, 4> interval;
};

class RunFeed : public sim::SensorSink {
 public:
  RunFeed(std::vector<ModelFilters>* filters, const Rigid2& map_from_world,
          const LocalizationOptions& options)
      : filters_(filters), map_from_world_(map_from_world), options_(options) {
    for (const ModelFilters& m : *filters_) camera_ |= m.track.filter->uses_camera();
  }

  void OnOdometry(const OdometryReading& odom) override {
    ForEach([&](Tracked& t) { t.filter->AddOdometry(odom); });
  }

  void OnScan(const LaserScan& scan, const ScanTruth& truth) override {
    const Rigid2 here = map_from_world_ * truth.map_from_base;
    if (have_last_) distance += std::hypot(here.x - last_truth_.x, here.y - last_truth_.y);
    last_truth_ = here;
    have_last_ = true;
    const double t = scan.stamp;
    ForEach([&](Tracked& f) {
      if (kidnapped_ && !f.tracking)
        return;                    // after the kidnapping only the tracking filters run on
      if (f.localized_at) return;  // localized again after the kidnapping, or globally: done
      if (f.global && t > options_.global_horizon) return;
      if (f.horizon > 0.0 && t - f.last_scan < f.horizon - 1e-6) {
        f.filter->AdvanceTo(t);  // between observations: odometry alone
      } else {
        f.last_scan = t;
        f.filter->AddScan(scan, base_from_laser);
        if (f.horizon == 0.0 && !f.global && !kidnapped_)
          f.update_ms.push_back(f.filter->stats().last_update_ms);
      }
      const localization::PoseEstimate e = f.filter->Estimate();
      const double position = std::hypot(e.pose.x - here.x, e.pose.y - here.y);
      const double heading = std::abs(NormalizeAngle(e.pose.theta - here.theta)) / kDegree;
      if (f.global || kidnapped_) {
        const double since = f.global ? t : t - kidnap_time_;
        const double limit = f.global ? options_.global_horizon : options_.recover_within;
        if (since <= limit && e.converged && position <= options_.correct_position &&
            heading <= options_.correct_heading) {
          f.localized_at = since;
        }
        return;
      }
      if (t < options_.settle) return;
      f.particles += e.particles;
      ++f.scored;
      f.position_errors.push_back(position);
      f.heading_errors.push_back(heading);
    });
  }

  void OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) override {
    (void)truth;
    if (!camera_) return;
    const auto start = std::chrono::steady_clock::now();
    const localization::FrameFeatures features =
        localization::ExtractFeatures(frame, options_.mcl.features);
    features_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    ForEach([&](Tracked& f) {
      if (!f.filter->uses_camera() || f.localized_at || (kidnapped_ && !f.tracking)) return;
      if (f.global && frame.stamp > options_.global_horizon) return;
      if (f.horizon > 0.0 && frame.stamp - f.last_frame < f.horizon - 1e-6) return;
      f.last_frame = frame.stamp;
      f.filter->AddFeatures(features);
    });
  }

  /// The robot was carried away now: from here on only the tracking
  /// filters run, each until it is localized again.
  void Kidnapped(double t) {
    kidnapped_ = true;
    kidnap_time_ = t;
  }

  Rigid2 base_from_laser;
  double distance = 0.0;
  std::vector<double> features_ms;

 private:
  template <typename F>
  void ForEach(F&& f) {
    for (ModelFilters& m : *filters_) {
      f(m.track);
      f(m.global);
      for (Tracked& i : m.interval) f(i);
    }
  }

  std::vector<ModelFilters>* filters_;
  Rigid2 map_from_world_;
  const LocalizationOptions& options_;
  bool camera_ = false, kidnapped_ = false, have_last_ = false;
  double kidnap_time_ = 0.0;
  Rigid2 last_truth_;
};

// Random goals reachable from `start`, each at least 1.5 m from the one before.
std::vector<Eigen::Vector2d> RandomRoute(const FreeSpace& space,
                                         const std::vector<Eigen::Vector2d>& cells,
                                         const Eigen::Vector2d& start, std::mt19937_64* rng) {
  std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
  std::vector<Eigen::Vector2d> route;
  Eigen::Vector2d here = start;
  for (int tries = 0; tries < 2000 && route.size() < 12; ++tries) {
    const Eigen::Vector2d p = cells[pick(*rng)];
    if ((p - here).norm() < 1.5 || !space.Connected(p, start)) continue;
    route.push_back(p);
    here = p;
  }
  return route;
}

}  // namespace

LocalizationReport RunLocalizationExperiment(const world::World& world,
                                             const sim::SimConfig& sim_config,
                                             const slam::SlamConfig& slam,
                                             const LocalizationOptions& options) {
  if (options.runs < 1 || !(options.duration > 0.0) || options.models.empty()) {
    throw std::invalid_argument("localization experiment: runs, duration and models must be given");
  }
  const auto wall_start = std::chrono::steady_clock::now();
  // Mapping: the laser map by SLAM, the landmarks from the frames at the
  // poses SLAM gave them.
  const Eigen::Isometry3d base_from_camera = sim::BaseFromCamera(sim_config);
  struct MappedFrame {
    localization::FrameFeatures features;
    Rigid2 odom_from_base;
  };
  std::vector<MappedFrame> mapped;
  MappingOptions mapping = options.mapping;
  mapping.seed = options.seed;
  mapping.camera = true;
  // Keyframes: a frame once the robot moved 0.15 m or turned 10 degrees
  // since the last one (a landmark is then seen from a few places, not from
  // one place a hundred times).
  mapping.on_frame = [&](const RgbdFrame& frame, const Rigid2& odom) {
    if (!mapped.empty()) {
      const Rigid2 moved = mapped.back().odom_from_base.inverse() * odom;
      if (std::hypot(moved.x, moved.y) < 0.15 && std::abs(moved.theta) < 10.0 * kDegree) return;
    }
    mapped.push_back({localization::ExtractFeatures(frame, options.mcl.features), odom});
  };
  const MappingResult map = MapWorld(world, sim_config, slam, mapping);
  const double mapping_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  auto landmarks = std::make_shared<localization::LandmarkMap>();
  for (const MappedFrame& f : mapped) {
    const std::optional<Rigid2> pose = PlaceOnMap(map.nodes, f.features.stamp, f.odom_from_base);
    if (pose) landmarks->AddFrame(f.features, Lift(*pose) * base_from_camera);
  }
  landmarks->Finish();

  LocalizationReport report;
  report.runs = options.runs;
  report.landmarks = landmarks->size();
  report.keyframes = mapped.size();
  report.mapping_seconds = mapping_seconds;
  report.map_alignment_rms = map.alignment_rms;
  const Rigid2 map_from_world = map.world_from_map.inverse();

  const sim::ClearanceMap clearance(world, 0.05, 0.04, sim_config.base.body_height);
  const double radius = sim_config.base.footprint_radius;
  const FreeSpace space(clearance, radius + 0.08);
  const std::vector<Eigen::Vector2d> cells = space.FreeCells(radius + 0.2);
  if (cells.empty())
    throw std::runtime_error("localization experiment: the room has no free space");

  std::map<std::string, std::vector<double>> pos, head, ms;
  std::map<std::string, std::array<std::vector<std::pair<double, double>>, 4>>
      interval_rmse;  // (m, distance)
  std::map<std::string, std::vector<double>> converge;
  std::map<std::string, int> converged, recovered, restarts, scored;
  std::map<std::string, double> particles;
  std::vector<double> features_ms;
  double distance = 0.0, children = 0.0;
  for (int run = 0; run < options.runs; ++run) {
    const std::uint64_t run_seed = options.seed * 100003ULL + static_cast<std::uint64_t>(run) + 1;
    std::mt19937_64 rng(run_seed);
    world::World room = world;
    std::uniform_int_distribution<std::size_t> pick(0, cells.size() - 1);
    std::uniform_real_distribution<double> heading(-M_PI, M_PI);
    Eigen::Vector2d start = cells[pick(rng)];
    for (int tries = 0; tries < 1000 && !space.Connected(start, world.robot_start.translation());
         ++tries) {
      start = cells[pick(rng)];
    }
    room.robot_start = Rigid2(start.x(), start.y(), heading(rng));
    sim::SimConfig config = sim_config;
    config.seed = run_seed;
    if (options.raise_errors) RaiseErrors(&config.lidar);
    sim::Simulator simulator(room, config);
    children += static_cast<double>(room.children.size());

    const Rigid2 start_in_map = map_from_world * room.robot_start;
    std::vector<ModelFilters> filters;
    for (ObservationModel model : options.models) {
      localization::MclConfig mcl = options.mcl;
      mcl.model = model;
      mcl.filter.seed = run_seed * 7 + static_cast<std::uint64_t>(model);
      auto make = [&](double horizon) {
        Tracked t;
        t.filter =
            std::make_unique<MonteCarloLocalizer>(map.grid, mcl, landmarks, base_from_camera);
        t.filter->SetPose(start_in_map);
        t.horizon = horizon;
        return t;
      };
      ModelFilters m{model, make(0.0), make(0.0), {}};
      m.track.tracking = true;
      m.global.global = true;
      m.global.filter->StartGlobal();
      for (std::size_t h = 0; h < 4; ++h) m.interval[h] = make(options.horizons[h]);
      filters.push_back(std::move(m));
    }
    RunFeed feed(&filters, map_from_world, options);
    feed.base_from_laser = config.base_from_laser;
    sim::RouteDriver driver(simulator.clearance(), radius, options.speed,
                            sim::Random(run_seed).Fork(7));
    driver.SetRoute(RandomRoute(space, cells, start, &rng));
    simulator.AdvanceTo(0.0, &feed);
    while (simulator.now() < options.duration) {
      sim::Steer(&driver, &simulator);
      simulator.AdvanceTo(simulator.now() + 0.1, &feed);
    }
    const double driven = feed.distance;
    // The kidnapping: carried >= 2 m away, set down facing anywhere; the
    // drive goes on from there.
    const Eigen::Vector2d here = simulator.State().map_from_base.translation();
    Eigen::Vector2d drop = cells[pick(rng)];
    for (int tries = 0;
         tries < 1000 && ((drop - here).norm() < 2.0 || !space.Connected(drop, start)); ++tries) {
      drop = cells[pick(rng)];
    }
    simulator.Carry(Rigid2(drop.x(), drop.y(), heading(rng)));
    driver.SetRoute(RandomRoute(space, cells, drop, &rng));
    feed.Kidnapped(simulator.now());
    while (simulator.now() < options.duration + options.recover_within) {
      sim::Steer(&driver, &simulator);
      simulator.AdvanceTo(simulator.now() + 0.1, &feed);
    }
    distance += driven;
    features_ms.insert(features_ms.end(), feed.features_ms.begin(), feed.features_ms.end());
    for (ModelFilters& m : filters) {
      const std::string name = localization::ModelName(m.model);
      pos[name].insert(pos[name].end(), m.track.position_errors.begin(),
                       m.track.position_errors.end());
      head[name].insert(head[name].end(), m.track.heading_errors.begin(),
                        m.track.heading_errors.end());
      ms[name].insert(ms[name].end(), m.track.update_ms.begin(), m.track.update_ms.end());
      for (std::size_t h = 0; h < 4; ++h) {
        double sq = 0.0;
        for (double e : m.interval[h].position_errors) sq += e * e;
        const double n =
            static_cast<double>(std::max<std::size_t>(1, m.interval[h].position_errors.size()));
        interval_rmse[name][h].emplace_back(std::sqrt(sq / n), driven);
      }
      restarts[name] += m.track.filter->filter().global_restarts();
      particles[name] += m.track.particles;
      scored[name] += m.track.scored;
      if (m.global.localized_at) converge[name].push_back(*m.global.localized_at);
      if (m.global.localized_at && *m.global.localized_at <= options.global_within)
        ++converged[name];
      if (m.track.localized_at) ++recovered[name];
    }
  }
  report.mean_distance_m = distance / options.runs;
  report.mean_children = children / options.runs;
  report.median_features_ms = Percentile(features_ms, 0.5);
  for (ObservationModel model : options.models) {
    const std::string name = localization::ModelName(model);
    ModelReport r;
    r.median_error_m = Percentile(pos[name], 0.5);
    r.p95_error_m = Percentile(pos[name], 0.95);
    r.median_heading_deg = Percentile(head[name], 0.5);
    r.p95_heading_deg = Percentile(head[name], 0.95);
    r.median_update_ms = Percentile(ms[name], 0.5);
    r.p95_update_ms = Percentile(ms[name], 0.95);
    std::size_t far = 0;
    for (double e : pos[name]) far += e > options.correct_position;
    r.lost_share =
        pos[name].empty() ? 0.0 : static_cast<double>(far) / static_cast<double>(pos[name].size());
    for (std::size_t h = 0; h < 4; ++h) {
      // RMSE over all runs (runs weighted alike) and the mean distance per run.
      double sq = 0.0, d = 0.0;
      for (const auto& [rmse, driven] : interval_rmse[name][h]) sq += rmse * rmse, d += driven;
      const double runs = static_cast<double>(interval_rmse[name][h].size());
      r.rmse_m[h] = std::sqrt(sq / runs);
      r.rmse_pct[h] = d > 0.0 ? 100.0 * r.rmse_m[h] / (d / runs) : 0.0;
    }
    r.global_converged = static_cast<double>(converged[name]) / options.runs;
    r.median_converge_s = Percentile(converge[name], 0.5);
    r.kidnap_recovered = static_cast<double>(recovered[name]) / options.runs;
    r.tracking_restarts = restarts[name];
    r.mean_particles = scored[name] > 0 ? particles[name] / scored[name] : 0.0;
    report.models[name] = r;
  }
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return report;
}

}  // namespace classmate::experiment

#include "engine/experiment/detection_experiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "engine/perception/detection_classes.h"
#include "engine/perception/image_truth.h"
#include "engine/perception/recognition_score.h"
#include "engine/sim/route_driver.h"
#include "engine/world/floor_plan.h"

namespace classmate::experiment {
namespace {

using perception::Obstacle;
using world::ObjectClass;

bool IsObstacleClass(ObjectClass c) {
  switch (c) {
    case ObjectClass::kTable:
    case ObjectClass::kChair:
    case ObjectClass::kShelf:
    case ObjectClass::kCubby:
    case ObjectClass::kToy:
    case ObjectClass::kOther:
    case ObjectClass::kChild:
      return true;
    default:
      return false;
  }
}
bool IsStructure(ObjectClass c) { return c == ObjectClass::kWall || c == ObjectClass::kGlass; }

// A static object as points on its footprint (5 cm apart).
struct StaticObject {
  int id = 0;
  ObjectClass cls = ObjectClass::kOther;
  std::vector<Eigen::Vector2d> samples;
};

std::vector<StaticObject> SampleObjects(const world::World& w) {
  std::unordered_map<int, StaticObject> by_id;
  for (const world::Solid& s : w.solids) {
    const ObjectClass cls = w.objects[static_cast<std::size_t>(s.object_id)].cls;
    const bool low = (s.shape == world::Solid::Shape::kBox ? s.box.z_max : s.cylinder.z_max) < 0.04;
    if ((!IsObstacleClass(cls) || low) && !IsStructure(cls)) continue;
    StaticObject& o = by_id[s.object_id];
    o.id = s.object_id;
    o.cls = cls;
    const Eigen::AlignedBox2d b = world::FootprintBounds(s);
    const double step = 0.05;
    bool any = false;
    for (double x = b.min().x(); x <= b.max().x() + 1e-9; x += step) {
      for (double y = b.min().y(); y <= b.max().y() + 1e-9; y += step) {
        if (world::FootprintContains(s, {x, y})) {
          o.samples.emplace_back(x, y);
          any = true;
        }
      }
    }
    if (!any) o.samples.push_back(b.center());  // a thin leg
  }
  std::vector<StaticObject> out;
  for (auto& [id, o] : by_id) out.push_back(std::move(o));
  std::sort(out.begin(), out.end(),
            [](const StaticObject& a, const StaticObject& b) { return a.id < b.id; });
  return out;
}

struct Corridor {
  Rigid2 base_from_map;
  double near, far, half;
  bool Contains(const Eigen::Vector2d& p_map, double grow = 0.0) const {
    const Eigen::Vector2d p = base_from_map * p_map;
    return p.x() >= near - grow && p.x() <= far + grow && std::abs(p.y()) <= half + grow;
  }
};

bool BoxHolds(const Obstacle& o, const Eigen::Vector2d& p, double margin) {
  return p.x() >= o.min.x() - margin && p.x() <= o.max.x() + margin &&
         p.y() >= o.min.y() - margin && p.y() <= o.max.y() + margin;
}
double BoxDistance(const Obstacle& o, const Eigen::Vector2d& p) {
  const double dx = std::max({o.min.x() - p.x(), 0.0, p.x() - o.max.x()});
  const double dy = std::max({o.min.y() - p.y(), 0.0, p.y() - o.max.y()});
  return std::hypot(dx, dy);
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

constexpr double kTrackReach = 0.4;  // m from a child to the track that is its

const char* const kModalities[4] = {"lidar", "rgbd", "fused", "fused_detector"};

struct ObstacleTally {
  ObjectClass cls = ObjectClass::kOther;
  int on_path = 0;
  std::array<int, 4> seen{};
};

class Scorer : public sim::SensorSink {
 public:
  Scorer(const world::World& w, const DetectionOptions& o, double camera_rate_hz,
         perception::PerceptionPipeline* pipeline, perception::ApAccumulator* ap,
         DetectionReport* report)
      : options_(o),
        step_seconds_(o.frame_every / camera_rate_hz),
        pipeline_(pipeline),
        ap_(ap),
        report_(report),
        objects_(SampleObjects(w)) {}

  void OnState(const WorldState& s) override { state_ = s; }
  void OnScan(const LaserScan& scan, const ScanTruth& truth) override {
    pipeline_->AddScan(truth.map_from_laser, scan);
    laser_hits_.clear();
    for (const std::uint16_t id : truth.object_ids) {
      if (id != ScanTruth::kNoObject) laser_hits_.insert(id);
    }
  }
  void OnRgbd(const RgbdFrame& frame, const FrameTruth& truth) override {
    if (frame_counter_++ % options_.frame_every != 0) return;
    const perception::PerceptionStep step = pipeline_->AddFrame(truth.map_from_camera, frame);
    ++report_->frames;
    report_->mapped_dropped += step.mapped_dropped;
    step_ms.push_back(step.total_ms);
    if (pipeline_->has_detector()) detector_ms.push_back(step.detector_ms);
    const double dt = step_seconds_;

    std::unordered_map<int, int> pixels;
    for (const std::uint16_t id : truth.object_ids) {
      if (id != FrameTruth::kNoObject) ++pixels[id];
    }
    auto perceivable = [&](int id) {
      const auto it = pixels.find(id);
      return (it != pixels.end() && it->second >= options_.min_pixels) ||
             laser_hits_.count(static_cast<std::uint16_t>(id)) != 0;
    };
    const Corridor corridor{truth.map_from_base.inverse(), options_.corridor_near,
                            options_.corridor_far, options_.corridor_half_width};
    const std::array<const std::vector<Obstacle>*, 4> reports = {&step.lidar, &step.depth,
                                                                 &step.fused, &step.recognised};

    // On-path obstacles and who saw them.
    for (const StaticObject& o : objects_) {
      if (IsStructure(o.cls) || !perceivable(o.id)) continue;
      if (std::none_of(o.samples.begin(), o.samples.end(),
                       [&](const Eigen::Vector2d& p) { return corridor.Contains(p); }))
        continue;
      ObstacleTally& t = tallies_[o.id];
      t.cls = o.cls;
      ++t.on_path;
      for (std::size_t m = 0; m < 4; ++m) {
        const bool hit =
            std::any_of(reports[m]->begin(), reports[m]->end(), [&](const Obstacle& r) {
              return std::any_of(o.samples.begin(), o.samples.end(), [&](const Eigen::Vector2d& p) {
                return BoxHolds(r, p, options_.match_margin);
              });
            });
        if (hit) ++t.seen[m];
      }
    }
    for (const AgentTruth& a : state_.agents) {
      const Eigen::Vector2d c = a.map_from_agent.translation();
      if (!perceivable(a.object_id)) continue;
      const Eigen::Vector2d local = corridor.base_from_map * c;
      const double dx = std::max({corridor.near - local.x(), 0.0, local.x() - corridor.far});
      const double dy = std::max(0.0, std::abs(local.y()) - corridor.half);
      if (std::hypot(dx, dy) > a.radius) continue;
      ObstacleTally& t = tallies_[a.object_id];
      t.cls = ObjectClass::kChild;
      ++t.on_path;
      for (std::size_t m = 0; m < 4; ++m) {
        const bool hit =
            std::any_of(reports[m]->begin(), reports[m]->end(), [&](const Obstacle& r) {
              return BoxDistance(r, c) <= a.radius + options_.match_margin;
            });
        if (hit) ++t.seen[m];
      }
    }
    // Precision: reports overlapping the corridor.
    for (std::size_t m = 0; m < 4; ++m) {
      for (const Obstacle& r : *reports[m]) {
        const Eigen::Vector2d half = 0.5 * (r.max - r.min).head<2>();
        if (!corridor.Contains(r.centre2d(), half.norm())) continue;
        bool real = false, structure = false;
        for (const StaticObject& o : objects_) {
          const bool hit = std::any_of(
              o.samples.begin(), o.samples.end(),
              [&](const Eigen::Vector2d& p) { return BoxHolds(r, p, options_.match_margin); });
          if (!hit) continue;
          (IsStructure(o.cls) ? structure : real) = true;
          if (real) break;
        }
        for (const AgentTruth& a : state_.agents) {
          if (!real &&
              BoxDistance(r, a.map_from_agent.translation()) <= a.radius + options_.match_margin)
            real = true;
        }
        if (real)
          ++true_reports[m];
        else if (!structure)
          ++false_reports[m];
      }
    }
    // Recognition.
    const std::vector<perception::TruthBox> boxes =
        perception::VisibleBoxes(truth, frame.intrinsics.width, frame.intrinsics.height);
    if (pipeline_->has_detector()) {
      ap_->Add(step.boxes, boxes);
      const Eigen::Vector3d camera = truth.map_from_camera.translation();
      for (const perception::TruthBox& b : boxes) {
        if (b.cls != static_cast<int>(perception::DetectedClass::kChild)) continue;
        const auto agent =
            std::find_if(state_.agents.begin(), state_.agents.end(),
                         [&](const AgentTruth& a) { return a.object_id == b.object_id; });
        if (agent == state_.agents.end()) continue;
        if ((agent->map_from_agent.translation() - camera.head<2>()).norm() > options_.child_range)
          continue;
        ++child_boxes;
        const float thr = pipeline_->detector()->config().score_threshold;
        if (std::any_of(
                step.boxes.begin(), step.boxes.end(), [&](const perception::ImageDetection& d) {
                  return d.cls == b.cls && d.score >= thr && perception::IoU(d.box, b.box) >= 0.5f;
                })) {
          ++child_hits;
        }
      }
    }
    // Tracking: children in view within range, matched as CLEAR MOT does:
    // the track a child had keeps it while still within reach, otherwise
    // the nearest track no other child holds.
    const Eigen::Vector2d robot = truth.map_from_base.translation();
    std::set<int> claimed;
    for (const AgentTruth& a : state_.agents) {
      const Eigen::Vector2d c = a.map_from_agent.translation();
      if (!perceivable(a.object_id) || (c - robot).norm() > options_.child_range) continue;
      const auto last = last_track_.find(a.object_id);
      const Obstacle* best = nullptr;
      double best_d = kTrackReach;
      for (const Obstacle& t : step.tracks) {
        const double d = (t.centre2d() - c).norm();
        if (d > kTrackReach || claimed.count(t.track_id) != 0) continue;
        if (last != last_track_.end() && t.track_id == last->second) {
          best = &t;
          break;
        }
        if (d <= best_d) {
          best_d = d;
          best = &t;
        }
      }
      if (best == nullptr) continue;
      claimed.insert(best->track_id);
      track_seconds += dt;
      if (last != last_track_.end() && last->second != best->track_id) ++switches;
      last_track_[a.object_id] = best->track_id;
      if (a.velocity.norm() >= 0.2) velocity_errors.push_back((best->velocity - a.velocity).norm());
    }
  }

  void EndRun() {
    for (const auto& [id, t] : tallies_) {
      if (t.on_path < 2) continue;
      ++report_->obstacles;
      ++report_->obstacles_by_class[world::ToString(t.cls)];
      for (std::size_t m = 0; m < 4; ++m) {
        if (t.seen[m] >= options_.detected_share * t.on_path) ++detected[m];
      }
      const std::string cls = world::ToString(t.cls);
      ++class_total[cls];
      if (t.seen[3] >= options_.detected_share * t.on_path) ++class_detected[cls];
    }
    tallies_.clear();
    last_track_.clear();
    frame_counter_ = 0;
  }

  std::array<int, 4> detected{}, true_reports{}, false_reports{};
  std::map<std::string, int> class_total, class_detected;
  std::vector<double> step_ms, detector_ms, velocity_errors;
  double track_seconds = 0.0;
  int switches = 0, child_boxes = 0, child_hits = 0;

 private:
  const DetectionOptions& options_;
  double step_seconds_;  // between perception steps
  perception::PerceptionPipeline* pipeline_;
  perception::ApAccumulator* ap_;
  DetectionReport* report_;
  std::vector<StaticObject> objects_;
  WorldState state_;
  std::set<std::uint16_t> laser_hits_;
  std::map<int, ObstacleTally> tallies_;
  std::map<int, int> last_track_;
  int frame_counter_ = 0;
};

}  // namespace

DetectionReport RunDetectionExperiment(const world::World& world, const sim::SimConfig& sim_config,
                                       const DetectionOptions& options) {
  if (options.runs < 1 || options.duration <= 0 || options.frame_every < 1) {
    throw std::invalid_argument(
        "detection experiment: runs, duration and frame_every must be positive");
  }
  const auto t0 = std::chrono::steady_clock::now();
  DetectionReport report;
  std::unique_ptr<perception::YoloDetector> detector;
  if (!options.detector.model_path.empty())
    detector = std::make_unique<perception::YoloDetector>(options.detector);
  perception::PerceptionPipeline pipeline(options.pipeline, std::move(detector));
  if (options.static_map) {
    const auto tm = std::chrono::steady_clock::now();
    const MappingResult mapping = MapWorld(world, sim_config, options.slam, options.mapping);
    pipeline.SetMap(mapping.grid);
    report.static_map = true;
    report.map_alignment_rms = mapping.alignment_rms;
    report.mapping_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - tm).count();
  }
  perception::ApAccumulator ap(perception::kNumClasses);
  Scorer scorer(world, options, sim_config.camera.rate_hz, &pipeline, &ap, &report);
  for (int run = 0; run < options.runs; ++run) {
    const std::uint64_t run_seed = options.seed * 1000003u + static_cast<std::uint64_t>(run);
    sim::Random rng(run_seed);
    world::World room = world;
    sim::SimConfig config = sim_config;
    config.seed = run_seed;
    {
      const sim::ClearanceMap clearance(room, 0.05, 0.04, config.base.body_height);
      const Eigen::AlignedBox2d b = room.Bounds();
      for (int tries = 0; tries < 500; ++tries) {
        const Eigen::Vector2d p(rng.Uniform(b.min().x(), b.max().x()),
                                rng.Uniform(b.min().y(), b.max().y()));
        if (clearance.Clearance(p) > 0.35) {
          room.robot_start = Rigid2(p.x(), p.y(), rng.Uniform(-M_PI, M_PI));
          break;
        }
      }
    }
    sim::Simulator simulator(room, config);
    sim::RouteDriver driver(simulator.clearance(), 0.22, options.speed, rng.Fork(3));
    pipeline.Reset();
    simulator.AdvanceTo(0.0, &scorer);
    while (simulator.now() < options.duration) {
      sim::Steer(&driver, &simulator);
      simulator.AdvanceTo(simulator.now() + 0.1, &scorer);
    }
    scorer.EndRun();
    ++report.runs;
  }
  for (std::size_t m = 0; m < 4; ++m) {
    ModalityScore s;
    s.detected = scorer.detected[m];
    s.true_reports = scorer.true_reports[m];
    s.false_reports = scorer.false_reports[m];
    s.recall = report.obstacles > 0 ? static_cast<double>(s.detected) / report.obstacles : 0.0;
    const int reports = s.true_reports + s.false_reports;
    s.precision = reports > 0 ? static_cast<double>(s.true_reports) / reports : 0.0;
    report.modalities[kModalities[m]] = s;
  }
  for (const auto& [cls, n] : scorer.class_total) {
    report.recall_by_class[cls] = static_cast<double>(scorer.class_detected[cls]) / n;
  }
  if (pipeline.has_detector()) {
    report.map50 = ap.MeanAp();
    for (int c = 0; c < perception::kNumClasses; ++c) {
      if (ap.truths(c) > 0)
        report.ap50[perception::ClassNames()[static_cast<std::size_t>(c)]] = ap.Ap(c);
    }
    report.child_boxes_4m = scorer.child_boxes;
    report.child_recall_4m =
        scorer.child_boxes > 0 ? static_cast<double>(scorer.child_hits) / scorer.child_boxes : 0.0;
  }
  report.id_switches = scorer.switches;
  report.track_seconds = scorer.track_seconds;
  report.id_switches_per_100s =
      scorer.track_seconds > 0 ? 100.0 * scorer.switches / scorer.track_seconds : 0.0;
  report.velocity_error_median = Quantile(scorer.velocity_errors, 0.5);
  report.velocity_error_p95 = Quantile(scorer.velocity_errors, 0.95);
  report.detector_ms_median = Quantile(scorer.detector_ms, 0.5);
  report.detector_ms_p95 = Quantile(scorer.detector_ms, 0.95);
  report.step_ms_median = Quantile(scorer.step_ms, 0.5);
  report.step_ms_p95 = Quantile(scorer.step_ms, 0.95);
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

}  // namespace classmate::experiment

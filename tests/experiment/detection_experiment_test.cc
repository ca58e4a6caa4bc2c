// The detection experiment end to end on a short drive in the classroom:
// every modality is scored, the camera finds what the laser misses, and the
// shipped detector recognises what it sees.

#include "engine/experiment/detection_experiment.h"

#include <gtest/gtest.h>

#include "engine/world/world_loader.h"

namespace classmate::experiment {
namespace {

TEST(DetectionExperiment, ScoresEveryModalityOnAShortDrive) {
  const world::World w =
      world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/playroom.yaml");
  DetectionOptions o;
  o.runs = 1;
  o.duration = 20.0;
  o.seed = 5;
  o.detector.model_path = std::string(CLASSMATE_RESOURCES_DIR) + "/models/classmate_detector.onnx";
  const DetectionReport r = RunDetectionExperiment(w, sim::SimConfig{}, o);
  ASSERT_GE(r.obstacles, 3);
  ASSERT_EQ(r.modalities.size(), 4u);
  const auto& lidar = r.modalities.at("lidar");
  const auto& rgbd = r.modalities.at("rgbd");
  const auto& fused = r.modalities.at("fused");
  const auto& full = r.modalities.at("fused_detector");
  EXPECT_GE(fused.recall, std::max(lidar.recall, rgbd.recall) - 1e-9)
      << "fusion loses nothing either sensor saw";
  EXPECT_GE(full.recall, fused.recall - 1e-9);
  EXPECT_LT(lidar.recall, 1.0) << "the playroom's toys are below the laser";
  for (const auto& [name, m] : r.modalities) {
    EXPECT_GT(m.precision, 0.8) << name;
    EXPECT_GT(m.true_reports, 0) << name;
  }
  EXPECT_GT(r.map50, 0.5);
  EXPECT_GT(r.frames, 50);
  EXPECT_TRUE(r.static_map) << "tracking is given SLAM's map of the empty room";
  EXPECT_LT(r.map_alignment_rms, 0.05);
  EXPECT_GT(r.mapped_dropped, r.frames) << "walls' pieces and mapped legs are not tracked";
}

TEST(DetectionExperiment, RefusesBadOptionsAndBadModels) {
  const world::World w =
      world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml");
  DetectionOptions o;
  o.runs = 0;
  EXPECT_THROW(RunDetectionExperiment(w, sim::SimConfig{}, o), std::invalid_argument);
  o.runs = 1;
  o.detector.model_path = ::testing::TempDir() + "/missing.onnx";
  EXPECT_THROW(RunDetectionExperiment(w, sim::SimConfig{}, o), perception::DetectorError);
}

}  // namespace
}  // namespace classmate::experiment

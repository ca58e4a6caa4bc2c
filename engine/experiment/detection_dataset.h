#pragma once
// Camera frames for training and scoring the detector: the simulated RGB-D
// camera at robot height in a world, from random free poses, with the
// world's children placed at random free spots (many of them in view, near
// and far). Each frame comes with its ground-truth boxes. Deterministic in
// the seed.

#include <cstdint>
#include <functional>
#include <vector>

#include "engine/common/ground_truth.h"
#include "engine/common/sensor_data.h"
#include "engine/perception/image_truth.h"
#include "engine/world/world.h"

namespace classmate::experiment {

struct DatasetFrameOptions {
  int width = 320, height = 240;
  double min_clearance = 0.25;  ///< m: where the robot may stand
  double child_in_view = 0.6;   ///< share of children placed in front of the camera
  /// The camera's mount varies by this much about the default (so the model
  /// does not learn one mount): pitch in degrees, height in metres.
  double pitch_jitter_deg = 5.0, height_jitter = 0.08;
};

using DatasetFrameSink = std::function<void(const RgbdFrame& frame, const FrameTruth& truth,
                                            const std::vector<perception::TruthBox>& boxes)>;

/// Renders `frames` frames of `world` and hands each to `sink`.
void RenderDatasetFrames(const world::World& world, std::uint64_t seed, int frames,
                         const DatasetFrameOptions& options, const DatasetFrameSink& sink);

}  // namespace classmate::experiment

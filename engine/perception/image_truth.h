#pragma once
// Ground-truth boxes in a camera image from the simulator's per-pixel object
// ids: each object of a detected class gets the box around its visible
// pixels. What the training labels and the recognition score both use.

#include <cstdint>
#include <vector>

#include "engine/common/ground_truth.h"

namespace classmate::perception {

/// A box in image pixels, [x0, x1) x [y0, y1).
struct ImageBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  float area() const { return width() * height(); }
};

float IoU(const ImageBox& a, const ImageBox& b);

struct TruthBox {
  ImageBox box;
  int cls = 0;             ///< DetectedClass
  int object_id = 0;       ///< the world object
  int pixels = 0;          ///< visible pixels
  bool truncated = false;  ///< touches the image border
};

struct TruthOptions {
  int min_pixels = 40;    ///< fewer: too little to label
  float min_side = 4.0f;  ///< px, the box's shorter side
};

/// Boxes of the objects of the detector's classes seen in a frame.
std::vector<TruthBox> VisibleBoxes(const FrameTruth& truth, int width, int height,
                                   const TruthOptions& options = {});

}  // namespace classmate::perception

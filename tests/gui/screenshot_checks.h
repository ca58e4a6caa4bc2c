#pragma once
// Checks that a rendered console shows its world. They read pixels only, so a
// blank, black or frozen view fails them.

#include <QImage>
#include <QPoint>
#include <string>
#include <vector>

#include "gui/palette.h"

namespace classmate::gui::testing {

struct CheckResult {
  bool ok = true;
  std::string why;  ///< what failed, for the test log
};

/// True when the pixel is within `tolerance` of the colour in every channel.
bool IsColour(QRgb pixel, Colour colour, int tolerance = 24);

/// Every `wall_pixels` point must look like a wall, every `free_pixels` point
/// must look like free floor. Allows `max_misses` misses per list, for
/// anti-aliased edges.
CheckResult CheckMapPixels(const QImage& shot, const std::vector<QPoint>& wall_pixels,
                           const std::vector<QPoint>& free_pixels, int max_misses = 0);

/// The region must not be one uniform colour: at least `min_colours` distinct
/// colours, with a luminance spread of at least `min_spread` (0..255).
CheckResult CheckNotUniform(const QImage& shot, const QRect& region, int min_colours = 16,
                            int min_spread = 40);

/// How many of the points have a pixel of `colour` (within IsColour's
/// tolerance) within `radius` pixels (a square neighbourhood).
struct PointsOnColour {
  int on = 0;
  int total = 0;
  double fraction() const { return total > 0 ? static_cast<double>(on) / total : 0.0; }
};
PointsOnColour CountPointsOnColour(const QImage& shot, const std::vector<QPoint>& points, Colour colour,
                                   int radius = 1);

/// Pixels of `colour` (within IsColour's tolerance) in the region.
int CountColour(const QImage& shot, const QRect& region, Colour colour);

}  // namespace classmate::gui::testing

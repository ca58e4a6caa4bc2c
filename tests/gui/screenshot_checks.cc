#include "screenshot_checks.h"

#include <QColor>
#include <algorithm>
#include <cstdlib>
#include <set>
#include <sstream>

namespace classmate::gui::testing {

bool IsColour(QRgb p, Colour c, int tolerance) {
  return std::abs(qRed(p) - c.r) <= tolerance && std::abs(qGreen(p) - c.g) <= tolerance &&
         std::abs(qBlue(p) - c.b) <= tolerance;
}

namespace {
// `reach` 1: a sample also hits when a neighbouring pixel has the colour — a
// wall a pixel or two thick on screen (a 40 m corridor in a 440-pixel view)
// is drawn on the pixel beside where its rounded centre line falls.
bool Hits(const QImage& shot, const QPoint& p, Colour c, int reach) {
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const QPoint q(p.x() + dx, p.y() + dy);
      if (shot.rect().contains(q) && IsColour(shot.pixel(q), c)) return true;
    }
  return false;
}

int CountMisses(const QImage& shot, const std::vector<QPoint>& points, Colour c,
                std::ostringstream* why, const char* what, int reach) {
  int misses = 0;
  for (const QPoint& p : points) {
    if (!Hits(shot, p, c, reach)) {
      if (misses++ < 3) {
        const QRgb px = shot.rect().contains(p) ? shot.pixel(p) : 0;
        *why << what << " pixel (" << p.x() << "," << p.y() << ") is rgb(" << qRed(px) << ","
             << qGreen(px) << "," << qBlue(px) << "); ";
      }
    }
  }
  return misses;
}
}  // namespace

CheckResult CheckMapPixels(const QImage& shot, const std::vector<QPoint>& wall_pixels,
                           const std::vector<QPoint>& free_pixels, int max_misses) {
  CheckResult r;
  std::ostringstream why;
  if (wall_pixels.empty() || free_pixels.empty()) {
    r.ok = false;
    r.why = "no sample points";
    return r;
  }
  const int wall_misses = CountMisses(shot, wall_pixels, palette::kWall, &why, "wall", 1);
  const int free_misses = CountMisses(shot, free_pixels, palette::kFree, &why, "free", 0);
  r.ok = wall_misses <= max_misses && free_misses <= max_misses;
  why << wall_misses << "/" << wall_pixels.size() << " wall and " << free_misses << "/"
      << free_pixels.size() << " free samples missed";
  r.why = why.str();
  return r;
}

CheckResult CheckNotUniform(const QImage& shot, const QRect& region, int min_colours,
                            int min_spread) {
  std::set<QRgb> colours;
  int lo = 255, hi = 0;
  const QRect rect = region.intersected(shot.rect());
  for (int y = rect.top(); y <= rect.bottom(); y += 2) {
    for (int x = rect.left(); x <= rect.right(); x += 2) {
      const QRgb p = shot.pixel(x, y);
      colours.insert(p & 0xffffff);
      const int l = qGray(p);
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
  }
  CheckResult r;
  r.ok = static_cast<int>(colours.size()) >= min_colours && hi - lo >= min_spread;
  r.why = std::to_string(colours.size()) + " distinct colours, luminance " + std::to_string(lo) +
          ".." + std::to_string(hi);
  return r;
}

PointsOnColour CountPointsOnColour(const QImage& shot, const std::vector<QPoint>& points, Colour colour,
                                   int radius) {
  PointsOnColour r;
  for (const QPoint& p : points) {
    ++r.total;
    bool on = false;
    for (int dy = -radius; dy <= radius && !on; ++dy) {
      for (int dx = -radius; dx <= radius && !on; ++dx) {
        const QPoint q(p.x() + dx, p.y() + dy);
        on = shot.rect().contains(q) && IsColour(shot.pixel(q), colour);
      }
    }
    r.on += on;
  }
  return r;
}

int CountColour(const QImage& shot, const QRect& region, Colour colour) {
  int n = 0;
  const QRect rect = region.intersected(shot.rect());
  for (int y = rect.top(); y <= rect.bottom(); ++y) {
    for (int x = rect.left(); x <= rect.right(); ++x) n += IsColour(shot.pixel(x, y), colour);
  }
  return n;
}

}  // namespace classmate::gui::testing

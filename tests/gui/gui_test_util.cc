#include "gui_test_util.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

#include "engine/world/floor_plan.h"
#include "engine/world/world.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/screenshot.h"

namespace classmate::gui::testing {

QImage Shoot(MainWindow* window, const QString& name) {
  const QImage shot = GrabWindow(window);
  QDir().mkpath(kShots);
  EXPECT_EQ(SavePngAtomically(shot, kShots + "/" + name + ".png"), QString());
  return shot;
}

QPoint MapPixel(MainWindow* window, const Eigen::Vector2d& map_point) {
  const QPointF p = window->mapView()->MapToWidget(map_point);
  return window->mapView()->mapTo(window, p.toPoint());
}

// Wall samples: points along the middle line of every opaque wall segment,
// away from its ends. Free samples: floor cells whose whole 0.3 m
// neighbourhood is free in the ground-truth raster (children and places
// are drawn on top of the floor plan, so stay clear of them too).
void SamplePoints(MainWindow* w, std::vector<QPoint>* walls, std::vector<QPoint>* free) {
  const world::World& world = *w->controller()->world();
  for (const world::Solid& s : world.solids) {
    if (world.objects[s.object_id].cls != world::ObjectClass::kWall) continue;
    if (s.material != world::Material::kOpaque) continue;
    const double half = s.box.half_size.x() - 0.15;
    for (double t = -half; t <= half; t += 0.5) {
      walls->push_back(MapPixel(w, s.box.center + Eigen::Rotation2Dd(s.box.yaw) *
                                                     Eigen::Vector2d(t, 0.0)));
    }
  }
  const world::FloorPlan plan = world::RasterizeFloorPlan(world, 0.05);
  const int k = 3;
  for (int r = k; r < plan.limits.height - k; r += 7) {
    for (int c = k; c < plan.limits.width - k; c += 7) {
      bool clear = true;
      for (int dr = -k; dr <= k && clear; ++dr)
        for (int dc = -k; dc <= k && clear; ++dc) clear = plan.at(c + dc, r + dr) == world::FloorPlan::kFree;
      const Eigen::Vector2d p = plan.CellCenter(c, r);
      for (const auto& child : world.children)
        clear = clear && (p - child.waypoints.front()).norm() > child.radius + 0.2;
      const QPoint px = MapPixel(w, p);
      for (const auto& place : world.places) {
        // The dot and the name written to its right.
        const QPoint at = MapPixel(w, place.map_from_place.translation());
        clear = clear && !QRect(at.x() - 12, at.y() - 30, 230, 45).contains(px);
      }
      clear = clear && (p - world.robot_start.translation()).norm() > 0.5;
      if (clear) free->push_back(MapPixel(w, p));
    }
  }
}

double DistanceToStaticSolid(const world::World& world, const Eigen::Vector2d& p) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const world::Solid& s : world.solids) {
    double d;
    if (s.shape == world::Solid::Shape::kCylinder) {
      d = std::max(0.0, (p - s.cylinder.center).norm() - s.cylinder.radius);
    } else {
      const Eigen::Vector2d local = Eigen::Rotation2Dd(-s.box.yaw) * (p - s.box.center);
      d = (local.cwiseAbs() - s.box.half_size).cwiseMax(0.0).norm();
    }
    nearest = std::min(nearest, d);
  }
  return nearest;
}

}  // namespace classmate::gui::testing

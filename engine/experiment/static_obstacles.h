#pragma once
// The world's static solids the robot's body can touch: those overlapping
// the simulator's obstacle band (4 cm up to the body's height: walls,
// furniture, table tops, low toys; not mats and books, which it drives
// over). Ground truth for the experiments: exact geometry, not the map.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/nav/polygon.h"
#include "engine/world/world.h"

namespace classmate::experiment {

struct NearestSolid {
  double distance = 0.0;  ///< m between the body and the solid (0: touching or overlapping)
  int object_id = -1;     ///< world::Object id, -1 when nothing is within the search distance
};

class StaticObstacles {
 public:
  StaticObstacles(const world::World& world, double z_min, double z_max);

  /// The nearest solid to `body` (a polygon in the map frame) within
  /// `search` metres; beyond that, {search, -1}.
  NearestSolid Nearest(const nav::Polygon2& body, double search = 1.0) const;
  /// The name of an object (for messages), "object N" if it has none.
  std::string NameOf(int object_id) const;
  std::size_t size() const { return shapes_.size(); }

 private:
  struct Shape {
    bool disc = false;
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double radius = 0.0;  ///< disc radius, or the polygon's bounding radius about centre
    nav::Polygon2 polygon;
    int object_id = -1;
  };
  std::vector<Shape> shapes_;
  std::vector<std::string> names_;
};

}  // namespace classmate::experiment

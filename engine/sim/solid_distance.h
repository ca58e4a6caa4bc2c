#pragma once
// Exact distances from a point to the world's static solids in a height band
// and to the edge of the floor: what the simulated base's bumper touches.
// (ClearanceMap is a 5 cm distance grid whose solids are grown by up to a
// cell, right for planning and sampling, too coarse for contact: a bumper
// from it fired 5 cm before the body reached a toy.)

#include <vector>

#include <Eigen/Core>

#include "engine/world/world.h"

namespace classmate::sim {

class SolidDistance {
 public:
  SolidDistance(const world::World& world, double z_min, double z_max);

  /// Metres from p to the nearest solid in the band or to the floor's edge
  /// (0 inside a solid or off the floor), or `search` when nothing is nearer.
  double Distance(const Eigen::Vector2d& p, double search) const;

 private:
  struct Shape {
    world::Solid::Shape kind;
    Eigen::Vector2d centre;
    double yaw = 0.0;
    Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  ///< box
    double radius = 0.0;                                  ///< cylinder; a box's bounding radius
  };
  const world::World* world_;
  std::vector<Shape> shapes_;
};

}  // namespace classmate::sim

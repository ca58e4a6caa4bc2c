#pragma once
// Ray casting in one horizontal plane (a 2D LiDAR's scan plane). The static
// solids that cross the plane's height become 2D boxes and circles in a
// uniform grid; moving discs (children) are tested separately.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/world/world.h"

namespace classmate::sim {

/// A disc that moves: a child's footprint at the plane's height.
struct MovingDisc {
  Eigen::Vector2d center;
  double radius = 0.2;
  int object_id = 0;
};

struct PlaneHit {
  double range = 0.0;  ///< along the ray; +inf when nothing was hit
  int object_id = -1;  ///< -1: nothing hit
  world::Material material = world::Material::kOpaque;
};

class PlaneCaster {
 public:
  /// Keeps the solids of `world` whose z range contains `height`.
  PlaneCaster(const world::World& world, double height, double cell_size = 0.5);

  /// Nearest hit of the ray from `origin` along the unit vector `dir` up to
  /// `max_range`. A ray that starts inside a solid hits it at range 0.
  PlaneHit Cast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double max_range,
                const std::vector<MovingDisc>& discs) const;

  std::size_t primitive_count() const { return prims_.size(); }

 private:
  struct Prim {
    bool circle;
    Eigen::Vector2d center;
    Eigen::Vector2d axis_x;  // box: unit axis along its x
    Eigen::Vector2d half;    // box half sizes; circle: (radius, radius)
    int object_id;
    world::Material material;
  };
  static double Intersect(const Prim& p, const Eigen::Vector2d& o, const Eigen::Vector2d& d);

  std::vector<Prim> prims_;
  Eigen::Vector2d origin_;
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> cell_start_;  // CSR: cell i holds indices_[start[i]..start[i+1])
  std::vector<std::uint32_t> indices_;
};

}  // namespace classmate::sim

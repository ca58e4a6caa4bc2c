#pragma once
// A point of a 3D colour cloud (the RGB-D map), in the map frame.

#include <Eigen/Core>
#include <cstdint>

namespace classmate {

struct ColouredPoint {
  Eigen::Vector3f xyz = Eigen::Vector3f::Zero();
  std::uint8_t r = 0, g = 0, b = 0;
};

}  // namespace classmate

#include "engine/common/rigid2.h"

namespace classmate {

double NormalizeAngle(double radians) {
  radians = std::remainder(radians, 2.0 * M_PI);  // in [-pi, pi]
  if (radians <= -M_PI) radians += 2.0 * M_PI;
  return radians;
}

}  // namespace classmate

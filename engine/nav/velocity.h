#pragma once
// A planar velocity of base_link (REP 103: x forward, angular about z).

namespace classmate::nav {

struct Velocity2 {
  double linear = 0.0;   ///< m/s
  double angular = 0.0;  ///< rad/s
};

}  // namespace classmate::nav

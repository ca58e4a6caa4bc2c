#include "engine/nav/movingai_costmap.h"

namespace classmate::nav {

Costmap CostmapFromMovingAi(const io::MovingAiMap& map) {
  Costmap costmap(MapLimits(1.0, Eigen::Vector2d::Zero(), map.width, map.height), kLethalObstacle);
  for (std::size_t i = 0; i < map.passable.size(); ++i) {
    if (map.passable[i] != 0) costmap.cost[i] = kFreeSpace;
  }
  return costmap;
}

}  // namespace classmate::nav

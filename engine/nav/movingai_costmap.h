#pragma once
// A Moving AI benchmark map as a costmap: passable cells free, the rest
// lethal, cells in the file's coordinates (x the column, y the row from the
// top) on a 1 m grid at the origin.

#include "engine/io/movingai.h"
#include "engine/nav/costmap.h"

namespace classmate::nav {

Costmap CostmapFromMovingAi(const io::MovingAiMap& map);

}  // namespace classmate::nav

// The costmap's inflation recomputed in a window around what changed gives
// what inflating the whole map again gives, cell for cell.
#include "engine/nav/inflation.h"

#include <gtest/gtest.h>

#include <random>

namespace classmate::nav {
namespace {

struct Layers {
  std::vector<std::uint8_t> base, source;
};

// A room of free space with walls, unknown outside, and scattered obstacles.
Layers Room(const MapLimits& limits, std::mt19937_64* rng) {
  Layers l;
  l.base.assign(limits.num_cells(), kNoInformation);
  l.source.assign(limits.num_cells(), 1);
  std::uniform_int_distribution<int> coin(0, 99);
  for (int y = 10; y < limits.height - 10; ++y) {
    for (int x = 10; x < limits.width - 10; ++x) {
      const std::size_t i = limits.Index({x, y});
      const bool wall = x == 10 || y == 10 || x == limits.width - 11 || y == limits.height - 11;
      const bool lethal = wall || coin(*rng) == 0;
      l.base[i] = lethal ? kLethalObstacle : kFreeSpace;
      l.source[i] = lethal ? 1 : 0;
    }
  }
  return l;
}

// A child's marks moved: cells near `at` become free or lethal.
void Move(const MapLimits& limits, int cx, int cy, int radius, std::mt19937_64* rng, Layers* l) {
  std::uniform_int_distribution<int> coin(0, 3);
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (!limits.Contains({x, y})) continue;
      const std::size_t i = limits.Index({x, y});
      const bool lethal = coin(*rng) == 0;
      l->base[i] = lethal ? kLethalObstacle : kFreeSpace;
      l->source[i] = lethal ? 1 : 0;
    }
  }
}

TEST(Inflation, UpdatesInAWindowAsAWholeMapWould) {
  const MapLimits limits(0.05, Eigen::Vector2d(-1.0, -2.0), 260, 190);
  const InflationParams params{0.25, 0.6, 6.0};
  std::mt19937_64 rng(7);
  Layers layers = Room(limits, &rng);
  Inflation incremental(params);
  incremental.Inflate(limits, layers.base, layers.source);
  EXPECT_EQ(incremental.last_recomputed(), limits.num_cells());
  std::uniform_int_distribution<int> px(0, limits.width - 1), py(0, limits.height - 1);
  std::size_t windows = 0;
  for (int step = 0; step < 60; ++step) {
    if (step % 10 == 9) {
      layers = Room(limits, &rng);  // a new map: everything changes
    } else if (step % 7 != 6) {
      Move(limits, px(rng), py(rng), 1 + step % 8, &rng, &layers);
      if (step % 3 == 0) Move(limits, px(rng), py(rng), 3, &rng, &layers);  // two children apart
    }                                                                       // else: nothing changed
    const Costmap& got = incremental.Inflate(limits, layers.base, layers.source);
    Inflation whole(params);
    const Costmap& want = whole.Inflate(limits, layers.base, layers.source);
    ASSERT_EQ(got.cost, want.cost) << "step " << step;
    if (step % 7 == 6 && step % 10 != 9) {
      EXPECT_EQ(incremental.last_recomputed(), 0u) << step;
    }
    if (incremental.last_recomputed() > 0 &&
        incremental.last_recomputed() < limits.num_cells() / 2) {
      ++windows;
    }
  }
  EXPECT_GE(windows, 20u) << "small changes should recompute a window, not the map";
  // Other limits: inflated whole, from nothing.
  const MapLimits other(0.05, Eigen::Vector2d(0.0, 0.0), 100, 80);
  std::mt19937_64 rng2(9);
  const Layers small = Room(other, &rng2);
  EXPECT_EQ(incremental.Inflate(other, small.base, small.source).cost,
            Inflation(params).Inflate(other, small.base, small.source).cost);
  EXPECT_THROW(incremental.Inflate(other, layers.base, layers.source), std::invalid_argument);
}

}  // namespace
}  // namespace classmate::nav

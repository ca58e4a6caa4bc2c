#pragma once
// How well an occupancy map agrees with the truth, cell for cell, on the
// map's own cells. Definitions (docs/evaluation.md), with "near S" meaning
// within one cell of a cell of S (its 3 x 3 neighbourhood, S included):
//
//   map cells:       occupied >= 65, free <= 19.6 (map_server's thresholds,
//                    in percent), unknown otherwise (and -1);
//   reference cells: occupied (100), free (0), off the floor (-1);
//   precision        = |map occupied near a reference occupied| / |map occupied|
//   observable       = reference occupied cells near a map free cell
//   recall           = |observable near a map occupied| / |observable|
//   f1               = 2 precision recall / (precision + recall)
//   reference free   = reference free cells not near a reference occupied,
//                      that the map observed (free or occupied)
//   false_occupied_fraction = |reference free that the map marks occupied|
//                             / |reference free|
// A ratio with an empty denominator is 0; the counts say when that happened.

#include <cstdint>

#include "engine/common/grid.h"

namespace classmate::eval {

inline constexpr double kOccupiedAtLeast = 65.0;  ///< percent
inline constexpr double kFreeAtMost = 19.6;       ///< percent

inline bool IsOccupied(std::int8_t v) { return v >= kOccupiedAtLeast; }
inline bool IsFree(std::int8_t v) { return v >= 0 && v <= kFreeAtMost; }

struct MapScore {
  double precision = 0.0;
  double recall = 0.0;
  double f1 = 0.0;
  double false_occupied_fraction = 0.0;
  int map_occupied = 0;               ///< |map occupied|
  int map_occupied_near_reference = 0;
  int reference_occupied = 0;         ///< all of them, observable or not
  int reference_observable = 0;
  int reference_observable_found = 0;  ///< observable, near a map occupied cell
  int reference_free = 0;             ///< the false-occupied fraction's denominator
  int false_occupied = 0;
};

/// Scores `map` against `reference` (the truth on the same cells, e.g.
/// ReferenceMap). @throws std::invalid_argument when their limits differ.
MapScore ScoreMap(const OccupancyGrid& map, const OccupancyGrid& reference);

}  // namespace classmate::eval

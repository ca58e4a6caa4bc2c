#pragma once
// A proposal for global localization drawn from the scan itself (Thrun et
// al.'s Mixture-MCL samples from the observation model, not only from the
// motion): the scan matched against the whole map over the full circle by
// branch and bound (the search slam::MapLocalizer relocalizes with), then
// refined by Gauss-Newton. A uniform sample of 20 000 particles puts about
// one particle within 10 cm and 10 degrees of the truth in a classroom, and
// a robot standing still adds no evidence to sort the rest out; the
// proposal puts hundreds there. Its pose is only a proposal: the filter
// weighs its particles with everyone else's. Searched near a pose instead,
// it checks a start pose someone gave (a saved pose, a teacher's click).

#include <memory>
#include <optional>
#include <vector>

#include "engine/common/grid.h"
#include "engine/common/rigid2.h"
#include "engine/common/sensor_data.h"

namespace classmate::slam {
class ProbabilityGrid;
class PrecomputationStack;
}  // namespace classmate::slam

namespace classmate::localization {

struct GlobalSeedOptions {
  double field_sigma = 0.05;  ///< m, the likelihood field matched against
  double voxel = 0.1;         ///< m, the scan thinned for the search
  double min_score = 0.55;    ///< mean field value at the points (slam's relocalization uses 0.6)
};

class GlobalSeed {
 public:
  explicit GlobalSeed(const OccupancyGrid& map, const GlobalSeedOptions& options = {});
  ~GlobalSeed();
  GlobalSeed(const GlobalSeed&) = delete;
  GlobalSeed& operator=(const GlobalSeed&) = delete;

  /// map_from_base where the scan fits the map best, if anywhere well enough.
  std::optional<Rigid2> Search(const LaserScan& scan, const Rigid2& base_from_laser) const;
  /// The same within `linear` m and `angular` rad of `around` (map_from_base).
  std::optional<Rigid2> SearchNear(const LaserScan& scan, const Rigid2& base_from_laser, const Rigid2& around,
                                   double linear, double angular) const;

 private:
  GlobalSeedOptions options_;
  std::vector<slam::ProbabilityGrid> levels_;  // finest first
  std::unique_ptr<slam::PrecomputationStack> stack_;
};

}  // namespace classmate::localization

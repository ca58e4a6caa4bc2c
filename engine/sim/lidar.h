#pragma once
// A simulated 2D LiDAR with seed 000's four observation error sources:
//   U1  basic measurement error   N(z_t, sigma)           (range_noise_*)
//   U2  dynamic obstacle error     lambda e^{-lambda z}    (short_return_*)
//       -- besides the children themselves, which are geometry and return
//          short ranges by being in the way
//   U3  failure error: no return (max range) on glass and dark surfaces
//   U4  random error               uniform on [0, z_max]   (random_return_probability)
// Output follows sensor_msgs/LaserScan (REP 117): +inf = no return,
// NaN = a return closer than range_min (rejected).

#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/ground_truth.h"
#include "engine/common/sensor_data.h"
#include "engine/sim/plane_caster.h"
#include "engine/sim/random.h"

namespace classmate::sim {

struct LidarProfile {
  std::string name = "rplidar_a1";
  int beams = 360;            ///< over 360 degrees
  double rate_hz = 10.0;      ///< scans per second
  double range_min = 0.15;    ///< m
  double range_max = 12.0;    ///< m
  // U1: sigma = range_noise_stddev + range_noise_proportional * z
  double range_noise_stddev = 0.005;
  double range_noise_proportional = 0.005;
  // U2: with this probability per beam a short reading ~ Exp(lambda), below the true range
  double short_return_probability = 0.002;
  double short_return_lambda = 1.0;  ///< 1/m
  // U3: probability that a beam hitting this material gives no return
  double glass_failure_probability = 1.0;
  double dark_failure_probability = 0.9;
  double opaque_failure_probability = 0.001;
  // U4: with this probability per beam a reading uniform on [range_min, range_max]
  double random_return_probability = 0.001;

  static LidarProfile RplidarA1();  ///< 360 beams, 0.15..12 m, 10 Hz (5.5..10 Hz)
  static LidarProfile Vlp16Ring();  ///< one ring: 1800 beams (0.2 deg), 0.4..100 m, 10 Hz
  /// Profile by name ("rplidar_a1", "vlp16_ring"); false if unknown.
  static bool ByName(const std::string& name, LidarProfile* out);
};

/// Why a beam reads what it reads. Values are written into session files.
enum class BeamOutcome : std::uint8_t {
  kHit = 0,         ///< true surface, with Gaussian noise (U1)
  kNothing = 1,     ///< nothing within range_max: +inf
  kFailure = 2,     ///< surface did not return (glass, dark, dropout): +inf (U3)
  kShort = 3,       ///< unexpected short reading (U2)
  kRandom = 4,      ///< uniform random reading (U4)
  kTooNear = 5,     ///< closer than range_min: NaN
};

class Lidar {
 public:
  Lidar(const world::World& world, const LidarProfile& profile, double mount_height,
        const Random& rng);

  /// A scan at `stamp` from the laser pose in the map. The simulated sweep is
  /// instantaneous (time_increment = 0).
  void Scan(double stamp, const Rigid2& map_from_laser, const std::vector<MovingDisc>& children,
            LaserScan* scan, ScanTruth* truth);

  const LidarProfile& profile() const { return profile_; }
  double mount_height() const { return height_; }

 private:
  const world::World& world_;
  LidarProfile profile_;
  double height_;
  PlaneCaster caster_;
  Random rng_;
  std::vector<Eigen::Vector2d> dirs_;  // beam directions in the laser frame
};

}  // namespace classmate::sim

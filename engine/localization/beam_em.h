#pragma once
// The seed beam model's parameters learned from data (Thrun et al.,
// Probabilistic Robotics 6.3.2, Table 6.2): readings z paired with the range
// z* the map expects from a reference pose (a SLAM trajectory, or the
// simulator's truth), and expectation-maximisation over the mixture: each
// reading's responsibility for U1..U4 under the current parameters (E),
// then q_k as the mean responsibility, delta from U1's weighted residuals
// and lambda from U2's weighted ranges (M), until the log-likelihood stops
// rising. The seed's fixed q = (0.4, 0.3, 0.2, 0.1) is the default; these
// are the option beside it.

#include <vector>

#include "engine/common/rigid2.h"
#include "engine/localization/beam_model.h"
#include "engine/localization/range_field.h"

namespace classmate::localization {

struct BeamSample {
  double z = 0.0;       ///< reading (z_max for no return)
  double z_star = 0.0;  ///< expected from the reference pose
};

/// The samples of one scan seen from `map_from_laser` (a reference pose).
void AppendBeamSamples(const RangeField& field, const Rigid2& map_from_laser, const BeamSet& beams,
                       std::vector<BeamSample>* out);

struct BeamEmResult {
  SeedBeamParams params;
  int iterations = 0;
  double mean_log_likelihood = 0.0;  ///< per sample, at the result
  bool converged = false;
};

/// EM from `initial` (its exponent and max_band are kept). Needs samples;
/// @throws std::invalid_argument without.
BeamEmResult LearnSeedBeamParams(const std::vector<BeamSample>& samples, double z_max,
                                 const SeedBeamParams& initial = {}, int max_iterations = 100);

}  // namespace classmate::localization

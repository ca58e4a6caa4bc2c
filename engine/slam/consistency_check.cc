#include "engine/slam/consistency_check.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace classmate::slam {

ConsistencyResult AddIfConsistent(PoseGraph* graph, const std::vector<PoseConstraint>& constraints,
                                  const ConsistencyCheck& check) {
  for (const PoseConstraint& c : constraints) {
    if (!graph->HasVertex(c.from) || !graph->HasVertex(c.to) || c.from == c.to) {
      throw std::invalid_argument("AddIfConsistent: a constraint names a missing vertex");
    }
  }
  // The graph as it stands, settled, is what the new constraints are judged against.
  graph->Optimize(check.settle_iterations);
  const std::vector<std::pair<int, Rigid2>> saved = graph->SavePoses();
  std::vector<std::pair<int, double>> before;
  for (int id : graph->constraint_ids()) before.emplace_back(id, graph->NormalizedResidual(id));

  ConsistencyResult result;
  std::vector<int> added;
  for (const PoseConstraint& c : constraints) added.push_back(graph->AddConstraint(c));
  graph->Optimize(check.iterations);
  for (const auto& [id, was] : before) {
    const double now = graph->NormalizedResidual(id);
    if (was <= check.outlier_sigmas && now > check.outlier_sigmas && now > was + check.min_worsening_sigmas) {
      ++result.broken;
    }
  }
  for (int id : added) result.worst_new = std::max(result.worst_new, graph->NormalizedResidual(id));
  result.accepted = result.broken == 0 && result.worst_new <= check.outlier_sigmas;
  if (result.accepted) {
    result.ids = std::move(added);
    return result;
  }
  for (int id : added) graph->RemoveConstraint(id);
  graph->RestorePoses(saved);
  return result;
}

}  // namespace classmate::slam

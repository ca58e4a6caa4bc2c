#include "engine/slam/pose_graph.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <deque>
#include <stdexcept>

namespace classmate::slam {
namespace {

template <typename T>
T NormalizeAngleT(const T& a) {
  const T two_pi(2.0 * M_PI);
  return a - two_pi * ceres::floor((a + T(M_PI)) / two_pi);
}

// Residual of a relative-pose constraint (as in SPA, Konolige et al. 2010):
// e = [R_i^T (t_j - t_i) - t_ij ; theta_j - theta_i - theta_ij], scaled by 1/sigma.
struct RelativePoseError {
  RelativePoseError(const Rigid2& z, double translation_sigma, double rotation_sigma)
      : z_(z), wt_(1.0 / translation_sigma), wr_(1.0 / rotation_sigma) {}

  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    residual[0] = T(wt_) * (c * dx + s * dy - T(z_.x));
    residual[1] = T(wt_) * (-s * dx + c * dy - T(z_.y));
    residual[2] = T(wr_) * NormalizeAngleT(b[2] - a[2] - T(z_.theta));
    return true;
  }

  Rigid2 z_;
  double wt_, wr_;
};

}  // namespace

struct PoseGraph::Impl {
  ceres::Problem::Options ProblemOptions() {
    ceres::Problem::Options o;
    o.enable_fast_removal = false;
    return o;
  }
  Impl() : problem(ProblemOptions()) {}
  std::deque<std::array<double, 3>> poses;  // stable addresses for Ceres
  ceres::Problem problem;
  int num_constraints = 0;
};

PoseGraph::PoseGraph() : impl_(std::make_unique<Impl>()) {}
PoseGraph::~PoseGraph() = default;

int PoseGraph::AddVertex(const Rigid2& global_pose) {
  impl_->poses.push_back({global_pose.x, global_pose.y, global_pose.theta});
  double* block = impl_->poses.back().data();
  impl_->problem.AddParameterBlock(block, 3);
  if (impl_->poses.size() == 1) impl_->problem.SetParameterBlockConstant(block);
  return static_cast<int>(impl_->poses.size()) - 1;
}

int PoseGraph::num_vertices() const { return static_cast<int>(impl_->poses.size()); }
int PoseGraph::num_constraints() const { return impl_->num_constraints; }

void PoseGraph::AddConstraint(const PoseConstraint& c) {
  const int n = num_vertices();
  if (c.from < 0 || c.to < 0 || c.from >= n || c.to >= n || c.from == c.to) {
    throw std::invalid_argument("PoseGraph::AddConstraint: bad vertex id");
  }
  auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
      new RelativePoseError(c.from_from_to, c.translation_sigma, c.rotation_sigma));
  ceres::LossFunction* loss = c.huber_scale > 0.0 ? new ceres::HuberLoss(c.huber_scale) : nullptr;
  impl_->problem.AddResidualBlock(cost, loss, impl_->poses[static_cast<std::size_t>(c.from)].data(),
                                  impl_->poses[static_cast<std::size_t>(c.to)].data());
  ++impl_->num_constraints;
}

double PoseGraph::Optimize(int max_iterations) {
  if (impl_->num_constraints == 0) return 0.0;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &impl_->problem, &summary);
  for (auto& p : impl_->poses) p[2] = NormalizeAngle(p[2]);
  return summary.final_cost;
}

Rigid2 PoseGraph::pose(int vertex) const {
  const auto& p = impl_->poses.at(static_cast<std::size_t>(vertex));
  return {p[0], p[1], p[2]};
}

}  // namespace classmate::slam

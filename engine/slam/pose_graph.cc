#include "engine/slam/pose_graph.h"

#include <ceres/ceres.h>

#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <stdexcept>

namespace classmate::slam {
namespace {

template <typename T>
T NormalizeAngleT(const T& a) {
  const T two_pi(2.0 * M_PI);
  return a - two_pi * ceres::floor((a + T(M_PI)) / two_pi);
}

// Residual of a relative-pose constraint (as in SPA, Konolige et al. 2010):
// e = [R_i^T (t_j - t_i) - t_ij ; theta_j - theta_i - theta_ij], scaled by
// 1/sigma; with a weak axis a, the translation as (a . e_t / sigma_weak,
// a_perp . e_t / sigma_t), the square root of an information matrix that is
// weak along a only.
struct RelativePoseError {
  explicit RelativePoseError(const PoseConstraint& c)
      : z_(c.from_from_to), wt_(1.0 / c.translation_sigma), wr_(1.0 / c.rotation_sigma) {
    if (c.weak_axis.squaredNorm() > 0.0 && c.weak_sigma > 0.0) {
      const Eigen::Vector2d a = c.weak_axis.normalized();
      // Rows: along a (weak), across it (as sure as translation_sigma says).
      sqrt_info_ << a.x() / c.weak_sigma, a.y() / c.weak_sigma, -a.y() * wt_, a.x() * wt_;
    } else {
      sqrt_info_ << wt_, 0.0, 0.0, wt_;
    }
  }

  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    const T c = ceres::cos(a[2]), s = ceres::sin(a[2]);
    const T dx = b[0] - a[0], dy = b[1] - a[1];
    const T ex = c * dx + s * dy - T(z_.x);
    const T ey = -s * dx + c * dy - T(z_.y);
    residual[0] = T(sqrt_info_(0, 0)) * ex + T(sqrt_info_(0, 1)) * ey;
    residual[1] = T(sqrt_info_(1, 0)) * ex + T(sqrt_info_(1, 1)) * ey;
    residual[2] = T(wr_) * NormalizeAngleT(b[2] - a[2] - T(z_.theta));
    return true;
  }

  Rigid2 z_;
  double wt_, wr_;
  Eigen::Matrix2d sqrt_info_;
};

// The same residual in plain doubles (RelativePoseError's, without autodiff).
double Normalized(const PoseConstraint& c, const double* a, const double* b) {
  const RelativePoseError e(c);
  double r[3];
  e(a, b, r);
  return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
}

ceres::Problem::Options ProblemOptions() {
  ceres::Problem::Options o;
  o.enable_fast_removal = true;  // trimming removes vertices
  return o;
}

}  // namespace

struct PoseGraph::Impl {
  struct Vertex {
    std::array<double, 3> pose{};
    bool present = false;
  };
  Impl() : problem(ProblemOptions()) {}

  Vertex& at(int v) {
    if (v < 0 || static_cast<std::size_t>(v) >= vertices.size() || !vertices[static_cast<std::size_t>(v)].present) {
      throw std::out_of_range("PoseGraph: no vertex " + std::to_string(v));
    }
    return vertices[static_cast<std::size_t>(v)];
  }

  struct Constraint {
    PoseConstraint c;
    ceres::ResidualBlockId block = nullptr;
  };
  const Constraint& constraint(int id) const {
    const auto it = constraints.find(id);
    if (it == constraints.end()) throw std::out_of_range("PoseGraph: no constraint " + std::to_string(id));
    return it->second;
  }

  std::deque<Vertex> vertices;  // stable addresses for Ceres
  std::map<int, Constraint> constraints;  // by id: in order of addition
  int next_constraint = 0;
  ceres::Problem problem;
  int present = 0;
};

PoseGraph::PoseGraph() : impl_(std::make_unique<Impl>()) {}
PoseGraph::~PoseGraph() = default;

int PoseGraph::AddVertex(const Rigid2& map_pose, bool fixed) {
  impl_->vertices.push_back({{map_pose.x, map_pose.y, map_pose.theta}, true});
  double* block = impl_->vertices.back().pose.data();
  impl_->problem.AddParameterBlock(block, 3);
  if (fixed || impl_->vertices.size() == 1) impl_->problem.SetParameterBlockConstant(block);
  ++impl_->present;
  return static_cast<int>(impl_->vertices.size()) - 1;
}

void PoseGraph::SetFixed(int vertex, bool fixed) {
  double* block = impl_->at(vertex).pose.data();
  if (fixed) {
    impl_->problem.SetParameterBlockConstant(block);
  } else if (vertex != 0) {
    impl_->problem.SetParameterBlockVariable(block);
  }
}

void PoseGraph::RemoveVertex(int vertex) {
  Impl::Vertex& v = impl_->at(vertex);
  for (auto it = impl_->constraints.begin(); it != impl_->constraints.end();) {
    const PoseConstraint& c = it->second.c;
    it = (c.from == vertex || c.to == vertex) ? impl_->constraints.erase(it) : std::next(it);
  }
  impl_->problem.RemoveParameterBlock(v.pose.data());  // and its residual blocks
  v.present = false;
  --impl_->present;
}

bool PoseGraph::HasVertex(int vertex) const {
  return vertex >= 0 && static_cast<std::size_t>(vertex) < impl_->vertices.size() &&
         impl_->vertices[static_cast<std::size_t>(vertex)].present;
}

int PoseGraph::num_vertices() const { return impl_->present; }
int PoseGraph::num_constraints() const { return static_cast<int>(impl_->constraints.size()); }

std::vector<PoseConstraint> PoseGraph::constraints() const {
  std::vector<PoseConstraint> out;
  out.reserve(impl_->constraints.size());
  for (const auto& [id, c] : impl_->constraints) out.push_back(c.c);
  return out;
}

std::vector<int> PoseGraph::constraint_ids() const {
  std::vector<int> out;
  out.reserve(impl_->constraints.size());
  for (const auto& [id, c] : impl_->constraints) out.push_back(id);
  return out;
}

double PoseGraph::NormalizedResidual(int id) const {
  const PoseConstraint& c = impl_->constraint(id).c;
  return Normalized(c, impl_->at(c.from).pose.data(), impl_->at(c.to).pose.data());
}

void PoseGraph::RemoveConstraint(int id) {
  const Impl::Constraint& c = impl_->constraint(id);
  impl_->problem.RemoveResidualBlock(c.block);
  impl_->constraints.erase(id);
}

std::vector<std::pair<int, Rigid2>> PoseGraph::SavePoses() const {
  std::vector<std::pair<int, Rigid2>> out;
  out.reserve(static_cast<std::size_t>(impl_->present));
  for (std::size_t v = 0; v < impl_->vertices.size(); ++v) {
    const auto& p = impl_->vertices[v];
    if (p.present) out.emplace_back(static_cast<int>(v), Rigid2(p.pose[0], p.pose[1], p.pose[2]));
  }
  return out;
}

void PoseGraph::RestorePoses(const std::vector<std::pair<int, Rigid2>>& poses) {
  for (const auto& [v, pose] : poses) {
    if (!HasVertex(v)) continue;
    impl_->vertices[static_cast<std::size_t>(v)].pose = {pose.x, pose.y, pose.theta};
  }
}

int PoseGraph::AddConstraint(const PoseConstraint& c) {
  if (!HasVertex(c.from) || !HasVertex(c.to) || c.from == c.to) {
    throw std::invalid_argument("PoseGraph::AddConstraint: bad vertex id");
  }
  auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 3, 3, 3>(
      new RelativePoseError(c));
  ceres::LossFunction* loss = c.huber_scale > 0.0 ? new ceres::HuberLoss(c.huber_scale) : nullptr;
  const ceres::ResidualBlockId block =
      impl_->problem.AddResidualBlock(cost, loss, impl_->at(c.from).pose.data(), impl_->at(c.to).pose.data());
  const int id = impl_->next_constraint++;
  impl_->constraints.emplace(id, Impl::Constraint{c, block});
  return id;
}

double PoseGraph::Optimize(int max_iterations) {
  if (impl_->constraints.empty()) return 0.0;
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &impl_->problem, &summary);
  for (Impl::Vertex& v : impl_->vertices) {
    if (v.present) v.pose[2] = NormalizeAngle(v.pose[2]);
  }
  return summary.final_cost;
}

Rigid2 PoseGraph::pose(int vertex) const {
  const auto& p = impl_->at(vertex).pose;
  return {p[0], p[1], p[2]};
}

}  // namespace classmate::slam

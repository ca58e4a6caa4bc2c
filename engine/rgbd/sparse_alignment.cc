// AlignFeatures(): mutual ratio-tested ORB matches, then RANSAC on 3-point
// samples with a pre-check that the sample's distances agree in both frames
// (a rigid motion keeps them), refitted on the consensus.

#include "engine/rgbd/sparse_alignment.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <opencv2/core.hpp>
#include <random>

namespace classmate::rgbd {
namespace {

struct Match {
  Eigen::Vector3f p;  // in i
  Eigen::Vector3f q;  // in j
};

using Features = PreparedFrame::Features;

// One Hamming distance matrix (j's rows against i's columns) serves the
// ratio test along rows and the mutual check along columns.
std::vector<Match> MatchFeatures(const Features& i, const Features& j, double ratio, bool mutual) {
  std::vector<Match> out;
  if (i.descriptors.rows < 2 || j.descriptors.rows < 2) return out;
  cv::Mat distance;  // CV_32S, j.rows x i.rows
  cv::batchDistance(j.descriptors, i.descriptors, distance, CV_32S, cv::noArray(),
                    cv::NORM_HAMMING);
  std::vector<int> column_best(static_cast<std::size_t>(i.descriptors.rows), -1);
  if (mutual) {
    std::vector<int> column_min(static_cast<std::size_t>(i.descriptors.rows), INT32_MAX);
    for (int r = 0; r < distance.rows; ++r) {
      const int* row = distance.ptr<int>(r);
      for (int c = 0; c < distance.cols; ++c) {
        if (row[c] < column_min[static_cast<std::size_t>(c)]) {
          column_min[static_cast<std::size_t>(c)] = row[c];
          column_best[static_cast<std::size_t>(c)] = r;
        }
      }
    }
  }
  for (int r = 0; r < distance.rows; ++r) {
    const int* row = distance.ptr<int>(r);
    int best = 0, first = INT32_MAX, second = INT32_MAX;
    for (int c = 0; c < distance.cols; ++c) {
      if (row[c] < first) {
        second = first, first = row[c], best = c;
      } else if (row[c] < second) {
        second = row[c];
      }
    }
    if (first > ratio * second) continue;
    if (mutual && column_best[static_cast<std::size_t>(best)] != r) continue;
    out.push_back(
        {i.points[static_cast<std::size_t>(best)], j.points[static_cast<std::size_t>(r)]});
  }
  return out;
}

float Threshold(const OdometryConfig& config, const Eigen::Vector3f& p) {
  const double z = p.z();
  return static_cast<float>(config.inlier_distance + config.depth_noise * z * z);
}

std::vector<int> Inliers(const std::vector<Match>& matches, const Eigen::Isometry3f& t,
                         const OdometryConfig& config) {
  std::vector<int> in;
  for (std::size_t k = 0; k < matches.size(); ++k) {
    if ((t * matches[k].q - matches[k].p).norm() < Threshold(config, matches[k].p))
      in.push_back(static_cast<int>(k));
  }
  return in;
}

Eigen::Isometry3d Refit(const std::vector<Match>& matches, const std::vector<int>& in) {
  std::vector<Eigen::Vector3f> src, dst;
  for (int k : in) {
    src.push_back(matches[static_cast<std::size_t>(k)].q);
    dst.push_back(matches[static_cast<std::size_t>(k)].p);
  }
  return FitRigid(src, dst);
}

// Two matches a rigid motion can both satisfy: apart (5 cm) in both frames,
// at the same distance in both within the noise.
bool Compatible(const Match& a, const Match& b, const OdometryConfig& config) {
  const float dp = (a.p - b.p).norm(), dq = (a.q - b.q).norm();
  if (dp < 0.05f || dq < 0.05f) return false;
  return std::abs(dp - dq) < Threshold(config, a.p) + Threshold(config, b.p);
}

// For every match, the others it is compatible with.
std::vector<std::vector<int>> CompatibilityLists(const std::vector<Match>& matches,
                                                 const OdometryConfig& config) {
  std::vector<std::vector<int>> lists(matches.size());
  for (std::size_t a = 0; a < matches.size(); ++a) {
    for (std::size_t b = a + 1; b < matches.size(); ++b) {
      if (!Compatible(matches[a], matches[b], config)) continue;
      lists[a].push_back(static_cast<int>(b));
      lists[b].push_back(static_cast<int>(a));
    }
  }
  return lists;
}

}  // namespace

Eigen::Isometry3d FitRigid(const std::vector<Eigen::Vector3f>& src,
                           const std::vector<Eigen::Vector3f>& dst) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const std::size_t n = std::min(src.size(), dst.size());
  if (n < 3) return t;
  Eigen::Matrix3Xd s(3, n), d(3, n);
  for (std::size_t k = 0; k < n; ++k) {
    s.col(static_cast<Eigen::Index>(k)) = src[k].cast<double>();
    d.col(static_cast<Eigen::Index>(k)) = dst[k].cast<double>();
  }
  t.matrix() = Eigen::umeyama(s, d, false);
  return t;
}

namespace {

SparseResult Align(const std::vector<Match>& matches, int min_inliers, const OdometryConfig& config,
                   const Eigen::Isometry3d* prior) {
  SparseResult result;
  result.matches = static_cast<int>(matches.size());
  if (matches.size() < 3 || static_cast<int>(matches.size()) < min_inliers) return result;

  // Guided sampling: a sample's second and third matches are drawn among
  // those compatible with its first (and the third with the second too), so
  // that a few true matches among many false ones (a wide baseline in a
  // bare room) still meet in a sample; a rigid motion keeps distances.
  const std::vector<std::vector<int>> compatible = CompatibilityLists(matches, config);
  std::mt19937 rng(0x5eed);
  std::uniform_int_distribution<std::size_t> pick(0, matches.size() - 1);
  std::vector<int> best;
  std::vector<int> common;
  int budget = config.ransac_iterations;
  for (int it = 0; it < budget; ++it) {
    const std::size_t a = pick(rng);
    const std::vector<int>& ca = compatible[a];
    if (ca.size() + 1 < static_cast<std::size_t>(min_inliers) || ca.size() + 1 <= best.size())
      continue;
    const int b = ca[std::uniform_int_distribution<std::size_t>(0, ca.size() - 1)(rng)];
    const std::vector<int>& cb = compatible[static_cast<std::size_t>(b)];
    common.clear();
    std::set_intersection(ca.begin(), ca.end(), cb.begin(), cb.end(), std::back_inserter(common));
    if (common.empty()) continue;
    const int c = common[std::uniform_int_distribution<std::size_t>(0, common.size() - 1)(rng)];
    const Match& mb = matches[static_cast<std::size_t>(b)];
    const Match& mc = matches[static_cast<std::size_t>(c)];
    if ((mb.p - matches[a].p).cross(mc.p - matches[a].p).norm() < 0.05f * 0.05f)
      continue;  // collinear
    const Eigen::Isometry3d t = FitRigid({matches[a].q, mb.q, mc.q}, {matches[a].p, mb.p, mc.p});
    if (prior != nullptr && !NearPrior(t, *prior, config)) continue;  // e.g. a child walking by
    std::vector<int> in = Inliers(matches, t.cast<float>(), config);
    if (in.size() <= best.size()) continue;
    best = std::move(in);
    // Stop once an all-inlier sample would have been drawn with 99.9 %
    // probability even without guidance (guidance only raises the odds).
    const double w = static_cast<double>(best.size()) / static_cast<double>(matches.size());
    const double needed = std::log(0.001) / std::log(std::max(1e-12, 1.0 - w * w * w));
    budget = std::min(budget, it + 1 + static_cast<int>(std::ceil(needed)));
  }
  if (static_cast<int>(best.size()) < min_inliers) {
    result.inliers = static_cast<int>(best.size());
    return result;
  }
  Eigen::Isometry3d t = Refit(matches, best);
  for (int round = 0; round < 2; ++round) {
    std::vector<int> in = Inliers(matches, t.cast<float>(), config);
    if (static_cast<int>(in.size()) < min_inliers) break;
    best = std::move(in);
    t = Refit(matches, best);
  }
  result.inliers = static_cast<int>(best.size());
  result.ok = result.inliers >= min_inliers && (prior == nullptr || NearPrior(t, *prior, config));
  result.i_from_j = t;
  return result;
}

}  // namespace

bool NearPrior(const Eigen::Isometry3d& t, const Eigen::Isometry3d& prior,
               const OdometryConfig& config) {
  const Eigen::Isometry3d d = prior.inverse() * t;
  const double gate_m =
      config.prior_gate_m + config.prior_gate_fraction * prior.translation().norm();
  return d.translation().norm() <= gate_m &&
         Eigen::AngleAxisd(d.linear()).angle() <= config.prior_gate_deg * M_PI / 180.0;
}

SparseResult AlignFeatures(const PreparedFrame& i, const PreparedFrame& j,
                           const OdometryConfig& config, const Eigen::Isometry3d* prior) {
  SparseResult quick = Align(MatchFeatures(i.quick, j.quick, config.ratio_test, true),
                             config.min_inliers, config, prior);
  if (quick.ok) return quick;
  SparseResult wide = Align(MatchFeatures(i.all, j.all, config.wide_ratio_test, false),
                            config.wide_min_inliers, config, prior);
  wide.wide = true;
  return wide;
}

}  // namespace classmate::rgbd

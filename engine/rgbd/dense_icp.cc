// RefineDense(): for every sampled pixel of j, its vertex q moved by the
// current estimate T into i's frame, projected into i's image, paired with
// the vertex v and normal n there when they are near and face alike; the
// residual n·(Tq - v) with Jacobian [(Tq) x n, n] under a left perturbation.

#include "engine/rgbd/dense_icp.h"

#include <cmath>

namespace classmate::rgbd {
namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// The normal equations, accumulated as the 21 entries of J^T J's upper
// triangle (Eigen's rank update per pixel costs more than the pairing).
struct Normal {
  double h[21] = {};     // weighted J^T J, row-major upper triangle
  double g[6] = {};      // weighted J^T r
  double info[21] = {};  // unweighted J^T J (only when asked for)
  double sum_sq = 0.0;
  int n = 0;
  int sampled = 0;
  int seen = 0;           // j's points landing on a pixel where i has depth (final pass)
  int in_free_space = 0;  // of those, in front of i's surface by more than the noise

  static void Add(double* upper, const double* j, double w) {
    int k = 0;
    for (int r = 0; r < 6; ++r)
      for (int c = r; c < 6; ++c) upper[k++] += w * j[r] * j[c];
  }
  static Matrix6 Full(const double* upper) {
    Matrix6 m;
    int k = 0;
    for (int r = 0; r < 6; ++r)
      for (int c = r; c < 6; ++c) m(r, c) = m(c, r) = upper[k++];
    return m;
  }
};

// The photometric term (Open3D's and DVO's hybrid): j's grey level at its
// pixel against i's where the point projects (bilinear), scaled by `scale`
// metres per grey level so that it weighs like depth. It holds the motion
// along a floor and between parallel walls, where point-to-plane has
// nothing to hold (a bare corridor, a view of floor and far walls).
void AddPhotometric(const PyramidLevel& li, const PyramidLevel& lj, int index,
                    const Eigen::Vector3f& p, float xu, float xv, double scale, bool near_start,
                    Normal* out) {
  const int w = li.camera.width;
  if (li.intensity.empty() || lj.intensity.empty()) return;
  if (!(xu >= 1.0f && xv >= 1.0f && xu < static_cast<float>(w - 2) &&
        xv < static_cast<float>(li.camera.height - 2)))
    return;
  const int u0 = static_cast<int>(xu), v0 = static_cast<int>(xv);
  const float au = xu - static_cast<float>(u0), av = xv - static_cast<float>(v0);
  const std::size_t a = static_cast<std::size_t>(v0) * w + u0;
  auto bilinear = [&](const std::vector<float>& m) {
    return (1 - av) * ((1 - au) * m[a] + au * m[a + 1]) +
           av * ((1 - au) * m[a + w] + au * m[a + w + 1]);
  };
  const float gu = bilinear(li.grad_u), gv = bilinear(li.grad_v);
  const double res = bilinear(li.intensity) - lj.intensity[static_cast<std::size_t>(index)];
  const float iz = 1.0f / p.z();
  const float fx = static_cast<float>(li.camera.fx), fy = static_cast<float>(li.camera.fy);
  const Eigen::Vector3f jp(gu * fx * iz, gv * fy * iz,
                           -(gu * fx * p.x() + gv * fy * p.y()) * iz * iz);
  const Eigen::Vector3f pj = p.cross(jp);
  const double jac[6] = {scale * pj.x(), scale * pj.y(), scale * pj.z(),
                         scale * jp.x(), scale * jp.y(), scale * jp.z()};
  // A tenth of the grey range: beyond it a pixel saw something else (Huber),
  // or, near the start, something that moved (Tukey at a fifth).
  const double r = std::abs(res);
  double kernel = r <= 0.1 ? 1.0 : 0.1 / r;
  if (near_start)
    kernel = r < 0.2 ? (1.0 - (r / 0.2) * (r / 0.2)) * (1.0 - (r / 0.2) * (r / 0.2)) : 0.0;
  Normal::Add(out->h, jac, kernel);
  for (int e = 0; e < 6; ++e) out->g[e] += kernel * scale * res * jac[e];
}

Normal Accumulate(const PyramidLevel& li, const PyramidLevel& lj, const Eigen::Isometry3d& t,
                  int stride, double max_distance, double min_cos, double huber, double tukey,
                  double depth_noise, double photometric, bool information,
                  const std::vector<std::uint8_t>* skip = nullptr,
                  std::vector<std::uint8_t>* movers = nullptr, double mover_m = 0.0) {
  Normal out;
  const Eigen::Matrix3f r = t.rotation().cast<float>();
  const Eigen::Vector3f tr = t.translation().cast<float>();
  const Pinhole& c = li.camera;
  const float fx = static_cast<float>(c.fx), fy = static_cast<float>(c.fy);
  const float cx = static_cast<float>(c.cx), cy = static_cast<float>(c.cy);
  const float max_d2 = static_cast<float>(max_distance * max_distance);
  const float fmin_cos = static_cast<float>(min_cos);
  const float max_distance_f = static_cast<float>(max_distance),
              noise_f = static_cast<float>(depth_noise);
  const int wj = lj.camera.width, hj = lj.camera.height;
  for (int v = 0; v < hj; v += stride) {
    for (int u = 0; u < wj; u += stride) {
      const int index = v * wj + u;
      if (!lj.Valid(index)) continue;
      if (skip != nullptr && (*skip)[static_cast<std::size_t>(index)] != 0) continue;
      ++out.sampled;
      const Eigen::Vector3f p = r * lj.vertices[static_cast<std::size_t>(index)] + tr;
      if (p.z() <= 0.0f) continue;
      const float fu = fx * p.x() / p.z() + cx + 0.5f, fv = fy * p.y() / p.z() + cy + 0.5f;
      if (!(fu >= 0.0f && fv >= 0.0f)) continue;                       // also NaN
      const int pu = static_cast<int>(fu), pv = static_cast<int>(fv);  // rounded: both are >= 0
      if (pu >= c.width || pv >= c.height) continue;
      const int k = pv * c.width + pu;
      if (photometric > 0.0)
        AddPhotometric(li, lj, index, p, fu - 0.5f, fv - 0.5f, photometric, tukey > 0.0, &out);
      if (information) {
        // Visibility: i saw through the place where j's point now lies.
        const float zi = li.vertices[static_cast<std::size_t>(k)].z();
        if (!std::isnan(zi)) {
          ++out.seen;
          const float margin = max_distance_f + 3.0f * noise_f * zi * zi;
          if (p.z() < zi - margin) ++out.in_free_space;
        }
      }
      if (!li.Valid(k)) continue;
      const Eigen::Vector3f& target = li.vertices[static_cast<std::size_t>(k)];
      const Eigen::Vector3f& n = li.normals[static_cast<std::size_t>(k)];
      const Eigen::Vector3f d = p - target;
      if (d.squaredNorm() > max_d2) continue;
      if ((r * lj.normals[static_cast<std::size_t>(index)]).dot(n) < fmin_cos) continue;
      const double res = n.dot(d);
      if (movers != nullptr && std::abs(res) > mover_m)
        (*movers)[static_cast<std::size_t>(index)] = 1;
      const Eigen::Vector3f pn = p.cross(n);
      const double jac[6] = {pn.x(), pn.y(), pn.z(), n.x(), n.y(), n.z()};
      const double a = std::abs(res);
      // Depth noise grows with z^2: a far point's residual is mostly noise.
      const double noise = 1.0 + depth_noise * target.z() * target.z() / 0.005;
      // Tukey's biweight (when asked) ignores what moved: a child walking
      // through the view; Huber only weighs it less, and near points weigh most.
      double kernel = a <= huber ? 1.0 : huber / a;
      if (tukey > 0.0) {
        const double x = a / tukey;
        kernel = x < 1.0 ? (1.0 - x * x) * (1.0 - x * x) : 0.0;
      }
      const double w = kernel / (noise * noise);
      Normal::Add(out.h, jac, w);
      if (information) Normal::Add(out.info, jac, 1.0);
      for (int e = 0; e < 6; ++e) out.g[e] += w * res * jac[e];
      out.sum_sq += res * res;
      ++out.n;
    }
  }
  return out;
}

Eigen::Isometry3d Exp(const Vector6& delta) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d w = delta.head<3>();
  const double angle = w.norm();
  if (angle > 0.0) e.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
  e.translation() = delta.tail<3>();
  return e;
}

}  // namespace

DenseResult RefineDense(const PreparedFrame& i, const PreparedFrame& j,
                        const Eigen::Isometry3d& start, const OdometryConfig& config,
                        bool near_start, bool mask_movers) {
  const double tukey = near_start ? config.tukey : 0.0;
  DenseResult result;
  Eigen::Isometry3d t = start;
  const int levels = static_cast<int>(std::min(i.levels.size(), j.levels.size()));
  const double min_cos = std::cos(config.max_normal_angle_deg * M_PI / 180.0);
  int iterations = config.iterations_coarse;
  Normal last;  // the last full-resolution linearisation: the result's statistics
  for (int l = levels - 1; l >= 0; --l) {
    const PyramidLevel& li = i.levels[static_cast<std::size_t>(l)];
    const PyramidLevel& lj = j.levels[static_cast<std::size_t>(l)];
    const int stride = l == 0 ? std::max(1, config.finest_stride) : 1;
    const double max_distance = config.max_correspondence * (1 + l);
    // From a start the prior vouches for, what disagrees with it by more
    // than the mover gate is left out of the whole level: a child's points,
    // which the static room does not explain, cannot then pull the estimate
    // over step by step. (Without a prior the start may be a centimetre off,
    // and the gate would drop the room's own points: Redwood 0.35 -> 0.55 mm.)
    std::vector<std::uint8_t> movers;
    if (near_start && mask_movers && config.mover_gate > 0.0) {
      movers.assign(lj.vertices.size(), 0);
      Accumulate(li, lj, t, stride, max_distance, min_cos, config.huber, tukey, config.depth_noise,
                 0.0, false, nullptr, &movers, config.mover_gate);
    }
    // The photometric term at the coarse levels only: there it holds what
    // geometry cannot; at full resolution depth alone is as precise and 12 %
    // cheaper (callgrind, Redwood: 3.30 against 3.75 G instructions).
    for (int it = 0; it < iterations; ++it) {
      Normal n = Accumulate(li, lj, t, stride, max_distance, min_cos, config.huber, tukey,
                            config.depth_noise, l > 0 ? config.photometric : 0.0, l == 0,
                            movers.empty() ? nullptr : &movers);
      if (n.n < 6) break;
      const Vector6 delta = Normal::Full(n.h).ldlt().solve(-Eigen::Map<const Vector6>(n.g));
      if (!delta.allFinite()) break;
      t = Exp(delta) * t;
      if (l == 0) last = n;
      if (delta.head<3>().norm() < 1e-5 && delta.tail<3>().norm() < 1e-5)
        break;  // 10 um, 0.0006 deg
    }
    iterations = std::max(1, iterations / 2);
  }
  if (last.sampled == 0)  // no step at full resolution: measure where the estimate is
    last = Accumulate(i.levels[0], j.levels[0], t, std::max(1, config.finest_stride),
                      config.max_correspondence, min_cos, config.huber, tukey, config.depth_noise,
                      config.photometric, true);
  const Normal& final_state = last;
  result.i_from_j = t;
  result.information = Normal::Full(final_state.info);
  result.correspondences = final_state.n;
  result.overlap =
      final_state.sampled > 0 ? static_cast<double>(final_state.n) / final_state.sampled : 0.0;
  result.rms_m = final_state.n > 0 ? std::sqrt(final_state.sum_sq / final_state.n) : 0.0;
  result.free_space = final_state.seen > 0
                          ? static_cast<double>(final_state.in_free_space) / final_state.seen
                          : 0.0;
  return result;
}

}  // namespace classmate::rgbd

#include "engine/sim/rasterizer.h"

#include <algorithm>
#include <cmath>

namespace classmate::sim {

void Rasterizer::Reset(const CameraIntrinsics& k, float near_z) {
  k_ = k;
  near_ = near_z;
  const auto n = static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
  inv_z_.assign(n, 0.0f);
  surface_.assign(n, kEmpty);
}

void Rasterizer::Draw(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                      std::int32_t surface) {
  const Eigen::Vector3f in[3] = {a, b, c};
  int inside = 0;
  for (const auto& p : in) inside += p.z() >= near_ ? 1 : 0;
  if (inside == 0) return;
  // Inverse depth from the triangle's plane n.X = d (exact, and independent
  // of how far outside the image the clipped vertices project):
  //   1/z = (n . ((u - cx) / fx, (v - cy) / fy, 1)) / d.
  const Eigen::Vector3d a3 = a.cast<double>();
  const Eigen::Vector3d n = (b.cast<double>() - a3).cross(c.cast<double>() - a3);
  const double d = n.dot(a3);
  if (std::abs(d) < 1e-12 * n.norm()) return;  // edge-on through the camera
  Plane plane;
  plane.dwdx = static_cast<float>(n.x() / (k_.fx * d));
  plane.dwdy = static_cast<float>(n.y() / (k_.fy * d));
  plane.wc = static_cast<float>((n.z() - n.x() * k_.cx / k_.fx - n.y() * k_.cy / k_.fy) / d);
  if (inside == 3) {
    DrawProjected(in, plane, surface);
    return;
  }
  // Clip against the near plane (Sutherland-Hodgman, one plane): 3 or 4 vertices.
  Eigen::Vector3f out[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3f& p = in[i];
    const Eigen::Vector3f& q = in[(i + 1) % 3];
    const bool p_in = p.z() >= near_, q_in = q.z() >= near_;
    if (p_in) out[count++] = p;
    if (p_in != q_in) {
      const float t = (near_ - p.z()) / (q.z() - p.z());
      out[count++] = p + t * (q - p);
    }
  }
  const Eigen::Vector3f t0[3] = {out[0], out[1], out[2]};
  DrawProjected(t0, plane, surface);
  if (count == 4) {
    const Eigen::Vector3f t1[3] = {out[0], out[2], out[3]};
    DrawProjected(t1, plane, surface);
  }
}

void Rasterizer::DrawProjected(const Eigen::Vector3f* v, const Plane& plane, std::int32_t surface) {
  float x[3], y[3];
  for (int i = 0; i < 3; ++i) {
    const float w = 1.0f / v[i].z();
    x[i] = static_cast<float>(k_.fx) * v[i].x() * w + static_cast<float>(k_.cx);
    y[i] = static_cast<float>(k_.fy) * v[i].y() * w + static_cast<float>(k_.cy);
  }
  float area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (std::abs(area) < 1e-9f) return;
  if (area < 0) {  // make it counter-clockwise in image coordinates
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
    area = -area;
  }
  const int W = k_.width, H = k_.height;
  const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({x[0], x[1], x[2]}))));
  const int x1 = std::min(W - 1, static_cast<int>(std::floor(std::max({x[0], x[1], x[2]}))));
  const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({y[0], y[1], y[2]}))));
  const int y1 = std::min(H - 1, static_cast<int>(std::floor(std::max({y[0], y[1], y[2]}))));
  if (x0 > x1 || y0 > y1) return;

  // Edge function of the edge opposite vertex i: E_i(p) = A_i * px + B_i * py + C_i,
  // positive inside.
  float A[3], B[3], C[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    A[i] = y[j] - y[k];
    B[i] = x[k] - x[j];
    C[i] = x[j] * y[k] - x[k] * y[j];
  }
  const float dwdx = plane.dwdx, dwdy = plane.dwdy, wc = plane.wc;
  // Pixels within 1e-3 px outside an edge count as inside, so that shared
  // edges never leave cracks.
  float eps[3];
  for (int i = 0; i < 3; ++i) eps[i] = -1e-3f * std::sqrt(A[i] * A[i] + B[i] * B[i]);
  const auto lo_limit = static_cast<float>(x0), hi_limit = static_cast<float>(x1);
  for (int py = y0; py <= y1; ++py) {
    const auto fy = static_cast<float>(py);
    // The row's span: E_i(x) = A_i x + (B_i y + C_i) >= eps_i for all three edges.
    float lo = lo_limit, hi = hi_limit;
    bool empty = false;
    for (int i = 0; i < 3; ++i) {
      const float r = B[i] * fy + C[i];
      if (A[i] > 0.0f) {
        lo = std::max(lo, (eps[i] - r) / A[i]);
      } else if (A[i] < 0.0f) {
        hi = std::min(hi, (eps[i] - r) / A[i]);
      } else if (r < eps[i]) {
        empty = true;
      }
    }
    if (empty || lo > hi) continue;
    const int xa = static_cast<int>(std::ceil(lo)), xb = static_cast<int>(std::floor(hi));
    float wz = dwdx * static_cast<float>(xa) + dwdy * fy + wc;
    float* depth = inv_z_.data() + static_cast<std::size_t>(py) * static_cast<std::size_t>(W);
    std::int32_t* ids = surface_.data() + static_cast<std::size_t>(py) * static_cast<std::size_t>(W);
    for (int px = xa; px <= xb; ++px) {
      if (wz > depth[px]) {
        depth[px] = wz;
        ids[px] = surface;
      }
      wz += dwdx;
    }
  }
}

}  // namespace classmate::sim

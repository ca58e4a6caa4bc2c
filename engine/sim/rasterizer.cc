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
  const float eps = -1e-4f * area;  // closes hairline cracks between shared edges
  for (int py = y0; py <= y1; ++py) {
    const auto fy = static_cast<float>(py);
    float e0 = A[0] * x0 + B[0] * fy + C[0];
    float e1 = A[1] * x0 + B[1] * fy + C[1];
    float e2 = A[2] * x0 + B[2] * fy + C[2];
    float wz = dwdx * x0 + dwdy * fy + wc;
    const std::size_t row = static_cast<std::size_t>(py) * static_cast<std::size_t>(W);
    for (int px = x0; px <= x1; ++px) {
      if (e0 >= eps && e1 >= eps && e2 >= eps) {
        const std::size_t i = row + static_cast<std::size_t>(px);
        if (wz > inv_z_[i]) {
          inv_z_[i] = wz;
          surface_[i] = surface;
        }
      }
      e0 += A[0];
      e1 += A[1];
      e2 += A[2];
      wz += dwdx;
    }
  }
}

}  // namespace classmate::sim

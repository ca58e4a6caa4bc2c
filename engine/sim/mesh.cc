#include "engine/sim/mesh.h"

#include <algorithm>
#include <cmath>

namespace classmate::sim {
namespace {

Eigen::Vector3f V(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

class PartBuilder {
 public:
  explicit PartBuilder(Mesh* m) : m_(m), first_vertex_(m->vertices.size()) {
    part_.first_triangle = static_cast<std::uint32_t>(m->triangles.size());
  }
  std::uint32_t Vertex(const Eigen::Vector3f& p) {
    m_->vertices.push_back(p);
    return static_cast<std::uint32_t>(m_->vertices.size() - 1);
  }
  std::uint32_t AddSurface(const Surface& s) {
    m_->surfaces.push_back(s);
    return static_cast<std::uint32_t>(m_->surfaces.size() - 1);
  }
  void Tri(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t s) {
    m_->triangles.push_back({a, b, c, s});
  }
  /// Quad a-b-c-d counter-clockwise seen from outside.
  void Quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, std::uint32_t s) {
    Tri(a, b, c, s);
    Tri(a, c, d, s);
  }
  ~PartBuilder() {
    part_.triangle_count = static_cast<std::uint32_t>(m_->triangles.size()) - part_.first_triangle;
    if (part_.triangle_count == 0) return;
    Eigen::Vector3f lo = m_->vertices[first_vertex_], hi = lo;
    for (std::size_t i = first_vertex_; i < m_->vertices.size(); ++i) {
      lo = lo.cwiseMin(m_->vertices[i]);
      hi = hi.cwiseMax(m_->vertices[i]);
    }
    part_.center = 0.5f * (lo + hi);
    part_.radius = 0.5f * (hi - lo).norm();
    m_->parts.push_back(part_);
  }

 private:
  Mesh* m_;
  std::size_t first_vertex_;
  MeshPart part_;
};

Surface Base(const world::Solid& s) {
  Surface f;
  f.object_id = s.object_id;
  f.material = s.material;
  f.color = s.color;
  f.texture_seed = s.texture_seed;
  f.kind = s.texture_seed != 0 ? Surface::Kind::kPoster : Surface::Kind::kPlain;
  return f;
}

void AddCylinder(Mesh* mesh, const Eigen::Vector2d& c, double r, double z0, double z1,
                 const Surface& base, int segments) {
  PartBuilder pb(mesh);
  std::vector<std::uint32_t> bottom, top;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    bottom.push_back(pb.Vertex(V(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z0)));
    top.push_back(pb.Vertex(V(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z1)));
  }
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    Surface f = base;
    const double a = 2.0 * M_PI * (i + 0.5) / segments;
    f.normal = V(std::cos(a), std::sin(a), 0.0);
    const auto si = static_cast<std::size_t>(i), sj = static_cast<std::size_t>(j);
    pb.Quad(bottom[si], bottom[sj], top[sj], top[si], pb.AddSurface(f));
  }
  Surface cap = base;
  if (cap.kind == Surface::Kind::kChild) cap.z_split = -1e9f;  // the head seen from above
  cap.normal = V(0, 0, 1);
  const std::uint32_t top_s = pb.AddSurface(cap);
  cap.normal = V(0, 0, -1);
  const std::uint32_t bottom_s = pb.AddSurface(cap);
  for (int i = 1; i + 1 < segments; ++i) {
    const auto si = static_cast<std::size_t>(i);
    pb.Tri(top[0], top[si], top[si + 1], top_s);
    if (z0 > 1e-6) pb.Tri(bottom[0], bottom[si + 1], bottom[si], bottom_s);
  }
}

double SignedArea(const std::vector<Eigen::Vector2d>& p) {
  double a = 0.0;
  for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) a += p[j].x() * p[i].y() - p[i].x() * p[j].y();
  return 0.5 * a;
}

double Cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

void Mesh::AddSolid(const world::Solid& s, int cylinder_segments) {
  const Surface base = Base(s);
  if (s.shape == world::Solid::Shape::kCylinder) {
    AddCylinder(this, s.cylinder.center, s.cylinder.radius, s.cylinder.z_min, s.cylinder.z_max, base,
                cylinder_segments);
    return;
  }
  const world::Box& b = s.box;
  PartBuilder pb(this);
  const Eigen::Vector2d ax(std::cos(b.yaw), std::sin(b.yaw)), ay(-ax.y(), ax.x());
  const Eigen::Vector2d hx = ax * b.half_size.x(), hy = ay * b.half_size.y();
  // Corners counter-clockwise: (-,-), (+,-), (+,+), (-,+).
  const Eigen::Vector2d corner[4] = {b.center - hx - hy, b.center + hx - hy, b.center + hx + hy,
                                     b.center - hx + hy};
  std::uint32_t lo[4], hi[4];
  for (int i = 0; i < 4; ++i) {
    lo[i] = pb.Vertex(V(corner[i].x(), corner[i].y(), b.z_min));
    hi[i] = pb.Vertex(V(corner[i].x(), corner[i].y(), b.z_max));
  }
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    Surface f = base;
    const Eigen::Vector2d edge = (corner[j] - corner[i]).normalized();
    f.normal = V(edge.y(), -edge.x(), 0.0);
    f.origin = V(corner[i].x(), corner[i].y(), b.z_min);
    f.u_axis = V(edge.x(), edge.y(), 0.0);
    f.v_axis = V(0, 0, 1);
    pb.Quad(lo[i], lo[j], hi[j], hi[i], pb.AddSurface(f));
  }
  Surface top = base;
  top.normal = V(0, 0, 1);
  top.origin = V(corner[0].x(), corner[0].y(), b.z_max);
  top.u_axis = V(ax.x(), ax.y(), 0);
  top.v_axis = V(ay.x(), ay.y(), 0);
  pb.Quad(hi[0], hi[1], hi[2], hi[3], pb.AddSurface(top));
  if (b.z_min > 1e-6) {
    Surface bottom = top;
    bottom.normal = V(0, 0, -1);
    pb.Quad(lo[0], lo[3], lo[2], lo[1], pb.AddSurface(bottom));
  }
}

void Mesh::AddFloor(const std::vector<Eigen::Vector2d>& outline, int object_id) {
  std::vector<Eigen::Vector2d> poly = outline;
  if (poly.size() < 3) return;
  if (SignedArea(poly) < 0) std::reverse(poly.begin(), poly.end());
  PartBuilder pb(this);
  Surface f;
  f.kind = Surface::Kind::kFloor;
  f.object_id = object_id;
  f.color = {205, 185, 150};
  f.normal = V(0, 0, 1);
  const std::uint32_t s = pb.AddSurface(f);
  std::vector<std::uint32_t> idx;
  for (const auto& p : poly) idx.push_back(pb.Vertex(V(p.x(), p.y(), 0.0)));
  // Ear clipping.
  std::vector<std::size_t> rest(poly.size());
  for (std::size_t i = 0; i < rest.size(); ++i) rest[i] = i;
  std::size_t guard = 0;
  while (rest.size() > 3 && guard++ < 10000) {
    bool clipped = false;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      const std::size_t ip = rest[(k + rest.size() - 1) % rest.size()], ic = rest[k],
                        in = rest[(k + 1) % rest.size()];
      if (Cross(poly[ip], poly[ic], poly[in]) <= 1e-12) continue;  // reflex
      bool contains = false;
      for (const std::size_t o : rest) {
        if (o == ip || o == ic || o == in) continue;
        if (Cross(poly[ip], poly[ic], poly[o]) >= 0 && Cross(poly[ic], poly[in], poly[o]) >= 0 &&
            Cross(poly[in], poly[ip], poly[o]) >= 0) {
          contains = true;
          break;
        }
      }
      if (contains) continue;
      pb.Tri(idx[ip], idx[ic], idx[in], s);
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate outline: keep what was triangulated
  }
  if (rest.size() == 3) pb.Tri(idx[rest[0]], idx[rest[1]], idx[rest[2]], s);
}

void Mesh::AddChild(const Eigen::Vector2d& center, double radius, double height, world::Rgb shirt,
                    int object_id, int segments) {
  Surface f;
  f.kind = Surface::Kind::kChild;
  f.object_id = object_id;
  f.color = shirt;
  f.z_split = static_cast<float>(height - 0.22);
  AddCylinder(this, center, radius, 0.0, height, f, segments);
}

Mesh BuildStaticMesh(const world::World& world) {
  Mesh mesh;
  mesh.AddFloor(world.floor, 0);
  for (const world::Solid& s : world.solids) {
    const bool thin = s.shape == world::Solid::Shape::kCylinder && s.cylinder.radius < 0.05;
    mesh.AddSolid(s, thin ? 8 : 20);
  }
  return mesh;
}

}  // namespace classmate::sim

#pragma once
// Triangles for the depth camera's rasterizer, built from the world's solids.
// Each triangle points at a Surface: one flat face (a box side, a cylinder
// facet, the floor) with the material, colour, texture and identity that
// the camera shades and reports per pixel.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/world/world.h"

namespace classmate::sim {

struct Surface {
  enum class Kind : std::uint8_t { kPlain, kFloor, kPoster, kChild };
  Kind kind = Kind::kPlain;
  int object_id = 0;
  world::Material material = world::Material::kOpaque;
  world::Rgb color;
  std::uint32_t texture_seed = 0;
  Eigen::Vector3f normal = Eigen::Vector3f::UnitZ();  ///< map frame, outward
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();   ///< texture: face corner
  Eigen::Vector3f u_axis = Eigen::Vector3f::UnitX();  ///< texture: unit axes in the face
  Eigen::Vector3f v_axis = Eigen::Vector3f::UnitY();
  float z_split = 1e9f;  ///< children: above this height the colour is the face's skin tone
};

struct Triangle {
  std::uint32_t a, b, c;  ///< vertex indices, counter-clockwise seen from outside
  std::uint32_t surface;
};

/// A group of triangles with a bounding sphere, for frustum culling.
struct MeshPart {
  std::uint32_t first_triangle = 0, triangle_count = 0;
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  float radius = 0.0f;
};

struct Mesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<Triangle> triangles;
  std::vector<Surface> surfaces;
  std::vector<MeshPart> parts;

  void Clear() { vertices.clear(); triangles.clear(); surfaces.clear(); parts.clear(); }
  /// Appends an upright box or cylinder (cylinders with `segments` facets).
  void AddSolid(const world::Solid& solid, int cylinder_segments);
  /// Appends the floor polygon (ear-clipped) at z = 0.
  void AddFloor(const std::vector<Eigen::Vector2d>& outline, int object_id);
  /// Appends a child: a cylinder with a shirt colour and a head-coloured top.
  void AddChild(const Eigen::Vector2d& center, double radius, double height, world::Rgb shirt,
                int object_id, int segments);
};

/// The static part of a world: floor and every solid.
Mesh BuildStaticMesh(const world::World& world);

}  // namespace classmate::sim

#pragma once
// The simulated classroom: static geometry, posters, named places, and the
// children that move in it. Everything is in the `map` frame, metres, z up from
// the floor. A world is loaded from YAML (docs/worlds.md) and compiled into
// primitive solids that the sensors and the views share.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/common/rigid2.h"

namespace classmate::world {

/// How a surface answers a laser and a depth camera.
enum class Material : std::uint8_t {
  kOpaque,  ///< returns laser and depth normally
  kGlass,   ///< transparent: no laser return, no depth
  kDark,    ///< absorbs the laser and the IR pattern: no return, no depth
};

/// Ground-truth class of an object, stored per beam and per depth pixel.
/// Values are stable: they are written into session files.
enum class ObjectClass : std::uint8_t {
  kNone = 0,  ///< nothing hit (max range, sky)
  kFloor = 1,
  kWall = 2,
  kGlass = 3,
  kTable = 4,
  kChair = 5,
  kShelf = 6,
  kCubby = 7,
  kToy = 8,
  kMat = 9,
  kBook = 10,
  kChild = 11,
  kPoster = 12,
  kOther = 13,
};

const char* ToString(ObjectClass cls);
const char* ToString(Material material);

struct Rgb {
  std::uint8_t r = 200, g = 200, b = 200;
};

/// An upright box: a rectangle in the plane, rotated by `yaw`, spanning [z_min, z_max].
struct Box {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double yaw = 0.0;                                   ///< radians
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();  ///< along the box's own x and y
  double z_min = 0.0;
  double z_max = 0.0;
};

/// An upright cylinder spanning [z_min, z_max].
struct Cylinder {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;
  double z_min = 0.0;
  double z_max = 0.0;
};

/// One primitive piece of an object (a wall segment, a table leg, a table top).
struct Solid {
  enum class Shape : std::uint8_t { kBox, kCylinder };
  Shape shape = Shape::kBox;
  Box box;            ///< valid when shape == kBox
  Cylinder cylinder;  ///< valid when shape == kCylinder
  Material material = Material::kOpaque;
  Rgb color;
  std::uint32_t texture_seed = 0;  ///< non-zero: a procedural poster pattern on the faces
  int object_id = 0;               ///< index into World::objects
};

/// A thing with an identity: a wall polyline, a table, a child.
struct Object {
  int id = 0;  ///< equals the index in World::objects; ground truth refers to it
  std::string name;
  ObjectClass cls = ObjectClass::kOther;
  bool dynamic = false;  ///< children: their solids are placed by the simulator
};

struct Place {
  std::string name;
  Rigid2 map_from_place;
};

/// A child walks between waypoints (or at random), pauses, and sometimes
/// heads for the robot's path.
struct ChildSpec {
  enum class Behaviour : std::uint8_t { kWaypoints, kRandom };
  int object_id = 0;
  std::string name;
  double radius = 0.2;   ///< metres, 0.15..0.25
  double height = 1.0;   ///< metres, 0.9..1.2
  double speed_min = 0.3;  ///< m/s
  double speed_max = 1.2;  ///< m/s
  double pause_min = 0.5;  ///< s
  double pause_max = 3.0;  ///< s
  double cross_robot_path_probability = 0.2;  ///< per new leg
  Behaviour behaviour = Behaviour::kRandom;
  std::vector<Eigen::Vector2d> waypoints;  ///< first one is the start
  Rgb color{230, 120, 80};
};

/// The room's light as the camera shades it: a surface facing `direction`
/// (towards the light, map frame) gets ambient + diffuse, one facing away
/// gets ambient. Randomised by the room generator so a detector trained on
/// generated rooms does not learn one room's lighting.
struct Lighting {
  Eigen::Vector3d direction = Eigen::Vector3d(0.35, 0.25, 0.9);
  double ambient = 0.55;
  double diffuse = 0.5;
};

struct World {
  std::string name;
  std::string source_path;               ///< file it was loaded from, if any
  std::vector<Eigen::Vector2d> floor;    ///< floor outline polygon (counter-clockwise)
  std::vector<Object> objects;
  std::vector<Solid> solids;             ///< static solids only
  std::vector<Place> places;
  std::vector<ChildSpec> children;
  Rigid2 robot_start;
  Lighting lighting;

  /// Axis-aligned bounds of the floor and every static solid.
  Eigen::AlignedBox2d Bounds() const;
  /// Tallest static solid, for the 3D view's camera.
  double MaxHeight() const;
};

/// The axis-aligned box around a solid's footprint.
Eigen::AlignedBox2d FootprintBounds(const Solid& solid);

/// True where p lies inside the floor polygon.
bool InsideFloor(const World& world, const Eigen::Vector2d& p);

}  // namespace classmate::world

#include "engine/world/world_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

namespace classmate::world {

WorldFormatError::WorldFormatError(std::string file, int line, std::string field,
                                   const std::string& problem)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " +
                         (field.empty() ? std::string() : field + ": ") + problem),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)) {}

namespace {

constexpr double kDegToRad = M_PI / 180.0;

// A YAML node together with its path ("objects[3].size") for error messages.
class Field {
 public:
  Field(YAML::Node node, std::string path, const std::string* file, int parent_line)
      : node_(std::move(node)), path_(std::move(path)), file_(file), parent_line_(parent_line) {}

  bool present() const { return node_.IsDefined() && !node_.IsNull(); }
  const std::string& path() const { return path_; }

  int line() const {
    if (node_.IsDefined() && node_.Mark().line >= 0) return node_.Mark().line + 1;
    return parent_line_;
  }

  [[noreturn]] void Fail(const std::string& problem) const {
    throw WorldFormatError(*file_, line(), path_, problem);
  }

  Field operator[](const std::string& key) const {
    if (!node_.IsMap()) Fail("expected a mapping");
    return Field(node_[key], path_.empty() ? key : path_ + "." + key, file_, line());
  }

  Field Required(const std::string& key) const {
    Field f = (*this)[key];
    if (!f.present()) f.Fail("required field is missing");
    return f;
  }

  std::size_t size() const {
    if (!node_.IsSequence()) Fail("expected a list");
    return node_.size();
  }
  Field at(std::size_t i) const {
    return Field(node_[i], path_ + "[" + std::to_string(i) + "]", file_, line());
  }

  void ForEach(const std::function<void(const Field&)>& fn) const {
    if (!present()) return;
    for (std::size_t i = 0; i < size(); ++i) fn(at(i));
  }

  double Number() const {
    if (!node_.IsScalar()) Fail("expected a number");
    try {
      const double v = node_.as<double>();
      if (!std::isfinite(v)) Fail("expected a finite number");
      return v;
    } catch (const YAML::Exception&) {
      Fail("expected a number, got '" + node_.Scalar() + "'");
    }
  }
  double Number(double fallback) const { return present() ? Number() : fallback; }
  double Positive(double fallback) const {
    const double v = Number(fallback);
    if (v <= 0.0) Fail("must be positive");
    return v;
  }
  double Positive() const {
    const double v = Number();
    if (v <= 0.0) Fail("must be positive");
    return v;
  }

  std::string Text() const {
    if (!node_.IsScalar()) Fail("expected a string");
    return node_.Scalar();
  }
  std::string Text(const std::string& fallback) const { return present() ? Text() : fallback; }

  std::vector<double> Numbers(std::size_t min_n, std::size_t max_n) const {
    const std::size_t n = size();
    if (n < min_n || n > max_n) {
      Fail(min_n == max_n ? "expected " + std::to_string(min_n) + " numbers"
                          : "expected " + std::to_string(min_n) + " to " +
                                std::to_string(max_n) + " numbers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).Number());
    return out;
  }

  Eigen::Vector2d Point() const {
    const auto v = Numbers(2, 2);
    return {v[0], v[1]};
  }

  std::vector<Eigen::Vector2d> Points(std::size_t min_n) const {
    std::vector<Eigen::Vector2d> pts;
    ForEach([&](const Field& f) { pts.push_back(f.Point()); });
    if (pts.size() < min_n) Fail("expected at least " + std::to_string(min_n) + " points");
    return pts;
  }

  /// [x, y] or [x, y, yaw_deg]
  Rigid2 Pose() const {
    const auto v = Numbers(2, 3);
    return {v[0], v[1], v.size() == 3 ? NormalizeAngle(v[2] * kDegToRad) : 0.0};
  }

 private:
  YAML::Node node_;
  std::string path_;
  const std::string* file_;
  int parent_line_;
};

Material ParseMaterial(const Field& f, Material fallback) {
  if (!f.present()) return fallback;
  const std::string s = f.Text();
  if (s == "opaque") return Material::kOpaque;
  if (s == "glass") return Material::kGlass;
  if (s == "dark") return Material::kDark;
  f.Fail("expected one of opaque, glass, dark; got '" + s + "'");
}

ObjectClass ParseClass(const Field& f, ObjectClass fallback) {
  if (!f.present()) return fallback;
  const std::string s = f.Text();
  for (int c = static_cast<int>(ObjectClass::kWall); c <= static_cast<int>(ObjectClass::kOther);
       ++c) {
    const auto cls = static_cast<ObjectClass>(c);
    if (s == ToString(cls) && cls != ObjectClass::kChild) return cls;
  }
  f.Fail("unknown object class '" + s +
         "' (wall, glass, table, chair, shelf, cubby, toy, mat, book, poster, other)");
}

Rgb ParseColor(const Field& f, Rgb fallback) {
  if (!f.present()) return fallback;
  const auto v = f.Numbers(3, 3);
  Rgb c;
  std::uint8_t* dst[3] = {&c.r, &c.g, &c.b};
  for (int i = 0; i < 3; ++i) {
    if (v[i] < 0 || v[i] > 255) f.at(i).Fail("colour components run from 0 to 255");
    *dst[i] = static_cast<std::uint8_t>(std::lround(v[i]));
  }
  return c;
}

class Builder {
 public:
  explicit Builder(World* world) : w_(world) {}

  int AddObject(const std::string& name, ObjectClass cls, bool dynamic = false) {
    Object o;
    o.id = static_cast<int>(w_->objects.size());
    o.name = name;
    o.cls = cls;
    o.dynamic = dynamic;
    w_->objects.push_back(o);
    return o.id;
  }

  void AddBox(int object, const Eigen::Vector2d& c, double yaw, const Eigen::Vector2d& half,
              double z0, double z1, Material m, Rgb color, std::uint32_t texture = 0) {
    Solid s;
    s.shape = Solid::Shape::kBox;
    s.box = Box{c, yaw, half, z0, z1};
    s.material = m;
    s.color = color;
    s.texture_seed = texture;
    s.object_id = object;
    w_->solids.push_back(s);
  }

  void AddCylinder(int object, const Eigen::Vector2d& c, double r, double z0, double z1,
                   Material m, Rgb color) {
    Solid s;
    s.shape = Solid::Shape::kCylinder;
    s.cylinder = Cylinder{c, r, z0, z1};
    s.material = m;
    s.color = color;
    s.object_id = object;
    w_->solids.push_back(s);
  }

  void Wall(const Field& f, std::size_t index) {
    const auto pts = f.Required("points").Points(2);
    const Material m = ParseMaterial(f["material"], Material::kOpaque);
    const ObjectClass cls = m == Material::kGlass ? ObjectClass::kGlass : ObjectClass::kWall;
    const double height = f["height"].Positive(2.5);
    const double thickness = f["thickness"].Positive(0.1);
    const Rgb fallback = m == Material::kGlass ? Rgb{170, 210, 230}
                         : m == Material::kDark ? Rgb{45, 45, 50}
                                                : Rgb{235, 228, 210};
    const Rgb color = ParseColor(f["color"], fallback);
    const int id = AddObject(f["name"].Text("wall " + std::to_string(index)), cls);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Eigen::Vector2d d = pts[i + 1] - pts[i];
      const double len = d.norm();
      if (len < 1e-6) f["points"].at(i + 1).Fail("repeats the previous point");
      // Extend each segment by half the thickness so corners close.
      AddBox(id, 0.5 * (pts[i] + pts[i + 1]), std::atan2(d.y(), d.x()),
             {0.5 * len + 0.5 * thickness, 0.5 * thickness}, 0.0, height, m, color);
    }
  }

  void Thing(const Field& f, std::size_t index) {
    const std::string type = f.Required("type").Text();
    const Rigid2 pose = f.Required("pose").Pose();
    const Eigen::Vector2d c = pose.translation();
    const Material m = ParseMaterial(f["material"], Material::kOpaque);
    if (type == "table") {
      const auto size = f.Required("size").Numbers(2, 2);
      const double h = f["height"].Positive(0.55);
      const double top = f["top_thickness"].Positive(0.03);
      const double leg = f["leg_radius"].Positive(0.025);
      if (top >= h) f["top_thickness"].Fail("must be less than the height");
      const Rgb color = ParseColor(f["color"], {190, 140, 90});
      const int id = AddObject(f["name"].Text("table " + std::to_string(index)),
                               ParseClass(f["class"], ObjectClass::kTable));
      AddBox(id, c, pose.theta, {0.5 * size[0], 0.5 * size[1]}, h - top, h, m, color);
      Legs(id, pose, size[0], size[1], leg, h - top, m, ParseColor(f["leg_color"], {120, 120, 125}));
    } else if (type == "chair") {
      const auto size = f["size"].present() ? f["size"].Numbers(2, 2) : std::vector<double>{0.32, 0.32};
      const double seat = f["seat_height"].Positive(0.3);
      const double back = f["back_height"].Number(0.6);
      const double leg = f["leg_radius"].Positive(0.012);
      const Rgb color = ParseColor(f["color"], {70, 140, 210});
      const int id = AddObject(f["name"].Text("chair " + std::to_string(index)),
                               ParseClass(f["class"], ObjectClass::kChair));
      AddBox(id, c, pose.theta, {0.5 * size[0], 0.5 * size[1]}, seat - 0.02, seat, m, color);
      Legs(id, pose, size[0], size[1], leg, seat - 0.02, m, {110, 110, 115});
      if (back > seat) {
        // The back rises along the chair's -x edge.
        const Eigen::Vector2d off = pose * Eigen::Vector2d(-0.5 * size[0] + 0.01, 0.0);
        AddBox(id, off, pose.theta, {0.01, 0.5 * size[1]}, seat, back, m, color);
      }
    } else if (type == "box") {
      const auto size = f.Required("size").Numbers(3, 3);
      const double z = f["z"].Number(0.0);
      const ObjectClass cls = ParseClass(f["class"], ObjectClass::kOther);
      const Rgb color = ParseColor(f["color"], DefaultColor(cls));
      const int id = AddObject(f["name"].Text(std::string(ToString(cls)) + " " + std::to_string(index)), cls);
      if (size[0] <= 0 || size[1] <= 0 || size[2] <= 0) f["size"].Fail("must be positive");
      AddBox(id, c, pose.theta, {0.5 * size[0], 0.5 * size[1]}, z, z + size[2], m, color);
    } else if (type == "cylinder") {
      const double r = f.Required("radius").Positive();
      const double h = f.Required("height").Positive();
      const double z = f["z"].Number(0.0);
      const ObjectClass cls = ParseClass(f["class"], ObjectClass::kOther);
      const int id = AddObject(f["name"].Text(std::string(ToString(cls)) + " " + std::to_string(index)), cls);
      AddCylinder(id, c, r, z, z + h, m, ParseColor(f["color"], DefaultColor(cls)));
    } else {
      f["type"].Fail("unknown object type '" + type + "' (table, chair, box, cylinder)");
    }
  }

  void Poster(const Field& f, std::size_t index) {
    // A poster hangs on a wall: `pose` is its centre on the wall face and the
    // direction it faces (into the room).
    const Rigid2 pose = f.Required("pose").Pose();
    const auto size = f.Required("size").Numbers(2, 2);
    const double z = f["z"].Number(0.8);
    const auto seed = static_cast<std::uint32_t>(f["pattern"].Number(static_cast<double>(index + 1)));
    const int id = AddObject(f["name"].Text("poster " + std::to_string(index)), ObjectClass::kPoster);
    const double t = 0.004;
    const Eigen::Vector2d c = pose * Eigen::Vector2d(-0.5 * t, 0.0);  // face flush with the pose
    AddBox(id, c, pose.theta, {0.5 * t, 0.5 * size[0]}, z, z + size[1], Material::kOpaque,
           {240, 240, 240}, seed == 0 ? 1 : seed);
  }

  void Child(const Field& f, std::size_t index) {
    ChildSpec c;
    c.name = f["name"].Text("child " + std::to_string(index + 1));
    c.radius = f["radius"].Positive(0.2);
    c.height = f["height"].Positive(1.0);
    if (c.radius < 0.1 || c.radius > 0.35) f["radius"].Fail("a child's radius is 0.10 to 0.35 m");
    if (c.height < 0.6 || c.height > 1.5) f["height"].Fail("a child's height is 0.6 to 1.5 m");
    if (f["speed"].present()) {
      const auto v = f["speed"].Numbers(2, 2);
      c.speed_min = v[0];
      c.speed_max = v[1];
      if (v[0] <= 0 || v[1] < v[0]) f["speed"].Fail("expected [min, max] with 0 < min <= max");
    }
    if (f["pause"].present()) {
      const auto v = f["pause"].Numbers(2, 2);
      c.pause_min = v[0];
      c.pause_max = v[1];
      if (v[0] < 0 || v[1] < v[0]) f["pause"].Fail("expected [min, max] with 0 <= min <= max");
    }
    c.cross_robot_path_probability = f["cross_robot_path"].Number(0.2);
    const std::string behaviour = f["behaviour"].Text("random");
    if (behaviour == "random") {
      c.behaviour = ChildSpec::Behaviour::kRandom;
    } else if (behaviour == "waypoints") {
      c.behaviour = ChildSpec::Behaviour::kWaypoints;
    } else {
      f["behaviour"].Fail("expected random or waypoints; got '" + behaviour + "'");
    }
    c.waypoints = f.Required("waypoints").Points(1);
    if (c.behaviour == ChildSpec::Behaviour::kWaypoints && c.waypoints.size() < 2) {
      f["waypoints"].Fail("a waypoints child needs at least 2 waypoints");
    }
    c.color = ParseColor(f["color"], c.color);
    c.object_id = AddObject(c.name, ObjectClass::kChild, /*dynamic=*/true);
    w_->children.push_back(c);
  }

 private:
  static Rgb DefaultColor(ObjectClass cls) {
    switch (cls) {
      case ObjectClass::kShelf: return {160, 110, 70};
      case ObjectClass::kCubby: return {220, 180, 90};
      case ObjectClass::kToy: return {230, 60, 60};
      case ObjectClass::kMat: return {90, 180, 120};
      case ObjectClass::kBook: return {200, 60, 160};
      default: return {180, 180, 180};
    }
  }

  void Legs(int id, const Rigid2& pose, double length, double width, double r, double top,
            Material m, Rgb color) {
    const double dx = 0.5 * length - r - 0.01;
    const double dy = 0.5 * width - r - 0.01;
    for (const double sx : {-1.0, 1.0}) {
      for (const double sy : {-1.0, 1.0}) {
        AddCylinder(id, pose * Eigen::Vector2d(sx * dx, sy * dy), r, 0.0, top, m, color);
      }
    }
  }

  World* w_;
};

}  // namespace

World ParseWorld(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw WorldFormatError(file, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) throw WorldFormatError(file, 1, "", "a world file is a YAML mapping");
  const Field top(root, "", &file, 1);

  World world;
  world.source_path = file;
  world.name = top.Required("name").Text();
  const int version = static_cast<int>(top["version"].Number(1));
  if (version != 1) top["version"].Fail("unsupported world format version " + std::to_string(version));
  world.floor = top.Required("floor").Points(3);

  Builder builder(&world);
  {
    const int floor_id = builder.AddObject("floor", ObjectClass::kFloor);
    (void)floor_id;  // object 0 is always the floor
  }
  std::size_t i = 0;
  top["walls"].ForEach([&](const Field& f) { builder.Wall(f, i++); });
  i = 0;
  top["objects"].ForEach([&](const Field& f) { builder.Thing(f, i++); });
  i = 0;
  top["posters"].ForEach([&](const Field& f) { builder.Poster(f, i++); });
  i = 0;
  top["children"].ForEach([&](const Field& f) { builder.Child(f, i++); });
  top["places"].ForEach([&](const Field& f) {
    world.places.push_back(Place{f.Required("name").Text(), f.Required("pose").Pose()});
  });
  world.robot_start = top.Required("robot").Required("start").Pose();
  if (!InsideFloor(world, world.robot_start.translation())) {
    top["robot"]["start"].Fail("the robot must start on the floor");
  }
  return world;
}

World LoadWorldFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WorldFormatError(path, 0, "", "cannot open the world file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw WorldFormatError(path, 0, "", "cannot read the world file");
  return ParseWorld(text.str(), path);
}

}  // namespace classmate::world

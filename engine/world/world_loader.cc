#include "engine/world/world_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "engine/common/nearest_name.h"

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

// What a file may ask of the programs that use it (docs/worlds.md, "Bounds").
// The simulator rasterises the box around the floor and every static solid
// into a 5 cm clearance grid and the console into a 2 cm floor plan, testing
// every cell against the floor outline: a 52 m square is 1.1 M cells for the
// one and 6.8 M for the other, where a 10^6 m floor was 4 * 10^14 cells and
// std::bad_alloc. The counts bound the solids every LiDAR ray, camera frame
// and raster pass visits.
constexpr double kMaxFloorExtent = 50.0;  // metres, the floor outline's box in x and in y
// The box around the floor and every static solid: the floor's, with room
// for the walls on its edges.
constexpr double kMaxExtent = kMaxFloorExtent + 2.0;
constexpr double kMaxCoordinate = 1000.0;  // metres from the origin; float rendering stays mm-exact
constexpr double kMaxHeight = 10.0;        // metres, any height or z
constexpr double kMaxSize = kMaxFloorExtent;  // metres, any horizontal size
constexpr double kMaxWallThickness = 2.0;     // metres
constexpr double kMaxLegRadius = 1.0;         // metres
constexpr std::size_t kMaxFloorPoints = 100;
constexpr std::size_t kMaxWalls = 500;
constexpr std::size_t kMaxWallSegments = 2000;  // over all walls
constexpr std::size_t kMaxObjects = 2000;
constexpr std::size_t kMaxPosters = 500;
constexpr std::size_t kMaxPlaces = 500;
constexpr std::size_t kMaxChildren = 50;
constexpr std::size_t kMaxWaypoints = 100;
constexpr double kMaxChildSpeed = 5.0;  // m/s, faster than any child runs
constexpr double kMaxPause = 3600.0;    // s

// Numbers in messages: short, and exact for what people type.
std::string NumberText(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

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

  /// Calls fn for each entry of a list of at most max_n entries.
  void ForEach(std::size_t max_n, const std::function<void(const Field&)>& fn) const {
    if (!present()) return;
    if (size() > max_n) {
      Fail("at most " + std::to_string(max_n) + " entries are allowed, got " +
           std::to_string(size()));
    }
    for (std::size_t i = 0; i < size(); ++i) fn(at(i));
  }

  /// Rejects any key of this mapping not in `known`: a misspelt `heigth:`
  /// would otherwise be ignored and the default used without a word.
  void OnlyKeys(const std::vector<std::string>& known, const std::string& what = "") const {
    if (!present()) return;
    if (!node_.IsMap()) Fail("expected a mapping");
    for (const auto& kv : node_) {
      const int key_line = kv.first.Mark().line >= 0 ? kv.first.Mark().line + 1 : line();
      if (!kv.first.IsScalar()) {
        throw WorldFormatError(*file_, key_line, path_, "expected a key name");
      }
      const std::string key = kv.first.Scalar();
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      std::string hint = DidYouMean(key, known);
      if (hint.empty()) {
        hint = " (expected one of";
        for (std::size_t i = 0; i < known.size(); ++i) hint += (i == 0 ? " " : ", ") + known[i];
        hint += ")";
      }
      throw WorldFormatError(
          *file_, key_line, path_.empty() ? key : path_ + "." + key,
          "unknown key" + (what.empty() ? std::string() : " for " + what) + hint);
    }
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
  /// A number in [lo, hi].
  double InRange(double lo, double hi, const char* unit) const {
    const double v = Number();
    if (v < lo || v > hi) {
      Fail(NumberText(v) + " is outside [" + NumberText(lo) + ", " + NumberText(hi) + "]" + unit);
    }
    return v;
  }
  double InRange(double lo, double hi, const char* unit, double fallback) const {
    return present() ? InRange(lo, hi, unit) : fallback;
  }
  /// A length or height in (0, max] metres.
  double Length(double max) const {
    const double v = Positive();
    if (v > max) Fail(NumberText(v) + " m is more than the " + NumberText(max) + " m allowed");
    return v;
  }
  double Length(double max, double fallback) const { return present() ? Length(max) : fallback; }
  /// A list of exactly n lengths in (0, max] metres.
  std::vector<double> Lengths(std::size_t n, double max) const {
    Numbers(n, n);
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(at(i).Length(max));
    return out;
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
    CheckCoordinates(v[0], v[1]);
    return {v[0], v[1]};
  }

  std::vector<Eigen::Vector2d> Points(std::size_t min_n, std::size_t max_n) const {
    std::vector<Eigen::Vector2d> pts;
    ForEach(max_n, [&](const Field& f) { pts.push_back(f.Point()); });
    if (pts.size() < min_n) Fail("expected at least " + std::to_string(min_n) + " points");
    return pts;
  }

  /// [x, y] or [x, y, yaw_deg]
  Rigid2 Pose() const {
    const auto v = Numbers(2, 3);
    CheckCoordinates(v[0], v[1]);
    return {v[0], v[1], v.size() == 3 ? NormalizeAngle(v[2] * kDegToRad) : 0.0};
  }

 private:
  void CheckCoordinates(double x, double y) const {
    if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate) {
      Fail("[" + NumberText(x) + ", " + NumberText(y) + "] is farther than " +
           NumberText(kMaxCoordinate) + " m from the origin");
    }
  }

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
    f.OnlyKeys({"points", "name", "height", "thickness", "material", "color"});
    const auto pts = f.Required("points").Points(2, kMaxWallSegments + 1);
    wall_segments_ += pts.size() - 1;
    if (wall_segments_ > kMaxWallSegments) {
      f["points"].Fail("the walls would have " + std::to_string(wall_segments_) +
                       " segments; at most " + std::to_string(kMaxWallSegments) +
                       " are allowed in all");
    }
    const Material m = ParseMaterial(f["material"], Material::kOpaque);
    const ObjectClass cls = m == Material::kGlass ? ObjectClass::kGlass : ObjectClass::kWall;
    const double height = f["height"].Length(kMaxHeight, 2.5);
    const double thickness = f["thickness"].Length(kMaxWallThickness, 0.1);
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
    CheckExtent(f);
  }

  void Thing(const Field& f, std::size_t index) {
    // Misspellings first, against every key an object can have; then the
    // keys of this type only (a table has no `radius`).
    const std::vector<std::string> common = {"type", "pose", "name", "material", "color", "class"};
    const std::vector<std::string> table = {"size", "height", "top_thickness", "leg_radius",
                                            "leg_color"};
    const std::vector<std::string> chair = {"size", "seat_height", "back_height", "leg_radius"};
    const std::vector<std::string> box = {"size", "z"};
    const std::vector<std::string> cylinder = {"radius", "height", "z"};
    f.OnlyKeys(Join({common, table, chair, box, cylinder}));
    const std::string type = f.Required("type").Text();
    const Rigid2 pose = f.Required("pose").Pose();
    const Eigen::Vector2d c = pose.translation();
    const Material m = ParseMaterial(f["material"], Material::kOpaque);
    if (type == "table") {
      f.OnlyKeys(Join({common, table}), "a table");
      const auto size = f.Required("size").Lengths(2, kMaxSize);
      const double h = f["height"].Length(kMaxHeight, 0.55);
      const double top = f["top_thickness"].Positive(0.03);
      const double leg = f["leg_radius"].Length(kMaxLegRadius, 0.025);
      if (top >= h) f["top_thickness"].Fail("must be less than the height");
      const Rgb color = ParseColor(f["color"], {190, 140, 90});
      const int id = AddObject(f["name"].Text("table " + std::to_string(index)),
                               ParseClass(f["class"], ObjectClass::kTable));
      AddBox(id, c, pose.theta, {0.5 * size[0], 0.5 * size[1]}, h - top, h, m, color);
      Legs(id, pose, size[0], size[1], leg, h - top, m, ParseColor(f["leg_color"], {120, 120, 125}));
    } else if (type == "chair") {
      f.OnlyKeys(Join({common, chair}), "a chair");
      const auto size =
          f["size"].present() ? f["size"].Lengths(2, kMaxSize) : std::vector<double>{0.32, 0.32};
      const double seat = f["seat_height"].Length(kMaxHeight, 0.3);
      const double back = f["back_height"].InRange(0.0, kMaxHeight, " m", 0.6);
      const double leg = f["leg_radius"].Length(kMaxLegRadius, 0.012);
      if (seat <= 0.02) f["seat_height"].Fail("the seat is 0.02 m thick: its height must be more");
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
      f.OnlyKeys(Join({common, box}), "a box");
      const Field size_field = f.Required("size");
      size_field.Numbers(3, 3);
      const std::vector<double> size = {size_field.at(0).Length(kMaxSize),
                                        size_field.at(1).Length(kMaxSize),
                                        size_field.at(2).Length(kMaxHeight)};
      const double z = f["z"].InRange(0.0, kMaxHeight, " m", 0.0);
      const ObjectClass cls = ParseClass(f["class"], ObjectClass::kOther);
      const Rgb color = ParseColor(f["color"], DefaultColor(cls));
      const int id =
          AddObject(f["name"].Text(std::string(ToString(cls)) + " " + std::to_string(index)), cls);
      AddBox(id, c, pose.theta, {0.5 * size[0], 0.5 * size[1]}, z, z + size[2], m, color);
    } else if (type == "cylinder") {
      f.OnlyKeys(Join({common, cylinder}), "a cylinder");
      const double r = f.Required("radius").Length(0.5 * kMaxSize);
      const double h = f.Required("height").Length(kMaxHeight);
      const double z = f["z"].InRange(0.0, kMaxHeight, " m", 0.0);
      const ObjectClass cls = ParseClass(f["class"], ObjectClass::kOther);
      const int id = AddObject(f["name"].Text(std::string(ToString(cls)) + " " + std::to_string(index)), cls);
      AddCylinder(id, c, r, z, z + h, m, ParseColor(f["color"], DefaultColor(cls)));
    } else {
      f["type"].Fail("unknown object type '" + type + "' (table, chair, box, cylinder)");
    }
    CheckExtent(f);
  }

  void Poster(const Field& f, std::size_t index) {
    f.OnlyKeys({"pose", "size", "z", "pattern", "name"});
    // A poster hangs on a wall: `pose` is its centre on the wall face and the
    // direction it faces (into the room).
    const Rigid2 pose = f.Required("pose").Pose();
    const auto size = f.Required("size").Lengths(2, kMaxHeight);
    const double z = f["z"].InRange(0.0, kMaxHeight, " m", 0.8);
    const double pattern =
        f["pattern"].InRange(0.0, 4294967295.0, "", static_cast<double>(index + 1));
    if (pattern != std::floor(pattern)) f["pattern"].Fail("expected a whole number");
    const auto seed = static_cast<std::uint32_t>(pattern);
    const int id = AddObject(f["name"].Text("poster " + std::to_string(index)), ObjectClass::kPoster);
    const double t = 0.004;
    const Eigen::Vector2d c = pose * Eigen::Vector2d(-0.5 * t, 0.0);  // face flush with the pose
    AddBox(id, c, pose.theta, {0.5 * t, 0.5 * size[0]}, z, z + size[1], Material::kOpaque,
           {240, 240, 240}, seed == 0 ? 1 : seed);
    CheckExtent(f);
  }

  void Child(const Field& f, std::size_t index) {
    f.OnlyKeys({"name", "radius", "height", "speed", "pause", "behaviour", "waypoints",
                "cross_robot_path", "color"});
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
      if (v[0] <= 0 || v[1] < v[0] || v[1] > kMaxChildSpeed) {
        f["speed"].Fail("expected [min, max] with 0 < min <= max <= " + NumberText(kMaxChildSpeed) +
                        " m/s");
      }
    }
    if (f["pause"].present()) {
      const auto v = f["pause"].Numbers(2, 2);
      c.pause_min = v[0];
      c.pause_max = v[1];
      if (v[0] < 0 || v[1] < v[0] || v[1] > kMaxPause) {
        f["pause"].Fail("expected [min, max] with 0 <= min <= max <= " + NumberText(kMaxPause) +
                        " s");
      }
    }
    c.cross_robot_path_probability = f["cross_robot_path"].InRange(0.0, 1.0, "", 0.2);
    const std::string behaviour = f["behaviour"].Text("random");
    if (behaviour == "random") {
      c.behaviour = ChildSpec::Behaviour::kRandom;
    } else if (behaviour == "waypoints") {
      c.behaviour = ChildSpec::Behaviour::kWaypoints;
    } else {
      f["behaviour"].Fail("expected random or waypoints; got '" + behaviour + "'");
    }
    c.waypoints = f.Required("waypoints").Points(1, kMaxWaypoints);
    if (c.behaviour == ChildSpec::Behaviour::kWaypoints && c.waypoints.size() < 2) {
      f["waypoints"].Fail("a waypoints child needs at least 2 waypoints");
    }
    c.color = ParseColor(f["color"], c.color);
    c.object_id = AddObject(c.name, ObjectClass::kChild, /*dynamic=*/true);
    w_->children.push_back(c);
  }

  /// The floor outline, whose box the solids then extend.
  void Floor(const Field& f) {
    w_->floor = f.Points(3, kMaxFloorPoints);
    for (const Eigen::Vector2d& p : w_->floor) bounds_.extend(p);
    const Eigen::Vector2d size = bounds_.sizes();
    if (size.x() > kMaxFloorExtent || size.y() > kMaxFloorExtent) {
      f.Fail("the floor spans " + NumberText(size.x()) + " m x " + NumberText(size.y()) +
             " m; at most " + NumberText(kMaxFloorExtent) + " m x " + NumberText(kMaxFloorExtent) +
             " m is allowed");
    }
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

  // After each entry: the box around the floor and every solid so far must
  // stay within kMaxExtent, which is what the simulator and the console
  // rasterise.
  void CheckExtent(const Field& f) {
    for (; checked_solids_ < w_->solids.size(); ++checked_solids_) {
      bounds_.extend(FootprintBounds(w_->solids[checked_solids_]));
    }
    const Eigen::Vector2d size = bounds_.sizes();
    if (size.x() > kMaxExtent || size.y() > kMaxExtent) {
      f.Fail("the world would span " + NumberText(size.x()) + " m x " + NumberText(size.y()) +
             " m with this; at most " + NumberText(kMaxExtent) + " m x " + NumberText(kMaxExtent) +
             " m is allowed");
    }
  }

  static std::vector<std::string> Join(const std::vector<std::vector<std::string>>& lists) {
    std::vector<std::string> out;
    for (const auto& l : lists) {
      for (const std::string& k : l) {
        if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
      }
    }
    return out;
  }

  World* w_;
  Eigen::AlignedBox2d bounds_;  // floor and solids[0, checked_solids_)
  std::size_t checked_solids_ = 0;
  std::size_t wall_segments_ = 0;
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

  top.OnlyKeys(
      {"version", "name", "floor", "walls", "objects", "posters", "places", "children", "robot",
                "lighting"});

  World world;
  world.source_path = file;
  world.name = top.Required("name").Text();
  const double version = top["version"].Number(1);
  if (version != 1) top["version"].Fail("unsupported world format version " + NumberText(version));

  Builder builder(&world);
  builder.Floor(top.Required("floor"));
  {
    const int floor_id = builder.AddObject("floor", ObjectClass::kFloor);
    (void)floor_id;  // object 0 is always the floor
  }
  std::size_t i = 0;
  top["walls"].ForEach(kMaxWalls, [&](const Field& f) { builder.Wall(f, i++); });
  i = 0;
  top["objects"].ForEach(kMaxObjects, [&](const Field& f) { builder.Thing(f, i++); });
  i = 0;
  top["posters"].ForEach(kMaxPosters, [&](const Field& f) { builder.Poster(f, i++); });
  i = 0;
  top["children"].ForEach(kMaxChildren, [&](const Field& f) { builder.Child(f, i++); });
  top["places"].ForEach(kMaxPlaces, [&](const Field& f) {
    f.OnlyKeys({"name", "pose"});
    world.places.push_back(Place{f.Required("name").Text(), f.Required("pose").Pose()});
  });
  if (const Field light = top["lighting"]; light.present()) {
    light.OnlyKeys({"direction", "ambient", "diffuse"});
    if (light["direction"].present()) {
      const std::vector<double> d = light["direction"].Numbers(3, 3);
      const Eigen::Vector3d v(d[0], d[1], d[2]);
      if (v.norm() < 1e-6) light["direction"].Fail("expected a non-zero [x, y, z]");
      world.lighting.direction = v.normalized();
    }
    world.lighting.ambient = light["ambient"].InRange(0.0, 2.0, "", world.lighting.ambient);
    world.lighting.diffuse = light["diffuse"].InRange(0.0, 2.0, "", world.lighting.diffuse);
  }
  const Field robot = top.Required("robot");
  robot.OnlyKeys({"start"});
  world.robot_start = robot.Required("start").Pose();
  if (!InsideFloor(world, world.robot_start.translation())) {
    robot["start"].Fail("the robot must start on the floor");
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

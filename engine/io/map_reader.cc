#include "engine/io/map_reader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "engine/io/pgm_image.h"

namespace classmate::io {
namespace {

enum class Mode { kTrinary, kScale, kRaw };

struct MapYaml {
  std::string image;
  double resolution = 0.0;
  double origin[3] = {0.0, 0.0, 0.0};
  bool negate = false;
  double occupied_thresh = 0.0, free_thresh = 0.0;
  Mode mode = Mode::kTrinary;
};

// Messages name the YAML file and, where yaml-cpp knows it, the line.
class YamlFields {
 public:
  YamlFields(const std::string& path, const YAML::Node& root) : path_(path), root_(root) {}

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& what) const {
    const YAML::Mark mark = at.Mark();
    throw MapFormatError(path_ + (mark.is_null() ? "" : ":" + std::to_string(mark.line + 1)) + ": " + what);
  }

  YAML::Node Required(const char* key) const {
    const YAML::Node n = root_[key];
    if (!n) throw MapFormatError(path_ + ": missing key '" + key + "' (map_server requires it)");
    return n;
  }

  double Number(const YAML::Node& n, const std::string& what) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      Fail(n, what + " is not a number" + (n.IsScalar() ? ": '" + n.Scalar() + "'" : ""));
    }
    return v;
  }

 private:
  const std::string& path_;
  const YAML::Node& root_;
};

MapYaml ParseMapYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw MapFormatError(path + ": cannot open the map file");
  } catch (const YAML::Exception& e) {
    throw MapFormatError(path + ":" + std::to_string(e.mark.line + 1) + ": not a map_server YAML file: " + e.msg);
  }
  if (!root.IsMap()) throw MapFormatError(path + ": not a map_server YAML file (expected a mapping of keys)");
  const YamlFields f(path, root);
  MapYaml m;
  const YAML::Node image = f.Required("image");
  if (!image.IsScalar() || image.Scalar().empty()) f.Fail(image, "'image' must name the map's image file");
  m.image = image.Scalar();

  const YAML::Node resolution = f.Required("resolution");
  m.resolution = f.Number(resolution, "'resolution'");
  if (!(m.resolution > 0.0)) f.Fail(resolution, "'resolution' must be positive (metres per pixel)");

  const YAML::Node origin = f.Required("origin");
  if (!origin.IsSequence() || origin.size() != 3) f.Fail(origin, "'origin' must be [x, y, yaw]");
  for (std::size_t i = 0; i < 3; ++i) m.origin[i] = f.Number(origin[i], "'origin' element " + std::to_string(i + 1));
  if (m.origin[2] != 0.0) {
    f.Fail(origin, "origin yaw " + origin[2].Scalar() + " is not supported: only maps with yaw 0 can be read "
                   "(the grid is axis-aligned; rotate the image instead)");
  }

  const YAML::Node negate = f.Required("negate");
  int as_int = 0;
  bool as_bool = false;
  if (negate.IsScalar() && YAML::convert<int>::decode(negate, as_int) && (as_int == 0 || as_int == 1)) {
    m.negate = as_int == 1;
  } else if (negate.IsScalar() && YAML::convert<bool>::decode(negate, as_bool)) {
    m.negate = as_bool;
  } else {
    f.Fail(negate, "'negate' must be 0 or 1");
  }

  const YAML::Node occupied = f.Required("occupied_thresh");
  const YAML::Node free = f.Required("free_thresh");
  m.occupied_thresh = f.Number(occupied, "'occupied_thresh'");
  m.free_thresh = f.Number(free, "'free_thresh'");
  if (m.occupied_thresh < 0.0 || m.occupied_thresh > 1.0) f.Fail(occupied, "'occupied_thresh' must be in [0, 1]");
  if (m.free_thresh < 0.0 || m.free_thresh >= m.occupied_thresh) {
    f.Fail(free, "'free_thresh' must be in [0, occupied_thresh)");
  }

  if (const YAML::Node mode = root["mode"]) {
    const std::string s = mode.IsScalar() ? mode.Scalar() : "";
    if (s == "trinary") m.mode = Mode::kTrinary;
    else if (s == "scale") m.mode = Mode::kScale;
    else if (s == "raw") m.mode = Mode::kRaw;
    else f.Fail(mode, "'mode' must be trinary, scale or raw, not '" + s + "'");
  }
  return m;
}

// ROS 1 map_server's image_loader.cpp, for one pixel already scaled to 0..255.
std::int8_t Occupancy(double p, const MapYaml& m) {
  if (m.negate) p = 255.0 - p;
  if (m.mode == Mode::kRaw) {
    const long v = std::lround(p);
    return v <= 100 ? static_cast<std::int8_t>(v) : OccupancyGrid::kUnknown;
  }
  const double occ = (255.0 - p) / 255.0;
  if (occ > m.occupied_thresh) return 100;
  if (occ < m.free_thresh) return 0;
  if (m.mode == Mode::kTrinary) return OccupancyGrid::kUnknown;
  return static_cast<std::int8_t>(1.0 + 98.0 * (occ - m.free_thresh) / (m.occupied_thresh - m.free_thresh));
}

}  // namespace

OccupancyGrid ReadRosMap(const std::string& yaml_path) {
  const MapYaml m = ParseMapYaml(yaml_path);
  std::string image_path = m.image;
  const std::size_t slash = yaml_path.rfind('/');
  if (image_path[0] != '/' && slash != std::string::npos) image_path = yaml_path.substr(0, slash + 1) + image_path;
  GrayImage image;
  try {
    image = ReadPgm(image_path);
  } catch (const ImageFormatError& e) {
    throw MapFormatError(std::string(e.what()) + " (the image of " + yaml_path + ")");
  }
  OccupancyGrid grid;
  grid.limits = MapLimits(m.resolution, Eigen::Vector2d(m.origin[0], m.origin[1]), image.width, image.height);
  grid.cells.resize(grid.limits.num_cells());
  const double to_255 = 255.0 / image.maxval;
  for (int row = 0; row < image.height; ++row) {
    // Image rows run top to bottom; the grid's row 0 is the bottom.
    const std::size_t src = static_cast<std::size_t>(row) * static_cast<std::size_t>(image.width);
    const std::size_t dst = static_cast<std::size_t>(image.height - 1 - row) * static_cast<std::size_t>(image.width);
    for (int col = 0; col < image.width; ++col) {
      const auto c = static_cast<std::size_t>(col);
      grid.cells[dst + c] = Occupancy(image.pixels[src + c] * to_255, m);
    }
  }
  return grid;
}

}  // namespace classmate::io

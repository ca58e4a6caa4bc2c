// WriteCameraMountFile() / ReadCameraMountFile().

#include "engine/io/camera_mount_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "engine/io/trajectory_io.h"

namespace classmate::io {
namespace {

std::string Flow(const MountPose& m, int digits_m, int digits_deg) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{x: %.*f, y: %.*f, z: %.*f, roll_deg: %.*f, pitch_deg: %.*f, yaw_deg: %.*f}",
                digits_m, m.x, digits_m, m.y, digits_m, m.z, digits_deg, m.roll_deg, digits_deg,
                m.pitch_deg, digits_deg, m.yaw_deg);
  return buf;
}

MountPose ReadMount(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsMap())
    throw CameraMountFileError(where + ": expected a map {x, y, z, roll_deg, pitch_deg, yaw_deg}");
  auto field = [&](const char* name, double bound) {
    const YAML::Node v = node[name];
    double x = 0.0;
    try {
      if (!v) throw CameraMountFileError(where + "." + name + ": missing");
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      throw CameraMountFileError(where + "." + name + ": not a number");
    }
    if (!std::isfinite(x) || std::abs(x) > bound)
      throw CameraMountFileError(where + "." + name + ": " + std::to_string(x) + " is beyond +-" +
                                 std::to_string(bound));
    return x;
  };
  return {field("x", 2.0),          field("y", 2.0),           field("z", 2.0),
          field("roll_deg", 180.0), field("pitch_deg", 180.0), field("yaw_deg", 180.0)};
}

}  // namespace

void WriteCameraMountFile(const std::string& path, const CameraMountFile& file) {
  std::string text =
      "# The camera in the laser frame (laser_from_camera), metres and degrees, the convention of\n"
      "# `classmate sim --camera-mount` (docs/rgbd.md)\n"
      "camera_mount: " +
      Flow(file.mount, 5, 4) + "\n";
  if (file.sigma) text += "sigma: " + Flow(*file.sigma, 5, 4) + "\n";
  if (!file.source.empty()) text += "source: " + YAML::Dump(YAML::Node(file.source)) + "\n";
  WriteFileAtomically(path, text);
}

CameraMountFile ReadCameraMountFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw CameraMountFileError(path + ": cannot be read");
  } catch (const YAML::Exception& e) {
    throw CameraMountFileError(path + ": not YAML: " + e.what());
  }
  if (!root.IsMap())
    throw CameraMountFileError(path + ": not a camera mount file (no camera_mount)");
  CameraMountFile out;
  out.mount = ReadMount(root["camera_mount"], path + ": camera_mount");
  if (root["sigma"]) out.sigma = ReadMount(root["sigma"], path + ": sigma");
  if (root["source"]) out.source = root["source"].as<std::string>("");
  return out;
}

}  // namespace classmate::io

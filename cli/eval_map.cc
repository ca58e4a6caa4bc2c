// classmate eval map --map M.yaml (--world W.yaml | --session S.cms) [--laser-height H] [--frame start|world]
// How well an occupancy map agrees with the static solids of the world it
// was made in (engine/eval/map_score.h, docs/evaluation.md).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cli/args.h"
#include "cli/eval_commands.h"
#include "engine/eval/map_score.h"
#include "engine/eval/reference_map.h"
#include "engine/io/map_reader.h"
#include "engine/io/session_reader.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate eval map --map M.yaml (--world W.yaml | --session S.cms) [--laser-height H]\n"
    "                          [--frame start|world]\n"
    "  --map           a map_server map (classmate slam --map)\n"
    "  --world         the world the map was made in (default: the session's world file)\n"
    "  --session       a simulated session: its laser height, the robot's true start and its world\n"
    "  --laser-height  m above the floor (default: the session's, else 0.2)\n"
    "  --frame         start (default): the map's frame is the robot's true start pose (the session's\n"
    "                  first ground-truth pose, else the world's robot start); world: the world's frame\n";

// What a session tells about the run a map was made from.
struct SessionFacts {
  std::string world_file;
  std::optional<double> laser_height;
  std::optional<Rigid2> start;  ///< map_from_base at the first STAT chunk
};

SessionFacts ReadSessionFacts(const std::string& path) {
  io::SessionReader reader(path);
  SessionFacts facts{reader.meta().world_file, reader.meta().lidar_height, std::nullopt};
  // The first chunk after META of a simulated session is the t = 0 state.
  io::SessionRecord r;
  while (!facts.start && reader.Next(&r)) {
    if (r.type == io::SessionChunk::kState) facts.start = r.state.map_from_base;
  }
  return facts;
}

}  // namespace

int RunEvalMap(int argc, char** argv) {
  std::string map_path, world_path, session_path;
  double laser_height = -1.0;
  bool at_start = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    bool ok = true;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--map" && has_value) map_path = argv[++i];
    else if (a == "--world" && has_value) world_path = argv[++i];
    else if (a == "--session" && has_value) session_path = argv[++i];
    else if (a == "--laser-height" && has_value) ok = ParseNumber(argv[++i], &laser_height) && laser_height > 0.0;
    else if (a == "--frame" && has_value) ok = ParseFrame(argv[++i], &at_start);
    else ok = false;
    if (!ok) return std::cerr << "classmate eval map: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (map_path.empty() || (world_path.empty() && session_path.empty())) return std::cerr << kUsage, 2;
  try {
    SessionFacts facts;
    if (!session_path.empty()) facts = ReadSessionFacts(session_path);
    if (world_path.empty()) {
      if (facts.world_file.empty()) throw std::runtime_error(session_path + ": names no world file; give --world");
      world_path = facts.world_file;
    }
    if (laser_height <= 0.0) laser_height = facts.laser_height.value_or(0.2);
    const OccupancyGrid map = io::ReadRosMap(map_path);
    const world::World world = world::LoadWorldFile(world_path);
    const Rigid2 world_from_map = at_start ? facts.start.value_or(world.robot_start) : Rigid2();
    const OccupancyGrid reference = eval::ReferenceMap(world, map.limits, world_from_map, laser_height);
    const eval::MapScore s = eval::ScoreMap(map, reference);

    std::printf("%s against %s at %.3f m: precision %.4f, recall %.4f, F1 %.4f, false occupied %.4f\n",
                map_path.c_str(), world_path.c_str(), laser_height, s.precision, s.recall, s.f1,
                s.false_occupied_fraction);
    nlohmann::ordered_json j;
    j["map"] = map_path;
    j["world"] = world_path;
    j["frame"] = at_start ? "start" : "world";
    j["laser_height_m"] = laser_height;
    j["resolution_m"] = map.limits.resolution;
    j["precision"] = Rounded(s.precision, 1e6);
    j["recall"] = Rounded(s.recall, 1e6);
    j["f1"] = Rounded(s.f1, 1e6);
    j["false_occupied_fraction"] = Rounded(s.false_occupied_fraction, 1e6);
    j["map_occupied"] = s.map_occupied;
    j["map_occupied_near_reference"] = s.map_occupied_near_reference;
    j["reference_occupied"] = s.reference_occupied;
    j["reference_observable"] = s.reference_observable;
    j["reference_observable_found"] = s.reference_observable_found;
    j["reference_free"] = s.reference_free;
    j["false_occupied"] = s.false_occupied;
    std::cout << j.dump() << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "classmate eval map: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli

// classmate eval camera --session S.cms [--world W.yaml]
// What the camera adds to the laser (issue 13): the navigator's depth layer
// (engine/nav/depth_obstacle_layer.h) fed every RGB-D frame of a simulated
// session at the frame's true pose, scored against the world's static solids
// that the laser misses — low ones (toys, below its plane), overhangs (table
// tops above it) and glass (it passes through) — between the floor and the
// robot's height. The last stdout line is JSON (docs/evaluation.md).

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/eval_commands.h"
#include "engine/eval/reference_map.h"
#include "engine/io/session_reader.h"
#include "engine/nav/depth_obstacle_layer.h"
#include "engine/nav/dwa_controller.h"
#include "engine/nav/obstacle_tracker.h"
#include "engine/world/floor_plan.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

const char kUsage[] =
    "usage: classmate eval camera --session S.cms [--world W.yaml]\n"
    "  --session  a simulated session with RGB-D frames and their ground truth\n"
    "  --world    the world it was made in (default: the session's META world.file)\n";

enum Kind : std::uint8_t { kNone, kLow, kOverhang, kGlass };

struct Score {
  int cells = 0, seen = 0, found = 0;
  nlohmann::ordered_json Json() const {
    return {{"cells", cells},
            {"seen", seen},
            {"found", found},
            {"recall", seen > 0 ? Rounded(static_cast<double>(found) / seen, 1e4) : 0.0}};
  }
};

// A found obstacle: a mark on its cell or a neighbour (the depth noise and
// the cell grid move a point by a cell).
bool NearMark(const nav::DepthObstacleLayer& layer, const MapLimits& limits, int col, int row) {
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      const Eigen::Array2i c(col + dc, row + dr);
      if (c.x() >= 0 && c.y() >= 0 && c.x() < limits.width && c.y() < limits.height &&
          layer.Marked(limits.Index(c)))
        return true;
    }
  }
  return false;
}

}  // namespace

int RunEvalCamera(int argc, char** argv) {
  std::string session_path, world_path;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--help" || a == "-h") return std::cout << kUsage, 0;
    if (a == "--session" && has_value)
      session_path = argv[++i];
    else if (a == "--world" && has_value)
      world_path = argv[++i];
    else
      return std::cerr << "classmate eval camera: bad argument '" << a << "'\n" << kUsage, 2;
  }
  if (session_path.empty()) return std::cerr << kUsage, 2;
  try {
    io::SessionReader reader(session_path);
    if (world_path.empty()) world_path = reader.meta().world_file;
    if (world_path.empty())
      throw std::runtime_error(session_path + ": names no world file; give --world");
    const world::World world = world::LoadWorldFile(world_path);
    const nav::DepthConfig depth;
    const MapLimits limits = world::CoveringLimits(world, 0.05, 0.5);

    // The truth: what stands between the floor and the robot's height, what
    // of it the laser's plane cuts, and what of that is glass.
    const double band = 0.01;
    const world::FloorPlan body =
        world::RasterizeFloorPlan(world, limits, Rigid2(), depth.min_height, depth.max_height);
    const world::FloorPlan laser = world::RasterizeFloorPlan(
        world, limits, Rigid2(), depth.laser_height - band, depth.laser_height + band);
    const world::FloorPlan low = world::RasterizeFloorPlan(
        world, limits, Rigid2(), depth.min_height, depth.laser_height - band);
    std::vector<bool> glass_object(world.objects.size(), false);
    for (const world::Solid& s : world.solids)
      if (s.material == world::Material::kGlass)
        glass_object[static_cast<std::size_t>(s.object_id)] = true;
    std::vector<Kind> kind(limits.num_cells(), kNone);
    // Cells (Chebyshev) to the nearest solid cell of the body band, up to 4.
    std::vector<std::uint8_t> solid_cells(limits.num_cells(), 4);
    for (int row = 0; row < limits.height; ++row) {
      for (int col = 0; col < limits.width; ++col) {
        const std::size_t i = limits.Index({col, row});
        const int b = body.cells[i], l = laser.cells[i];
        if (l >= 0 && glass_object[static_cast<std::size_t>(l)])
          kind[i] = kGlass;
        else if (b >= 0 && l < 0)
          kind[i] = low.cells[i] >= 0 ? kLow : kOverhang;
        for (int dr = -3; dr <= 3; ++dr)
          for (int dc = -3; dc <= 3; ++dc) {
            const Eigen::Array2i c(col + dc, row + dr);
            if (limits.Contains(c) && body.cells[limits.Index(c)] >= 0)
              solid_cells[i] = std::min<std::uint8_t>(
                  solid_cells[i], static_cast<std::uint8_t>(std::max(std::abs(dr), std::abs(dc))));
          }
      }
    }

    // The camera's view: the depth layer as the navigator has it, and every
    // cell some depth point fell in (any height, within the layer's range).
    nav::DepthObstacleLayer layer(depth);
    layer.SetLimits(limits);
    nav::DepthConfig all = depth;
    all.min_height = -1.0, all.max_height = 10.0, all.noise_sigmas = 0.0;
    const nav::DepthObstacleLayer everything(all);
    std::vector<bool> seen(limits.num_cells(), false);
    // People are left to the laser as the navigator leaves them: its tracker
    // follows the laser's clusters (on the world's laser map, as SLAM would
    // give it) and the depth layer skips what lies by a person-like track.
    nav::ObstacleTracker tracker;
    tracker.SetMap(eval::ReferenceMap(world, limits, Rigid2(), depth.laser_height));
    io::SessionRecord record;
    int frames = 0;
    while (reader.Next(&record)) {
      if (record.type == io::SessionChunk::kScan && record.has_truth)
        tracker.Update(record.scan.stamp, record.scan_truth.map_from_laser, record.scan);
      if (record.type != io::SessionChunk::kRgbd || !record.has_truth) continue;
      ++frames;
      std::vector<nav::DepthExclusion> people;
      for (const nav::TrackedObstacle& o : tracker.tracks())
        if (nav::PersonLike(o)) people.push_back({o.position, o.radius + nav::kPersonDepthMargin});
      const Eigen::Isometry3d& map_from_camera = record.frame_truth.map_from_camera;
      layer.AddFrame(map_from_camera, record.frame, people);
      for (const Eigen::Vector3d& p : everything.Points(map_from_camera, record.frame)) {
        const Eigen::Array2i c = limits.CellOf(p.head<2>());
        if (limits.Contains(c)) seen[limits.Index(c)] = true;
      }
    }
    if (frames == 0)
      throw std::runtime_error(
          session_path +
          ": no RGB-D frame with ground truth (a simulated session with the camera is needed)");

    Score total, by_kind[4];
    // Free floor: a cell of no solid with 10 cm or more of floor between it
    // and any solid (3 cells). Nearer, a wall's points measured short by the
    // depth noise (4.5 cm at 3 m) land — inside the navigator's inflation
    // anyway; those cells are counted apart.
    int floor_seen = 0, false_marks = 0, marked = 0, near_seen = 0, near_marks = 0;
    for (int row = 0; row < limits.height; ++row) {
      for (int col = 0; col < limits.width; ++col) {
        const std::size_t i = limits.Index({col, row});
        marked += layer.Marked(i) ? 1 : 0;
        bool glass_seen = false;
        if (kind[i] == kGlass)  // no depth on glass: seen when a neighbouring cell was
          for (int dr = -1; dr <= 1; ++dr)
            for (int dc = -1; dc <= 1; ++dc) {
              const Eigen::Array2i c(col + dc, row + dr);
              glass_seen = glass_seen || (limits.Contains(c) && seen[limits.Index(c)]);
            }
        if (kind[i] != kNone) {
          Score& s = by_kind[kind[i]];
          ++s.cells;
          if (seen[i] || glass_seen) {
            ++s.seen;
            if (NearMark(layer, limits, col, row)) ++s.found;
          }
        } else if (body.cells[i] == world::FloorPlan::kFree && seen[i] && solid_cells[i] >= 3) {
          ++floor_seen;
          false_marks += layer.Marked(i) ? 1 : 0;
        } else if (body.cells[i] == world::FloorPlan::kFree && seen[i] && solid_cells[i] >= 1) {
          ++near_seen;
          near_marks += layer.Marked(i) ? 1 : 0;
        }
      }
    }
    for (int k = kLow; k <= kOverhang; ++k) {
      total.cells += by_kind[k].cells, total.seen += by_kind[k].seen,
          total.found += by_kind[k].found;
    }
    std::printf("%s: %d frames in %s; %d cells marked by the depth layer\n", session_path.c_str(),
                frames, world_path.c_str(), marked);
    const char* names[4] = {"", "low", "overhang", "glass"};
    for (int k = kLow; k <= kGlass; ++k)
      std::printf("  %-8s %5d cells, %5d seen, %5d found (within a cell)\n", names[k],
                  by_kind[k].cells, by_kind[k].seen, by_kind[k].found);
    std::printf("  free floor seen (10 cm or more from a solid): %d cells, %d marked (%.2f %%)\n",
                floor_seen, false_marks, floor_seen > 0 ? 100.0 * false_marks / floor_seen : 0.0);
    std::printf("  floor within 10 cm of a solid: %d cells, %d marked (%.2f %%)\n", near_seen,
                near_marks, near_seen > 0 ? 100.0 * near_marks / near_seen : 0.0);
    nlohmann::ordered_json j;
    j["session"] = session_path;
    j["frames"] = frames;
    j["missed_by_laser"] = total.Json();
    j["low"] = by_kind[kLow].Json();
    j["overhang"] = by_kind[kOverhang].Json();
    j["glass"] = by_kind[kGlass].Json();
    j["free_floor_seen"] = floor_seen;
    j["false_marks"] = false_marks;
    j["false_rate"] =
        floor_seen > 0 ? Rounded(static_cast<double>(false_marks) / floor_seen, 1e5) : 0.0;
    j["near_solid_seen"] = near_seen;
    j["near_solid_marks"] = near_marks;
    std::cout << j.dump() << std::endl;
    return 0;
  } catch (const std::exception& ex) {
    std::cerr << "classmate eval camera: " << ex.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli

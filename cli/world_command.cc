// classmate world FILE: validates a world file and prints what it holds.
// classmate world generate --seed S [--out FILE]: a random classroom
// (engine/world/room_generator.h) as world YAML, to stdout or a file.

#include <iostream>
#include <map>
#include <string>

#include "cli/commands.h"
#include "engine/io/trajectory_io.h"
#include "engine/world/room_generator.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

int RunGenerate(int argc, char** argv) {
  std::uint64_t seed = 1;
  std::string out;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seed" && i + 1 < argc) {
      try {
        seed = std::stoull(argv[++i]);
      } catch (const std::exception&) {
        std::cerr << "classmate world generate: --seed wants a whole number\n";
        return 2;
      }
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::cerr << "usage: classmate world generate [--seed S] [--out FILE.yaml]\n";
      return 2;
    }
  }
  const std::string yaml = world::GenerateRoomYaml(seed);
  try {
    world::ParseWorld(yaml, "generated:" + std::to_string(seed));
    if (out.empty()) {
      std::cout << yaml;
    } else {
      io::WriteFileAtomically(out, yaml);
    }
  } catch (const std::exception& e) {
    std::cerr << "classmate world generate: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int RunWorld(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "generate") return RunGenerate(argc, argv);
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: classmate world FILE.yaml\n"
                 "       classmate world generate [--seed S] [--out FILE.yaml]\n";
    return 2;
  }
  try {
    const world::World w = world::LoadWorldFile(argv[1]);
    std::map<std::string, int> counts;
    for (const auto& o : w.objects) ++counts[world::ToString(o.cls)];
    const auto b = w.Bounds();
    std::cout << w.name << ": " << b.sizes().x() << " m x " << b.sizes().y() << " m, "
              << w.solids.size() << " solids, " << w.places.size() << " places, "
              << w.children.size() << " children\n";
    for (const auto& [cls, n] : counts) std::cout << "  " << cls << ": " << n << "\n";
    return 0;
  } catch (const world::WorldFormatError& e) {
    std::cerr << "classmate world: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace classmate::cli

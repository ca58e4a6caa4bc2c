// classmate world FILE: validates a world file and prints what it holds.

#include <iostream>
#include <map>
#include <string>

#include "cli/commands.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {

int RunWorld(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "--help") {
    std::cerr << "usage: classmate world FILE.yaml\n";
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

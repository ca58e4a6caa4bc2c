// classmate dataset detection --rooms N --frames F --seed S --out DIR
//   [--world FILE.yaml]...
// Writes camera frames with YOLO labels for training the detector
// (tools/detector/train.py): DIR/images/*.png, DIR/labels/*.txt (one line
// per object: class cx cy w h, normalised to the image), DIR/classes.names
// and DIR/manifest.json (the rooms' seeds or files). Rooms are generated
// (engine/world/room_generator.h) from seeds S .. S+N-1, or the given world
// files are used instead.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "engine/experiment/detection_dataset.h"
#include "engine/io/trajectory_io.h"
#include "engine/perception/detection_classes.h"
#include "engine/world/room_generator.h"
#include "engine/world/world_loader.h"

namespace classmate::cli {
namespace {

constexpr const char* kUsage =
    "usage: classmate dataset detection --out DIR [--rooms N] [--frames F] [--seed S]\n"
    "                                   [--world FILE.yaml]... [--width W --height H]\n"
    "  frames of generated rooms (seeds S..S+N-1; default 100 rooms from seed 1000,\n"
    "  20 frames each, 320x240) or of the given worlds, with YOLO labels\n";

std::string LabelText(const std::vector<perception::TruthBox>& boxes, int width, int height) {
  std::string text;
  char line[128];
  for (const perception::TruthBox& b : boxes) {
    const float cx = 0.5f * (b.box.x0 + b.box.x1) / static_cast<float>(width);
    const float cy = 0.5f * (b.box.y0 + b.box.y1) / static_cast<float>(height);
    std::snprintf(line, sizeof line, "%d %.6f %.6f %.6f %.6f\n", b.cls, cx, cy,
                  b.box.width() / static_cast<float>(width),
                  b.box.height() / static_cast<float>(height));
    text += line;
  }
  return text;
}

}  // namespace

int RunDataset(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) != "detection") {
    std::cerr << kUsage;
    return 2;
  }
  int rooms = 100, frames = 20;
  std::uint64_t seed = 1000;
  std::string out;
  std::vector<std::string> worlds;
  experiment::DatasetFrameOptions options;
  try {
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      const bool has_value = i + 1 < argc;
      if (a == "--rooms" && has_value)
        rooms = std::stoi(argv[++i]);
      else if (a == "--frames" && has_value)
        frames = std::stoi(argv[++i]);
      else if (a == "--seed" && has_value)
        seed = std::stoull(argv[++i]);
      else if (a == "--out" && has_value)
        out = argv[++i];
      else if (a == "--world" && has_value)
        worlds.emplace_back(argv[++i]);
      else if (a == "--width" && has_value)
        options.width = std::stoi(argv[++i]);
      else if (a == "--height" && has_value)
        options.height = std::stoi(argv[++i]);
      else {
        std::cerr << kUsage;
        return 2;
      }
    }
  } catch (const std::exception&) {
    std::cerr << "classmate dataset: a number was expected\n" << kUsage;
    return 2;
  }
  if (out.empty() || rooms < 1 || frames < 1 || options.width < 32 || options.height < 32 ||
      options.width > 1920 || options.height > 1080) {
    std::cerr << kUsage;
    return 2;
  }
  namespace fs = std::filesystem;
  fs::create_directories(fs::path(out) / "images");
  fs::create_directories(fs::path(out) / "labels");
  std::string names;
  for (const std::string& n : perception::ClassNames()) names += n + "\n";
  io::WriteFileAtomically((fs::path(out) / "classes.names").string(), names);

  nlohmann::json manifest;
  manifest["width"] = options.width;
  manifest["height"] = options.height;
  manifest["frames_per_room"] = frames;
  std::vector<int> per_class(perception::kNumClasses, 0);
  int written = 0;
  const int n_rooms = worlds.empty() ? rooms : static_cast<int>(worlds.size());
  for (int r = 0; r < n_rooms; ++r) {
    world::World w;
    std::string tag;
    try {
      if (worlds.empty()) {
        w = world::GenerateRoom(seed + static_cast<std::uint64_t>(r));
        tag = "room" + std::to_string(seed + static_cast<std::uint64_t>(r));
        manifest["rooms"].push_back(seed + static_cast<std::uint64_t>(r));
      } else {
        w = world::LoadWorldFile(worlds[static_cast<std::size_t>(r)]);
        tag = fs::path(worlds[static_cast<std::size_t>(r)]).stem().string();
        manifest["worlds"].push_back(worlds[static_cast<std::size_t>(r)]);
      }
    } catch (const world::WorldFormatError& e) {
      std::cerr << "classmate dataset: " << e.what() << "\n";
      return 1;
    }
    int f = 0;
    experiment::RenderDatasetFrames(
        w, seed * 7919u + static_cast<std::uint64_t>(r), frames, options,
        [&](const RgbdFrame& frame, const FrameTruth&,
            const std::vector<perception::TruthBox>& boxes) {
          char stem[160];
          std::snprintf(stem, sizeof stem, "%s_%04d", tag.c_str(), f++);
          cv::Mat rgb(frame.intrinsics.height, frame.intrinsics.width, CV_8UC3,
                      const_cast<std::uint8_t*>(frame.rgb.data()));
          cv::Mat bgr;
          cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
          std::vector<std::uint8_t> png;
          cv::imencode(".png", bgr, png);
          io::WriteFileAtomically(
              (fs::path(out) / "images" / (std::string(stem) + ".png")).string(),
              std::string(png.begin(), png.end()));
          io::WriteFileAtomically(
              (fs::path(out) / "labels" / (std::string(stem) + ".txt")).string(),
              LabelText(boxes, frame.intrinsics.width, frame.intrinsics.height));
          for (const auto& b : boxes) ++per_class[static_cast<std::size_t>(b.cls)];
          ++written;
        });
  }
  nlohmann::json counts;
  for (int c = 0; c < perception::kNumClasses; ++c) {
    counts[perception::ClassNames()[static_cast<std::size_t>(c)]] =
        per_class[static_cast<std::size_t>(c)];
  }
  manifest["images"] = written;
  manifest["boxes"] = counts;
  io::WriteFileAtomically((fs::path(out) / "manifest.json").string(), manifest.dump(2) + "\n");
  std::cout << nlohmann::json({{"images", written}, {"boxes", counts}}).dump() << "\n";
  return 0;
}

}  // namespace classmate::cli

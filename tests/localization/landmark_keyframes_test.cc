// The visual landmarks of a map built live: keyframes hung on graph nodes,
// placed where the nodes are when the map is saved, and their file.
#include "engine/localization/landmark_keyframes.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/sim/rgbd_camera.h"
#include "engine/world/world_loader.h"

namespace classmate::localization {
namespace {

// The classroom as the simulated D455 sees it from `map_from_base`.
class Camera {
 public:
  Camera()
      : world_(
            world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/classroom.yaml")),
        camera_(world_, sim::CameraProfile::RealsenseD455(), sim::Random(3)) {}
  RgbdFrame See(const Rigid2& map_from_base, double stamp) {
    RgbdFrame frame;
    FrameTruth truth;
    camera_.Render(stamp, Lift(map_from_base) * base_from_camera(), {}, &frame, &truth);
    return frame;
  }
  Eigen::Isometry3d base_from_camera() const {
    return Lift(Rigid2(), 0.2) * sim::CameraMount().LidarFromCamera();
  }
  Rigid2 start() const { return world_.robot_start; }

 private:
  world::World world_;
  sim::RgbdCamera camera_;
};

Eigen::Vector3d Mean(const LandmarkMap& map) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Landmark& lm : map.landmarks()) sum += lm.position.cast<double>();
  return sum / static_cast<double>(map.size());
}

TEST(LandmarkKeyframes, KeepsFramesOnceTheRobotMovedAndPlacesThemWhereTheirNodeIsNow) {
  Camera camera;
  LandmarkKeyframes keyframes;
  const Rigid2 a = camera.start();
  const Rigid2 b = a * Rigid2(0.2, 0.0, 0.0);
  const Rigid2 c = b * Rigid2(0.0, 0.0, 0.2);  // turned 11.5 degrees
  // Node 7 is where the robot was at `a`; every frame hangs on it.
  EXPECT_TRUE(keyframes.Offer(camera.See(a, 0.0), camera.base_from_camera(), a, 7, a));
  EXPECT_FALSE(keyframes.Wants(a * Rigid2(0.05, 0.0, 0.05)));
  EXPECT_FALSE(keyframes.Offer(camera.See(a, 0.1), camera.base_from_camera(), a, 7, a));
  EXPECT_TRUE(keyframes.Offer(camera.See(b, 0.2), camera.base_from_camera(), b, 7, a));
  EXPECT_TRUE(keyframes.Offer(camera.See(c, 0.3), camera.base_from_camera(), c, 7, a));
  const LandmarkKeyframesStats stats = keyframes.stats();
  EXPECT_EQ(stats.keyframes, 3);
  EXPECT_EQ(stats.frames_offered, 4u);
  EXPECT_EQ(stats.frames_too_close, 1u);
  ASSERT_GT(keyframes.keyframes()[0]->points.size(), 100u);

  const LandmarkMap where_kept = BuildLandmarkMap(
      keyframes.keyframes(), [&](int) { return std::optional<Rigid2>(a); }, nullptr);
  ASSERT_GT(where_kept.size(), 50u);  // seen from more than one keyframe
  // A loop closure moved node 7 one metre along x: the landmarks follow.
  const Rigid2 moved = Rigid2(1.0, 0.0, 0.0) * a;
  const LandmarkMap after_closure = BuildLandmarkMap(
      keyframes.keyframes(), [&](int) { return std::optional<Rigid2>(moved); }, nullptr);
  ASSERT_EQ(after_closure.size(), where_kept.size());
  const Eigen::Vector3d shift = Mean(after_closure) - Mean(where_kept);
  EXPECT_NEAR(shift.x(), 1.0, 1e-3);
  EXPECT_NEAR(shift.y(), 0.0, 1e-3);
  EXPECT_NEAR(shift.z(), 0.0, 1e-3);
  // Detached (the graph is gone), they stay where node 7 last was.
  keyframes.Detach([&](int) { return std::optional<Rigid2>(moved); });
  const LandmarkMap detached = BuildLandmarkMap(
      keyframes.keyframes(), [](int) { return std::optional<Rigid2>(); }, nullptr);
  EXPECT_NEAR((Mean(detached) - Mean(after_closure)).norm(), 0.0, 1e-3);
}

TEST(LandmarkKeyframes, LeavesPeopleOutAndKeepsToItsBudget) {
  Camera camera;
  LandmarkKeyframesOptions options;
  options.max_keyframes = 1;
  LandmarkKeyframes keyframes(options);
  const Rigid2 a = camera.start();
  // A person so large that everything in view is on them.
  const std::vector<ExcludedArea> everywhere = {{a.translation(), 100.0}};
  EXPECT_TRUE(
      keyframes.Offer(camera.See(a, 0.0), camera.base_from_camera(), a, -1, Rigid2(), everywhere));
  EXPECT_TRUE(keyframes.keyframes()[0]->points.empty());
  EXPECT_GT(keyframes.stats().features_on_people, 100u);
  const Rigid2 b = a * Rigid2(0.5, 0.0, 0.0);
  EXPECT_FALSE(keyframes.Wants(b));
  EXPECT_FALSE(keyframes.Offer(camera.See(b, 0.5), camera.base_from_camera(), b, -1, Rigid2()));
  EXPECT_EQ(keyframes.stats().frames_no_room, 1u);
  keyframes.Clear();
  EXPECT_TRUE(keyframes.Wants(b));
}

TEST(LandmarkKeyframes, AContinuedMapKeepsItsLandmarksAndStrengthensThem) {
  Camera camera;
  LandmarkKeyframes first;
  const Rigid2 a = camera.start(), b = a * Rigid2(0.2, 0.0, 0.0);
  first.Offer(camera.See(a, 0.0), camera.base_from_camera(), a, -1, Rigid2());
  first.Offer(camera.See(b, 0.2), camera.base_from_camera(), b, -1, Rigid2());
  auto none = [](int) { return std::optional<Rigid2>(); };
  const LandmarkMap saved = BuildLandmarkMap(first.keyframes(), none, nullptr);
  ASSERT_GT(saved.size(), 50u);
  // The map is continued: the robot sees the same view again.
  LandmarkKeyframes again;
  again.Offer(camera.See(a, 9.0), camera.base_from_camera(), a, -1, Rigid2());
  const LandmarkMap continued = BuildLandmarkMap(again.keyframes(), none, &saved);
  EXPECT_GE(continued.size(), saved.size());
  int saved_observations = 0, continued_observations = 0;
  for (const Landmark& lm : saved.landmarks()) saved_observations += lm.observations;
  for (const Landmark& lm : continued.landmarks()) continued_observations += lm.observations;
  EXPECT_GT(continued_observations, saved_observations + 50);
  // Most of the new view's features matched a saved landmark.
  EXPECT_LT(continued.size(), saved.size() + 50);
}

TEST(LandmarkFile, GoesBesideTheMapRoundTripsAndACutFileIsRefused) {
  EXPECT_EQ(LandmarkFileFor("/maps/room.cmap"), "/maps/room.landmarks");
  EXPECT_EQ(LandmarkFileFor("/maps/room.yaml"), "/maps/room.landmarks");
  EXPECT_EQ(LandmarkFileFor("/maps/room"), "/maps/room.landmarks");
  Camera camera;
  LandmarkKeyframes keyframes;
  const Rigid2 a = camera.start(), b = a * Rigid2(0.2, 0.0, 0.0);
  keyframes.Offer(camera.See(a, 0.0), camera.base_from_camera(), a, -1, Rigid2());
  keyframes.Offer(camera.See(b, 0.2), camera.base_from_camera(), b, -1, Rigid2());
  const LandmarkMap map = BuildLandmarkMap(
      keyframes.keyframes(), [](int) { return std::optional<Rigid2>(); }, nullptr);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "classmate_lmfile";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "room.landmarks").string();
  std::filesystem::remove(path);
  EXPECT_EQ(LoadLandmarkFile(path), nullptr);  // none: the map has no landmarks
  SaveLandmarkFile(map, path);
  const std::shared_ptr<const LandmarkMap> read = LoadLandmarkFile(path);
  ASSERT_NE(read, nullptr);
  EXPECT_EQ(read->size(), map.size());
  // Cut in half: refused with the file's name, and the file is left as it is.
  const std::string text = map.ToText();
  {
    std::ofstream cut(path, std::ios::binary | std::ios::trunc);
    cut << text.substr(0, text.size() / 2);
  }
  try {
    LoadLandmarkFile(path);
    ADD_FAILURE() << "a cut landmark file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::filesystem::file_size(path), text.size() / 2);
  // Written into a directory that is not there: an error naming the file.
  EXPECT_THROW(SaveLandmarkFile(map, (dir / "missing" / "room.landmarks").string()),
               std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace classmate::localization

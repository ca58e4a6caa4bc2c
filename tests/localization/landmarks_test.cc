// The visual landmark map and model V: landmarks merge across frames,
// survive a round trip through their file, and a cut or foreign file is
// refused with a clear error; V prefers the pose the features were seen from.

#include <gtest/gtest.h>

#include <random>

#include "engine/localization/visual_model.h"

namespace classmate::localization {
namespace {

CameraIntrinsics Camera() { return {320, 240, 170.0, 170.0, 160.0, 120.0}; }

// Features of random landmarks seen from a camera at camera_from_map (optical frame).
FrameFeatures See(const std::vector<Eigen::Vector3d>& world,
                  const std::vector<Descriptor>& descriptors,
                  const Eigen::Isometry3d& camera_from_map) {
  FrameFeatures f;
  f.intrinsics = Camera();
  for (std::size_t k = 0; k < world.size(); ++k) {
    const Eigen::Vector3d q = camera_from_map * world[k];
    if (q.z() < 0.3) continue;
    const Eigen::Vector2f px(static_cast<float>(170.0 * q.x() / q.z() + 160.0),
                             static_cast<float>(170.0 * q.y() / q.z() + 120.0));
    if (px.x() < 0 || px.y() < 0 || px.x() >= 320 || px.y() >= 240) continue;
    f.pixels.push_back(px);
    f.points.push_back(q.cast<float>());
    f.descriptors.push_back(descriptors[k]);
  }
  return f;
}

struct Scene {
  std::vector<Eigen::Vector3d> points;
  std::vector<Descriptor> descriptors;
  Eigen::Isometry3d base_from_camera = Eigen::Isometry3d::Identity();
  Scene() {
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> x(3.0, 6.0), y(-2.0, 2.0), z(0.2, 1.5);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int k = 0; k < 300; ++k) {
      points.emplace_back(x(rng), y(rng), z(rng));
      Descriptor d;
      for (auto& b : d) b = static_cast<std::uint8_t>(byte(rng));
      descriptors.push_back(d);
    }
    // Optical frame (z forward, x right, y down) on a base facing +x, 0.5 m up.
    Eigen::Matrix3d r;
    r << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    base_from_camera.linear() = r;
    base_from_camera.translation() = Eigen::Vector3d(0, 0, 0.5);
  }
  Eigen::Isometry3d CameraFromMap(const Rigid2& base) const {
    return (Lift(base) * base_from_camera).inverse();
  }
};

TEST(LandmarkMap, MergesWhatIsSeenAgainAndDropsWhatIsSeenOnce) {
  const Scene scene;
  LandmarkMap map;
  const Rigid2 a(0, 0, 0), b(0.2, 0.05, 0.03);
  map.AddFrame(See(scene.points, scene.descriptors, scene.CameraFromMap(a)),
               (scene.CameraFromMap(a)).inverse());
  const std::size_t first = map.size();
  map.AddFrame(See(scene.points, scene.descriptors, scene.CameraFromMap(b)),
               (scene.CameraFromMap(b)).inverse());
  EXPECT_EQ(map.size(), first) << "the same points seen again are the same landmarks";
  // One frame of something seen once (a child walking by).
  std::vector<Eigen::Vector3d> child = {{4.0, 0.0, 0.8}};
  std::vector<Descriptor> child_descriptor = {Descriptor{}};
  map.AddFrame(See(child, child_descriptor, scene.CameraFromMap(a)),
               scene.CameraFromMap(a).inverse());
  map.Finish();
  EXPECT_EQ(map.size(), first);
  EXPECT_FALSE(map.Near({4.5, 0.0}, 3.0).empty());
  EXPECT_TRUE(map.Near({-10.0, 0.0}, 1.0).empty());
}

TEST(LandmarkMap, RoundTripsThroughTextAndRefusesACutFile) {
  const Scene scene;
  LandmarkMap map;
  for (double x : {0.0, 0.1})
    map.AddFrame(See(scene.points, scene.descriptors, scene.CameraFromMap(Rigid2(x, 0, 0))),
                 scene.CameraFromMap(Rigid2(x, 0, 0)).inverse());
  map.Finish();
  const std::string text = map.ToText();
  const LandmarkMap back = LandmarkMap::FromText(text);
  ASSERT_EQ(back.size(), map.size());
  EXPECT_EQ(back.landmarks()[3].descriptor, map.landmarks()[3].descriptor);
  EXPECT_NEAR(back.landmarks()[3].position.x(), map.landmarks()[3].position.x(), 1e-4);
  EXPECT_THROW(LandmarkMap::FromText(text.substr(0, text.size() / 2)), std::runtime_error);
  EXPECT_THROW(LandmarkMap::FromText("P5 320 240\n"), std::runtime_error);
  std::string bad = text;
  bad[bad.size() - 3] = 'z';  // a descriptor that is not hex
  EXPECT_THROW(LandmarkMap::FromText(bad), std::runtime_error);
}

TEST(VisualModel, MatchesGuidedOrNotAndPrefersTheTruePose) {
  const Scene scene;
  auto map = std::make_shared<LandmarkMap>();
  for (double x : {0.0, 0.1})
    map->AddFrame(See(scene.points, scene.descriptors, scene.CameraFromMap(Rigid2(x, 0, 0))),
                  scene.CameraFromMap(Rigid2(x, 0, 0)).inverse());
  map->Finish();
  const VisualModel model(map, scene.base_from_camera);
  const Rigid2 truth(0.5, 0.1, 0.05);
  const FrameFeatures seen = See(scene.points, scene.descriptors, scene.CameraFromMap(truth));
  const auto guided = model.Match(seen, Rigid2(0.45, 0.12, 0.04));
  const auto unguided = model.Match(seen, std::nullopt);
  const std::size_t enough = std::min<std::size_t>(seen.size() / 2, model.params().max_matches);
  EXPECT_GE(guided.size(), enough);
  EXPECT_GE(unguided.size(), enough);
  for (const VisualMatch& m : guided)
    EXPECT_GT(m.confidence, 0.5);  // random descriptors: distinctive
  const double at_truth = model.LogLikelihood(truth, guided, seen.intrinsics);
  EXPECT_GT(at_truth, model.LogLikelihood(Rigid2(0.55, 0.1, 0.05), guided, seen.intrinsics));
  EXPECT_GT(at_truth, model.LogLikelihood(Rigid2(0.5, 0.1, 0.07), guided, seen.intrinsics));
  EXPECT_NEAR(model.V1(0.0), 1.0, 1e-12);
  EXPECT_NEAR(model.V1(model.params().pixel_sigma), std::exp(-0.5), 1e-12);
}

}  // namespace
}  // namespace classmate::localization

// Perception in the console: the built-in robot's camera and LiDAR feed the
// session's perception; what it recognises is drawn on the map (children as
// filled discs in their own colour), as boxes in the 3D view and on the
// camera image, and handed to the navigator, whose obstacles take its word.
// Recognised furniture lies on the world's furniture (the map frame is the
// world's). A model it cannot use is reported and the geometry runs on.

#include <QVTKOpenGLNativeWidget.h>
#include <gtest/gtest.h>

#include <QAction>
#include <QLabel>
#include <cmath>
#include <cstdio>

#include "engine/nav/tracked_obstacle.h"
#include "engine/perception/live_perception.h"
#include "gui/camera_view.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/navigation_session.h"
#include "gui/palette.h"
#include "gui/scene_view_3d.h"
#include "gui/screenshot.h"
#include "gui_test_util.h"

namespace classmate::gui {
namespace {

using testing::kWorlds;
using testing::RunUntil;
using Perceived = std::shared_ptr<const perception::PerceptionSnapshot>;

bool HasPerson(const Perceived& p) {
  if (!p) return false;
  for (const perception::Obstacle& o : p->obstacles)
    if (p->IsPerson(o)) return true;
  return false;
}

// Pixels of `widget` (in the window's grab) within `tolerance` of `colour`.
int PixelsOf(const QImage& shot, MainWindow* window, const QWidget* widget, Colour colour,
             int tolerance = 30) {
  const QRect r(widget->mapTo(window, QPoint(0, 0)), widget->size());
  int n = 0;
  for (int y = std::max(0, r.top()); y <= std::min(shot.height() - 1, r.bottom()); ++y)
    for (int x = std::max(0, r.left()); x <= std::min(shot.width() - 1, r.right()); ++x) {
      const QColor c = shot.pixelColor(x, y);
      n += std::abs(c.red() - colour.r) < tolerance && std::abs(c.green() - colour.g) < tolerance &&
           std::abs(c.blue() - colour.b) < tolerance;
    }
  return n;
}

class PerceptionConsole : public ::testing::Test {
 protected:
  void SetUp() override {
    controller_ = std::make_unique<ConsoleController>();
    perception::DetectorConfig detector;
    detector.model_path = CLASSMATE_RESOURCES_DIR "/models/classmate_detector.onnx";
    controller_->SetDetector(detector);
    window_ = std::make_unique<MainWindow>(controller_.get(), kWorlds);
    window_->SetLayout(ConsoleLayout::kEngineer, /*remember=*/false);
    window_->resize(1400, 800);
    window_->show();
    QObject::connect(controller_.get(), &ConsoleController::perceptionReady, window_.get(),
                     [this](Perceived p) { ++results_, latest_ = p; });
    QObject::connect(controller_.get(), &ConsoleController::errorOccurred, window_.get(),
                     [this](const QString& m) { errors_ << m; });
  }
  void TearDown() override {
    window_.reset();
    controller_.reset();
  }

  std::unique_ptr<ConsoleController> controller_;
  std::unique_ptr<MainWindow> window_;
  Perceived latest_;
  int results_ = 0;
  QStringList errors_;
};

TEST_F(PerceptionConsole, RecognisedChildrenAndFurnitureAreDrawnEverywhereAndReachTheNavigator) {
  ASSERT_TRUE(controller_->OpenWorld(kWorlds + "/classroom.yaml"));
  ASSERT_TRUE(controller_->StartBuiltinRobot(7)) << controller_->lastError().toStdString();
  ASSERT_TRUE(controller_->perception()->has_detector())
      << controller_->perception()->detector_error();
  // The robot stands at its start, children walk in front of it.
  ASSERT_TRUE(RunUntil([&] { return HasPerson(latest_); }, 40000))
      << results_ << " perception results";
  EXPECT_TRUE(errors_.isEmpty()) << errors_.join("; ").toStdString();
  testing::Settle(600);  // the views draw with the next snapshot

  // The navigator has the recognition: a child among its obstacles.
  ASSERT_TRUE(RunUntil(
      [&] {
        for (const nav::TrackedObstacle& o : controller_->navigation()->runtime().Obstacles())
          if (o.recognition == nav::Recognition::kPerson) return true;
        return false;
      },
      10000))
      << "no obstacle of the navigator's is a recognised person";

  // Recognised furniture is where the world has furniture.
  int furniture = 0, on_solid = 0;
  for (const perception::Obstacle& o : latest_->obstacles) {
    if (o.cls < 0 || latest_->IsPerson(o)) continue;
    ++furniture;
    on_solid += testing::DistanceToStaticSolid(*controller_->world(), o.centre2d()) < 0.4;
  }
  std::printf(
      "%d perception results; %zu obstacles, %d recognised furniture (%d on the world's), %zu "
      "boxes, "
      "detector %.1f ms, step %.1f ms\n",
      results_, latest_->obstacles.size(), furniture, on_solid, latest_->boxes.size(),
      latest_->detector_ms, latest_->step_ms);
  EXPECT_GE(on_solid * 4, furniture * 3);

  const QImage shot = testing::Shoot(window_.get(), "perception_console");
  const Colour person = palette::kDetectedPerson;
  const int map_px = PixelsOf(shot, window_.get(), window_->mapView(), person);
  const int scene_px = PixelsOf(shot, window_.get(), window_->sceneView(), person);
  ASSERT_NE(window_->cameraView(), nullptr);
  const int camera_px = PixelsOf(shot, window_.get(), window_->cameraView(), person);
  std::printf(
      "child-coloured pixels: map %d, 3D %d, camera %d; markers %zu, 3D boxes %zu, camera boxes "
      "%zu\n",
      map_px, scene_px, camera_px, window_->mapView()->detectionsShown(),
      window_->sceneView()->detectionsShown(), window_->cameraView()->boxesShown());
  EXPECT_GE(map_px, 60) << "a child is a filled disc on the map";
  EXPECT_GE(scene_px, 20) << "and a box in the 3D view";
  EXPECT_GE(camera_px, 40) << "and a box with its label on the camera image";
  EXPECT_GT(window_->cameraView()->boxesShown(), 0u);

  // The map layer hides them.
  window_->mapView()->SetLayerVisible(MapLayer::kDetections, false);
  testing::Settle(600);
  EXPECT_LE(PixelsOf(GrabWindow(window_.get()), window_.get(), window_->mapView(), person),
            map_px / 10);
  window_->mapView()->SetLayerVisible(MapLayer::kDetections, true);
}

TEST_F(PerceptionConsole, AModelItCannotUseIsReportedAndTheLaserAndDepthStillFindObstacles) {
  perception::DetectorConfig broken;
  broken.model_path = ::testing::TempDir() + "/not_a_model.onnx";
  controller_->SetDetector(broken);
  ASSERT_TRUE(controller_->OpenWorld(kWorlds + "/classroom.yaml"));
  ASSERT_TRUE(controller_->StartBuiltinRobot(7));
  ASSERT_FALSE(errors_.isEmpty());
  EXPECT_TRUE(errors_.front().contains("detector is off")) << errors_.front().toStdString();
  EXPECT_TRUE(errors_.front().contains("not_a_model.onnx")) << errors_.front().toStdString();
  ASSERT_TRUE(RunUntil([&] { return latest_ && !latest_->obstacles.empty(); }, 40000))
      << results_ << " results";
  EXPECT_FALSE(latest_->class_names);
  EXPECT_TRUE(controller_->hasSession()) << "the session runs on";
}

}  // namespace
}  // namespace classmate::gui

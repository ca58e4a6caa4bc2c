// The console's two faces of language: switched to Simplified Chinese at run
// time (View > Language), the window is built again in Chinese with the
// session running, draws real CJK glyphs (not empty boxes), and switches
// back; the STOP button stays in sight at 1280x720 in both.

#include <gtest/gtest.h>

#include <QAction>
#include <QFontDatabase>
#include <QMenu>
#include <QMenuBar>
#include <QPainter>
#include <QPushButton>

#include "engine/slam/slam_snapshot.h"
#include "gui/console_controller.h"
#include "gui/language.h"
#include "gui/main_window.h"
#include "gui/map_view_2d.h"
#include "gui/scene_view_3d.h"
#include "gui_test_util.h"

namespace classmate::gui {
namespace {

using testing::kWorlds;
using testing::RunUntil;

bool HasHan(const QString& text) {
  for (const QChar c : text) {
    if (c.script() == QChar::Script_Han) return true;
  }
  return false;
}

// `text` drawn in `font`, black on white.
QImage Draw(const QString& text, const QFont& font) {
  QImage image(200, 60, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setFont(font);
  p.setPen(Qt::black);
  p.drawText(image.rect(), Qt::AlignCenter, text);
  return image;
}

// The STOP button is shown, inside the window, and nothing covers its centre.
::testing::AssertionResult StopInSight(MainWindow* window) {
  QPushButton* stop = window->stopButton();
  if (stop == nullptr || !stop->isVisible()) return ::testing::AssertionFailure() << "no STOP button shown";
  const QRect in_window(stop->mapTo(window, QPoint(0, 0)), stop->size());
  if (!window->rect().contains(in_window)) {
    return ::testing::AssertionFailure() << "STOP lies outside the window";
  }
  if (window->childAt(in_window.center()) != stop) return ::testing::AssertionFailure() << "STOP is covered";
  if (stop->height() < 40) return ::testing::AssertionFailure() << "STOP is only " << stop->height() << " px high";
  return ::testing::AssertionSuccess();
}

QAction* LanguageAction(MainWindow* window, const QString& native_name) {
  for (QAction* a : window->findChildren<QAction*>()) {
    if (a->text() == native_name && a->isCheckable()) return a;
  }
  return nullptr;
}

class LanguageConsole : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    InstallLanguage("en");
    controller_ = new ConsoleController;
    window_ = new MainWindow(controller_, kWorlds);
    window_->resize(1280, 720);
    window_->show();
    if (!controller_->OpenWorld(kWorlds + "/classroom.yaml") || !controller_->StartBuiltinRobot(3)) {
      error_ = controller_->lastError().toStdString();
      return;
    }
    if (!RunUntil([] { return controller_->latestSnapshot() != nullptr; }, 30000)) error_ = "no snapshot in 30 s";
  }
  static void TearDownTestSuite() {
    InstallLanguage("en");
    delete window_;
    delete controller_;
  }
  void SetUp() override { ASSERT_TRUE(error_.empty()) << error_; }

  static ConsoleController* controller_;
  static MainWindow* window_;
  static std::string error_;
};

ConsoleController* LanguageConsole::controller_ = nullptr;
MainWindow* LanguageConsole::window_ = nullptr;
std::string LanguageConsole::error_;

TEST_F(LanguageConsole, TheStopButtonIsInSightAt1280x720) {
  testing::Settle(500);
  EXPECT_TRUE(StopInSight(window_));
  testing::Shoot(window_, "console_1280x720_en");
}

TEST_F(LanguageConsole, SwitchedToChineseAtRunTimeTheWindowSpeaksChineseInRealGlyphs) {
  // A font that covers Simplified Chinese is installed (scripts/setup.sh).
  ASSERT_FALSE(QFontDatabase().families(QFontDatabase::SimplifiedChinese).isEmpty())
      << "no font for Simplified Chinese: install fonts-wqy-microhei";
  const QImage english_menu = window_->menuBar()->grab().toImage();
  QAction* chinese = LanguageAction(window_, QString::fromUtf8("中文（简体）"));
  ASSERT_NE(chinese, nullptr) << "View > Language has no Chinese";
  chinese->trigger();
  ASSERT_TRUE(RunUntil([] { return CurrentLanguage() == "zh_CN" && HasHan(window_->windowTitle()); }, 5000))
      << "still " << window_->windowTitle().toStdString();

  // The menus, the map tools and the STOP button are in Chinese; the session ran on.
  for (QAction* menu : window_->menuBar()->actions()) EXPECT_TRUE(HasHan(menu->text())) << menu->text().toStdString();
  EXPECT_TRUE(HasHan(window_->stopButton()->text())) << window_->stopButton()->text().toStdString();
  EXPECT_TRUE(controller_->hasSession());
  const std::uint64_t arrived = controller_->snapshotsArrived();
  ASSERT_TRUE(RunUntil([&] { return controller_->snapshotsArrived() > arrived + 3; }, 10000));
  testing::Settle(500);
  EXPECT_TRUE(StopInSight(window_));

  // Real glyphs: two different Chinese words in the menu bar's font look
  // different (missing glyphs are all the same empty box), and the menu bar
  // changed from the English one.
  const QFont font = window_->menuBar()->font();
  const QImage a = Draw(QString::fromUtf8("地图"), font), b = Draw(QString::fromUtf8("机器"), font);
  EXPECT_NE(a, b) << "Chinese characters render as empty boxes";
  EXPECT_NE(window_->menuBar()->grab().toImage(), english_menu);
  testing::Shoot(window_, "console_1280x720_zh_CN");

  QAction* english = LanguageAction(window_, "English");
  ASSERT_NE(english, nullptr);
  english->trigger();
  ASSERT_TRUE(RunUntil([] { return window_->windowTitle() == "Classmate console"; }, 5000))
      << window_->windowTitle().toStdString();
  testing::Settle(500);  // the new widgets are shown by the event loop
  EXPECT_TRUE(StopInSight(window_));
}

TEST_F(LanguageConsole, BothLayoutsKeepStopInSightAndTheChoiceIsKept) {
  window_->SetLayout(ConsoleLayout::kTeacher);
  testing::Settle(500);
  EXPECT_TRUE(StopInSight(window_));
  EXPECT_FALSE(window_->sceneView()->isVisible());  // the teacher's face: the map
  EXPECT_TRUE(window_->mapView()->isVisible());
  const int teacher_map_width = window_->mapView()->width();
  EXPECT_EQ(MainWindow::SavedLayout(), ConsoleLayout::kTeacher);
  testing::Shoot(window_, "layout_teacher_1280x720");
  window_->SetLayout(ConsoleLayout::kEngineer);
  testing::Settle(500);
  EXPECT_TRUE(StopInSight(window_));
  EXPECT_TRUE(window_->sceneView()->isVisible());
  EXPECT_LT(window_->mapView()->width(), teacher_map_width);
  EXPECT_EQ(MainWindow::SavedLayout(), ConsoleLayout::kEngineer);
  testing::Shoot(window_, "layout_engineer_1280x720");
}

}  // namespace
}  // namespace classmate::gui

// Nothing lost: places and zones drawn and not saved are in the recovery file
// the moment they change; a console that ends without saving (killed) leaves
// them there, and the next one offers them back — onto the map they were
// drawn on. A damaged recovery file is set aside with a message, never used.

#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QFile>
#include <QMessageBox>
#include <QTemporaryDir>

#include "engine/nav/map_sidecar.h"
#include "gui/console_controller.h"
#include "gui/main_window.h"
#include "gui/site_autosave.h"
#include "gui/site_document.h"
#include "gui_test_util.h"

namespace classmate::gui {
namespace {

using testing::kWorlds;
using testing::RunUntil;

const nav::Polygon2 kZone{{1, 1}, {2, 1}, {2, 2}, {1, 2}};

QMessageBox* RecoveryBox(MainWindow* window) { return window->findChild<QMessageBox*>("recovery_box"); }

QAbstractButton* Button(QMessageBox* box, const QString& text) {
  for (QAbstractButton* b : box->buttons()) {
    if (b->text() == text) return b;
  }
  return nullptr;
}

TEST(SiteRecovery, EditsNotSavedComeBackAfterTheConsoleEndedWithoutSaving) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("recovery.site.yaml");
  {
    ConsoleController controller;
    MainWindow window(&controller, kWorlds);
    controller.EnableAutosave(path);
    window.OfferRecovery();  // nothing pending: armed at once
    EXPECT_EQ(RecoveryBox(&window), nullptr);
    ASSERT_EQ(controller.site()->AddNoGo(kZone, "stairs"), "");
    ASSERT_EQ(controller.site()->AddPlace("door", Rigid2(0.5, 0.5, 0)), "");
    // On disk at once: a kill now would leave it.
    ASSERT_TRUE(QFile::exists(path));
    EXPECT_EQ(nav::ReadSidecar(path.toStdString()).zones.no_go.size(), 1u);
  }  // ends without saving
  ASSERT_TRUE(QFile::exists(path)) << "ending the console must not drop unsaved edits";

  ConsoleController controller;
  MainWindow window(&controller, kWorlds);
  window.show();
  controller.EnableAutosave(path);
  window.OfferRecovery();
  QMessageBox* box = RecoveryBox(&window);
  ASSERT_NE(box, nullptr) << "no offer to recover";
  EXPECT_TRUE(box->text().contains("1 places and 1 zones")) << box->text().toStdString();
  testing::Shoot(&window, "recovery_offer");
  QAbstractButton* recover = Button(box, "Recover");
  ASSERT_NE(recover, nullptr);
  recover->click();
  ASSERT_EQ(controller.site()->site().zones.no_go.size(), 1u);
  EXPECT_EQ(controller.site()->site().zones.no_go[0].name, "stairs");
  EXPECT_EQ(controller.site()->site().places.size(), 1u);
  EXPECT_TRUE(controller.site()->unsaved());  // recovered, not yet saved with a map
  controller.site()->undoStack()->undo();     // recovering is one undoable step
  EXPECT_TRUE(controller.site()->site().zones.empty());
}

TEST(SiteRecovery, DiscardRemovesTheFileAndADamagedOneIsSetAsideWithAMessage) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString path = dir.filePath("recovery.site.yaml");
  {
    SiteDocument doc;
    SiteAutosave autosave(&doc, path);
    autosave.Arm();
    ASSERT_EQ(doc.AddNoGo(kZone), "");
  }
  {
    ConsoleController controller;
    MainWindow window(&controller, kWorlds);
    controller.EnableAutosave(path);
    window.OfferRecovery();
    QMessageBox* box = RecoveryBox(&window);
    ASSERT_NE(box, nullptr);
    Button(box, "Discard")->click();
    EXPECT_FALSE(QFile::exists(path));
    EXPECT_TRUE(controller.site()->site().zones.empty());
  }
  // Cut in half by a crash of the disk, say: not used, kept aside, said.
  QFile damaged(path);
  ASSERT_TRUE(damaged.open(QIODevice::WriteOnly));
  damaged.write("version: 1\nno_go:\n  - {name: half, polygon: [[0, 0], [1");
  damaged.close();
  ConsoleController controller;
  MainWindow window(&controller, kWorlds);
  controller.EnableAutosave(path);
  window.OfferRecovery();
  EXPECT_EQ(RecoveryBox(&window), nullptr);
  EXPECT_TRUE(window.bannerText().contains("recovery.site.yaml.damaged")) << window.bannerText().toStdString();
  EXPECT_TRUE(QFile::exists(path + ".damaged"));
  EXPECT_TRUE(controller.autosave()->armed());
}

}  // namespace
}  // namespace classmate::gui

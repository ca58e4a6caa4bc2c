// The teacher's places and zones as an undoable document, and the map tools
// that draw them, without a window: clicks are map-frame points.

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>

#include <fstream>
#include <sstream>

#include "engine/io/map_reader.h"
#include "engine/nav/map_sidecar.h"
#include "gui/edited_map.h"
#include "gui/site_document.h"
#include "gui/site_tool.h"

namespace classmate::gui {
namespace {

const nav::Polygon2 kSquare{{1, 1}, {2, 1}, {2, 2}, {1, 2}};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SiteDocument, EveryEditUndoesAndRedoesExactly) {
  SiteDocument doc;
  ASSERT_EQ(doc.AddNoGo(kSquare), "");
  ASSERT_EQ(doc.AddPlace("craft table", Rigid2(3, 4, 0)), "");
  ASSERT_EQ(doc.site().zones.no_go.size(), 1u);
  EXPECT_EQ(doc.site().zones.no_go[0].name, "No-go zone 1");  // a name a teacher can rename
  ASSERT_EQ(doc.Rename({SiteItem::Kind::kPlace, 0}, "reading corner"), "");
  EXPECT_EQ(doc.site().places[0].name, "reading corner");
  EXPECT_TRUE(doc.unsaved());

  doc.undoStack()->undo();  // the rename
  EXPECT_EQ(doc.site().places[0].name, "craft table");
  doc.undoStack()->undo();  // the place
  EXPECT_TRUE(doc.site().places.empty());
  doc.undoStack()->undo();  // the zone
  EXPECT_TRUE(doc.site().zones.empty());
  EXPECT_FALSE(doc.unsaved());
  doc.undoStack()->redo();
  ASSERT_EQ(doc.site().zones.no_go.size(), 1u);
  EXPECT_EQ(doc.site().zones.no_go[0].polygon, kSquare);
}

TEST(SiteDocument, AnInvalidEditIsRefusedWithTheReasonAndChangesNothing) {
  SiteDocument doc;
  QSignalSpy changed(&doc, &SiteDocument::changed);
  const nav::Polygon2 bow_tie{{0, 0}, {1, 1}, {1, 0}, {0, 1}};
  const QString error = doc.AddNoGo(bow_tie);
  EXPECT_FALSE(error.isEmpty());
  EXPECT_TRUE(error.contains("cross")) << error.toStdString();
  EXPECT_TRUE(doc.site().zones.empty());
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_EQ(changed.count(), 0);
  ASSERT_EQ(doc.AddPlace("door", Rigid2(0, 0, 0)), "");
  EXPECT_FALSE(doc.AddPlace("door", Rigid2(1, 0, 0)).isEmpty());  // names are unique
  EXPECT_FALSE(doc.AddPlace("  ", Rigid2(1, 0, 0)).isEmpty());
  EXPECT_EQ(doc.site().places.size(), 1u);
}

TEST(SiteTool, ClicksMakeAPolygonThatClosesOnItsFirstCorner) {
  SiteDocument doc;
  SiteTool tool(&doc);
  tool.SetKind(SiteToolKind::kNoGo);
  for (const Eigen::Vector2d& p : kSquare) {
    tool.Press(p, 0.1);
    tool.Release(p);
  }
  EXPECT_EQ(tool.draft().size(), 4u);
  EXPECT_TRUE(doc.site().zones.empty());
  tool.Press({1.05, 1.03}, 0.1);  // on the first corner: closes
  tool.Release({1.05, 1.03});
  ASSERT_EQ(doc.site().zones.no_go.size(), 1u);
  EXPECT_EQ(doc.site().zones.no_go[0].polygon, kSquare);
  EXPECT_TRUE(tool.draft().empty());
}

TEST(SiteTool, ARefusedShapeStaysToBeMended) {
  SiteDocument doc;
  SiteTool tool(&doc);
  QSignalSpy problems(&tool, &SiteTool::problem);
  tool.SetKind(SiteToolKind::kSlowZone);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 0),
                                  Eigen::Vector2d(0, 1)}) {
    tool.Press(p, 0.05);
    tool.Release(p);
  }
  tool.Finish();  // a bow tie: refused
  EXPECT_EQ(problems.count(), 1);
  EXPECT_TRUE(doc.site().zones.empty());
  EXPECT_EQ(tool.draft().size(), 4u);
  tool.RemoveLastPoint();  // a triangle now
  tool.Finish();
  ASSERT_EQ(doc.site().zones.speed.size(), 1u);
  EXPECT_DOUBLE_EQ(doc.site().zones.speed[0].max_speed, tool.slow_zone_speed);
}

TEST(SiteTool, ARectangleIsDraggedAndAWallEndsOnItsLastPoint) {
  SiteDocument doc;
  SiteTool tool(&doc);
  tool.SetKind(SiteToolKind::kNoGoRectangle);
  tool.Press({0, 0}, 0.1);
  tool.Drag({1, 0.5});
  tool.Release({2, 1});
  ASSERT_EQ(doc.site().zones.no_go.size(), 1u);
  EXPECT_NEAR(nav::Area(doc.site().zones.no_go[0].polygon), 2.0, 1e-12);
  tool.Press({5, 5}, 0.1);  // a slip of the hand is not a zone
  tool.Release({5.02, 5.01});
  EXPECT_EQ(doc.site().zones.no_go.size(), 1u);

  tool.SetKind(SiteToolKind::kWall);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0, 3), Eigen::Vector2d(2, 3), Eigen::Vector2d(2, 3.01)}) {
    tool.Press(p, 0.1);
    tool.Release(p);
  }
  ASSERT_EQ(doc.site().zones.walls.size(), 1u);
  EXPECT_EQ(doc.site().zones.walls[0].points.size(), 2u);
}

TEST(SiteTool, DraggingACornerIsOneUndoStep) {
  SiteDocument doc;
  ASSERT_EQ(doc.AddNoGo(kSquare), "");
  SiteTool tool(&doc);
  tool.SetKind(SiteToolKind::kEdit);
  tool.Press({2.02, 2.01}, 0.1);  // the corner (2, 2)
  for (double t = 0.1; t <= 1.0; t += 0.1) tool.Drag({2 + t, 2 + t});
  tool.Release({3, 3});
  EXPECT_EQ(doc.site().zones.no_go[0].polygon[2], Eigen::Vector2d(3, 3));
  EXPECT_EQ(doc.undoStack()->count(), 2);  // the zone, the drag
  doc.undoStack()->undo();
  EXPECT_EQ(doc.site().zones.no_go[0].polygon, kSquare);
  // A second drag of the same corner is a step of its own.
  tool.Press({2, 2}, 0.1);
  tool.Drag({2.5, 2.2});
  tool.Release({2.5, 2.2});
  tool.Press({2.5, 2.2}, 0.1);
  tool.Drag({2.6, 2.6});
  tool.Release({2.6, 2.6});
  EXPECT_EQ(doc.undoStack()->count(), 3);
}

TEST(SiteDocument, SavedBesideTheMapWithNav2MasksAndABadFileKeepsTheDocument) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString map_path = dir.filePath("room.cmap");
  OccupancyGrid map;
  map.limits = MapLimits(0.05, Eigen::Vector2d(0, 0), 80, 60);  // 4 m x 3 m
  map.cells.assign(80 * 60, 0);
  SiteDocument doc;
  ASSERT_EQ(doc.AddNoGo(kSquare, "stairs"), "");
  ASSERT_EQ(doc.AddPlace("door", Rigid2(3.5, 0.5, M_PI / 2)), "");
  ASSERT_EQ(doc.Save(map_path, &map), "");
  EXPECT_FALSE(doc.unsaved());

  const nav::MapSidecar back = nav::ReadSidecar(dir.filePath("room.site.yaml").toStdString());
  ASSERT_EQ(back.zones.no_go.size(), 1u);
  EXPECT_EQ(back.zones.no_go[0].name, "stairs");
  ASSERT_EQ(back.places.size(), 1u);
  // The keepout mask is black inside the zone and white outside.
  const OccupancyGrid mask = io::ReadRosMap(dir.filePath("room_keepout.yaml").toStdString());
  const auto at = [&](double x, double y) { return mask.at(mask.limits.CellOf({x, y})); };
  EXPECT_EQ(at(1.5, 1.5), 100);
  EXPECT_EQ(at(3.0, 2.5), 0);

  // Cut the sidecar in half: loading it is a clear error naming the file.
  const std::string sidecar = dir.filePath("room.site.yaml").toStdString();
  const std::string text = ReadAll(sidecar);
  std::ofstream(sidecar, std::ios::trunc) << text.substr(0, text.size() / 2) << "\n  - {name: [";
  SiteDocument other;
  ASSERT_EQ(other.AddPlace("kept", Rigid2(0, 0, 0)), "");
  const QString error = other.Load(map_path);
  EXPECT_TRUE(error.contains("room.site.yaml")) << error.toStdString();
  ASSERT_EQ(other.site().places.size(), 1u);
  EXPECT_EQ(other.site().places[0].name, "kept");
}

TEST(SiteTool, BrushesAndTheStraightWallBecomeMapEditsThatPaintEveryMap) {
  SiteDocument doc;
  SiteTool tool(&doc);
  tool.SetKind(SiteToolKind::kEraser);
  tool.Press({1.0, 1.0}, 0.1);
  for (double x = 1.0; x <= 2.0; x += 0.01) tool.Drag({x, 1.0});
  tool.Release({2.0, 1.0});
  ASSERT_EQ(doc.site().edits.size(), 1u);
  const nav::MapEdit& stroke = doc.site().edits[0];
  EXPECT_EQ(stroke.paint, nav::MapEdit::Paint::kFree);
  EXPECT_FALSE(stroke.line);
  // A point every half radius, not every mouse move.
  EXPECT_LE(stroke.points.size(), 2 + static_cast<std::size_t>(1.0 / (0.5 * tool.brush_radius)));
  tool.SetKind(SiteToolKind::kStraightWall);
  tool.Press({0.5, 2.0}, 0.1);
  tool.Release({3.5, 2.0});
  ASSERT_EQ(doc.site().edits.size(), 2u);
  EXPECT_TRUE(doc.site().edits[1].line);
  EXPECT_EQ(doc.site().edits[1].paint, nav::MapEdit::Paint::kWall);

  // Painted into a map: the speck on the stroke goes, the wall appears; the
  // source map is untouched, and an unchanged map gives the same copy.
  auto map = std::make_shared<OccupancyGrid>();
  map->limits = MapLimits(0.05, Eigen::Vector2d(0, 0), 80, 60);
  map->cells.assign(80 * 60, 0);
  const Eigen::Array2i speck = map->limits.CellOf({1.5, 1.0});
  map->cells[speck.y() * 80 + speck.x()] = 100;
  EditedMap edited;
  edited.SetEdits(doc.site().edits);
  const auto shown = edited.Apply(map);
  EXPECT_EQ(shown->at(speck), 0);
  EXPECT_EQ(shown->at(shown->limits.CellOf({2.0, 2.0})), 100);
  EXPECT_EQ(map->at(speck), 100);
  EXPECT_EQ(edited.Apply(map), shown);
  doc.undoStack()->undo();
  edited.SetEdits(doc.site().edits);
  EXPECT_EQ(edited.Apply(map)->at(shown->limits.CellOf({2.0, 2.0})), 0);  // the wall undone
}

}  // namespace
}  // namespace classmate::gui

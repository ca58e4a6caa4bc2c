// The 3D view's floor covers the floor and nothing else, also where the floor
// is concave (corridor_rooms: two rooms joined by a corridor).

#include <gtest/gtest.h>

#include <vtkCell.h>
#include <vtkPoints.h>

#include "engine/nav/polygon.h"
#include "engine/world/world.h"
#include "engine/world/world_loader.h"
#include "gui/world_geometry.h"

namespace classmate::gui {
namespace {

TEST(WorldGeometry, AConcaveFloorIsTriangulatedInsideItsOutline) {
  for (const char* name : {"corridor_rooms", "classroom", "maze", "playroom"}) {
    SCOPED_TRACE(name);
    const world::World w = world::LoadWorldFile(std::string(CLASSMATE_RESOURCES_DIR) + "/worlds/" + name + ".yaml");
    const nav::Polygon2 outline(w.floor.begin(), w.floor.end());
    const vtkSmartPointer<vtkPolyData> floor = FloorGeometry(w);
    ASSERT_GT(floor->GetNumberOfCells(), 0);
    double area = 0.0;
    for (vtkIdType i = 0; i < floor->GetNumberOfCells(); ++i) {
      vtkCell* cell = floor->GetCell(i);
      ASSERT_EQ(cell->GetNumberOfPoints(), 3);
      Eigen::Vector2d p[3];
      for (int k = 0; k < 3; ++k) {
        const double* x = floor->GetPoint(cell->GetPointId(k));
        p[k] = {x[0], x[1]};
      }
      const Eigen::Vector2d a = p[1] - p[0], b = p[2] - p[0];
      area += 0.5 * std::abs(a.x() * b.y() - a.y() * b.x());
      EXPECT_TRUE(nav::Contains(outline, (p[0] + p[1] + p[2]) / 3.0)) << "a floor triangle lies outside the floor";
    }
    EXPECT_NEAR(area, nav::Area(outline), 1e-6 * nav::Area(outline));
  }
}

}  // namespace
}  // namespace classmate::gui

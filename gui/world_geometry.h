#pragma once
// The world as VTK geometry for the 3D view: the floor, walls and furniture
// (box and cylinder solids in their colours, glass translucent), the children
// where they start; and the robot's body. Internal to gui/ (VTK).

#include <vector>

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

namespace classmate::world {
struct World;
}

namespace classmate::gui {

/// The world's floor, solids and children, in the map frame.
std::vector<vtkSmartPointer<vtkActor>> MakeWorldActors(const world::World& world);

/// The floor polygon as triangles at z = 0, coloured (cell scalars "colour").
vtkSmartPointer<vtkPolyData> FloorGeometry(const world::World& world);
/// The robot in base_link: a 0.35 m body with a white nose showing its heading.
vtkSmartPointer<vtkActor> RobotActor3D();

}  // namespace classmate::gui

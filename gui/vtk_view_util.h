#pragma once
// Helpers shared by the VTK views. Internal to gui/ (includes VTK headers).

#include <QPointF>
#include <Eigen/Core>
#include <vector>

#include "gui/palette.h"

class vtkRenderer;
class vtkPolyData;
class vtkProperty;
class vtkTextProperty;
class QString;

namespace classmate::gui {

/// Widget pixel (origin top-left, logical pixels) of a world point as the renderer draws it.
QPointF WorldToWidget(vtkRenderer* renderer, const Eigen::Vector3d& world_point,
                      double device_pixel_ratio);

/// Replaces `poly`'s contents with one vertex per point, at height z.
void SetVertices(vtkPolyData* poly, const std::vector<Eigen::Vector2d>& points, double z);

/// Replaces `poly`'s contents with one polyline through the points, at height z.
void SetPolyline(vtkPolyData* poly, const std::vector<Eigen::Vector2d>& points, double z);

/// VTK's built-in fonts have Latin glyphs only: for a text with others (a
/// label in Chinese), the property uses the system's CJK font file
/// (fonts-wqy-microhei) when it is there.
void UseFontFor(vtkTextProperty* property, const QString& text);

/// Sets a property's colour from the palette.
void SetColour(vtkProperty* property, Colour colour);

}  // namespace classmate::gui

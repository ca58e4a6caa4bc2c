#pragma once
// What the views draw of perception's result (engine/perception): one marker
// per tracked obstacle — its box in the map, colour by class, children
// distinct, and its class as a label — and the detector's boxes on the
// camera image, with class and confidence. Plain data; the VTK layer, the
// camera view and the tests use it.

#include <Eigen/Core>
#include <QColor>
#include <QRectF>
#include <QString>
#include <vector>

#include "gui/palette.h"

namespace classmate::perception {
struct PerceptionSnapshot;
}

namespace classmate::gui {

struct DetectionMarker {
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();  ///< map frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();                            ///< m/s
  Colour colour{};
  bool person = false;
  QString label;  ///< "child", "chair"; empty when not recognised
};

struct CameraBox {
  QRectF box;  ///< the frame's pixels
  Colour colour{};
  bool person = false;
  QString label;  ///< "child 87 %"
};

/// The colour of a class name (the detector's), children and people distinct.
Colour DetectionColour(const QString& class_name, bool person);
/// A class name in the console's language where we know it ("child" ...).
QString TranslatedClass(const QString& class_name);

std::vector<DetectionMarker> MarkersOf(const perception::PerceptionSnapshot& snapshot);
std::vector<CameraBox> CameraBoxesOf(const perception::PerceptionSnapshot& snapshot);

}  // namespace classmate::gui

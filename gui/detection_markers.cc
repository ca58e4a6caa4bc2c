#include "gui/detection_markers.h"

#include <QCoreApplication>

#include "engine/perception/live_perception.h"

namespace classmate::gui {

namespace {

// The shipped model's classes (resources/models/classmate_detector.names) and
// COCO's person, for lupdate; a user's model's other names show as they are.
const char* const kKnownClasses[] = {
    QT_TRANSLATE_NOOP("Detections", "child"), QT_TRANSLATE_NOOP("Detections", "person"),
    QT_TRANSLATE_NOOP("Detections", "chair"), QT_TRANSLATE_NOOP("Detections", "table"),
    QT_TRANSLATE_NOOP("Detections", "toy"),   QT_TRANSLATE_NOOP("Detections", "shelf"),
};

QString Tr(const char* text) { return QCoreApplication::translate("Detections", text); }

QString Label(const QString& name, float confidence) {
  if (name.isEmpty()) return {};
  return QStringLiteral("%1 %2 %").arg(TranslatedClass(name)).arg(qRound(100.0f * confidence));
}

}  // namespace

Colour DetectionColour(const QString& name, bool person) {
  if (person) return palette::kDetectedPerson;
  if (name == "chair") return {70, 130, 235};
  if (name == "table") return {40, 170, 150};
  if (name == "toy") return {240, 190, 30};
  if (name == "shelf") return {150, 100, 200};
  if (name.isEmpty()) return palette::kDetectedUnknown;
  return {90, 200, 90};  // a user's model's other classes
}

QString TranslatedClass(const QString& name) {
  for (const char* known : kKnownClasses) {
    if (name == QLatin1String(known)) return Tr(known);
  }
  return name;
}

std::vector<DetectionMarker> MarkersOf(const perception::PerceptionSnapshot& s) {
  std::vector<DetectionMarker> out;
  out.reserve(s.obstacles.size());
  for (const perception::Obstacle& o : s.obstacles) {
    DetectionMarker m;
    m.min = o.min;
    m.max = o.max;
    m.velocity = o.velocity;
    m.person = s.IsPerson(o);
    const QString name = QString::fromStdString(s.ClassName(o));
    m.colour = DetectionColour(name, m.person);
    // The class alone (none for what was not recognised: the map stays
    // readable); the detector's confidence is on the camera's boxes.
    m.label = name.isEmpty() ? QString() : TranslatedClass(name);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<CameraBox> CameraBoxesOf(const perception::PerceptionSnapshot& s) {
  std::vector<CameraBox> out;
  out.reserve(s.boxes.size());
  for (const perception::ImageDetection& d : s.boxes) {
    CameraBox b;
    b.box = QRectF(QPointF(d.box.x0, d.box.y0), QPointF(d.box.x1, d.box.y1));
    b.person = d.cls == s.person_class;
    const QString name =
        s.class_names && d.cls >= 0 && d.cls < static_cast<int>(s.class_names->size())
            ? QString::fromStdString((*s.class_names)[static_cast<std::size_t>(d.cls)])
            : QString();
    b.colour = DetectionColour(name, b.person);
    b.label = Label(name, d.score);
    out.push_back(std::move(b));
  }
  return out;
}

}  // namespace classmate::gui

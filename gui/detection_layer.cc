#include "gui/detection_layer.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "gui/vtk_view_util.h"

namespace classmate::gui {

namespace {

constexpr int kDiscSides = 20;
constexpr double kMinPersonRadius = 0.12;  // m: a child seen by a few returns is still drawn as one
constexpr double kHeadingSeconds = 1.0;    // the arrow shows where a child will be in this long
constexpr double kMinSpeed = 0.1;          // m/s below which no arrow is drawn
// m: outlines and arrows on the map are thin polygons, not wide lines: VTK
// draws lines wider than a pixel in several passes, and on Mesa's software
// renderer 30 wide-line outlines doubled the map's render time (p95 15 -> 27 ms,
// `scripts/bench_responsiveness.sh`).
constexpr double kBandWidth = 0.04;

vtkSmartPointer<vtkActor> ActorFor(vtkPolyData* poly, double line_width) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetScalarModeToUseCellData();
  mapper->SetColorModeToDirectScalars();
  mapper->ScalarVisibilityOn();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetLineWidth(static_cast<float>(line_width));
  actor->GetProperty()->LightingOff();
  return actor;
}

// Poly data under construction: points, cells and a colour per cell.
struct Builder {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkUnsignedCharArray> colours;
  Builder() { colours->SetNumberOfComponents(3); }
  vtkIdType Point(double x, double y, double z) { return points->InsertNextPoint(x, y, z); }
  void Line(vtkIdType a, vtkIdType b, Colour c) {
    const vtkIdType ids[2] = {a, b};
    cells->InsertNextCell(2, ids);
    colours->InsertNextTuple3(c.r, c.g, c.b);
  }
  void Line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, Colour c) {
    Line(Point(a.x(), a.y(), a.z()), Point(b.x(), b.y(), b.z()), c);
  }
  void Triangle(vtkIdType a, vtkIdType b, vtkIdType c, Colour colour) {
    const vtkIdType ids[3] = {a, b, c};
    cells->InsertNextCell(3, ids);
    colours->InsertNextTuple3(colour.r, colour.g, colour.b);
  }
  // A segment `width` wide, as two triangles in the plane z = a.z().
  void Band(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double width, Colour colour) {
    const Eigen::Vector2d d = (b - a).head<2>();
    if (d.norm() < 1e-9) return;
    const Eigen::Vector2d n = 0.5 * width * Eigen::Vector2d(-d.y(), d.x()).normalized();
    const vtkIdType p0 = Point(a.x() + n.x(), a.y() + n.y(), a.z()),
                    p1 = Point(a.x() - n.x(), a.y() - n.y(), a.z());
    const vtkIdType p2 = Point(b.x() - n.x(), b.y() - n.y(), a.z()),
                    p3 = Point(b.x() + n.x(), b.y() + n.y(), a.z());
    Triangle(p0, p1, p2, colour);
    Triangle(p0, p2, p3, colour);
  }
  void Into(vtkPolyData* poly, bool polygons) {
    poly->Initialize();
    poly->SetPoints(points);
    if (polygons) {
      poly->SetPolys(cells);
    } else {
      poly->SetLines(cells);
    }
    poly->GetCellData()->SetScalars(colours);
    poly->Modified();
  }
};

}  // namespace

DetectionLayer::DetectionLayer(vtkRenderer* renderer, Style style, double z)
    : renderer_(renderer),
      style_(style),
      z_(z),
      lines_(vtkSmartPointer<vtkPolyData>::New()),
      discs_(vtkSmartPointer<vtkPolyData>::New()) {
  lines_actor_ = ActorFor(lines_, 1.0);  // the 3D boxes (see kBandWidth)
  discs_actor_ = ActorFor(discs_, 1.0);
  renderer_->AddActor(lines_actor_);
  renderer_->AddActor(discs_actor_);
}

DetectionLayer::~DetectionLayer() {
  renderer_->RemoveActor(lines_actor_);
  renderer_->RemoveActor(discs_actor_);
  for (auto& [text, pool] : labels_)
    for (auto& l : pool.actors) renderer_->RemoveActor2D(l);
}

void DetectionLayer::Show(const std::vector<DetectionMarker>& markers) {
  Builder lines, discs;
  // A segment: a line in 3D, a band on the map.
  auto segment = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, Colour colour) {
    if (style_ == Style::kBoxes) {
      lines.Line(a, b, colour);
    } else {
      discs.Band(a, b, kBandWidth, colour);
    }
  };
  for (const DetectionMarker& m : markers) {
    const Eigen::Vector3d c = 0.5 * (m.min + m.max);
    if (style_ == Style::kBoxes) {
      // The box's 12 edges.
      const double xs[2] = {m.min.x(), m.max.x()}, ys[2] = {m.min.y(), m.max.y()};
      const double zs[2] = {m.min.z(), std::max(m.max.z(), m.min.z() + 0.05)};
      vtkIdType id[8];
      for (int k = 0; k < 8; ++k) id[k] = lines.Point(xs[k & 1], ys[(k >> 1) & 1], zs[k >> 2]);
      const int edges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
      for (const auto& e : edges) lines.Line(id[e[0]], id[e[1]], m.colour);
    } else if (!m.person) {
      // The footprint's outline.
      const Eigen::Vector3d a(m.min.x(), m.min.y(), z_), b(m.max.x(), m.min.y(), z_),
          cc(m.max.x(), m.max.y(), z_), d(m.min.x(), m.max.y(), z_);
      segment(a, b, m.colour);
      segment(b, cc, m.colour);
      segment(cc, d, m.colour);
      segment(d, a, m.colour);
    }
    const double arrow_z = style_ == Style::kBoxes ? 0.5 * (m.min.z() + m.max.z()) : z_;
    if (m.person) {
      if (style_ == Style::kTopDown) {
        // A filled disc: a child is what the teacher looks for first.
        const Eigen::Vector3d size = m.max - m.min;
        const double r = std::max(kMinPersonRadius, 0.5 * std::max(size.x(), size.y()));
        const vtkIdType centre = discs.Point(c.x(), c.y(), z_);
        vtkIdType prev = -1, first = -1;
        for (int k = 0; k <= kDiscSides; ++k) {
          const double a = 2.0 * M_PI * k / kDiscSides;
          const vtkIdType p =
              k == kDiscSides ? first
                              : discs.Point(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z_);
          if (k == 0) first = p;
          if (prev >= 0) discs.Triangle(centre, prev, p, m.colour);
          prev = p;
        }
      }
      if (m.velocity.norm() >= kMinSpeed) {
        const Eigen::Vector3d from(c.x(), c.y(), arrow_z);
        const Eigen::Vector2d to2 = c.head<2>() + kHeadingSeconds * m.velocity;
        const Eigen::Vector3d to(to2.x(), to2.y(), arrow_z);
        segment(from, to, m.colour);
        // The arrow's head.
        const Eigen::Vector2d back = -0.15 * m.velocity.normalized();
        for (const double turn : {0.5, -0.5}) {
          const Eigen::Vector2d h = Eigen::Rotation2Dd(turn) * back;
          segment(to, Eigen::Vector3d(to2.x() + h.x(), to2.y() + h.y(), arrow_z), m.colour);
        }
      }
    }
  }
  lines.Into(lines_, false);
  discs.Into(discs_, true);

  // Labels: text actors pooled by their text. A text actor renders its
  // text into a texture whenever the text changes (FreeType, then an upload:
  // milliseconds on a software renderer), so an actor keeps its text and
  // only moves; markers that come and go take and leave actors of their label.
  for (auto& [text, pool] : labels_) pool.used = 0;
  for (const DetectionMarker& m : markers) {
    if (m.label.isEmpty()) continue;
    LabelPool& pool = labels_[m.label];
    if (pool.used == pool.actors.size()) {
      auto label = vtkSmartPointer<vtkTextActor>::New();
      label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
      vtkTextProperty* tp = label->GetTextProperty();
      tp->SetFontSize(13);
      tp->BoldOn();
      tp->ShadowOn();
      UseFontFor(tp, m.label);
      tp->SetColor(m.colour.r / 255.0, m.colour.g / 255.0, m.colour.b / 255.0);
      label->SetInput(m.label.toUtf8().constData());
      renderer_->AddActor2D(label);
      pool.actors.push_back(label);
    }
    vtkTextActor* label = pool.actors[pool.used++];
    if (style_ == Style::kBoxes) {
      label->GetPositionCoordinate()->SetValue(m.min.x(), 0.5 * (m.min.y() + m.max.y()),
                                               m.max.z() + 0.08);
    } else {
      label->GetPositionCoordinate()->SetValue(m.max.x() + 0.05, m.max.y() + 0.05, z_);
    }
  }
  shown_ = markers.size();
  ApplyLabelVisibility();
}

void DetectionLayer::ApplyLabelVisibility() {
  for (auto& [text, pool] : labels_) {
    for (std::size_t i = 0; i < pool.actors.size(); ++i)
      pool.actors[i]->SetVisibility(visible_ && i < pool.used);
  }
}

void DetectionLayer::SetVisible(bool visible) {
  visible_ = visible;
  lines_actor_->SetVisibility(visible);
  discs_actor_->SetVisibility(visible);
  ApplyLabelVisibility();
}

}  // namespace classmate::gui

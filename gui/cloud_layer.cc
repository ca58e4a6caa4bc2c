// CloudLayer: the cloud is drawn by projecting its points in software into
// the frame VTK has just rendered, depth-tested against VTK's z-buffer.
// Measured on this machine (Mesa llvmpipe under Xvfb, 2 cores; see
// docs/benchmarks.md), VTK's own point rendering (vtkPolyDataMapper, verts)
// costs about 0.45 us a point — 300 000 points take 150 ms a frame, a
// million 440 ms — while a projection on the CPU is about 20 ns a point.
// The projection is kept, as a nearest-point-per-pixel image, until the
// camera, the view's size or the cloud changes; a frame that only moves the
// robot (most frames while mapping) composites that image, a pass over the
// pixels instead of the points.

#include "gui/cloud_layer.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <limits>

namespace classmate::gui {

namespace {
constexpr int kSplat = 2;  // pixels a point covers in each direction
}  // namespace

struct CloudLayer::Impl {
  vtkRenderer* renderer = nullptr;
  vtkNew<vtkCallbackCommand> on_end;
  unsigned long tag = 0;
  std::shared_ptr<const std::vector<ColouredPoint>> points;
  bool visible = true;
  std::uint64_t version = 0;
  // The projection kept: for each pixel of the renderer's viewport the
  // nearest point's depth (window z in [0, 1]; 2 = none) and colour.
  std::uint64_t projected_version = std::numeric_limits<std::uint64_t>::max();
  std::array<double, 16> projected_matrix{};
  int width = 0, height = 0;
  std::vector<float> depth;
  std::vector<std::array<std::uint8_t, 3>> colour;
  int min_x = 0, min_y = 0, max_x = -1, max_y = -1;  // the pixels a point fell on
  vtkNew<vtkFloatArray> z;
  vtkNew<vtkUnsignedCharArray> rgba;

  void Project(const std::array<double, 16>& m, int w, int h);
  void Composite();
};

void CloudLayer::Impl::Project(const std::array<double, 16>& m, int w, int h) {
  width = w, height = h;
  depth.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 2.0f);
  colour.resize(depth.size());
  min_x = w, min_y = h, max_x = -1, max_y = -1;
  if (!points) return;
  std::array<float, 16> f;
  for (int i = 0; i < 16; ++i) f[i] = static_cast<float>(m[i]);
  const float half_w = 0.5f * static_cast<float>(w), half_h = 0.5f * static_cast<float>(h);
  for (const ColouredPoint& p : *points) {
    const float x = p.xyz.x(), y = p.xyz.y(), zz = p.xyz.z();
    const float cw = f[12] * x + f[13] * y + f[14] * zz + f[15];
    if (cw <= 1e-6f) continue;  // behind the camera
    const float inv = 1.0f / cw;
    const float nx = (f[0] * x + f[1] * y + f[2] * zz + f[3]) * inv;
    const float ny = (f[4] * x + f[5] * y + f[6] * zz + f[7]) * inv;
    const float nz = (f[8] * x + f[9] * y + f[10] * zz + f[11]) * inv;
    if (!(nx >= -1.0f && nx < 1.0f && ny >= -1.0f && ny < 1.0f && nz >= -1.0f && nz <= 1.0f))
      continue;
    const int px = static_cast<int>((nx + 1.0f) * half_w),
              py = static_cast<int>((ny + 1.0f) * half_h);
    const float d = 0.5f * (nz + 1.0f);
    for (int dy = 0; dy < kSplat && py + dy < h; ++dy) {
      for (int dx = 0; dx < kSplat && px + dx < w; ++dx) {
        const std::size_t i = static_cast<std::size_t>(py + dy) * static_cast<std::size_t>(w) +
                              static_cast<std::size_t>(px + dx);
        if (d >= depth[i]) continue;
        depth[i] = d;
        colour[i] = {p.r, p.g, p.b};
      }
    }
    min_x = std::min(min_x, px), min_y = std::min(min_y, py);
    max_x = std::max(max_x, std::min(w - 1, px + kSplat - 1)),
    max_y = std::max(max_y, std::min(h - 1, py + kSplat - 1));
  }
}

// Into the frame just rendered: where a point is nearer than what VTK drew.
void CloudLayer::Impl::Composite() {
  vtkRenderWindow* window = renderer->GetRenderWindow();
  int* origin = renderer->GetOrigin();
  int* size = renderer->GetSize();
  const int w = size[0], h = size[1];
  if (w <= 0 || h <= 0) return;
  vtkMatrix4x4* camera = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      renderer->GetTiledAspectRatio(), -1, 1);
  std::array<double, 16> m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[static_cast<std::size_t>(4 * i + j)] = camera->GetElement(i, j);
  if (version != projected_version || m != projected_matrix || w != width || h != height) {
    Project(m, w, h);
    projected_version = version;
    projected_matrix = m;
  }
  if (max_x < min_x || max_y < min_y) return;  // no point in view
  // Only the pixels the points fell on are read and written back.
  const int x0 = origin[0] + min_x, y0 = origin[1] + min_y, x1 = origin[0] + max_x,
            y1 = origin[1] + max_y;
  const int bw = max_x - min_x + 1;
  window->GetZbufferData(x0, y0, x1, y1, z);
  window->GetRGBACharPixelData(x0, y0, x1, y1, /*front=*/0, rgba);
  const float* scene = z->GetPointer(0);
  unsigned char* out = rgba->GetPointer(0);
  for (int y = min_y; y <= max_y; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    const std::size_t box_row = static_cast<std::size_t>(y - min_y) * static_cast<std::size_t>(bw);
    for (int x = min_x; x <= max_x; ++x) {
      const std::size_t i = row + static_cast<std::size_t>(x);
      const std::size_t b = box_row + static_cast<std::size_t>(x - min_x);
      if (depth[i] >= scene[b]) continue;
      std::memcpy(out + 4 * b, colour[i].data(), 3);
      out[4 * b + 3] = 255;
    }
  }
  window->SetRGBACharPixelData(x0, y0, x1, y1, rgba, /*front=*/0);
}

CloudLayer::CloudLayer(vtkRenderer* renderer) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.renderer = renderer;
  d.on_end->SetClientData(impl_.get());
  d.on_end->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
    auto* impl = static_cast<Impl*>(client);
    if (impl->visible && impl->points && !impl->points->empty()) impl->Composite();
  });
  d.tag = renderer->AddObserver(vtkCommand::EndEvent, d.on_end);
}

CloudLayer::~CloudLayer() { impl_->renderer->RemoveObserver(impl_->tag); }

std::size_t CloudLayer::size() const { return impl_->points ? impl_->points->size() : 0; }

void CloudLayer::SetVisible(bool visible) { impl_->visible = visible; }

void CloudLayer::Show(std::shared_ptr<const std::vector<ColouredPoint>> points) {
  impl_->points = std::move(points);
  ++impl_->version;
}

}  // namespace classmate::gui
